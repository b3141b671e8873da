"""Speed of joint-existence exploration.

* One decision over 20 objects, each pushed a few times, by the expected change of H-hat and
  by MaxCE through the shared API (target: at most 10 ms), against the way one would write it
  without the analytic updates: for every object and outcome, copy that object's belief,
  update the copy and compute its H-hat again (the other objects' H-hat do not change).
* One pybullet push with its articulation fit, on every kind of object of a room (target: at
  most 0.5 s).

    python -m benchmarks.bench_existence [--objects 20] [--repeats 20] [--seed 0] [--quick]
        [--out DIR]
"""

from __future__ import annotations

import copy
import sys

import numpy as np

from cliargs import positive_int
from symground.experiments.existence_sim import observe
from symground.joints.existence import (
    PRISMATIC,
    STATIC,
    ExpectedHatChange,
    JointExistenceBelief,
    Observation,
)
from symground.strategies import MaxCE
from worlds.articulated import RoomWorld, random_room

from .harness import BenchmarkParser, BenchmarkRun, time_calls


def copy_and_recompute(belief: JointExistenceBelief) -> np.ndarray:
    """The baseline: every object's expected H-hat reduction by copying that object's belief,
    updating the copy and computing its H-hat again."""
    out = []
    for i, o in enumerate(belief.objects):
        p = belief.predictive(i)
        expected = 0.0
        for kind in range(3):
            other = copy.deepcopy(o)
            params = None if kind == STATIC else other.mean[kind - 1].copy()
            other.update(Observation(kind, params))
            expected += p[kind] * other.hat_entropy()
        out.append(o.hat_entropy() - expected)
    return np.array(out)


def main(argv=None) -> int:
    parser = BenchmarkParser("bench_existence", __doc__, seed=True)
    parser.add_argument("--objects", type=positive_int, default=20,
                        help="objects of the decision")
    parser.add_argument("--repeats", type=positive_int, default=20,
                        help="timed decisions (the copying baseline: a fifth, at least 3)")
    parser.quick(objects="5", repeats="3")
    return parser.run(argv, run_benchmark)


def run_benchmark(run: BenchmarkRun) -> None:
    """What the benchmark measures, on the run of the options ``main`` parsed."""
    args = run.args
    rng = np.random.default_rng(args.seed)
    belief = JointExistenceBelief(args.objects)
    for _ in range(3 * args.objects):
        i = int(rng.integers(args.objects))
        if i % 3 == 0:
            belief.update([i], Observation(STATIC))
        else:
            belief.update([i], Observation(PRISMATIC, np.array([-0.2, np.nan, 1.0])
                                           + 0.02 * rng.standard_normal(3)))
    candidates = np.arange(args.objects)[:, None]
    change, maxce = ExpectedHatChange(), MaxCE()
    t_change = time_calls(lambda: change.query(belief, candidates, rng), args.repeats,
                          warmup=1).mean
    t_maxce = time_calls(lambda: maxce.query(belief, candidates, rng), args.repeats,
                         warmup=1).mean
    t_naive = time_calls(lambda: copy_and_recompute(belief), max(3, args.repeats // 5),
                         warmup=1).mean
    print(f"one decision over {args.objects} objects:")
    print(f"  expected change of H-hat   {1e3 * t_change:7.2f} ms (target <= 10 ms)")
    print(f"  MaxCE (shared API)         {1e3 * t_maxce:7.2f} ms (target <= 10 ms)")
    print(f"  copy-and-recompute change  {1e3 * t_naive:7.2f} ms: the analytic update is "
          f"{t_naive / t_change:.1f}x faster")

    objects = random_room(np.random.default_rng(args.seed + 1))
    with RoomWorld(objects) as world:
        times = {}
        for i, o in enumerate(objects):
            def push_and_fit(i=i):
                world.reset()
                observe(world.push(i, rng), world)
            times.setdefault(o.kind, []).append(time_calls(push_and_fit, 5, warmup=1).mean)
    print("one pybullet push with its fit (target <= 0.5 s):")
    for kind, t in times.items():
        print(f"  {kind:7s} {1e3 * np.mean(t):7.1f} ms")
    run.finish({"decision_seconds": {"expected_hat_change": t_change, "maxce": t_maxce,
                                     "copy_and_recompute": t_naive},
                "analytic_over_copying": t_naive / t_change,
                "push_and_fit_seconds": {kind: np.mean(t) for kind, t in times.items()}})


if __name__ == "__main__":
    sys.exit(main())
