"""The simulated hand's primitives change the physical scene as documented."""

from dataclasses import replace

import numpy as np
import pytest

from tests.manipulation import BALL, BOX, TRAY
from worlds import ObjectSpec, Pose, Scene
from worlds.cleanup import BLUE_TRAY
from worlds.hand import HandParams, ManipulationWorld, grip_width
from worlds.oracle import inside, on
from worlds.sampler import wait_until_settled

TOP = ObjectSpec("t", "box", (0.04, 0.04, 0.04), mass=0.05)
WIDE = ObjectSpec("w", "box", (0.12, 0.12, 0.03), mass=0.2)


def world_with(*placed, seed=0, **params):
    world = ManipulationWorld(np.random.default_rng(seed), replace(HandParams(), **params))
    world.build(Scene(tuple(o for o, _ in placed), tuple(Pose(p) for _, p in placed)))
    wait_until_settled(world)
    return world


def position(world, name):
    return np.asarray(world.scene().poses[world.index(name)].position)


def test_a_grasped_object_moves_with_the_hand_and_lands_where_it_is_released():
    # catches grasps that do not attach (the box stays), releases that keep it in the hand,
    # and a hand that opens elsewhere than asked
    with world_with((BOX, (-0.2, 0.0, 0.0251)), slip_probability=0.0) as world:
        grasp = world.close_hand_around("b")
        assert grasp.success and world.held_name == "b"
        lifted = position(world, "b")
        assert lifted[2] > 0.15  # carried at the travel height
        release = world.open_hand_at((0.15, 0.1))
        assert release.success and release.settled and world.held is None
        landed = position(world, "b")
        assert np.linalg.norm(landed[:2] - [0.15, 0.1]) < 0.04  # release noise 1 cm
        assert landed[2] == pytest.approx(0.025, abs=0.003)  # resting on the table


def test_a_ball_released_over_a_tray_ends_inside_it_in_most_trials():
    # catches a release position off the tray or a drop from too high
    inside_count = 0
    for seed in range(8):
        with world_with((BALL, (0.25, 0.25, 0.0251)), (TRAY, (-0.1, 0.0, 0.025)),
                        seed=seed) as world:
            for _ in range(3):  # balls may slip: grasp again
                if world.close_hand_around("o").success:
                    break
            assert world.held_name == "o"
            world.open_hand_over(BLUE_TRAY)
            inside_count += inside(world.scene(), 0, 1)
    assert inside_count >= 6


def test_a_failed_grasp_leaves_the_object_where_it_was():
    # a box under another one: the palm touches the top box first (geometry)
    with world_with((BOX, (0.0, 0.0, 0.0251)), (TOP, (0.0, 0.0, 0.0705))) as world:
        before = position(world, "b")
        result = world.close_hand_around("b")
        assert not result.success and result.reason == "the palm did not reach it"
        assert world.held is None
        assert np.linalg.norm(position(world, "b") - before) < 0.005
        assert on(world.scene(), 1, 0)  # the top box still stands on it
    # a slip (noise parameter 1): the object stays on the table, the hand is empty
    with world_with((BALL, (0.1, 0.0, 0.0251)), slip_probability=1.0) as world:
        before = position(world, "o")
        result = world.close_hand_around("o")
        assert not result.success and result.reason == "it slipped" and world.held is None
        assert np.linalg.norm(position(world, "o") - before) < 0.02
    # too wide for the hand
    with world_with((WIDE, (0.1, 0.0, 0.0151))) as world:
        result = world.close_hand_around("w")
        assert not result.success and result.reason == "too wide for the hand"


def test_primitives_that_cannot_act_do_nothing():
    with world_with((BOX, (0.0, 0.0, 0.0251)), (TRAY, (0.2, 0.2, 0.025)),
                    slip_probability=0.0) as world:
        before = world.scene()
        assert world.open_hand_over(BLUE_TRAY).reason == "the hand is empty"
        assert world.close_hand_around(BLUE_TRAY).reason == "fixtures cannot be grasped"
        assert world.close_hand_around("b").success
        assert world.close_hand_around("b").reason == "the hand is not empty"
        assert world.open_hand_over("b").reason == "it is in the hand"
        with pytest.raises(KeyError, match="no object 'x'"):
            world.close_hand_around("x")
        world.build(before)  # rebuilding empties the hand
        assert world.held is None


def test_grip_width_is_the_narrow_side_of_the_horizontal_axes():
    box = ObjectSpec("x", "box", (0.1, 0.04, 0.07))
    assert grip_width(box, (0, 0, 0, 1)) == pytest.approx(0.04)
    lying = (np.sin(np.pi / 4), 0, 0, np.cos(np.pi / 4))  # local y points up
    assert grip_width(box, lying) == pytest.approx(0.07)
    assert grip_width(BALL, (0, 0, 0, 1)) == pytest.approx(0.05)


def test_primitives_are_deterministic_for_a_seed():
    def run(seed):
        with world_with((BALL, (-0.2, 0.1, 0.0251)), (TRAY, (0.15, -0.1, 0.025)),
                        seed=seed) as world:
            world.close_hand_around("o")
            world.open_hand_over(BLUE_TRAY)
            return position(world, "o")
    assert np.array_equal(run(3), run(3))
    assert not np.array_equal(run(3), run(4))  # the release noise differs


def test_a_second_box_released_over_a_tray_lands_inside_beside_the_first():
    """Both boxes come from the same side, so the corner of the empty tray nearest the hand is
    the same for both. Catches a release that ignores what is already in the tray (or aims at
    its centre): the second box then lands on the first and sticks out (not inside)."""
    second = ObjectSpec("c", "box", (0.06, 0.06, 0.06), mass=0.1)
    first = ObjectSpec("b", "box", (0.06, 0.06, 0.06), mass=0.1)
    landed_inside = 0
    for seed in range(4):
        with world_with((first, (0.2, 0.2, 0.0301)), (second, (0.25, 0.05, 0.0301)),
                        (TRAY, (-0.1, -0.1, 0.025)), seed=seed, slip_probability=0.0) as world:
            assert world.close_hand_around("b").success
            world.open_hand_over(BLUE_TRAY)
            assert inside(world.scene(), 0, 2)
            assert world.close_hand_around("c").success
            aim = world.release_point(BLUE_TRAY)
            assert np.linalg.norm(aim - position(world, "b")[:2]) > 0.08  # away from it
            world.open_hand_over(BLUE_TRAY)
            scene = world.scene()
            assert not on(scene, 1, 0)
            landed_inside += inside(scene, 0, 2) and inside(scene, 1, 2)
            with pytest.raises(ValueError, match="not a tray"):
                world.release_point("b")
    assert landed_inside >= 3


def test_a_scene_can_start_with_an_object_in_the_hand():
    """Catches a start that says the hand holds an object but leaves it on the table (or
    drops it): the held object hangs under the palm, moves with the hand, and is released
    where the hand opens."""
    scene = Scene((BOX, TRAY), (Pose((0.25, 0.25, 0.0251)), Pose((-0.1, 0.0, 0.025))))
    with ManipulationWorld(np.random.default_rng(0)) as world:
        world.build(scene, held="b")
        assert world.held_name == "b"
        wait_until_settled(world)
        assert position(world, "b")[2] > 0.15 and world.held_name == "b"
        world.open_hand_over(BLUE_TRAY)
        assert world.held is None and inside(world.scene(), 0, 1)
        world.build(scene)  # a plain build empties the hand again
        assert world.held is None and position(world, "b")[2] < 0.03
        with pytest.raises(ValueError, match="fixtures cannot be grasped"):
            world.build(scene, held=BLUE_TRAY)


def test_a_watcher_sees_the_hand_travel():
    """Catches a film that only sees the ends of a primitive: the watcher is called every
    ``every`` physics steps, and sees the hand between its start and its goal."""
    seen = []
    with world_with((BOX, (0.25, 0.25, 0.0251)), slip_probability=0.0) as world:
        world.watch(lambda w: seen.append(np.array(w._hand_position())), every=24)
        result = world.close_hand_around("b")
        world.watch(None)
        world.open_hand_at((-0.2, -0.2))
    assert len(seen) == result.physics_steps // 24
    xy = np.array([p[:2] for p in seen])
    # on its way from the rest position (0, 0) to the box at (0.25, 0.25)
    assert np.any((np.linalg.norm(xy, axis=1) > 0.05) & (np.linalg.norm(xy - 0.25, axis=1)
                                                         > 0.05))
    assert len(seen) == result.physics_steps // 24  # stopped watching
