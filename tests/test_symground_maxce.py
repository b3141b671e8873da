"""The Ch. 3 experiments and ``python -m symground maxce``."""

import csv
import json

import numpy as np
import pytest

from symground.cli import main
from symground.experiments import maxce


def test_illustrative_belief_is_misled_and_criteria_differ():
    config = maxce.task_settings("illustrative", 5, ["maxce", "bed"])
    info = maxce.illustrative_utilities(config)
    assert info["posterior"][1] > 0.8  # the wrong, narrow hypothesis is favoured
    # neither criterion asks again where the data already are
    obs = [x for x, _ in config.observations]
    for q in (info["bed_query"], info["maxce_query"]):
        assert min(abs(q - x) for x in obs) > 0.2
    assert np.argmax(info["expected_cross_entropy"]) != np.argmax(info["expected_neg_entropy"])


@pytest.mark.parametrize("task", ["regression", "classification", "real"])
def test_run_records_every_query_for_every_strategy(task):
    config = maxce.task_settings(task, 4, ["maxce", "us", "random"], pool=30)
    rows = maxce.run(config, 0, np.random.SeedSequence(5))
    assert len(rows) == 3 * 5
    assert {r["strategy"] for r in rows} == {"maxce", "us", "random"}
    for r in rows:
        assert 0.0 <= r["entropy"] <= np.log(7) + 1e-9
    # the prior entropy before any query, identical for all strategies
    first = [r["entropy"] for r in rows if r["query"] == 0]
    assert np.allclose(first, first[0])
    again = maxce.run(config, 0, np.random.SeedSequence(5))
    assert again == rows


def test_maxce_command_writes_results_and_resumes(tmp_path, capsys):
    out = tmp_path / "out"
    argv = ["maxce", "--task", "classification", "--runs", "2", "--queries", "3",
            "--strategies", "maxce,bed,random", "--pool", "25", "--out", str(out), "--json"]
    assert main(argv) == 0
    summary = json.loads(capsys.readouterr().out)
    assert set(summary["strategies"]) == {"maxce", "bed", "random"}
    assert "accuracy" in summary["strategies"]["maxce"]
    with open(out / "results.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 2 * 3 * 4
    assert (out / "classification.png").stat().st_size > 1000
    before = (out / "runs" / "run_00000.json").stat().st_mtime_ns
    assert main(argv) == 0  # resumes: nothing to recompute
    assert (out / "runs" / "run_00000.json").stat().st_mtime_ns == before


def test_criteria_over_a_binary_belief_show_the_pathologies(tmp_path, capsys):
    info = maxce.criteria_values(0.25, points=399)
    q = info["posterior"]
    at = lambda v: int(np.argmin(np.abs(q - v)))  # noqa: E731
    # cross entropy is least where nothing changed, and grows in both directions
    assert abs(q[np.argmin(info["cross_entropy"])] - 0.25) < 0.01
    # change of entropy: zero at no change and at the flipped belief 0.75, a local maximum
    # at the flat 0.5 (Sec. 3.2's two pathologies)
    change = info["change_of_entropy"]
    assert change[at(0.25)] < 1e-3 and change[at(0.75)] < 1e-3
    assert change[at(0.5)] > change[at(0.4)] and change[at(0.5)] > change[at(0.6)]
    # neg. entropy does not depend on the prior; cross entropy does (Fig. 3.2)
    assert np.allclose(info["neg_entropy_grid"][0], info["neg_entropy_grid"][-1])
    assert not np.allclose(info["cross_entropy_grid"][0], info["cross_entropy_grid"][-1])
    assert main(["maxce", "--task", "criteria", "--out", str(tmp_path)]) == 0
    assert (tmp_path / "criteria.png").stat().st_size > 1000
    with open(tmp_path / "criteria.csv") as fh:
        assert len(list(csv.DictReader(fh))) == 199


def test_a_misleading_prior_puts_its_weight_on_a_wrong_hypothesis():
    config = maxce.task_settings("regression", 3, ["maxce", "bed"], prior="misleading",
                                  pool=20)
    rng = np.random.default_rng(0)
    for truth in range(7):
        prior = maxce.hypothesis_prior(config, 7, truth, rng)
        assert prior.sum() == pytest.approx(1.0) and prior[truth] == pytest.approx(0.1 / 6)
        assert prior.max() == pytest.approx(0.9) and np.argmax(prior) != truth
    rows = maxce.run(config, 0, np.random.SeedSequence(2))
    start = [r for r in rows if r["query"] == 0]
    assert all(r["p_truth"] == pytest.approx(0.1 / 6) for r in start)
    with pytest.raises(ValueError, match="known true hypothesis"):
        maxce.task_settings("real", 3, ["maxce"], prior="misleading")


def test_every_strategy_runs_through_the_experiment():
    config = maxce.task_settings("classification", 2, list(maxce.ALL_STRATEGIES), pool=20,
                                  references=8)
    rows = maxce.run(config, 0, np.random.SeedSequence(1))
    assert {r["strategy"] for r in rows} == set(maxce.ALL_STRATEGIES)
