"""Conjunctive queries over a completed state: the one matcher behind rule coverage,
deictic references and derived predicates.

A query is a conjunction of literals and comparisons with some variables bound in advance.
It is compiled once into a plan (check what is fully bound, join positive literals against
an index of the state, enumerate objects only for variables that no positive literal binds)
and then run many times. Distinct variables always denote distinct objects.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from .logic import ContextItem, Literal, is_variable


class StateView:
    """A state with its derived atoms and function values, indexed by predicate for joins."""

    __slots__ = ("atoms", "functions", "objects", "index")

    def __init__(self, atoms: frozenset, functions: dict, objects: Sequence[str]) -> None:
        self.atoms = atoms
        self.functions = functions
        self.objects = tuple(objects)
        index: dict[str, list[tuple[str, ...]]] = {}
        for predicate, args in atoms:
            index.setdefault(predicate, []).append(args)
        self.index = index


def _holds(item: ContextItem, sub: dict[str, str], view: StateView) -> bool:
    if isinstance(item, Literal):
        atom = item.atom
        ground = (atom.predicate, tuple([sub.get(a, a) for a in atom.args]))
        return (ground in view.atoms) == item.positive
    fn = item.function
    ground = (fn.predicate, tuple([sub.get(a, a) for a in fn.args]))
    return item.holds(view.functions.get(ground))


@dataclass(frozen=True)
class _Check:
    item: ContextItem


@dataclass(frozen=True)
class _Join:
    predicate: str
    args: tuple[str, ...]
    bound: tuple[bool, ...]  # per position: value known before this step (constant or bound)


@dataclass(frozen=True)
class _Enumerate:
    variable: str


class Query:
    """A compiled conjunction; :meth:`solutions` lists every distinct-object substitution."""

    def __init__(self, items: Sequence[ContextItem], bound: frozenset[str] = frozenset()):
        self.items = tuple(items)
        self.bound = frozenset(bound)
        self.free = tuple(
            sorted({v for item in self.items for v in item.variables()} - self.bound)
        )
        self.steps = self._plan()

    def _plan(self) -> tuple:
        known = set(self.bound)
        pending = list(self.items)
        steps: list = []

        def ready(item: ContextItem) -> bool:
            return all(v in known for v in item.variables())

        while pending:
            for item in [i for i in pending if ready(i)]:
                steps.append(_Check(item))
                pending.remove(item)
            if not pending:
                break
            joins = [i for i in pending if isinstance(i, Literal) and i.positive]
            if joins:
                # Join the positive literal that already knows most of its arguments.
                best = max(joins, key=lambda i: sum(1 for a in i.atom.args if a in known
                                                    or not is_variable(a)))
                args = best.atom.args
                steps.append(_Join(best.atom.predicate, args,
                                   tuple(a in known or not is_variable(a) for a in args)))
                known.update(a for a in args if is_variable(a))
                pending.remove(best)
                continue
            variable = min(v for i in pending for v in i.variables() if v not in known)
            steps.append(_Enumerate(variable))
            known.add(variable)
        return tuple(steps)

    def solutions(self, binding: dict[str, str], view: StateView,
                  limit: int | None = None) -> list[dict[str, str]]:
        """Every extension of ``binding`` that satisfies the query (at most ``limit``)."""
        out: list[dict[str, str]] = []
        sub = dict(binding)
        self._search(0, sub, set(sub.values()), view, out, limit or -1)
        return out

    def count(self, binding: dict[str, str], view: StateView, limit: int | None = None) -> int:
        return len(self.solutions(binding, view, limit))

    def _search(self, k: int, sub: dict, used: set, view: StateView, out: list,
                limit: int) -> bool:
        """Depth-first over the plan from step ``k``; True once ``limit`` solutions are found."""
        steps = self.steps
        n = len(steps)
        while k < n and type(steps[k]) is _Check:
            if not _holds(steps[k].item, sub, view):
                return False
            k += 1
        if k == n:
            out.append(dict(sub))
            return len(out) == limit
        step = steps[k]
        if type(step) is _Join:
            args, bound = step.args, step.bound
            for values in view.index.get(step.predicate, ()):
                new: list[str] = []
                ok = True
                for a, is_bound, v in zip(args, bound, values):  # noqa: B905 - equal lengths
                    if is_bound:
                        if sub.get(a, a) != v:
                            ok = False
                            break
                    elif a in sub:  # the same new variable twice in this literal
                        if sub[a] != v:
                            ok = False
                            break
                    elif v in used:
                        ok = False
                        break
                    else:
                        sub[a] = v
                        used.add(v)
                        new.append(a)
                stop = ok and self._search(k + 1, sub, used, view, out, limit)
                for a in new:
                    used.discard(sub.pop(a))
                if stop:
                    return True
            return False
        var = step.variable
        for obj in view.objects:
            if obj in used:
                continue
            sub[var] = obj
            used.add(obj)
            stop = self._search(k + 1, sub, used, view, out, limit)
            used.discard(obj)
            del sub[var]
            if stop:
                return True
        return False
