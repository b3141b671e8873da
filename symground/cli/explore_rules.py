"""``python -m symground explore-rules``: exploration for the rules on symbolic domains."""

from __future__ import annotations

import argparse

from cliargs.settings import add_options, from_args
from runner.command import add_runner_options, run_and_report

from ..experiments.exploration import ExploreRulesConfig, ExploreRulesExperiment


def add_explore_rules(sub) -> None:
    p = sub.add_parser("explore-rules", help="exploration for the rules on symbolic domains: "
                       "learned-rule quality against exploration actions, rex against random")
    add_options(p, ExploreRulesConfig())
    add_runner_options(p, runs=3, out="explore-rules-output")
    p.set_defaults(run=cmd_explore_rules)


def cmd_explore_rules(args: argparse.Namespace) -> int:
    return run_and_report(args, ExploreRulesExperiment(from_args(ExploreRulesConfig, args)))
