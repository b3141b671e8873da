"""Speed of change-point detection and of choosing joint-exploration actions.

* The offline change-point recursion on 1000 points, in one run against the published
  ``bayescd`` package (0.4) with the same plug-in Student-t likelihood and constant prior
  (target: at least 20 times faster), with the largest difference of their probabilities.
* Choosing one action for six joints from 4000 candidate configurations (24,000 configuration
  and joint pairs) with MaxCE after 30 observations (target: under 0.2 s).

    python -m benchmarks.bench_joints [--points 1000] [--seed 0] [--quick] [--out DIR]
"""

from __future__ import annotations

import sys
from functools import partial

import numpy as np

from cliargs import number
from symground.experiments.joints import candidates
from symground.joints import JointDependencyBelief
from symground.joints.changepoints import bayescd_changepoints, normal_gamma_changepoints
from symground.strategies import MaxCE

from .harness import BenchmarkParser, BenchmarkRun, Stopwatch, time_calls

LEVELS = 8  # the series' levels, each n // LEVELS points (7 change points)


def main(argv=None) -> int:
    parser = BenchmarkParser("bench_joints", __doc__, seed=True)
    parser.add_argument("--points", type=number(int, LEVELS), default=1000,
                        help=f"points of the change-point series (its {LEVELS} levels need "
                             "one each)")
    parser.quick(points="200")
    return parser.run(argv, run_benchmark)


def run_benchmark(run: BenchmarkRun) -> None:
    """What the benchmark measures, on the run of the options ``main`` parsed."""
    args = run.args
    rng = np.random.default_rng(args.seed)
    n = args.points
    levels = rng.normal(0, 2, LEVELS)
    x = np.concatenate([rng.normal(m, 0.5, n // LEVELS) for m in levels])[:n]
    p = 0.5 / n
    with Stopwatch() as watch:
        ours = bayescd_changepoints(x, p)
    t_ours = watch.seconds
    with Stopwatch() as watch:
        ng = normal_gamma_changepoints(x, 0.01)
    t_ng = watch.seconds
    try:
        from bayesian_changepoint_detection.bayesian_models import offline_changepoint_detection
        from bayesian_changepoint_detection.offline_likelihoods import StudentT
        from bayesian_changepoint_detection.priors import const_prior
    except ImportError:
        print("bayescd is not installed (pip install bayescd==0.4): no baseline")
        ref, t_ref = None, float("nan")
    else:
        with Stopwatch() as watch:
            _, _, Pcp = offline_changepoint_detection(x, partial(const_prior, p=p), StudentT(),
                                                      truncate=-40)
        t_ref = watch.seconds
        ref = np.exp(Pcp).sum(0)
    print(f"change points on {n} points: ours (bayescd likelihood) {t_ours:.2f} s, bayescd "
          f"{t_ref:.2f} s: {t_ref / t_ours:.0f}x (target >= 20)"
          + (f"; largest difference {np.abs(ref - ours).max():.1e}" if ref is not None else ""))
    print(f"  normal-gamma likelihood (exact marginal): {t_ng:.2f} s, "
          f"{int((ng > 0.5).sum())} change points above 0.5 (7 true)")

    positions = rng.random((6, 3))
    ranges = np.tile([0.0, np.pi], (6, 1))
    borders = rng.random((6, 400)) * 0.02
    belief = JointDependencyBelief(positions, ranges, borders)
    for k in range(30):
        q = rng.uniform(0, np.pi, 6)
        belief.update(np.append(q, k % 6), int(rng.integers(2)))
    cand = candidates(ranges, 4000, rng)
    action = time_calls(lambda: MaxCE().query(belief, cand, rng), 5)
    print(f"one MaxCE action for 6 joints from 4000 configurations ({len(cand)} candidates, "
          f"30 observations): {action.median:.3f} s (target < 0.2 s)")
    run.finish({"changepoints": {
        "points": n, "ours_seconds": t_ours, "bayescd_seconds": t_ref,
        "ratio": t_ref / t_ours, "normal_gamma_seconds": t_ng,
        "normal_gamma_changes": int((ng > 0.5).sum()),
        "largest_difference": None if ref is None else np.abs(ref - ours).max()},
        "maxce_action": dict(action.to_dict(), candidates=len(cand))})


if __name__ == "__main__":
    sys.exit(main())
