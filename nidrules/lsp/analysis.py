"""What the language server knows about a ``.nid`` text, without any editor protocol: the
``check`` diagnostics, the canonical form (``fmt``), where each symbol is declared or
defined, and the words to complete. Positions count from 1, as in
:class:`cliargs.Diagnostic`; the server converts them to the protocol's.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from cliargs import Diagnostic, FileError, SourceText

from ..parser import load, parse_document, read_text
from ..printer import format_document
from ..signature import Signature
from ..syntax import RawRule, parse_items

KEYWORDS = ("predicates", "functions", "actions", "objects", "derived", "rule", "default",
            "state", "action", "trajectory", "goal", "forall", "exists", "count", "sum",
            "avg", "max", "reward", "any", "maximize", "avoid", "not", "noise", "no change")
_WORD = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


@dataclass(frozen=True)
class Symbol:
    """A declared or derived symbol: what it is, where, and the text that defines it."""

    name: str
    kind: str  # "predicate", "function", "action" or "derived"
    path: str
    line: int
    column: int
    text: str


def domain_signature(domain: str | None) -> Signature | None:
    """The declarations of a domain file (the server's ``domain`` option), if it reads."""
    if not domain:
        return None
    try:
        return load(domain).signature
    except (FileError, OSError):
        return None


def diagnostics(text: str, path: str, signature: Signature | None = None) -> list[Diagnostic]:
    """Exactly what ``check`` reports for this text, at the same positions (those that are in
    this file: a conflict with the domain file is reported at both places)."""
    try:
        doc = parse_document(text, path, signature)
    except FileError as e:
        return [d for d in e.diagnostics if d.path == path]
    if not doc.items:
        return [Diagnostic(path, 0, 0, "the file is empty: no declarations, rules, states, "
                                       "actions or goals")]
    return []


def formatted(text: str, path: str, signature: Signature | None = None) -> str | None:
    """The canonical form (``fmt``), or ``None`` while the text has errors."""
    try:
        return format_document(parse_document(text, path, signature))
    except FileError:
        return None


def symbols(text: str, path: str) -> dict[str, Symbol]:
    """Every symbol the text declares or derives (even while other items have errors)."""
    src = SourceText(text, path)
    found: dict[str, Symbol] = {}
    for item in parse_items(src).items:
        if isinstance(item, RawRule):
            continue
        if item.kind in ("predicates", "functions", "actions"):
            kind = item.kind[:-1]
            for loc in item.payload:
                s = loc.value
                arity = f"/{s.arity.value}" if s.arity else f"({', '.join(s.types or ())})"
                rng = f" {s.range}" if s.range else ""
                found.setdefault(s.name, Symbol(s.name, kind, path, loc.pos.line,
                                                loc.pos.column, f"{kind} {s.name}{arity}{rng}"))
        elif item.kind == "derived":
            head = item.payload[0]
            lines = src.lines[item.pos.line - 1:max(item.end_line, item.pos.line)]
            found.setdefault(head.value[0], Symbol(head.value[0], "derived", path,
                                                   head.pos.line, head.pos.column,
                                                   "\n".join(s.strip() for s in lines)))
    return found


def known_symbols(text: str, path: str, domain: str | None) -> dict[str, Symbol]:
    """The text's symbols, then the domain file's that the text does not declare itself."""
    own = symbols(text, path)
    if domain and Path(domain).is_file():
        try:
            text_of_domain = read_text(domain)  # a byte-order mark dropped
        except FileError:  # binary or not UTF-8: the editor still gets the text's own
            return own
        for name, s in symbols(text_of_domain, domain).items():
            own.setdefault(name, s)
    return own


def word_at(text: str, line: int, column: int) -> str | None:
    """The name under a position (line and column from 1)."""
    lines = text.splitlines()
    if not 0 < line <= len(lines):
        return None
    for m in _WORD.finditer(lines[line - 1]):
        if m.start() < column <= m.end() + 1:
            return m.group(0)
    return None


def completions(text: str, path: str, domain: str | None) -> list[tuple[str, str]]:
    """(word, what it is) for every declared symbol and keyword."""
    names = [(s.name, s.text) for s in known_symbols(text, path, domain).values()]
    return names + [(k, "keyword") for k in KEYWORDS]
