"""Time per query of the Ch. 3 strategies over GP hypothesis beliefs.

1000 candidates, 7 hypotheses (the kernels of the synthetic 3-d task), 50 observations, for
regression and classification. The baseline builds the same outcome model without the
belief's updates, as a competent user would:

* regression: one scikit-learn fit per hypothesis and its predictive density at every
  quadrature outcome (exactly the change of the marginal likelihood), on all 1000 candidates
  (`sklearn_outcome_model`);
* classification: the Laplace evidence has no closed-form update, so one refit of each
  hypothesis's classifier per candidate and label, each warm-started from the current mode
  (`refit_outcome_model`, Newton's method from where the belief's own update starts), measured
  on a subset of the candidates and scaled to 1000. scikit-learn's GaussianProcessClassifier
  can only refit cold; its time on the same subset is printed for reference, not as the
  baseline.

Both score with the same strategy code and must choose the same query (among the subset for
classification). The ratio is ours over that baseline in the same run.

    python -m benchmarks.bench_maxce [--subset 12] [--repeats 3] [--seed 0] [--quick] [--out DIR]
"""

from __future__ import annotations

import sys

import numpy as np

from cliargs import number, positive_int
from symground.experiments.maxce import SUBSETS, subset_kernel
from symground.gp import GPClassification, GPRegression
from symground.hypotheses import GPHypothesisBelief, refit_outcome_model, sklearn_outcome_model
from symground.strategies import make_strategy

from .harness import BenchmarkParser, BenchmarkRun, Stopwatch

STRATEGIES = ("maxce", "bed", "qbc", "us", "mix")
CANDIDATES = 1000  # the points a query is chosen among
NOISE = 0.01  # the regression hypotheses' observation noise


def belief_with_data(task: str, rng: np.random.Generator, n_obs: int = 50):
    """One belief over the subset kernels after ``n_obs`` observations of a drawn one, and
    the CANDIDATES points it chooses among."""
    kernels = [subset_kernel(s, 0.3) for s in SUBSETS]
    truth = kernels[int(rng.integers(len(kernels)))]
    X = rng.random((n_obs + CANDIDATES, 3))
    f = np.linalg.cholesky(truth(X) + 1e-8 * np.eye(len(X))) @ rng.standard_normal(len(X))
    classification = task == "classification"
    y = (f > 0).astype(int) if classification else f + 0.1 * rng.standard_normal(len(f))
    belief = GPHypothesisBelief([GPClassification(k) if classification else
                                 GPRegression(k, NOISE) for k in kernels])
    for x, t in zip(X[:n_obs], y[:n_obs], strict=True):
        belief.update(x, t)
    return belief, X[n_obs:]


def main(argv=None) -> int:
    parser = BenchmarkParser("bench_maxce", __doc__, seed=True)
    parser.add_argument("--subset", type=number(int, 1, CANDIDATES), default=12,
                        help=f"candidates the classification baseline scores (of the "
                             f"{CANDIDATES}, its time scaled to them)")
    parser.add_argument("--repeats", type=positive_int, default=3, help="belief states compared")
    parser.quick(subset="4", repeats="1")
    return parser.run(argv, run_benchmark)


def run_benchmark(run: BenchmarkRun) -> None:
    """What the benchmark measures, on the run of the options ``main`` parsed."""
    args = run.args
    rng = np.random.default_rng(args.seed)
    print(f"{'task':15s} {'strategy':8s} {'ours s/query':>13s} {'baseline s/query':>17s} "
          f"{'ratio':>8s} {'same query':>11s}   baseline")
    cold = []  # scikit-learn's cold classification refits, seconds per 1000 candidates
    rows = []
    for task in ("regression", "classification"):
        ours_t = {s: [] for s in STRATEGIES}
        base_t = {s: [] for s in STRATEGIES}
        same = {s: 0 for s in STRATEGIES}
        for _ in range(args.repeats):
            belief, candidates = belief_with_data(task, rng)
            sub = (candidates if task == "regression" else
                   candidates[rng.choice(len(candidates), args.subset, replace=False)])
            scale = len(candidates) / len(sub)
            with Stopwatch() as watch:
                base_model = (sklearn_outcome_model(belief, sub) if task == "regression" else
                              refit_outcome_model(belief, sub))
            model_seconds = watch.seconds * scale
            if task == "classification":
                with Stopwatch() as watch:
                    sklearn_outcome_model(belief, sub)
                cold.append(watch.seconds * scale)
            for name in STRATEGIES:
                strategy = make_strategy(name)
                with Stopwatch() as watch:
                    strategy.utilities(belief, candidates, rng)
                ours_t[name].append(watch.seconds)
                with Stopwatch() as watch:
                    base_scores = strategy.score(base_model)
                base_t[name].append(model_seconds + watch.seconds * scale)
                ours_scores = strategy.score(belief.outcome_model(sub))
                same[name] += int(np.argmax(ours_scores) == np.argmax(base_scores))
        for name in STRATEGIES:
            f, n = np.median(ours_t[name]), np.median(base_t[name])
            print(f"{task:15s} {name:8s} {f:13.4f} {n:17.3f} {n / f:7.1f}x "
                  f"{same[name]:>5d}/{args.repeats}   "
                  + ("scikit-learn fits" if task == "regression" else "warm refits"))
            rows.append({"task": task, "strategy": name, "ours_seconds": f,
                         "baseline_seconds": n, "ratio": n / f, "same_query": same[name],
                         "repeats": args.repeats})
    print(f"scikit-learn's cold classification refits (its only start), the outcome model alone: "
          f"{np.median(cold):.3f} s per query, "
          f"{np.median(cold) / np.median(ours_t['maxce']):.0f}x our MaxCE query")
    print("the baseline builds the whole outcome model for every strategy; US needs only the "
          "predictive variances, so its regression ratio overstates what a US-only baseline "
          "would cost")
    run.finish({"strategies": rows, "sklearn_cold_seconds": np.median(cold),
                "sklearn_cold_over_maxce": np.median(cold) / np.median(ours_t["maxce"])})


if __name__ == "__main__":
    sys.exit(main())
