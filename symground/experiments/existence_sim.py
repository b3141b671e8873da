"""The pybullet room of Sec. 6.1.6 as a world of the existence experiment: a push becomes an
:class:`~symground.joints.existence.Observation` by fitting its trajectory."""

from __future__ import annotations

import numpy as np

from worlds.articulated import TIME_STEP, RoomWorld, random_room

from ..joints.articulation import fit, friction_and_limit
from ..joints.existence import PRISMATIC, ROTATIONAL, STATIC, Observation


class SimulatedRoom:
    """A random room (2 drawers, 2 doors, 2 static boxes, 1 free box). Before every push the
    room is set back to its start, joints in the middle of their range, so that every push
    can move what is movable (the thesis's assumption)."""

    def __init__(self, seed: np.random.SeedSequence, sensor_noise: float = 0.0) -> None:
        layout_seed, world_seed = seed.spawn(2)
        self.objects = random_room(np.random.default_rng(layout_seed))
        self.world = RoomWorld(self.objects, np.random.default_rng(world_seed),
                               sensor_noise=sensor_noise)

    def __len__(self) -> int:
        return len(self.objects)

    def movable(self) -> np.ndarray:
        return np.array([o.movable for o in self.objects])

    def reset(self) -> None:
        self.world.reset()

    def push(self, i: int, rng: np.random.Generator) -> Observation:
        self.world.reset()
        return observe(self.world.push(i, rng), self.world)

    def close(self) -> None:
        self.world.close()


def observe(trajectory: np.ndarray, world: RoomWorld) -> Observation:
    """The type and parameters a trajectory shows: rigid is static; otherwise the limit the
    motion ran into (lower if it went backwards, upper if forwards; the other unseen) and the
    friction."""
    f = fit(trajectory)
    if f.kind == "rigid":
        return Observation(STATIC)
    push_steps = int(world.push_seconds / TIME_STEP)
    friction, limit = friction_and_limit(f.coordinate, TIME_STEP, push_steps)
    parameters = np.full(3, np.nan)
    parameters[2] = friction
    if limit is not None:
        parameters[0 if limit < 0 else 1] = limit
    return Observation(PRISMATIC if f.kind == "prismatic" else ROTATIONAL, parameters)
