"""Reading the NID rule language into rule sets, states, data sets and goals, with every
problem of a file reported at once as ``FILE:LINE:COL: error: ...``.

Reading takes two passes: :mod:`nidrules.syntax` turns the text into items with positions,
and :mod:`nidrules.checking` checks them against the signature and builds the values. This
module holds the entry points.
"""

from __future__ import annotations

import re
from pathlib import Path

from lark import UnexpectedInput

from cliargs import Diagnostic, FileError, SourceText, read_text

from .checking import Document, check_action, check_document
from .data import Dataset
from .goals import AnyGoal
from .logic import Action
from .rules import RuleSet
from .signature import Signature
from .syntax import lone_atom_error, parse_items, parse_lone_atom

__all__ = ["Document", "load", "parse_action", "parse_data", "parse_document", "parse_goal",
           "parse_goal_text", "parse_rules", "parse_state", "read_text"]


def parse_document(text: str, path: str = "<string>", signature: Signature | None = None,
                   objects: frozenset[str] | None = None) -> Document:
    """Parse any file of the language; raises :class:`FileError` with every problem found.

    ``signature`` supplies declarations from elsewhere (a state file read against a rule
    file's symbols); the file may repeat them and add to them. ``objects``, when given, are
    the only objects ground atoms may name.
    """
    src = SourceText(text, path)
    parsed = parse_items(src)
    doc, errors = check_document(parsed, src, signature, objects)
    errors = parsed.errors + errors
    if errors:
        raise FileError(errors)
    return doc


def _wrong_kind(doc: Document, what: str):
    holds = "only declarations" if doc.kind == "symbols" else f"a {doc.kind} file's content"
    raise FileError([Diagnostic(doc.path, 0, 0, f"expected {what}, but the file holds {holds}")])


def parse_rules(text: str, path: str = "<string>", signature: Signature | None = None) -> RuleSet:
    doc = parse_document(text, path, signature)
    if doc.rules is None:
        _wrong_kind(doc, "rules")
    return doc.rules


def parse_state(text: str, path: str = "<string>", signature: Signature | None = None):
    doc = parse_document(text, path, signature)
    if len(doc.states) != 1 or doc.trajectories:
        _wrong_kind(doc, "exactly one state")
    return doc.states[0]


def parse_data(text: str, path: str = "<string>", signature: Signature | None = None) -> Dataset:
    doc = parse_document(text, path, signature)
    if not doc.trajectories:
        _wrong_kind(doc, "a transition data set (states with actions between them)")
    return doc.dataset()


def parse_goal(text: str, path: str = "<string>", signature: Signature | None = None) -> AnyGoal:
    doc = parse_document(text, path, signature)
    if len(doc.goals) != 1:
        _wrong_kind(doc, "exactly one goal")
    return doc.goals[0]


def parse_action(text: str, signature: Signature | None = None, path: str = "<action>",
                 objects: frozenset[str] | None = None) -> Action:
    """A ground action written as on the command line: ``grab(a)``; with ``objects``, it
    may name only those."""
    src = SourceText(text, path)
    try:
        loc = parse_lone_atom(src)
    except UnexpectedInput as err:
        raise FileError([lone_atom_error(src, err)]) from None
    action, errors = check_action(src, loc, signature, objects)
    if errors:
        raise FileError(errors)
    return action


_GOAL_KIND = re.compile(r"^\s*(sum|any|maximize|avoid)\s*:")


def parse_goal_text(text: str, signature: Signature | None = None, path: str = "<goal>",
                    objects: frozenset[str] | None = None) -> AnyGoal:
    """An inline goal such as ``on(a, b), on(b, c)``, ``sum: inside(a, t1), inside(b, t2)``
    or ``maximize: sum_height()``; diagnostics point into ``text`` itself."""
    prefix = "goal " if _GOAL_KIND.match(text) else "goal: "
    try:
        doc = parse_document(prefix + text, path, signature, objects)
    except FileError as e:
        shifted = [Diagnostic(d.path, d.line, max(d.column - len(prefix), 1), d.message,
                              text if d.line == 1 else d.source_line) for d in e.diagnostics]
        raise FileError(shifted) from None
    return doc.goals[0]


def load(path: str | Path, signature: Signature | None = None,
         objects: frozenset[str] | None = None) -> Document:
    return parse_document(read_text(path), str(path), signature, objects)
