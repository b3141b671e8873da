"""Fixtures that test folders share: the shipped robot rule set and its state, the tableset
domain's primitive-only data, a small pool of scenes, the furniture world of a locked cupboard
and drawer, and sessions of ``inside`` taught through the web."""

import numpy as np
import pytest
from hypothesis import settings

from nidrules import load
from nidrules.evaluation import domain, sample_transitions
from nidrules.examples import example_path
from tests.teaching import teach_through_the_web
from worlds import PoolRequest, sample_pool, write_pool
from worlds.furniture import FurnitureWorld, Piece

# No property test is timed: a machine busy with other work makes any deadline flaky, and
# speed is measured in benchmarks/ (a 388 ms example against the 200 ms default was seen on a
# loaded machine)
settings.register_profile("untimed", deadline=None)
settings.load_profile("untimed")


@pytest.fixture(scope="session")
def robot():
    """The shipped robot-manipulation rule set."""
    return load(example_path("robot.nid")).rules


@pytest.fixture(scope="session")
def robot_state(robot):
    return load(example_path("robot_state.nid"), robot.signature).states[0]


@pytest.fixture(scope="module")
def tableset_primitive():
    """The tableset domain given only its primitive predicates, with 150 training and 400
    held-out transitions."""
    dom = domain("tableset-primitive")
    return dom, sample_transitions(dom, 150, np.random.default_rng([0, 1])), \
        sample_transitions(dom, 400, np.random.default_rng([0, 0]))


@pytest.fixture(scope="session")
def sessions(tmp_path_factory):
    """Two sessions of ``inside``, eight answers each through the web API: the oracle's, and
    their opposites."""
    right = teach_through_the_web(tmp_path_factory.mktemp("right"), 8)
    wrong = teach_through_the_web(tmp_path_factory.mktemp("wrong"), 8, wrong=True)
    return right, wrong


@pytest.fixture
def pool(tmp_path):
    """A pool of eight scenes of two objects, ``pool.jsonl`` in the test's folder (its path)."""
    path = tmp_path / "pool.jsonl"
    write_pool(sample_pool(PoolRequest(count=8, n_objects=2, seed=2)).scenes, path)
    return str(path)


@pytest.fixture(scope="module")
def world():
    """Furniture: a cupboard whose door a key locks (the key's window at 60-80 degrees) and a
    drawer that its handle locks."""
    pieces = [Piece("cupboard-lock", (0.0, 0.0, 0.0), (np.radians(60), np.radians(80))),
              Piece("drawer-handle", (1.2, 0.0, 0.0), (0.0, np.radians(4.8)))]
    w = FurnitureWorld(pieces, rng=np.random.default_rng(0))
    yield w
    w.close()

