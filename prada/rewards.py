"""Rewards: a goal (a conjunction of ground literals) or a sum of ground literals, with a
discount. Each is evaluated on concrete states (the sampled-model planners and the world) and,
in expectation, on factored beliefs (PRADA)."""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass

import numpy as np

from nidrules import Comparison, Goal, Literal, Signature, State
from nidrules.diagnostics import Diagnostic, InputError
from nidrules.query import Query

from .ground import GroundModel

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
    def literals(self) -> tuple[Literal, ...]:
        """The ground literals the reward looks at."""

    def maximum(self) -> float:
        return 1.0

    def achieved(self, state: State, signature: Signature) -> bool:
        """Whether the state earns the maximal reward (the episode's success)."""
        return self(state, signature) >= self.maximum() - 1e-12

    def prepare(self, model: GroundModel) -> None:
        model.require_derived({lit.atom.predicate for lit in self.literals()})


def _check(items) -> tuple[Literal, ...]:
    for i in items:
        if isinstance(i, Comparison):
            raise ValueError("PRADA's rewards are literals; comparisons are not supported")
    return tuple(items)


def _literal_probabilities(model: GroundModel, ext: np.ndarray,
                           literals: tuple[Literal, ...]) -> np.ndarray:
    idx, sign = [], []
    for lit in literals:
        i = model.index.get(lit.atom)
        if i is None:
            raise ValueError(f"the reward mentions {lit.atom}, which is not an atom of the "
                             f"problem (objects: {', '.join(model.objects)})")
        idx.append(i)
        sign.append(lit.positive)
    vals = ext[:, idx]
    return np.where(np.array(sign), vals, 1.0 - vals)


@dataclass(frozen=True)
class GoalReward(Reward):
    """1 while every literal of the goal holds, else 0."""

    goal: Goal
    discount: float = DEFAULT_DISCOUNT

    def __post_init__(self) -> None:
        _check(self.goal.items)

    def literals(self):
        return tuple(self.goal.items)

    def __call__(self, state, signature):
        return 1.0 if self.goal.holds(state, signature) else 0.0

    def expected(self, model, ext):
        return _literal_probabilities(model, ext, self.literals()).prod(axis=1)


@dataclass(frozen=True)
class SumReward(Reward):
    """The number of literals that hold, e.g. objects in their correct trays."""

    items: tuple[Literal, ...]
    discount: float = DEFAULT_DISCOUNT

    def __post_init__(self) -> None:
        object.__setattr__(self, "items", _check(self.items))

    def literals(self):
        return self.items

    def maximum(self):
        return float(len(self.items))

    def __call__(self, state, signature):
        view = signature.view(state)
        return float(sum(Query((lit,)).count({}, view, 1) for lit in self.items))

    def expected(self, model, ext):
        return _literal_probabilities(model, ext, self.items).sum(axis=1)


def read_libprada_reward(text: str, path: str, signature: Signature | None,
                         discount: float = DEFAULT_DISCOUNT) -> GoalReward:
    """libPRADA 1.2 reward files: ``0`` and one literal (rewarded while it holds), or ``1``
    and literals, one per line or on one line (rewarded when all hold)."""
    from nidrules.libprada import _Reader

    reader = _Reader(text, path)
    lines = list(reader.lines())
    if not lines:
        raise InputError([Diagnostic(path, 0, 0, "the reward file is empty")])
    n, first = lines[0]
    words = first.split(None, 1)
    if words[0] not in ("0", "1"):
        raise InputError([reader.src.diagnostic(n, 1, f"expected the reward type 0 or 1, "
                                                      f"found '{words[0]}'")])
    rest = [(n, " " * (len(first) - len(words[1])) + words[1])] if len(words) > 1 else []
    items = []
    for k, line in rest + lines[1:]:
        items += [t.item for t in reader.literals(k, line, ground=True)]
    if words[0] == "0" and len(items) != 1:
        reader.error(n, 1, f"reward type 0 takes one literal, found {len(items)}")
    if not items:
        reader.error(n, 1, "the reward names no literal")
    if signature is not None:
        for item in items:
            decl = signature.symbol(item.atom.predicate)
            if decl is None:
                reader.error(n, 1, f"undeclared predicate {item.atom.predicate}")
    reader.raise_errors()
    return GoalReward(Goal(tuple(items)), discount)
