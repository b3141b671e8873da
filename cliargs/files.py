"""Files on the command line: paths to read and write, checked before any work; text read
with the reason it is none; results written so that no reader sees half of them."""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Callable
from pathlib import Path

from .errors import FileError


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
        raise FileError.at(path, 0, 0, "is a folder, expected a file") from None
    except OSError as e:
        raise FileError.at(path, 0, 0, f"cannot read: {e.strerror or e}") from None
    kind = next((what for magic, what in SIGNATURES.items() if data.startswith(magic)), None)
    if kind is not None or b"\x00" in data[:8192]:
        raise FileError.at(path, 0, 0, f"{kind or 'a binary file'}, not text")
    if data.startswith(b"\xef\xbb\xbf"):  # a byte-order mark: invisible, and no content
        data = data[3:]
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        line = data.count(b"\n", 0, e.start) + 1
        column = e.start - (data.rfind(b"\n", 0, e.start) + 1) + 1
        raise FileError.at(path, line, column, f"not UTF-8 text (byte 0x{data[e.start]:02x}); "
                        "save the file as UTF-8") from None


def write_atomic(path: Path, content: str | bytes) -> None:
    """Write ``content`` to ``path`` so that a reader sees the old file or the new one, never a
    part (a temporary file beside it, then renamed over it)."""
    tmp = path.with_suffix(path.suffix + ".tmp")
    if isinstance(content, bytes):
        tmp.write_bytes(content)
    else:
        tmp.write_text(content)
    os.replace(tmp, path)


def write_output(name: str, text: str) -> None:
    """Write ``text`` to the file ``name`` (atomically), or to standard output for ``-``."""
    if name == "-":
        sys.stdout.write(text)
    else:
        write_atomic(Path(name), text)
