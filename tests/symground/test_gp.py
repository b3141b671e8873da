"""The incremental GPs agree with scikit-learn, and the hypothetical updates with refits."""

import numpy as np
import pytest
from sklearn.gaussian_process import GaussianProcessClassifier, GaussianProcessRegressor
from sklearn.gaussian_process.kernels import RBF, Matern

from symground.gp import GammaExponential, GPClassification, GPRegression


def test_incremental_regression_equals_sklearn(data):
    X, y, _ = data
    gp = GPRegression(Matern(0.4, nu=1.5), noise=0.02)
    for x, t in zip(X, y, strict=True):
        gp.add(x, t)
    ref = GaussianProcessRegressor(Matern(0.4, nu=1.5), alpha=0.02, optimizer=None).fit(X, y)
    assert gp.log_marginal_likelihood == pytest.approx(ref.log_marginal_likelihood_value_,
                                                       rel=1e-10)
    Xt = np.random.default_rng(1).random((7, 3))
    mean, var = gp.predict(Xt)
    ref_mean, ref_std = ref.predict(Xt, return_std=True)
    assert np.allclose(mean, ref_mean) and np.allclose(var, ref_std**2 + 0.02)


def test_laplace_classification_equals_sklearn(data):
    X, _, labels = data
    gp = GPClassification(RBF(0.3)).fit(X, labels.astype(int))
    ref = GaussianProcessClassifier(RBF(0.3), optimizer=None).fit(X, labels.astype(int))
    assert gp.log_marginal_likelihood == pytest.approx(ref.log_marginal_likelihood_value_,
                                                       rel=1e-8)
    Xt = np.random.default_rng(2).random((50, 3))
    assert np.abs(gp.predict_proba(Xt) - ref.predict_proba(Xt)[:, 1]).max() < 0.01


def test_classification_with_one_class_or_none():
    gp = GPClassification(RBF(0.3))
    assert np.allclose(gp.predict_proba(np.zeros((2, 2))), 0.5)
    gp.add(np.array([0.5, 0.5]), 1)
    p = gp.predict_proba(np.array([[0.5, 0.5], [5.0, 5.0]]))
    assert p[0] > 0.55 and p[1] == pytest.approx(0.5, abs=1e-6)
    with pytest.raises(ValueError, match="labels must be 0 or 1"):
        gp.fit(np.zeros((1, 2)), [2])


def test_rank_one_laplace_gain_is_close_to_refitting(data):
    X, _, labels = data
    gp = GPClassification(RBF(0.3)).fit(X, labels.astype(int))
    cand = np.random.default_rng(3).random((40, 3))
    gains = gp.evidence_gain(cand)
    refits = np.array([[GPClassification(RBF(0.3)).fit(np.vstack([X, x]),
                                                       np.append(labels, y)).log_marginal_likelihood
                        - gp.log_marginal_likelihood for y in (0, 1)] for x in cand])
    assert np.abs(gains - refits).max() < 0.1
    assert np.abs(gains - refits).mean() < 0.03


def test_gamma_exponential_kernel():
    X = np.array([[0.0], [1.0], [3.0]])
    K = GammaExponential(length_scale=2.0, gamma=0.4)(X)
    assert K[0, 1] == pytest.approx(np.exp(-(0.5**0.4)))
    assert np.allclose(np.diag(K), 1.0)
    assert np.allclose(GammaExponential(1.0, 1.0)(X), Matern(1.0, nu=0.5)(X))
