"""Symbol learning curves (thesis Sec. 5.6.2, Experiment 1, Fig. 5.2).

For a symbol (upright, on, close, inside) every strategy starts from one positive example
and queries the oracle Q times from a pool of physically feasible samples; after each query
the classifier is tested on random feasible test samples (and on a class-balanced subset of
them). Pools come from the ``worlds`` sampler and are built once per experiment, so that all
runs, resumed or not, see the same data; a run draws its candidates, its reference points and
its first positive example from its own seed.
"""

from __future__ import annotations

import io
import math
from dataclasses import dataclass, replace
from functools import lru_cache
from pathlib import Path

import numpy as np

from cliargs import ConfigError, name_list, number, positive_int, write_atomic
from cliargs.settings import fixed, setting, to_dict
from runner import Configured, Results, Summary, fresh_folder
from worlds import ObjectParams, PoolRequest, ProposalParams, sample_pool

from ..grounding.features import FEATURE_SETS, pool_samples
from ..grounding.questioning import ask_questions, oracle_labels
from ..grounding.symbols import DEFAULT_ARITY, SECOND_KIND, GroundedSymbol, SymbolBelief
from ..results import (
    RATE,
    Metric,
    comparison_lines,
    plot_curves,
    strategy_summary,
    write_csv,
)
from ..strategies import GlobalEntropy, LocalEntropy, Random

SYMBOLS = ("upright", "on", "close", "inside")
STRATEGIES = ("local", "global", "random")

# Scenes each symbol is learned in: a few objects; stacks for `on`, objects side by side for
# `close`, a tray for `inside`.
POOL_SETTINGS = {
    "upright": {"objects": 3, "proposal": {"p_lying": 0.5}, "trays": 0},
    "on": {"objects": 2, "proposal": {"p_stack": 0.9, "p_lying": 0.15}, "trays": 0,
           "box_weight": 2.0},
    "close": {"objects": 2, "proposal": {"p_touching": 0.6}, "trays": 0},
    "inside": {"objects": 1, "proposal": {"p_in_tray": 0.5}, "trays": 1},
}



@dataclass(frozen=True)
class CurvesConfig:
    """A symbol's learning curves: which strategies, how many queries, how many candidate and
    test samples (drawn once per experiment, from ``data_seed``, into the file ``data``)."""

    symbol: str = setting(choices=SYMBOLS,
                          help="a symbol the oracle knows (use 'teach' for new symbols)")
    strategies: tuple[str, ...] = setting(STRATEGIES, type=name_list(STRATEGIES, "strategies"),
                                          help="strategies; the first is compared with the "
                                               "others")
    queries: int = setting(30, type=positive_int, help="queries per run")
    test: int = setting(5000, type=positive_int, help="test samples")
    candidates: int = setting(500, type=positive_int, help="candidate pool size")
    references: int = setting(100, type=positive_int,
                              help="reference points of the global criterion")
    features: str = setting("objects-pairs", choices=FEATURE_SETS,
                            help="a binary symbol's features: objects-pairs (both objects' and "
                                 "the pair's), pairs (the pair's, Sec. 5.6.1), mirrored-pairs "
                                 "(the pair's, the horizontal offset in absolute value)")
    refine: int = setting(0, type=number(int, 0),
                          help="global criterion: score its best K candidates again by "
                               "refitting")
    data_seed: int = fixed(0)  # the experiment's master seed
    data: str | None = fixed(None, identity=False)  # the samples' file (build_data), named
    # after the settings that decide it, so that a moved folder still resumes

    def __post_init__(self) -> None:
        if self.candidates <= self.queries:
            raise ConfigError(f"--candidates {self.candidates} is too few for --queries "
                              f"{self.queries}: each query asks a new candidate, after the "
                              "first example")

    def data_file(self, out: Path) -> Path:
        """Where the experiment's samples are kept in its folder ``out``."""
        kind = "" if self.features == "objects-pairs" else f"_{self.features}"
        return out / (f"samples_{self.symbol}_{self.data_seed}_{self.candidates}_"
                      f"{self.test}{kind}.npz")


def _pool_request(symbol: str, samples: int, seed: int) -> PoolRequest:
    s = POOL_SETTINGS[symbol]
    arity = DEFAULT_ARITY[symbol]
    n = s["objects"]
    per_scene = n if arity == 1 else (n * s["trays"] if symbol == "inside" else n * (n - 1))
    return PoolRequest(count=math.ceil(samples / per_scene), n_objects=n, seed=seed,
                       objects=ObjectParams(trays=s["trays"],
                                            box_weight=s.get("box_weight", 1.0)),
                       proposal=replace(ProposalParams(), **s["proposal"]), block=25)


def labelled_samples(symbol: str, samples: int, seed: int, jobs: int = 1,
                     features: str = "objects-pairs"):
    """(features, labels) of at least ``samples`` groundings of ``symbol`` in feasible scenes
    (exactly ``samples``: the surplus of the last scene is dropped)."""
    scenes = sample_pool(_pool_request(symbol, samples, seed), jobs=jobs).scenes
    data = pool_samples(scenes, DEFAULT_ARITY[symbol], SECOND_KIND.get(symbol), features)
    y = oracle_labels(scenes, data, symbol)
    return data.X[:samples], y[:samples]


def build_data(config: CurvesConfig, path: Path, jobs: int = 1) -> Path:
    """The candidate and test samples of an experiment, saved once to ``path`` (npz)."""
    if not path.exists():
        X_pool, y_pool = labelled_samples(config.symbol, config.candidates,
                                          config.data_seed * 2 + 1, jobs, config.features)
        X_test, y_test = labelled_samples(config.symbol, config.test,
                                          config.data_seed * 2 + 2, jobs, config.features)
        data = io.BytesIO()
        np.savez(data, X_pool=X_pool, y_pool=y_pool, X_test=X_test, y_test=y_test)
        write_atomic(path, data.getvalue())
    return path


def positives(path: Path) -> int:
    """How many of an experiment's candidate samples (:func:`build_data`) are positive."""
    with np.load(path) as data:
        return int(np.sum(data["y_pool"] == 1))


@lru_cache(maxsize=4)
def _load(path: str):
    data = np.load(path)
    return {k: data[k] for k in data.files}


def balanced_subset(y: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Indices of an equal number of positive and negative samples."""
    pos, neg = np.flatnonzero(y == 1), np.flatnonzero(y == 0)
    n = min(len(pos), len(neg))
    return np.concatenate([rng.choice(pos, n, replace=False), rng.choice(neg, n, replace=False)])


def make(name: str, reference: np.ndarray, refine: int = 0):
    if name == "local":
        return LocalEntropy()
    if name == "global":
        return GlobalEntropy(reference, refine)
    if name == "random":
        return Random()
    raise ValueError(f"unknown strategy {name!r}; expected one of {', '.join(STRATEGIES)}")


def run(config: CurvesConfig, index: int, seed: np.random.SeedSequence) -> list[dict]:
    data = _load(config.data)
    X_pool, y_pool, X_test, y_test = data["X_pool"], data["y_pool"], data["X_test"], data["y_test"]
    setup_seed, *strategy_seeds = seed.spawn(1 + len(config.strategies))
    rng = np.random.default_rng(setup_seed)
    reference = X_pool[rng.choice(len(X_pool), min(config.references, len(X_pool)),
                                  replace=False)]
    first = int(rng.choice(np.flatnonzero(y_pool == 1)))
    balanced = balanced_subset(y_test, rng)
    rows = []
    for name, s_seed in zip(config.strategies, strategy_seeds, strict=True):
        srng = np.random.default_rng(s_seed)
        symbol = GroundedSymbol.for_pool(config.symbol, X_pool, features=config.features)
        belief = SymbolBelief(symbol)
        strategy = make(name, reference, config.refine)
        belief.update(X_pool[first], y_pool[first])
        asked = np.zeros(len(X_pool), dtype=bool)
        asked[first] = True
        rows += ask_questions(belief, strategy, X_pool, lambda i: (X_pool[i], y_pool[i]),
                      config.queries, srng, asked,
                      lambda q, s=symbol, n=name: _measure(s, n, q, X_test, y_test, balanced))
    return rows


def _measure(symbol: GroundedSymbol, strategy: str, query: int, X_test, y_test,
             balanced) -> dict:
    """Classification rate on the test samples and on their class-balanced subset."""
    correct = (symbol.predict_proba(X_test) > 0.5) == (y_test == 1)
    return {"strategy": strategy, "query": query, "rate": float(correct.mean()),
            "balanced_rate": float(correct[balanced].mean()),
            "positives": int(symbol.model.y.sum())}


METRICS = [Metric("rate", "classification rate", *RATE),
           Metric("balanced_rate", "class-balanced rate", *RATE)]


@dataclass(frozen=True)
class CurvesExperiment(Configured):
    """Runs of every strategy on one symbol's samples; then the curves and the summary."""

    config: CurvesConfig

    @classmethod
    def prepared(cls, config: CurvesConfig, out: Path, jobs: int = 1) -> CurvesExperiment:
        """The experiment with its samples drawn into ``out`` (once: a rerun finds them); a
        candidate pool without a positive example, which every run starts from, is refused
        and leaves no new folder behind."""
        data = config.data_file(out)
        with fresh_folder(out):
            out.mkdir(parents=True, exist_ok=True)
            build_data(config, data, jobs=jobs)
            if not positives(data):
                raise ConfigError(f"--candidates {config.candidates}: the candidate samples "
                                  f"hold no positive example of {config.symbol}, which every "
                                  "run starts from; give more candidates")
        return cls(replace(config, data=str(data.resolve())))

    @property
    def name(self) -> str:
        return f"curves-{self.config.symbol}"

    def run(self, index: int, seed: np.random.SeedSequence) -> list[dict]:
        return run(self.config, index, seed)

    def finish(self, results: Results, out: Path) -> Summary:
        rows = results.rows
        write_csv(rows, out / "curves.csv")
        plot_curves(rows, METRICS, out / "curves.png", f"learning {self.config.symbol}",
                    band="std")
        summary = {"symbol": self.config.symbol, "runs": results.runs,
                   "config": to_dict(self.config), **strategy_summary(rows, METRICS)}
        lines = ([f"wrote {out}/curves.csv, curves.png and summary.json; {results.describe()}"]
                 + [f"  {name:7s} final rate {st['rate']['final']:.3f}, mean over queries "
                    f"{st['rate']['mean_over_queries']:.3f}"
                    for name, st in summary["strategies"].items()]
                 + comparison_lines(summary["comparisons"], summary["compared_with"]))
        return Summary(summary, lines)
