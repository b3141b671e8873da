"""``python -m symground maxce``: MaxCE and its rivals over GP hypotheses (thesis Ch. 3)."""

from __future__ import annotations

import argparse
from pathlib import Path

from cliargs.settings import add_options, from_args
from runner.command import add_runner_options, run_and_report

from ..experiments.maxce import MaxceConfig, MaxceExperiment, write_criteria


def add_maxce(sub) -> None:
    p = sub.add_parser("maxce", help="MaxCE and its rivals over GP hypotheses (thesis Ch. 3)")
    add_options(p, MaxceConfig())
    add_runner_options(p, runs=6)
    p.set_defaults(run=cmd_maxce)


def cmd_maxce(args: argparse.Namespace) -> int:
    config = from_args(MaxceConfig, args)
    if config.task == "criteria":  # Fig. 3.1-3.2: no runs
        print(write_criteria(config.criteria_prior, Path(args.out)))
        return 0
    return run_and_report(args, MaxceExperiment(config.resolved()))
