"""The pushed room: a push shows the joint of the object pushed."""

import numpy as np
import pytest

from symground.joints.articulation import fit
from worlds.articulated import RoomObject, RoomWorld


@pytest.fixture(scope="module")
def room():
    objects = [RoomObject("drawer", "drawer", (0.0, 0.0), (0.4, 0.3, 0.15), (0.0, 0.35), 1.5,
                          2.0),
               RoomObject("door", "door", (1.0, 0.0), (0.02, 0.5, 0.6), (0.0, 1.5), 0.3, 2.0),
               RoomObject("wall", "static", (2.0, 0.0), (0.4, 0.4, 0.4), mass=0.0)]
    with RoomWorld(objects) as world:
        yield world


@pytest.mark.parametrize("index, kind", [(0, "prismatic"), (1, "revolute"), (2, "rigid")])
def test_a_pushed_object_shows_its_joint(room, index, kind):
    kinds = set()
    for seed in range(6):
        room.reset()
        kinds.add(fit(room.push(index, np.random.default_rng(seed))).kind)
    # a push may fail to move a movable part (against its limit, or along no axis), but it
    # never shows the other joint type, and a wall never moves
    assert kind in kinds and kinds <= {kind, "rigid"}
