"""``python -m symground cleanup``: the tabletop cleanup end to end (Sec. 5.6.4)."""

from __future__ import annotations

import argparse
from pathlib import Path

from cliargs import available_cores
from cliargs.settings import add_options, from_args
from runner.command import add_runner_options, run_and_report

from ..experiments.cleanup import CleanupConfig, CleanupExperiment

DEFAULT_RUNS = 24  # the README's main job: about 35 s on two cores


def add_cleanup(sub) -> None:
    p = sub.add_parser("cleanup", help="the tabletop cleanup end to end: learn inside, "
                       "learn rules from perceived exploration, plan with PRADA (Sec. 5.6.4)")
    add_options(p, CleanupConfig())
    add_runner_options(p, runs=DEFAULT_RUNS, jobs_default=min(2, available_cores()),
                       out="cleanup-output")
    p.set_defaults(run=cmd_cleanup)


def cleanup_config(args: argparse.Namespace) -> CleanupConfig:
    """The configuration of the parsed options; a taught symbol (``--grounding taught
    --taught DIR``) is fitted once, here, and kept in the configuration, so that runs resume
    only with the same symbol."""
    folder = getattr(args, "symbol.taught")
    taught = None
    if folder is not None and "taught" in getattr(args, "symbol.grounding"):
        from ..grounding.session import taught_symbol  # renders with pybullet: when needed

        symbol = taught_symbol(Path(folder), "inside")
        taught = {"answers": symbol.n_examples, "symbol": symbol.to_dict()}
    return from_args(CleanupConfig, args, **{"symbol.taught_symbol": taught})


def cmd_cleanup(args: argparse.Namespace) -> int:
    return run_and_report(args, CleanupExperiment(cleanup_config(args)))
