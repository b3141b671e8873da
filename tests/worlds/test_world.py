"""The pybullet world reuses its bodies from one scene to the next and disconnects."""

import pybullet as pb

from tests.tabletop import BOX, BOX2, scene
from worlds import Pose, TabletopWorld


def test_world_reuses_bodies_and_disconnects():
    s1 = scene((BOX, Pose((0, 0, 0.0255))))
    s2 = scene((BOX, Pose((0.1, 0, 0.0255))))
    s3 = scene((BOX2, Pose((0, 0, 0.0205))))
    with TabletopWorld() as world:
        client = world.client
        world.build(s1)
        world.build(s2)
        assert world.builds == 1  # same objects: poses reset, nothing rebuilt
        world.build(s3)
        assert world.builds == 2
        for _ in range(50):
            world.build(s1)
            world.build(s3)
        assert pb.getNumBodies(physicsClientId=client) == 2  # table + one object
    assert not pb.isConnected(client)
