"""``python -m symground teach``: teach a symbol yourself, in the terminal or a browser."""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Callable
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
from worlds.cleanup import CleanupParams

from ..grounding.session import CLEANUP_SYMBOLS, TeachingSession
from ..grounding.terminal import teach_in_terminal

TOKEN_VARIABLE = "SYMGROUND_TOKEN"  # a token kept across restarts, out of the process list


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
                   help=f"objects per sampled scene (default: {CleanupParams().objects} for "
                        f"{', '.join(CLEANUP_SYMBOLS)}, whose scenes are the cleanup's, 2 for "
                        "the others)")
    p.add_argument("--strategy", choices=("global", "local", "random"), default="global",
                   help="how questions are chosen: global (Eq. 5.3-5.4, which beats the others "
                        "at every budget measured), local (Eq. 5.5) or random")
    p.add_argument("--queries", type=positive_int, default=10,
                   help="questions in this sitting (an undone answer's question is asked "
                        "again and counts once)")
    p.add_argument("--seed", type=random_seed, default=None,
                   help="seed of a new session (default 0)")
    web = p.add_argument_group("teaching in a browser")
    web.add_argument("--web", action="store_true",
                     help="serve a page that asks the questions (its address, with a token, "
                          "is printed first); stop with Ctrl-C")
    web.add_argument("--host", default="127.0.0.1",
                     help="with --web: the address to listen on (0.0.0.0 or ::, every network; :: "
                          "takes IPv6 and IPv4)")
    web.add_argument("--port", type=number(int, 0, 65535), default=8765,
                     help="with --web: the port (0: any free port)")
    web.add_argument("--no-browser", action="store_true",
                     help="with --web: do not open the page in a browser")
    web.add_argument("--token", default=None,
                     help=f"with --web: the page's token, kept across restarts so that an open "
                          f"tab goes on working (default: ${TOKEN_VARIABLE} if set, else a "
                          "fresh random one each start; the variable keeps it out of the "
                          "process list)")
    p.add_check(lambda a: None if a.web else next(
        (f"{flag} is for --web" for flag, given in (
            ("--host", a.host != "127.0.0.1"), ("--port", a.port != 8765),
            ("--no-browser", a.no_browser), ("--token", a.token is not None)) if given),
        None))
    p.set_defaults(run=cmd_teach)


def cmd_teach(args: argparse.Namespace) -> int:
    """Teach in the terminal, or serve the page (Flask imported only then)."""
    if args.web:  # a bad address or token is said before the session is touched
        from ..web.server import checked_token, listen

        token = _token(args.token, checked_token)
        listening = listen(args.host, args.port)
    session = TeachingSession.open(
        Path(args.session or f"teach-{args.symbol}"), args.symbol, args.arity, args.pool,
        args.objects, args.seed)
    if not args.web:
        return teach_in_terminal(session, args.strategy, args.queries, input_fn=input,
                                 output=sys.stdout)
    from ..web import Sitting, serve

    sitting = Sitting(session, args.strategy, args.queries)
    try:
        serve(sitting, listening, token, not args.no_browser, sys.stdout)
    finally:
        sitting.close()
        print(saved(session), flush=True)
    return 0


def _token(option: str | None, check: Callable[[str, str], str]) -> str | None:
    """The token chosen with --token, else in the environment (an empty variable is unset),
    else ``None`` (a fresh one)."""
    if option is not None:
        return check(option, "--token")
    kept = os.environ.get(TOKEN_VARIABLE) or None
    return None if kept is None else check(kept, f"${TOKEN_VARIABLE}")


def saved(session: TeachingSession) -> str:
    """What a stopped sitting leaves, naming only the files that exist."""
    if not session.answers_path.exists():
        return f"No answer was given; the session in {session.directory} is kept for next time."
    said = f"{plural(len(session.answered), 'answer')} saved in {session.answers_path}"
    if session.symbol_path.exists():
        said += f"; the symbol in {session.symbol_path}"
    return said
