"""The errors a person can act on, and how they read.

* :class:`ConfigError`: a value, a setting or a combination of them that cannot be used; its
  message names the flag or the offending value and what was expected (exit status 2).
* :class:`FileError`: a file whose contents cannot be used, with every :class:`Diagnostic`
  found (``FILE:LINE:COL: error: message``, the line and a caret; exit status 1).

Any other exception a command meets is a bug of the toolkit, not the user's mistake, and keeps
its traceback (:func:`cliargs.run_command`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass


class ConfigError(ValueError):
    """A value or setting that cannot be used; the message names it and what was expected."""


@dataclass(frozen=True)
class Diagnostic:
    """One problem in an input file; line and column count from 1 (0: the file as a whole, or
    the whole line)."""

    path: str
    line: int
    column: int
    message: str
    source_line: str | None = None

    def format(self) -> str:
        """``FILE:LINE:COL: error: message``, then the line and a caret under the column (a tab
        is shown as one space, so that the caret stands under the character it counts)."""
        where = ":".join(str(v) for v in (self.path, self.line, self.column) if v)
        head = f"{where}: error: {self.message}"
        if self.source_line is None or self.line <= 0:
            return head
        text = self.source_line.rstrip("\r\n").expandtabs(1)
        caret = " " * (max(self.column, 1) - 1) + "^"
        return f"{head}\n    {text}\n    {caret}"


class FileError(ConfigError):
    """A file whose contents cannot be used; carries every diagnostic found, in file order."""

    def __init__(self, diagnostics: Sequence[Diagnostic]) -> None:
        self.diagnostics = sorted(diagnostics, key=lambda d: (d.path, d.line, d.column))
        super().__init__(self.format())

    @classmethod
    def at(cls, path, line: int, column: int, message: str,
           source_line: str | None = None) -> FileError:
        """The error of one problem at a place of a file."""
        return cls([Diagnostic(str(path), line, column, message, source_line)])

    def format(self) -> str:
        return "\n".join(d.format() for d in self.diagnostics)


class SourceText:
    """A file's text with its name, for building diagnostics at positions."""

    def __init__(self, text: str, path: str = "<string>") -> None:
        self.text = text
        self.path = path
        self.lines = text.splitlines()

    def diagnostic(self, line: int, column: int, message: str) -> Diagnostic:
        source = self.lines[line - 1] if 0 < line <= len(self.lines) else None
        return Diagnostic(self.path, line, column, message, source)


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised like Ctrl-C so that the same clean-up runs (workers stopped)."""
