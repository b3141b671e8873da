"""The physical limit of success on a problem: the highest probability of reaching the goal
within the step limit, over every policy, by finite-horizon value iteration over the states
reachable from the start, with the rule set's exact semantics (``RuleSet.successors``).

An action whose precondition fails is covered by the default rule and is not applicable (the
competition's server refuses it); a goal state is absorbing; a state with no applicable
action is a dead end. The value after ``t`` backups is the probability of reaching the goal
within ``t`` steps (Bellman's optimality equation for the reachability objective).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy import sparse

from nidrules import Action, RuleSet, State


class StateSpaceTooLarge(Exception):
    """More reachable states than the bound: value iteration does not fit."""


@dataclass(frozen=True)
class ReachableModel:
    """The reachable part of a problem's MDP: ``states`` (0 the start), whether each is a
    goal, and the sparse transition matrix whose rows are the applicable (state, action)
    pairs (``row_state`` names each row's state, rows grouped by state)."""

    states: list[State]
    goal: np.ndarray
    transitions: sparse.csr_matrix
    row_state: np.ndarray
    row_action: list[Action]


def reachable_model(rules: RuleSet, start: State, is_goal: Callable[[State], bool],
                    max_states: int) -> ReachableModel:
    """Breadth-first over the applicable actions' outcomes from ``start``; at most
    ``max_states`` states (else :class:`StateSpaceTooLarge`)."""
    actions = rules.ground_actions(start)
    index = {start.atoms: 0}
    states, goal = [start], [is_goal(start)]
    rows, cols, probs, row_state, row_action = [], [], [], [], []
    k = 0
    while k < len(states):
        state = states[k]
        if not goal[k]:
            for action in actions:
                dist = rules.successors(state, action)
                if dist.rule.is_default:  # the precondition fails: not applicable
                    continue
                row = len(row_state)
                row_state.append(k)
                row_action.append(action)
                stay = 1.0 - sum(p for _, p in dist.outcomes)  # the noise outcome keeps it
                for successor, p in (*dist.outcomes, (state, stay)):
                    if p <= 0.0:
                        continue
                    j = index.get(successor.atoms)
                    if j is None:
                        if len(states) >= max_states:
                            raise StateSpaceTooLarge(f"more than {max_states} reachable states")
                        j = index[successor.atoms] = len(states)
                        states.append(successor)
                        goal.append(is_goal(successor))
                    rows.append(row)
                    cols.append(j)
                    probs.append(p)
        k += 1
    matrix = sparse.csr_matrix((probs, (rows, cols)), shape=(len(row_state), len(states)))
    return ReachableModel(states, np.array(goal, dtype=bool), matrix,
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


def optimum(rules: RuleSet, start: State, is_goal: Callable[[State], bool], steps: int,
            max_states: int) -> Optimum:
    """The highest probability of reaching the goal from ``start`` within ``steps`` steps."""
    try:
        model = reachable_model(rules, start, is_goal, max_states)
    except StateSpaceTooLarge as e:
        return Optimum(None, None, str(e))
    return Optimum(float(goal_probability(model, steps)[0]), len(model.states))
