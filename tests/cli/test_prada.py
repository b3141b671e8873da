"""``python -m prada plan`` and ``run``: JSON, libPRADA's files, sum goals, no action when
nothing earns reward, and errors."""

import json

import numpy as np
import pytest

from nidrules import libprada, load, parse_document
from nidrules.examples import example_path
from prada.cli import main
from tests.prada_problems import PUSH, TOWER

ROBOT = str(example_path("robot.nid"))
STATE = str(example_path("robot_state.nid"))


def test_cli_plan_json_and_libprada_files(tmp_path, capsys):
    assert main(["plan", "--rules", ROBOT, "--state", STATE, "--goal", "on(c, a)",
                 "--json", "--samples", "200"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert set(out) == {"action", "plan", "value", "do_nothing", "seconds"}
    assert out["action"] == "grab(c)"
    rules = load(ROBOT).rules
    state = load(STATE, rules.signature).states[0]
    (tmp_path / "rules.dat").write_text(libprada.write_rules(rules))
    (tmp_path / "symbols.dat").write_text(libprada.write_symbols(rules.signature))
    (tmp_path / "state.dat").write_text(libprada.write_state(state).splitlines()[-1] + "\n")
    (tmp_path / "reward.dat").write_text("1\non(62,60)\n")  # c on a, by the numbering
    assert main(["plan", "--from", "libprada", "--symbols", str(tmp_path / "symbols.dat"),
                 "--rules", str(tmp_path / "rules.dat"), "--state", str(tmp_path / "state.dat"),
                 "--goal", str(tmp_path / "reward.dat"), "--json", "--samples", "200"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["action"] == "grab(62)"


def test_cli_run_and_errors(capsys):
    assert main(["run", "--rules", ROBOT, "--state", STATE, "--goal", "on(c, a)",
                 "--episodes", "3", "--samples", "100", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["success_rate"] > 0.5 and out["mean_steps_to_goal"] >= 2
    runs = out["runs"]  # every episode, consistent with the summary
    assert [r["episode"] for r in runs] == [0, 1, 2]
    assert out["mean_discounted_reward"] == pytest.approx(
        np.mean([r["discounted_reward"] for r in runs]))
    assert all(len(r["actions"]) == r["steps"] for r in runs)
    assert sum(r["success"] for r in runs) / 3 == out["success_rate"]
    assert main(["plan", "--rules", ROBOT, "--state", STATE, "--goal", "on(c, zz)"]) == 1
    assert "<goal>:1:7: error: unknown object zz" in capsys.readouterr().err
    assert main(["plan", "--rules", ROBOT, "--state", STATE, "--goal", "flies(c)"]) == 1
    assert "undeclared predicate flies" in capsys.readouterr().err


def test_cli_plans_for_a_sum_goal_file(tmp_path, capsys):
    goal = tmp_path / "g.nid"
    goal.write_text("goal sum: not on(c, t), not on(d, t)\n")
    assert main(["plan", "--rules", ROBOT, "--state", STATE, "--goal", str(goal), "--json",
                 "--samples", "200"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["action"] in ("grab(c)", "grab(d)") and out["value"] > 1.0


def test_cli_says_so(capsys, tmp_path):
    """JSON: action null with a reason; text: a message; exit 0 either way."""
    domain = tmp_path / "push.nid"
    domain.write_text(PUSH)
    state = tmp_path / "s.nid"
    state.write_text(PUSH.split("rule")[0] + "objects: a, b\nstate: done(b)\n")
    args = ["plan", "--rules", str(domain), "--state", str(state), "--goal", "done(b)"]
    assert main(args + ["--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["action"] is None and out["plan"] == [] and "doing nothing" in out["reason"]
    assert main(args) == 0
    assert capsys.readouterr().out.startswith("no action: no sampled plan earns more reward")


def test_libprada_demo_style_files_plan_unchanged(tmp_path, capsys):
    """A libPRADA domain with count and sum symbols and a maximize-function reward, in its
    own files and flags (discount, horizon, samples, noise softener); the same action and
    value as the same domain in our language. Catches a libPRADA path that reads any file
    differently from ours."""
    from nidrules import libprada

    rules = parse_document(TOWER).rules
    (tmp_path / "symbols.dat").write_text(libprada.write_symbols(rules.signature))
    (tmp_path / "rules.dat").write_text(libprada.write_rules(rules))
    state = parse_document(TOWER.split("\nrule")[0] + "\nobjects: a, b, c, t\nstate: "
                           "block(a), block(b), block(c), table(t), on(a, t), on(b, t), "
                           "on(c, t)\n").states[0]
    (tmp_path / "state.dat").write_text(libprada.write_state(state))
    (tmp_path / "reward.dat").write_text("2\nsum_height()\n")
    flags = ["--discount", "0.9", "--horizon", "3", "--samples", "200", "--noise-softener",
             "0.5", "--json"]
    assert main(["plan", "--from", "libprada", "--symbols", str(tmp_path / "symbols.dat"),
                 "--rules", str(tmp_path / "rules.dat"), "--state", str(tmp_path / "state.dat"),
                 "--goal", str(tmp_path / "reward.dat"), *flags]) == 0
    theirs = json.loads(capsys.readouterr().out)
    (tmp_path / "r.nid").write_text(TOWER)
    (tmp_path / "s.nid").write_text("objects: a, b, c, t\nstate: block(a), block(b), "
                                    "block(c), table(t), on(a, t), on(b, t), on(c, t)\n")
    assert main(["plan", "--rules", str(tmp_path / "r.nid"), "--state",
                 str(tmp_path / "s.nid"), "--goal", "maximize: sum_height()", *flags]) == 0
    ours = json.loads(capsys.readouterr().out)
    assert theirs["plan"] == ours["plan"] and theirs["value"] == pytest.approx(ours["value"])
    assert theirs["action"].startswith("grab(")
