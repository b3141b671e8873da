"""GLIB's protocol (benchmarks.glib): each stage consumes the previous one's output, the
interaction's transitions the learner's input, its rules the test planner's."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from benchmarks.glib.protocol import (
    OracleExplorer,
    checkpoints,
    run_curve,
    success_rate,
)
from benchmarks.glib.report import summarize
from benchmarks.peers import ndr_python
from nidrules import RuleSet
from nidrules.ppddl.gym import pddlgym_domain

pytest.importorskip("pyperplan")
CHECKOUT = Path(__file__).parents[2]


def test_checkpoints_span_the_budget():
    """Catches an off-by-one in the budget (the last checkpoint at 500 of 501 steps)."""
    assert checkpoints(501, 11) == [1, 51, 101, 151, 201, 251, 301, 351, 401, 451, 501]
    assert checkpoints(3, 10) == [1, 2, 3]


def test_the_test_planner_uses_the_rules_it_is_given():
    """Catches the true rules used in the test instead of the learned ones (success at no
    experience would be 1): the true rules solve every glibblocks test problem, no rules
    none."""
    domain = pddlgym_domain("glibblocks")
    rng = np.random.default_rng(0)
    assert success_rate(domain.rules, domain, 25, rng, 5.0) == 1.0
    assert success_rate(RuleSet(signature=domain.rules.signature), domain, 25, rng, 5.0) == 0.0


def test_the_oracle_takes_an_action_the_rules_predict_wrong():
    """Catches the oracle choosing at random (or by the true rules alone): with nothing
    learned, only an action that changes the state is mispredicted, and it takes one."""
    domain = pddlgym_domain("glibblocks")
    oracle = OracleExplorer(domain.rules, lambda t: RuleSet(signature=domain.rules.signature))
    state = domain.train[0].state
    rng = np.random.default_rng(0)
    for _ in range(5):
        decision = oracle.choose(state, domain.actions(state), rng)
        assert decision.kind == "oracle" and decision.count > 0.5
        assert domain.rules.successors(state, decision.action).outcomes[0][0] != state


def test_a_curve_learns_from_its_own_transitions():
    """Catches a curve tested on the true rules, and a learner handed no transitions (or the
    same ones at every checkpoint): with one transition nothing is solved, the rules grow
    with the experience, and the oracle's experience solves the test problems within 120
    steps."""
    records = run_curve("glibblocks", "oracle", 0, 4, 5.0, steps=120)
    assert [r["steps"] for r in records] == [1, 41, 80, 120]
    assert records[0]["success"] == 0.0 and records[0]["rules"] <= 1
    assert records[-1]["success"] == 1.0 and records[-1]["rules"] >= 3
    assert all(r["domain"] == "glibblocks" and r["learner"] == "toolkit" for r in records)


def test_the_summary_s_area_is_the_mean_success_and_solved_at_the_first_full_mean():
    """Catches an area over the last checkpoint only, and solved_at taken from one seed."""
    records = [{"domain": "d", "explorer": "e", "seed": s, "steps": n, "success": v}
               for s, values in ((0, (0.0, 1.0, 1.0)), (1, (0.0, 0.0, 1.0)))
               for n, v in zip((1, 2, 3), values, strict=True)]
    summary = summarize(records)
    (area,) = summary["areas"]
    assert area["area"] == pytest.approx(0.5) and area["solved_at"] == 3
    assert [c["mean"] for c in summary["curves"]] == [0.0, 0.5, 1.0]


def test_the_command_writes_its_records_from_another_folder(tmp_path):
    """The benchmark as the README runs it, from a folder outside the checkout: the records,
    the summary and the plot are written where --out says."""
    env = dict(os.environ, PYTHONPATH=str(CHECKOUT))
    done = subprocess.run([sys.executable, "-m", "benchmarks.glib", "--domains", "glibblocks",
                           "--explorers", "random,oracle", "--seeds", "2", "--points", "3",
                           "--steps", "40", "--out", "out"], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    records = json.loads((tmp_path / "out" / "results.json").read_text())
    assert len(records) == 2 * 2 * 3
    assert (tmp_path / "out" / "glibblocks.png").stat().st_size > 1000
    assert "glibblocks       oracle   toolkit  area" in done.stdout


def test_the_summary_keeps_learners_apart_and_a_failed_run_out_of_the_means():
    """Catches the learners' records pooled into one curve (one area row, not two), and a
    failed ndr run (success None) read as success 0 (ndr's area would be 0.25, not 0.5, and
    its last checkpoint's mean 0.5, not 1) or dropping its seed's other checkpoints silently
    (the failure is counted)."""
    records = [{"domain": "d", "explorer": "e", "learner": learner, "seed": s, "steps": n,
                "success": v}
               for learner in ("toolkit", "ndr")
               for s, values in ((0, (0.0, 1.0)), (1, (0.0, None if learner == "ndr" else 1.0)))
               for n, v in zip((1, 2), values, strict=True)]
    summary = summarize(records)
    areas = {a["learner"]: a for a in summary["areas"]}
    assert set(areas) == {"toolkit", "ndr"}
    assert areas["toolkit"]["area"] == pytest.approx(0.5) and areas["toolkit"]["failures"] == 0
    assert areas["ndr"]["area"] == pytest.approx(0.5) and areas["ndr"]["failures"] == 1
    assert areas["ndr"]["seeds"] == 1
    last = [c for c in summary["curves"] if c["learner"] == "ndr" and c["steps"] == 2]
    assert last[0]["mean"] == 1.0 and last[0]["seeds"] == 1


def test_asking_for_ndr_unbuilt_says_how_to_build_it(tmp_path):
    """Catches a run that starts (and fails in every worker) or records nothing but zeros
    when the peer is missing: the command stops at once, naming the build command."""
    env = dict(os.environ, PYTHONPATH=str(CHECKOUT), PEERS_DIR=str(tmp_path / "no-peers"))
    done = subprocess.run([sys.executable, "-m", "benchmarks.glib", "--learners", "toolkit,ndr",
                           "--domains", "glibblocks", "--steps", "5", "--out", "out"],
                          cwd=tmp_path, env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 2
    assert "peer not built: ndr" in done.stderr and "--only ndr" in done.stderr
    assert not (tmp_path / "out" / "results.json").exists()


@pytest.mark.skipif(ndr_python() is None, reason="the ndr peer is not built "
                    "(python -m benchmarks.peers build --only ndr)")
def test_ndr_learns_from_the_curve_s_own_transitions():
    """Both learners at every checkpoint, on the same transitions (the peer built). Catches
    ndr handed no transitions (no rules at the last checkpoint) or the toolkit's rules
    recorded under its name (the two curves' successes would be equal)."""
    records = run_curve("glibblocks", "oracle", 0, 3, 5.0, steps=120,
                        learners=("toolkit", "ndr"))
    assert [(r["steps"], r["learner"]) for r in records] == [
        (n, name) for n in (1, 60, 120) for name in ("toolkit", "ndr")]
    ndr = [r for r in records if r["learner"] == "ndr"]
    assert all(r["success"] is not None for r in ndr), [r.get("failure") for r in ndr]
    assert ndr[-1]["rules"] >= 2 and ndr[-1]["success"] > 0.0
    toolkit = [r for r in records if r["learner"] == "toolkit"]
    assert [r["success"] for r in ndr] != [r["success"] for r in toolkit]
