import pytest

from nidrules import load
from nidrules.examples import example_path


@pytest.fixture(scope="session")
def robot():
    """The shipped robot-manipulation rule set."""
    return load(example_path("robot.nid")).rules


@pytest.fixture(scope="session")
def robot_state(robot):
    return load(example_path("robot_state.nid"), robot.signature).states[0]
