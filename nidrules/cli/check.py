"""``nidrules check``: validate files, every problem of every file reported at once."""

from __future__ import annotations

import argparse
import sys

from cliargs import Diagnostic, FileError, existing_file

from ..parser import load
from .common import nid_signature


def add_check(sub) -> None:
    p = sub.add_parser("check", help="validate rule, state, data and goal files")
    p.add_argument("files", nargs="+", metavar="FILE", type=existing_file,
                   help="files to check")
    p.add_argument("--domain", metavar="FILE", type=existing_file,
                   help="a file whose declarations the others are checked against")
    p.add_argument("-q", "--quiet", action="store_true", help="print nothing when all is well")
    p.set_defaults(run=cmd_check)


def cmd_check(args: argparse.Namespace) -> int:
    signature = nid_signature(args.domain)
    diagnostics: list[Diagnostic] = []
    for path in args.files:
        try:
            if not load(path, signature).items:
                diagnostics.append(Diagnostic(path, 0, 0, "the file is empty: no declarations, "
                                                          "rules, states, actions or goals"))
        except FileError as e:
            diagnostics.extend(e.diagnostics)
    if diagnostics:
        print(FileError(diagnostics).format(), file=sys.stderr)
        n = len(diagnostics)
        print(f"{n} error{'s' if n != 1 else ''}", file=sys.stderr)
        return 1
    if not args.quiet:
        print(f"ok: {len(args.files)} file{'s' if len(args.files) != 1 else ''}")
    return 0
