"""Learning NID rule sets from transitions (Pasula, Zettlemoyer & Kaelbling 2007, Sec. 5).

The score of a rule set R on examples E is

    S(R) = sum_{r in R and the default rule} LL(r) - alpha * sum_{r in R} PEN(r),

PEN(r) the number of literals in r's references, context and outcomes, and LL(r) the log
likelihood of the examples r covers under the ``criterion`` of :mod:`nidrules.outcomes`:
Pasula et al.'s maximum likelihood (``"likelihood"``) or, by default, the leave-one-out
likelihood (``"loo"``, beyond the paper: it measures what held-out data measure, so that a
rule fitted to a handful of examples, or an outcome explaining one noisy change, does not pay).

As in the paper, rules have explicit deictic references ``{V: restriction}`` that resolve in
order, each to exactly one object; the context then tests the action's arguments and the
references. The search starts from the default rule alone and repeatedly moves to the best rule
set one operator application away, while the score improves:

* ExplainExamples (the paper's three steps): for an example the default rule covers (beyond
  the paper: or that its rule explains only by noise), a rule whose action names the
  example's arguments, with a reference for every changed object that the literals of the
  state naming it and already-named objects identify uniquely (repeated until no further
  object can be named: beyond the paper, which takes them in one pass), and a context of
  every literal over these variables that holds; its literals are then trimmed greedily
  while the score of {rule, default rule} improves and the rule still covers the example;
  the rules it overlaps leave the rule set. Beyond the paper, a second candidate restricts
  the trimmed rule by a literal ``l`` over the action's arguments that holds in the example,
  and the rules it overlaps by ``not l`` instead of dropping them (:meth:`_Search.split_off`).
* DropRules, DropLits (from a context or a restriction), DropRefs, AddLits (a literal that
  holds in some but not all covered examples), SplitOnLits (a rule into one with the literal
  and one with its negation), AddRefs (a reference restricted by one positive literal over the
  new variable and the rule's variables: unary ones such as ``{T: table(T)}`` included), and
  GeneralizeEquality (``=`` widened to ``<=`` or ``>=``).

Beyond the paper, the rules of the result predict more than the search scored: every change
set of a rule's examples that no outcome covers becomes an outcome (leave-one-out finds one
seen once worth nothing, but it is likelier than noise when it comes back;
:func:`nidrules.outcomes.with_seen_once`), and a rule with no "no change" outcome gets one,
as if seen half a time (``no_change_count``; :func:`nidrules.outcomes.with_no_change`), so
that a held-out failure of an action whose rule was never seen failing is not a noise event.
The score returned is that of the rules as written.

Left out: ChangeRanges (no range type here), RaiseConstants and SplitVariables (rules name no
constants). Every example is explained by the unique rule covering it or by the default rule.
Work is shared across candidates: the resolution of a reference list over an action's
examples, the truth of each literal over them, and the outcomes learned for each distinct
table of example patterns are computed once.
"""

from __future__ import annotations

import itertools
import math
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field, replace

import numpy as np
from tqdm import tqdm

from .data import Transition
from .logic import Action, Atom, Comparison, ContextItem, Literal, is_variable
from .outcomes import (
    CRITERIA,
    CoveredExample,
    LearnedOutcomes,
    OutcomeTable,
    learn_outcomes,
    lift_changes,
    rounded,
    table_loglik,
    with_no_change,
    with_seen_once,
)
from .query import Query, StateView
from .rules import DEFAULT_P_MIN, DeicticReference, Outcome, Rule, RuleSet
from .signature import Signature

DEFAULT_ALPHA = 0.5
DEFAULT_P_MIN_DEFAULT = 1e-11  # libPRADA's p_min of the default rule
DEFAULT_NOISE_FLOOR = 0.01  # every learned rule keeps this much noise, so that held-out
#                             surprises get a probability above zero
DEFAULT_CRITERION = "loo"
DEFAULT_NO_CHANGE_COUNT = 0.5  # the pseudo-count of "no change" in rules never seen failing
VARIABLES = ("X", "Y", "Z", "V", "W", "U", "T", "S", "R", "Q", "P", "O")


@dataclass(frozen=True)
class Skeleton:
    """A rule without outcomes: what the search changes."""

    action: Action
    references: tuple[DeicticReference, ...] = ()
    context: tuple[ContextItem, ...] = ()

    def variables(self) -> list[str]:
        return list(self.action.args) + [r.variable for r in self.references]

    def size(self) -> int:
        """Literals of the references and the context (PEN without the outcomes)."""
        return len(self.context) + sum(len(r.restriction) for r in self.references)

    def literals(self) -> list[ContextItem]:
        return [i for r in self.references for i in r.restriction] + list(self.context)

    def without(self, item: ContextItem) -> Skeleton | None:
        """The skeleton without one literal of its context or of a restriction (``None`` if
        that leaves a restriction that does not mention its variable)."""
        if item in self.context:
            return replace(self, context=tuple(i for i in self.context if i != item))
        refs = []
        for r in self.references:
            if item in r.restriction:
                rest = tuple(i for i in r.restriction if i != item)
                if not any(r.variable in i.variables() for i in rest):
                    return None
                r = DeicticReference(r.variable, rest)
            refs.append(r)
        return replace(self, references=tuple(refs))

    def without_reference(self, variable: str) -> Skeleton:
        """The skeleton without a reference and every literal that mentions its variable
        (and so on for references left with no literal on their own variable)."""
        gone, refs = {variable}, list(self.references)
        while True:
            refs = [DeicticReference(r.variable, tuple(i for i in r.restriction
                                                       if not gone & set(i.variables())))
                    for r in refs if r.variable not in gone]
            empty = {r.variable for r in refs
                     if not any(r.variable in i.variables() for i in r.restriction)}
            if not empty:
                break
            gone |= empty
        return Skeleton(self.action, tuple(refs),
                        tuple(i for i in self.context if not gone & set(i.variables())))

    def libprada_readable(self) -> bool:
        """Whether libPRADA's format can hold the rule: each reference folds into the context
        (its variable occurs in no other literal) and a positive literal binds it."""
        for r in self.references:
            others = list(self.context) + [i for o in self.references if o is not r
                                           for i in o.restriction]
            if any(r.variable in i.variables() for i in others):
                return False
            if not any(isinstance(i, Literal) and i.positive and r.variable in i.variables()
                       for i in r.restriction):
                return False
        return True


@dataclass
class LogEntry:
    step: int
    operator: str
    score: float
    rules: int
    seconds: float


@dataclass
class LearnResult:
    rules: RuleSet
    score: float
    log: list[LogEntry] = field(default_factory=list)
    candidates_scored: int = 0
    seconds: float = 0.0  # wall-clock time
    cpu_seconds: float = 0.0  # this process's processor time (what other load does not add)


# ---- examples and their coverage ------------------------------------------------------------

class _Resolution:
    """The examples of one action where the action pattern binds and every reference resolves
    (in order, uniquely), with their substitutions; the truth of literals over them and the
    pattern of each for outcome learning, both computed on first use."""

    def __init__(self, problem: _Problem, action: Action,
                 references: tuple[DeicticReference, ...]) -> None:
        self.problem = problem
        args = action.args
        queries = []
        known = frozenset(args)
        for ref in references:
            queries.append(Query(ref.restriction, known))
            known = known | {ref.variable}
        positions, subs = [], []
        for pos, i in enumerate(problem.by_action.get(action.name, ())):
            t = problem.examples[i]
            if len(t.action.args) != len(args) or len(set(t.action.args)) != len(args):
                continue
            sub = dict(zip(args, t.action.args, strict=True))
            view = problem.views[i]
            for q in queries:
                found = q.solutions(sub, view, limit=2)
                if len(found) != 1:
                    break
                sub = found[0]
            else:
                positions.append(pos)
                subs.append(sub)
        members = problem.by_action.get(action.name, np.zeros(0, dtype=np.int64))
        self.examples = members[np.asarray(positions, dtype=np.int64)] if positions else \
            np.zeros(0, dtype=np.int64)
        self.subs = subs
        self._columns: dict[ContextItem, np.ndarray] = {}
        self._patterns: tuple[np.ndarray, list[tuple]] | None = None
        self.interned = np.zeros(0, dtype=np.int64)

    def column(self, item: ContextItem) -> np.ndarray:
        """Whether a literal or comparison holds, per resolved example."""
        col = self._columns.get(item)
        if col is None:
            views = self.problem.views
            if isinstance(item, Literal):
                pred, args, pos = item.atom.predicate, item.atom.args, item.positive
                col = np.fromiter(((((pred, tuple([s[a] for a in args])) in views[i].atoms)
                                    == pos) for i, s in zip(self.examples, self.subs,
                                                            strict=True)),
                                  dtype=bool, count=len(self.subs))
            else:
                fn = item.function
                col = np.fromiter((item.holds(views[i].functions.get(
                    (fn.predicate, tuple([s[a] for a in fn.args]))))
                    for i, s in zip(self.examples, self.subs, strict=True)),
                    dtype=bool, count=len(self.subs))
            self._columns[item] = col
        return col

    def holding(self, context: Sequence[ContextItem]) -> np.ndarray:
        mask = np.ones(len(self.subs), dtype=bool)
        for item in context:
            mask &= self.column(item)
        return mask

    def patterns(self) -> tuple[np.ndarray, list[tuple]]:
        """Per resolved example a pattern id; per id (lifted changes, literals of the
        resolution's change universe that hold afterwards). ``interned``: each pattern's
        number among all resolutions' patterns (:meth:`_Problem.intern`)."""
        if self._patterns is None:
            p = self.problem
            lifted = [lift_changes(CoveredExample(p.examples[i].state, p.examples[i].next_state,
                                                  s))
                      for i, s in zip(self.examples, self.subs, strict=True)]
            universe = sorted({lit for lt in lifted if lt is not None for lit in lt}, key=str)
            ids: dict[tuple, int] = {}
            table: list[tuple] = []
            out = np.empty(len(lifted), dtype=np.int64)
            for k, (i, s, lt) in enumerate(zip(self.examples, self.subs, lifted, strict=True)):
                if lt is None:
                    key: tuple = (None, frozenset())
                else:
                    after = p.examples[i].next_state.atoms
                    key = (lt, frozenset(lit for lit in universe if lit not in lt and (
                        (lit.atom.predicate, tuple([s[a] for a in lit.atom.args])) in after)
                        == lit.positive) | lt)
                if key not in ids:
                    ids[key] = len(table)
                    table.append(key)
                out[k] = ids[key]
            self._patterns = (out, table)
            self.interned = np.array([p.intern(row) for row in table], dtype=np.int64)
        return self._patterns


class _Problem:
    """Examples, reference resolutions and outcome caches shared by every candidate."""

    def __init__(self, transitions: Sequence[Transition], signature: Signature, alpha: float,
                 p_min: float, p_min_default: float, noise_floor: float,
                 criterion: str, cache: bool = True) -> None:
        if criterion not in CRITERIA:
            raise ValueError(f"unknown criterion {criterion!r}; expected one of "
                             f"{', '.join(CRITERIA)}")
        self.examples = list(transitions)
        self.signature = signature
        self.alpha, self.p_min, self.p_min_default = alpha, p_min, p_min_default
        self.noise_floor, self.criterion = noise_floor, criterion
        self.cache = cache
        groups: dict[str, list[int]] = {}
        for i, t in enumerate(self.examples):
            groups.setdefault(t.action.name, []).append(i)
        self.by_action = {a: np.asarray(g, dtype=np.int64) for a, g in groups.items()}
        self.views: list[StateView] = [signature.view(t.state) for t in self.examples]
        self.unchanged = np.array([t.state == t.next_state for t in self.examples], dtype=bool)
        self.unchanged_count = int(self.unchanged.sum())
        self._resolutions: dict[tuple, _Resolution] = {}
        self._outcomes: dict[tuple, LearnedOutcomes] = {}
        self._default: dict[tuple[int, int], float] = {}
        self._interned: dict[tuple, int] = {}
        self.scored = 0

    def intern(self, pattern: tuple) -> int:
        """A number for each distinct pattern, the same in every resolution: rules with other
        references but the same table of patterns share their outcomes."""
        return self._interned.setdefault(pattern, len(self._interned))

    def resolution(self, sk: Skeleton) -> _Resolution:
        key = (sk.action, sk.references)
        res = self._resolutions.get(key)
        if res is None:
            res = _Resolution(self, sk.action, sk.references)
            if self.cache:
                self._resolutions[key] = res
        return res

    def coverage(self, sk: Skeleton) -> np.ndarray:
        """The indices of the examples the skeleton covers (ascending)."""
        res = self.resolution(sk)
        return res.examples[res.holding(sk.context)]

    def substitutions(self, sk: Skeleton) -> dict[int, dict[str, str]]:
        res = self.resolution(sk)
        mask = res.holding(sk.context)
        return {int(i): s for i, s, m in zip(res.examples, res.subs, mask, strict=True) if m}

    def covered(self, sk: Skeleton) -> tuple[_Resolution, np.ndarray]:
        """The skeleton's resolution and, per resolved example, whether the context holds."""
        res = self.resolution(sk)
        return res, res.holding(sk.context)

    def _pattern_counts(self, sk: Skeleton, assigned: np.ndarray
                        ) -> tuple[_Resolution, np.ndarray, np.ndarray]:
        """The resolution and the (pattern id, count) pairs of the skeleton's examples in
        ``assigned`` (a boolean mask over all examples), in the order of the interned
        patterns."""
        res, holds = self.covered(sk)
        return (res, *self._counts(res, assigned[res.examples] & holds))

    @staticmethod
    def _counts(res: _Resolution, selected: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(pattern id, count) pairs of the resolved examples ``selected``."""
        ids, patterns = res.patterns()
        counts = np.bincount(ids[selected], minlength=len(patterns))
        present = np.flatnonzero(counts)
        present = present[np.argsort(res.interned[present])]
        return present, counts[present]

    def table(self, sk: Skeleton, assigned: np.ndarray) -> OutcomeTable:
        res, present, counts = self._pattern_counts(sk, assigned)
        return self._table(res, present, counts)

    @staticmethod
    def _table(res: _Resolution, present: np.ndarray, counts: np.ndarray) -> OutcomeTable:
        rows = [res.patterns()[1][k] for k in present]
        return OutcomeTable(tuple(r[0] for r in rows), tuple(r[1] for r in rows),
                            tuple(int(c) for c in counts))

    def outcomes(self, sk: Skeleton, assigned: np.ndarray) -> LearnedOutcomes:
        return self._learned(*self._pattern_counts(sk, assigned))

    def outcomes_of(self, res: _Resolution, selected: np.ndarray) -> LearnedOutcomes:
        """The outcomes learned from the resolved examples ``selected``."""
        return self._learned(res, *self._counts(res, selected))

    def _learned(self, res: _Resolution, present: np.ndarray, counts: np.ndarray
                 ) -> LearnedOutcomes:
        key = (res.interned[present].tobytes(), counts.tobytes())
        learned = self._outcomes.get(key) if self.cache else None
        if learned is None:
            learned = learn_outcomes(self._table(res, present, counts), self.alpha, self.p_min,
                                     self.noise_floor, self.criterion)
            if self.cache:
                self._outcomes[key] = learned
        return learned

    def noise_only(self, sk: Skeleton, assigned: np.ndarray) -> np.ndarray:
        """The examples in ``assigned`` that the skeleton covers and none of its learned
        outcomes does (a mask over all examples)."""
        res, present, _ = self._pattern_counts(sk, assigned)
        ids, patterns = res.patterns()
        rows = [patterns[k] for k in present]
        outcomes = [o for _, o in self.outcomes(sk, assigned).outcomes]
        table = OutcomeTable(tuple(r[0] for r in rows), tuple(r[1] for r in rows),
                             (1,) * len(rows))
        lost = np.zeros(len(patterns), dtype=bool)
        lost[present[~table.cover(outcomes).any(axis=1)]] = True
        out = np.zeros(len(assigned), dtype=bool)
        out[res.examples] = lost[ids] & assigned[res.examples] & res.holding(sk.context)
        return out

    def default_loglik(self, same: int, changed: int) -> float:
        """The default rule's log likelihood of ``same`` unchanged and ``changed`` changed
        examples (its outcomes: no change and noise)."""
        key = (same, changed)
        if key not in self._default:
            table = OutcomeTable((frozenset(), None), (frozenset(), frozenset()), key)
            self._default[key] = table_loglik(table, [frozenset()], self.p_min_default,
                                              self.noise_floor, self.criterion)
        return self._default[key]

    def default_no_change(self, same: int, changed: int) -> float:
        n = same + changed
        return 1.0 - self.noise_floor if n == 0 else min(same / n, 1.0 - self.noise_floor)


@dataclass
class _State:
    """A rule set with its coverage and the score of each part."""

    rules: list[Skeleton]
    masks: np.ndarray  # rules x examples
    parts: list[float]  # each rule's score
    count: np.ndarray  # rules covering each example
    score: float


class _Scorer:
    """Scores rule sets; a candidate that changes some rules re-scores only the rules whose
    examples it moves."""

    def __init__(self, problem: _Problem) -> None:
        self.p = problem
        self.n = len(problem.examples)

    def mask(self, sk: Skeleton) -> np.ndarray:
        m = np.zeros(self.n, dtype=bool)
        m[self.p.coverage(sk)] = True
        return m

    def part(self, sk: Skeleton, assigned: np.ndarray) -> float:
        lo = self.p.outcomes(sk, assigned)
        if not lo.outcomes:  # a rule that predicts nothing but noise only carves examples out
            return -math.inf
        return lo.loglik - self.p.alpha * (sk.size() + lo.literals)

    def default_part(self, count: np.ndarray) -> float:
        default = count != 1
        same = int((default & self.p.unchanged).sum())
        return self.p.default_loglik(same, int(default.sum()) - same)

    def state(self, rules: list[Skeleton]) -> _State:
        masks = np.array([self.mask(sk) for sk in rules], dtype=bool).reshape(len(rules), self.n)
        count = masks.sum(axis=0)
        unique = count == 1
        parts = [self.part(sk, m & unique) for sk, m in zip(rules, masks, strict=True)]
        self.p.scored += 1
        return _State(list(rules), masks, parts, count,
                      sum(parts) + self.default_part(count))

    def change(self, st: _State, removed: Sequence[int], added: Sequence[Skeleton]
               ) -> tuple[float, Callable[[], _State]]:
        """The score of ``st`` without the rules at ``removed`` and with ``added``, and a
        function that builds that state."""
        self.p.scored += 1
        new_masks = [self.mask(sk) for sk in added]
        count = st.count.copy()
        moved = np.zeros(self.n, dtype=bool)
        for k in removed:
            count -= st.masks[k]
            moved |= st.masks[k]
        for m in new_masks:
            count += m
            moved |= m
        unique = count == 1
        keep = [k for k in range(len(st.rules)) if k not in set(removed)]
        touched = st.masks[keep][:, moved].any(axis=1) if keep else np.zeros(0, dtype=bool)
        parts = [self.part(st.rules[k], st.masks[k] & unique) if t else st.parts[k]
                 for k, t in zip(keep, touched, strict=True)]
        added_parts = [self.part(sk, m & unique) for sk, m in zip(added, new_masks, strict=True)]
        score = sum(parts) + sum(added_parts) + self.default_part(count)

        def build() -> _State:
            rules = [st.rules[k] for k in keep] + list(added)
            masks = np.array([st.masks[k] for k in keep] + new_masks, dtype=bool).reshape(
                len(rules), self.n)
            return _State(rules, masks, parts + added_parts, count, score)

        return score, build


# ---- the search -------------------------------------------------------------------------------

class _Search:
    def __init__(self, problem: _Problem, libprada: bool) -> None:
        self.p = problem
        self.scorer = _Scorer(problem)
        self.sig = problem.signature
        self.libprada = libprada
        self._explained: dict[Skeleton, Skeleton | None] = {}
        self._specific: dict[int, Skeleton | None] = {}
        # the part of a pair score that the covered examples decide, per (resolution, mask):
        # the trim tries thousands of skeletons that cover alike (dropping a literal that
        # holds wherever the rest does)
        self._pair_parts: dict[tuple[int, bytes], float] = {}
        names = [d.name for d in self.sig.primitive("predicate")]
        names += [d.name for d in self.sig.derived if self.sig.symbol(d.name).kind == "predicate"]
        self.predicates = [(name, self.sig.symbol(name).arity) for name in names]

    def allowed(self, sk: Skeleton) -> bool:
        """Every skeleton, or (``libprada``) those libPRADA's format holds."""
        return not self.libprada or sk.libprada_readable()

    # ---- vocabulary --------------------------------------------------------------------

    def literals_over(self, variables: Sequence[str], positive_only: bool = False,
                      mention: str | None = None) -> list[Literal]:
        """Literals of every predicate over distinct variables (``mention``: only those with
        that variable)."""
        out = []
        for name, arity in self.predicates:
            for args in itertools.permutations(variables, arity):
                if mention is not None and mention not in args:
                    continue
                out.append(Literal(Atom(name, args)))
                if not positive_only:
                    out.append(Literal(Atom(name, args), False))
        return out

    # ---- ExplainExamples ---------------------------------------------------------------

    def specific(self, i: int) -> Skeleton | None:
        """The most specific rule for example i (Pasula's ExplainExamples, step 1)."""
        if i in self._specific:
            return self._specific[i]
        self._specific[i] = sk = self._build_specific(i)
        return sk

    def _build_specific(self, i: int) -> Skeleton | None:
        t, view = self.p.examples[i], self.p.views[i]
        if len(set(t.action.args)) != len(t.action.args) or \
                len(t.action.args) > len(VARIABLES):
            return None
        names = {obj: VARIABLES[k] for k, obj in enumerate(t.action.args)}
        action = Action(t.action.name, tuple(names[o] for o in t.action.args))
        changed = sorted({o for a in t.next_state.atoms ^ t.state.atoms for o in a.args}
                         - set(names))
        refs: list[DeicticReference] = []
        progress = True
        while progress and changed and len(names) < len(VARIABLES):
            progress = False
            for obj in list(changed):
                ref = self._reference(obj, names, view, action.args)
                if ref is not None:
                    refs.append(ref)
                    names[obj] = ref.variable
                    changed.remove(obj)
                    progress = True
                    if len(names) == len(VARIABLES):
                        break
        inverse = {v: o for o, v in names.items()}
        restricted = {lit for r in refs for lit in r.restriction}
        variables = list(action.args) if self.libprada else list(names.values())
        context: list[ContextItem] = []
        for lit in self.literals_over(variables):
            ground = (lit.atom.predicate, tuple(inverse[v] for v in lit.atom.args))
            if (ground in view.atoms) == lit.positive and lit not in restricted:
                context.append(lit)
        for fn, value in sorted(t.state.functions.items()):
            if all(o in names for o in fn.args) and all(names[o] in variables for o in fn.args):
                context.append(Comparison(Atom(fn.predicate, tuple(names[o] for o in fn.args)),
                                          "=", value))
        if any(o not in names for a in t.next_state.atoms ^ t.state.atoms for o in a.args):
            return None  # beyond the paper: the rule could not explain its own example
        sk = Skeleton(action, tuple(refs), tuple(context))
        if not self.allowed(sk) or not self.covers(sk, i):
            return None
        return sk

    def _reference(self, obj: str, names: dict[str, str], view: StateView,
                   arguments: tuple[str, ...]) -> DeicticReference | None:
        """``{V: the atoms naming obj and already-named objects}`` if that picks out obj."""
        var = VARIABLES[len(names)]
        if self.libprada:  # a reference folds into libPRADA's context only on its own
            names = {o: v for o, v in names.items() if v in arguments}
        lifted = dict(names)
        lifted[obj] = var
        restriction = tuple(sorted(
            {Literal(Atom(p, tuple(lifted[a] for a in args)))
             for p, args in view.atoms
             if obj in args and all(a in lifted for a in args) and len(set(args)) == len(args)},
            key=str))
        if not restriction:
            return None
        sub = {v: o for o, v in names.items()}
        found = Query(restriction, frozenset(sub)).solutions(sub, view, limit=2)
        if len(found) != 1 or found[0][var] != obj:
            return None
        return DeicticReference(var, restriction)

    def explained(self, i: int, forbidden: np.ndarray) -> Skeleton | None:
        """Example i's specific rule trimmed (ExplainExamples, step 2): literals are dropped
        greedily while the score of {rule, default rule} improves and the rule still covers
        the example. Beyond the paper, the rule may not grow onto ``forbidden`` examples (those
        of the rules that will stay beside it), so that it stops where other rules take over."""
        sk = self.specific(i)
        if sk is None:
            return None
        key = (sk, forbidden[self.p.by_action[sk.action.name]].tobytes())
        if key in self._explained:
            return self._explained[key]
        current = self.pair_score(sk)
        best_sk = sk
        while True:
            best = None
            for cand, res, holds in self.trimmed(best_sk):
                cov = res.examples[holds]
                k = np.searchsorted(cov, i)
                if k == len(cov) or cov[k] != i or forbidden[cov].any():
                    continue
                s = self.pair_score(cand, res, holds)
                if s > current + 1e-9 and (best is None or s > best[0]):
                    best = (s, cand)
            if best is None:
                break
            current, best_sk = best
        self._explained[key] = best_sk
        return best_sk

    def trimmed(self, sk: Skeleton) -> Iterator[tuple[Skeleton, _Resolution, np.ndarray]]:
        """The skeletons with one literal fewer (:meth:`drops`), each with its resolution and
        where its context holds; without a context literal, that is the conjunction of the
        columns before and after it (so all of them cost as much as two conjunctions)."""
        res = self.p.resolution(sk)
        columns = [res.column(item) for item in sk.context]
        ones = np.ones(len(res.examples), dtype=bool)
        before = [ones]
        for col in columns[:-1]:
            before.append(before[-1] & col)
        after = [ones]
        for col in reversed(columns[1:]):
            after.append(after[-1] & col)
        after.reverse()
        for r in sk.references:
            for item in r.restriction:
                cand = sk.without(item)
                if cand is not None and self.allowed(cand):
                    yield (cand, *self.p.covered(cand))
        for j in range(len(sk.context)):
            cand = replace(sk, context=sk.context[:j] + sk.context[j + 1:])
            if self.allowed(cand):
                yield cand, res, before[j] & after[j]

    def covers(self, sk: Skeleton, i: int) -> bool:
        cov = self.p.coverage(sk)
        k = np.searchsorted(cov, i)
        return bool(k < len(cov) and cov[k] == i)

    def pair_score(self, sk: Skeleton, res: _Resolution | None = None,
                   holds: np.ndarray | None = None) -> float:
        """The score of the rule set {sk, default rule} (``res`` and ``holds``: the
        skeleton's :meth:`_Problem.covered`, if known)."""
        self.p.scored += 1
        if res is None or holds is None:
            res, holds = self.p.covered(sk)
        key = (id(res), holds.tobytes())
        part = self._pair_parts.get(key) if self.p.cache else None
        if part is None:
            lo = self.p.outcomes_of(res, holds)
            if not lo.outcomes:
                part = -math.inf
            else:
                cov = res.examples[holds]
                same = self.p.unchanged_count - int(self.p.unchanged[cov].sum())
                changed = len(self.p.examples) - len(cov) - same
                part = lo.loglik - self.p.alpha * lo.literals + self.p.default_loglik(same,
                                                                                      changed)
            if self.p.cache:  # resolutions live as long as the problem: their ids are keys
                self._pair_parts[key] = part
        return part - self.p.alpha * sk.size()

    # ---- operators ---------------------------------------------------------------------

    def drops(self, sk: Skeleton) -> Iterator[Skeleton]:
        """Every skeleton with one literal fewer (DropLits)."""
        for item in sk.literals():
            cand = sk.without(item)
            if cand is not None and self.allowed(cand):
                yield cand

    def candidates(self, st: _State) -> Iterator[tuple[str, list[int], list[Skeleton]]]:
        """(operator, rules removed, rules added) one operator application away."""
        for k in range(len(st.rules)):
            yield "DropRules", [k], []
        for k, sk in enumerate(st.rules):
            for cand in self.drops(sk):
                yield "DropLits", [k], [cand]
            for ref in sk.references:
                cand = sk.without_reference(ref.variable)
                if self.allowed(cand):
                    yield "DropRefs", [k], [cand]
            for j, item in enumerate(sk.context):
                if isinstance(item, Comparison) and item.operator == "=":
                    for op in ("<=", ">="):
                        widened = Comparison(item.function, op, item.value)
                        context = sk.context[:j] + (widened,) + sk.context[j + 1:]
                        yield "GeneralizeEquality", [k], [replace(sk, context=context)]
            covered = st.masks[k]
            for lit in self.useful_literals(sk, covered):
                added = replace(sk, context=sk.context + (lit,))
                if not self.allowed(added):
                    continue
                yield "AddLits", [k], [added]
                yield "SplitOnLits", [k], [added, replace(sk, context=sk.context
                                                          + (lit.negate(),))]
            for ref in self.new_references(sk):
                cand = replace(sk, references=sk.references + (ref,))
                if self.allowed(cand):
                    yield "AddRefs", [k], [cand]

    def useful_literals(self, sk: Skeleton, covered: np.ndarray) -> list[Literal]:
        """Literals over the rule's variables that hold in some but not all covered examples."""
        res = self.p.resolution(sk)
        mine = covered[res.examples]
        n = int(mine.sum())
        if n == 0:
            return []
        present = set(sk.literals())
        out = []
        for lit in self.literals_over(sk.variables(), positive_only=True):
            if lit in present or lit.negate() in present:
                continue
            holds = int(res.column(lit)[mine].sum())
            if 0 < holds < n:
                out += [lit, lit.negate()]
        return out

    def new_references(self, sk: Skeleton) -> list[DeicticReference]:
        """AddRefs: a new variable restricted by one positive literal over it and the rule's
        variables (the paper's single-literal restriction), unary literals included."""
        var = next((v for v in VARIABLES if v not in sk.variables()), None)
        if var is None:
            return []
        return [DeicticReference(var, (lit,))
                for lit in self.literals_over([*sk.variables(), var], positive_only=True,
                                              mention=var)]

    def unexplained(self, st: _State) -> np.ndarray:
        """The changed examples that only noise explains: those the default rule covers and
        (beyond the paper) those whose rule has no outcome for them."""
        out = (st.count != 1) & ~self.p.unchanged
        unique = st.count == 1
        for sk, m in zip(st.rules, st.masks, strict=True):
            out |= self.p.noise_only(sk, m & unique)
        return out

    def explain_candidates(self, st: _State) -> Iterator[tuple[str, list[int], list[Skeleton]]]:
        """ExplainExamples: for every changed example that only noise explains, its trimmed
        rule in place of the rules it overlaps (step 3)."""
        pool = np.flatnonzero(self.unexplained(st))
        seen = set(st.rules)
        nothing = np.zeros(len(self.p.examples), dtype=bool)
        for i in pool:
            spec = self.specific(int(i))
            if spec is None:
                continue
            m = self.scorer.mask(spec)
            overlapping = [k for k in range(len(st.rules)) if (st.masks[k] & m).any()]
            kept = [k for k in range(len(st.rules)) if k not in overlapping]
            forbidden = st.masks[kept].any(axis=0) if kept else nothing
            trims = [self.explained(int(i), nothing)]
            if trims[0] is not None and (self.scorer.mask(trims[0]) & forbidden).any():
                trims.append(self.explained(int(i), forbidden))
            for sk in trims:
                if sk is None or sk in seen:
                    continue
                seen.add(sk)
                mm = self.scorer.mask(sk)
                over = [k for k in range(len(st.rules)) if (st.masks[k] & mm).any()]
                yield "ExplainExamples", over, [sk]
                yield from self.split_off(st, spec, sk, seen)

    def split_off(self, st: _State, spec: Skeleton, trimmed: Skeleton, seen: set
                  ) -> Iterator[tuple[str, list[int], list[Skeleton]]]:
        """Beyond the paper, which drops the rules a new rule overlaps: the trimmed rule
        restricted by a literal ``l`` over the action's arguments that holds in its example
        (one of the specific rule's), and each rule it overlaps restricted by ``not l``
        where that ends the overlap (dropped where not). The greedy trim generalises as far
        as the pair {rule, default rule} gains, often to a rule for every case of the action;
        this makes the special case (putting onto a ball) a rule of its own beside the
        general one (putting onto anything else) in one step."""
        arguments = set(spec.action.args)
        for lit in spec.context:
            if not isinstance(lit, Literal) or not set(lit.variables()) <= arguments \
                    or lit.negate() in trimmed.context:
                continue
            new = trimmed if lit in trimmed.context else replace(
                trimmed, context=trimmed.context + (lit,))
            if (new, lit) in seen or not self.allowed(new):
                continue
            seen.add((new, lit))
            mm = self.scorer.mask(new)
            over = [k for k in range(len(st.rules)) if (st.masks[k] & mm).any()]
            narrowed = []
            for k in over:
                rule = st.rules[k]
                if lit in rule.context:
                    continue
                cand = replace(rule, context=rule.context + (lit.negate(),))
                if self.allowed(cand) and not (self.scorer.mask(cand) & mm).any():
                    narrowed.append(cand)
            if narrowed or new != trimmed:
                yield "ExplainExamples", over, [new, *narrowed]


def _rule(sk: Skeleton, lo: LearnedOutcomes, noise_floor: float) -> tuple[Rule, LearnedOutcomes]:
    """The rule with the learned outcomes, probabilities rounded for printing (outcomes that
    round to zero left out), and the outcomes as kept."""
    probs, noise = rounded([p for p, _ in lo.outcomes], noise_floor)
    kept = [(p, o) for p, (_, o) in zip(probs, lo.outcomes, strict=True) if p > 0]
    rule = Rule(sk.action, sk.context,
                tuple(Outcome(p, tuple(sorted(o, key=str))) for p, o in kept), noise,
                sk.references)
    return rule, LearnedOutcomes(tuple(kept), noise, lo.loglik, sum(len(o) for _, o in kept))


def learn_rules(transitions: Sequence[Transition], signature: Signature,
                alpha: float = DEFAULT_ALPHA, p_min: float = DEFAULT_P_MIN,
                p_min_default: float = DEFAULT_P_MIN_DEFAULT, seed: int = 0,
                max_steps: int = 200, noise_floor: float = DEFAULT_NOISE_FLOOR,
                criterion: str = DEFAULT_CRITERION, incremental: bool = True,
                progress: bool = False, on_step: Callable[[LogEntry], None] | None = None,
                libprada: bool = False,
                no_change_count: float = DEFAULT_NO_CHANGE_COUNT) -> LearnResult:
    """Greedy search for the rule set of highest score (see the module docstring).

    ``criterion`` is ``"loo"`` (leave-one-out likelihood) or ``"likelihood"`` (Pasula et
    al.'s); ``noise_floor`` is the least noise probability of every rule (0 for Pasula's
    plain ML); ``incremental=False`` recomputes every reference resolution and outcome set
    instead of sharing them between candidates (the benchmark's baseline: the same search,
    the same rules); ``libprada`` keeps to rules libPRADA reads (their references fold into
    the context, where a positive literal binds them); ``no_change_count``: the rules of the
    result that have no "no change" outcome get one, as if seen that many times
    (:func:`nidrules.outcomes.with_no_change`; 0: none). ``seed`` is accepted for a
    reproducible interface; the search itself is deterministic.
    """
    del seed  # the greedy search has no random choice
    start, cpu_start = time.perf_counter(), time.process_time()
    problem = _Problem(transitions, signature, alpha, p_min, p_min_default, noise_floor,
                       criterion, incremental)
    search = _Search(problem, libprada)
    st = search.scorer.state([])
    log = [LogEntry(0, "default rule", st.score, 0, time.perf_counter() - start)]
    bar = tqdm(total=max_steps, disable=not progress, desc="learning rules", unit="step")
    for step in range(1, max_steps + 1):
        best = None
        for op, removed, added in itertools.chain(search.explain_candidates(st),
                                                  search.candidates(st)):
            score, build = search.scorer.change(st, removed, added)
            if best is None or score > best[0]:
                best = (score, op, build)
        if best is None or best[0] <= st.score + 1e-9:
            break
        st = best[2]()
        entry = LogEntry(step, best[1], st.score, len(st.rules), time.perf_counter() - start)
        log.append(entry)
        if on_step:
            on_step(entry)
        bar.update(1)
        bar.set_postfix(score=f"{st.score:.2f}", rules=len(st.rules))
    bar.close()
    ruleset, score = _finish(problem, st, no_change_count)
    if log[-1].score != score:
        log.append(LogEntry(len(log), "rounded probabilities", score, len(ruleset),
                            time.perf_counter() - start))
    return LearnResult(ruleset, score, log, problem.scored, time.perf_counter() - start,
                       time.process_time() - cpu_start)


def _finish(problem: _Problem, st: _State, no_change_count: float) -> tuple[RuleSet, float]:
    """The rule set with "no change" outcomes added (:func:`with_no_change`) and rounded
    probabilities, and its score (under the criterion; for ``"likelihood"`` with the
    rounded probabilities)."""
    unique = st.count == 1
    rules, score = [], 0.0
    for sk, m in zip(st.rules, st.masks, strict=True):
        table = problem.table(sk, m & unique)
        lo = problem.outcomes(sk, m & unique)
        lo = with_seen_once(lo, table, problem.p_min, problem.noise_floor)
        lo = with_no_change(lo, table.size, no_change_count)
        rule, kept = _rule(sk, lo, problem.noise_floor)
        rules.append(rule)
        outcomes = [o for _, o in kept.outcomes]
        probabilities = ([p for p, _ in kept.outcomes], kept.noise)
        score += table_loglik(table, outcomes, problem.p_min, problem.noise_floor,
                              problem.criterion, probabilities) \
            - problem.alpha * (sk.size() + kept.literals)
    default = st.count != 1
    same = int((default & problem.unchanged).sum())
    changed = int(default.sum()) - same
    p0 = problem.default_no_change(same, changed)
    (q,), noise = rounded([p0], problem.noise_floor)
    table = OutcomeTable((frozenset(), None), (frozenset(), frozenset()), (same, changed))
    score += table_loglik(table, [frozenset()], problem.p_min_default, problem.noise_floor,
                          problem.criterion, ([q], noise))
    return RuleSet(tuple(rules), Rule.default(q, noise), problem.signature), score


def log_likelihood(rules: RuleSet, transitions: Sequence[Transition],
                   p_min: float = DEFAULT_P_MIN,
                   p_min_default: float = DEFAULT_P_MIN_DEFAULT) -> float:
    """sum log P(s' | s, a) of the transitions under the rule set (-inf if one is impossible)."""
    total = 0.0
    for t in transitions:
        p = rules.likelihood(t.state, t.action, t.next_state, p_min, p_min_default)
        total += math.log(p) if p > 0 else -math.inf
    return total


def score_rules(rules: RuleSet, transitions: Sequence[Transition],
                alpha: float = DEFAULT_ALPHA, p_min: float = DEFAULT_P_MIN,
                p_min_default: float = DEFAULT_P_MIN_DEFAULT,
                criterion: str = DEFAULT_CRITERION,
                noise_floor: float = DEFAULT_NOISE_FLOOR) -> dict:
    """``{"n", "loglik", "penalty", "score"}`` of a rule set on transitions, as the learner
    scores it (PEN: literals of references, contexts and outcomes; the default rule costs
    nothing). With ``criterion="likelihood"`` the log likelihood is the rule set's own
    P(s' | s, a); with ``"loo"`` each rule's examples are scored leave-one-out, its outcome
    probabilities refitted (with ``noise_floor``) to the others."""
    if criterion not in CRITERIA:
        raise ValueError(f"unknown criterion {criterion!r}; expected one of "
                         f"{', '.join(CRITERIA)}")
    penalty = alpha * sum(r.size() for r in rules.rules)
    if criterion == "likelihood":
        loglik = log_likelihood(rules, transitions, p_min, p_min_default)
    else:
        loglik = _loo_of_rule_set(rules, transitions, p_min, p_min_default, noise_floor)
    return {"n": len(transitions), "loglik": loglik, "penalty": penalty,
            "score": loglik - penalty}


def _loo_of_rule_set(rules: RuleSet, transitions: Sequence[Transition], p_min: float,
                     p_min_default: float, noise_floor: float) -> float:
    """The leave-one-out log likelihood of a rule set's structure: examples grouped by the
    rule that covers them, by the rule's own semantics (RuleSet.covering), each group's
    outcome probabilities refitted without the example."""
    groups: dict[int, list[CoveredExample]] = {}
    index = {id(r): k for k, r in enumerate(rules.rules)}
    for t in transitions:
        cov = rules.covering(t.state, t.action)
        k = -1 if cov.rule.is_default else index[id(cov.rule)]
        groups.setdefault(k, []).append(CoveredExample(t.state, t.next_state, cov.substitution))
    total = 0.0
    for k, examples in groups.items():
        if k < 0:
            same = sum(e.state == e.next_state for e in examples)
            table = OutcomeTable((frozenset(), None), (frozenset(), frozenset()),
                                 (same, len(examples) - same))
            total += table_loglik(table, [frozenset()], p_min_default, noise_floor, "loo")
            continue
        rule = rules.rules[k]
        outcomes = [frozenset(o.changes) for o in rule.outcomes]
        total += table_loglik(OutcomeTable.from_examples(examples), outcomes, p_min, noise_floor,
                              "loo")
    return total


__all__ = ["CRITERIA", "DEFAULT_ALPHA", "DEFAULT_CRITERION", "LearnResult", "LogEntry",
           "is_variable", "learn_rules", "log_likelihood", "score_rules"]
