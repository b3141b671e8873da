"""Grounded relational symbols (thesis Sec. 5.3): a predicate and a GP classifier,
p(p(o) | x_o) = sig(f(x_o)) (Eq. 5.2), with the belief the active learners query.

The classifier is binary GP classification with the Laplace approximation on standardised
features (:class:`~symground.gp.GPClassification`: scikit-learn's algorithm, which it matches,
but it also fits a single class, as the thesis's start from one positive example needs, and
updates by one point cheaply).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from sklearn.gaussian_process.kernels import RBF, ConstantKernel
from sklearn.preprocessing import StandardScaler

from cliargs import ConfigError, FileError, write_atomic
from nidrules import Atom
from worlds import Scene

from ..belief import OutcomeModel
from ..gp import GPClassification, probit_approximation
from ..information import bernoulli_entropy
from .features import scene_samples

SECOND_KIND = {"inside": "tray"}  # the kind of object a binary symbol's second argument is
DEFAULT_ARITY = {"upright": 1, "on": 2, "close": 2, "inside": 2}


def default_kernel(dimensions: int, amplitude: float = 4.0, length_scale: float | None = None):
    """Amplitude * RBF on standardised features; the length scale grows with sqrt(dims)."""
    ls = 0.6 * np.sqrt(dimensions) if length_scale is None else length_scale
    return ConstantKernel(amplitude, "fixed") * RBF(ls, length_scale_bounds="fixed")


@dataclass
class GroundedSymbol:
    """A predicate with arity, a feature scaler and a GP classifier over the features (of a
    binary symbol, in one of :data:`~symground.grounding.features.FEATURE_SETS`)."""

    predicate: str
    arity: int
    scaler: StandardScaler
    kernel: object = None
    features: str = "objects-pairs"
    model: GPClassification = field(init=False)

    def __post_init__(self) -> None:
        if self.arity not in (1, 2):
            raise ValueError(f"symbols are unary or binary, got arity {self.arity}")
        if self.kernel is None:
            self.kernel = default_kernel(self.scaler.n_features_in_)
        self.model = GPClassification(self.kernel)

    @classmethod
    def for_pool(cls, predicate: str, samples: np.ndarray, arity: int | None = None,
                 kernel=None, features: str = "objects-pairs") -> GroundedSymbol:
        """A symbol whose feature scaling is fitted to a pool of (unlabelled) samples, made
        in the feature set ``features``."""
        arity = DEFAULT_ARITY.get(predicate, 2) if arity is None else arity
        return cls(predicate, arity, StandardScaler().fit(samples), kernel, features)

    @property
    def second_kind(self) -> str | None:
        return SECOND_KIND.get(self.predicate)

    def transform(self, X: np.ndarray) -> np.ndarray:
        return self.scaler.transform(np.atleast_2d(X))

    # ---- learning ------------------------------------------------------------------------

    def add(self, x: np.ndarray, label: bool) -> None:
        self.model.add(self.transform(x)[0], int(label))

    def fit(self, X: np.ndarray, y) -> GroundedSymbol:
        self.model.fit(self.transform(X), np.asarray(y, dtype=int))
        return self

    @property
    def n_examples(self) -> int:
        return self.model.n

    # ---- using ---------------------------------------------------------------------------

    def predict_proba(self, X: np.ndarray) -> np.ndarray:
        """P(the predicate holds) for each sample (Eq. 5.2 under the Laplace posterior)."""
        return self.model.predict_proba(self.transform(X))

    def probabilities(self, scene: Scene) -> dict[tuple[str, ...], float]:
        """The probability of the predicate for every object (or ordered pair) of a scene."""
        X, groundings = scene_samples(scene, self.arity, self.second_kind, self.features)
        if not groundings:
            return {}
        return dict(zip(groundings, self.predict_proba(X).tolist(), strict=True))

    def state(self, scene: Scene, threshold: float = 0.5
              ) -> tuple[frozenset[Atom], dict[Atom, float]]:
        """The symbolic state t (atoms whose probability exceeds ``threshold``) with the
        probability of every grounding."""
        probs = {Atom(self.predicate, g): p for g, p in self.probabilities(scene).items()}
        return frozenset(a for a, p in probs.items() if p > threshold), probs

    # ---- saving --------------------------------------------------------------------------

    def to_dict(self) -> dict:
        return {"predicate": self.predicate, "arity": self.arity,
                "scaler": {"mean": self.scaler.mean_.tolist(),
                           "scale": self.scaler.scale_.tolist()},
                "kernel": {"amplitude": float(self.kernel.k1.constant_value),
                           "length_scale": float(self.kernel.k2.length_scale)},
                "features": self.features,
                "X": self.model.X.tolist(), "y": self.model.y.astype(int).tolist()}

    def save(self, path: str | Path) -> None:
        write_atomic(Path(path), json.dumps(self.to_dict()))

    @classmethod
    def load(cls, path: str | Path) -> GroundedSymbol:
        try:
            d = json.loads(Path(path).read_text())
        except (OSError, ValueError) as e:
            raise FileError.at(path, 0, 0, f"not a saved symbol ({e})") from None
        return cls.from_dict(d, str(path))

    @classmethod
    def from_dict(cls, d: dict, where: str = "the symbol") -> GroundedSymbol:
        """The symbol :meth:`to_dict` describes, its classifier fitted again to its
        examples."""
        try:
            scaler = StandardScaler()
            scaler.mean_ = np.array(d["scaler"]["mean"])
            scaler.scale_ = np.array(d["scaler"]["scale"])
            scaler.var_ = scaler.scale_**2
            scaler.n_features_in_ = len(scaler.mean_)
            k = d["kernel"]
            symbol = cls(d["predicate"], int(d["arity"]), scaler,
                         default_kernel(len(scaler.mean_), k["amplitude"], k["length_scale"]),
                         d.get("features", "objects-pairs"))
            X, y = np.array(d["X"], dtype=float), np.array(d["y"], dtype=int)
        except (ValueError, KeyError, TypeError) as e:
            raise ConfigError(f"{where}: not a saved symbol ({e})") from None
        if len(y):
            symbol.model.fit(X.reshape(len(y), -1), y)
        return symbol


class SymbolBelief:
    """The belief of one grounded symbol, for the shared strategies: one hypothesis, outcomes
    "no" and "yes" (LocalEntropy, Eq. 5.5), and the predictive entropy at reference points
    now and after a hypothetical answer (GlobalEntropy, Eq. 5.3-5.4), by rank-one updates.
    Candidates and references are raw (unscaled) feature rows."""

    def __init__(self, symbol: GroundedSymbol) -> None:
        self.symbol = symbol

    def hypothesis_posterior(self) -> np.ndarray:
        return np.ones(1)

    def update(self, query: np.ndarray, outcome) -> None:
        self.symbol.add(query, bool(outcome))

    def outcome_model(self, candidates: np.ndarray) -> OutcomeModel:
        p = np.clip(self.symbol.predict_proba(candidates), 1e-12, 1 - 1e-12)
        mass = np.stack([1 - p, p], axis=1)
        return OutcomeModel(np.ones((len(p), 1)), np.log(mass)[:, :, None], mass)

    def reference_entropy(self, reference: np.ndarray) -> float:
        return float(bernoulli_entropy(self.symbol.predict_proba(reference)).sum())

    def expected_reference_entropy(self, candidates: np.ndarray,
                                   reference: np.ndarray) -> np.ndarray:
        model = self.symbol.model
        C, R = self.symbol.transform(candidates), self.symbol.transform(reference)
        means, variances = model.hypothetical_latent(C, R, dtype=np.float32)
        after = bernoulli_entropy(probit_approximation(means, variances)).sum(-1,
                                                                             dtype=np.float64)
        p = model.predict_proba(C)
        return (1 - p) * after[0] + p * after[1]

    def exact_expected_reference_entropy(self, candidates: np.ndarray,
                                         reference: np.ndarray) -> np.ndarray:
        """The same expectation by refitting the classifier for every candidate and label."""
        return refit_expected_reference_entropy(self.symbol, candidates, reference)


def refit_expected_reference_entropy(symbol: GroundedSymbol, candidates: np.ndarray,
                                     reference: np.ndarray) -> np.ndarray:
    """The expected reference entropy by refitting the classifier for every candidate and
    label (each refit warm-started from the current mode): the global criterion as the thesis
    computed it, and the benchmark's baseline."""
    C, R = symbol.transform(candidates), symbol.transform(reference)
    p = symbol.model.predict_proba(C)
    out = np.empty(len(C))
    for k, c in enumerate(C):
        out[k] = sum(weight * bernoulli_entropy(symbol.model.refitted(c, label)
                                                .predict_proba(R)).sum()
                     for label, weight in ((0, 1 - p[k]), (1, p[k])))
    return out
