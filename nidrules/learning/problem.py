"""The examples a learning problem shares across every candidate rule set.

For a rule's action pattern and deictic references, a :class:`Resolution` holds the examples
where the references resolve (in order, each to exactly one object) with their substitutions,
the truth of each context literal over them (one boolean column per literal, computed once),
and the table of outcome patterns the rule's outcomes are learned from.
:class:`LearningExamples` keeps the resolutions and the outcomes learned for each distinct
table of patterns, so that candidates that differ elsewhere share that work.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..data import Transition
from ..logic import Action, ContextItem, Literal
from ..outcome_learning import (
    CRITERIA,
    CoveredExample,
    LearnedOutcomes,
    OutcomeTable,
    learn_outcomes,
    lift_changes,
    table_loglik,
)
from ..query import Query, StateView
from ..rules import DeicticReference
from ..signature import Signature
from .skeleton import Skeleton


class Resolution:
    """The examples of one action where the action pattern binds and every reference resolves
    (in order, uniquely), with their substitutions; the truth of literals over them and the
    pattern of each for outcome learning, both computed on first use."""

    def __init__(self, problem: LearningExamples, action: Action,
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
        number among all resolutions' patterns (:meth:`LearningExamples.intern`)."""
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


class LearningExamples:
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
        self._resolutions: dict[tuple, Resolution] = {}
        self._outcomes: dict[tuple, LearnedOutcomes] = {}
        self._default: dict[tuple[int, int], float] = {}
        self._interned: dict[tuple, int] = {}
        self.scored = 0

    def intern(self, pattern: tuple) -> int:
        """A number for each distinct pattern, the same in every resolution: rules with other
        references but the same table of patterns share their outcomes."""
        return self._interned.setdefault(pattern, len(self._interned))

    def resolution(self, sk: Skeleton) -> Resolution:
        key = (sk.action, sk.references)
        res = self._resolutions.get(key)
        if res is None:
            res = Resolution(self, sk.action, sk.references)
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

    def covered(self, sk: Skeleton) -> tuple[Resolution, np.ndarray]:
        """The skeleton's resolution and, per resolved example, whether the context holds."""
        res = self.resolution(sk)
        return res, res.holding(sk.context)

    def _pattern_counts(self, sk: Skeleton, assigned: np.ndarray
                        ) -> tuple[Resolution, np.ndarray, np.ndarray]:
        """The resolution and the (pattern id, count) pairs of the skeleton's examples in
        ``assigned`` (a boolean mask over all examples), in the order of the interned
        patterns."""
        res, holds = self.covered(sk)
        return (res, *self._counts(res, assigned[res.examples] & holds))

    @staticmethod
    def _counts(res: Resolution, selected: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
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
    def _table(res: Resolution, present: np.ndarray, counts: np.ndarray) -> OutcomeTable:
        rows = [res.patterns()[1][k] for k in present]
        return OutcomeTable(tuple(r[0] for r in rows), tuple(r[1] for r in rows),
                            tuple(int(c) for c in counts))

    def outcomes(self, sk: Skeleton, assigned: np.ndarray) -> LearnedOutcomes:
        return self._learned(*self._pattern_counts(sk, assigned))

    def outcomes_of(self, res: Resolution, selected: np.ndarray) -> LearnedOutcomes:
        """The outcomes learned from the resolved examples ``selected``."""
        return self._learned(res, *self._counts(res, selected))

    def _learned(self, res: Resolution, present: np.ndarray, counts: np.ndarray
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

