"""The command lines' shared conventions, below all four packages (``nidrules``, ``prada``,
``worlds`` and ``symground`` import it; it imports none of them):

* argparse value types that refuse bad values with the flag's name (argparse prefixes
  ``argument --flag:``), including file names the system cannot use (too long, in ``/proc``,
  a folder where a file was expected) and ``--jobs`` beyond the machine's cores (capped, with
  a note);
* parsers that take no abbreviated flags, show every default once, and run checks that relate
  several options (``Parser.add_check``) before any work;
* :func:`read_text`, which reads a text file or says why it is none (binary, not UTF-8 at a
  line and column, a folder), dropping a byte-order mark;
* one handler, :func:`run_command`, that turns errors into messages with the exit status of
  the README's contract: 0 done, 1 a file's contents (``FILE:LINE:COL: error: ...``), 2 a value
  that cannot be used, 130 interrupted (Ctrl-C), 143 terminated (SIGTERM). Both signals raise
  in the main thread, so that every ``finally`` runs and no worker process outlives the command.
"""

from __future__ import annotations

import argparse
import math
import os
import re
import signal
import sys
import threading
from collections.abc import Callable, Sequence
from pathlib import Path

INTERRUPTED = 130  # the shell's status for a process stopped by Ctrl-C
TERMINATED = 143  # ... and by SIGTERM


class FileError(ValueError):
    """A file whose contents cannot be used, at a place: ``FILE:LINE:COL: error: message``
    (line and column count from 1; 0 means the file as a whole)."""

    def __init__(self, path, line: int, column: int, message: str,
                 source_line: str | None = None) -> None:
        self.path, self.line, self.column = str(path), line, column
        self.message, self.source_line = message, source_line
        super().__init__(self.format())

    def format(self) -> str:
        where = ":".join(str(v) for v in (self.path, self.line, self.column) if v)
        head = f"{where}: error: {self.message}"
        if self.source_line is None or self.line <= 0:
            return head
        caret = " " * (max(self.column, 1) - 1) + "^"
        return f"{head}\n    {self.source_line.rstrip()}\n    {caret}"


class UsageError(Exception):
    """A command-line value that cannot be used; the message names the flag (exit 2)."""


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised like Ctrl-C so that the same clean-up runs (workers stopped)."""


# --- help -------------------------------------------------------------------------------------

class HelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """Each option's default once: not when its help already says it, not ``None`` or an empty
    value, not for switches."""

    def _get_help_string(self, action):
        help = action.help or ""
        default = action.default
        if (default is argparse.SUPPRESS or default is None or default is False
                or default in ("", (), [], {}) or re.search(r"\bdefault", help)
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


# --- values -----------------------------------------------------------------------------------

def number(kind: type = int, low: float | None = None, high: float | None = None,
           low_open: bool = False, high_open: bool = False) -> Callable[[str], float]:
    """An argparse type for a finite number of ``kind`` in a range (open or closed ends)."""
    lo = "" if low is None else ("(" if low_open else "[") + f"{low:g}"
    hi = "" if high is None else f"{high:g}" + (")" if high_open else "]")
    what = "a whole number" if kind is int else "a number"
    if low is not None and high is not None:
        expected = f"{what} in {lo}, {hi}"
    elif low is not None:
        expected = f"{what} {'above' if low_open else 'of at least'} {low:g}"
    elif high is not None:
        expected = f"{what} {'below' if high_open else 'of at most'} {high:g}"
    else:
        expected = what

    def parse(text: str):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {expected}, got {text!r}") from None
        if isinstance(value, float) and not math.isfinite(value):
            raise argparse.ArgumentTypeError(f"expected {expected}, got {text!r}")
        too_low = low is not None and (value <= low if low_open else value < low)
        too_high = high is not None and (value >= high if high_open else value > high)
        if too_low or too_high:
            raise argparse.ArgumentTypeError(f"expected {expected}, got {text!r}")
        return value

    parse.__name__ = expected  # argparse names the type in some messages
    return parse


positive_int = number(int, 1)
non_negative_int = number(int, 0)
random_seed = number(int, 0)  # numpy's seeds are non-negative
probability = number(float, 0.0, 1.0)
positive_float = number(float, 0.0, low_open=True)
non_negative_float = number(float, 0.0)
discount = number(float, 0.0, 1.0, low_open=True)
MAX_HORIZON = 50  # a planning horizon beyond it is no plan anyone waits for
horizon = number(int, 1, MAX_HORIZON)
MAX_SAMPLES = 100_000  # PRADA's samples per call: beyond it a call takes minutes per object
planner_samples = number(int, 1, MAX_SAMPLES)


def available_cores() -> int:
    """The cores this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def jobs(text: str) -> int:
    """``--jobs``: worker processes, at least 1 and capped at this machine's cores (saying
    so), so that a typo cannot start thousands of processes."""
    value = positive_int(text)
    cores = available_cores()
    if value > cores:
        print(f"note: --jobs {value} is more than the {cores} cores of this machine; using "
              f"{cores}", file=sys.stderr)
        return cores
    return value


jobs.__name__ = "a whole number of at least 1"


def int_list(text: str) -> list[int]:
    """Comma-separated whole numbers of at least 1 (sorted, each once)."""
    parts = [p.strip() for p in text.split(",") if p.strip()]
    try:
        values = [int(p) for p in parts]
    except ValueError:
        values = []
    if not values or min(values) < 1:
        raise argparse.ArgumentTypeError(f"expected comma-separated whole numbers of at least "
                                         f"1, got {text!r}")
    return sorted(set(values))


NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


def symbol_name(text: str) -> str:
    """A name as the rule language writes predicates: a letter or '_', then letters, digits
    or '_' (it also names folders and files)."""
    if not NAME.match(text):
        raise argparse.ArgumentTypeError(
            f"expected a name of letters, digits and '_' that starts with a letter, got "
            f"{text!r}")
    return text


# --- files ------------------------------------------------------------------------------------

def _short(text: str, limit: int = 80) -> str:
    return text if len(text) <= limit else text[:limit - 3] + "..."


def _os_reason(text: str, e: OSError) -> argparse.ArgumentTypeError:
    return argparse.ArgumentTypeError(f"{_short(text)}: {e.strerror or e}")


def existing_file(text: str) -> str:
    """A path to a file that exists."""
    path = Path(text)
    try:
        if path.is_dir():
            raise argparse.ArgumentTypeError(f"{text}: is a folder, expected a file")
        if not path.exists():
            raise argparse.ArgumentTypeError(f"{_short(text)}: no such file")
        if not path.is_file():
            raise argparse.ArgumentTypeError(f"{text}: not a file")
    except OSError as e:  # a name too long, a loop of links, ...
        raise _os_reason(text, e) from None
    return text


def is_file(text: str) -> bool:
    """Whether ``text`` names a file; ``False`` for names the system refuses (too long)."""
    try:
        return Path(text).is_file()
    except OSError:
        return False


def _is_dir(text: str) -> bool:
    try:
        return Path(text).is_dir()
    except OSError:
        return False


def _writable(path: Path) -> None:
    """Raises OSError unless ``path`` can be written: opens it for appending (nothing is
    truncated), and removes it again if it did not exist."""
    existed = path.exists()
    with open(path, "a"):
        pass
    if not existed:
        path.unlink()


def output_file(text: str) -> str:
    """A path to write to ('-' for standard output); its folder is created if missing, and
    the file must be writable there (not in ``/proc``, not a folder)."""
    if text == "-":
        return text
    path = Path(text)
    try:
        if path.is_dir():
            raise argparse.ArgumentTypeError(f"{text}: is a folder, expected a file name")
    except OSError as e:
        raise _os_reason(text, e) from None
    created: list[Path] = []
    try:
        missing = [p for p in (path.parent, *path.parent.parents) if not p.exists()]
        path.parent.mkdir(parents=True, exist_ok=True)
        created = missing
        _writable(path)
    except OSError as e:
        for folder in created:  # nothing left behind
            try:
                folder.rmdir()
            except OSError:
                break
        raise argparse.ArgumentTypeError(f"{_short(text)}: cannot be written "
                                         f"({e.strerror or e})") from None
    return text


def output_file_with(suffix: str, what: str) -> Callable[[str], str]:
    """An :func:`output_file` whose name must end in ``suffix`` (any case), e.g. a picture."""
    def parse(text: str) -> str:
        if _is_dir(text):
            return output_file(text)  # says it is a folder
        if not text.lower().endswith(suffix):
            raise argparse.ArgumentTypeError(f"expected {what} file name ending in {suffix}, "
                                             f"got {text!r}")
        return output_file(text)

    parse.__name__ = f"{what} file name"
    return parse


png_file = output_file_with(".png", "a PNG")


def output_folder(text: str) -> str:
    """A folder to write results into (created when the command runs)."""
    path = Path(text)
    try:
        if path.exists() and not path.is_dir():
            raise argparse.ArgumentTypeError(f"{text}: is a file, expected a folder")
        # the nearest existing folder must take new entries
        existing = next(p for p in (path, *path.parents) if p.exists())
        virtual = existing.resolve().parts[1:2] in (("proc",), ("sys",))  # no files made there
        if virtual or not os.access(existing, os.W_OK | os.X_OK):
            raise argparse.ArgumentTypeError(f"{_short(text)}: cannot be written "
                                             f"({existing} takes no new files)")
    except OSError as e:
        raise _os_reason(text, e) from None
    return text


SIGNATURES = {b"\x89PNG": "a PNG picture", b"%PDF": "a PDF document", b"PK\x03\x04":
              "a zip archive", b"\x7fELF": "a program", b"\x93NUMPY": "a numpy array"}


def read_text(path: str | Path) -> str:
    """A file's text (UTF-8, a byte-order mark dropped); a file that is no text, or cannot be
    read, is a :class:`FileError` naming it (with the line and column of a bad byte)."""
    try:
        data = Path(path).read_bytes()
    except IsADirectoryError:
        raise FileError(path, 0, 0, "is a folder, expected a file") from None
    except OSError as e:
        raise FileError(path, 0, 0, f"cannot read: {e.strerror or e}") from None
    kind = next((what for magic, what in SIGNATURES.items() if data.startswith(magic)), None)
    if kind is not None or b"\x00" in data[:8192]:
        raise FileError(path, 0, 0, f"{kind or 'a binary file'}, not text")
    if data.startswith(b"\xef\xbb\xbf"):  # a byte-order mark: invisible, and no content
        data = data[3:]
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        line = data.count(b"\n", 0, e.start) + 1
        column = e.start - (data.rfind(b"\n", 0, e.start) + 1) + 1
        raise FileError(path, line, column, f"not UTF-8 text (byte 0x{data[e.start]:02x}); "
                        "save the file as UTF-8") from None


# --- running ----------------------------------------------------------------------------------

def _raise_terminated(signum, frame):
    raise Terminated()


def run_command(parser: argparse.ArgumentParser, argv: Sequence[str] | None,
                errors: tuple[type[BaseException], ...] = (),
                file_errors: tuple[type[BaseException], ...] = ()) -> int:
    """Parse ``argv`` and run ``args.run(args)``. A file's contents (:class:`FileError` and
    the package's ``file_errors``, printed with their ``format()``) exit 1; a value
    (:class:`UsageError` and the package's own ``errors``) exits 2 with ``error: ...``; Ctrl-C
    exits 130 and SIGTERM 143, saying what was kept (experiments set ``resumable=True`` as a
    parser default: their finished runs are in ``--out``)."""
    try:
        args = parser.parse_args(argv)
    except SystemExit as e:  # a usage error (2, printed by argparse) or --help (0)
        return int(e.code or 0)
    main_thread = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGTERM, _raise_terminated) if main_thread else None
    try:
        return args.run(args)
    except (FileError, *file_errors) as e:
        print(e.format() if hasattr(e, "format") else str(e), file=sys.stderr)
        return 1
    except KeyboardInterrupt as e:
        kept = (f"; finished runs are kept in {args.out}, run the same command again to "
                "resume" if getattr(args, "resumable", False) else "")
        word = "terminated" if isinstance(e, Terminated) else "interrupted"
        print(f"{word}{kept}", file=sys.stderr)
        return TERMINATED if isinstance(e, Terminated) else INTERRUPTED
    except BrokenPipeError:  # e.g. piped into head
        return 0
    except (UsageError, *errors) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except OSError as e:  # a file that vanished or cannot be written after the checks
        where = f"{e.filename}: " if getattr(e, "filename", None) else ""
        print(f"error: {where}{e.strerror or e}", file=sys.stderr)
        return 2
    finally:
        if main_thread:
            signal.signal(signal.SIGTERM, previous)
