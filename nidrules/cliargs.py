"""The command lines' shared conventions (:mod:`cliargs`, below every package of the toolkit),
with ``nidrules``' own file errors: :func:`run_command` reports an :class:`InputError` (every
diagnostic of a file) with exit status 1, like any other file's contents. ``nidrules``,
``prada`` and ``symground`` use it; ``worlds`` uses :mod:`cliargs` itself.
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence

from cliargs import (  # noqa: F401  (re-exported for the command lines)
    INTERRUPTED,
    TERMINATED,
    FileError,
    Parser,
    UsageError,
    discount,
    existing_file,
    horizon,
    int_list,
    jobs,
    non_negative_float,
    non_negative_int,
    number,
    output_file,
    output_folder,
    planner_samples,
    png_file,
    positive_float,
    positive_int,
    probability,
    random_seed,
    symbol_name,
)
from cliargs import run_command as _run_command

from .diagnostics import InputError


def run_command(parser: argparse.ArgumentParser, argv: Sequence[str] | None,
                errors: tuple[type[BaseException], ...] = ()) -> int:
    """:func:`cliargs.run_command` with bad rule, state, data and goal files (InputError)
    reported like every file's contents: every diagnostic, exit 1."""
    return _run_command(parser, argv, errors, file_errors=(InputError,))
