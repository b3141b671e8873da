"""The oracle's predicates, computed from geometry."""

from scipy.spatial.transform import Rotation

from tests.tabletop import BOX, BOX2, scene
from worlds import (
    ObjectParams,
    ObjectSpec,
    PoolRequest,
    Pose,
    TabletopWorld,
    Tolerances,
    label,
    oracle,
    positive_rates,
    sample_pool,
)


def test_oracle_on_upright_close_inside():
    z = 0.025
    stacked = scene((BOX, Pose((0, 0, 0.04 + z))), (BOX2, Pose((0, 0, 0.02))))
    assert oracle.on(stacked, 0, 1) and not oracle.on(stacked, 1, 0)
    shifted = scene((BOX, Pose((0.045, 0, 0.04 + z))), (BOX2, Pose((0, 0, 0.02))))
    assert not oracle.on(shifted, 0, 1, Tolerances(on_xy=0.04))
    lying = Rotation.from_euler("x", 90, degrees=True).as_quat()
    cyl = ObjectSpec("c", "cylinder", (0.04, 0.04, 0.1))
    ball = ObjectSpec("d", "ball", (0.05, 0.05, 0.05))
    s = scene((cyl, Pose((0, 0, 0.05))), (ObjectSpec("e", "cylinder", (0.04, 0.04, 0.1)),
                                          Pose((0.2, 0, 0.02), tuple(lying))),
              (ball, Pose((-0.2, 0, 0.025))))
    assert oracle.upright(s, 0) and not oracle.upright(s, 1) and not oracle.upright(s, 2)
    near = scene((BOX, Pose((0, 0, z))), (ObjectSpec("b", "box", (0.05,) * 3),
                                          Pose((0.06, 0, z))))
    far = scene((BOX, Pose((0, 0, z))), (ObjectSpec("b", "box", (0.05,) * 3),
                                         Pose((0.2, 0, z))))
    with TabletopWorld() as world:
        assert label(world, near, "close")[("a", "b")]
        assert not label(world, far, "close")[("a", "b")]
    tray = ObjectSpec("t", "tray", (0.18, 0.18, 0.05), mass=0.0)
    held = scene((BOX, Pose((0.02, 0.0, 0.01 + z))), (tray, Pose((0, 0, 0.025))))
    out = scene((BOX, Pose((0.3, 0.0, z))), (tray, Pose((0, 0, 0.025))))
    assert oracle.inside(held, 0, 1) and not oracle.inside(out, 0, 1)
    assert not oracle.inside(held, 1, 0)


def test_every_predicate_has_positives_and_negatives():
    pool = sample_pool(PoolRequest(count=40, n_objects=4, seed=6,
                                   objects=ObjectParams(trays=1))).scenes
    rates = positive_rates(pool)
    for p in ("upright", "on", "close", "inside"):
        assert 0.0 < rates[p]["positive_rate"] < 1.0, (p, rates[p])
