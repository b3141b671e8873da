"""Fixtures that test folders share: the shipped robot rule set and its state, the tableset
domain's primitive-only data, a small pool of scenes, the furniture world of a locked cupboard
and drawer, and sessions of ``inside`` taught through the web."""

import numpy as np
import pytest
from hypothesis import settings

from nidrules import load
from nidrules.evaluation import domain, sample_transitions
from nidrules.examples import example_path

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
