"""``nidrules convert``: between our language, libPRADA 1.2's files and PPDDL."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from pathlib import Path

from cliargs import (
    ConfigError,
    Diagnostic,
    FileError,
    existing_file,
    output_file,
    output_folder,
    read_text,
)

from .. import libprada
from ..data import Dataset
from ..parser import Document, load
from ..printer import format_data, format_goal, format_rules, format_signature, format_state
from ..rules import RuleSet
from ..signature import Signature
from .common import detect_libprada_kind, load_state, symbols

KINDS = ("rules", "state", "data", "symbols", "goal")
FORMATS = ("nid", "libprada", "ppddl")


def add_convert(sub) -> None:
    p = sub.add_parser("convert", help="convert between our language, libPRADA 1.2 files and "
                                       "PPDDL")
    p.add_argument("--from", dest="source", choices=FORMATS, required=True,
                   help="format of IN")
    p.add_argument("--to", dest="target", choices=FORMATS, required=True,
                   help="format of OUT")
    p.add_argument("input", metavar="IN", type=existing_file,
                   help="the file to convert (--from ppddl: the domain, or a domain and "
                        "one problem in one file, as IPPC-2008 ships them)")
    p.add_argument("problem", nargs="?", metavar="PROBLEM", type=existing_file,
                   help="--from ppddl: a problem of the domain (its objects, initial state "
                        "and goal are written after the rules; one problem per NID file)")
    p.add_argument("-o", "--output", required=True, metavar="OUT",
                   help="where to write; '-' for stdout; --to ppddl: a folder for "
                        "domain.pddl and problem.pddl")
    p.add_argument("--kind", choices=KINDS, help="what IN holds (detected when not given)")
    p.add_argument("--symbols", metavar="FILE", type=existing_file,
                   help="the symbols of IN: libPRADA's symbols.dat, or a file of ours")
    p.add_argument("--state", metavar="FILE", type=existing_file,
                   help="for a goal written for libPRADA: the state whose objects number it; "
                        "--to ppddl: the problem's initial state")
    p.add_argument("--goal", metavar="FILE", type=existing_file,
                   help="--to ppddl: a goal file for the problem (with --state)")
    p.add_argument("--symbols-out", metavar="FILE", type=output_file,
                   help="when writing libPRADA, also write the symbols to FILE")
    p.set_defaults(run=cmd_convert)


def cmd_convert(args: argparse.Namespace) -> int:
    if args.problem and args.source != "ppddl":
        raise ConfigError("a second file (PROBLEM) is read only with --from ppddl")
    if args.goal and args.target != "ppddl":
        raise ConfigError("--goal is for --to ppddl (a PPDDL problem's goal)")
    if "ppddl" in (args.source, args.target):
        return _convert_ppddl(args)
    _checked_output(output_file, args.output)
    kind, value, signature = _read(args)
    try:
        text = _write(args, kind, value, signature)
        if args.target == "libprada" and args.source == "nid" and args.symbols_out:
            Path(args.symbols_out).write_text(libprada.write_symbols(signature))
    except ConfigError as e:  # the file says what the target format cannot
        raise FileError.at(args.input, 0, 0, str(e)) from None
    if args.output == "-":
        sys.stdout.write(text)
    else:
        Path(args.output).write_text(text)
    return 0


def _read(args: argparse.Namespace) -> tuple[str, object, Signature]:
    """The input as (kind, value, signature), in either format; goals are a list."""
    if args.source == "nid":
        doc: Document = load(args.input, symbols(args.symbols))
        kind = args.kind or doc.kind
        value = {"rules": doc.rules, "state": doc.states[0] if doc.states else None,
                 "data": doc.dataset() if doc.trajectories else None,
                 "symbols": doc.signature, "goal": doc.goals or None}[kind]
        if value is None:
            raise FileError([Diagnostic(args.input, 0, 0, f"the file holds no {kind}")])
        return kind, value, doc.signature
    text = read_text(args.input)
    signature = symbols(args.symbols)
    kind = args.kind or detect_libprada_kind(text)
    if kind == "symbols":
        sig = libprada.read_symbols(text, args.input)
        return kind, sig, sig
    reader = {"rules": libprada.read_rules, "state": libprada.read_state,
              "data": libprada.read_data, "goal": libprada.read_reward}[kind]
    value = reader(text, args.input, signature)
    sig = value.signature if isinstance(value, RuleSet | Dataset) else (signature or Signature())
    return kind, value, sig


def _goal_objects(args: argparse.Namespace, goals, signature: Signature) -> frozenset[str]:
    """The objects that number a goal for libPRADA: its state's (``--state``), else its own."""
    if args.state:
        return load_state(args.state, signature).objects
    return frozenset().union(*(g.objects() for g in goals))


def _write(args: argparse.Namespace, kind: str, value, signature: Signature) -> str:
    if args.target == "nid":
        if kind == "rules":
            return format_rules(value)
        if kind == "state":
            return format_state(value, signature)
        if kind == "data":
            return format_data(value)
        if kind == "goal":
            return format_goal(value, signature)
        return format_signature(value) + "\n"
    if kind == "goal":
        return libprada.write_reward(value, _goal_objects(args, value, signature))
    writer: Callable = {"rules": libprada.write_rules, "state": libprada.write_state,
                        "data": libprada.write_data, "symbols": libprada.write_symbols}[kind]
    return writer(value)


def _convert_ppddl(args: argparse.Namespace) -> int:
    """``--to ppddl`` writes a folder (a domain, and a problem with ``--state``); ``--from
    ppddl`` reads a domain and optionally a problem (in the same file or the next) into one
    NID file."""
    from ..ppddl.files import export, import_files

    if args.target == "ppddl":
        if args.source != "nid":
            raise ConfigError("--to ppddl converts our files: give --from nid")
        if args.goal and not args.state:
            raise ConfigError("--goal needs --state: a PPDDL problem has both")
        _checked_output(output_folder, args.output)
        for path in export(args.input, args.output, args.state, args.goal):
            print(f"wrote {path}", file=sys.stderr)
        return 0
    if args.target != "nid":
        raise ConfigError("--from ppddl writes our language: give --to nid")
    text = import_files(args.input, args.problem)
    if args.output == "-":
        sys.stdout.write(text)
    else:
        _checked_output(output_file, args.output)
        Path(args.output).write_text(text, encoding="utf-8")
    return 0


def _checked_output(kind: Callable[[str], str], path: str) -> None:
    try:
        kind(path)
    except argparse.ArgumentTypeError as e:
        raise ConfigError(f"argument -o/--output: {e}") from None
