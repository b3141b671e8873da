"""A literal, deliberately slow transcription of the NID semantics.

It enumerates every substitution of every rule's variables, recomputes derived predicates
from scratch for each query and compares whole successor states. It exists to check the fast
implementation in :mod:`nidrules.rules` (differential tests) and as the benchmarks' baseline.
"""

from __future__ import annotations

import itertools

from .logic import Action, Atom, Comparison, Literal, State, is_variable
from .rules import DEFAULT_P_MIN, Rule, RuleSet
from .signature import Conjunction, Count, Signature, TransitiveClosure


def complete(signature: Signature, state: State) -> tuple[set, dict]:
    """All true atoms (primitive and derived) and all function values, by brute force."""
    atoms, functions = set(state.atoms), dict(state.functions)
    objects = sorted(state.objects)
    for d in signature._order:
        k = len(d.head.args)
        if isinstance(d, TransitiveClosure):
            closure = {a.args for a in atoms if a.predicate == d.base}
            while True:
                new = {(x, z) for x, y in closure for y2, z in closure if y == y2 and x != z}
                if new <= closure:
                    break
                closure |= new
            atoms |= {Atom(d.name, pair) for pair in closure}
            continue
        for head in itertools.permutations(objects, k):
            sub = dict(zip(d.head.args, head, strict=True))
            rest = [o for o in objects if o not in head]
            n_true = n_all = 0
            for values in itertools.permutations(rest, len(d.variables)):
                full = dict(sub, **dict(zip(d.variables, values, strict=True)))
                n_all += 1
                n_true += all(_holds(i, full, atoms, functions) for i in d.body)
            if isinstance(d, Count):
                functions[Atom(d.name, head)] = float(n_true)
            elif isinstance(d, Conjunction) and (
                    n_true == n_all if d.quantifier == "forall" else n_true > 0):
                atoms.add(Atom(d.name, head))
    return atoms, functions


def _holds(item, sub, atoms, functions) -> bool:
    if isinstance(item, Literal):
        return (item.atom.substitute(sub) in atoms) == item.positive
    assert isinstance(item, Comparison)
    return item.holds(functions.get(item.function.substitute(sub)))


def covering(rules: RuleSet, state: State, action: Action) -> tuple[Rule, dict]:
    atoms, functions = complete(rules.signature, state)
    objects = sorted(state.objects)
    found = []
    for rule in rules.rules:
        sub = _match_action(rule, action)
        if sub is None:
            continue
        ok = True
        for ref in rule.references:
            cands = [o for o in objects if o not in sub.values()
                     and all(_holds(i, dict(sub, **{ref.variable: o}), atoms, functions)
                             for i in ref.restriction)]
            if len(cands) != 1:
                ok = False
                break
            sub[ref.variable] = cands[0]
        if not ok:
            continue
        free = sorted({v for i in rule.context for v in i.variables()} - set(sub))
        rest = [o for o in objects if o not in sub.values()]
        solutions = [dict(sub, **dict(zip(free, vals, strict=True)))
                     for vals in itertools.permutations(rest, len(free))]
        solutions = [s for s in solutions
                     if all(_holds(i, s, atoms, functions) for i in rule.context)]
        if len(solutions) == 1:
            found.append((rule, solutions[0]))
    return found[0] if len(found) == 1 else (rules.default, {})


def _match_action(rule: Rule, action: Action) -> dict | None:
    if rule.action.name != action.name or len(rule.action.args) != len(action.args):
        return None
    sub: dict[str, str] = {}
    for p, a in zip(rule.action.args, action.args, strict=True):
        if not is_variable(p):
            if p != a:
                return None
        elif sub.get(p, a) != a or (p not in sub and a in sub.values()):
            return None
        sub[p] = a
    return sub


def likelihood(rules: RuleSet, state: State, action: Action, next_state: State,
               p_min: float = DEFAULT_P_MIN) -> float:
    rule, sub = covering(rules, state, action)
    total = rule.noise * p_min
    for outcome in rule.outcomes:
        atoms = set(state.atoms)
        for change in outcome.changes:
            atom = change.atom.substitute(sub)
            if change.positive:
                atoms.add(atom)
            else:
                atoms.discard(atom)
        if State(atoms, state.functions, state.objects) == next_state:
            total += outcome.probability
    return total
