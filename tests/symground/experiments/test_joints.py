"""The dependency experiment (Ch. 6): the thesis's protocol."""

from dataclasses import replace

import numpy as np

from symground.experiments import joints


def test_the_thesis_protocol_observes_every_joint_at_the_start(world):
    # catches a protocol that spends chosen actions on the first observations
    config = joints.DependencyConfig(actions=3, candidates=10, alpha=0.1, protocol="thesis")
    rows = []
    belief = joints.explore_dependencies(world, None, "maxce", "off", config,
                                         np.random.default_rng(0), rows)
    assert len(belief.joint) == world.n_joints + 3
    assert list(belief.joint[:world.n_joints]) == list(range(world.n_joints))
    assert np.all(belief.configs[:world.n_joints] == 0.0)
    assert [r["query"] for r in rows] == [0, 1, 2, 3]
    warm = joints.explore_dependencies(world, None, "maxce", "off",
                                       replace(config, protocol="warmup"),
                                       np.random.default_rng(0), [])
    assert len(warm.joint) == 3  # the warm-up spends the actions themselves
