"""Learning the outcomes of one rule (Pasula et al. 2007, Sec. 5.2): probabilities from counts,
leave-one-out, outcomes seen once, rounding."""

import math

import numpy as np
import pytest

from nidrules import Atom, Literal, State
from nidrules.outcome_learning import (
    CoveredExample,
    OutcomeTable,
    covers,
    fit_probabilities,
    learn_outcomes,
    loo_loglik,
    rounded,
    with_seen_once,
)


def ex(before, after, sub):
    objs = {o for a in before | after for o in a.args}
    return CoveredExample(State(before, objects=objs), State(after, objects=objs), sub)


ON_AB, HOLD_A = Atom("on", ("a", "b")), Atom("inhand", ("a",))


def test_outcomes_from_counts_and_noise():
    sub = {"X": "a", "Y": "b"}
    picked = ex({ON_AB}, {HOLD_A}, sub)
    stayed = ex({ON_AB}, {ON_AB}, sub)
    odd = ex({ON_AB}, {ON_AB, Atom("on", ("c", "d"))}, sub)  # names objects the rule does not
    table = OutcomeTable.from_examples([picked] * 6 + [stayed] * 3 + [odd])
    learned = learn_outcomes(table, alpha=0.1, p_min=1e-6)
    probs = {frozenset(map(str, o)): p for p, o in learned.outcomes}
    assert probs[frozenset({"inhand(X)", "not on(X, Y)"})] == pytest.approx(0.6)
    assert probs[frozenset()] == pytest.approx(0.3)
    assert learned.noise == pytest.approx(0.1)


def test_overlapping_outcomes_are_fitted_exactly():
    # rows: examples; outcome 0 covers 3 of them, outcome 1 covers 2, both cover 1
    cover = np.array([[1, 0], [1, 0], [1, 1], [0, 1], [0, 0]], dtype=bool)
    p, noise, ll = fit_probabilities(cover, 1e-9)
    assert p.sum() + noise == pytest.approx(1.0)
    assert noise == pytest.approx(0.2)
    # no other point of the simplex does better
    rng = np.random.default_rng(0)
    for _ in range(200):
        q = rng.dirichlet(np.ones(2)) * (1 - noise)
        per = cover @ q + noise * 1e-9
        assert np.log(per).sum() <= ll + 1e-9


@pytest.mark.parametrize("cover", [
    np.array([[1, 0], [0, 1], [0, 0]], dtype=bool),          # disjoint: closed form
    np.array([[1, 0], [1, 1], [0, 1], [0, 0]], dtype=bool),  # overlapping: refitted by EM
])
def test_leave_one_out_is_each_example_under_the_others_fit(cover):
    """Against refitting without each example by brute force; catches a closed form that
    forgets to remove the example from its own outcome's count (it would reward an outcome
    seen once) or from the noise count."""
    weights = np.array([3.0, 1.0, 2.0, 1.0][:len(cover)])
    expected = 0.0
    for r in range(len(cover)):
        rest = weights.copy()
        rest[r] -= 1
        p, noise, _ = fit_probabilities(cover, 1e-9, rest, noise_floor=0.01)
        expected += weights[r] * math.log(cover[r] @ p + noise * 1e-9)
    assert loo_loglik(cover, 1e-9, weights, noise_floor=0.01) == pytest.approx(expected,
                                                                                 rel=1e-6)


def test_an_outcome_seen_once_is_noise_to_leave_one_out():
    """The criterion's point: a singleton outcome earns the likelihood criterion log(1/n)
    instead of log(p_noise p_min), and leave-one-out nothing, so its literal is not worth
    keeping (catches a learner that explains single noisy changes with outcomes)."""
    sub = {"X": "a", "Y": "b"}
    table = OutcomeTable.from_examples([ex({ON_AB}, {HOLD_A}, sub)] * 8
                                       + [ex({ON_AB}, {ON_AB, HOLD_A}, sub)])
    plain = learn_outcomes(table, 0.5, 1e-10, 0.01, "likelihood")
    loo = learn_outcomes(table, 0.5, 1e-10, 0.01, "loo")
    assert len(plain.outcomes) == 2 and len(loo.outcomes) == 1


def test_an_outcome_seen_once_comes_back_for_prediction():
    """Leave-one-out leaves the outcome seen once out of the structure; the rule that is
    written predicts it with its maximum-likelihood probability 1/9 (catches a learner whose
    rules put a held-out recurrence down to noise, log(p_noise p_min) instead of log(1/9)),
    and counts its literals."""
    sub = {"X": "a", "Y": "b"}
    table = OutcomeTable.from_examples([ex({ON_AB}, {HOLD_A}, sub)] * 8
                                       + [ex({ON_AB}, {ON_AB, HOLD_A}, sub)])
    loo = learn_outcomes(table, 0.5, 1e-10, 0.01, "loo")
    kept = with_seen_once(loo, table, 1e-10, 0.01)
    probs = {frozenset(map(str, o)): p for p, o in kept.outcomes}
    assert probs == pytest.approx({frozenset({"inhand(X)", "not on(X, Y)"}): 8 / 9 * 0.99,
                                   frozenset({"inhand(X)"}): 1 / 9 * 0.99})
    assert kept.literals == loo.literals + 1
    assert with_seen_once(kept, table, 1e-10, 0.01) == kept


def test_probabilities_are_rounded_to_what_the_data_support():
    """Catches printing raw estimates (0.06896551724137931): three decimals, two significant
    digits for small probabilities, sums of exactly one, the noise floor kept."""
    probs, noise = rounded([20 / 29, 2 / 29, 1 / 3000], noise_floor=0.01)
    assert probs == (0.68966, 0.06897, 0.00033)
    assert sum(probs) + noise == pytest.approx(1.0, abs=1e-12)
    assert rounded([0.9, 1 / 15], 0.01) == ((0.9, 0.067), 0.033)
    assert rounded([0.99], 0.01) == ((0.99,), 0.01)
    assert rounded([0.9955], 0.01)[1] >= 0.01


def test_covers_is_the_likelihood_semantics():
    sub = {"X": "a", "Y": "b"}
    e = ex({ON_AB}, {HOLD_A}, sub)
    grab = frozenset({Literal(Atom("inhand", ("X",))), Literal(Atom("on", ("X", "Y")), False)})
    assert covers(grab, e, grab)
    assert not covers(frozenset(), e, grab)
