"""Fixtures of the PRADA tests: the robot example grounded, with its frontier, and the tower
domain from the table."""

import pytest

from nidrules import parse_document
from prada import Frontier, GroundModel
from tests.prada_problems import TOWER


@pytest.fixture(scope="module")
def model(robot, robot_state):
    """The robot example grounded on its start's objects, and its frontier."""
    m = GroundModel(robot, robot_state.sorted_objects(), robot_state.functions)
    return m, Frontier(m)


@pytest.fixture(scope="module")
def tower():
    """The tower domain and a start with three blocks on the table."""
    doc = parse_document(TOWER + "objects: a, b, c, t\nstate: block(a), block(b), block(c), "
                         "table(t), on(a, t), on(b, t), on(c, t)\n")
    return doc.rules, doc.states[0]
