"""Terms, atoms, literals, comparisons and numbers as written, checked as they are built,
and the symbol checks every kind of item shares; every problem goes to the file's
:class:`~nidrules.checking.report.Report`.

A ground atom (of a state, an action or a goal) names objects, never variables; when a
universe is given (the objects of an ``objects:`` item, or those a caller allows), only
those. The universe is passed to each check that needs it.
"""

from __future__ import annotations

from ..logic import Atom, Comparison, Literal, is_variable, object_sort_key
from ..signature import Signature
from ..syntax import Loc, Pos
from .report import Report

Universe = frozenset[str] | None  # the objects ground atoms may name (None: any)


def term(report: Report, loc: Loc, ground: bool = False, universe: Universe = None
         ) -> str | None:
    """An object or variable as written; ``ground``: an object (of ``universe``, if given)."""
    t = loc.value
    if t[0].isdigit() and not t.isdigit():
        report.error(loc.pos, f"object {t} is not a name or a whole number")
        return None
    if ground and is_variable(t):
        report.error(loc.pos, f"{t} is a variable (upper-case initial); "
                              "states and goals name objects")
        return None
    if ground and universe is not None and t not in universe:
        known = ", ".join(sorted(universe, key=object_sort_key)) or "none"
        report.error(loc.pos, f"unknown object {t} (objects: {known})")
        return None
    return t


def atom(report: Report, loc: Loc, ground: bool = False, universe: Universe = None
         ) -> Atom | None:
    name, args = loc.value
    terms = [term(report, a, ground, universe) for a in args]
    if any(t is None for t in terms):
        return None
    return Atom(name, tuple(terms))


def context_item(report: Report, loc: Loc, ground: bool = False, universe: Universe = None
                 ) -> Literal | Comparison | None:
    """A literal or a comparison of a function's value with a number."""
    v = loc.value
    if v[0] == "lit":
        lit_atom = atom(report, v[2], ground, universe)
        return None if lit_atom is None else Literal(lit_atom, v[1])
    fn = atom(report, v[1], ground, universe)
    value = number(report, v[3])
    if fn is None or value is None:
        return None
    return Comparison(fn, v[2], value)


def number(report: Report, loc: Loc) -> float | None:
    try:
        return float(loc.value)
    except ValueError:  # pragma: no cover - the grammar only lets numbers through
        report.error(loc.pos, f"{loc.value} is not a number")
        return None


def check_symbol(report: Report, signature: Signature, name: str, arity: int, kind: str,
                 pos: Pos) -> bool:
    """Whether ``name`` is declared as a ``kind`` of this arity (an error where not)."""
    decl = signature.symbol(name)
    if decl is None:
        report.error(pos, f"undeclared {kind} {name}")
        return False
    if decl.kind != kind:
        report.error(pos, f"{name} is declared as a {decl.kind}, used as a {kind}")
        return False
    if decl.arity != arity:
        report.error(pos, f"{name} takes {decl.arity} argument"
                          f"{'' if decl.arity == 1 else 's'}, given {arity}")
        return False
    return True


def check_item_symbols(report: Report, signature: Signature, loc: Loc) -> bool:
    """:func:`check_symbol` for the predicate of a literal or the function of a comparison."""
    v = loc.value
    written = v[2] if v[0] == "lit" else v[1]
    name, args = written.value
    kind = "predicate" if v[0] == "lit" else "function"
    return check_symbol(report, signature, name, len(args), kind, written.pos)
