"""``python -m nidrules``: exit codes, diagnostics on stderr, JSON on stdout."""

import json
import subprocess
import sys

import pytest

from nidrules import Atom, parse_data, parse_rules
from nidrules.cli import main
from nidrules.examples import example_path

ROBOT = str(example_path("robot.nid"))
STATE = str(example_path("robot_state.nid"))


def test_check_ok_and_failing(tmp_path, capsys):
    assert main(["check", ROBOT, STATE]) == 0
    bad = tmp_path / "bad.nid"
    bad.write_text("rule grab(X) on(X, Y)\n  -> 0.5: inhand(X)\n")
    assert main(["check", ROBOT, str(bad)]) == 1
    err = capsys.readouterr().err
    assert f"{bad}:2:6: error: outcome probabilities sum to 0.5" in err
    assert "Traceback" not in err


def test_check_missing_file_is_an_error_not_a_traceback(capsys):
    assert main(["check", "/no/such/file.nid"]) == 2  # a usage error, before any work
    assert "/no/such/file.nid: no such file" in capsys.readouterr().err


def test_fmt_and_fmt_check(tmp_path, capsys):
    messy = tmp_path / "messy.nid"
    messy.write_text("rule p(X)   q(X)\n->1:no change\n")
    assert main(["fmt", "--check", str(messy)]) == 1
    assert main(["fmt", str(messy)]) == 0
    canonical = capsys.readouterr().out
    tidy = tmp_path / "tidy.nid"
    tidy.write_text(canonical)
    assert main(["fmt", "--check", str(tidy)]) == 0
    assert parse_rules(canonical) == parse_rules(messy.read_text())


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


def test_convert_round_trip_through_libprada(tmp_path):
    rules_dat, symbols_dat = tmp_path / "rules.dat", tmp_path / "symbols.dat"
    assert main(["convert", "--from", "nid", "--to", "libprada", ROBOT, "-o", str(rules_dat),
                 "--symbols-out", str(symbols_dat)]) == 0
    back = tmp_path / "back.nid"
    assert main(["convert", "--from", "libprada", "--to", "nid", str(rules_dat),
                 "--symbols", str(symbols_dat), "-o", str(back)]) == 0
    again = tmp_path / "again.dat"
    assert main(["convert", "--from", "nid", "--to", "libprada", str(back),
                 "-o", str(again)]) == 0
    assert again.read_text() == rules_dat.read_text()


def test_sample_data_is_reproducible(tmp_path):
    a, b = tmp_path / "a.nid", tmp_path / "b.nid"
    for out in (a, b):
        assert main(["sample-data", ROBOT, "--state", STATE, "--steps", "20", "--seed", "4",
                     "-o", str(out)]) == 0
    assert a.read_text() == b.read_text()
    assert len(parse_data(a.read_text())) == 20


def test_sample_data_restarts_episodes_and_keeps_static_predicates(tmp_path):
    # catches a noise outcome that flips type predicates (no rule outcome changes them) and
    # --episodes that continues one trajectory instead of restarting from the start state
    noisy = tmp_path / "noisy.nid"
    noisy.write_text("predicates: on/2, inhand/1, cube/1\nactions: grab/1\n"
                     "rule grab(X)\n  -> 0.1: inhand(X)\n     0.9: noise\n")
    state = tmp_path / "s.nid"
    state.write_text("objects: a, b\nstate: cube(a), on(a, b)\n")
    out = tmp_path / "d.nid"
    assert main(["sample-data", str(noisy), "--state", str(state), "--steps", "30",
                 "--episodes", "4", "--seed", "1", "-o", str(out)]) == 0
    data = parse_data(out.read_text())
    assert len(data.trajectories) == 4 and len(data) == 120
    start = data.trajectories[0].states[0]
    flips = 0
    for traj in data.trajectories:
        assert traj.states[0] == start
        for s in traj.states:
            assert {a for a in s.atoms if a.predicate == "cube"} == {Atom("cube", ("a",))}
            flips += s.atoms != start.atoms
    assert flips > 0  # the noise did flip atoms of on/inhand


def test_module_entry_point_help():
    out = subprocess.run([sys.executable, "-m", "nidrules", "--help"], capture_output=True,
                         text=True, check=True).stdout
    for verb in ("check", "fmt", "convert", "outcomes", "sample-data"):
        assert verb in out


def test_the_demo_says_which_outcomes_are_noise(capsys):
    """Catches 'P = 1e-11: inhand(d)' printed as if a rule's outcome led there."""
    import re

    assert main(["demo", "--steps", "40", "--seed", "0"]) == 0
    steps = [line for line in capsys.readouterr().out.splitlines()
             if re.match(r"\s*\d+\. ", line)]
    assert len(steps) == 40
    probabilities = [float(re.search(r"P = (\S+):", line).group(1)) for line in steps]
    noise = [p for p, line in zip(probabilities, steps, strict=True) if "(noise" in line]
    assert noise and all(p < 1e-9 for p in noise)
    assert all("(noise" in line for p, line in zip(probabilities, steps, strict=True)
               if p < 1e-9)
