"""``python -m symground joints <experiment>``: joint exploration experiments (Ch. 6)."""

from __future__ import annotations

import argparse

from cliargs.settings import add_options, from_args
from runner.command import add_runner_options, run_and_report

from ..experiments.existence import ExistenceConfig, ExistenceExperiment
from ..experiments.joints import DependencyConfig, DependencyExperiment


def add_joints(sub) -> None:
    p = sub.add_parser("joints", help="joint exploration experiments (Ch. 6)")
    jsub = p.add_subparsers(dest="experiment", required=True, metavar="EXPERIMENT")
    q = jsub.add_parser("dependency", help="uncover joint dependency structures (Fig. 6.9)")
    add_options(q, DependencyConfig())
    add_runner_options(q, runs=4, runs_flag="--envs")
    q.set_defaults(run=cmd_dependency)
    q = jsub.add_parser("existence", help="explore whether and how objects are jointed "
                        "(Sec. 6.1, Fig. 6.2-6.4)")
    add_options(q, ExistenceConfig())
    add_runner_options(q, runs=20)
    q.set_defaults(run=cmd_existence)


def cmd_dependency(args: argparse.Namespace) -> int:
    return run_and_report(args, DependencyExperiment(from_args(DependencyConfig, args)))


def cmd_existence(args: argparse.Namespace) -> int:
    return run_and_report(args, ExistenceExperiment(from_args(ExistenceConfig, args)))
