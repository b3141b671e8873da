"""The mathematics of the strategies: Appendix A.1 and A.2 of the thesis, and their rankings."""

import math

import numpy as np
import pytest
from sklearn.gaussian_process.kernels import RBF

from symground.gp import GPRegression
from symground.hypotheses import GPHypothesisBelief
from symground.information import entropy, kl_divergence
from symground.strategies import (
    BALD,
    QBC,
    ChangeOfEntropy,
    ExpectedEntropy,
    LocalEntropy,
    MaxCE,
    Mixture,
    Random,
    UncertaintySampling,
    make_strategy,
)
from symground.tabular import TabularBelief

A1_LIKELIHOOD = np.array([[0.1, 0.9], [0.9, 0.1]])  # p(y | theta): rows y, columns theta


def a1_belief(n_candidates=2):
    return TabularBelief([0.5, 0.5], np.stack([A1_LIKELIHOOD] * n_candidates))


def conditional_entropy(belief, queries):
    """H[theta | y_q for q in queries], enumerating every outcome sequence."""
    if not queries:
        return entropy(belief.hypothesis_posterior())
    q, rest = queries[0], queries[1:]
    model = belief.outcome_model([q])
    total = 0.0
    for y in range(model.mass.shape[1]):
        child = TabularBelief(belief.hypothesis_posterior(), belief.likelihood)
        child.update(q, y)
        total += model.mass[0, y] * conditional_entropy(child, rest)
    return total


def test_appendix_a1_values_and_non_submodularity():
    belief = a1_belief()
    h_prior = entropy(belief.hypothesis_posterior())
    h_y1 = conditional_entropy(belief, [0])
    h_y2 = conditional_entropy(belief, [1])
    h_y12 = conditional_entropy(belief, [0, 1])
    assert h_prior == pytest.approx(0.693, abs=5e-4)
    assert h_y1 == pytest.approx(0.325, abs=5e-4) and h_y2 == pytest.approx(0.325, abs=5e-4)
    # submodularity would need H[y1] + H[y2] >= H[y1, y2] + H[]; it fails (Eq. A.10)
    assert h_y1 + h_y2 < h_y12 + h_prior
    # BED's utility is the negative conditional entropy (Eq. 3.1)
    assert ExpectedEntropy().utilities(belief, np.array([0]), None)[0] == pytest.approx(-h_y1)


def random_belief(rng, n=20, J=3, H=4):
    lik = rng.dirichlet(np.ones(J), size=(n, H)).transpose(0, 2, 1)
    return TabularBelief(rng.dirichlet(np.ones(H)), lik)


def test_appendix_a2_expected_kl_identities():
    rng = np.random.default_rng(0)
    for _ in range(10):
        belief = random_belief(rng)
        cand = np.arange(20)
        model = belief.outcome_model(cand)
        prior, post = model.prior[:, None, :], model.posterior()
        h_prior = entropy(belief.hypothesis_posterior())
        # E_y KL[p(theta|y) || p(theta)] = -E_y H[p(theta|y)] + const (A.12-A.15)
        kl_post_prior = (model.mass * kl_divergence(post, prior)).sum(1)
        assert np.allclose(kl_post_prior, ExpectedEntropy().score(model) + h_prior)
        # E_y KL[p(theta) || p(theta|y)] = E_y H[p(theta); p(theta|y)] - const (A.16-A.17)
        kl_prior_post = (model.mass * kl_divergence(np.broadcast_to(prior, post.shape),
                                                    post)).sum(1)
        assert np.allclose(kl_prior_post, MaxCE().score(model) - h_prior)
        # Bayesian QBC (Eq. 2.5, BALD) is the mutual information: the same as the expected KL
        assert np.allclose(BALD().score(model), kl_post_prior)


def test_maxce_prefers_challenging_a_strong_wrong_belief():
    """Fig. 3.1: with a strong prior, an observation that can overturn it is worth more to
    MaxCE, while BED prefers one that can only confirm it."""
    prior = [0.9, 0.1]
    confirm = np.array([[0.99, 0.5], [0.01, 0.5]])  # y = 0 mostly confirms theta_0
    challenge = np.array([[0.5, 0.01], [0.5, 0.99]])  # y = 1 is strong evidence for theta_1
    belief = TabularBelief(prior, np.stack([confirm, challenge]))
    cand = np.array([0, 1])
    rng = np.random.default_rng(0)
    assert MaxCE().query(belief, cand, rng) == 1
    ce, bed = MaxCE().utilities(belief, cand, rng), ExpectedEntropy().utilities(belief, cand, rng)
    assert ce[1] > ce[0]
    assert bed[0] > bed[1] - 0.2  # BED values confirmation much more than MaxCE does
    assert (bed[0] - bed[1]) > (ce[0] - ce[1])


def regression_belief():
    models = [GPRegression(RBF(0.2), 1e-2), GPRegression(RBF(1.0), 1e-2)]
    rng = np.random.default_rng(1)
    X = rng.random((6, 1))
    for x in X:
        for m in models:
            m.add(x, float(np.sin(4 * x[0])))
    return GPHypothesisBelief(models)


def test_uncertainty_sampling_is_mixture_variance():
    belief = regression_belief()
    cand = np.linspace(0, 1, 15)[:, None]
    us = UncertaintySampling().utilities(belief, cand, None)
    w = belief.hypothesis_posterior()
    means, variances = zip(*(m.predict(cand) for m in belief.models), strict=True)
    mean, var = np.stack(means, 1), np.stack(variances, 1)
    exact = (w * (var + mean**2)).sum(1) - ((w * mean).sum(1)) ** 2
    assert np.allclose(us, exact, rtol=1e-8)


def test_quadrature_keeps_the_identities_for_regression():
    belief = regression_belief()
    model = belief.outcome_model(np.linspace(0, 1, 9)[:, None])
    # the posterior averaged over outcomes is the prior (used in Eq. A.13 -> A.14)
    avg = (model.mass[:, :, None] * model.posterior()).sum(1)
    assert np.allclose(avg, model.prior, atol=2e-3)
    assert np.allclose(BALD().score(model), ExpectedEntropy().score(model)
                       + entropy(belief.hypothesis_posterior()), atol=5e-3)


def test_mixture_interpolates():
    belief = regression_belief()
    cand = np.linspace(0, 1, 11)[:, None]
    rng = np.random.default_rng(0)
    ce, us = MaxCE().utilities(belief, cand, rng), UncertaintySampling().utilities(belief, cand,
                                                                                   rng)
    assert np.allclose(Mixture(0.3).utilities(belief, cand, rng), 0.3 * ce + 0.7 * us)
    with pytest.raises(ValueError):
        Mixture(1.5)


def test_local_entropy_and_random():
    belief = regression_belief()
    cand = np.linspace(0, 1, 11)[:, None]
    rng = np.random.default_rng(0)
    local = LocalEntropy().utilities(belief, cand, rng)
    us = UncertaintySampling().utilities(belief, cand, rng)
    assert np.argmax(local) == np.argmax(us)  # monotone in the variance (Eq. 3.10)
    picks = {Random().query(belief, cand, np.random.default_rng(s)) for s in range(40)}
    assert len(picks) > 5


def test_ties_are_broken_at_random_and_reproducibly():
    belief = a1_belief(5)
    cand = np.arange(5)
    picks = [MaxCE().query(belief, cand, np.random.default_rng(s)) for s in range(30)]
    assert len(set(picks)) > 1
    assert picks == [MaxCE().query(belief, cand, np.random.default_rng(s)) for s in range(30)]


def test_make_strategy_names():
    assert isinstance(make_strategy("maxce"), MaxCE)
    assert make_strategy("mix", alpha=0.3).alpha == 0.3
    with pytest.raises(ValueError, match="unknown strategy"):
        make_strategy("best")


def h2(p):
    """Binary entropy, written out (the tests below compute by hand, not with the library)."""
    return -(p * math.log(p) + (1 - p) * math.log(1 - p))


def test_qbc_is_mccallum_and_nigams_uniform_committee():
    # Eq. 2.4 by hand for A.1's likelihoods: each member's KL from the uniform mean [0.5, 0.5]
    kl = 0.1 * math.log(0.1 / 0.5) + 0.9 * math.log(0.9 / 0.5)
    for prior in ([0.5, 0.5], [0.9, 0.1]):  # catches a QBC that weights by the posterior
        model = TabularBelief(prior, A1_LIKELIHOOD[None]).outcome_model([0])
        assert QBC().score(model)[0] == pytest.approx(kl)
    model = TabularBelief([0.9, 0.1], A1_LIKELIHOOD[None]).outcome_model([0])
    mix = [0.9 * 0.1 + 0.1 * 0.9, 0.9 * 0.9 + 0.1 * 0.1]  # the posterior-weighted mean
    bald = (0.9 * (0.1 * math.log(0.1 / mix[0]) + 0.9 * math.log(0.9 / mix[1]))
            + 0.1 * (0.9 * math.log(0.9 / mix[0]) + 0.1 * math.log(0.1 / mix[1])))
    assert BALD().score(model)[0] == pytest.approx(bald)
    assert bald < kl - 0.1


def test_change_of_entropy_by_hand_and_its_pathology():
    # prior 0.25 for theta_a; p(y0 | a) = 0.9, p(y0 | b) = 0.1: y0 flips the belief to 0.75,
    # an equally strong contrary belief, which x_CH counts as no change at all (Sec. 3.2)
    lik = np.array([[[0.9, 0.1], [0.1, 0.9]]])
    model = TabularBelief([0.25, 0.75], lik).outcome_model([0])
    m0, m1 = 0.25 * 0.9 + 0.75 * 0.1, 0.25 * 0.1 + 0.75 * 0.9
    post1 = 0.25 * 0.1 / m1
    assert 0.25 * 0.9 / m0 == pytest.approx(0.75)
    expected = m0 * abs(h2(0.75) - h2(0.25)) + m1 * abs(h2(post1) - h2(0.25))
    assert ChangeOfEntropy().score(model)[0] == pytest.approx(expected)
    assert m0 * abs(h2(0.75) - h2(0.25)) == pytest.approx(0.0)


def test_fig_3_1_bed_and_maxce_choose_different_queries():
    # prior 0.25; candidate 0 mostly confirms theta_b (posterior 0.066) and rarely flips to
    # 0.842; candidate 1 flips to 0.613 more often and otherwise confirms strongly (0.020)
    lik = np.array([[[0.2, 0.95], [0.8, 0.05]], [[0.95, 0.2], [0.05, 0.8]]])
    belief = TabularBelief([0.25, 0.75], lik)
    rng = np.random.default_rng(0)

    def by_hand(c):
        out_bed = out_ce = 0.0
        for y in (0, 1):
            m = 0.25 * lik[c, y, 0] + 0.75 * lik[c, y, 1]
            q = 0.25 * lik[c, y, 0] / m
            out_bed -= m * h2(q)
            out_ce -= m * (0.25 * math.log(q) + 0.75 * math.log(1 - q))
        return out_bed, out_ce
    bed, ce = zip(*(by_hand(c) for c in (0, 1)), strict=True)
    assert np.allclose(ExpectedEntropy().utilities(belief, [0, 1], rng), bed)
    assert np.allclose(MaxCE().utilities(belief, [0, 1], rng), ce)
    assert ExpectedEntropy().query(belief, [0, 1], rng) == 0
    assert MaxCE().query(belief, [0, 1], rng) == 1


def test_expected_entropy_of_the_queried_factor_alone():
    # catches a per-factor criterion that still adds the other factors' entropy
    model = TabularBelief([0.5, 0.5], np.stack([A1_LIKELIHOOD] * 2)).outcome_model([0, 1])
    offset = np.array([0.0, 5.0])  # the second candidate's joint leaves more entropy elsewhere
    model = type(model)(model.prior, model.log_likelihood, model.mass, offset=offset)
    whole, alone = ExpectedEntropy().score(model), ExpectedEntropy(False).score(model)
    assert alone[0] == pytest.approx(alone[1]) == pytest.approx(-h2(0.1))
    assert whole[1] == pytest.approx(whole[0] - 5.0)


def test_mixture_scales():
    belief = regression_belief()
    cand = np.linspace(0, 1, 11)[:, None]
    rng = np.random.default_rng(0)
    ce, us = MaxCE().utilities(belief, cand, rng), UncertaintySampling().utilities(belief, cand,
                                                                                   rng)
    from scipy.stats import rankdata
    assert np.allclose(Mixture(0.5, "rank").utilities(belief, cand, rng),
                       0.5 * rankdata(ce) / 11 + 0.5 * rankdata(us) / 11)
    z = lambda v: (v - v.mean()) / v.std()  # noqa: E731
    assert np.allclose(Mixture(0.3, "standardise").utilities(belief, cand, rng),
                       0.3 * z(ce) + 0.7 * z(us))
    with pytest.raises(ValueError, match="unknown scale"):
        Mixture(0.5, "log")


def test_x_si_predictive_entropy_after_a_hypothetical_point():
    # catches a wrong rank-one update: every hypothesis refitted with each hypothetical
    # outcome gives the same expected reference entropy (exactly, for regression)
    import copy

    belief = regression_belief()
    C, R = np.linspace(0, 1, 4)[:, None], np.linspace(0, 1, 7)[:, None]
    model = belief.outcome_model(C)
    refit = np.zeros(len(C))
    for i, c in enumerate(C):
        for j, y in enumerate(model.values[i]):
            other = copy.deepcopy(belief)
            other.update(c, y)
            refit[i] += model.mass[i, j] * other.reference_entropy(R)
    assert np.allclose(belief.expected_reference_entropy(C, R), refit, atol=1e-10)
    si = make_strategy("si", reference=R)
    now = belief.reference_entropy(R)
    assert np.allclose(si.utilities(belief, C, None), now - refit, atol=1e-10)


def test_qbc_scores_each_candidate_against_its_own_committee_mean():
    """Two candidates, one where the members agree (score 0) and A.1's where they disagree:
    each candidate's members are compared with that candidate's own mean predictive. Catches a
    QBC that averages the predictives over every candidate and outcome at once."""
    agree = np.array([[0.3, 0.3], [0.7, 0.7]])
    model = TabularBelief([0.5, 0.5], np.stack([agree, A1_LIKELIHOOD])).outcome_model([0, 1])
    kl = 0.1 * math.log(0.1 / 0.5) + 0.9 * math.log(0.9 / 0.5)
    assert QBC().score(model) == pytest.approx([0.0, kl])


def test_the_mixture_weighs_half_and_half_unless_told():
    """Eq. 3.12 with alpha 0.5 and the raw sum by default. Catches another default weight."""
    mix = make_strategy("mix")
    assert (mix.alpha, mix.scale) == (0.5, "raw")
