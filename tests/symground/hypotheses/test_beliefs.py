"""The GP hypothesis belief's outcome model against scikit-learn's predictive densities."""

import numpy as np
from sklearn.gaussian_process.kernels import RBF

from symground.gp import GPRegression
from symground.hypotheses import GPHypothesisBelief, sklearn_outcome_model


def test_regression_belief_matches_scikit_learn_predictive_densities(data):
    X, y, _ = data
    models = [GPRegression(RBF(ls), 0.02) for ls in (0.1, 0.5)]
    belief = GPHypothesisBelief(models)
    for x, t in zip(X[:8], y[:8], strict=True):
        belief.update(x, t)
    cand = np.random.default_rng(4).random((3, 3))
    fast, naive = belief.outcome_model(cand), sklearn_outcome_model(belief, cand)
    assert np.allclose(fast.posterior(), naive.posterior(), atol=1e-8)
