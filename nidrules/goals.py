"""Goals: conjunctions of ground literals and comparisons that a planner tries to make true."""

from __future__ import annotations

from dataclasses import dataclass

from .logic import ContextItem, State
from .query import Query
from .signature import Signature


@dataclass(frozen=True)
class Goal:
    """A conjunction such as ``on(a, b), on(b, c), not inhand(a)``. A ``sum`` goal is
    rewarded for every item that holds (e.g. each object in its correct tray); either kind is
    reached when all its items hold."""

    items: tuple[ContextItem, ...]
    sum: bool = False

    def __post_init__(self) -> None:
        object.__setattr__(self, "items", tuple(self.items))
        free = sorted({v for i in self.items for v in i.variables()})
        if free:
            raise ValueError(f"goal literals must be ground; found variables {', '.join(free)}")

    def holds(self, state: State, signature: Signature) -> bool:
        return Query(self.items).count({}, signature.view(state), limit=1) == 1
