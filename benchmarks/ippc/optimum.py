"""The physical limit of success on a problem: the highest probability of reaching the goal
within the step limit, over every policy, by finite-horizon value iteration over the states
reachable from the start, with the rule set's exact semantics over its ground rules
(:mod:`.grounding`; states as bit masks over the atoms the rules read or change, so that
millions of states fit).

An action whose precondition fails is covered by the default rule and is not applicable (the
competition's server refuses it); a goal state is absorbing; a state with no applicable
action is a dead end. The value after ``t`` backups is the probability of reaching the goal
within ``t`` steps (Bellman's optimality equation for the reachability objective).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import sparse

from nidrules import Action, Atom, Goal, Literal, RuleSet, State

from .grounding import ground_rules


class StateSpaceTooLarge(Exception):
    """More reachable states than the bound: value iteration does not fit."""


@dataclass(frozen=True)
class ReachableModel:
    """The reachable part of a problem's MDP: ``states`` as bit masks over ``atoms`` (the
    atoms some ground rule reads or changes; 0 the start), whether each is a goal, and the
    sparse transition matrix whose rows are the applicable (state, action) pairs
    (``row_state`` names each row's state; rows grouped by state)."""

    atoms: list[Atom]
    states: list[int]
    goal: np.ndarray
    transitions: sparse.csr_matrix
    row_state: np.ndarray
    row_action: list[Action]

    def holds(self, state: int, atom: Atom) -> bool:
        return bool(state >> self.atoms.index(atom) & 1)


@dataclass(frozen=True)
class _Masks:
    """A ground rule as bit masks: the precondition's true and false atoms, and per outcome
    its probability with the atoms it adds and deletes."""

    action: int
    true: int
    false: int
    outcomes: tuple[tuple[float, int, int], ...]


def _goal_masks(goal: Goal, start: State, bit: dict[Atom, int]) -> tuple[int, int] | None:
    """The goal's (true, false) masks; ``None`` when one of its static literals fails."""
    if goal.kind != "all" or not all(isinstance(i, Literal) for i in goal.items):
        raise ValueError("the optimum takes a conjunction of literals as its goal")
    true = false = 0
    for lit in goal.items:
        if lit.atom not in bit:  # no rule changes it: decided by the start
            if (lit.atom in start.atoms) != lit.positive:
                return None
        elif lit.positive:
            true |= bit[lit.atom]
        else:
            false |= bit[lit.atom]
    return true, false


def reachable_model(rules: RuleSet, start: State, goal: Goal,
                    max_states: int) -> ReachableModel:
    """Breadth-first over the applicable actions' outcomes from ``start``; at most
    ``max_states`` states (else :class:`StateSpaceTooLarge`)."""
    ground = ground_rules(rules, start)
    atoms = sorted({a for g in ground for a, _ in g.pre}
                   | {a for g in ground for _, add, dele in g.outcomes for a in add | dele},
                   key=repr)
    bit = {a: 1 << k for k, a in enumerate(atoms)}
    actions = list(dict.fromkeys(g.action for g in ground))
    number = {a: k for k, a in enumerate(actions)}
    masks = [_Masks(number[g.action],
                    sum(bit[a] for a, positive in g.pre if positive),
                    sum(bit[a] for a, positive in g.pre if not positive),
                    tuple((p, sum(bit[a] for a in add), sum(bit[a] for a in dele))
                          for p, add, dele in g.outcomes if p > 0.0)) for g in ground]
    wanted = _goal_masks(goal, start, bit)
    first = sum(bit[a] for a in start.atoms if a in bit)
    index, states = {first: 0}, [first]

    def is_goal(s: int) -> bool:
        return wanted is not None and s & wanted[0] == wanted[0] and not s & wanted[1]

    goal_flags = [is_goal(first)]
    rows, cols, probs, row_state, row_action = [], [], [], [], []
    k = 0
    while k < len(states):
        s = states[k]
        if not goal_flags[k]:
            covering: dict[int, list[_Masks]] = {}
            for m in masks:
                if s & m.true == m.true and not s & m.false:
                    covering.setdefault(m.action, []).append(m)
            for a, found in covering.items():
                if len(found) != 1:  # two rules cover it: the default rule, a no-op
                    continue
                row = len(row_state)
                row_state.append(k)
                row_action.append(actions[a])
                outcomes = found[0].outcomes
                stay = 1.0 - sum(p for p, _, _ in outcomes)  # the noise outcome keeps it
                for p, add, dele in (*outcomes, (stay, 0, 0)):
                    if p <= 1e-12:
                        continue
                    t = (s & ~dele) | add
                    j = index.get(t)
                    if j is None:
                        if len(states) >= max_states:
                            raise StateSpaceTooLarge(f"more than {max_states} reachable states")
                        j = index[t] = len(states)
                        states.append(t)
                        goal_flags.append(is_goal(t))
                    rows.append(row)
                    cols.append(j)
                    probs.append(p)
        k += 1
    matrix = sparse.csr_matrix((probs, (rows, cols)), shape=(len(row_state), len(states)))
    return ReachableModel(atoms, states, np.array(goal_flags, dtype=bool), matrix,
                          np.array(row_state, dtype=np.int64), row_action)


def goal_probability(model: ReachableModel, steps: int) -> np.ndarray:
    """Per reachable state, the highest probability of reaching the goal within ``steps``
    steps: ``steps`` backups V_t(s) = max_a sum_s' P(s' | s, a) V_{t-1}(s'), V_0 = [s is a
    goal], goal states held at 1."""
    value = model.goal.astype(float)
    if not len(model.row_state):
        return value
    starts = np.flatnonzero(np.r_[True, np.diff(model.row_state) != 0])  # each state's rows
    acting = model.row_state[starts]
    for _ in range(steps):
        q = model.transitions @ value
        best = np.maximum.reduceat(q, starts)
        value = model.goal.astype(float)
        value[acting] = np.maximum(value[acting], best)
    return value


@dataclass(frozen=True)
class Optimum:
    """The optimum's success probability from the start (``None`` where the reachable states
    do not fit, ``reason`` saying so) and how many states it took."""

    success: float | None
    states: int | None
    reason: str | None = None


def optimum(rules: RuleSet, start: State, goal: Goal, steps: int, max_states: int) -> Optimum:
    """The highest probability of reaching the goal from ``start`` within ``steps`` steps."""
    try:
        model = reachable_model(rules, start, goal, max_states)
    except StateSpaceTooLarge as e:
        return Optimum(None, None, str(e))
    return Optimum(float(goal_probability(model, steps)[0]), len(model.states))
