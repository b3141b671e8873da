"""``nidrules fmt``: a file in canonical form, or which files are not (``--check``), or
rewritten (``--write``)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from cliargs import ConfigError, Diagnostic, FileError, existing_file, read_text

from ..parser import parse_document
from ..printer import format_document
from .common import nid_signature


def add_fmt(sub) -> None:
    p = sub.add_parser("fmt", help="print a file in canonical form")
    p.add_argument("files", nargs="+", metavar="FILE", type=existing_file,
                   help="the file to format (several with --check or --write)")
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--check", action="store_true",
                      help="print nothing; exit 1 if a file is not canonical")
    mode.add_argument("--write", action="store_true",
                      help="rewrite the files that are not canonical in place (exit 0)")
    p.add_argument("--domain", metavar="FILE", type=existing_file,
                   help="declarations for the file")
    p.set_defaults(run=cmd_fmt)


def cmd_fmt(args: argparse.Namespace) -> int:
    if len(args.files) > 1 and not (args.check or args.write):
        raise ConfigError("several files: give --check or --write (standard output takes one)")
    signature = nid_signature(args.domain)
    diagnostics: list[Diagnostic] = []
    untidy = []
    for path in args.files:
        text = read_text(path)
        try:
            canonical = format_document(parse_document(text, path, signature))
        except FileError as e:
            diagnostics.extend(e.diagnostics)
            continue
        if args.check or args.write:
            if text != canonical:
                untidy.append(path)
                if args.write:
                    Path(path).write_text(canonical, encoding="utf-8")
        else:
            sys.stdout.write(canonical)
    if diagnostics:
        raise FileError(diagnostics)
    for path in untidy:
        if args.write:
            print(f"reformatted {path}", file=sys.stderr)
        else:
            print(f"{path}: not in canonical form (run: python -m nidrules fmt --write "
                  f"{path})", file=sys.stderr)
    return 1 if untidy and args.check else 0
