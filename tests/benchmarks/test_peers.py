"""The benchmarks' peers (benchmarks/peers): the harness's result lines, one process per call
with crashes and timeouts as results, the "peer not built" path of both benchmarks, what is
handed to and read back from the peers, the build's patch step, and the baselines issue 26
fixed. Nothing here needs a built peer."""

import copy
import math
import sys

import numpy as np
import pytest
from sklearn.gaussian_process.kernels import RBF

from benchmarks import bench_existence, bench_learner, bench_prada_scale
from benchmarks.peers import (
    libprada_harness,
    ndr_python,
    not_built,
    parse_line,
    parse_lines,
    run,
)
from benchmarks.peers.build import BuildError, Patch, apply_patches, check_outside
from benchmarks.peers.libprada_calls import read_plan
from benchmarks.peers.ndr_calls import effects, state_atoms
from cliargs import ConfigError
from nidrules import Action, Atom, State, load
from nidrules.data import Transition
from nidrules.examples import example_path
from prada import PRADA
from prada.rewards import reward_for
from symground.gp import GPClassification, GPRegression
from symground.hypotheses import GPHypothesisBelief, refit_outcome_model
from symground.joints.existence import PRISMATIC, STATIC, JointExistenceBelief, Observation

LINE = "@peer\tplan\tplanner=prada\tcall=0\tseconds=0.25\tvalue=nan\tplan=grab(63) puton(64)"


def test_a_result_line_reads_numbers_nan_and_text():
    r = parse_line(LINE + "\n")
    assert r["kind"] == "plan" and r["planner"] == "prada" and r["call"] == 0.0
    assert r["seconds"] == 0.25 and math.isnan(r["value"]) and r["plan"] == "grab(63) puton(64)"
    assert parse_line("@peer\tplan\tplan=")["plan"] == ""  # an empty plan is text, not a number


@pytest.mark.parametrize("bad", ["peer\tplan\tx=1", "@peer", "@peer\t\tx=1", "@peer\tplan\tx",
                                 "@peer\tplan\t=1", "@peer\tplan\tx=1\tx=2"])
def test_a_malformed_result_line_is_an_error(bad):
    with pytest.raises(ValueError, match="peer result line"):
        parse_line(bad)


def test_result_lines_are_found_among_what_libprada_prints():
    out = f"READ CONFIG:\n.......\n{LINE}\n@peer\tsetup\tseconds=1\nNo action.\n"
    assert [r["kind"] for r in parse_lines(out)] == ["plan", "setup"]


def _python(code: str) -> list[str]:
    return [sys.executable, "-c", code]


def test_a_call_that_prints_lines_is_ok_and_parsed():
    call = run(_python("print('noise'); print('\\n@peer\\tlearn\\tseconds=2\\trules=3')"), 30)
    assert call.ok and call.lines_of("learn") == [{"kind": "learn", "seconds": 2.0,
                                                   "rules": 3.0}]


def test_a_crash_is_a_result_with_its_signal_and_halt_message():
    call = run(_python("import os, sys; sys.stderr.write('@x.cpp:1: failed --- HALT\\n'); "
                       "sys.stderr.flush(); os.abort()"), 30)
    assert call.status == "failed" and call.returncode < 0
    assert call.reason() == "crashed (SIGABRT): @x.cpp:1: failed --- HALT"


def test_a_failing_exit_says_its_last_message():
    call = run(_python("import sys; sys.exit('cannot read the rules')"), 30)
    assert not call.ok and call.reason() == "exit 1: cannot read the rules"


def test_a_hang_is_killed_at_the_timeout():
    call = run(_python("import time; time.sleep(60)"), 0.5)
    assert call.status == "timeout" and call.seconds < 30
    assert call.reason().startswith("timeout after")
    with pytest.raises(ValueError, match="positive timeout"):
        run(_python("pass"), 0)


def test_a_malformed_result_line_fails_the_call():
    call = run(_python("print('@peer\\tplan\\tbroken')"), 30)
    assert call.status == "failed" and "not key=value" in call.stderr


@pytest.fixture
def no_peers(tmp_path, monkeypatch):
    monkeypatch.setenv("PEERS_DIR", str(tmp_path / "nothing"))
    return tmp_path / "nothing"


def test_no_peers_in_an_empty_peers_dir(no_peers):
    assert libprada_harness() is None and ndr_python() is None
    line = not_built("libPRADA")
    assert line.startswith("peer not built: libPRADA") and str(no_peers) in line
    assert "python -m benchmarks.peers build --only libprada" in line
    assert "--only ndr" in not_built("ndr")


def test_bench_prada_scale_says_peer_not_built_and_measures_ours(no_peers, capsys):
    bench_prada_scale.main(["--sizes", "6", "--seeds", "2", "--domains", "robot",
                            "--unpruned-up-to", "0"])
    out = capsys.readouterr().out
    assert out.splitlines()[0].startswith("peer not built: libPRADA")
    assert "prada (ours)" in out and "aprada (ours)" in out and "(libPRADA)" not in out
    assert "best  2/2" in out  # alone, each of our planners finds the best value it found


def test_bench_learner_says_peer_not_built_for_both(no_peers, capsys):
    bench_learner.main(["--domains", "", "--peer-domains", "robot4", "--peer-sizes", "10"])
    out = capsys.readouterr().out
    assert "peer not built: libPRADA" in out and "peer not built: ndr" in out
    rows = [line.split() for line in out.splitlines() if line.startswith("robot4")]
    assert [r[2] for r in rows] == ["ours", "true"]


def test_summary_counts_who_found_the_best_value_per_seed():
    rows = [dict(domain="d", objects=5, seed=s, who=w, planner="prada", status="ok",
                 seconds=1.0, setup=0.0, found=True, value=v)
            for s, w, v in [(0, "ours", 2.0), (0, "libPRADA", 1.0), (1, "ours", 1.0),
                            (1, "libPRADA", 3.0), (2, "ours", 4.0), (2, "libPRADA", 4.0)]]
    rows.append(dict(domain="d", objects=5, seed=3, who="libPRADA", planner="prada",
                     status="timeout after 9 s", seconds=9.0, setup=None))
    summary = {s["who"]: s for s in bench_prada_scale.summarize(rows)}
    assert summary["ours"]["best"] == 2 and summary["libPRADA"]["best"] == 2
    assert summary["ours"]["mean_value"] == pytest.approx(7 / 3)
    assert summary["libPRADA"]["ok"] == 3 and summary["libPRADA"]["calls"] == 4
    assert summary["libPRADA"]["failures"] == ["timeout after 9 s"]


def test_libprada_plans_come_back_in_our_names():
    numbers = {"t": "60", "c1": "61", "c2": "62"}
    assert read_plan("grab(61) doNothing() puton(62)", numbers) == [
        Action("grab", ("c1",)), None, Action("puton", ("c2",))]
    assert read_plan("", numbers) == []
    with pytest.raises(ValueError, match="objects 70"):
        read_plan("grab(70)", numbers)
    with pytest.raises(ValueError, match="not an action"):
        read_plan("grab(61", numbers)


def test_a_do_nothing_step_is_valued_as_a_step_without_action():
    for seed in range(10):  # a start state from which a rewarding plan exists
        rules, state, goal = bench_prada_scale.robot_problem(6, seed)
        reward = reward_for(goal, 0.95)
        evaluator = PRADA(rules, 4, 500)
        plan = evaluator.plan(state, reward, np.random.default_rng(0)).actions
        if len(plan) == 4:
            break
    assert len(plan) == 4
    value = bench_prada_scale.plan_value
    assert value(evaluator, state, reward, plan) == pytest.approx(
        evaluator.value(state, reward, plan))
    assert value(evaluator, state, reward, [None]) == pytest.approx(
        evaluator.value(state, reward, []))
    # waiting a step first delays the reward by a step: worth less, and what the plan's
    # first three actions are worth one step later
    delayed = value(evaluator, state, reward, [None, *plan[:3]])
    assert delayed < value(evaluator, state, reward, plan[:3])


def test_ndr_sees_derived_atoms_and_only_primitive_changes():
    rules = load(example_path("robot.nid")).rules
    s = State([Atom("table", ("t",)), Atom("cube", ("a",)), Atom("on", ("a", "t"))], {},
              ["t", "a"])
    s2 = State([Atom("table", ("t",)), Atom("cube", ("a",)), Atom("inhand", ("a",))], {},
               ["t", "a"])
    atoms = state_atoms(rules.signature, s)
    assert ["clear", ["a"]] in atoms and ["inhandNil", []] in atoms and ["on", ["a", "t"]] in atoms
    assert effects(Transition(s, Action("grab", ("a",)), s2)) == [
        ["inhand", ["a"], True], ["on", ["a", "t"], False]]  # not inhandNil's change


def test_each_patch_must_match_once(tmp_path):
    (tmp_path / "a.h").write_text("int x;\nint x;\n")
    with pytest.raises(BuildError, match="found it 2 times"):
        apply_patches(tmp_path, (Patch("a.h", "int x;", "long x;", "why"),))
    with pytest.raises(BuildError, match="found it 0 times"):
        apply_patches(tmp_path, (Patch("a.h", "int y;", "long y;", "why"),))
    applied = apply_patches(tmp_path, (Patch("a.h", "int x;\nint x;", "int x;", "once"),))
    assert applied == ["a.h: once"] and (tmp_path / "a.h").read_text() == "int x;\n"


def test_peers_are_never_built_inside_the_checkout(tmp_path):
    from benchmarks.peers import CHECKOUT
    with pytest.raises(ConfigError, match="inside the checkout"):  # the user's to change
        check_outside(CHECKOUT / "peers")
    check_outside(tmp_path)


def _existence_belief(n: int = 6) -> JointExistenceBelief:
    rng = np.random.default_rng(0)
    belief = JointExistenceBelief(n)
    for _ in range(3 * n):
        i = int(rng.integers(n))
        if i % 3 == 0:
            belief.update([i], Observation(STATIC))
        else:
            belief.update([i], Observation(PRISMATIC, np.array([-0.2, np.nan, 1.0])
                                           + 0.02 * rng.standard_normal(3)))
    return belief


def test_existence_baseline_equals_copying_the_whole_belief():
    """The baseline copies one object; copying the whole belief (the former baseline) gives
    the same expected reductions, so the cheaper baseline computes the same thing."""
    belief = _existence_belief()
    now = belief.hat_entropies().sum()
    whole = []
    for i in range(len(belief)):
        p, expected = belief.predictive(i), 0.0
        for kind in range(3):
            other = copy.deepcopy(belief)
            params = None if kind == STATIC else other.objects[i].mean[kind - 1].copy()
            other.update([i], Observation(kind, params))
            expected += p[kind] * other.hat_entropies().sum()
        whole.append(now - expected)
    before = copy.deepcopy(belief.hat_entropies())
    assert np.allclose(bench_existence.copy_and_recompute(belief), whole)
    assert np.array_equal(belief.hat_entropies(), before)  # the belief itself is untouched


def test_warm_refits_agree_with_the_rank_one_outcome_model():
    rng = np.random.default_rng(0)
    X = rng.random((20, 3))
    belief = GPHypothesisBelief([GPClassification(RBF(ls)) for ls in (0.2, 0.5)])
    for x in X:
        belief.update(x, int(x[0] + x[1] > 1))
    cand = rng.random((6, 3))
    fast, refit = belief.outcome_model(cand), refit_outcome_model(belief, cand)
    assert refit.log_likelihood.shape == fast.log_likelihood.shape
    assert np.abs(refit.log_likelihood - fast.log_likelihood).max() < 0.1
    assert not np.allclose(refit.log_likelihood, fast.log_likelihood, atol=1e-12)  # refitted
    with pytest.raises(ValueError, match="classification"):
        refit_outcome_model(GPHypothesisBelief([GPRegression(RBF(0.3), 0.02)]), cand)


def test_saved_calls_summarize_to_the_tables_of_the_run(no_peers, tmp_path, capsys):
    saved = tmp_path / "calls.jsonl"
    bench_prada_scale.main(["--sizes", "6", "--seeds", "2", "--domains", "robot",
                            "--planners", "prada", "--unpruned-up-to", "0", "--json", str(saved)])
    run_tables = capsys.readouterr().out.split("robot domain:", 1)[1]
    assert len(saved.read_text().splitlines()) == 2  # one line per call, as it ended
    bench_prada_scale.main(["--summarize", str(saved)])
    assert capsys.readouterr().out.split("robot domain:", 1)[1] == run_tables
