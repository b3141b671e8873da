"""Learning the outcomes of one rule from the examples it covers (Pasula et al. 2007, Sec. 5.2).

An outcome (a set of literals over the rule's variables) covers an example when applying it
to the example's state gives the next state: the example's changes, lifted to the rule's
variables, are among its literals and all its literals hold afterwards. Changes that mention
an object the rule does not name can only be explained by the noise outcome.

A rule's examples enter as an :class:`OutcomeTable`: every distinct pattern (lifted changes,
and which of the other candidate literals hold afterwards) with its count, so that the work
does not grow with the number of examples. The search starts from one outcome per distinct
change set and greedily removes outcomes or merges two of them (the union of their literals)
while the score improves: the log likelihood of the examples minus ``alpha`` per outcome
literal. Probabilities maximise the likelihood subject to summing to one: in closed form
(counts) when no example is covered by two outcomes, otherwise by solving the convex problem
with scipy; every rule keeps a noise probability of at least ``noise_floor``.

Two likelihoods (``criterion``):

* ``"likelihood"``: Pasula et al.'s, sum_e log(sum_{o covers e} p_o + p_noise * p_min) with
  the maximum-likelihood probabilities;
* ``"loo"`` (beyond the paper): the leave-one-out log likelihood, each example predicted by
  the probabilities fitted to the rule's other examples. An outcome seen once is then worth
  nothing (its example is noise to the others), and a rule with few examples is worth little:
  the held-out cost of rules whose outcome sets are too small for their data.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .logic import Atom, Literal, State

Lifted = frozenset  # of Literal over the rule's variables
CRITERIA = ("loo", "likelihood")


@dataclass(frozen=True)
class CoveredExample:
    """An example a rule covers, with the substitution of the rule's variables."""

    state: State
    next_state: State
    substitution: dict


def lift_changes(example: CoveredExample) -> Lifted | None:
    """The example's changes as literals over the rule's variables (``None`` if a changed
    atom names an object the substitution does not, or a function value changed)."""
    if example.next_state.functions != example.state.functions:
        return None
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


def holds_after(literal: Literal, example: CoveredExample) -> bool:
    """Whether a literal over the rule's variables holds in the example's next state."""
    return (literal.atom.substitute(example.substitution) in example.next_state.atoms) \
        == literal.positive


def covers(outcome: Lifted, example: CoveredExample, lifted: Lifted | None) -> bool:
    if lifted is None or not lifted <= outcome:
        return False
    return all(holds_after(lit, example) for lit in outcome - lifted)


@dataclass(frozen=True)
class OutcomeTable:
    """A rule's examples by pattern: ``changes[k]`` (``None``: only noise explains them),
    ``holds[k]`` (the literals of ``universe`` that hold afterwards) and ``counts[k]``."""

    changes: tuple[Lifted | None, ...]
    holds: tuple[frozenset, ...]
    counts: tuple[int, ...]

    @classmethod
    def from_examples(cls, examples: Sequence[CoveredExample]) -> OutcomeTable:
        lifted = [lift_changes(e) for e in examples]
        universe = sorted({lit for lt in lifted if lt is not None for lit in lt}, key=str)
        rows: dict[tuple, int] = {}
        for e, lt in zip(examples, lifted, strict=True):
            holds = frozenset(lit for lit in universe if holds_after(lit, e)) \
                if lt is not None else frozenset()
            rows[(lt, holds)] = rows.get((lt, holds), 0) + 1
        return cls(tuple(k[0] for k in rows), tuple(k[1] for k in rows), tuple(rows.values()))

    @property
    def size(self) -> int:
        return sum(self.counts)

    def cover(self, outcomes: Sequence[Lifted]) -> np.ndarray:
        """Patterns x outcomes: whether the outcome covers the pattern's examples."""
        out = np.zeros((len(self.counts), len(outcomes)), dtype=bool)
        for k, (changes, holds) in enumerate(zip(self.changes, self.holds, strict=True)):
            if changes is None:
                continue
            for j, o in enumerate(outcomes):
                out[k, j] = changes <= o and (o - changes) <= holds
        return out


def fit_probabilities(cover: np.ndarray, p_min: float, weights: np.ndarray | None = None,
                      noise_floor: float = 0.0) -> tuple[np.ndarray, float, float]:
    """Maximum-likelihood outcome probabilities for a coverage matrix (examples x outcomes),
    each row standing for ``weights`` examples (default 1), with the noise probability at
    least ``noise_floor``. Returns (p, p_noise, log lik)."""
    n, k = cover.shape
    w = np.ones(n) if weights is None else np.asarray(weights, dtype=float)
    if n == 0 or w.sum() <= 0:
        return np.zeros(k), 1.0, 0.0
    cover, w = _grouped(cover, w)
    if k == 0 or cover.sum(axis=1).max() <= 1:  # disjoint outcomes: counts
        p = (w[:, None] * cover).sum(axis=0) / w.sum()
        noise = 1.0 - p.sum()
    else:
        P, noises = _solve(cover, p_min, w)
        p, noise = P[0], float(noises[0])
    p, noise = _floored(p, noise, noise_floor)
    return p, noise, _loglik(cover, p, noise, p_min, w)


def _grouped(cover: np.ndarray, weights: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The distinct rows of a cover matrix that have weight, with their summed weights: the
    likelihoods depend on a row only through its cover, so that examples covered alike are
    fitted (and left out) once."""
    keep = weights > 0
    cover, weights = cover[keep], weights[keep]
    if len(cover) < 2 or cover.shape[1] > 62:
        return cover, weights
    codes = cover.astype(np.int64) @ (np.int64(1) << np.arange(cover.shape[1], dtype=np.int64))
    distinct, first, inverse = np.unique(codes, return_index=True, return_inverse=True)
    return cover[first], np.bincount(inverse, weights=weights, minlength=len(distinct))


def _floored(p: np.ndarray, noise: float, noise_floor: float) -> tuple[np.ndarray, float]:
    """Raise the noise probability to the floor; the other outcomes keep their ratios (the
    maximum-likelihood problem separates)."""
    if noise < noise_floor:
        p = p * (1.0 - noise_floor) / max(1.0 - noise, 1e-300)
        noise = noise_floor
    return p, noise


def _loglik(cover: np.ndarray, p: np.ndarray, noise: float, p_min: float,
            w: np.ndarray) -> float:
    per = cover @ p + noise * p_min
    with np.errstate(divide="ignore"):
        return float((w * np.log(per)).sum())


def loo_loglik(cover: np.ndarray, p_min: float, weights: np.ndarray,
               noise_floor: float = 0.0) -> float:
    """The leave-one-out log likelihood: each example (row, ``weights`` examples each) under
    the maximum-likelihood probabilities of the others. With no other example, nothing is
    known and the example is noise (``p_min``)."""
    cover, w = _grouped(cover, np.asarray(weights, dtype=float))
    total = w.sum()
    if total <= 1:
        return float(total * math.log(p_min))
    n, k = cover.shape
    if k == 0 or cover.sum(axis=1).max() <= 1:  # disjoint: counts minus the example, closed form
        c = w @ cover
        mine = cover @ np.ones(k) > 0
        p_own = np.where(mine, (cover @ c - 1.0) / (total - 1.0), 0.0)
        noise = np.where(mine, 1.0 - (c.sum() - 1.0) / (total - 1.0),
                         1.0 - c.sum() / (total - 1.0))
        low = noise < noise_floor
        scale = np.where(low, (1.0 - noise_floor) / np.maximum(1.0 - noise, 1e-300), 1.0)
        noise = np.where(low, noise_floor, noise)
        per = p_own * scale + noise * p_min
        with np.errstate(divide="ignore"):
            return float((w * np.log(per)).sum())
    full, full_noise = _solve(cover, p_min, w)
    start = full[0] / max(1.0 - full_noise[0], 1e-300)
    rest = np.tile(w, (n, 1)) - np.eye(n)  # row r: the examples without one of row r's
    P, noise = _solve(cover, p_min, rest, start)
    low = noise < noise_floor
    scale = np.where(low, (1.0 - noise_floor) / np.maximum(1.0 - noise, 1e-300), 1.0)
    noise = np.where(low, noise_floor, noise)
    per = (P * cover).sum(axis=1) * scale + noise * p_min
    return float((w * np.log(np.maximum(per, 1e-300))).sum())


def _solve(cover: np.ndarray, p_min: float, weights: np.ndarray,
           start: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """max sum_e w_e log(cover_e . p + p_noise p_min) on the simplex, for each row of
    ``weights`` (a batch of weightings of the same examples; returns p per row and p_noise).

    Examples that no outcome covers contribute w log(p_noise p_min); on covered examples the
    noise term is below p_min relative to the rest and is neglected, which makes the problem
    separate: p_noise = (weight of uncovered examples) / (total weight), and p = (1 - p_noise) q
    with q the maximum-likelihood mixture weights of the covered examples, a concave problem
    solved by EM (q_j <- mean over examples of the share of outcome j), all weightings at
    once, until no log likelihood changes by more than 1e-10 per example."""
    W = np.atleast_2d(np.asarray(weights, dtype=float))
    covered = cover.any(axis=1)
    total = W.sum(axis=1)
    noise = W[:, ~covered].sum(axis=1) / total
    A, Wc = cover[covered].astype(float), W[:, covered]
    k = cover.shape[1]
    mass = Wc.sum(axis=1, keepdims=True)
    if not A.shape[0]:
        return np.full((len(W), k), 0.0), noise
    used = A.any(axis=0)
    first = np.where(used, 1.0, 0.0) if start is None else np.where(used, start + 1e-9, 0.0)
    Q = np.tile(first / first.sum(), (len(W), 1))
    safe = np.maximum(mass, 1e-300)
    tolerance = 1e-9 * safe[:, 0]
    last = np.full(len(W), -math.inf)
    for _ in range(5000):
        per = np.maximum(Q @ A.T, 1e-300)
        ll = (Wc * np.log(per)).sum(axis=1)
        Q = Q * ((Wc / per) @ A) / safe
        if ((ll - last) < tolerance).all():
            break
        last = ll
    return (1.0 - noise)[:, None] * Q, noise


@dataclass(frozen=True)
class LearnedOutcomes:
    """A rule's outcomes with maximum-likelihood probabilities, its noise probability, the
    log likelihood of its examples under the criterion, and its number of outcome literals."""

    outcomes: tuple[tuple[float, Lifted], ...]
    noise: float
    loglik: float
    literals: int

    def score(self, alpha: float) -> float:
        return self.loglik - alpha * self.literals


def table_loglik(table: OutcomeTable, outcomes: Sequence[Lifted], p_min: float,
                 noise_floor: float, criterion: str,
                 probabilities: tuple[Sequence[float], float] | None = None) -> float:
    """The log likelihood of a table's examples under the criterion (``probabilities``:
    (p, p_noise) given instead of fitted, for ``"likelihood"`` only)."""
    cover = table.cover(outcomes)
    w = np.asarray(table.counts, dtype=float)
    if criterion == "loo":
        return loo_loglik(cover, p_min, w, noise_floor)
    if probabilities is None:
        return fit_probabilities(cover, p_min, w, noise_floor)[2]
    p, noise = probabilities
    return _loglik(cover, np.asarray(p, dtype=float), noise, p_min, w)


def learn_outcomes(table: OutcomeTable, alpha: float, p_min: float, noise_floor: float = 0.0,
                   criterion: str = "likelihood") -> LearnedOutcomes:
    """The outcome set and probabilities of a rule, by greedy search (see module docstring).

    Two kinds of candidates are not scored, as a better one is always scored beside them:
    under ``"loo"``, the starting outcomes that cover a single example (to leave-one-out
    such an example is noise whether the outcome is there or not, and the outcome only takes
    probability from the others); and a merge whose union covers no example beyond those of
    one of the two outcomes (removing the other outcome covers as much with fewer
    literals)."""
    search = _OutcomeSearch(table, p_min, noise_floor, criterion)
    outcomes = sorted({c for c in table.changes if c is not None}, key=_order)
    if criterion == "loo" and outcomes:
        seen = search.weights @ table.cover(outcomes)
        outcomes = [o for o, n in zip(outcomes, seen, strict=True) if n > 1]
    best = search.loglik(outcomes) - alpha * _literals(outcomes)
    while outcomes:
        columns = table.cover(outcomes)
        candidates = [outcomes[:i] + outcomes[i + 1:] for i in range(len(outcomes))]
        for i in range(len(outcomes)):
            for j in range(i + 1, len(outcomes)):
                merged = outcomes[i] | outcomes[j]
                if not _consistent(merged):
                    continue
                rest = [o for k, o in enumerate(outcomes) if k not in (i, j)]
                if merged in rest:
                    continue
                col = table.cover([merged])[:, 0]
                if not (col & ~columns[:, i]).any() or not (col & ~columns[:, j]).any():
                    continue
                candidates.append(sorted([*rest, merged], key=_order))
        scored = [(search.loglik(c) - alpha * _literals(c), c) for c in candidates]
        top, chosen = max(scored, key=lambda sc: sc[0])
        if top <= best + 1e-9:
            break
        best, outcomes = top, chosen
    return search.learned(outcomes)


def _literals(outcomes: Sequence[Lifted]) -> int:
    return sum(len(o) for o in outcomes)


def _consistent(outcome: Lifted) -> bool:
    pos = {lit.atom for lit in outcome if lit.positive}
    return not any(lit.atom in pos for lit in outcome if not lit.positive)


def _order(outcome: Lifted) -> tuple:
    return (len(outcome), sorted(str(lit) for lit in outcome))


class _OutcomeSearch:
    """One table's coverage matrices and memoised log likelihoods."""

    def __init__(self, table: OutcomeTable, p_min: float, noise_floor: float,
                 criterion: str) -> None:
        self.table, self.p_min, self.noise_floor = table, p_min, noise_floor
        self.criterion = criterion
        self.weights = np.asarray(table.counts, dtype=float)
        self.logliks: dict[bytes, float] = {}

    def loglik(self, outcomes: Sequence[Lifted]) -> float:
        """The table's log likelihood under the criterion with these outcomes."""
        cover = self.table.cover(outcomes)
        key = cover.tobytes() + bytes([cover.shape[1]])
        if key not in self.logliks:
            if self.criterion == "loo":
                ll = loo_loglik(cover, self.p_min, self.weights, self.noise_floor)
            else:
                ll = fit_probabilities(cover, self.p_min, self.weights, self.noise_floor)[2]
            self.logliks[key] = ll if math.isfinite(ll) else -math.inf
        return self.logliks[key]

    def learned(self, outcomes: Sequence[Lifted]) -> LearnedOutcomes:
        """The outcomes with their maximum-likelihood probabilities."""
        p, noise, _ = fit_probabilities(self.table.cover(outcomes), self.p_min, self.weights,
                                        self.noise_floor)
        kept = tuple((float(pi), o) for pi, o in zip(p, outcomes, strict=True))
        return LearnedOutcomes(kept, float(noise), self.loglik(outcomes), _literals(outcomes))


def with_seen_once(learned: LearnedOutcomes, table: OutcomeTable, p_min: float,
                   noise_floor: float) -> LearnedOutcomes:
    """The outcomes with every change set of the table that none of them covers added, and
    maximum-likelihood probabilities refitted (beyond Pasula et al.). Leave-one-out finds
    an outcome seen once worth nothing, which is right for choosing a rule's structure but
    not for predicting: an outcome seen once in n examples is likelier than noise
    (``p_min``) when it comes back, and costs the others a share of 1/n when it does not."""
    outcomes = [o for _, o in learned.outcomes]
    cover = table.cover(outcomes)
    extra = sorted({c for c, row in zip(table.changes, cover, strict=True)
                    if c is not None and not row.any() and c not in outcomes}, key=_order)
    if not extra:
        return learned
    outcomes += extra
    p, noise, _ = fit_probabilities(table.cover(outcomes), p_min,
                                    np.asarray(table.counts, dtype=float), noise_floor)
    return LearnedOutcomes(tuple((float(pi), o) for pi, o in zip(p, outcomes, strict=True)),
                           float(noise), learned.loglik, _literals(outcomes))


def with_no_change(learned: LearnedOutcomes, examples: int, count: float) -> LearnedOutcomes:
    """The outcomes with "no change" added where they lack it, as if it had been seen
    ``count`` times among the rule's ``examples`` (beyond Pasula et al.): its probability is
    count / (examples + count) of the mass that is not noise, and the other outcomes keep
    their ratios. Every action can fail, and a rule that was never seen failing would put
    its first failure on held-out data down to noise (p_min); the share vanishes with data."""
    if count <= 0 or not learned.outcomes or any(not o for _, o in learned.outcomes):
        return learned
    q = count / (examples + count)
    kept = ((q * (1.0 - learned.noise), frozenset()),) + tuple(
        (p * (1.0 - q), o) for p, o in learned.outcomes)
    return LearnedOutcomes(kept, learned.noise, learned.loglik, learned.literals)


def rounded(probabilities: Sequence[float], noise_floor: float = 0.0
            ) -> tuple[tuple[float, ...], float]:
    """Outcome probabilities rounded for printing, and the noise probability that completes
    them to one: three decimals (libPRADA's own files), more where the smallest non-zero
    probability would keep fewer than two significant digits; outcomes that round to zero
    are given zero. The noise probability keeps at least ``noise_floor`` (taken from the
    largest outcome if rounding ate into it)."""
    p = [float(x) for x in probabilities]
    positive = [x for x in p if x > 0]
    decimals = 3
    if positive:
        decimals = min(max(3, 1 - math.floor(math.log10(min(positive)))), 12)
    r = [round(x, decimals) for x in p]
    noise = round(1.0 - sum(r), decimals)
    floor = math.ceil(noise_floor * 10 ** decimals - 1e-9) / 10 ** decimals
    if r and noise < floor:
        k = max(range(len(r)), key=lambda i: r[i])
        r[k] = round(r[k] - (floor - noise), decimals)
        noise = round(1.0 - sum(r), decimals)
    return tuple(r), max(noise, 0.0)
