"""FF-Replan's method (Yoon, Fern & Givan, ICAPS 2007), the baseline that won IPPC-2004 and
that IPPC-2006/2008 planners were measured against: determinise the rules by turning every
outcome of every ground rule into a deterministic operator (the all-outcomes
determinisation), plan classically to the goal, act, and replan from the state reached
whenever an outcome other than the planned one happened.

The classical planner is pyperplan's greedy best-first search with the FF heuristic (a
relaxed plan's length) and its relaxed plan's operators preferred, as FF's helpful actions
(without them one search of IPPC-2008 ex-blocksworld p07 took 35 s, with them 0.06 s), on a
STRIPS task built here: negative preconditions and goals are
compiled into complement facts ("not p") kept in step by every operator that adds or deletes
p; the ground rules are :mod:`.grounding`'s.
"""

from __future__ import annotations

import signal
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np
from pyperplan.heuristics.relaxation import hFFHeuristic
from pyperplan.search import greedy_best_first_search
from pyperplan.task import Operator, Task

from nidrules import Action, Atom, Goal, Literal, RuleSet, State
from prada.planners import Plan, Planner
from prada.rewards import Reward

from .grounding import ground_rules


@dataclass(frozen=True)
class Negated:
    """The complement fact of an atom: true exactly when the atom is false."""

    atom: Atom


@dataclass(frozen=True)
class Deterministic:
    """One outcome of one ground rule as a deterministic operator."""

    action: Action
    pre: frozenset
    add: frozenset[Atom]
    delete: frozenset[Atom]


def all_outcome_operators(rules: RuleSet, start: State, references: bool = False
                          ) -> list[Deterministic]:
    """Every outcome (of positive probability) of every ground rule as an operator; the
    default rule is left out (no applicable action). ``references``: as
    :func:`~benchmarks.ippc.grounding.ground_rules` takes them."""
    return [Deterministic(g.action,
                          frozenset(a if positive else Negated(a) for a, positive in g.pre),
                          add, delete)
            for g in ground_rules(rules, start, references)
            for p, add, delete in g.outcomes if p > 0.0]


def _goal_facts(goal: Goal) -> frozenset:
    items = [i for i in goal.items if isinstance(i, Literal)]
    if len(items) != len(goal.items) or goal.kind != "all":
        raise ValueError("the all-outcomes determinisation takes a conjunction of literals "
                         "as its goal")
    return frozenset(i.atom if i.positive else Negated(i.atom) for i in items)


SEARCH_SECONDS = 30.0  # a classical search longer than this counts as finding no plan


class _OutOfTime(Exception):
    pass


@contextmanager
def _time_limit(seconds: float) -> Iterator[None]:
    """Raise :class:`_OutOfTime` in the block after ``seconds`` of wall time (a real-time
    timer; only the main thread receives signals, so elsewhere the block runs unlimited)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def stop(signum, frame):
        raise _OutOfTime

    before = signal.signal(signal.SIGALRM, stop)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, before)


class AllOutcomesReplanner(Planner):
    """FF-Replan's method over a rule set: the plan is kept while the world follows it, and
    made anew from the state reached when it does not (or when it is used up)."""

    name = "ff-replan"

    def __init__(self, rules: RuleSet, goal: Goal, start: State,
                 seconds: float = SEARCH_SECONDS, references: bool = False) -> None:
        self.seconds = seconds
        self.operators = all_outcome_operators(rules, start, references)
        self.goal = _goal_facts(goal)
        self.complemented = {f.atom for op in self.operators for f in op.pre
                             if isinstance(f, Negated)} | {
                                 f.atom for f in self.goal if isinstance(f, Negated)}
        facts = {f for op in self.operators for f in (*op.pre, *op.add, *op.delete)}
        facts |= set(self.goal) | {Negated(a) for a in self.complemented}
        # facts as numbers in a fixed order: pyperplan iterates over sets of them, and the
        # order of a set of strings or atoms changes with Python's hash seed (so would the
        # relaxed plans, the helpful actions and the plans found)
        self._number = {f: k for k, f in enumerate(sorted(facts, key=repr))}
        self._strips = [self._strips_operator(k, op) for k, op in enumerate(self.operators)]
        self._queue: list[Deterministic] = []
        self._expected: frozenset[Atom] | None = None

    def _numbers(self, facts) -> frozenset[int]:
        return frozenset(self._number[f] for f in facts if f in self._number)

    def _strips_operator(self, k: int, op: Deterministic) -> Operator:
        add = set(op.add) | {Negated(a) for a in op.delete if a in self.complemented}
        delete = set(op.delete) | {Negated(a) for a in op.add if a in self.complemented}
        return Operator(str(k), self._numbers(op.pre), self._numbers(add), self._numbers(delete))

    def _facts(self, atoms: frozenset[Atom]) -> frozenset[int]:
        """The STRIPS state of ``atoms``: their facts and the complements of the absent."""
        return self._numbers(atoms | {Negated(a) for a in self.complemented if a not in atoms})

    def _replan(self, atoms: frozenset[Atom]) -> list[Deterministic] | None:
        """A classical plan from ``atoms`` to the goal; ``None`` when there is none, or when
        the search takes more than ``seconds`` (as a competition's clock would stop it). The
        search prefers the relaxed plan's operators and, when that finds nothing, searches
        again without (preferring prunes, and can miss a plan), as FF falls back."""
        now = self._facts(atoms)
        task = Task("determinised", set(self._number.values()), now, self._numbers(self.goal),
                    self._strips)
        try:
            with _time_limit(self.seconds):
                found = greedy_best_first_search(task, hFFHeuristic(task), use_relaxed_plan=True)
                if found is None:
                    found = greedy_best_first_search(task, hFFHeuristic(task))
        except _OutOfTime:
            return None
        return None if found is None else [self.operators[int(o.name)] for o in found]

    def plan(self, start: State, reward: Reward, rng: np.random.Generator,
             previous: Plan | None = None) -> Plan:
        """The next action of the kept plan, or of a new one when the last action's outcome
        was not the planned one; no action when no outcome sequence reaches the goal."""
        atoms = start.atoms
        if self._expected != atoms or not self._queue:
            self._queue = self._replan(atoms) or []
        if not self._queue:
            self._expected = None
            return Plan([], 0.0, reason="no sequence of outcomes reaches the goal")
        op = self._queue.pop(0)
        self._expected = (atoms - op.delete) | op.add
        return Plan([op.action], 1.0)
