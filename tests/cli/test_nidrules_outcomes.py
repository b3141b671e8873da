"""``python -m nidrules outcomes``: an action's outcomes as JSON, and a bad action refused."""

import json

import pytest

from nidrules.cli import main
from nidrules.examples import example_path

ROBOT = str(example_path("robot.nid"))
STATE = str(example_path("robot_state.nid"))


def test_outcomes_json(capsys):
    assert main(["outcomes", ROBOT, "--state", STATE, "--action", "grab(a)", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["substitution"] == {"X": "a", "Y": "b"}
    probs = [row["probability"] for row in result["outcomes"]]
    assert probs == [0.8, 0.1]
    assert result["outcomes"][0]["added"] == ["inhand(a)"]
    assert result["outcomes"][0]["deleted"] == ["on(a, b)"]
    assert result["noise"] == pytest.approx(0.1)


def test_outcomes_rejects_a_bad_action(capsys):
    assert main(["outcomes", ROBOT, "--state", STATE, "--action", "grab(a, b)"]) == 1
    assert "grab takes 1 argument, given 2" in capsys.readouterr().err
