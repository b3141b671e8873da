"""The existence experiment (Sec. 6.1) in the toy world."""

import numpy as np

from symground.experiments import existence


def test_the_toy_experiment_focuses_on_the_movable_object_and_repeats():
    config = existence.ExistenceConfig(world="toy", noise=0.0, actions=12,
                                       strategies=("change", "roundrobin", "maxce"))
    rows = existence.run(config, 0, np.random.SeedSequence(3))
    assert len(rows) == 3 * 13
    last = {r["strategy"]: r for r in rows if r["query"] == 12}
    assert last["change"]["on_movable"] > last["roundrobin"]["on_movable"] == 0.5
    assert last["change"]["hat_entropy"] <= last["roundrobin"]["hat_entropy"]
    assert existence.run(config, 0, np.random.SeedSequence(3)) == rows
