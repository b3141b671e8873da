"""Chapter 3: beliefs over Gaussian-process hypotheses, scored by the shared strategies."""

from .beliefs import GPHypothesisBelief, refit_outcome_model, sklearn_outcome_model

__all__ = ["GPHypothesisBelief", "refit_outcome_model", "sklearn_outcome_model"]
