"""Errors a person can act on: ``FILE:LINE:COL: error: message``, the line and a caret."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass


@dataclass(frozen=True)
class Diagnostic:
    """One problem in an input file; line and column count from 1 (0: the file as a whole)."""

    path: str
    line: int
    column: int
    message: str
    source_line: str | None = None

    def format(self) -> str:
        if self.line <= 0:
            return f"{self.path}: error: {self.message}"
        head = f"{self.path}:{self.line}:{self.column}: error: {self.message}"
        if self.source_line is None:
            return head
        text = self.source_line.rstrip("\n").expandtabs(1)
        caret = " " * (max(self.column, 1) - 1) + "^"
        return f"{head}\n    {text}\n    {caret}"


class InputError(Exception):
    """Raised for bad input; carries every diagnostic found, not just the first."""

    def __init__(self, diagnostics: Sequence[Diagnostic]) -> None:
        self.diagnostics = sorted(diagnostics, key=lambda d: (d.path, d.line, d.column))
        super().__init__(self.format())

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
