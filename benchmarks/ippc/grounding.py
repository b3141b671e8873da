"""Ground rules of a rule set over a problem's objects, for the baselines that need them whole
(value iteration's exact model, FF-Replan's determinisation): every rule with every
assignment of distinct objects to its variables, the literals of static predicates (no rule
changes them) decided once from the start, the rest kept as the ground rule's precondition.

This is the NID semantics for what the competition's files hold (contexts of primitive
literals, no deictic references): in a state, an action is applicable when exactly one of its
ground rules' preconditions holds (none, or several: the default rule, which the importer
makes the no-op of an action whose precondition fails).
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass

from nidrules import Action, Atom, Literal, RuleSet, State


@dataclass(frozen=True)
class GroundRule:
    """A rule with its variables bound: the ``action``, the precondition's ``(atom, sign)``
    pairs, and the outcomes as ``(probability, added atoms, deleted atoms)``; the rest of the
    mass (the noise outcome) leaves the state as it is."""

    action: Action
    pre: tuple[tuple[Atom, bool], ...]
    outcomes: tuple[tuple[float, frozenset[Atom], frozenset[Atom]], ...]


def _bind(literal: Literal, sub: dict[str, str]) -> tuple[Atom, bool]:
    atom = literal.atom
    return Atom(atom.predicate, tuple(sub.get(a, a) for a in atom.args)), literal.positive


def _assignments(variables: Sequence[str], objects: Sequence[str], static: list[Literal],
                 start: State) -> Iterator[dict[str, str]]:
    """Assignments of distinct objects to ``variables`` under which every static literal
    holds in ``start`` (each checked as soon as its variables are bound)."""
    checks: dict[int, list[Literal]] = {}
    for lit in static:
        last = max((variables.index(a) for a in lit.atom.args if a in variables), default=-1)
        checks.setdefault(last, []).append(lit)

    def holds(sub: dict[str, str], depth: int) -> bool:
        return all((atom in start.atoms) == positive
                   for atom, positive in (_bind(lit, sub) for lit in checks.get(depth, ())))

    def extend(sub: dict[str, str], depth: int) -> Iterator[dict[str, str]]:
        if depth == len(variables):
            yield dict(sub)
            return
        used = set(sub.values())
        for o in objects:
            if o not in used:
                sub[variables[depth]] = o
                if holds(sub, depth):
                    yield from extend(sub, depth + 1)
                del sub[variables[depth]]

    if holds({}, -1):
        yield from extend({}, 0)


def ground_rules(rules: RuleSet, start: State, references: bool = False) -> list[GroundRule]:
    """Every rule ground over the start's objects, the static literals decided; a rule the
    whole-model baselines cannot take (a comparison, a derived predicate, a deictic
    reference) is a ValueError saying which. With ``references``, a deictic reference's
    restriction joins the precondition and its variable is bound like the others (an object
    that satisfies it, not the unique one: a planner's relaxation, for learned rules)."""
    changing = rules.changing_predicates
    objects = sorted(start.objects)
    ground = []
    for rule in rules:
        items = [*rule.context, *(i for r in rule.references if references
                                  for i in r.restriction)]
        literals = [i for i in items if isinstance(i, Literal)]
        derived = [lit.atom.predicate for lit in literals
                   if rules.signature.is_derived(lit.atom.predicate)]
        if len(literals) != len(items) or (rule.references and not references) or derived:
            raise ValueError(f"a rule of {rule.action.name} has more than primitive literals "
                             "in its context; the optimum and FF-Replan's method take only "
                             "those")
        static = [lit for lit in literals if lit.atom.predicate not in changing]
        dynamic = [lit for lit in literals if lit.atom.predicate in changing]
        for sub in _assignments(rule.variables(), objects, static, start):
            outcomes = []
            for outcome in rule.outcomes:
                changes = [_bind(c, sub) for c in outcome.changes]
                outcomes.append((outcome.probability,
                                 frozenset(a for a, positive in changes if positive),
                                 frozenset(a for a, positive in changes if not positive)))
            ground.append(GroundRule(Action(rule.action.name,
                                            tuple(sub[a] for a in rule.action.args)),
                                     tuple(_bind(lit, sub) for lit in dynamic),
                                     tuple(outcomes)))
    return ground
