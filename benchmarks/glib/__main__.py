"""Exploring for rules on GLIB's benchmark: success on pddlgym's test problems against
interaction steps, for action babbling, REX, GLIB-G1, GLIB-L2 and an oracle explorer, with
the toolkit's learner and, on the same transitions, ndr's (the peer), over seeds (GLIB:
Chitnis et al., AAAI 2021).

    python -m benchmarks.glib [--domains LIST] [--explorers LIST] [--learners toolkit,ndr]
                              [--seeds 10] [--points 11] [--jobs N] [--out DIR]

The domains are pddlgym's glibblocks, tireworld, explodingblocks, glibdoors and easygripper
(shipped in nidrules/examples/pddlgym with their source and licence), with GLIB's budgets
(501, 401, 501, 2501, 3001 steps) and goal limits (25 steps; 100 for easygripper); the
protocol is :mod:`benchmarks.glib.protocol`'s. ``DIR/results.json`` and ``DIR/results.csv``
hold a record per checkpoint and learner (domain, explorer, learner, seed, steps, success,
rules, seconds, learn_seconds, failure), ``DIR/summary.json`` each curve's mean with its 95%
interval over seeds and its area (the mean success over the checkpoints), ``DIR/NAME.png``
a plot per domain. ``--learners ndr`` needs the peer built (``python -m benchmarks.peers
build --only ndr``); a failed ndr run (a crash, a timeout) is recorded with its reason.
"""

from __future__ import annotations

import csv
import io
import json
import sys
from pathlib import Path

from joblib import Parallel, delayed
from tqdm import tqdm

from cliargs import name_list, positive_float, positive_int, write_atomic
from nidrules.outcome_learning import CRITERIA

from ..harness import BenchmarkParser, BenchmarkRun
from ..peers import ndr_python, not_built
from .protocol import EXPLORERS, GLIB_CRITERION, LEARNERS, SETTINGS, run_curve
from .report import plot_curves, summarize

FIELDS = ("domain", "explorer", "learner", "seed", "steps", "success", "rules", "seconds",
          "learn_seconds", "failure")


def build_parser() -> BenchmarkParser:
    p = BenchmarkParser("glib", __doc__, seed=True)
    p.add_argument("--domains", type=name_list(tuple(SETTINGS), "domains"),
                   default=tuple(SETTINGS), help="pddlgym domains")
    p.add_argument("--explorers", type=name_list(EXPLORERS, "explorers"), default=EXPLORERS,
                   help="random (action babbling), rex, glib-g1, glib-l2, oracle")
    p.add_argument("--learners", type=name_list(LEARNERS, "learners"), default=("toolkit",),
                   help="learners tested at every checkpoint on the same transitions: "
                        "toolkit, ndr (the peer, built by python -m benchmarks.peers build)")
    p.add_argument("--criterion", choices=CRITERIA, default=GLIB_CRITERION,
                   help="the toolkit learner's score of a rule set: likelihood, or loo (its "
                        "default elsewhere: leave-one-out, an outcome seen once is noise)")
    p.add_argument("--seeds", type=positive_int, default=10, help="seeds a curve (GLIB's 10)")
    p.add_argument("--points", type=positive_int, default=11,
                   help="checkpoints a curve, evenly spaced from 1 step to the budget")
    p.add_argument("--steps", type=positive_int, default=None,
                   help="every domain's budget of interaction steps (default: GLIB's)")
    p.add_argument("--search-seconds", type=positive_float, default=5.0,
                   help="the test planner's limit for one classical search (FF-Replan's "
                        "method; a search beyond it is no plan)")
    p.add_argument("--jobs", type=positive_int, default=1, help="curves in parallel (joblib)")
    p.quick(domains="glibblocks", seeds="2", points="4", steps="60",
            explorers="random,oracle,glib-g1")
    return p


def measure(run: BenchmarkRun) -> int:
    args = run.args
    if "ndr" in args.learners and ndr_python() is None:
        print(f"error: --learners ndr: {not_built('ndr')}", file=sys.stderr)
        return 2
    jobs = [(d, e, args.seed + k) for d in args.domains for e in args.explorers
            for k in range(args.seeds)]
    curves = Parallel(n_jobs=args.jobs, return_as="generator")(
        delayed(run_curve)(d, e, s, args.points, args.search_seconds, args.steps,
                           args.learners, args.criterion)
        for d, e, s in jobs)
    records = [r for curve in tqdm(curves, total=len(jobs), unit="curve") for r in curve]
    summary = summarize(records)
    for row in summary["areas"]:
        print(f"{row['domain']:16s} {row['explorer']:8s} {row['learner']:8s} "
              f"area {row['area']:.3f} "
              f"[{row['low']:.3f}, {row['high']:.3f}]  first mean 1.0 at "
              f"{row['solved_at'] if row['solved_at'] is not None else 'never'}")
    if args.out:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        write_atomic(out / "results.json", json.dumps(records, indent=1) + "\n")
        text = io.StringIO()
        writer = csv.DictWriter(text, FIELDS, restval="")
        writer.writeheader()
        writer.writerows(records)
        write_atomic(out / "results.csv", text.getvalue())
        write_atomic(out / "summary.json", json.dumps(summary, indent=1) + "\n")
        for domain in args.domains:
            plot_curves(summary, domain, out / f"{domain}.png")
        print(f"wrote {out}/results.json, results.csv, summary.json and a plot per domain")
    run.finish({"curves": len(jobs)})
    return 0


def main(argv: list[str] | None = None) -> int:
    return build_parser().run(argv, measure)


if __name__ == "__main__":
    sys.exit(main())
