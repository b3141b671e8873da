"""Time per query of the Ch. 3 strategies over GP hypothesis beliefs.

1000 candidates, 7 hypotheses (the kernels of the synthetic 3-d task), 50 observations, for
regression and classification. The naive baseline refits every hypothesis with scikit-learn
for every candidate and every outcome (label, or quadrature node) to get the updated
hypothesis posterior; it is measured on a subset of the candidates in the same run and scaled
to 1000. Both must choose the same query among that subset.
Target (issue 4): at least 20 times faster, with the same chosen queries.

    python -m benchmarks.bench_maxce [--subset 12] [--repeats 3]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from symground.experiments.maxce import SUBSETS, make_belief, subset_kernel
from symground.hypotheses import naive_outcome_model
from symground.strategies import make_strategy

STRATEGIES = ("maxce", "bed", "qbc", "us", "mix")


def belief_with_data(task: str, rng: np.random.Generator, n_obs: int = 50):
    kernels = [subset_kernel(s, 0.3) for s in SUBSETS]
    truth = kernels[int(rng.integers(len(kernels)))]
    X = rng.random((n_obs + 1000, 3))
    f = np.linalg.cholesky(truth(X) + 1e-8 * np.eye(len(X))) @ rng.standard_normal(len(X))
    classification = task == "classification"
    y = (f > 0).astype(int) if classification else f + 0.1 * rng.standard_normal(len(f))
    belief = make_belief(kernels, {"noise": 0.01}, classification)
    for x, t in zip(X[:n_obs], y[:n_obs], strict=True):
        belief.update(x, t)
    return belief, X[n_obs:]


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--subset", type=int, default=12,
                        help="candidates the naive baseline scores (scaled to 1000)")
    parser.add_argument("--repeats", type=int, default=3, help="belief states compared")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    print(f"{'task':15s} {'strategy':8s} {'fast s/query':>13s} {'naive s/query':>14s} "
          f"{'speed-up':>9s} {'same query':>11s}")
    for task in ("regression", "classification"):
        fast_t = {s: [] for s in STRATEGIES}
        naive_t = {s: [] for s in STRATEGIES}
        same = {s: 0 for s in STRATEGIES}
        for _ in range(args.repeats):
            belief, candidates = belief_with_data(task, rng)
            sub = candidates[rng.choice(len(candidates), args.subset, replace=False)]
            start = time.perf_counter()
            naive_model = naive_outcome_model(belief, sub)
            naive_model_seconds = (time.perf_counter() - start) * len(candidates) / args.subset
            for name in STRATEGIES:
                strategy = make_strategy(name)
                start = time.perf_counter()
                strategy.utilities(belief, candidates, rng)
                fast_t[name].append(time.perf_counter() - start)
                start = time.perf_counter()
                naive_scores = strategy.score(naive_model)
                naive_t[name].append(naive_model_seconds + (time.perf_counter() - start)
                                     * len(candidates) / args.subset)
                fast_scores = strategy.score(belief.outcome_model(sub))
                same[name] += int(np.argmax(fast_scores) == np.argmax(naive_scores))
        for name in STRATEGIES:
            f, n = np.median(fast_t[name]), np.median(naive_t[name])
            print(f"{task:15s} {name:8s} {f:13.4f} {n:14.2f} {n / f:8.0f}x "
                  f"{same[name]:>5d}/{args.repeats}")


if __name__ == "__main__":
    main()
