"""libPRADA 1.2's symbol files (``symbols.dat``): one symbol a line,
``name arity type range [<-- definition]``.

Types and their definitions, as libPRADA's reader takes them:

=====================  =============================================  =====================
type                   definition                                     ours
=====================  =============================================  =====================
``action``             (none)                                         ``actions: name/k``
``primitive``          (none); range ``binary`` or a function range   predicate or function
``conjunction``        ``<-- [All|Ex] [vars]  literals``              ``forall``/``exists``
``transclosure``       ``<-- + base``                                 ``+ base``
``count``              ``<-- Num [vars]  literal``                    ``count vars: ...``
``sum``                ``<-- Sum base``                               ``sum base``
``function_difference``  ``<-- f(X) f(Y) [restriction]`` = f(Y)-f(X)  ``f(Y) - f(X): ...``
=====================  =============================================  =====================

Ranges: ``binary``, ``integers``, ``reals`` and ``integer_set`` (optionally ``[0 1 2]``).
libPRADA 1.2 declares ``avg``, ``max`` and ``function_reward`` but cannot read them (its
reader stops with "unknown symbol type"); they are read and written here as ``<-- Avg base``,
``<-- Max base`` and ``<-- Reward value literals``, a form only this toolkit reads.
``function_change`` has neither a file form nor a meaning in libPRADA 1.2 and is refused, as
is the argument-type section (``[``) that libPRADA's reader does not implement either.
A symbol given twice identically is one symbol (as in libPRADA).
"""

from __future__ import annotations

import re

from cliargs import Diagnostic, FileError

from ..logic import Atom, Literal, format_number
from ..signature import (
    AGGREGATES,
    Aggregate,
    Conjunction,
    Count,
    Declaration,
    Derivation,
    Difference,
    InvalidSignature,
    RewardFunction,
    Signature,
    TransitiveClosure,
)
from .common import (
    OUR_VARIABLES,
    Reader,
    check_symbol_name,
    order_items,
    variable_names,
    write_items,
)

SYMBOL_TYPES = ("action", "primitive", "conjunction", "transclosure", "count", "avg", "max",
                "sum", "function_change", "function_reward", "function_difference")
RANGE_TYPES = ("binary", "integers", "reals", "integer_set")
_LEVELS = re.compile(r"^\s*\[([\d\s,]*)\]")
_KEYWORDS = {"sum": "Sum", "avg": "Avg", "max": "Max"}


class _SymbolReader(Reader):
    def definition(self, n: int, name: str, arity: int, kind: str, column: int, offset: int,
                   body: str) -> Derivation | None:
        """The derived symbol of one line: ``body`` is what follows ``<--``, which starts at
        ``offset`` (0-based) of the line; ``column`` is where it shows (for messages)."""
        head = Atom(name, OUR_VARIABLES[:arity])
        words = body.split()
        if kind == "transclosure":
            if len(words) != 2 or words[0] != "+":
                self.error(n, column, "expected '<-- + base' for a transitive closure")
                return None
            return TransitiveClosure(head, words[1])
        if kind in AGGREGATES:
            keyword = _KEYWORDS[kind]
            while words and words[0][:1].isupper() and words[0] != keyword:
                words.pop(0)  # leading variables are only for reading (libPRADA)
            if len(words) != 2 or words[0] != keyword:
                self.error(n, column, f"expected '<-- {keyword} base' for a {kind}")
                return None
            return Aggregate(head, kind, words[1])
        if kind == "function_reward":
            if len(words) < 3 or words[0] != "Reward":
                self.error(n, column, "expected '<-- Reward value literals'")
                return None
            try:
                value = float(words[1])
            except ValueError:
                self.error(n, column, f"expected the reward's value, found '{words[1]}'")
                return None
            start = body.index(words[1]) + len(words[1])
            tokens = self.literals(n, body[start:], False, offset + start)
            return RewardFunction(head, value, tuple(t.item for t in tokens))
        # conjunction, count, function_difference: leading words, then literals
        if kind == "count" and (not words or words[0] != "Num"):
            self.error(n, column, "expected '<-- Num vars literal' for a count")
            return None
        quantifier = "exists"
        skipped = 0
        while words and words[0][:1].isupper() and "(" not in words[0]:
            word = words.pop(0)  # All, Ex, Num; variables are only for reading (libPRADA)
            quantifier = {"A": "forall", "E": "exists"}.get(word[0], quantifier)
            skipped = body.index(word, skipped) + len(word)
        tokens = self.literals(n, body[skipped:], False, offset + skipped)
        items = tuple(t.item for t in tokens)
        free = tuple(sorted({v for i in items for v in i.variables() if v not in head.args},
                            key=_variable_number))
        if kind == "count":
            if len(items) != 1 or not isinstance(items[0], Literal):
                self.error(n, column, "libPRADA counts one literal: '<-- Num vars literal'")
                return None
            return Count(head, free, items)
        if kind == "function_difference":
            if len(items) < 2 or not all(isinstance(i, Literal) and i.positive
                                         for i in items[:2]):
                self.error(n, column, "expected '<-- f(X) f(Y) [restriction literals]'")
                return None
            try:
                return Difference(head, items[1].atom, items[0].atom, items[2:])
            except InvalidSignature as e:
                self.error(n, column, str(e).split(": ", 1)[1])
                return None
        return Conjunction(head, quantifier, free, items)


def _variable_number(v: str) -> tuple:
    return (OUR_VARIABLES.index(v), "") if v in OUR_VARIABLES else (len(OUR_VARIABLES), v)


def read_symbols(text: str, path: str = "symbols.dat") -> Signature:
    """A libPRADA symbol file as a signature (see the module's table)."""
    reader = _SymbolReader(text, path)
    decls: dict[str, Declaration] = {}
    derived: dict[str, Derivation] = {}
    origins: dict[str, tuple[str, int, int]] = {}
    lines: dict[str, int] = {}
    for n, line in reader.lines():
        stripped = line.strip()
        if stripped.startswith("["):
            reader.error(n, line.index("[") + 1, "argument type sections are not supported "
                                                 "(libPRADA 1.2 does not read them either)")
            break
        head, arrow, body = line.partition("<--")
        fields = head.split()
        if len(fields) < 4 or not fields[1].isdigit():
            reader.error(n, 1, "expected 'name arity type range [<-- definition]'")
            continue
        name, arity, kind, value_range = fields[0], int(fields[1]), fields[2], fields[3]
        type_column = line.index(kind, len(fields[0]) + len(fields[1]) + 1) + 1
        if not name[:1].islower():
            reader.error(n, 1, f"symbols start with a small letter (libPRADA), not '{name}'")
            continue
        if kind not in SYMBOL_TYPES:
            reader.error(n, type_column, f"unknown symbol type '{kind}' (libPRADA 1.2's: "
                                         f"{', '.join(SYMBOL_TYPES)})")
            continue
        range_column = line.index(value_range, type_column + len(kind)) + 1
        if value_range not in RANGE_TYPES:
            reader.error(n, range_column, f"unknown range '{value_range}' (libPRADA 1.2's: "
                                          f"{', '.join(RANGE_TYPES)})")
            continue
        levels: tuple[int, ...] = ()
        rest = head[range_column - 1 + len(value_range):]
        m = _LEVELS.match(rest)
        if m and value_range == "integer_set":
            levels = tuple(int(v) for v in re.split(r"[\s,]+", m.group(1).strip()) if v)
        elif rest.strip():
            reader.error(n, range_column + len(value_range) + 1,
                         f"unexpected '{rest.strip()}' after the range")
            continue
        offset = len(head) + len(arrow)  # where the definition starts (0-based)
        column = offset + 1 + len(body) - len(body.lstrip())
        if kind == "function_change":
            reader.error(n, type_column, "function_change has no definition in libPRADA 1.2 "
                                         "(its reader and its derivation of symbols stop on "
                                         "it): there is nothing to read it as")
            continue
        if kind in ("action", "primitive"):
            if arrow:
                reader.error(n, column - len(arrow), f"a {kind} symbol has no definition")
                continue
            if kind == "action" or value_range == "binary":
                symbol: Declaration | Derivation = Declaration(
                    name, arity, "action" if kind == "action" else "predicate")
            else:
                symbol = Declaration(name, arity, "function", None, value_range, levels)
        else:
            if not arrow:
                reader.error(n, len(line.rstrip()) + 1, f"a {kind} symbol needs its "
                                                        "definition after '<--'")
                continue
            found = reader.definition(n, name, arity, kind, column, offset, body)
            if found is None:
                continue
            symbol = found
        known = decls.get(name) or derived.get(name)
        if known is not None:
            if known != symbol:
                reader.error(n, 1, f"{name} is defined differently at line {lines[name]}")
            continue  # the same symbol again is that symbol (libPRADA's Symbol::get)
        (decls if isinstance(symbol, Declaration) else derived)[name] = symbol
        origins[name], lines[name] = (path, n, 1), n
    reader.raise_errors()
    try:
        return Signature(decls, tuple(derived.values()), origins)
    except InvalidSignature as e:
        raise FileError([Diagnostic(path, 0, 0, str(e))]) from None


# ---- writing ---------------------------------------------------------------------------------

def write_symbols(signature: Signature) -> str:
    """A libPRADA symbol file; derived symbols follow the symbols they are defined by."""
    lines = []
    for d in signature.declarations.values():
        check_symbol_name(d.name)
        if d.kind == "function":
            levels = f" [{' '.join(str(v) for v in d.levels)}]" if d.levels else ""
            lines.append(f"{d.name} {d.arity} primitive {d.range}{levels}")
        else:
            lines.append(f"{d.name} {d.arity} {'action' if d.kind == 'action' else 'primitive'}"
                         " binary")
    for d in signature._order:
        check_symbol_name(d.name)
        lines.extend(_write_derivation(d))
    return "\n".join(lines) + "\n"


def _write_derivation(d: Derivation) -> list[str]:
    arity = len(d.head.args)
    if isinstance(d, TransitiveClosure):
        return [f"{d.name} {arity} transclosure binary <-- + {d.base}"]
    if isinstance(d, Aggregate):
        range_ = "reals" if d.operator == "avg" else "integers"
        return [f"{d.name} 0 {d.operator} {range_} <-- {_KEYWORDS[d.operator]} {d.base}"]
    if isinstance(d, RewardFunction):
        names = variable_names(v for i in d.body for v in i.variables())
        return [f"{d.name} 0 function_reward reals <-- Reward {format_number(d.value)}  "
                f"{write_items(order_items(d.body), names)}"]
    if isinstance(d, Difference):
        names = variable_names(list(d.head.args) + [v for a in (d.subtrahend, d.minuend)
                                                    for v in a.args] + list(d.variables),
                               head=arity)
        items = [Literal(d.subtrahend), Literal(d.minuend), *order_items(d.restriction)]
        return [f"{d.name} {arity} function_difference integers <-- {write_items(items, names)}"]
    names = variable_names(list(d.head.args) + list(d.variables), head=arity)
    free = " ".join(names[v] for v in d.variables)
    if isinstance(d, Count):
        body = d.body
        out = []
        if len(body) != 1 or not isinstance(body[0], Literal) or not body[0].positive:
            # libPRADA counts one positive literal: name the conjunction and count that.
            aux = Atom(f"{d.name}_body", d.head.args + d.variables)
            out.append(f"{aux.predicate} {len(aux.args)} conjunction binary <-- "
                       f"{write_items(order_items(body), names)}")
            body = (Literal(aux),)
        out.append(f"{d.name} {arity} count integers <-- Num {free}  "
                   f"{write_items(body, names)}")
        return out
    assert isinstance(d, Conjunction)
    prefix = f"{'All' if d.quantifier == 'forall' else 'Ex'} {free}  " if d.variables else ""
    return [f"{d.name} {arity} conjunction binary <-- {prefix}"
            f"{write_items(order_items(d.body), names)}"]

