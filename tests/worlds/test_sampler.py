"""The feasibility sampler: accepted scenes are steady, pools do not depend on the number of
workers, impossible requests stop clearly, and each acceptance threshold separates scenes just
either side of it."""

import numpy as np
import pytest

from worlds import (
    AcceptanceTest,
    ObjectParams,
    ObjectSpec,
    PoolRequest,
    Pose,
    SamplingError,
    SamplingStats,
    Scene,
    Table,
    TabletopWorld,
    oracle,
    sample_pool,
    settle,
)


def test_accepted_scenes_are_steady_and_stats_add_up():
    request = PoolRequest(count=12, n_objects=5, seed=4)
    result = sample_pool(request)
    st = result.stats
    assert st.accepted == len(result.scenes) == 12
    assert st.proposals == (st.accepted + st.rejected_placement + st.rejected_penetration
                            + st.rejected_motion)
    test = AcceptanceTest()
    with TabletopWorld() as world:
        for s in result.scenes:
            again = settle(world, s, test, SamplingStats())
            assert again is not None  # a settled scene passes the test again


def test_pools_do_not_depend_on_the_number_of_workers():
    # 12 blocks: 4 chunks (one world each) with one worker, 8 with two; catches state
    # carried from one block to the next in a world that samples several
    request = PoolRequest(count=12, n_objects=3, seed=11, block=1)
    one = sample_pool(request, jobs=1).scenes
    two = sample_pool(request, jobs=2).scenes
    assert one == two
    other = sample_pool(PoolRequest(count=8, n_objects=3, seed=12, block=3)).scenes
    assert one != other


def test_impossible_request_stops_with_a_clear_error():
    big = ObjectParams(box_edge=(0.2, 0.25), ball_diameter=(0.2, 0.25),
                       cylinder_diameter=(0.2, 0.25), cylinder_height=(0.2, 0.25))
    request = PoolRequest(count=2, n_objects=40, seed=0, table=Table(0.5, 0.5), objects=big,
                          max_proposals=20)
    with pytest.raises(SamplingError) as info:
        sample_pool(request)
    message = str(info.value)
    assert "2 scenes of 40 objects on a 0.5 x 0.5 m table" in message
    assert "20 proposals" in message and "Got 0 of 2" in message


def test_naive_baseline_is_rarely_feasible_and_the_resting_one_often():
    smart = sample_pool(PoolRequest(count=5, n_objects=2, seed=1)).stats
    with pytest.raises(SamplingError):
        sample_pool(PoolRequest(count=1, n_objects=2, seed=1, method="naive",
                                max_proposals=200))
    assert smart.accepted / smart.proposals > 0.8
    resting = sample_pool(PoolRequest(count=20, n_objects=2, seed=1, method="resting"))
    for s in resting.scenes:  # every object stands on the table: nothing on anything
        assert all(p.position[2] < 0.1 for p in s.poses)
        assert not any(oracle.on(s, i, j) for i in range(2) for j in range(2))
    with pytest.raises(SamplingError, match="unknown sampling method"):
        sample_pool(PoolRequest(count=1, n_objects=1, method="magic"))


def _one_box(size: float, lift: float, tilt_deg: float = 0.0) -> Scene:
    """A box over the table's centre: its lowest point ``lift`` above the table (negative:
    into it), turned ``tilt_deg`` about x so that it rests on an edge."""
    from worlds import quaternions

    box = ObjectSpec("a", "box", (size,) * 3, mass=0.2)
    q = quaternions.about_axis("x", np.radians(tilt_deg))
    return Scene((box,), (Pose((0.0, 0.0, box.world_half_extents(q)[2] + lift), tuple(q)),))


@pytest.mark.parametrize("maximal_coordinates", [True, False])
@pytest.mark.parametrize("case, within, beyond, relaxed, counter", [
    # 1 mm penetration: 0.5 mm into the table passes, 1.5 mm is rejected before any physics
    ("penetration", _one_box(0.05, -0.0005), _one_box(0.05, -0.0015),
     AcceptanceTest(penetration_tolerance=0.002), "rejected_penetration"),
    # 2 mm displacement: a 1.5 mm drop passes, a 3 mm drop is rejected (it turns < 0.1 deg)
    ("displacement", _one_box(0.05, 0.0015), _one_box(0.05, 0.003),
     AcceptanceTest(max_displacement=0.004), "rejected_motion"),
    # 2 degrees: a 3 cm box falling flat from 1.5 deg passes, from 3 deg is rejected (it
    # moves about 1.2 mm, below the displacement threshold)
    ("rotation", _one_box(0.03, 0.0001, 1.5), _one_box(0.03, 0.0001, 3.0),
     AcceptanceTest(max_rotation_deg=4.0), "rejected_motion"),
])
def test_each_acceptance_threshold_separates_scenes_just_either_side(
        maximal_coordinates, case, within, beyond, relaxed, counter):
    """Catches a threshold that is ignored, compared the wrong way or in the wrong unit
    (radians for degrees, cm for m), and a check on the wrong quantity: the scene beyond
    the default threshold is accepted once only that threshold is relaxed."""
    default = AcceptanceTest()
    with TabletopWorld(maximal_coordinates=maximal_coordinates) as world:
        assert settle(world, within, default, SamplingStats()) is not None, case
        stats = SamplingStats()
        assert settle(world, beyond, default, stats) is None, case
        assert getattr(stats, counter) == 1
        assert settle(world, beyond, relaxed, SamplingStats()) is not None, case


@pytest.mark.parametrize("maximal_coordinates", [True, False])
def test_the_final_speed_threshold_separates_a_slow_from_a_fast_fall(maximal_coordinates):
    """0.1 m/s at the end of the horizon: a box falling from 5 cm is at 0.08 m/s after two
    steps (accepted by a two-step horizon with the displacement relaxed) and at 0.25 m/s
    after six (rejected); catches a speed check that is skipped or reads positions."""
    falling = _one_box(0.05, 0.05)
    test = {steps: AcceptanceTest(settle_steps=steps, check_every=steps, max_displacement=0.1)
            for steps in (2, 6)}
    with TabletopWorld(maximal_coordinates=maximal_coordinates) as world:
        assert settle(world, falling, test[2], SamplingStats()) is not None
        stats = SamplingStats()
        assert settle(world, falling, test[6], stats) is None
        assert stats.rejected_motion == 1
