"""``python -m symground cleanup-curves``: the cleanup against stage 2's budget."""

from __future__ import annotations

import argparse
from pathlib import Path

from cliargs import png_file

from ..experiments.cleanup.curves import plot_cleanup_curves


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
    p.add_argument("--out", required=True, type=png_file, help="the PNG to write")
    p.set_defaults(run=cmd_cleanup_curves)


def cmd_cleanup_curves(args: argparse.Namespace) -> int:
    plot_cleanup_curves([Path(f) for f in args.folders], args.out)
    print(f"wrote {args.out}")
    return 0
