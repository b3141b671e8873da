"""What the verbs of ``python -m nidrules`` (and ``prada``) share: files that repeat the domain
are read with it, and an unknown object is refused at its column."""

import json

import pytest

from nidrules.cli import main
from nidrules.examples import example_path
from prada.cli import main as prada_main

ROBOT = str(example_path("robot.nid"))
STATE = str(example_path("robot_state.nid"))


@pytest.fixture
def files(tmp_path):
    data = tmp_path / "data.nid"
    assert main(["sample-data", ROBOT, "--state", STATE, "--steps", "4", "-o", str(data)]) == 0
    state = tmp_path / "state.nid"
    assert main(["convert", "--from", "nid", "--to", "nid", "--kind", "state", "--symbols",
                 ROBOT, STATE, "-o", str(state)]) == 0
    return tmp_path, data, state


def test_files_that_repeat_the_domain_are_read_with_it(files, capsys):
    """The tool's own sample-data output and converted states repeat the domain's header:
    every verb takes them with the domain. Catches "clear is defined twice" for identical
    repeated definitions."""
    d, data, state = files
    assert "derived clear(X)" in data.read_text() and "derived clear(X)" in state.read_text()
    assert main(["check", "--domain", ROBOT, str(data), str(state)]) == 0
    assert main(["outcomes", ROBOT, "--state", str(state), "--action", "grab(c)",
                 "--json"]) == 0
    assert json.loads(capsys.readouterr().out.split("\n", 1)[1])["action"] == "grab(c)"
    assert main(["sample-data", ROBOT, "--state", str(state), "--steps", "2", "-o",
                 str(d / "more.nid")]) == 0
    assert main(["score", ROBOT, str(data), "--symbols", ROBOT, "--json"]) == 0
    assert main(["learn", str(data), "--symbols", ROBOT, "-o", str(d / "learned.nid")]) == 0
    assert main(["convert", "--from", "nid", "--to", "libprada", "--symbols", ROBOT,
                 str(data), "-o", str(d / "data.dat")]) == 0
    goal = d / "goal.nid"
    goal.write_text(state.read_text().split("objects:")[0] + "goal: on(c, a)\n")
    capsys.readouterr()
    for verb in ("plan", "run"):
        extra = ["--episodes", "1", "--max-steps", "3"] if verb == "run" else []
        assert prada_main([verb, "--rules", ROBOT, "--state", str(state), "--goal", str(goal),
                           "--samples", "50", "--json", *extra]) == 0


@pytest.mark.parametrize("argv, where", [
    (["outcomes", ROBOT, "--state", STATE, "--action", "grab(zz)"], "<action>:1:6"),
    (["plan", "--rules", ROBOT, "--state", STATE, "--goal", "on(c, zz)"], "<goal>:1:7"),
])
def test_commands_refuse_unknown_objects_at_their_column(argv, where, capsys):
    """Catches an action or goal naming an object the state lacks being planned or
    simulated as if it existed."""
    run = prada_main if argv[0] == "plan" else main
    assert run(argv) == 1
    assert f"{where}: error: unknown object zz" in capsys.readouterr().err
