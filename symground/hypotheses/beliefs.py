"""A belief over a finite set of Gaussian-process hypotheses (thesis Ch. 3).

Each hypothesis is a GP with fixed hyperparameters; p(theta | D) is proportional to the prior
times the (Laplace, for classification) marginal likelihood. The belief after a hypothetical
outcome y at x needs no refit: p(theta | D, x, y) is proportional to p(theta | D) times the
change of the marginal likelihood, which is the predictive density of y for regression (exact)
and the rank-one Laplace evidence gain for classification (:meth:`GPClassification.evidence_gain`).
Continuous outcomes are integrated by Gauss-Hermite quadrature on every hypothesis's predictive
Gaussian, so the mixture p(y | x, D) is integrated exactly for polynomials of low degree.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy.special import logsumexp
from sklearn.gaussian_process import GaussianProcessClassifier

from ..belief import OutcomeModel
from ..gp import GPClassification, GPRegression, probit_approximation
from ..information import (
    bernoulli_entropy,
    gauss_hermite,
    gaussian_entropy,
    normalize,
    normalize_log,
)

GPModel = GPRegression | GPClassification


class GPHypothesisBelief:
    """p(theta | D) over GP hypotheses that all see the same data."""

    def __init__(self, models: Sequence[GPModel], prior: np.ndarray | None = None,
                 quadrature_order: int = 8) -> None:
        kinds = {type(m) for m in models}
        if len(kinds) != 1:
            raise ValueError("hypotheses must all be regression or all classification models")
        self.models = list(models)
        self.classification = kinds == {GPClassification}
        self.log_prior = np.log(normalize(np.ones(len(models)) if prior is None
                                          else np.asarray(prior, dtype=float)))
        self.quadrature = gauss_hermite(quadrature_order)

    @property
    def n_hypotheses(self) -> int:
        return len(self.models)

    def log_evidence(self) -> np.ndarray:
        return np.array([m.log_marginal_likelihood for m in self.models])

    def hypothesis_posterior(self) -> np.ndarray:
        return normalize_log(self.log_prior + self.log_evidence())

    def update(self, query: np.ndarray, outcome) -> None:
        for m in self.models:
            m.add(query, outcome)

    def outcome_model(self, candidates: np.ndarray) -> OutcomeModel:
        candidates = np.atleast_2d(candidates)
        w = self.hypothesis_posterior()
        n, H = len(candidates), self.n_hypotheses
        prior = np.broadcast_to(w, (n, H))
        if self.classification:
            # log likelihood (n, 2, H): the Laplace evidence gain of each label
            gains = np.stack([m.evidence_gain(candidates) for m in self.models], axis=-1)
            mass = normalize_log(logsumexp(gains + np.log(w), axis=-1))
            return OutcomeModel(prior, gains, mass)
        means, variances = zip(*(m.predict(candidates) for m in self.models), strict=True)
        mean, var = np.stack(means, 1), np.stack(variances, 1)  # (n, H)
        z, gh = self.quadrature
        values = (mean[:, :, None] + np.sqrt(var)[:, :, None] * z).reshape(n, -1)  # (n, H*K)
        mass = (w[:, None] * gh[None, :]).reshape(-1)[None, :].repeat(n, 0)
        log_density = (-0.5 * (values[:, :, None] - mean[:, None, :]) ** 2 / var[:, None, :]
                       - 0.5 * np.log(2 * np.pi * var[:, None, :]))  # (n, J, H)
        return OutcomeModel(prior, log_density, mass, values)

    # ---- the predictive entropy at reference points: x_SI (Eq. 3.9) -------------------------

    def reference_entropy(self, reference: np.ndarray) -> float:
        """sum_r H[p(y | x_r, D)] of the mixture predictive: exact for labels; for regression
        the entropy of the Gaussian with the mixture's mean and variance (an upper bound)."""
        w = self.hypothesis_posterior()
        if self.classification:
            p = np.stack([m.predict_proba(reference) for m in self.models], 1) @ w
            return float(bernoulli_entropy(p).sum())
        means, variances = zip(*(m.predict(reference) for m in self.models), strict=True)
        return float(_mixture_entropy(w, np.stack(means, 1), np.stack(variances, 1)).sum())

    def expected_reference_entropy(self, candidates: np.ndarray,
                                   reference: np.ndarray) -> np.ndarray:
        """E_y[sum_r H[p(y | x_r, D u {(x, y)})]] for every candidate x: every hypothesis
        updated by one point without refitting (regression: exactly, by the posterior
        covariance; classification: the rank-one Laplace update), and the hypothesis weights
        by the same hypothetical outcome (the outcome model's posterior)."""
        C, R = np.atleast_2d(candidates), np.atleast_2d(reference)
        model = self.outcome_model(C)
        post = model.posterior()  # (n, J, H)
        if self.classification:
            p = np.empty(post.shape[:2] + (len(R),))  # (n, 2, R)
            per = []
            for m in self.models:
                means, variances = m.hypothetical_latent(C, R)  # (2, n, R)
                per.append(np.swapaxes(probit_approximation(means, variances), 0, 1))
            per = np.stack(per, -1)  # (n, 2, R, H)
            p = (per * post[:, :, None, :]).sum(-1)
            after = bernoulli_entropy(p).sum(-1)  # (n, 2)
        else:
            mean, var = [], []
            for m in self.models:
                mu_c, s_c, mu_r, v_r, cov = m.predict_jointly(C, R)
                gain = cov / s_c[:, None]  # (n, R)
                shift = model.values - mu_c[:, None]  # (n, J)
                mean.append(mu_r[None, None, :] + gain[:, None, :] * shift[:, :, None])
                var.append(np.broadcast_to(np.maximum(v_r - gain**2 * s_c[:, None], 1e-12)
                                           [:, None, :], mean[-1].shape))
            M, V = np.stack(mean, -1), np.stack(var, -1)  # (n, J, R, H)
            after = _mixture_entropy(post[:, :, None, :], M, V).sum(-1)  # (n, J)
        return (model.mass * after).sum(1)

    def predict(self, X: np.ndarray) -> np.ndarray:
        """The posterior-weighted prediction (Eq. 3.15): the mean of y for regression, the
        probability of class 1 for classification."""
        w = self.hypothesis_posterior()
        if self.classification:
            per = np.stack([m.predict_proba(X) for m in self.models], 1)
        else:
            per = np.stack([m.predict(X)[0] for m in self.models], 1)
        return per @ w

def _mixture_entropy(weights: np.ndarray, means: np.ndarray, variances: np.ndarray
                     ) -> np.ndarray:
    """Entropy of the Gaussian with the mean and variance of a Gaussian mixture (weights,
    means and variances along the last axis): an upper bound on the mixture's entropy."""
    mean = (weights * means).sum(-1)
    second = (weights * (variances + means**2)).sum(-1)
    return gaussian_entropy(np.maximum(second - mean**2, 1e-12))


def sklearn_outcome_model(belief: GPHypothesisBelief, candidates: np.ndarray) -> OutcomeModel:
    """The same outcome model from scikit-learn alone, as one would write it without the
    belief's updates: for regression one fit per hypothesis and its predictive density at
    every quadrature outcome (the change of the marginal likelihood, exactly); for
    classification, where the Laplace evidence has no closed-form update, one refit per
    hypothesis, candidate and label. The baseline the fast belief is measured against."""
    candidates = np.atleast_2d(candidates)
    fast = belief.outcome_model(candidates)
    if not belief.classification:
        log_lik = np.empty(fast.log_likelihood.shape)  # (n, J, H)
        for h, model in enumerate(belief.models):
            mean, std = model.to_sklearn().predict(candidates, return_std=True)
            var = std**2 + model.noise  # of a new noisy observation
            log_lik[:, :, h] = (-0.5 * (fast.values - mean[:, None]) ** 2 / var[:, None]
                                - 0.5 * np.log(2 * np.pi * var[:, None]))
        return OutcomeModel(fast.prior, log_lik, fast.mass, fast.values)

    def sklearn_refit(model: GPClassification, x: np.ndarray, label: int) -> float:
        X = np.vstack([model.X, x]) if model.n else x[None, :]
        Y = np.append(model.y, label).astype(int)
        if len(set(Y)) < 2:  # scikit-learn needs both classes
            return GPClassification(model.kernel).fit(X, Y).log_marginal_likelihood
        return GaussianProcessClassifier(model.kernel, optimizer=None).fit(
            X, Y).log_marginal_likelihood_value_
    return _refit_outcome_model(belief, candidates, sklearn_refit)


def refit_outcome_model(belief: GPHypothesisBelief, candidates: np.ndarray) -> OutcomeModel:
    """The classification outcome model by refitting each hypothesis's Laplace classifier for
    every candidate and label, each refit warm-started from the current mode
    (:meth:`GPClassification.refitted`): what the rank-one evidence gains replace, done as
    well as refitting can be done. The baseline of ``bench_maxce`` for classification."""
    if not belief.classification:
        raise ValueError("refit_outcome_model is for classification beliefs; a regression "
                         "belief's outcome model is exact without refits")
    return _refit_outcome_model(belief, np.atleast_2d(candidates),
                                lambda model, x, label: model.refitted(x, label)
                                .log_marginal_likelihood)


def _refit_outcome_model(belief: GPHypothesisBelief, candidates: np.ndarray,
                         refit) -> OutcomeModel:
    """The outcome model whose evidence changes are ``refit(model, x, label)``'s log
    marginal likelihoods minus the current ones."""
    fast = belief.outcome_model(candidates)
    n, J, H = fast.log_likelihood.shape
    log_lik = np.empty((n, J, H))
    base = belief.log_evidence()
    for h, model in enumerate(belief.models):
        for i, x in enumerate(candidates):
            for label in (0, 1):
                log_lik[i, label, h] = refit(model, x, label) - base[h]
    mass = normalize_log(logsumexp(log_lik + np.log(fast.prior[:, None, :]), axis=-1))
    return OutcomeModel(fast.prior, log_lik, mass)
