"""``python -m nidrules <verb>``: check, format, convert and query rule files; sample data;
learn, score and evaluate rules. One module per verb, each with its ``add_<verb>(sub)`` and
its command; what several verbs share is :mod:`.common`."""

from __future__ import annotations

import argparse
from collections.abc import Sequence

from cliargs import Parser, run_command

from ..evaluation import domain_list
from .check import add_check
from .convert import add_convert
from .demo import add_demo
from .evaluate import add_evaluate, concept_modes, seeds_at
from .fmt import add_fmt
from .learn import add_learn
from .lsp import add_lsp
from .outcomes import add_outcomes
from .sample_data import add_sample_data
from .score import add_score

__all__ = ["build_parser", "concept_modes", "domain_list", "main", "seeds_at"]

VERBS = (add_check, add_fmt, add_convert, add_outcomes, add_sample_data, add_learn, add_score,
         add_evaluate, add_lsp, add_demo)  # in the order --help lists them


def build_parser() -> argparse.ArgumentParser:
    parser = Parser(
        prog="python -m nidrules",
        description="Noisy indeterministic deictic (NID) rules: check, format, convert, query, "
                    "sample and learn.")
    sub = parser.add_subparsers(dest="verb", required=True, metavar="VERB")
    for add_verb in VERBS:
        add_verb(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    return run_command(build_parser(), argv)
