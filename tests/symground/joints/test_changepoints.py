"""Bayesian change-point detection (Fearnhead 2006) against the published bayescd package."""

from functools import partial

import numpy as np
import pytest

from symground.joints.changepoints import (
    ChangePointError,
    bayescd_changepoints,
    changepoint_probabilities,
    most_likely_segmentation,
    normal_gamma_changepoints,
)


def signal(rng, n, levels=(0.0, 3.0, -1.0)):
    parts = np.array_split(np.arange(n), len(levels))
    return np.concatenate([rng.normal(level, 0.5, len(p)) for level, p in
                           zip(levels, parts, strict=True)])


@pytest.mark.parametrize("n,seed,truncate", [(40, 0, -40), (90, 1, -40), (150, 2, -40),
                                             (150, 3, -5)])
def test_bayescd_mode_equals_the_package(n, seed, truncate):
    bcd = pytest.importorskip("bayesian_changepoint_detection.bayesian_models")
    from bayesian_changepoint_detection.offline_likelihoods import StudentT
    from bayesian_changepoint_detection.priors import const_prior

    x = signal(np.random.default_rng(seed), n)
    p = 1.0 / (3 * n)
    _, _, Pcp = bcd.offline_changepoint_detection(x, partial(const_prior, p=p), StudentT(),
                                                  truncate=truncate)
    ours = bayescd_changepoints(x, p, truncate)
    assert ours.shape == (n - 1,)
    assert np.abs(np.exp(Pcp).sum(0) - ours).max() < 1e-6


def test_improper_constant_prior_is_refused():
    x = signal(np.random.default_rng(0), 50)
    with pytest.raises(ChangePointError, match="p \\* n = 12.5 >= 1"):
        bayescd_changepoints(x, 0.25)


def test_normal_gamma_finds_the_changes_and_sums_sensibly():
    x = signal(np.random.default_rng(3), 120)
    cp = normal_gamma_changepoints(x, 0.01)
    assert set(np.argsort(cp)[-2:]) == {39, 79}  # the last points of the first two segments
    assert cp[39] > 0.9 and cp[79] > 0.9
    assert np.all((cp >= 0) & (cp <= 1 + 1e-12))
    flat = normal_gamma_changepoints(np.random.default_rng(4).normal(0, 1, 120), 0.01)
    assert flat.sum() < 0.5


def test_normal_gamma_matches_brute_force_enumeration():
    """All 2^(n-1) segmentations of a short signal, weighted exactly."""
    from itertools import product

    from symground.joints.changepoints import NormalGamma, _normal_gamma_segments

    x = np.array([0.1, -0.2, 2.9, 3.1, 3.0, -1.0])
    n, p = len(x), 0.3
    P = _normal_gamma_segments(x, NormalGamma())
    total, marg, best = 0.0, np.zeros(n - 1), (0.0, None)
    for cuts in product([0, 1], repeat=n - 1):
        bounds = [0] + [i + 1 for i, c in enumerate(cuts) if c] + [n]
        w = 1.0
        for k, (a, b) in enumerate(zip(bounds[:-1], bounds[1:], strict=True)):
            length = b - a
            last = k == len(bounds) - 2
            w *= np.exp(P[a, b - 1]) * ((1 - p) ** (length - 1) * (1 if last else p))
        total += w
        marg += w * np.array(cuts)
        if w > best[0]:
            best = (w, list(zip(bounds[:-1], bounds[1:], strict=True)))
    assert np.allclose(normal_gamma_changepoints(x, p), marg / total, atol=1e-10)
    # the most likely segmentation is the enumeration's heaviest one
    assert most_likely_segmentation(x, p) == best[1]
    assert most_likely_segmentation(x, p) != [(0, n)]  # it is not the trivial answer


def test_bad_signals():
    with pytest.raises(ChangePointError, match="non-finite value at row 2"):
        changepoint_probabilities([1.0, 2.0, np.nan, 1.0])
    with pytest.raises(ChangePointError, match="unknown likelihood"):
        changepoint_probabilities([1.0, 2.0], likelihood="gauss")
