"""``python -m nidrules learn`` and ``score``: the log ends with the written file's score,
libPRADA's data are read, and invented concepts are written so that every tool reads them."""

import json

import numpy as np
import pytest

from nidrules import Dataset, format_data, load, sample_trajectory
from nidrules.cli import main
from nidrules.examples import example_path
from nidrules.learning.search import WRITTEN
from prada.cli import main as prada_main


def test_learn_invent_writes_a_file_every_tool_reads(tableset_primitive, tmp_path, capsys):
    """``learn --concepts invent --libprada`` on primitive-only data: the same file twice (names and
    rules deterministic), canonical (``fmt --check``), accepted by ``check``, converted to
    libPRADA's rules with its symbols (the invented concepts among them), and PRADA plans
    with it (putting a cup away in the cupboard by tidying it). Catches invented concepts
    that are not declared in the file, named unreadably for a parser, or nondeterministic."""
    dom, _, _ = tableset_primitive
    trajectories = [sample_trajectory(dom.rules, dom.starts[k % len(dom.starts)], 20,
                                      np.random.default_rng([k, 1])) for k in range(8)]
    data = tmp_path / "data.nid"
    data.write_text(format_data(Dataset(tuple(trajectories), dom.learning_signature)))
    assert "derived" not in data.read_text()
    first, second = tmp_path / "a.nid", tmp_path / "b.nid"
    for out in (first, second):
        assert main(["learn", str(data), "-o", str(out), "--concepts", "invent",
                     "--libprada"]) == 0
    assert first.read_text() == second.read_text()
    assert "derived nothing_on(X) <- forall Y: not on(Y, X)" in first.read_text()
    assert main(["fmt", "--check", str(first)]) == 0
    assert main(["check", str(first)]) == 0
    symbols, rules = tmp_path / "symbols.dat", tmp_path / "rules.dat"
    assert main(["convert", "--from", "nid", "--to", "libprada", str(first), "-o", str(rules),
                 "--symbols-out", str(symbols)]) == 0
    assert "nothing_on 1 conjunction" in symbols.read_text()
    state = tmp_path / "state.nid"
    state.write_text("objects: c1, c2, k, p1, p2, t\nstate: cup(c1), cup(c2), cupboard(k), "
                     "on(c1, t), on(c2, t), on(p1, t), on(p2, t), plate(p1), plate(p2), "
                     "table(t)\n")
    capsys.readouterr()
    assert prada_main(["plan", "--rules", str(first), "--state", str(state), "--goal",
                       "on(c1, k)", "--json", "--samples", "200"]) == 0
    plan = json.loads(capsys.readouterr().out)
    assert plan["value"] > plan["do_nothing"]
    assert plan["action"] in ("tidy(c1)", "take(c1)")


def test_learn_and_score_commands(tmp_path, capsys):
    """The log of ``learn --log`` ends with the score of the file written, which ``score``
    reproduces; here rounding the probabilities changes the score, so a log that ends with
    the search's last move (not the rounding) fails."""
    rules_file = str(example_path("robot.nid"))
    data, out, log = tmp_path / "d.nid", tmp_path / "r.nid", tmp_path / "log.json"
    assert main(["sample-data", rules_file, "--state", str(example_path("robot_state.nid")),
                 "--steps", "60", "--seed", "2", "-o", str(data)]) == 0
    assert main(["learn", str(data), "-o", str(out), "--log", str(log)]) == 0
    entries = json.loads(log.read_text())
    assert entries and all({"step", "operator", "score"} <= set(e) for e in entries)
    capsys.readouterr()
    assert main(["score", str(out), str(data), "--json"]) == 0
    scored = json.loads(capsys.readouterr().out)
    assert set(scored) == {"n", "loglik", "penalty", "score"} and scored["n"] == 60
    assert scored["score"] == pytest.approx(entries[-1]["score"], abs=1e-6)
    assert entries[-1]["operator"] == WRITTEN
    assert abs(entries[-2]["score"] - entries[-1]["score"]) > 1e-3
    assert main(["score", rules_file, str(data), "--alpha", "0", "--json"]) == 0
    truth = json.loads(capsys.readouterr().out)
    assert truth["penalty"] == 0


def test_learner_reads_libprada_data(tmp_path, capsys):
    from nidrules import libprada
    rules = load(example_path("slippery.nid")).rules
    start = load(example_path("slippery_state.nid"), rules.signature).states[0]
    traj = sample_trajectory(rules, start, 30, np.random.default_rng(0))
    (tmp_path / "data.dat").write_text(libprada.write_data(Dataset((traj,), rules.signature)))
    (tmp_path / "symbols.dat").write_text(libprada.write_symbols(rules.signature))
    assert main(["learn", str(tmp_path / "data.dat"), "--from", "libprada", "--symbols",
                 str(tmp_path / "symbols.dat"), "-o", str(tmp_path / "r.nid")]) == 0
    assert load(tmp_path / "r.nid").rules is not None
