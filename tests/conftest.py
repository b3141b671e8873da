import pytest
from hypothesis import settings

from nidrules import load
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
