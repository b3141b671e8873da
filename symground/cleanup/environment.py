"""The pybullet cleanup world as an environment of :func:`nidrules.rollout.rollout`: the
symbolic actions run as motor primitives, and the state is seen through a perception."""

from __future__ import annotations

from dataclasses import dataclass

from nidrules import Action, State
from worlds import Scene
from worlds.hand import ManipulationWorld, PrimitiveResult

from .domain import execute, ground_actions
from .perception import Perception


@dataclass(frozen=True)
class Step:
    """One primitive in the physical world, with the scene and the hand before and after,
    and how the explorer chose it (:class:`nidrules.rollout.Decision`'s kind: the world
    does not know it, the rollout's caller fills it in)."""

    scene: Scene
    held: str | None
    action: Action
    result: PrimitiveResult
    next_scene: Scene
    next_held: str | None
    decision: str = "random"


class ManipulationEnvironment:
    """A :class:`ManipulationWorld` started from a scene and what the hand holds in it (or
    ``None``); every step returns its :class:`Step`. The symbolic state is observed through
    ``perception``; without one nothing is observed (random actions need no state)."""

    def __init__(self, world: ManipulationWorld, perception: Perception | None = None) -> None:
        self.world = world
        self.perception = perception
        self._actions: list[Action] = []
        self._scene: Scene | None = None
        self._held: str | None = None

    def reset(self, start: tuple[Scene, str | None]) -> None:
        scene, held = start
        self.world.build(scene, held)
        self._actions = ground_actions(scene.objects)
        self._scene, self._held = self.world.scene(), self.world.held_name

    def actions(self) -> list[Action]:
        return self._actions

    def step(self, action: Action) -> Step:
        scene, held = self._scene, self._held
        result = execute(self.world, action)
        self._scene, self._held = self.world.scene(), self.world.held_name
        return Step(scene, held, action, result, self._scene, self._held)

    def observe(self) -> State | None:
        if self.perception is None:
            return None
        return self.perception(self._scene, self._held).state
