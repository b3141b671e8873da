"""Scenes as values: the JSON round trip is exact."""

import numpy as np

from worlds import ObjectParams, PoolRequest, Scene, TabletopWorld, sample_pool


def test_scene_json_round_trip_is_exact():
    pool = sample_pool(PoolRequest(count=3, n_objects=4, seed=2,
                                   objects=ObjectParams(trays=1))).scenes
    for s in pool:
        assert Scene.from_json(s.to_json()) == s
    with TabletopWorld() as world:
        world.build(pool[0])
        rebuilt = world.poses()
    for a, b in zip(rebuilt, pool[0].poses, strict=True):
        assert np.allclose(a.position, b.position, atol=1e-9)
