"""``python -m symground <verb>``: the exploration experiments, one module per verb (each
with its ``add_<verb>(sub)`` and its command); :mod:`.common` holds the runner's options."""

from __future__ import annotations

import argparse
from collections.abc import Sequence

from cliargs import Parser, run_command

from .changepoints import add_changepoints
from .cleanup import add_cleanup
from .cleanup_curves import add_cleanup_curves
from .curves import add_curves
from .explore_rules import add_explore_rules
from .joints import add_joints
from .maxce import add_maxce
from .teach import add_teach

VERBS = (add_cleanup, add_cleanup_curves, add_explore_rules, add_maxce, add_curves,
         add_changepoints, add_joints, add_teach)


def build_parser() -> argparse.ArgumentParser:
    parser = Parser(prog="python -m symground",
                    description="Information-driven exploration experiments.")
    sub = parser.add_subparsers(dest="verb", required=True, metavar="VERB")
    for add in VERBS:
        add(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    return run_command(build_parser(), argv)
