"""Symbol learning curves (thesis Sec. 5.6.2, Experiment 1, Fig. 5.2).

For a symbol (upright, on, close, inside) every strategy starts from one positive example
and queries the oracle Q times from a pool of physically feasible samples; after each query
the classifier is tested on random feasible test samples (and on a class-balanced subset of
them). Pools come from the ``worlds`` sampler and are built once per experiment, so that all
runs, resumed or not, see the same data; a run draws its candidates, its reference points and
its first positive example from its own seed.
"""

from __future__ import annotations

import math
from dataclasses import replace
from functools import lru_cache
from pathlib import Path

import numpy as np

from worlds import ObjectParams, PoolRequest, ProposalParams, sample_pool

from ..grounding.features import pool_samples
from ..grounding.symbols import DEFAULT_ARITY, SECOND_KIND, GroundedSymbol, SymbolBelief
from ..grounding.teacher import oracle_labels, teach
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


def _pool_request(symbol: str, samples: int, seed: int) -> PoolRequest:
    s = POOL_SETTINGS[symbol]
    arity = DEFAULT_ARITY[symbol]
    n = s["objects"]
    per_scene = n if arity == 1 else (n * s["trays"] if symbol == "inside" else n * (n - 1))
    return PoolRequest(count=math.ceil(samples / per_scene), n_objects=n, seed=seed,
                       objects=ObjectParams(trays=s["trays"],
                                            box_weight=s.get("box_weight", 1.0)),
                       proposal=replace(ProposalParams(), **s["proposal"]), block=25)


def labelled_samples(symbol: str, samples: int, seed: int, jobs: int = 1):
    """(features, labels) of at least ``samples`` groundings of ``symbol`` in feasible scenes
    (exactly ``samples``: the surplus of the last scene is dropped)."""
    scenes = sample_pool(_pool_request(symbol, samples, seed), jobs=jobs).scenes
    data = pool_samples(scenes, DEFAULT_ARITY[symbol], SECOND_KIND.get(symbol))
    y = oracle_labels(scenes, data, symbol)
    return data.X[:samples], y[:samples]


def build_data(config: dict, path: Path, jobs: int = 1) -> Path:
    """The candidate and test samples of an experiment, saved once to ``path`` (npz)."""
    if not path.exists():
        X_pool, y_pool = labelled_samples(config["symbol"], config["candidates"],
                                          config["seed"] * 2 + 1, jobs)
        X_test, y_test = labelled_samples(config["symbol"], config["test"],
                                          config["seed"] * 2 + 2, jobs)
        tmp = path.with_suffix(".tmp.npz")
        np.savez(tmp, X_pool=X_pool, y_pool=y_pool, X_test=X_test, y_test=y_test)
        tmp.replace(path)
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


def run(config: dict, index: int, seed: np.random.SeedSequence) -> list[dict]:
    data = _load(config["data"])
    X_pool, y_pool, X_test, y_test = data["X_pool"], data["y_pool"], data["X_test"], data["y_test"]
    setup_seed, *strategy_seeds = seed.spawn(1 + len(config["strategies"]))
    rng = np.random.default_rng(setup_seed)
    reference = X_pool[rng.choice(len(X_pool), min(config["references"], len(X_pool)),
                                  replace=False)]
    first = int(rng.choice(np.flatnonzero(y_pool == 1)))
    balanced = balanced_subset(y_test, rng)
    rows = []
    for name, s_seed in zip(config["strategies"], strategy_seeds, strict=True):
        srng = np.random.default_rng(s_seed)
        symbol = GroundedSymbol.for_pool(config["symbol"], X_pool)
        belief = SymbolBelief(symbol)
        strategy = make(name, reference, config.get("refine", 0))
        belief.update(X_pool[first], y_pool[first])
        asked = np.zeros(len(X_pool), dtype=bool)
        asked[first] = True
        rows += teach(belief, strategy, X_pool, lambda i: (X_pool[i], y_pool[i]),
                      config["queries"], srng, asked,
                      lambda q, s=symbol, n=name: _measure(s, n, q, X_test, y_test, balanced))
    return rows


def _measure(symbol: GroundedSymbol, strategy: str, query: int, X_test, y_test,
             balanced) -> dict:
    """Classification rate on the test samples and on their class-balanced subset."""
    correct = (symbol.predict_proba(X_test) > 0.5) == (y_test == 1)
    return {"strategy": strategy, "query": query, "rate": float(correct.mean()),
            "balanced_rate": float(correct[balanced].mean()),
            "positives": int(symbol.model.y.sum())}
