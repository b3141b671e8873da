"""What every planner shares: the :class:`Planner` interface, the :class:`Plan` it returns
(the action to take, or none and why), and the rule that a plan is taken only when it earns
more than doing nothing."""

from __future__ import annotations

import time
from abc import ABC, abstractmethod
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from nidrules import Action, Atom, State

from .rewards import Reward

Start = State | Mapping[Atom, float]


@dataclass
class Plan:
    """Actions to take (none when nothing earns reward, with the ``reason``) and their
    value; ``baseline`` is the value of doing nothing, and ``waits`` says that no action was
    taken because none earned more than that (not because none applies)."""

    actions: list[Action]
    value: float
    seconds: float = 0.0
    reason: str | None = None
    baseline: float = 0.0
    waits: bool = False

    @property
    def action(self) -> Action | None:
        return self.actions[0] if self.actions else None



DEFAULT_THRESHOLD = 0.0


def decide(actions: list[Action], value: float, baseline: float, threshold: float,
           t0: float, what: str) -> Plan:
    """The plan, or no plan when it earns no more than doing nothing."""
    seconds = time.perf_counter() - t0
    if not actions:
        return Plan([], baseline, seconds, f"no action applies ({what})", baseline)
    if value <= baseline + threshold + 1e-12:
        return Plan([], value, seconds,
                    f"no {what} earns more reward than doing nothing (best value {value:.6g}, "
                    f"doing nothing {baseline:.6g}, threshold {threshold:g})", baseline,
                    waits=True)
    return Plan(actions, value, seconds, None, baseline)


def do_nothing_value(start_reward: float, discount: float, horizon: int) -> float:
    """The value of keeping the start state for the horizon."""
    return start_reward * sum(discount**t for t in range(horizon + 1))


class Planner(ABC):
    """A planner: ``plan(start, reward, rng, previous)`` returns the plan to follow now."""

    name = "planner"

    @abstractmethod
    def plan(self, start: Start, reward: Reward, rng: np.random.Generator,
             previous: Plan | None = None) -> Plan:
        """A plan from ``start`` (a state, or marginals of ground atoms)."""
