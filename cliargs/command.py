"""Parsers and the one handler that runs a command and turns its errors into messages."""

from __future__ import annotations

import argparse
import re
import signal
import sys
import threading
import time
import traceback
from collections.abc import Callable, Sequence

from .errors import ConfigError, FileError, Terminated

INTERRUPTED = 130  # the shell's status for a process stopped by Ctrl-C
TERMINATED = 143  # ... and by SIGTERM
BUG = 70  # sysexits' EX_SOFTWARE: an internal error, reported with its traceback


class HelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """Each option's default once: not when its help already says it ("(default ..." or
    "default: ..."), not ``None`` or an empty value, not for switches."""

    def _get_help_string(self, action):
        help = action.help or ""
        default = action.default
        if (default is argparse.SUPPRESS or default is None or default is False
                or default in ("", (), [], {}) or re.search(r"\(default\b|\bdefault:", help)
                or isinstance(action, argparse._StoreConstAction | argparse._HelpAction)
                or not action.option_strings):
            return help
        return help + " (default: %(default)s)"


class Parser(argparse.ArgumentParser):
    """An ArgumentParser without abbreviated flags (``--stat`` is not ``--stats-json``) that
    shows each option's default in its help, and checks relations between options
    (:meth:`add_check`) right after parsing, before any work."""

    def __init__(self, *args, **kwargs) -> None:
        kwargs.setdefault("allow_abbrev", False)
        kwargs.setdefault("formatter_class", HelpFormatter)
        super().__init__(*args, **kwargs)
        self._checks: list[Callable[[argparse.Namespace], str | None]] = []

    def add_check(self, check: Callable[[argparse.Namespace], str | None]) -> None:
        """``check(args)`` returns a message naming the flags when the options cannot be used
        together (argparse then exits 2 with the usage line), else ``None``."""
        self._checks.append(check)

    def parse_known_args(self, args=None, namespace=None):
        namespace, extras = super().parse_known_args(args, namespace)
        for check in self._checks:
            message = check(namespace)
            if message:
                self.error(message)
        return namespace, extras


def plural(n: int, word: str, words: str | None = None) -> str:
    """How messages count: "1 run", "3 runs" ("1 push", "3 pushes" with ``words``)."""
    return f"{n} {word if n == 1 else words or word + 's'}"


def _raise_terminated(signum, frame):
    raise Terminated()


def run_command(parser: argparse.ArgumentParser, argv: Sequence[str] | None) -> int:
    """Parse ``argv`` and run ``args.run(args)``, with the exit statuses of the README's
    contract: 0 done; 1 a file's contents (:class:`FileError`, every diagnostic); 2 a value
    that cannot be used (:class:`ConfigError`, ``error: ...``) or a file the system refuses;
    130 interrupted (Ctrl-C) and 143 terminated (SIGTERM), saying what was kept (experiments
    set ``resumable=True`` as a parser default: their finished runs are in ``--out``). Both
    signals raise in the main thread, so that every ``finally`` runs and no worker process
    outlives the command. Any other exception is a bug: its traceback, one line saying so,
    and status 70."""
    started = time.perf_counter()
    try:
        args = parser.parse_args(argv)
    except SystemExit as e:  # a usage error (2, printed by argparse) or --help (0)
        return int(e.code or 0)
    args.started = getattr(args, "started", started)  # what the command's work took
    main_thread = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGTERM, _raise_terminated) if main_thread else None
    try:
        return args.run(args)
    except FileError as e:
        print(e.format(), file=sys.stderr)
        return 1
    except ConfigError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as e:
        kept = (f"; finished runs are kept in {args.out}, run the same command again to "
                "resume" if getattr(args, "resumable", False) else "")
        word = "terminated" if isinstance(e, Terminated) else "interrupted"
        print(f"{word}{kept}", file=sys.stderr)
        return TERMINATED if isinstance(e, Terminated) else INTERRUPTED
    except BrokenPipeError:  # e.g. piped into head
        return 0
    except OSError as e:  # a file that vanished or cannot be written after the checks
        where = f"{e.filename}: " if getattr(e, "filename", None) else ""
        print(f"error: {where}{e.strerror or e}", file=sys.stderr)
        return 2
    except Exception as e:
        traceback.print_exc()
        print(f"internal error ({type(e).__name__}): a bug of the toolkit, not of the input; "
              "please report it with the traceback above", file=sys.stderr)
        return BUG
    finally:
        if main_thread:
            signal.signal(signal.SIGTERM, previous)
