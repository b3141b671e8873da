"""Pass 1 of reading the rule language: text to items with positions (grammar in ``nid.lark``).

Lark turns a file into items (a section of declarations, a derived symbol, a rule, a state, a
goal, ...), each value tagged with the line and column it was written at, so that pass 2
(:mod:`nidrules.checking`) can report every problem where it is. A syntax error does not
stop the search for others: the file is parsed again item by item (every item starts with a
keyword at the start of a line), and each broken item is reported at its own line of the file.
Comments are collected with their lines, for the formatter to keep.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import cache
from importlib import resources
from typing import Any

from lark import Lark, Transformer, UnexpectedCharacters, UnexpectedInput, v_args
from lark.exceptions import UnexpectedEOF, UnexpectedToken

from cliargs import Diagnostic, SourceText


@cache
def grammar() -> Lark:
    text = resources.files("nidrules").joinpath("nid.lark").read_text(encoding="utf-8")
    return Lark(text, parser="lalr", lexer="contextual", propagate_positions=True,
                maybe_placeholders=True, start=["start", "lone_atom"])


# ---- items, as the grammar sees them --------------------------------------------------------


@dataclass(frozen=True)
class Pos:
    line: int
    column: int


@dataclass
class Loc:
    """A value with the position it was written at."""

    value: Any
    pos: Pos


@dataclass
class RawSymbol:
    """A declaration as written: ``on/2``, ``size/1 reals`` or ``hold(object, object)``."""

    name: str
    arity: Loc | None  # Loc[str]; None when argument types are given
    types: tuple[str, ...] | None
    range: str | None = None
    levels: list[Loc] = field(default_factory=list)


@dataclass
class RawRule:
    pos: Pos
    action: Loc  # Loc[(name, [Loc[str]])]
    references: list[tuple[Loc, list[Loc]]]  # (variable, restriction items)
    context: list[Loc]
    outcomes: list[tuple[Loc, Any]]  # (probability, "no change" | "noise" | list[Loc[Literal]])
    default: bool = False
    end_line: int = 0


@dataclass
class RawItem:
    kind: str
    pos: Pos
    payload: Any = None
    end_line: int = 0


@dataclass(frozen=True)
class Comment:
    """A ``#`` comment; ``own_line`` when nothing but blanks precede it on its line."""

    line: int
    text: str
    own_line: bool


@dataclass
class Parsed:
    """Pass 1's result: the items in file order, the comments, and the syntax errors."""

    items: list
    comments: list[Comment]
    errors: list[Diagnostic]


# ---- syntax errors ---------------------------------------------------------------------------

_FRIENDLY = {"NAME": "a name", "NUMBER": "a number", "SIGNED_NUMBER": "a number",
             "$END": "end of file"}


@cache
def _terminal_texts() -> dict[str, str]:
    """How to name each terminal in a message: its literal text, or a word for patterns."""
    texts = {}
    for t in grammar().terminals:
        if t.name in _FRIENDLY:
            texts[t.name] = _FRIENDLY[t.name]
        elif t.pattern.type == "str":
            texts[t.name] = f"'{t.pattern.value}'"
    return texts


_ITEM_KEYWORDS = {f"'{k}'" for k in ("action", "actions", "default", "derived", "functions",
                                       "goal", "objects", "predicates", "rule", "state",
                                       "trajectory")}
_ALTERNATIVE_SPELLINGS = {"'→'", "'←'", "'¬'", "'∀'", "'∃'", "'~'"}


def _describe_expected(expected: set[str]) -> str:
    texts = _terminal_texts()
    names = {texts.get(t, _FRIENDLY.get(t, t.lower())) for t in expected if t != "COMMENT"}
    names -= _ALTERNATIVE_SPELLINGS
    if len(names & _ITEM_KEYWORDS) > 3:
        names = (names - _ITEM_KEYWORDS - {"end of file"}) | {"a new item (rule, state, ...)"}
    return ", ".join(sorted(names)) if names else "something else"


def _end_of_text(lines: list[str]) -> tuple[int, int]:
    """(line, column) just after the last character that is neither blank nor comment: where
    an item that the text cuts short ends (not at a comment or blank line after it)."""
    for i in range(len(lines) - 1, -1, -1):
        code = lines[i].split("#", 1)[0].rstrip()
        if code:
            return i + 1, len(code) + 1
    return 1, 1


def _syntax_diagnostic(src: SourceText, err: UnexpectedInput, lines: list[str],
                       offset: int) -> Diagnostic:
    """The diagnostic of a syntax error in ``lines``, the file's lines from ``offset`` on."""
    line, column = err.line + offset, err.column
    if isinstance(err, UnexpectedToken) and err.token.type != "$END":
        expected = _describe_expected(err.expected)
        previous = (getattr(err, "token_history", None) or [None])[-1]
        if previous is not None and previous.end_line < err.token.line:
            # the item was cut short at the end of a line: say so there, not at the next line
            line, column = previous.end_line + offset, previous.end_column
            message = (f"expected {expected} after '{previous}'; found '{err.token}' on line "
                       f"{err.token.line + offset}")
        else:
            message = f"unexpected '{err.token}'; expected {expected}"
    elif isinstance(err, UnexpectedCharacters):
        char = src.lines[line - 1][column - 1] if 0 < line <= len(src.lines) else "?"
        message = f"unexpected character '{char}'"
        if err.allowed:
            message += f"; expected {_describe_expected(err.allowed)}"
    elif isinstance(err, UnexpectedToken | UnexpectedEOF):
        end_line, column = _end_of_text(lines)
        line = end_line + offset
        expected = err.expected if isinstance(err, UnexpectedToken) else set(err.expected)
        message = f"unexpected end of item; expected {_describe_expected(expected)}"
    else:  # pragma: no cover - lark has no other kinds
        message = str(err)
    return src.diagnostic(line, column, message)


# ---- lark tree to items ----------------------------------------------------------------------


def _pos(meta_or_token) -> Pos:
    return Pos(getattr(meta_or_token, "line", 1), getattr(meta_or_token, "column", 1))


class _ToItems(Transformer):
    """Lark tree to items with positions (no checking here); ``line_offset`` places a chunk
    of the file at its lines."""

    def __init__(self, line_offset: int = 0) -> None:
        super().__init__()
        self.offset = line_offset

    def _p(self, meta_or_token) -> Pos:
        p = _pos(meta_or_token)
        return Pos(p.line + self.offset, p.column)

    def _end(self, meta) -> int:
        return getattr(meta, "end_line", getattr(meta, "line", 1)) + self.offset

    def _item(self, kind: str, meta, payload=None) -> RawItem:
        return RawItem(kind, self._p(meta), payload, self._end(meta))

    def start(self, items):
        return list(items)

    def term(self, children):
        tok = children[0]
        return Loc(str(tok), self._p(tok))

    def atom(self, children):
        name, *args = children
        return Loc((str(name), [a for a in args if a is not None]), self._p(name))

    @v_args(meta=True)
    def positive(self, meta, children):
        return Loc(("lit", True, children[0]), self._p(meta))

    @v_args(meta=True)
    def negative(self, meta, children):
        return Loc(("lit", False, children[-1]), self._p(meta))

    @v_args(meta=True)
    def comparison(self, meta, children):
        atom, op, value = children
        return Loc(("cmp", atom, str(op), Loc(str(value), self._p(value))), self._p(meta))

    def body(self, children):
        return list(children)

    def variables(self, children):
        return [Loc(str(t), self._p(t)) for t in children]

    def symbol_arity(self, children):
        name, arity, value_range = children
        range_name, levels = value_range if value_range else (None, [])
        return Loc(RawSymbol(str(name), Loc(str(arity), self._p(arity)), None, range_name,
                             levels), self._p(name))

    def value_range(self, children):
        name, *levels = children
        return str(name), [Loc(str(t), self._p(t)) for t in levels if t is not None]

    def symbol_typed(self, children):
        name, types, value_range = children
        range_name, levels = value_range if value_range else (None, [])
        return Loc(RawSymbol(str(name), None, tuple(types or ()), range_name, levels),
                   self._p(name))

    def types(self, children):
        return [str(t) for t in children]

    @v_args(meta=True)
    def section(self, meta, children):
        kw, *symbols = children
        return self._item(str(kw), meta, [s for s in symbols if s is not None])

    @v_args(meta=True)
    def objects(self, meta, children):
        return self._item("objects", meta, [c for c in children if c is not None])

    def quantified(self, children):
        q, variables, body = children
        return (q, variables, body)

    def forall(self, children):
        return "forall"

    def exists(self, children):
        return "exists"

    def count(self, children):
        variables, body = children
        return ("count", variables, body)

    def closure(self, children):
        return ("closure", Loc(str(children[0]), self._p(children[0])))

    def aggregate(self, children):
        operator, base = children
        return ("aggregate", str(operator), Loc(str(base), self._p(base)))

    def difference(self, children):
        minuend, subtrahend, restriction = children
        return ("difference", minuend, subtrahend, restriction or [])

    def reward(self, children):
        value, body = children
        return ("reward", Loc(str(value), self._p(value)), body)

    def implicit(self, children):
        return ("implicit", [], children[0])

    @v_args(meta=True)
    def derived(self, meta, children):
        head, definition = children
        return self._item("derived", meta, (head, definition))

    def reference(self, children):
        name, body = children
        return (Loc(str(name), self._p(name)), body)

    def references(self, children):
        return list(children)

    def no_change(self, children):
        return "no change"

    def noise(self, children):
        return "noise"

    def changes(self, children):
        return list(children)

    def outcome(self, children):
        prob, body = children
        return (Loc(str(prob), self._p(prob)), body)

    @v_args(meta=True)
    def rule(self, meta, children):
        action, refs, context, *outcomes = children
        return RawRule(self._p(meta), action, refs or [], context or [], outcomes,
                       end_line=self._end(meta))

    @v_args(meta=True)
    def default(self, meta, children):
        outcomes = [c for c in children if isinstance(c, tuple)]
        return RawRule(self._p(meta), Loc(("default", []), self._p(meta)), [], [], outcomes,
                       default=True, end_line=self._end(meta))

    @v_args(meta=True)
    def fact_atom(self, meta, children):
        return Loc(("atom", children[0]), self._p(meta))

    @v_args(meta=True)
    def fact_value(self, meta, children):
        atom, _eq, value = children
        return Loc(("value", atom, Loc(str(value), self._p(value))), self._p(meta))

    def facts(self, children):
        return list(children)

    @v_args(meta=True)
    def state(self, meta, children):
        return self._item("state", meta, children[0] or [])

    @v_args(meta=True)
    def action(self, meta, children):
        return self._item("action", meta, children[0])

    @v_args(meta=True)
    def trajectory(self, meta, children):
        return self._item("trajectory", meta)

    @v_args(meta=True)
    def goal_literals(self, meta, children):
        kind, body = children
        return self._item("goal", meta, (str(kind) if kind else "all", body or []))

    @v_args(meta=True)
    def goal_maximize(self, meta, children):
        return self._item("goal", meta, ("maximize", children[1]))

    @v_args(meta=True)
    def situation(self, meta, children):
        return Loc(children[0] or [], self._p(meta))

    @v_args(meta=True)
    def goal_avoid(self, meta, children):
        return self._item("goal", meta, ("avoid", children[1:]))


_ITEM_START = re.compile(
    r"^[ \t]*(?:(?:predicates|functions|actions|objects|state|action|goal"
    r"|goal[ \t]+(?:sum|any|maximize|avoid))[ \t]*:"
    r"|(?:derived|rule)[ \t]+[A-Za-z_]|default\b|trajectory\b)"
)
_COMMENT = re.compile(r"#[^\n]*")


def comments(src: SourceText) -> list[Comment]:
    """Every comment of a file (the language has no strings: ``#`` always starts one)."""
    out = []
    for i, line in enumerate(src.lines, start=1):
        m = _COMMENT.search(line)
        if m:
            out.append(Comment(i, m.group(0), not line[:m.start()].strip()))
    return out


def parse_items(src: SourceText) -> Parsed:
    """Pass 1 over a whole file."""
    parser = grammar()
    try:
        return Parsed(_ToItems().transform(parser.parse(src.text, start="start")),
                      comments(src), [])
    except UnexpectedInput:
        pass
    starts = [i for i, line in enumerate(src.lines) if _ITEM_START.match(line)]
    if not starts or starts[0] != 0:
        starts = [0] + starts
    items: list = []
    errors: list[Diagnostic] = []
    for k, begin in enumerate(starts):
        end = starts[k + 1] if k + 1 < len(starts) else len(src.lines)
        lines = src.lines[begin:end]
        try:
            items.extend(_ToItems(begin).transform(parser.parse("\n".join(lines),
                                                                start="start")))
        except UnexpectedInput as err:
            errors.append(_syntax_diagnostic(src, err, lines, begin))
    return Parsed(items, comments(src), errors)


def parse_lone_atom(src: SourceText) -> Loc:
    """A single atom, as a command line gives an action: ``grab(a)``."""
    tree = grammar().parse(src.text, start="lone_atom")
    return _ToItems().transform(tree).children[0]


def lone_atom_error(src: SourceText, err: UnexpectedInput) -> Diagnostic:
    return _syntax_diagnostic(src, err, src.lines, 0)
