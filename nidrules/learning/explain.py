"""ExplainExamples (Pasula et al. 2007, Sec. 5.3), the operator that creates rules.

For an example the default rule covers (beyond the paper: or that its rule explains only by
noise): step 1, the most specific rule (:meth:`Explainer.specific`): the action names the
example's arguments, a deictic reference names every changed object that the literals of the
state naming it and already-named objects identify uniquely (repeated until no further object
can be named: beyond the paper, which takes them in one pass), and the context holds every
literal over these variables that is true; step 2 (:meth:`Explainer.explained`), its literals
are trimmed greedily while the score of {rule, default rule} improves and the rule still
covers the example; step 3, the rules it overlaps leave the rule set. Beyond the paper, a
second candidate restricts the trimmed rule by a literal ``l`` over the action's arguments
that holds in the example, and the rules it overlaps by ``not l`` instead of dropping them
(:meth:`Explainer.split_off`).
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import replace

import numpy as np

from ..logic import Action, Atom, Comparison, ContextItem, Literal
from ..query import Query, StateView
from ..rules import DeicticReference
from .problem import LearningExamples, Resolution
from .scoring import Scorer, State
from .skeleton import VARIABLES, Skeleton
from .vocabulary import Vocabulary

Candidate = tuple[str, list[int], list[Skeleton]]  # (operator, rules removed, rules added)


class Explainer:
    """ExplainExamples with its caches: the specific rule of each example, and the trimmed
    rule of each (specific rule, forbidden examples)."""

    def __init__(self, problem: LearningExamples, scorer: Scorer, vocabulary: Vocabulary) -> None:
        self.p = problem
        self.scorer = scorer
        self.vocabulary = vocabulary
        self._explained: dict[tuple, Skeleton | None] = {}
        self._specific: dict[int, Skeleton | None] = {}
        # the part of a pair score that the covered examples decide, per (resolution, mask):
        # the trim tries thousands of skeletons that cover alike (dropping a literal that
        # holds wherever the rest does)
        self._pair_parts: dict[tuple[int, bytes], float] = {}

    def allowed(self, sk: Skeleton) -> bool:
        return self.vocabulary.allowed(sk)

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
        variables = list(action.args) if self.vocabulary.libprada else list(names.values())
        context: list[ContextItem] = []
        for lit in self.vocabulary.literals_over(variables):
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
        if self.vocabulary.libprada:  # a reference folds into libPRADA's context only on its own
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

    def trimmed(self, sk: Skeleton) -> Iterator[tuple[Skeleton, Resolution, np.ndarray]]:
        """The skeletons with one literal fewer (as DropLits makes them), each with its
        resolution and where its context holds; without a context literal, that is the
        conjunction of the columns before and after it (so all of them cost as much as two
        conjunctions)."""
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

    def pair_score(self, sk: Skeleton, res: Resolution | None = None,
                   holds: np.ndarray | None = None) -> float:
        """The score of the rule set {sk, default rule} (``res`` and ``holds``: the
        skeleton's :meth:`LearningExamples.covered`, if known)."""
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

    def unexplained(self, st: State) -> np.ndarray:
        """The changed examples that only noise explains: those the default rule covers and
        (beyond the paper) those whose rule has no outcome for them."""
        out = (st.count != 1) & ~self.p.unchanged
        unique = st.count == 1
        for sk, m in zip(st.rules, st.masks, strict=True):
            out |= self.p.noise_only(sk, m & unique)
        return out

    def candidates(self, st: State) -> Iterator[Candidate]:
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

    def split_off(self, st: State, spec: Skeleton, trimmed: Skeleton, seen: set
                  ) -> Iterator[Candidate]:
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

