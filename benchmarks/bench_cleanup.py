"""The cost of one cleanup step with three and with six objects.

A stage-3 step is one PRADA call (horizon 4, 300 samples, the main job's settings) and one
motor primitive in pybullet. Both grow with the objects: PRADA grounds every action over every
object, and the physics simulates every body. This measures, on the same start scenes for each
object count, the seconds per step of each part with the cleanup's rules written by hand (the
rules a good learner finds: grab what is not a tray, put it where the hand opens), so that the
figure does not depend on what stage 2 learned; and, for comparison, the rule learner's
seconds on stage 2's 100 perceived primitives (the oracle's percepts) for each count.

The baseline is the three-object step: the six-object step's cost is printed as a ratio to it
("the same time per step class" is a ratio of a few, not of the 2^6 / 2^3 of a planner that
enumerated states).

    python -m benchmarks.bench_cleanup [--scenes 6] [--seed 0] [--quick] [--out DIR]
"""

from __future__ import annotations

import sys

import numpy as np

from cliargs import positive_int
from cliargs.settings import replaced
from nidrules import parse_rules
from symground.cleanup.domain import signature
from symground.cleanup.perception import Perception
from symground.cleanup.stages import PlannerSettings, clean_up, learn_model
from symground.experiments import cleanup
from worlds.cleanup import CleanupParams, cleanup_pool
from worlds.hand import ManipulationWorld

from .harness import BenchmarkParser, BenchmarkRun, Stopwatch

RULES = """
rule grab(X)
    inhandNil(), not tray(X)
  -> 0.8: inhand(X)
     0.2: no change

rule puton(T): {X: inhand(X)}
    tray(T)
  -> 0.9: inside(X, T), not inhand(X)
     0.1: not inhand(X)

rule puton(Y): {X: inhand(X)}
    not tray(Y)
  -> 0.9: on(X, Y), not inhand(X)
     0.1: not inhand(X)
"""


def step_costs(objects: int, steps: int, scenes: int, seed: int) -> dict:
    """Mean seconds per step of planning and of acting, and the objects tidied, over
    ``scenes`` start scenes."""
    rules = parse_rules(RULES, signature=signature())
    plan, total, tidy, n = 0.0, 0.0, 0, 0
    for k, start in enumerate(cleanup_pool(scenes, seed, CleanupParams(objects=objects))):
        with ManipulationWorld(np.random.default_rng([seed, k])) as world:
            with Stopwatch() as watch:
                rows = clean_up(world, start, rules, Perception.oracle(), steps,
                                np.random.default_rng([seed, k, 1]), "state",
                                PlannerSettings())
            total += watch.seconds
        plan += sum(r["plan_seconds"] for r in rows)
        tidy += rows[-1]["tidy"]
        n += len(rows)
    return {"plan": plan / n, "act": (total - plan) / n, "tidy": tidy / scenes}


def learner_seconds(objects: int, seed: int) -> float:
    config = replaced(cleanup.CleanupConfig(), {"objects": objects,
                                                "symbol.grounding": ("oracle",)})
    data = cleanup.run_data(config, np.random.SeedSequence(seed))
    return learn_model(data.truth).seconds


def main(argv=None) -> int:
    parser = BenchmarkParser("bench_cleanup", __doc__, seed=True)
    parser.add_argument("--scenes", type=positive_int, default=6,
                        help="start scenes per object count")
    parser.quick(scenes="1")
    return parser.run(argv, run_benchmark)


def run_benchmark(run: BenchmarkRun) -> None:
    """What the benchmark measures, on the run of the options ``main`` parsed."""
    args = run.args
    results = {n: (step_costs(n, steps, args.scenes, args.seed), learner_seconds(n, args.seed))
               for n, steps in ((3, 10), (6, 20))}
    (three, learn3), (six, learn6) = results[3], results[6]
    for n, (c, learn) in results.items():
        print(f"{n} objects: {c['plan']:.3f} s planning + {c['act']:.3f} s acting per step, "
              f"{c['tidy']:.2f} of {n} tidy at the end (hand-written rules); rule learner "
              f"on 100 primitives {learn:.2f} s")
    print(f"six / three objects: planning {six['plan'] / three['plan']:.1f}x, acting "
          f"{six['act'] / three['act']:.1f}x, a whole step "
          f"{(six['plan'] + six['act']) / (three['plan'] + three['act']):.1f}x; the learner "
          f"{learn6 / learn3:.1f}x")
    run.finish({"objects": {n: dict(costs, learner_seconds=learn)
                            for n, (costs, learn) in results.items()},
                "six_over_three": {
                    "plan": six["plan"] / three["plan"], "act": six["act"] / three["act"],
                    "step": (six["plan"] + six["act"]) / (three["plan"] + three["act"]),
                    "learner": learn6 / learn3}})


if __name__ == "__main__":
    sys.exit(main())
