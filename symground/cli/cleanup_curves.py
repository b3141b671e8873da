"""``python -m symground cleanup-curves``: the cleanup against stage 2's budget."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from cliargs import ConfigError, png_file

from ..experiments.cleanup.curves import (
    cleanup_curve_rows,
    curve_table,
    folder_warnings,
    plot_cleanup_curves,
    table_lines,
    write_table,
)


def cleanup_folder(text: str) -> str:
    """An output folder of ``symground cleanup``: one holding its runs.csv and summary.json."""
    missing = [n for n in ("runs.csv", "summary.json") if not (Path(text) / n).is_file()]
    if missing:
        raise argparse.ArgumentTypeError(f"{text!r} is not a folder written by symground "
                                         f"cleanup: it holds no {' or '.join(missing)}")
    return text


def add_cleanup_curves(sub) -> None:
    p = sub.add_parser("cleanup-curves", help="the cleanup's return and held-out log "
                       "likelihood against stage 2's primitives, from several cleanup folders")
    p.add_argument("folders", nargs="+", type=cleanup_folder,
                   help="output folders of symground cleanup, one budget (--explore) each")
    p.add_argument("--out", required=True, type=png_file,
                   help="the PNG to write; the table of what it draws goes beside it as CSV "
                        "(curves.png: curves.csv)")
    p.set_defaults(run=cmd_cleanup_curves)


def cmd_cleanup_curves(args: argparse.Namespace) -> int:
    """Warn about folders of other ``--runs`` or groundings, draw the curves, and print and
    write (CSV beside the PNG) the table of what they show."""
    folders = [Path(f) for f in args.folders]
    for line in folder_warnings(folders):
        print(line, file=sys.stderr)
    rows = cleanup_curve_rows(folders)
    if not rows:
        raise ConfigError(f"the runs.csv of {', '.join(args.folders)} hold no runs: nothing "
                          "to draw")
    table = curve_table(rows)
    out = Path(args.out)
    plot_cleanup_curves(rows, out)
    write_table(table, out.with_suffix(".csv"))
    print(f"wrote {out} and {out.with_suffix('.csv')}")
    print("\n".join(table_lines(table)))
    return 0
