"""``python -m symground curves``: symbol learning curves, active against passive (Ch. 5)."""

from __future__ import annotations

import argparse
from pathlib import Path

from cliargs.settings import add_options, from_args
from runner.command import add_runner_options, run_and_report

from ..experiments.curves import CurvesConfig, CurvesExperiment

FULL_RUNS = 1000  # --full: the thesis's runs


def add_curves(sub) -> None:
    p = sub.add_parser("curves", help="symbol learning curves, active against passive (Ch. 5)")
    add_options(p, CurvesConfig)
    runs = p.add_mutually_exclusive_group()
    runs.add_argument("--full", action="store_true", help=f"the thesis's {FULL_RUNS} runs")
    add_runner_options(p, runs=8, runs_group=runs)
    p.set_defaults(run=cmd_curves)


def cmd_curves(args: argparse.Namespace) -> int:
    if args.full:
        args.runs = FULL_RUNS
    config = from_args(CurvesConfig, args, data_seed=args.seed)
    experiment = CurvesExperiment.prepared(config, Path(args.out), jobs=args.jobs)
    return run_and_report(args, experiment)
