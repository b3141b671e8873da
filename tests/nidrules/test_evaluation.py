"""How well the learner recovers known rule sets: scored on held-out transitions, better with
more data, the targets checked on the means."""

import numpy as np
import pytest

from nidrules.evaluation import domain, evaluate, sample_transitions, targets


def test_evaluation_improves_with_data():
    small = evaluate("slippery", 25, seed=0, test=200)
    large = evaluate("slippery", 200, seed=0, test=200)
    assert large["distance"] < small["distance"]
    assert large["loglik_learned"] > small["loglik_learned"]
    assert large["gap"] == pytest.approx(large["loglik_learned"] - large["loglik_true"])


def test_targets_are_checked_on_the_means():
    """Catches a monotonicity check that only compares neighbours in the wrong order or a gap
    check that starts before N = 300."""
    rows = [{"domain": "d", "n": n, "loglik_learned": ll, "gap": gap}
            for n, ll, gap in [(25, -9.0, -5.0), (100, -2.0, -0.5), (300, -1.5, -0.01),
                               (1000, -1.6, -0.015)]]
    (t,) = targets(rows)
    assert t["gap_met"] and t["worst_gap"] == -0.015
    assert not t["monotone"] and t["drops"] == [(300, 1000)]
    rows[3]["gap"] = -0.03
    assert not targets(rows)[0]["gap_met"]


def test_evaluation_scores_the_learned_rules_on_held_out_transitions(tmp_path):
    """Catches an evaluation that scores the learned rules on their training transitions
    (which fit them better), one that draws its held-out transitions from the training
    stream (whose first N are the training set), or that reports a likelihood of other rules
    than those it writes: the reported value is the written rules' mean log likelihood on
    the held-out transitions the docstring names, and differs from the training set's."""
    from nidrules import load
    from nidrules.evaluation import mean_loglik
    from nidrules.learning import DEFAULT_P_MIN_DEFAULT
    from nidrules.rules import DEFAULT_P_MIN

    out = tmp_path / "learned.nid"
    row = evaluate("slippery", 40, seed=3, test=150, rules_out=out)
    dom = domain("slippery")
    learned = load(str(out), dom.rules.signature).rules
    held_out = sample_transitions(dom, 150, np.random.default_rng([3, 0]))
    train = sample_transitions(dom, 40, np.random.default_rng([3, 1]))
    on_held_out = mean_loglik(learned, held_out, DEFAULT_P_MIN, DEFAULT_P_MIN_DEFAULT)
    assert row["loglik_learned"] == pytest.approx(on_held_out, rel=1e-9)
    assert on_held_out != pytest.approx(mean_loglik(learned, train, DEFAULT_P_MIN,
                                                    DEFAULT_P_MIN_DEFAULT), rel=1e-3)
