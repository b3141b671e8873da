"""``python -m symground teach``: teach a symbol yourself, in the terminal or a browser."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from cliargs import (
    existing_file,
    number,
    output_folder,
    plural,
    positive_int,
    random_seed,
    symbol_name,
)


def add_teach(sub) -> None:
    p = sub.add_parser("teach", help="teach a symbol yourself: answer yes/no about scenes, "
                       "in the terminal or (--web) in a browser")
    p.add_argument("--symbol", required=True, type=symbol_name,
                   help="the predicate's name, e.g. on")
    p.add_argument("--arity", type=int, choices=(1, 2), default=None,
                   help="1 or 2 (known symbols know theirs; others default to 2)")
    p.add_argument("--session", default=None, type=output_folder,
                   help="folder of the session (default: teach-SYMBOL); rerun to resume")
    p.add_argument("--pool", default=None, type=existing_file,
                   help="scene pool (default: 200 scenes sampled once)")
    p.add_argument("--objects", type=positive_int, default=None,
                   help="objects per sampled scene (default 2)")
    p.add_argument("--strategy", choices=("local", "global", "random"), default="local",
                   help="how questions are chosen")
    p.add_argument("--queries", type=positive_int, default=10,
                   help="questions in this sitting")
    p.add_argument("--seed", type=random_seed, default=None,
                   help="seed of a new session (default 0)")
    web = p.add_argument_group("teaching in a browser")
    web.add_argument("--web", action="store_true",
                     help="serve a page that asks the questions (its address, with a token, "
                          "is printed first); stop with Ctrl-C")
    web.add_argument("--host", default="127.0.0.1",
                     help="with --web: the address to listen on (0.0.0.0: every network)")
    web.add_argument("--port", type=number(int, 0, 65535), default=8765,
                     help="with --web: the port (0: any free port)")
    web.add_argument("--no-browser", action="store_true",
                     help="with --web: do not open the page in a browser")
    p.add_check(lambda a: None if a.web else next(
        (f"{flag} is for --web" for flag, given in (
            ("--host", a.host != "127.0.0.1"), ("--port", a.port != 8765),
            ("--no-browser", a.no_browser)) if given), None))
    p.set_defaults(run=cmd_teach)


def cmd_teach(args: argparse.Namespace) -> int:
    from ..grounding.session import TeachingSession  # renders with pybullet: imported when needed

    session = TeachingSession.open(
        Path(args.session or f"teach-{args.symbol}"), args.symbol, args.arity, args.pool,
        args.objects, args.seed)
    if not args.web:
        return session.run(args.strategy, args.queries, input_fn=input, output=sys.stdout)
    from ..web import Sitting, serve

    sitting = Sitting(session, args.strategy, args.queries)
    try:
        serve(sitting, args.host, args.port, not args.no_browser, sys.stdout)
    finally:
        sitting.close()
        print(f"{plural(len(session.answered), 'answer')} saved in {session.answers_path}; "
              f"the symbol in {session.symbol_path}", flush=True)
    return 0
