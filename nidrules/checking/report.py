"""The diagnostics of one file, collected as its items are checked."""

from __future__ import annotations

from cliargs import Diagnostic, SourceText

from ..syntax import Pos


class Report:
    """The diagnostics of one file, in the order they are found."""

    def __init__(self, src: SourceText) -> None:
        self.src = src
        self.errors: list[Diagnostic] = []

    @property
    def count(self) -> int:
        """How many problems so far (a check compares it before and after its item)."""
        return len(self.errors)

    def error(self, pos: Pos, message: str) -> None:
        self.errors.append(self.src.diagnostic(pos.line, pos.column, message))
