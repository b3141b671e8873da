"""FF-Replan's method (Yoon, Fern & Givan, ICAPS 2007), the baseline that won IPPC-2004 and
that IPPC-2006/2008 planners were measured against: determinise the rules by turning every
outcome of every ground rule into a deterministic operator (the all-outcomes
determinisation), plan classically to the goal, act, and replan from the state reached
whenever an outcome other than the planned one happened.

The classical planner is pyperplan's greedy best-first search with the FF heuristic (a
relaxed plan's length), on a STRIPS task built here: negative preconditions and goals are
compiled into complement facts ("not p") kept in step by every operator that adds or deletes
p, and literals of static predicates (no rule changes them) are decided once at grounding.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np
from pyperplan.heuristics.relaxation import hFFHeuristic
from pyperplan.search import greedy_best_first_search
from pyperplan.task import Operator, Task

from nidrules import Action, Atom, Goal, Literal, RuleSet, State
from prada.planners import Plan, Planner
from prada.rewards import Reward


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


def _bind(literal: Literal, sub: dict[str, str]) -> tuple[Atom, bool]:
    atom = literal.atom
    return Atom(atom.predicate, tuple(sub.get(a, a) for a in atom.args)), literal.positive


def _assignments(variables: Sequence[str], objects: Sequence[str], static: list[Literal],
                 start: State, changing: frozenset[str]) -> Iterator[dict[str, str]]:
    """Assignments of distinct objects to ``variables`` under which every static literal
    holds in ``start`` (checked as soon as its variables are bound)."""
    checks: dict[int, list[Literal]] = {}
    for lit in static:
        last = max((variables.index(a) for a in lit.atom.args if a in variables), default=-1)
        checks.setdefault(last, []).append(lit)

    def holds(sub: dict[str, str], depth: int) -> bool:
        for lit in checks.get(depth, ()):
            atom, positive = _bind(lit, sub)
            if (atom in start.atoms) != positive:
                return False
        return True

    def extend(sub: dict[str, str], depth: int) -> Iterator[dict[str, str]]:
        if depth == len(variables):
            yield dict(sub)
            return
        used = set(sub.values())
        for o in objects:
            if o in used:
                continue
            sub[variables[depth]] = o
            if holds(sub, depth):
                yield from extend(sub, depth + 1)
            del sub[variables[depth]]

    if holds({}, -1):
        yield from extend({}, 0)


def all_outcome_operators(rules: RuleSet, start: State) -> list[Deterministic]:
    """Every outcome (of positive probability) of every rule, ground over the start's objects
    with the static literals decided; the default rule is left out (no applicable action)."""
    changing = rules.changing_predicates
    objects = sorted(start.objects)
    operators = []
    for rule in rules:
        literals = [i for i in rule.context if isinstance(i, Literal)]
        if len(literals) != len(rule.context) or rule.references:
            raise ValueError(f"the all-outcomes determinisation takes literal contexts without "
                             f"deictic references; {rule.action.name}'s rule has more")
        static = [lit for lit in literals if lit.atom.predicate not in changing]
        dynamic = [lit for lit in literals if lit.atom.predicate in changing]
        for sub in _assignments(rule.variables(), objects, static, start, changing):
            action = Action(rule.action.name, tuple(sub[a] for a in rule.action.args))
            pre = frozenset(atom if positive else Negated(atom)
                            for atom, positive in (_bind(lit, sub) for lit in dynamic))
            for outcome in rule.outcomes:
                if outcome.probability <= 0.0:
                    continue
                changes = [_bind(c, sub) for c in outcome.changes]
                operators.append(Deterministic(
                    action, pre, frozenset(a for a, positive in changes if positive),
                    frozenset(a for a, positive in changes if not positive)))
    return operators


def _goal_facts(goal: Goal) -> frozenset:
    items = [i for i in goal.items if isinstance(i, Literal)]
    if len(items) != len(goal.items) or goal.kind != "all":
        raise ValueError("the all-outcomes determinisation takes a conjunction of literals "
                         "as its goal")
    return frozenset(i.atom if i.positive else Negated(i.atom) for i in items)


class AllOutcomesReplanner(Planner):
    """FF-Replan's method over a rule set: the plan is kept while the world follows it, and
    made anew from the state reached when it does not (or when it is used up)."""

    name = "ff-replan"

    def __init__(self, rules: RuleSet, goal: Goal, start: State) -> None:
        self.operators = all_outcome_operators(rules, start)
        self.goal = _goal_facts(goal)
        self.complemented = {f.atom for op in self.operators for f in op.pre
                             if isinstance(f, Negated)} | {
                                 f.atom for f in self.goal if isinstance(f, Negated)}
        self._strips = [self._strips_operator(k, op) for k, op in enumerate(self.operators)]
        self._all_facts = set().union(*(o.preconditions | o.add_effects | o.del_effects
                                        for o in self._strips)) | self.goal
        self._queue: list[Deterministic] = []
        self._expected: frozenset[Atom] | None = None

    def _strips_operator(self, k: int, op: Deterministic) -> Operator:
        add = set(op.add) | {Negated(a) for a in op.delete if a in self.complemented}
        delete = set(op.delete) | {Negated(a) for a in op.add if a in self.complemented}
        return Operator(str(k), frozenset(op.pre), frozenset(add), frozenset(delete))

    def _facts(self, atoms: frozenset[Atom]) -> frozenset:
        return atoms | {Negated(a) for a in self.complemented if a not in atoms}

    def _replan(self, atoms: frozenset[Atom]) -> list[Deterministic] | None:
        now = self._facts(atoms)
        task = Task("determinised", self._all_facts | now, now, self.goal, self._strips)
        found = greedy_best_first_search(task, hFFHeuristic(task))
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
