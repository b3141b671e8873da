"""What libPRADA 1.2's files share: lines and comments, literals, variables and object ids.

* A ``#`` starts a comment; libPRADA skips comment lines wherever it skips blanks. Lines may
  end in ``\\r\\n``.
* Literals read ``on(X Y)``, ``on(66,72)`` or ``on(66, 72)``; ``-`` negates; functions compare
  with ``=``, ``<``, ``<=``, ``>`` or ``>=`` (``size(65)=1``). libPRADA has no ``!=``.
* In rules and symbol definitions, ``X Y Z V W U`` and the digits 0-9 are variables (libPRADA
  numbers them 0, 1, 2, ...); numbers from 10 to 99 are objects.
* Objects are integers below 100, and libPRADA takes numbers below 10 for variables
  ("Literal is not ground"). Names are numbered on writing from 60 (libPRADA's demos) or,
  for more than 40 objects, from 10, and the numbering is kept in a ``# objects: 60=a 61=b``
  comment, so that reading the file back restores the names.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from cliargs import ConfigError, Diagnostic, FileError, SourceText

from ..logic import Atom, Comparison, ContextItem, Literal, format_number, object_sort_key

VARIABLES = ("X", "Y", "Z", "V", "W", "U", "6", "7", "8", "9")  # libPRADA's variables 0..9
OUR_VARIABLES = ("X", "Y", "Z", "V", "W", "U", "X6", "X7", "X8", "X9")  # ours for them
FIRST_ID, FALLBACK_ID, LAST_ID = 60, 10, 99

_LITERAL = re.compile(
    r"(?P<neg>-)?(?P<name>[A-Za-z_][\w-]*)\((?P<args>[^()]*)\)"
    r"(?:\s*(?P<op>!=|<=|>=|=|<|>)\s*(?P<value>[-+]?(?:\d+(?:\.\d*)?|\.\d+)"
    r"(?:[eE][-+]?\d+)?))?"
)
_OBJECTS_COMMENT = re.compile(r"^\s*#\s*objects:\s*(.*)$")


@dataclass
class Token:
    item: ContextItem
    column: int


class Reader:
    """Line handling with positions, comments and literal parsing with diagnostics."""

    def __init__(self, text: str, path: str) -> None:
        self.src = SourceText(text, path)
        self.errors: list[Diagnostic] = []
        self.names: dict[str, str] = {}
        for line in self.src.lines:
            m = _OBJECTS_COMMENT.match(line)
            if m:
                for pair in m.group(1).split():
                    number, _, name = pair.partition("=")
                    if number and name:
                        self.names[number] = name

    def error(self, line: int, column: int, message: str) -> None:
        self.errors.append(self.src.diagnostic(line, column, message))

    def lines(self) -> Iterable[tuple[int, str]]:
        """(line number, text without its comment) of the lines that hold something."""
        for i, raw in enumerate(self.src.lines, start=1):
            text = raw.split("#", 1)[0].rstrip("\r")
            if text.strip():
                yield i, text

    def literals(self, line: int, text: str, ground: bool, column: int = 0) -> list[Token]:
        """The literals of ``text`` (which starts at ``column`` of its line)."""
        out = []
        pos = 0
        while pos < len(text):
            if text[pos] in " \t,\r":
                pos += 1
                continue
            m = _LITERAL.match(text, pos)
            col = column + pos + 1
            if m is None:
                end = pos
                while end < len(text) and not text[end].isspace():
                    end += 1
                self.error(line, col, f"cannot read '{text[pos:end]}' as a literal; "
                                      "expected name(args), -name(args) or f(args)=value")
                pos = end
                continue
            args = tuple(self.term(a, ground, line, col)
                         for a in re.split(r"[\s,/]+", m.group("args").strip()) if a)
            atom = Atom(m.group("name"), args)
            if m.group("op"):
                if m.group("neg"):
                    self.error(line, col, "a function value cannot be negated")
                if m.group("op") == "!=":
                    self.error(line, col, "libPRADA has no '!='; compare with =, <, <=, > or >=")
                out.append(Token(Comparison(atom, m.group("op"), float(m.group("value"))), col))
            else:
                out.append(Token(Literal(atom, not m.group("neg")), col))
            pos = m.end()
        return out

    def term(self, text: str, ground: bool, line: int, column: int) -> str:
        """An argument: an object (restored to its name), or in rules a variable."""
        if ground:
            if text[:1].isupper():
                self.error(line, column, f"{text} is a variable; this file names objects")
            return self.names.get(text, text)
        if text.isdigit() and int(text) < 10:
            return OUR_VARIABLES[int(text)]
        if text[:1].isupper():
            if text not in VARIABLES:
                self.error(line, column, f"unknown variable {text}: libPRADA's variables are "
                                         f"{' '.join(VARIABLES[:6])} and the digits 0-9")
            return text
        return self.names.get(text, text)

    def raise_errors(self) -> None:
        if self.errors:
            raise FileError(self.errors)


# ---- writing ---------------------------------------------------------------------------------


def numbering(objects: Iterable[str]) -> dict[str, str]:
    """Objects to libPRADA's ids: numbers from 10 to 99 stay, other names get free ids from
    60 on (from 10 on when more than 40 objects need one)."""
    objects = sorted(set(objects), key=object_sort_key)
    kept = {o for o in objects if o.isdigit() and FALLBACK_ID <= int(o) <= LAST_ID}
    named = [o for o in objects if o not in kept]
    taken = {int(o) for o in kept}
    free = [n for n in range(FIRST_ID, LAST_ID + 1) if n not in taken]
    if len(named) > len(free):
        free = [n for n in range(FALLBACK_ID, LAST_ID + 1) if n not in taken]
    if len(named) > len(free):
        raise ConfigError(f"libPRADA names objects by numbers from 10 to 99; {len(objects)} "
                         f"objects are too many")
    mapping = {o: o for o in kept}
    mapping.update({o: str(n) for o, n in zip(named, free, strict=False)})
    return mapping


def objects_comment(mapping: Mapping[str, str]) -> list[str]:
    renamed = [f"{num}={name}" for name, num in sorted(mapping.items(),
                                                      key=lambda kv: int(kv[1]))
               if num != name]
    return [f"# objects: {' '.join(renamed)}"] if renamed else []


def order_items(items: Iterable[ContextItem]) -> list[ContextItem]:
    """libPRADA's order of a conjunction: positive literals, comparisons, negative literals
    ("negative literals should come last"); the order within each group is kept."""
    items = list(items)

    def group(i: ContextItem) -> int:
        if isinstance(i, Comparison):
            return 1
        return 0 if i.positive else 2
    return sorted(items, key=group)


def write_atom(atom: Atom, mapping: Mapping[str, str], sep: str = " ") -> str:
    return f"{atom.predicate}({sep.join(mapping.get(a, a) for a in atom.args)})"


def write_items(items: Iterable[ContextItem], mapping: Mapping[str, str],
                sep: str = " ") -> str:
    out = []
    for i in items:
        if isinstance(i, Literal):
            out.append(("" if i.positive else "-") + write_atom(i.atom, mapping, sep))
        else:
            if i.operator == "!=":
                raise ConfigError(f"{i}: libPRADA has no '!='; compare with =, <, <=, > or >=")
            out.append(f"{write_atom(i.function, mapping, sep)}{i.operator}"
                       f"{format_number(i.value)}")
    return " ".join(out)


def variable_names(order: Iterable[str], head: int = 0) -> dict[str, str]:
    """Our variables to libPRADA's X, Y, Z, V, W, U, 6, 7, 8, 9 in order of first binding.
    They stay as they are when they already are libPRADA's letters and the first ``head``
    of them (a derived symbol's arguments) are its first ones, X, Y, ..., as libPRADA wants."""
    order = list(dict.fromkeys(order))
    if all(v in VARIABLES[:6] for v in order) and order[:head] == list(VARIABLES[:head]):
        return {v: v for v in order}
    if len(order) > len(VARIABLES):
        raise ConfigError(f"libPRADA names at most {len(VARIABLES)} variables; got {len(order)}")
    return dict(zip(order, VARIABLES, strict=False))


def check_symbol_name(name: str) -> None:
    if not name[:1].islower():
        raise ConfigError(f"{name}: libPRADA's symbols start with a small letter")
