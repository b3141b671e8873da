"""Declared symbols (predicates, functions, actions) and derived symbols.

Derived symbols are libPRADA 1.2's: conjunctions with universally or existentially quantified
variables, transitive closures of a binary predicate, counts, sums, averages and maxima of a
symbol's values, differences of two function values and reward functions (a value while a
conjunction holds). Quantified variables, like all variables, denote objects distinct from each
other and from the head's arguments. A function without a value somewhere counts as 0 in sums,
averages and differences, as in libPRADA.
"""

from __future__ import annotations

import itertools
import math
from collections import Counter
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field

import networkx as nx

from .logic import (
    Action,
    Atom,
    Comparison,
    ContextItem,
    Literal,
    State,
    object_sort_key,
)
from .query import Query, StateView

KINDS = ("predicate", "function", "action")
RANGES = ("integers", "reals", "integer_set")  # libPRADA's value ranges of functions


class InvalidSignature(ValueError):
    """Declarations or derived definitions that cannot stand together (a symbol defined twice,
    a cycle, a difference of two functions); the message names the symbol."""


@dataclass(frozen=True)
class Declaration:
    """A symbol with its arity; ``types`` optionally names the type of every argument.

    A function's ``range`` is one of libPRADA's: ``integers`` (the default), ``reals`` or
    ``integer_set`` with its ``levels`` (none given: libPRADA's default 0..5). The range is
    kept so that a libPRADA domain converts back unchanged; values are not checked against it.
    """

    name: str
    arity: int
    kind: str = "predicate"
    types: tuple[str, ...] | None = None
    range: str | None = None
    levels: tuple[int, ...] = ()

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise InvalidSignature(f"unknown symbol kind {self.kind!r}; expected one of {KINDS}")
        if self.types is not None and len(self.types) != self.arity:
            raise InvalidSignature(f"{self.name}: {len(self.types)} types for arity {self.arity}")
        if self.kind == "function":
            object.__setattr__(self, "range", self.range or "integers")
            if self.range not in RANGES:
                raise InvalidSignature(f"{self.name}: unknown range {self.range!r}; expected one "
                                       f"of {', '.join(RANGES)}")
        elif self.range is not None:
            raise InvalidSignature(f"{self.name}: only functions have a range of values")
        object.__setattr__(self, "levels", tuple(self.levels))
        if self.levels and self.range != "integer_set":
            raise InvalidSignature(f"{self.name}: levels belong to an integer_set range")


class _Derived:
    """What every derived symbol has: a head whose predicate is its name."""

    head: Atom

    @property
    def name(self) -> str:
        return self.head.predicate


class _OverBody(_Derived):
    """A derived symbol defined by a conjunction (``body``) of literals and comparisons."""

    body: tuple[ContextItem, ...]

    def dependencies(self) -> set[str]:
        return {_symbol(item) for item in self.body}


@dataclass(frozen=True)
class Conjunction(_OverBody):
    """``head(X..) <- forall|exists V..: body``: true where the quantified body holds."""

    head: Atom
    quantifier: str  # "forall" or "exists"
    variables: tuple[str, ...]
    body: tuple[ContextItem, ...]


@dataclass(frozen=True)
class TransitiveClosure(_Derived):
    """``head(X, Y) <- + base``: the transitive closure of a binary predicate."""

    head: Atom
    base: str

    def dependencies(self) -> set[str]:
        return {self.base}


@dataclass(frozen=True)
class Count(_OverBody):
    """``head(X..) <- count V..: body``: an integer function, the number of body solutions."""

    head: Atom
    variables: tuple[str, ...]
    body: tuple[ContextItem, ...]


AGGREGATES = ("sum", "avg", "max")


@dataclass(frozen=True)
class Aggregate(_Derived):
    """``head() <- sum|avg|max base``: a 0-ary function over every ground atom of ``base``.

    A predicate's atom is worth 1 when true and 0 when false, a function's atom its value (0
    where it has none). ``sum`` adds every atom's worth, ``avg`` divides the sum by the number
    of argument tuples (objects may repeat, as libPRADA enumerates them) and ``max`` is the
    largest value (undefined while a function has no value at all).
    """

    head: Atom
    operator: str
    base: str

    def __post_init__(self) -> None:
        if self.operator not in AGGREGATES:
            raise InvalidSignature(f"unknown aggregate {self.operator!r}; expected one of "
                                   f"{', '.join(AGGREGATES)}")

    def dependencies(self) -> set[str]:
        return {self.base}


@dataclass(frozen=True)
class Difference(_Derived):
    """``head(X..) <- f(A) - f(B): restriction``: the difference of two values of one function.

    The variables that the head does not bind are bound by the restriction (a conjunction);
    its first solution in the objects' natural order gives the value, and a head with no
    solution has none. A missing function value counts as 0 (libPRADA's function_difference).
    """

    head: Atom
    minuend: Atom
    subtrahend: Atom
    restriction: tuple[ContextItem, ...] = ()

    def __post_init__(self) -> None:
        if self.minuend.predicate != self.subtrahend.predicate:
            raise InvalidSignature(
                f"{self.name}: a difference subtracts two values of one function, not "
                f"{self.minuend.predicate} and {self.subtrahend.predicate}")
        bound = set(self.head.args) | {v for i in self.restriction for v in i.variables()}
        loose = sorted({v for a in (self.minuend, self.subtrahend) for v in a.variables()}
                       - bound)
        if loose:
            raise InvalidSignature(f"{self.name}: {', '.join(loose)} must be bound by the head or "
                                   "the restriction")

    @property
    def variables(self) -> tuple[str, ...]:
        """The variables the restriction binds (those the head does not)."""
        seen = [v for item in self.restriction for v in item.variables()]
        return tuple(dict.fromkeys(v for v in seen if v not in self.head.args))

    def dependencies(self) -> set[str]:
        return {self.minuend.predicate} | {_symbol(item) for item in self.restriction}


@dataclass(frozen=True)
class RewardFunction(_OverBody):
    """``head() <- reward v: body``: the value ``v`` while the body holds (for some
    assignment of its variables), else 0 (libPRADA's function_reward)."""

    head: Atom
    value: float
    body: tuple[ContextItem, ...]


Derivation = Conjunction | TransitiveClosure | Count | Aggregate | Difference | RewardFunction
FUNCTIONS = (Count, Aggregate, Difference, RewardFunction)  # derived symbols with values


def _symbol(item: ContextItem) -> str:
    return item.atom.predicate if isinstance(item, Literal) else item.function.predicate


@dataclass(frozen=True, eq=False)
class Signature:
    """The symbols of a domain: primitive declarations plus derived definitions.

    Derived definitions are evaluated in dependency order (the given order where it allows);
    a cycle is an error.
    """

    declarations: Mapping[str, Declaration] = field(default_factory=dict)
    derived: tuple[Derivation, ...] = ()
    origins: Mapping[str, tuple[str, int, int]] = field(default_factory=dict)
    """Where each symbol was declared (file, line, column), for messages; not compared."""

    def __post_init__(self) -> None:
        object.__setattr__(self, "declarations", dict(self.declarations))
        object.__setattr__(self, "derived", tuple(self.derived))
        object.__setattr__(self, "origins", dict(self.origins))
        names = [d.name for d in self.derived]
        clash = (set(names) & set(self.declarations)) | {n for n in names if names.count(n) > 1}
        if clash:
            raise InvalidSignature(f"symbols defined twice: {sorted(clash)}")
        graph = nx.DiGraph()
        for d in self.derived:
            graph.add_node(d.name)
            for dep in d.dependencies():
                graph.add_edge(dep, d.name)
        position = {d.name: i for i, d in enumerate(self.derived)}
        try:  # a dependency order that keeps the given order where it can
            order = list(nx.lexicographical_topological_sort(
                graph, key=lambda n: (position.get(n, -1), n)))
        except nx.NetworkXUnfeasible:
            cycle = nx.find_cycle(graph)
            raise InvalidSignature(
                "derived predicates depend on each other in a cycle: "
                + " -> ".join(u for u, _ in cycle)
            ) from None
        by_name = {d.name: d for d in self.derived}
        object.__setattr__(self, "_order", tuple(by_name[n] for n in order if n in by_name))
        object.__setattr__(self, "_queries", {})

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Signature):
            return NotImplemented
        return self.declarations == other.declarations and self.derived == other.derived

    def __hash__(self) -> int:
        return hash((frozenset(self.declarations.items()), self.derived))

    # ---- lookups -------------------------------------------------------------------------

    def symbol(self, name: str) -> Declaration | None:
        """The declaration of a primitive or derived symbol, or ``None``."""
        if name in self.declarations:
            return self.declarations[name]
        for d in self.derived:
            if d.name == name:
                kind = "function" if isinstance(d, FUNCTIONS) else "predicate"
                return Declaration(name, len(d.head.args), kind)
        return None

    def is_derived(self, name: str) -> bool:
        return any(d.name == name for d in self.derived)

    def primitive(self, kind: str = "predicate") -> list[Declaration]:
        return [d for d in self.declarations.values() if d.kind == kind]

    def ground_actions(self, objects: Iterable[str], actions=None) -> list[Action]:
        """Every ground action over ``objects`` with distinct arguments, objects in their
        natural order; ``actions`` (name and arity declarations) default to the declared ones."""
        objects = sorted(objects, key=object_sort_key)
        return [Action(d.name, args)
                for d in (self.primitive("action") if actions is None else actions)
                for args in itertools.permutations(objects, d.arity)]

    # ---- derivation ----------------------------------------------------------------------

    def needed(self, names: Iterable[str]) -> frozenset[str]:
        """The derived symbols among ``names``, with every derived symbol they depend on."""
        by_name = {d.name: d for d in self.derived}
        todo, out = [n for n in names if n in by_name], set()
        while todo:
            name = todo.pop()
            if name not in out:
                out.add(name)
                todo.extend(dep for dep in by_name[name].dependencies() if dep in by_name)
        return frozenset(out)

    def view(self, state: State, only: frozenset[str] | None = None) -> StateView:
        """The completed state (primitive plus derived atoms and counts), cached on the state.
        With ``only``, just those derived symbols are computed (see :meth:`needed`)."""
        cached = state._complete
        if cached is not None and cached[0] is self:
            views = cached[1]
            found = views.get(None) or views.get(only)
            if found is not None:
                return found
        else:
            views = {}
            object.__setattr__(state, "_complete", (self, views))
        view = self.complete(state.atoms, state.functions, state.sorted_objects(), only)
        views[only] = view
        return view

    def complete(
        self, atoms: Iterable[Atom], functions: Mapping[Atom, float], objects: list[str],
        only: frozenset[str] | None = None,
    ) -> StateView:
        view = StateView(frozenset(atoms), dict(functions), objects)
        for d in self._order:
            if only is not None and d.name not in only:
                continue
            if isinstance(d, TransitiveClosure):
                new = _closure(view.index.get(d.base, ()))
                _extend(view, d.name, new)
            elif isinstance(d, Conjunction):
                _extend(view, d.name, self._conjunction(d, view))
            elif isinstance(d, Count):
                for head, n in self._count(d, view):
                    view.functions[(d.name, head)] = float(n)
            elif isinstance(d, Aggregate):
                value = self._aggregate(d, view)
                if value is not None:
                    view.functions[(d.name, ())] = value
            elif isinstance(d, Difference):
                view.functions.update(self._difference(d, view))
            else:
                q = self._query(d, d.body, frozenset())
                view.functions[(d.name, ())] = d.value if q.count({}, view, 1) else 0.0
        return view

    def _query(self, d: Conjunction | Count, body: tuple[ContextItem, ...], bound) -> Query:
        key = (d, body, bound)
        q = self._queries.get(key)
        if q is None:
            q = self._queries[key] = Query(body, bound)
        return q

    def _heads(self, d, view: StateView):
        return itertools.permutations(view.objects, len(d.head.args))

    def _conjunction(self, d: Conjunction, view: StateView) -> list[tuple[str, ...]]:
        head = d.head.args
        if d.quantifier == "exists":
            q = self._query(d, d.body, frozenset())
            return list({tuple(s[v] for v in head) for s in q.solutions({}, view)})
        if len(d.body) == 1 and isinstance(d.body[0], Literal):
            # forall V: l  ==  not exists V: not l  (one literal, so the negation is a literal)
            negated = (d.body[0].negate(),)
            q = self._query(d, negated, frozenset())
            counterexamples = {tuple(s[v] for v in head) for s in q.solutions({}, view)}
            return [h for h in self._heads(d, view) if h not in counterexamples]
        q = self._query(d, d.body, frozenset(head))
        return [h for h in self._heads(d, view)
                if _forall(q, dict(zip(head, h, strict=True)), d.variables, view)]

    def _count(self, d: Count, view: StateView):
        """One join over head and counted variables, grouped by the head's objects."""
        head = d.head.args
        q = self._query(d, d.body, frozenset())
        counts = Counter(tuple(s[v] for v in head) for s in q.solutions({}, view))
        for h in self._heads(d, view):
            yield h, counts.get(h, 0)


    def _aggregate(self, d: Aggregate, view: StateView) -> float | None:
        """The sum, average or maximum of every atom of ``d.base`` (see :class:`Aggregate`)."""
        decl = self.symbol(d.base)
        tuples = len(view.objects) ** decl.arity
        if decl.kind == "predicate":  # each true atom is worth 1, each false one 0
            total = float(len(view.index.get(d.base, ())))
            largest = (1.0 if total else 0.0) if tuples else None
        else:
            values = [v for (name, _), v in view.functions.items() if name == d.base]
            total = float(sum(values))
            largest = max(values) if values else None
        if d.operator == "sum":
            return total
        if d.operator == "max":
            return largest
        return total / tuples if tuples else 0.0

    def _difference(self, d: Difference, view: StateView) -> dict[tuple, float]:
        """Each head's value from the first solution of the restriction (natural order)."""
        q = self._query(d, d.restriction, frozenset(d.head.args))
        out = {}
        for h in self._heads(d, view):
            solutions = q.solutions(dict(zip(d.head.args, h, strict=True)), view)
            if not solutions:
                continue
            first = min(solutions, key=lambda s: [object_sort_key(s[v]) for v in d.variables])
            out[(d.name, h)] = _value(view, d.minuend, first) - _value(view, d.subtrahend, first)
        return out


def _forall(q: Query, binding: dict, variables: tuple[str, ...], view: StateView) -> bool:
    """Whether every distinct-object assignment of ``variables`` satisfies the body."""
    free = len(view.objects) - len(set(binding.values()))
    return q.count(binding, view) == math.perm(free, len(variables))


def _value(view: StateView, function: Atom, sub: dict[str, str]) -> float:
    """A function atom's value under a substitution; 0 where it has none (libPRADA)."""
    return view.functions.get((function.predicate, tuple(sub.get(a, a) for a in function.args)),
                              0.0)


def _closure(pairs: Iterable[tuple[str, ...]]) -> list[tuple[str, str]]:
    """All (x, z) connected by a chain of base pairs: BFS from each source (tiny graphs)."""
    succ: dict[str, set[str]] = {}
    for x, y in pairs:
        succ.setdefault(x, set()).add(y)
    out = []
    for start in succ:
        seen: set[str] = set()
        frontier = list(succ[start])
        while frontier:
            node = frontier.pop()
            if node in seen:
                continue
            seen.add(node)
            frontier.extend(succ.get(node, ()))
        out.extend((start, z) for z in seen if z != start)
    return out


def _extend(view: StateView, predicate: str, tuples: Iterable[tuple[str, ...]]) -> None:
    new = [Atom(predicate, t) for t in tuples]
    view.atoms = view.atoms | frozenset(new)
    view.index.setdefault(predicate, []).extend(t for _, t in new)


__all__ = [
    "Aggregate",
    "Comparison",
    "Conjunction",
    "Count",
    "Declaration",
    "Derivation",
    "Difference",
    "RewardFunction",
    "Signature",
    "TransitiveClosure",
]
