"""The Ch. 3 experiments: the illustrative belief, runs that record every query of every
strategy, a misleading prior."""

import numpy as np
import pytest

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
