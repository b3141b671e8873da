"""Transitions and trajectories: the experience the rule learner reads."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

from .logic import Action, State
from .signature import Signature


@dataclass(frozen=True)
class Transition:
    """One step of experience: (s, a, s')."""

    state: State
    action: Action
    next_state: State


@dataclass(frozen=True)
class Trajectory:
    """States and the actions between them: ``len(states) == len(actions) + 1``."""

    states: tuple[State, ...]
    actions: tuple[Action, ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "states", tuple(self.states))
        object.__setattr__(self, "actions", tuple(self.actions))
        if len(self.states) != len(self.actions) + 1:
            raise ValueError(f"a trajectory with {len(self.actions)} actions needs "
                             f"{len(self.actions) + 1} states, got {len(self.states)}")

    def transitions(self) -> Iterator[Transition]:
        for i, action in enumerate(self.actions):
            yield Transition(self.states[i], action, self.states[i + 1])

    @property
    def objects(self) -> frozenset[str]:
        return frozenset().union(*(s.objects for s in self.states))


@dataclass(frozen=True)
class Dataset:
    """Trajectories of experience in one signature."""

    trajectories: tuple[Trajectory, ...]
    signature: Signature

    def __post_init__(self) -> None:
        object.__setattr__(self, "trajectories", tuple(self.trajectories))

    def transitions(self) -> list[Transition]:
        return [t for traj in self.trajectories for t in traj.transitions()]

    def __len__(self) -> int:
        return sum(len(t.actions) for t in self.trajectories)
