"""Information measures over discrete distributions, vectorised over leading axes (nats).

Distributions lie along the last axis. ``0 log 0`` is taken as 0; a zero in the second
argument of a cross entropy where the first has mass gives ``inf``, as it should.
"""

from __future__ import annotations

import numpy as np
from scipy.special import entr, roots_hermitenorm, xlogy

TINY = 1e-300


def entropy(p: np.ndarray) -> np.ndarray:
    """H[p] = -sum p log p over the last axis."""
    return entr(p).sum(axis=-1)


def cross_entropy(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """H[p; q] = -sum p log q over the last axis (Eq. 3.6)."""
    return -xlogy(p, q).sum(axis=-1)


def kl_divergence(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """D_KL[p || q] = H[p; q] - H[p] (Eq. A.11)."""
    return cross_entropy(p, q) - entropy(p)


def normalize(weights: np.ndarray, axis: int = -1) -> np.ndarray:
    """Scale non-negative weights to sum to one along ``axis``."""
    total = weights.sum(axis=axis, keepdims=True)
    return weights / np.maximum(total, TINY)


def normalize_log(log_weights: np.ndarray, axis: int = -1) -> np.ndarray:
    """exp(log_weights) normalised along ``axis``, computed stably."""
    shifted = log_weights - np.max(log_weights, axis=axis, keepdims=True)
    return normalize(np.exp(shifted), axis=axis)


def gauss_hermite(order: int) -> tuple[np.ndarray, np.ndarray]:
    """Nodes z and weights w with sum w f(z) ~ E[f(Z)] for Z ~ N(0, 1) (probabilists')."""
    z, w = roots_hermitenorm(order)
    return z, w / w.sum()


def gaussian_entropy(variance: np.ndarray) -> np.ndarray:
    """H[N(mu, s^2)] = 1/2 log(2 pi e s^2) (Eq. 3.10)."""
    return 0.5 * np.log(2.0 * np.pi * np.e * np.maximum(variance, TINY))


def bernoulli_entropy(p: np.ndarray) -> np.ndarray:
    """Entropy of a Bernoulli(p) variable, elementwise."""
    return entr(p) + entr(1.0 - p)
