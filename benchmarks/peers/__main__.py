"""python -m benchmarks.peers build|status: build the benchmarks' peers outside the checkout,
or say what is built."""

from __future__ import annotations

import argparse
import json
import sys

from cliargs import positive_int

from . import libprada_harness, ndr_python, not_built, peers_dir
from .build import (
    BuildError,
    build_libprada,
    build_ndr,
    check_outside,
    read_manifest,
    source_of,
    write_manifest,
)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks.peers", description=__doc__)
    verbs = parser.add_subparsers(dest="verb", required=True)
    b = verbs.add_parser("build", help="build libPRADA 1.2 and its harness, and ndr's venv")
    b.add_argument("--only", choices=("libprada", "ndr"), help="build one peer only")
    b.add_argument("--libprada-source", help="shoefer/mbrrl2: a bare git directory or a source "
                   "folder (default: $MBRRL2_SOURCE, else where fetch puts it)")
    b.add_argument("--ndr-source", help="tomsilver/ndr: a git directory or a source folder "
                   "(default: $NDR_SOURCE, else where fetch puts it)")
    b.add_argument("--jobs", type=positive_int, default=2,
                   help="parallel compile jobs (default 2)")
    b.add_argument("--no-demos", action="store_true", help="skip building libPRADA's demos")
    verbs.add_parser("status", help="where the peers are and whether they are built")
    args = parser.parse_args(argv)
    peers = peers_dir()
    if args.verb == "status":
        print(f"PEERS_DIR: {peers}")
        harness, ndr = libprada_harness(), ndr_python()
        print(f"libPRADA harness: {harness}" if harness else not_built("libPRADA"))
        print(f"ndr: {ndr[0]} with {ndr[1]}" if ndr else not_built("ndr"))
        manifest = read_manifest(peers)
        if manifest:
            print(json.dumps(manifest, indent=2))
        return 0
    try:
        check_outside(peers)
        peers.mkdir(parents=True, exist_ok=True)
        if args.only in (None, "libprada"):
            entry = build_libprada(peers, source_of("libprada", args.libprada_source),
                                   args.jobs, not args.no_demos)
            write_manifest(peers, {"libprada": entry})
        if args.only in (None, "ndr"):
            write_manifest(peers, {"ndr": build_ndr(peers, source_of("ndr", args.ndr_source))})
    except BuildError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    print(f"built into {peers}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
