"""Signature resolution: the symbols a file speaks in.

A file declares its symbols in sections (``predicates:``, ``functions:``, ``actions:``) and
defines derived ones (``derived ...``); declarations given from elsewhere (e.g. a domain
file) count as the file's own. A declaration or definition that repeats one from elsewhere
identically is that one declaration; a conflicting one is an error at both places. A file
without a header declares its symbols by their first use (predicates and functions, and
actions, each unless declared), and every symbol a definition uses must be declared with the
right kind and arity.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from cliargs import Diagnostic

from ..logic import Atom, is_variable
from ..printer import format_derivation
from ..signature import (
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
from ..syntax import Loc, Pos, RawItem, RawRule, RawSymbol
from .report import Report
from .terms import atom, check_item_symbols, check_symbol, context_item, number

SECTION_KINDS = {"predicates": "predicate", "functions": "function", "actions": "action"}


@dataclass(frozen=True)
class ResolvedSignature:
    """What a file speaks in (with the declarations from elsewhere), what it declares itself
    (which formatting it prints), and whether its actions are declared (then an action not
    among them is an error rather than declared by its use)."""

    signature: Signature
    own: Signature
    actions_declared: bool


def resolve_signature(items: list, report: Report,
                      external: Signature | None = None) -> ResolvedSignature:
    """The signature of a file's items, every problem of its declarations and definitions
    reported."""
    resolver = _Resolver(report, external)
    resolver.declare(items)
    resolver.define(items)
    if not resolver.symbols_declared or not resolver.actions_declared:
        resolver.infer(items)
    try:
        signature = Signature(resolver.decls, tuple(resolver.derived), resolver.origins)
        own = Signature(resolver.own, tuple(resolver.own_derived))
    except InvalidSignature as e:
        report.error(Pos(1, 1), str(e))
        signature = own = Signature(resolver.decls, ())
    check_derivations(report, signature, items)
    return ResolvedSignature(signature, own, resolver.actions_declared)


class _Resolver:
    """The declarations and definitions found so far, beside those given from elsewhere."""

    def __init__(self, report: Report, external: Signature | None) -> None:
        self.report = report
        self.external = external or Signature()
        self.symbols_declared = external is not None
        self.actions_declared = bool(external and external.primitive("action"))
        self.decls: dict[str, Declaration] = dict(self.external.declarations)
        self.origins = dict(self.external.origins)
        self.own: dict[str, Declaration] = {}
        self.derived: list[Derivation] = list(self.external.derived)
        self.own_derived: list[Derivation] = []
        self.external_derived = {d.name: d for d in self.external.derived}

    def declare(self, items: list) -> None:
        """The sections' declarations."""
        first: dict[str, Pos] = {}
        for item in items:
            if not (isinstance(item, RawItem) and item.kind in SECTION_KINDS):
                continue
            kind = SECTION_KINDS[item.kind]
            if kind == "action":
                self.actions_declared = True
            else:
                self.symbols_declared = True
            for sym in item.payload:
                decl = declaration(self.report, sym, kind)
                if decl is None:
                    continue
                name = decl.name
                if name in self.own:
                    self.report.error(sym.pos, f"{name} is declared twice (first at line "
                                               f"{first[name].line})")
                elif name in self.external_derived:
                    self.conflict(name, sym.pos, _describe(decl),
                                  _describe(self.external_derived[name]))
                elif name in self.decls and self.decls[name] != decl:
                    self.conflict(name, sym.pos, _describe(decl), _describe(self.decls[name]))
                else:
                    self.own[name], first[name] = decl, sym.pos
                    if name not in self.decls:
                        self.decls[name] = decl
                        self.origins[name] = (self.report.src.path, sym.pos.line,
                                              sym.pos.column)

    def define(self, items: list) -> None:
        """The derived symbols' definitions."""
        for item in items:
            if not (isinstance(item, RawItem) and item.kind == "derived"):
                continue
            d = derivation(self.report, item)
            if d is None:
                continue
            if d.name in self.own or any(x.name == d.name for x in self.own_derived):
                self.report.error(item.pos, f"{d.name} is defined twice in this file")
            elif d.name in self.external_derived:
                if self.external_derived[d.name] != d:
                    self.conflict(d.name, item.pos, _describe(d),
                                  _describe(self.external_derived[d.name]))
                else:
                    self.own_derived.append(d)
            elif d.name in self.decls:
                self.conflict(d.name, item.pos, _describe(d), _describe(self.decls[d.name]))
            else:
                self.derived.append(d)
                self.own_derived.append(d)
                self.origins[d.name] = (self.report.src.path, item.pos.line, item.pos.column)

    def conflict(self, name: str, pos: Pos, here: str, there: str) -> None:
        """An error at both places of two different definitions of ``name``."""
        known = self.external.origins.get(name)
        path, line, column = known or ("elsewhere", 0, 0)
        origin = f"{path}:{line}:{column}" if line else path
        self.report.error(pos, f"conflicting definitions of {name}: {here} here, {there} at "
                               f"{origin}")
        if known is not None:
            src = self.report.src
            self.report.errors.append(Diagnostic(
                path, line, column, f"conflicting definitions of {name}: {there} here, {here} "
                f"at {src.path}:{pos.line}:{pos.column}", _source_line(path, line)))

    def infer(self, items: list) -> None:
        """Declare, from their first use, the symbols of a file without a header."""
        defined = {d.name for d in self.derived}

        def use(name: str, arity: int, kind: str) -> None:
            declared = self.actions_declared if kind == "action" else self.symbols_declared
            if name not in defined and not declared and name not in self.decls:
                self.decls[name] = Declaration(name, arity, kind)

        for item in items:
            for name, arity, kind in _uses(item):
                use(name, arity, kind)


def _uses(item) -> list[tuple[str, int, str]]:
    """(name, arity, kind) of every symbol an item uses, in the order written."""
    found: list[tuple[str, int, str]] = []

    def atom_use(loc: Loc, kind: str) -> None:
        found.append((loc.value[0], len(loc.value[1]), kind))

    def visit(loc: Loc) -> None:
        v = loc.value
        if v[0] == "lit":
            atom_use(v[2], "predicate")
        else:
            atom_use(v[1], "function")

    def visit_facts(facts: list[Loc]) -> None:
        for fact in facts:
            atom_use(fact.value[1], "predicate" if fact.value[0] == "atom" else "function")

    if isinstance(item, RawRule):
        if not item.default:
            atom_use(item.action, "action")
        for x in [x for _, r in item.references for x in r] + item.context:
            visit(x)
        for _, body in item.outcomes:
            for x in body if isinstance(body, list) else ():
                visit(x)
    elif isinstance(item, RawItem) and item.kind == "derived":
        kind = item.payload[1][0]
        if kind == "closure":
            found.append((item.payload[1][1].value, 2, "predicate"))
        elif kind == "difference":
            for a in item.payload[1][1:3]:
                atom_use(a, "function")
            for x in item.payload[1][3]:
                visit(x)
        elif kind != "aggregate":
            for x in item.payload[1][-1]:
                visit(x)
    elif isinstance(item, RawItem) and item.kind == "state":
        visit_facts(item.payload)
    elif isinstance(item, RawItem) and item.kind == "action":
        atom_use(item.payload, "action")
    elif isinstance(item, RawItem) and item.kind == "goal":
        kind, body = item.payload
        if kind == "maximize":
            atom_use(body, "function")
        elif kind == "avoid":
            for situation in body:
                visit_facts(situation.value)
        else:
            for x in body:
                visit(x)
    return found


def declaration(report: Report, loc: Loc, kind: str) -> Declaration | None:
    """A section's declaration (``None`` if it is wrong)."""
    sym: RawSymbol = loc.value
    if sym.arity is not None and not sym.arity.value.isdigit():
        report.error(sym.arity.pos, f"arity must be a whole number, got {sym.arity.value}")
        return None
    if sym.range is not None and kind != "function":
        report.error(loc.pos, f"{sym.name}: only functions have a range of values "
                              f"({sym.range})")
        return None
    levels = []
    for level in sym.levels:
        if not level.value.isdigit():
            report.error(level.pos, f"the levels of an integer_set are whole numbers, got "
                                    f"{level.value}")
            return None
        levels.append(int(level.value))
    if levels and sym.range != "integer_set":
        report.error(loc.pos, f"{sym.name}: levels belong to an integer_set range")
        return None
    arity = len(sym.types) if sym.arity is None else int(sym.arity.value)
    return Declaration(sym.name, arity, kind, sym.types, sym.range, tuple(levels))


def derivation(report: Report, item: RawItem) -> Derivation | None:
    """A derived symbol's definition (``None`` if it is wrong)."""
    head_loc, definition = item.payload
    head = atom(report, head_loc)
    if head is None:
        return None
    n = report.count
    for a in head_loc.value[1]:
        if not is_variable(a.value):
            report.error(a.pos, f"arguments of a derived symbol's head are variables, "
                                f"got {a.value}")
    if len(set(head.args)) != len(head.args):
        report.error(head_loc.pos, "the head's variables must be distinct")
    kind = definition[0]
    if kind == "closure":
        if len(head.args) != 2:
            report.error(head_loc.pos, "a transitive closure is a binary predicate")
        return TransitiveClosure(head, definition[1].value) if report.count == n else None
    if kind in ("aggregate", "reward") and head.args:
        what = definition[1] if kind == "aggregate" else "reward function"
        report.error(head_loc.pos, f"a {what} has no arguments (as in libPRADA): "
                                   f"{head.predicate}()")
    if kind == "aggregate":
        return Aggregate(head, definition[1], definition[2].value) if report.count == n else None
    if kind == "reward":
        value = number(report, definition[1])
        body = [context_item(report, b) for b in definition[2]]
        if value is None or any(b is None for b in body) or report.count != n:
            return None
        return RewardFunction(head, value, tuple(body))
    if kind == "difference":
        return _difference(report, head, definition, n)
    return _quantified(report, item, head, head_loc, definition, n)


def _quantified(report: Report, item: RawItem, head: Atom, head_loc: Loc, definition: tuple,
                n: int) -> Conjunction | Count | None:
    """A conjunction (``forall``, ``exists``, implicitly existential) or a count."""
    kind, var_locs, body_locs = definition
    variables = tuple(v.value for v in var_locs)
    for v in var_locs:
        if not is_variable(v.value):
            report.error(v.pos, f"quantified {v.value} must be a variable (upper-case initial)")
        elif v.value in head.args:
            report.error(v.pos, f"{v.value} is both in the head and quantified")
    body = [context_item(report, b) for b in body_locs]
    if any(b is None for b in body):
        return None
    body_vars = {w for b in body for w in b.variables()}
    for a, a_loc in zip(head.args, head_loc.value[1], strict=True):
        if a not in body_vars:
            report.error(a_loc.pos, f"head variable {a} does not occur in the body")
    if kind == "implicit":
        kind, variables = "exists", tuple(sorted(body_vars - set(head.args)))
    else:
        loose = sorted(body_vars - set(head.args) - set(variables))
        if loose:
            report.error(item.pos, f"variables {', '.join(loose)} are bound neither by the "
                                   "head nor by the quantifier")
    if report.count != n:
        return None
    if kind == "count":
        return Count(head, variables, tuple(body))
    return Conjunction(head, kind, variables, tuple(body))


def _difference(report: Report, head: Atom, definition: tuple, n: int) -> Difference | None:
    _, minuend_loc, subtrahend_loc, restriction_locs = definition
    minuend, subtrahend = atom(report, minuend_loc), atom(report, subtrahend_loc)
    restriction = [context_item(report, b) for b in restriction_locs]
    if minuend is None or subtrahend is None or any(r is None for r in restriction):
        return None
    if report.count != n:
        return None
    try:
        return Difference(head, minuend, subtrahend, tuple(restriction))
    except InvalidSignature as e:
        report.error(minuend_loc.pos, str(e).split(": ", 1)[1])
        return None


def check_derivations(report: Report, signature: Signature, items: list) -> None:
    """Every symbol a definition uses is declared, with the right kind and arity."""
    for item in items:
        if not (isinstance(item, RawItem) and item.kind == "derived"):
            continue
        definition = item.payload[1]
        kind = definition[0]
        if kind == "closure":
            base = definition[1]
            decl = signature.symbol(base.value)
            if decl is None:
                report.error(base.pos, f"undeclared predicate {base.value}")
            elif decl.kind != "predicate" or decl.arity != 2:
                report.error(base.pos, f"{base.value} must be a binary predicate to take its "
                                       "transitive closure")
            continue
        if kind == "aggregate":
            base = definition[2]
            decl = signature.symbol(base.value)
            if decl is None:
                report.error(base.pos, f"undeclared symbol {base.value}")
            elif decl.kind == "action":
                report.error(base.pos, f"{base.value} is an action; a {definition[1]} takes "
                                       "a predicate or a function")
            continue
        if kind == "difference":
            for a in definition[1:3]:
                check_symbol(report, signature, a.value[0], len(a.value[1]), "function", a.pos)
        for b in definition[-1]:
            check_item_symbols(report, signature, b)


def _describe(d: Declaration | Derivation) -> str:
    if isinstance(d, Declaration):
        return f"{d.kind} {d.name}/{d.arity}" + (f" {d.range}" if d.kind == "function" else "")
    return f"'{format_derivation(d)}'"


def _source_line(path: str, line: int) -> str | None:
    """A line of another file, for a diagnostic there (``None`` if it cannot be read)."""
    try:
        lines = Path(path).read_text(encoding="utf-8-sig").splitlines()
    except (OSError, UnicodeDecodeError):
        return None
    return lines[line - 1] if 0 < line <= len(lines) else None
