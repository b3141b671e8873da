"""Relational vocabulary: terms, atoms, literals, ground actions and closed-world states.

Everything here is an immutable, hashable value. Atoms and literals are named tuples, so a
plain tuple ``("on", ("a", "b"))`` compares and hashes equal to ``Atom("on", ("a", "b"))``;
hot loops build plain tuples and look them up in state sets without constructing objects.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import NamedTuple

COMPARISON_OPERATORS = ("=", "!=", "<", "<=", ">", ">=")


def is_variable(term: str) -> bool:
    """Variables start with an upper-case letter (``X``, ``Block2``); other terms are objects."""
    return term[:1].isupper()


class Atom(NamedTuple):
    """A predicate applied to terms: ``on(X, Y)`` or, when ground, ``on(a, b)``."""

    predicate: str
    args: tuple[str, ...] = ()

    def __str__(self) -> str:
        return f"{self.predicate}({', '.join(self.args)})"

    def variables(self) -> tuple[str, ...]:
        return tuple(a for a in self.args if is_variable(a))

    def substitute(self, sub: Mapping[str, str]) -> Atom:
        return Atom(self.predicate, tuple(sub.get(a, a) for a in self.args))


class Literal(NamedTuple):
    """An atom or its negation, as it appears in rule contexts and outcomes."""

    atom: Atom
    positive: bool = True

    def __str__(self) -> str:
        return str(self.atom) if self.positive else f"not {self.atom}"

    def variables(self) -> tuple[str, ...]:
        return self.atom.variables()

    def negate(self) -> Literal:
        return Literal(self.atom, not self.positive)

    def substitute(self, sub: Mapping[str, str]) -> Literal:
        return Literal(self.atom.substitute(sub), self.positive)


class Comparison(NamedTuple):
    """A numeric test on a function value: ``size(X) = 2``, ``height(X) < 3``."""

    function: Atom
    operator: str
    value: float

    def __str__(self) -> str:
        return f"{self.function} {self.operator} {format_number(self.value)}"

    def variables(self) -> tuple[str, ...]:
        return self.function.variables()

    def substitute(self, sub: Mapping[str, str]) -> Comparison:
        return Comparison(self.function.substitute(sub), self.operator, self.value)

    def holds(self, actual: float | None) -> bool:
        """Whether the comparison holds for a function value (an undefined value never does)."""
        if actual is None:
            return False
        op = self.operator
        if op == "=":
            return actual == self.value
        if op == "!=":
            return actual != self.value
        if op == "<":
            return actual < self.value
        if op == "<=":
            return actual <= self.value
        if op == ">":
            return actual > self.value
        return actual >= self.value


ContextItem = Literal | Comparison


class Action(NamedTuple):
    """A ground action such as ``grab(a)`` (or, inside a rule, an action pattern ``grab(X)``)."""

    name: str
    args: tuple[str, ...] = ()

    def __str__(self) -> str:
        return f"{self.name}({', '.join(self.args)})"


def format_number(value: float) -> str:
    """The shortest text that reads back as the same float (integers without a decimal point)."""
    if float(value).is_integer() and abs(value) < 1e15:
        return str(int(value))
    return repr(float(value))


class State:
    """A closed-world relational state: the true primitive ground atoms plus function values.

    ``objects`` is the universe the state talks about; it defaults to the objects named in
    atoms and function values, and can be larger (an object no primitive atom mentions).
    Derived atoms are not stored: :meth:`Signature.complete` computes and caches them.
    """

    __slots__ = ("atoms", "functions", "objects", "_hash", "_complete")

    atoms: frozenset[Atom]
    functions: Mapping[Atom, float]
    objects: frozenset[str]

    def __init__(
        self,
        atoms: Iterable[Atom] = (),
        functions: Mapping[Atom, float] | None = None,
        objects: Iterable[str] | None = None,
    ) -> None:
        atoms = frozenset(atoms)
        functions = dict(functions or {})
        for atom in atoms:
            if any(is_variable(a) for a in atom.args):
                raise ValueError(f"state atom {atom} is not ground")
        named = {a for atom in atoms for a in atom.args} | {
            a for atom in functions for a in atom.args
        }
        universe = frozenset(objects) if objects is not None else frozenset(named)
        missing = named - universe
        if missing:
            raise ValueError(f"state mentions objects {sorted(missing)} outside its universe")
        object.__setattr__(self, "atoms", atoms)
        object.__setattr__(self, "functions", functions)
        object.__setattr__(self, "objects", universe)
        object.__setattr__(self, "_hash", None)
        object.__setattr__(self, "_complete", None)

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError("State is immutable")

    def __reduce__(self) -> tuple:
        """Pickled by its parts (rebuilt through ``__init__``, which ``__setattr__`` allows):
        states cross process boundaries in parallel runs."""
        return (State, (self.atoms, self.functions, self.objects))

    def _key(self) -> tuple:
        return (self.atoms, frozenset(self.functions.items()), self.objects)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, State):
            return NotImplemented
        return (
            self.atoms == other.atoms
            and self.functions == other.functions
            and self.objects == other.objects
        )

    def __hash__(self) -> int:
        h = self._hash
        if h is None:
            h = hash(self._key())
            object.__setattr__(self, "_hash", h)
        return h

    def __contains__(self, atom: object) -> bool:
        return atom in self.atoms

    def __len__(self) -> int:
        return len(self.atoms)

    def __repr__(self) -> str:
        return f"State({self})"

    def __str__(self) -> str:
        parts = sorted(str(a) for a in self.atoms)
        parts += sorted(f"{f} = {format_number(v)}" for f, v in self.functions.items())
        return ", ".join(parts)

    def replace_atoms(self, atoms: frozenset[Atom]) -> State:
        """The same universe and function values with another set of primitive atoms."""
        new = State.__new__(State)
        object.__setattr__(new, "atoms", atoms)
        object.__setattr__(new, "functions", self.functions)
        object.__setattr__(new, "objects", self.objects)
        object.__setattr__(new, "_hash", None)
        object.__setattr__(new, "_complete", None)
        return new

    def sorted_objects(self) -> list[str]:
        return sorted(self.objects, key=object_sort_key)


def object_sort_key(name: str) -> tuple:
    """Sort objects naturally: numbers numerically (libPRADA's ids), then names."""
    return (0, int(name), "") if name.isdigit() else (1, 0, name)
