"""Bayesian change-point detection, the exact offline recursion of Fearnhead (2006).

A signal is a sequence of segments, each i.i.d. Gaussian with its own unknown mean and
variance. With a prior g(l) on segment lengths, Fearnhead's backward recursion

    Q[t] = log p(x[t:] | a segment starts at t)
         = logsumexp_{s >= t} ( P[t, s] + Q[s + 1] + log g(s - t + 1) ),  plus the last segment,

(P[t, s]: log marginal likelihood of x[t..s] as one segment) marginalises the number of
change points exactly; a forward recursion over segment starts then gives the posterior
probability p(C_t | x) that a segment ends at t (a change between t and t + 1).

Two segment likelihoods:

* ``normal-gamma``: the exact marginal likelihood under a Normal-Gamma prior on mean and
  precision (its predictive is Student-t), with a geometric prior on segment lengths
  (parameter p); every P[t, s] comes from cumulative sums, so the whole computation is O(n^2)
  vectorised.
* ``bayescd``: the plug-in Student-t segment likelihood and constant prior of the published
  ``bayescd`` package (0.4), reproduced to its numbers, slicing quirks included (its P[t, s]
  for s < n - 1 covers x[t..s+1], and a segment to the end counts one point too many); its
  p(C_t) are ``exp(Pcp).sum(0)``. A constant prior p with p * n >= 1 is
  improper (the package then silently returns NaN); it is refused here.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.special import gammaln, logsumexp

from cliargs import ConfigError

LIKELIHOODS = ("normal-gamma", "bayescd")


class ChangePointError(ConfigError):
    """A signal or prior the recursion cannot use (the message says why)."""


@dataclass(frozen=True)
class NormalGamma:
    """Prior of a segment's mean mu and precision lam: mu | lam ~ N(mu0, 1 / (kappa0 lam)),
    lam ~ Gamma(alpha0, beta0)."""

    mu0: float = 0.0
    kappa0: float = 1.0
    alpha0: float = 1.0
    beta0: float = 1.0


def _normal_gamma_segments(x: np.ndarray, prior: NormalGamma) -> np.ndarray:
    """P[t, s] = log p(x[t..s]) for all t <= s (upper triangle; -inf below)."""
    n = len(x)
    c1 = np.concatenate([[0.0], np.cumsum(x)])
    c2 = np.concatenate([[0.0], np.cumsum(x * x)])
    t = np.arange(n)[:, None]
    e = np.arange(1, n + 1)[None, :]  # exclusive end
    m = (e - t).astype(float)
    valid = m > 0
    m = np.where(valid, m, 1.0)
    s1, s2 = c1[e] - c1[t], c2[e] - c2[t]
    mean = s1 / m
    ss = np.maximum(s2 - s1 * mean, 0.0)
    k0, a0, b0, mu0 = prior.kappa0, prior.alpha0, prior.beta0, prior.mu0
    kn, an = k0 + m, a0 + m / 2
    bn = b0 + 0.5 * ss + k0 * m * (mean - mu0) ** 2 / (2 * kn)
    P = (gammaln(an) - gammaln(a0) + a0 * np.log(b0) - an * np.log(bn)
         + 0.5 * np.log(k0 / kn) - 0.5 * m * np.log(2 * np.pi))
    return np.where(valid, P, -np.inf)


def _geometric_log_prior(n: int, p: float) -> tuple[np.ndarray, np.ndarray]:
    """log g(l) and log(1 - G(l - 1)) (the last segment lasting at least l) for l = 0..n."""
    if not 0.0 < p < 1.0:
        raise ChangePointError(f"the change-point prior p must lie in (0, 1), got {p}")
    l = np.arange(n + 1)
    log_g = np.where(l >= 1, np.log(p) + (l - 1) * np.log1p(-p), -np.inf)
    log_tail = np.where(l >= 1, (l - 1) * np.log1p(-p), 0.0)
    return log_g, log_tail


def normal_gamma_changepoints(x: np.ndarray, p: float = 0.01,
                              prior: NormalGamma = NormalGamma()) -> np.ndarray:
    """p(change between t and t + 1 | x) for t = 0..n-2, exactly (O(n^2), vectorised)."""
    x = _signal(x)
    n = len(x)
    if n < 2:
        return np.zeros(0)
    P = _normal_gamma_segments(x, prior)
    log_g, log_tail = _geometric_log_prior(n, p)
    Q = np.empty(n + 1)
    Q[n] = 0.0
    lengths = np.arange(1, n + 1)
    for t in range(n - 1, -1, -1):
        s = np.arange(t, n - 1)  # segment t..s followed by a new segment at s + 1
        inner = P[t, s] + Q[s + 1] + log_g[lengths[: len(s)]]
        last = P[t, n - 1] + log_tail[n - t]
        Q[t] = np.logaddexp(logsumexp(inner) if len(s) else -np.inf, last)
    # forward: A[u] = log p(x[:u], a segment starts at u)
    A = np.full(n + 1, -np.inf)
    A[0] = 0.0
    for u in range(1, n):
        starts = np.arange(u)
        A[u] = logsumexp(A[starts] + P[starts, u - 1] + log_g[u - starts])
    return np.exp(A[1:n] + Q[1:n] - Q[0])


def most_likely_segmentation(x: np.ndarray, p: float = 0.01,
                             prior: NormalGamma = NormalGamma()) -> list[tuple[int, int]]:
    """The segmentation of highest posterior under the normal-gamma model (the Viterbi form
    of the recursion above): segments as (first index, index after the last)."""
    x = _signal(x)
    n = len(x)
    if n == 0:
        return []
    P = _normal_gamma_segments(x, prior)
    log_g, log_tail = _geometric_log_prior(n, p)
    best = np.full(n + 1, -np.inf)  # best log p(x[:u], a segment starts at u)
    best[0] = 0.0
    back = np.zeros(n + 1, dtype=int)
    for u in range(1, n):
        starts = np.arange(u)
        scores = best[starts] + P[starts, u - 1] + log_g[u - starts]
        back[u] = int(np.argmax(scores))
        best[u] = scores[back[u]]
    starts = np.arange(n)
    start = int(np.argmax(best[starts] + P[starts, n - 1] + log_tail[n - starts]))
    segments = [(start, n)]
    while start > 0:
        segments.append((int(back[start]), start))
        start = int(back[start])
    return segments[::-1]


def _bayescd_tail(x: np.ndarray, t: int) -> float:
    """bayescd's likelihood of x[t:] as one segment: it slices past the end, so it counts
    one point more than there are (n - t + 1) in the mean and the Student-t parameters."""
    seg = x[t:]
    e = len(seg) + 1
    mean = seg.sum() / e
    muT, nuT, alphaT = e * mean / (1 + e), 1.0 + e, 1.0 + e / 2
    betaT = 1.0 + 0.5 * ((seg - mean) ** 2).sum() + (e / (1 + e)) * (mean**2 / 2)
    scale = (betaT * (nuT + 1)) / (alphaT * nuT)
    prob = np.log1p((seg - muT) ** 2 / (nuT * scale)).sum()
    lgA = gammaln((nuT + 1) / 2) - np.log(np.sqrt(np.pi * nuT * scale)) - gammaln(nuT / 2)
    return float(e * lgA - (nuT + 1) / 2 * prob)


def _bayescd_segment(x: np.ndarray, t: int, stop: int) -> np.ndarray:
    """bayescd's plug-in Student-t log likelihood of x[t:e] for every e in t+1..stop."""
    seg = x[t:stop]
    e = np.arange(1, len(seg) + 1)  # segment lengths
    c1, c2 = np.cumsum(seg), np.cumsum(seg * seg)
    mean = c1 / e
    muT = e * mean / (1 + e)
    nuT = 1.0 + e
    alphaT = 1.0 + e / 2
    betaT = 1.0 + 0.5 * np.maximum(c2 - c1 * mean, 0.0) + (e / (1 + e)) * (mean**2 / 2)
    scale = (betaT * (nuT + 1)) / (alphaT * nuT)
    # sum_{i < e} log(1 + (x_i - muT_e)^2 / (nuT_e scale_e)), for all e at once
    diff = seg[:, None] - muT[None, :]
    terms = np.log1p(diff**2 / (nuT * scale)[None, :])  # point i, segment length e_k
    prob = np.triu(terms).sum(axis=0)  # only the points i < e_k belong to the segment
    lgA = gammaln((nuT + 1) / 2) - np.log(np.sqrt(np.pi * nuT * scale)) - gammaln(nuT / 2)
    return e * lgA - (nuT + 1) / 2 * prob


def bayescd_changepoints(x: np.ndarray, p: float = 0.25, truncate: float = -40.0
                         ) -> np.ndarray:
    """bayescd 0.4's ``exp(Pcp).sum(0)`` for ``offline_changepoint_detection(x,
    partial(const_prior, p=p), StudentT(), truncate)``, computed in O(n^2) (its own code
    takes O(n^3))."""
    x = _signal(x)
    n = len(x)
    if n < 2:
        return np.zeros(0)
    if p * n >= 1.0:
        raise ChangePointError(
            f"a constant change-point prior p = {p:g} on {n} points sums to p * n = {p * n:g}"
            " >= 1 and is improper (bayescd returns NaN here); use p < 1 / n "
            f"= {1 / n:.3g}, or the normal-gamma likelihood with its geometric prior")
    g = np.log(p)
    G = np.log(p * np.arange(1, n + 1))  # log sum_{k <= t} p
    # P[t, s]: s < n-1 covers x[t..s+1]; s = n-1 covers x[t..n-1] (as bayescd)
    P = np.full((n, n), -np.inf)
    Q = np.zeros(n)
    P[n - 1, n - 1] = _bayescd_tail(x, n - 1)
    Q[n - 1] = P[n - 1, n - 1]
    block = 64
    for t in range(n - 2, -1, -1):
        running, s0 = -np.inf, t
        done = False
        while not done and s0 < n - 1:
            s_end = min(s0 + block, n - 1)
            lik = _bayescd_segment(x, t, min(s_end + 1, n))  # lengths 1..: x[t:t+k]
            s = np.arange(s0, s_end)
            P_block = lik[s - t + 1]  # x[t..s+1] has s - t + 2 points -> index s - t + 1
            summand = P_block + Q[s + 1] + g
            acc = np.logaddexp.accumulate(np.concatenate([[running], summand]))[1:]
            stop = np.flatnonzero(summand - acc < truncate)
            k = stop[0] + 1 if len(stop) else len(s)
            P[t, s[:k]] = P_block[:k]
            running = acc[k - 1]
            done = len(stop) > 0
            s0 = s_end
            block *= 2
        block = 64
        P[t, n - 1] = _bayescd_tail(x, t)
        Gt = G[n - 1 - t]
        anti = np.log(1 - np.exp(Gt)) if Gt < -1e-15 else np.log(-Gt)
        Q[t] = np.logaddexp(running, P[t, n - 1] + anti)
    # sum over j of P(j-th change point at t), by the linear recursion of those sums
    m = n - 1
    R = np.zeros(m)
    first = P[0, :m] + Q[1:m + 1] + g - Q[0]
    for t in range(m):
        i = np.arange(1, t + 1)
        terms = P[i, t] + Q[t + 1] + g - Q[i]
        R[t] = np.exp(first[t]) + (R[i - 1] * np.exp(terms)).sum()
    return np.nan_to_num(R, nan=0.0)


def _signal(x) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    if x.ndim == 2 and x.shape[1] == 1:
        x = x[:, 0]
    if x.ndim != 1:
        raise ChangePointError(f"expected a one-column signal, got shape {x.shape}")
    if not np.all(np.isfinite(x)):
        bad = int(np.flatnonzero(~np.isfinite(x))[0])
        raise ChangePointError(f"the signal has a non-finite value at row {bad}: {x[bad]}")
    return x


def changepoint_probabilities(x, likelihood: str = "normal-gamma", p: float | None = None,
                              truncate: float = -40.0) -> np.ndarray:
    """p(C_t | x), t = 0..n-2, with either segment likelihood (see the module docstring).
    Default priors: geometric p = 0.01 (normal-gamma); constant p = 0.5 / n (bayescd, the
    largest round value that keeps its constant prior proper)."""
    if likelihood == "normal-gamma":
        return normal_gamma_changepoints(x, 0.01 if p is None else p)
    if likelihood == "bayescd":
        n = len(_signal(x))
        return bayescd_changepoints(x, 0.5 / max(n, 1) if p is None else p, truncate)
    raise ChangePointError(f"unknown likelihood {likelihood!r}; expected "
                           f"{' or '.join(LIKELIHOODS)}")
