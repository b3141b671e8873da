"""A belief over finitely many hypotheses with tabulated likelihoods p(y | x, theta).

The smallest instance of the belief protocol: candidates are indices into a table of
likelihoods (candidate, outcome, hypothesis). It serves worked examples such as Appendix A.1
of the thesis and tests of the strategies' mathematics.
"""

from __future__ import annotations

import numpy as np

from .belief import OutcomeModel
from .information import normalize


class TabularBelief:
    """p(theta | D) over H hypotheses; ``likelihood[c, y, h] = p(y | candidate c, theta_h)``."""

    def __init__(self, prior, likelihood) -> None:
        self.posterior = normalize(np.asarray(prior, dtype=float))
        self.likelihood = np.asarray(likelihood, dtype=float)
        if self.likelihood.ndim != 3 or self.likelihood.shape[2] != len(self.posterior):
            raise ValueError("likelihood must have shape (candidates, outcomes, hypotheses)")
        if not np.allclose(self.likelihood.sum(1), 1.0):
            raise ValueError("likelihood[c, :, h] must sum to 1 over the outcomes")

    def hypothesis_posterior(self) -> np.ndarray:
        return self.posterior

    def outcome_model(self, candidates) -> OutcomeModel:
        index = np.asarray(candidates, dtype=int).reshape(-1)
        lik = self.likelihood[index]
        prior = np.broadcast_to(self.posterior, (len(index), len(self.posterior)))
        mass = (lik * self.posterior).sum(-1)
        with np.errstate(divide="ignore"):
            return OutcomeModel(prior, np.log(lik), mass)

    def update(self, query, outcome) -> None:
        self.posterior = normalize(self.posterior * self.likelihood[int(query), int(outcome)])
