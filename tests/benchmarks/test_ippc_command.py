"""``python -m benchmarks.ippc`` as a user runs it: from another folder, on a competition file
given by a relative path, writing its records and figure; bad input refused with a message."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

CHECKOUT = Path(__file__).resolve().parents[2]
TRIANGLE = CHECKOUT / "benchmarks" / "data" / "ippc" / "2008" / "triangle-tireworld" / "p01.pddl"
FIELDS = {"domain", "problem", "planner", "success", "low", "high", "steps",
          "seconds_per_decision"}


def _ippc(tmp_path, *argv: str) -> subprocess.CompletedProcess:
    path = os.pathsep.join(p for p in (str(CHECKOUT), os.environ.get("PYTHONPATH")) if p)
    return subprocess.run([sys.executable, "-m", "benchmarks.ippc", *argv], cwd=tmp_path,
                          capture_output=True, text=True, timeout=300,
                          env=dict(os.environ, PYTHONPATH=path))


def test_the_benchmark_writes_a_record_per_planner_and_the_optimum(tmp_path):
    """Catches records without the fields the README promises, planner names other than the
    interface's, an optimum record that is not value iteration's probability, intervals that
    do not hold the rate, and a figure not written."""
    from benchmarks.ippc.optimum import optimum
    from nidrules.ppddl import read_problems

    shutil.copy(TRIANGLE, tmp_path / "p01.pddl")
    done = _ippc(tmp_path, "p01.pddl", "--rounds", "4", "--steps", "20", "--planners",
                 "ff-replan,random,optimum", "--out", "out")
    assert done.returncode == 0, done.stderr
    records = json.loads((tmp_path / "out" / "results.json").read_text())
    assert [r["planner"] for r in records] == ["ff-replan", "random", "optimum"]
    assert all(set(r) >= FIELDS for r in records)
    assert {(r["domain"], r["problem"]) for r in records} == {("triangle-tire", "p01")}
    for r in records[:2]:
        assert r["low"] <= r["success"] <= r["high"] and r["rounds"] == 4
    problem = read_problems([TRIANGLE])[0]
    exact = optimum(problem.rules, problem.state, problem.goal, 20, 200_000).success
    assert records[2]["success"] == pytest.approx(exact)
    assert (tmp_path / "out" / "success.png").stat().st_size > 0
    assert "p01" in done.stdout and "ff-replan" in done.stdout


def test_bad_input_is_refused_with_a_message(tmp_path):
    """Catches a file that is no PPDDL, or an unknown planner, ending in a traceback, and a
    horizon parsed as any positive integer (``prada run``'s bound, 50, not applied: 100000
    would be planned for, arrays of that length per sample)."""
    (tmp_path / "bad.pddl").write_text("(define (domain d)\n  (:action)\n")
    done = _ippc(tmp_path, "bad.pddl", "--rounds", "1")
    assert done.returncode == 1 and "bad.pddl:2:" in done.stderr, done.stderr
    assert "Traceback" not in done.stderr
    wrong = _ippc(tmp_path, "--planners", "prada,ffreplan")
    assert wrong.returncode == 2 and "ffreplan" in wrong.stderr and "Traceback" not in wrong.stderr
    far = _ippc(tmp_path, "--horizon", "100000")
    assert far.returncode == 2 and "--horizon: expected a whole number in [1, 50]" in far.stderr
