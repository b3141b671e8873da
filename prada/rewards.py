"""Rewards: libPRADA 1.2's reward types, from our goals (:mod:`nidrules.goals`), with a
discount. Each is evaluated on concrete states (the sampled-model planners and the world) and,
in expectation, on factored beliefs (PRADA), as libPRADA evaluates them:

* :class:`GoalReward` -- literals: ``all`` (the product of their probabilities), ``sum``
  (the sum) or ``any`` (the largest probability, libPRADA's one-of-a-literal-list);
* :class:`MaximizeReward` -- a function's (expected) value;
* :class:`AvoidReward` -- 1 minus the probability of being in one of the undesired states;
* :class:`ProductReward` -- the product of several rewards (libPRADA's conjunction).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from cliargs import ConfigError
from nidrules import AvoidGoal, Comparison, Goal, Literal, MaximizeGoal, Signature, State
from nidrules.goals import AnyGoal

from .ground import GroundingError, GroundModel

DEFAULT_DISCOUNT = 0.95


class Reward(ABC):
    discount: float

    @abstractmethod
    def __call__(self, state: State, signature: Signature) -> float:
        """The reward of a concrete state."""

    @abstractmethod
    def expected(self, model: GroundModel, ext: np.ndarray) -> np.ndarray:
        """(N,) expected reward of N factored beliefs (extended marginals)."""

    @abstractmethod
    def symbols(self) -> set[str]:
        """The symbols the reward looks at (the model grounds the derived ones)."""

    @abstractmethod
    def maximum(self) -> float:
        """The largest reward (``inf`` when there is no known bound)."""

    def literals(self) -> tuple[Literal, ...]:
        """The ground literals the reward looks at."""
        return ()

    def targets(self, model: GroundModel) -> list[tuple[int, bool | None]] | None:
        """The model's columns the reward looks at, with the value it wants (``None``: either
        may pay), for the regression of :mod:`prada.relevance`; ``None`` when it may look
        at any atom."""
        return None

    def achieved(self, state: State, signature: Signature) -> bool:
        """Whether the state earns the maximal reward (the episode's success)."""
        return self(state, signature) >= self.maximum() - 1e-12

    def prepare(self, model: GroundModel) -> None:
        model.require_derived(self.symbols())


def _column(model: GroundModel, lit: Literal) -> int:
    i = model.index.get(lit.atom)
    if i is None:
        raise GroundingError(f"the reward mentions {lit.atom}, which is not an atom of the "
                             f"problem (objects: {', '.join(model.objects)})")
    return i


@dataclass(frozen=True, init=False)
class GoalReward(Reward):
    """Literals rewarded while all hold, per literal that holds (``sum``) or while one holds
    (``any``)."""

    goal: Goal
    discount: float

    def __init__(self, goal: Goal, discount: float = DEFAULT_DISCOUNT) -> None:
        for i in goal.items:
            if isinstance(i, Comparison):
                raise ConfigError("PRADA's literal rewards take literals; to reward a function "
                                 "value, maximize it (goal maximize: ...)")
        object.__setattr__(self, "goal", goal)
        object.__setattr__(self, "discount", discount)

    @property
    def items(self) -> tuple[Literal, ...]:
        return self.goal.items

    def literals(self):
        return self.goal.items

    def symbols(self):
        return {lit.atom.predicate for lit in self.goal.items}

    def targets(self, model):
        return [(_column(model, lit), lit.positive) for lit in self.goal.items]

    def maximum(self):
        return self.goal.maximum()

    def __call__(self, state, signature):
        return self.goal.value(state, signature)

    def expected(self, model, ext):
        idx = [_column(model, lit) for lit in self.goal.items]
        vals = ext[:, idx]
        p = np.where(np.array([lit.positive for lit in self.goal.items]), vals, 1.0 - vals)
        if self.goal.kind == "sum":
            return p.sum(axis=1)
        if self.goal.kind == "any":
            return p.max(axis=1) if p.shape[1] else np.zeros(len(ext))
        return p.prod(axis=1)


class SumReward(GoalReward):
    """The number of literals that hold, e.g. objects in their correct trays."""

    def __init__(self, items: Sequence[Literal], discount: float = DEFAULT_DISCOUNT) -> None:
        super().__init__(Goal(tuple(items), "sum"), discount)


@dataclass(frozen=True)
class MaximizeReward(Reward):
    """A function's value, e.g. ``sum_height()`` for a high tower; its expectation on
    beliefs."""

    goal: MaximizeGoal
    discount: float = DEFAULT_DISCOUNT

    def symbols(self):
        return {self.goal.function.predicate}

    def targets(self, model):
        column, _ = model.value_column(self.goal.function)
        return [(column, None)]

    def maximum(self):
        return self.goal.maximum()

    def __call__(self, state, signature):
        return self.goal.value(state, signature)

    def expected(self, model, ext):
        column, coefficient = model.value_column(self.goal.function)
        return ext[:, column] * coefficient


@dataclass(frozen=True)
class AvoidReward(Reward):
    """1 unless the state is one of the undesired ones; on beliefs, 1 minus the probability
    of each undesired state (its primitive atoms as they are there, the others false)."""

    goal: AvoidGoal
    discount: float = DEFAULT_DISCOUNT

    def symbols(self):
        return set()

    def maximum(self):
        return 1.0

    def __call__(self, state, signature):
        return self.goal.value(state, signature)

    def expected(self, model, ext):
        P = ext[:, :model.n_primitive]
        out = np.ones(len(ext))
        for s in self.goal.states:
            if dict(s.functions) != model.functions:
                continue  # function values are static: this state cannot come about
            true = np.zeros(model.n_primitive, dtype=bool)
            for atom in s.atoms:
                i = model.index.get(atom)
                if i is None or i >= model.n_primitive:
                    break
                true[i] = True
            else:
                out -= np.where(true, P, 1.0 - P).prod(axis=1)
        return out


@dataclass(frozen=True)
class ProductReward(Reward):
    """The product of several rewards (libPRADA's conjunction of rewards)."""

    parts: tuple[Reward, ...]
    discount: float = DEFAULT_DISCOUNT

    def symbols(self):
        return set().union(*(p.symbols() for p in self.parts))

    def literals(self):
        return tuple(lit for p in self.parts for lit in p.literals())

    def targets(self, model):
        parts = [p.targets(model) for p in self.parts]
        return None if None in parts else [t for part in parts for t in part]

    def maximum(self):
        return float(np.prod([p.maximum() for p in self.parts]))

    def __call__(self, state, signature):
        return float(np.prod([p(state, signature) for p in self.parts]))

    def expected(self, model, ext):
        out = np.ones(len(ext))
        for p in self.parts:
            out *= p.expected(model, ext)
        return out


def reward_for(goals: AnyGoal | Sequence[AnyGoal], discount: float = DEFAULT_DISCOUNT) -> Reward:
    """The reward of one goal, or the product of several."""
    goals = [goals] if isinstance(goals, Goal | MaximizeGoal | AvoidGoal) else list(goals)
    if not goals:
        raise ConfigError("no goal to reward")
    parts = [_single(g, discount) for g in goals]
    return parts[0] if len(parts) == 1 else ProductReward(tuple(parts), discount)


def _single(goal: AnyGoal, discount: float) -> Reward:
    if isinstance(goal, MaximizeGoal):
        return MaximizeReward(goal, discount)
    if isinstance(goal, AvoidGoal):
        return AvoidReward(goal, discount)
    return GoalReward(goal, discount)
