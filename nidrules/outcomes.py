"""Learning the outcomes of one rule from the examples it covers (Pasula et al. 2007, Sec. 5.2).

An outcome (a set of literals over the rule's variables) covers an example when applying it
to the example's state gives the next state: the example's changes, lifted to the rule's
variables, are among its literals and all its literals hold afterwards. Changes that mention
an object the rule does not name can only be explained by the noise outcome.

The search starts from one outcome per distinct change set and greedily removes outcomes or
merges two of them (the union of their literals) while the score improves:
sum_e log(sum_{o covers e} p_o + p_noise * p_min) - alpha * (number of outcome literals).
Probabilities maximise the likelihood subject to summing to one: in closed form (counts) when
no example is covered by two outcomes, otherwise by solving the convex problem with scipy.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize

from .logic import Atom, Literal, State

Lifted = frozenset  # of Literal over the rule's variables


@dataclass(frozen=True)
class CoveredExample:
    """An example a rule covers, with the substitution of the rule's variables."""

    state: State
    next_state: State
    substitution: dict


def lift_changes(example: CoveredExample) -> Lifted | None:
    """The example's changes as literals over the rule's variables (``None`` if a changed
    atom names an object the substitution does not)."""
    inverse = {obj: var for var, obj in example.substitution.items()}
    before, after = example.state.atoms, example.next_state.atoms
    lits = []
    for atom, positive in [(a, True) for a in after - before] + [(a, False)
                                                                   for a in before - after]:
        try:
            lits.append(Literal(Atom(atom.predicate, tuple(inverse[o] for o in atom.args)),
                                positive))
        except KeyError:
            return None
    return frozenset(lits)


def covers(outcome: Lifted, example: CoveredExample, lifted: Lifted | None) -> bool:
    if lifted is None or not lifted <= outcome:
        return False
    if example.next_state.functions != example.state.functions:
        return False
    sub, after = example.substitution, example.next_state.atoms
    for lit in outcome - lifted:  # no-ops: must already hold
        atom = lit.atom.substitute(sub)
        if (atom in after) != lit.positive:
            return False
    return True


def _consistent(outcome: Lifted) -> bool:
    pos = {lit.atom for lit in outcome if lit.positive}
    return not any(lit.atom in pos for lit in outcome if not lit.positive)


def fit_probabilities(cover: np.ndarray, p_min: float, weights: np.ndarray | None = None,
                      noise_floor: float = 0.0) -> tuple[np.ndarray, float, float]:
    """Maximum-likelihood outcome probabilities for a coverage matrix (examples x outcomes),
    each row standing for ``weights`` examples (default 1), with the noise probability at
    least ``noise_floor``. Returns (p, p_noise, log lik)."""
    n, k = cover.shape
    w = np.ones(n) if weights is None else np.asarray(weights, dtype=float)
    if n == 0:
        return np.full(k, 1.0 / (k + 1)), 1.0 / (k + 1), 0.0
    if k == 0 or cover.sum(axis=1).max() <= 1:  # disjoint outcomes: counts
        p = (w[:, None] * cover).sum(axis=0) / w.sum()
        noise = 1.0 - p.sum()
    else:
        p, noise = _solve(cover, p_min, w)
    if noise < noise_floor:  # the problem separates: the other outcomes keep their ratios
        p = p * (1.0 - noise_floor) / max(1.0 - noise, 1e-300)
        noise = noise_floor
    return p, noise, _loglik(cover, p, noise, p_min, w)


def _loglik(cover: np.ndarray, p: np.ndarray, noise: float, p_min: float,
            w: np.ndarray) -> float:
    per = cover @ p + noise * p_min
    with np.errstate(divide="ignore"):
        return float((w * np.log(per)).sum())


def _solve(cover: np.ndarray, p_min: float, w: np.ndarray) -> tuple[np.ndarray, float]:
    """max sum_e w_e log(cover_e . p + p_noise p_min) on the simplex.

    Examples that no outcome covers contribute w log(p_noise p_min); on covered examples the
    noise term is below p_min relative to the rest and is neglected, which makes the problem
    separate: p_noise = (weight of uncovered examples) / (total weight), and p = (1 - p_noise) q
    with q the maximum-likelihood mixture weights of the covered examples, a concave problem
    solved with scipy's SLSQP (started from the counts)."""
    covered = cover.any(axis=1)
    total = w.sum()
    noise = float(w[~covered].sum() / total)
    A, wc = cover[covered].astype(float), w[covered]
    k = cover.shape[1]
    if k == 1:
        return np.array([1.0 - noise]), noise

    def objective(q):
        per = np.maximum(A @ q, 1e-300)
        return -(wc * np.log(per)).sum(), -((wc / per)[:, None] * A).sum(axis=0)

    q0 = (wc[:, None] * A).sum(axis=0) + 1e-3
    q0 /= q0.sum()
    res = minimize(objective, q0, jac=True, method="SLSQP", bounds=[(0.0, 1.0)] * k,
                   constraints=[{"type": "eq", "fun": lambda q: q.sum() - 1.0,
                                 "jac": lambda q: np.ones_like(q)}],
                   options={"ftol": 1e-11, "maxiter": 200})
    q = np.clip(res.x, 0.0, 1.0)
    q /= q.sum()
    return (1.0 - noise) * q, noise


@dataclass(frozen=True)
class LearnedOutcomes:
    outcomes: tuple[tuple[float, Lifted], ...]
    noise: float
    loglik: float
    literals: int

    def score(self, alpha: float) -> float:
        return self.loglik - alpha * self.literals


def learn_outcomes(examples: Sequence[CoveredExample], alpha: float, p_min: float,
                   noise_floor: float = 0.0) -> LearnedOutcomes:
    """The outcome set and probabilities of a rule, by greedy search (see module docstring).

    Coverage is computed as matrix products over the universe of the examples' lifted change
    literals: outcome o covers example e iff e's changes are in o and o's literals hold in e's
    next state."""
    lifted = [lift_changes(e) for e in examples]
    universe = sorted({lit for lt in lifted if lt is not None for lit in lt}, key=str)
    position = {lit: k for k, lit in enumerate(universe)}
    n, U = len(examples), len(universe)
    changes = np.zeros((n, U), dtype=np.int32)
    holds = np.zeros((n, U), dtype=np.int32)
    explainable = np.array([lt is not None for lt in lifted], dtype=bool)
    for i, (e, lt) in enumerate(zip(examples, lifted, strict=True)):
        if lt is None or e.next_state.functions != e.state.functions:
            explainable[i] = False
            continue
        for lit in lt:
            changes[i, position[lit]] = 1
        after, sub = e.next_state.atoms, e.substitution
        for k, lit in enumerate(universe):
            if all(v in sub for v in lit.atom.args):
                holds[i, k] = (lit.atom.substitute(sub) in after) == lit.positive
    outcomes = sorted({lt for lt in lifted if lt is not None}, key=_order)
    context = _Coverage(changes, holds, explainable, position, p_min, noise_floor)
    best = context.evaluate(outcomes, alpha)
    while outcomes:
        candidates = [outcomes[:i] + outcomes[i + 1:] for i in range(len(outcomes))]
        for i in range(len(outcomes)):
            for j in range(i + 1, len(outcomes)):
                merged = outcomes[i] | outcomes[j]
                if _consistent(merged):
                    rest = [o for k, o in enumerate(outcomes) if k not in (i, j)]
                    if merged not in rest:
                        candidates.append(sorted([*rest, merged], key=_order))
        scored = [(context.evaluate(c, alpha), c) for c in candidates]
        top, chosen = max(scored, key=lambda sc: sc[0].score(alpha))
        if top.score(alpha) <= best.score(alpha) + 1e-9:
            break
        best, outcomes = top, chosen
    return best


def _order(outcome: Lifted) -> tuple:
    return (len(outcome), sorted(str(lit) for lit in outcome))


class _Coverage:
    """Coverage matrices and memoised probability fits for one rule's examples."""

    def __init__(self, changes, holds, explainable, position, p_min, noise_floor) -> None:
        self.changes, self.holds, self.explainable = changes, holds, explainable
        self.position, self.p_min, self.noise_floor = position, p_min, noise_floor
        self.fits: dict[bytes, tuple] = {}

    def matrix(self, outcomes) -> np.ndarray:
        O = np.zeros((len(outcomes), len(self.position)), dtype=np.int32)
        for k, o in enumerate(outcomes):
            for lit in o:
                O[k, self.position[lit]] = 1
        missing = self.changes @ (1 - O).T  # changes the outcome does not make
        impossible = (1 - self.holds) @ O.T  # outcome literals that do not hold afterwards
        return (missing == 0) & (impossible == 0) & self.explainable[:, None]

    def evaluate(self, outcomes, alpha) -> LearnedOutcomes:
        cover = self.matrix(outcomes)
        patterns, counts = np.unique(cover, axis=0, return_counts=True) if len(cover) else (
            cover, np.zeros(0, dtype=int))
        key = patterns.tobytes() + counts.tobytes() + bytes([cover.shape[1]])
        if key not in self.fits:
            self.fits[key] = fit_probabilities(patterns, self.p_min, counts, self.noise_floor)
        p, noise, ll = self.fits[key]
        kept = tuple((float(pi), o) for pi, o in zip(p, outcomes, strict=True))
        literals = sum(len(o) for o in outcomes)
        return LearnedOutcomes(kept, float(noise), ll if math.isfinite(ll) else -math.inf,
                               literals)
