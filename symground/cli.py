"""``python -m symground <verb>``: the exploration experiments."""

from __future__ import annotations

import argparse
import csv
import json
import sys
import time
from collections.abc import Sequence
from pathlib import Path

from .experiments import maxce
from .results import plot_curves, summarize, write_csv
from .runner import Experiment, ExperimentError, run_experiment


class UsageError(Exception):
    """A command-line value that cannot be used; the message says what was expected."""


def strategy_list(text: str, allowed: Sequence[str]) -> list[str]:
    names = [s.strip() for s in text.split(",") if s.strip()]
    unknown = [s for s in names if s not in allowed]
    if unknown or not names:
        raise UsageError(f"unknown strategies {', '.join(unknown) or '(none given)'}; "
                         f"expected a comma-separated list of {', '.join(allowed)}")
    return names


def positive(name: str, value: int) -> int:
    if value < 1:
        raise UsageError(f"{name} must be at least 1, got {value}")
    return value


def add_runner_options(p: argparse.ArgumentParser, runs: int) -> None:
    p.add_argument("--runs", type=int, default=runs, help=f"independent runs (default {runs})")
    p.add_argument("--seed", type=int, default=0, help="master seed of all runs")
    p.add_argument("--jobs", type=int, default=1, help="worker processes")
    p.add_argument("--backend", choices=("loky", "dask", "ray"), default="loky",
                   help="joblib backend; dask or ray for clusters")
    p.add_argument("--scheduler", default=None,
                   help="dask scheduler address (tcp://host:8786) or 'local'")
    p.add_argument("--out", required=True, help="output directory (resumed if it exists)")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")


def cmd_maxce(args: argparse.Namespace) -> int:
    strategies = strategy_list(args.strategies, maxce.ALL_STRATEGIES)
    config = maxce.default_config(args.task, positive("--queries", args.queries), strategies,
                                  alpha=args.alpha, pool=args.pool, noise=args.noise,
                                  length_scale=args.length_scale)
    out = Path(args.out)
    experiment = Experiment(f"maxce-{args.task}", maxce.run, config,
                            positive("--runs", args.runs), args.seed)
    start = time.perf_counter()
    rows = run_experiment(experiment, out, jobs=positive("--jobs", args.jobs),
                          backend=args.backend, scheduler=args.scheduler,
                          progress=sys.stderr.isatty())
    write_csv(rows, out / "results.csv")
    metrics = maxce.metrics_for(args.task)
    plot_curves(rows, metrics, out / f"{args.task}.png", f"Ch. 3, {args.task}")
    summary = {"task": args.task, "config": config, "runs": args.runs,
               "seconds": round(time.perf_counter() - start, 2),
               "strategies": summarize(rows, [m for m, _ in metrics])}
    if args.task == "illustrative":
        info = maxce.illustrative_utilities(config)
        maxce.plot_illustrative(info, config, out / "illustrative_criteria.png")
        with open(out / "illustrative_criteria.csv", "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["x", "expected_neg_entropy", "expected_cross_entropy"])
            w.writerows(zip(info["x"], info["expected_neg_entropy"],
                            info["expected_cross_entropy"], strict=True))
        summary["illustrative"] = {"posterior": info["posterior"].tolist(),
                                   "bed_query": info["bed_query"],
                                   "maxce_query": info["maxce_query"]}
    (out / "summary.json").write_text(json.dumps(summary, indent=2))
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        print(f"wrote {out}/results.csv, summary.json and plots ({summary['seconds']} s)")
        for name, s in summary["strategies"].items():
            print(f"  {name:7s} " + "  ".join(f"{m}={v['final']:.3f}" for m, v in s.items()))
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m symground",
                                     description="Information-driven exploration experiments.")
    sub = parser.add_subparsers(dest="verb", required=True, metavar="VERB")
    p = sub.add_parser("maxce", help="MaxCE and its rivals over GP hypotheses (thesis Ch. 3)")
    p.add_argument("--task", choices=maxce.TASKS, default="regression")
    p.add_argument("--queries", type=int, default=20, help="queries per run (thesis: 50)")
    p.add_argument("--strategies", default=",".join(maxce.ALL_STRATEGIES))
    p.add_argument("--alpha", type=float, default=None,
                   help="mixture weight of MaxCE (default 0.5; 0.3 for the real task)")
    p.add_argument("--pool", type=int, default=None, help="candidate pool size")
    p.add_argument("--noise", type=float, default=None, help="observation noise variance")
    p.add_argument("--length-scale", type=float, default=None,
                   help="length scale of the synthetic tasks' kernels (default 0.5)")
    add_runner_options(p, runs=6)
    p.set_defaults(run=cmd_maxce)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.run(args)
    except (UsageError, ExperimentError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
