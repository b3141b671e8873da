"""python -m benchmarks.peers build|status: build the benchmarks' peers outside the checkout,
or say what is built and where their sources are."""

from __future__ import annotations

import argparse
import json
import sys

from cliargs import ConfigError, Parser, jobs, run_command

from . import libprada_harness, ndr_python, not_built, peers_dir
from .build import (
    SOURCES,
    BuildError,
    build_libprada,
    build_ndr,
    check_outside,
    read_manifest,
    source_of,
    write_manifest,
)

PEERS = {"libprada": "libPRADA", "ndr": "ndr"}  # --only's names, and as messages name them


def build_parser() -> Parser:
    """The command line: ``build`` (with where the sources are) and ``status``."""
    parser = Parser(prog="python -m benchmarks.peers", description=__doc__)
    verbs = parser.add_subparsers(dest="verb", required=True)
    b = verbs.add_parser("build", help="build libPRADA 1.2 and its harness, and ndr's venv")
    b.add_argument("--only", choices=tuple(PEERS), help="build one peer only")
    for peer, spec in SOURCES.items():
        b.add_argument(f"--{peer}-source", metavar="DIR",
                       help=f"{spec.url}: a clone, a bare git directory or a source folder "
                            f"(default: ${spec.variable}, else {spec.default()}, where "
                            f"`{spec.clone()}` puts it)")
    b.add_argument("--jobs", type=jobs, default=2, help="parallel compile jobs")
    b.add_argument("--no-demos", action="store_true", help="skip building libPRADA's demos")
    b.set_defaults(run=cmd_build)
    s = verbs.add_parser("status", help="where the peers are, whether they are built, and "
                                        "where their sources are")
    s.set_defaults(run=cmd_status)
    return parser


def source_line(peer: str) -> str:
    """Where ``peer``'s sources are, or why there are none and how to get them."""
    try:
        return f"  {SOURCES[peer].name} sources: {source_of(peer)}"
    except ConfigError as e:
        return f"  {e}"


def cmd_status(args: argparse.Namespace) -> int:
    print(f"PEERS_DIR: {peers_dir()}")
    harness, ndr = libprada_harness(), ndr_python()
    print(f"libPRADA harness: {harness}" if harness else not_built("libPRADA"))
    if harness is None:
        print(source_line("libprada"))
    print(f"ndr: {ndr[0]} with {ndr[1]}" if ndr else not_built("ndr"))
    if ndr is None:
        print(source_line("ndr"))
    manifest = read_manifest(peers_dir())
    if manifest:
        print(json.dumps(manifest, indent=2))
    return 0


def cmd_build(args: argparse.Namespace) -> int:
    peers = peers_dir()
    check_outside(peers)
    chosen = [args.only] if args.only else list(PEERS)
    # every source checked before any build, so that a wrong one does not wait for the other
    sources = {peer: source_of(peer, getattr(args, f"{peer}_source")) for peer in chosen}
    peers.mkdir(parents=True, exist_ok=True)
    try:
        if "libprada" in sources:
            entry = build_libprada(peers, sources["libprada"], args.jobs, not args.no_demos)
            write_manifest(peers, {"libprada": entry})
        if "ndr" in sources:
            write_manifest(peers, {"ndr": build_ndr(peers, sources["ndr"])})
    except BuildError as e:  # a build step failed: its log says why
        print(f"error: {e}", file=sys.stderr)
        return 1
    print(f"built into {peers}")
    return 0


def main(argv: list[str] | None = None) -> int:
    """Run the command line: exit 2 for a value or folder that cannot be used (a missing or
    wrong source, ``$PEERS_DIR`` in the checkout), 1 for a failed build step."""
    return run_command(build_parser(), argv)


if __name__ == "__main__":
    sys.exit(main())
