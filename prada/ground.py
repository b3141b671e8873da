"""Grounding a rule set over a problem's objects: the dynamic Bayesian network PRADA reasons in
(Lang & Toussaint 2010, Sec. 4).

Every primitive ground atom is a binary variable of the network; derived atoms are
deterministic functions of them, and derived functions are kept as expectations
(:mod:`prada.derived`). Every rule, with every assignment of its action arguments and deictic
variables (distinct objects), becomes a ground rule: index arrays of its context literals and
of the atoms its outcomes change. All arrays are laid out so that the factored frontier
(:mod:`prada.frontier`) can evaluate whole batches of beliefs with numpy. A belief's extended
row holds the primitive marginals, an always-true and an always-false column, then the
derived columns.

Approximations (those of the paper and of libPRADA, and where this implementation had to
choose):

* Atoms are independent given the past (factored frontier); see :mod:`prada.derived` for
  derived symbols.
* Explicit deictic references are treated like the context's deictic variables (libPRADA's
  semantics): a reference's restriction joins the ground rule's context, and uniqueness comes
  from the requirement that exactly one ground rule of the action applies.
* Comparisons on (static) primitive function values are decided once, from the initial
  state; comparisons on derived functions compare their expectation.
* The noise outcome leaves the state as it is, unless a noise softener spreads it (see
  :mod:`prada.frontier`).
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from cliargs import ConfigError
from nidrules import Action, Atom, Literal, RuleSet, State, is_variable
from nidrules.logic import object_sort_key
from nidrules.signature import (
    Aggregate,
    Conjunction,
    Count,
    Difference,
    RewardFunction,
    TransitiveClosure,
)

from . import derived


class GroundingError(ConfigError):
    """A rule set the planner cannot ground (the message says what and why)."""


@dataclass(frozen=True)
class GroundRules:
    """The ground rules of one ground action (arrays over its R rules).

    ``pos``/``neg`` (R, L): indices of positive / negative context literals in the extended
    marginal vector (padded with the always-true / always-false slot). ``support`` entries
    describe, for each (rule, primitive atom) pair the rule's outcomes change: ``rule``,
    ``atom``, ``set_true`` (probability the outcomes make it true) and ``touched``
    (probability they change it). ``changing`` marks rules that change the state;
    ``lifted`` says which rule of the rule set each ground rule comes from (one ground rule
    per assignment of its deictic variables, consecutive); ``noise`` is each one's noise
    probability.

    Uniqueness, as the rules' semantics has it: each deictic reference resolves to exactly one
    object given the ones before it, and the context to exactly one assignment of its own free
    variables. A *candidate* is one way a level could resolve (``cand_pos``/``cand_neg``: its
    literals, (C, L)); the candidates of one level under one prefix of bound objects are
    consecutive from ``level_starts``. ``rule_level`` (R, V) names the levels of each ground
    rule (-1: none) and ``rule_candidate`` its own candidate in each, so that the others of a
    level are its total without the rule's own.
    """

    pos: np.ndarray
    neg: np.ndarray
    changing: np.ndarray
    lifted: np.ndarray
    noise: np.ndarray
    rule: np.ndarray
    atom: np.ndarray
    set_true: np.ndarray
    touched: np.ndarray
    cand_pos: np.ndarray
    cand_neg: np.ndarray
    level_starts: np.ndarray
    rule_level: np.ndarray
    rule_candidate: np.ndarray

    @property
    def n_rules(self) -> int:
        return len(self.pos)


class GroundModel:
    """A rule set grounded over a set of objects."""

    def __init__(self, rules: RuleSet, objects: Sequence[str],
                 functions: Mapping[Atom, float] | None = None,
                 static: frozenset[Atom] | None = None) -> None:
        """``static``, if given: the true atoms of the predicates no rule changes, known in the
        start (:func:`static_atoms`). Their atoms then count as constants, so a ground rule
        whose context fails on one is never built (e.g. a deictic ``table(T)`` binds only the
        table), which keeps large problems small."""
        self.rules = rules
        self.signature = rules.signature
        self.objects = sorted(objects, key=object_sort_key)
        self.functions = dict(functions or {})
        self.static = static
        self._fixed = (set() if static is None else
                       {d.name for d in rules.signature.primitive("predicate")}
                       - rules.changing_predicates)
        sig = self.signature
        self.atoms: list = []  # what each column holds: an atom, a comparison, or a constant
        for decl in sig.primitive("predicate"):
            for args in itertools.product(self.objects, repeat=decl.arity):
                self.atoms.append(Atom(decl.name, args))
        self.n_primitive = len(self.atoms)
        self.TRUE, self.FALSE = self.n_primitive, self.n_primitive + 1
        self.atoms += [True, False]
        self.index: dict = {a: i for i, a in enumerate(self.atoms[:self.n_primitive])}
        self._derived: list[derived.Evaluator] = []  # in evaluation order
        self._grounded: set[str] = set()
        self.require_derived(self._needed_derived())
        self.changeable = np.array([a.predicate in rules.changing_predicates
                                    for a in self.atoms[:self.n_primitive]], dtype=bool)
        self.actions: list[Action] = rules.ground_actions(self.objects)
        self.action_index = {a: i for i, a in enumerate(self.actions)}
        self.ground_rules = [self._ground_action(a) for a in self.actions]

    # ---- atoms ---------------------------------------------------------------------------

    @property
    def n_atoms(self) -> int:
        return len(self.atoms)

    def _needed_derived(self) -> set[str]:
        """Derived symbols the rules' contexts use."""
        return {(i.atom if isinstance(i, Literal) else i.function).predicate
                for r in self.rules.rules
                for i in r.context + tuple(x for ref in r.references for x in ref.restriction)}

    def require_derived(self, names: set[str]) -> None:
        """Ground the derived symbols among ``names`` (e.g. those a reward uses) and those they
        depend on."""
        missing = set(self.signature.needed(names)) - self._grounded
        for d in self.signature._order:
            if d.name in missing:
                self._ground_derived(d)
                self._grounded.add(d.name)

    def _add(self, name) -> int:
        self.index[name] = len(self.atoms)
        self.atoms.append(name)
        return self.index[name]

    def position(self, item) -> tuple[int, bool]:
        """The column of a ground literal or comparison, and its sign; a comparison on a
        static function value reads the always-true or always-false column."""
        if isinstance(item, Literal):
            i = self.index.get(item.atom)
            if i is None:
                raise GroundingError(f"{item.atom} is not an atom of this problem's objects "
                                     f"({', '.join(self.objects)})")
            if item.atom.predicate in self._fixed:  # a constant of this problem
                return (self.TRUE if (item.atom in self.static) == item.positive
                        else self.FALSE), True
            return i, item.positive
        if not self.signature.is_derived(item.function.predicate):
            return (self.TRUE if item.holds(self.functions.get(item.function))
                    else self.FALSE), True
        if item not in self.index:
            source = self.index.get(item.function)
            if source is None:
                raise GroundingError(f"{item.function} has no value among this problem's "
                                     "objects")
            slot = self._add(item)
            self._derived.append(derived.Compare(slot, source, item))
        return self.index[item], True

    def value_column(self, function: Atom) -> tuple[int, float]:
        """(column, coefficient) of a function atom's (expected) value: a static value is a
        coefficient of the always-true column; a missing one counts 0."""
        if self.signature.is_derived(function.predicate):
            i = self.index.get(function)
            return (i, 1.0) if i is not None else (self.TRUE, 0.0)
        return self.TRUE, float(self.functions.get(function, 0.0))

    def _assignments(self, d, body, head_args: tuple[str, ...], variables: tuple[str, ...],
                     heads: list[tuple[str, ...]]) -> list[list[list[tuple[int, bool]]]]:
        """Per head, the body's positions for every distinct-object assignment."""
        rows = []
        for h in heads:
            sub = dict(zip(head_args, h, strict=True))
            rows.append([[self.position(item.substitute(dict(sub, **dict(zip(
                variables, values, strict=True))))) for item in body]
                for values in itertools.permutations([o for o in self.objects if o not in h],
                                                     len(variables))]
                if len(set(h)) == len(h) else [])
        return rows

    def _ground_derived(self, d) -> None:
        if isinstance(d, TransitiveClosure):
            heads = list(itertools.product(self.objects, repeat=2))
            slots = np.array([self._add(Atom(d.name, h)) for h in heads])
            n = len(self.objects)
            base = np.array([[self.index[Atom(d.base, (x, y))] for y in self.objects]
                             for x in self.objects])
            self._derived.append(derived.Closure(slots.reshape(n, n), base))
        elif isinstance(d, Conjunction):
            heads = list(itertools.product(self.objects, repeat=len(d.head.args)))
            table = derived.assignment_table(self._assignments(d, d.body, d.head.args,
                                                               d.variables, heads), self.TRUE)
            slots = np.array([self._add(Atom(d.name, h)) for h in heads], dtype=np.int64)
            distinct = np.array([len(set(h)) == len(h) for h in heads], dtype=bool)
            self._derived.append(derived.Conjunction(d.quantifier, slots, *table, distinct))
        elif isinstance(d, Count):
            heads = list(itertools.permutations(self.objects, len(d.head.args)))
            table = derived.assignment_table(self._assignments(d, d.body, d.head.args,
                                                               d.variables, heads), self.TRUE)
            slots = np.array([self._add(Atom(d.name, h)) for h in heads], dtype=np.int64)
            self._derived.append(derived.Count(slots, *table))
        elif isinstance(d, Aggregate):
            self._ground_aggregate(d)
        elif isinstance(d, Difference):
            self._ground_difference(d)
        else:
            assert isinstance(d, RewardFunction)
            variables = tuple(dict.fromkeys(v for i in d.body for v in i.variables()))
            table = derived.assignment_table(self._assignments(d, d.body, (), variables, [()]),
                                             self.TRUE)
            self._derived.append(derived.RewardFunction(self._add(Atom(d.name, ())), d.value,
                                                        *table))

    def _ground_aggregate(self, d: Aggregate) -> None:
        decl = self.signature.symbol(d.base)
        members = [(i, 1.0) for a, i in self.index.items()
                   if isinstance(a, Atom) and a.predicate == d.base]
        if decl.kind == "function" and not self.signature.is_derived(d.base):
            members = [self.value_column(f) for f in self.functions if f.predicate == d.base]
        columns = np.array([m[0] for m in members], dtype=np.int64)
        coefficients = np.array([m[1] for m in members], dtype=float)
        self._derived.append(derived.Aggregate(
            self._add(Atom(d.name, ())), d.operator, columns, coefficients,
            len(self.objects) ** decl.arity, decl.kind == "predicate"))

    def _ground_difference(self, d: Difference) -> None:
        heads = list(itertools.permutations(self.objects, len(d.head.args)))
        rows, values = [], []
        for h in heads:
            sub = dict(zip(d.head.args, h, strict=True))
            row, vals = [], []
            others = sorted((o for o in self.objects if o not in h), key=object_sort_key)
            for chosen in itertools.permutations(others, len(d.variables)):
                full = dict(sub, **dict(zip(d.variables, chosen, strict=True)))
                row.append([self.position(i.substitute(full)) for i in d.restriction])
                vals.append([self.value_column(d.minuend.substitute(full)),
                             self.value_column(d.subtrahend.substitute(full))])
            rows.append(row)
            values.append(vals)
        idx, sign, valid = derived.assignment_table(rows, self.TRUE)
        columns = np.full(valid.shape + (2,), self.TRUE, dtype=np.int64)
        coefficients = np.zeros(valid.shape + (2,))
        for k, vals in enumerate(values):
            for a, pair in enumerate(vals):
                for j, (col, coef) in enumerate(pair):
                    columns[k, a, j], coefficients[k, a, j] = col, coef
        slots = np.array([self._add(Atom(d.name, h)) for h in heads], dtype=np.int64)
        self._derived.append(derived.Difference(slots, idx, sign, valid, columns, coefficients))

    def complete(self, P: np.ndarray) -> np.ndarray:
        """Extend primitive marginals (N, n_primitive) with the constant columns and the
        derived ones: (N, n_atoms)."""
        ext = np.empty((P.shape[0], self.n_atoms))
        ext[:, :self.n_primitive] = P
        ext[:, self.TRUE], ext[:, self.FALSE] = 1.0, 0.0
        for evaluator in self._derived:
            evaluator.fill(ext)
        return ext

    # ---- rules ---------------------------------------------------------------------------

    def _ground_action(self, action: Action) -> GroundRules:
        ctx_rows, changing, support, lifted, noise = [], [], [], [], []
        levels = _Levels(self)
        rule_levels: list[list[tuple[int, int]]] = []
        for k, rule in enumerate(self.rules.rules):
            if rule.action.name != action.name or len(rule.action.args) != len(action.args):
                continue
            sub = self._bind(rule.action.args, action.args)
            if sub is None:
                continue
            items = list(rule.context) + [x for ref in rule.references for x in ref.restriction]
            free = [v for v in rule.variables() if v not in sub]
            refs = [r.variable for r in rule.references]
            own = [v for v in free if v not in refs]  # the context's free variables
            # (variables, literals, variables bound before): each reference, then the context
            stages = [([r.variable], list(r.restriction), list(sub) + refs[:j])
                      for j, r in enumerate(rule.references)]
            if own:
                stages.append((own, list(rule.context), list(sub) + refs))
            others = [o for o in self.objects if o not in sub.values()]
            for values in itertools.permutations(others, len(free)):
                full = dict(sub, **dict(zip(free, values, strict=True)))
                lits = self._context(items, full)
                if lits is None:
                    continue
                r = len(ctx_rows)
                ctx_rows.append(lits)
                lifted.append(k)
                noise.append(rule.noise)
                changing.append(any(o.changes for o in rule.outcomes))
                support.extend(self._support(rule, full, r))
                rule_levels.append([levels.own(k, j, variables, literals, before, full)
                                    for j, (variables, literals, before) in enumerate(stages)])
        R = len(ctx_rows)
        pos, neg = _literal_table(ctx_rows, self.TRUE, self.FALSE)
        s = np.array(support, dtype=float).reshape(-1, 4)
        V = max((len(x) for x in rule_levels), default=0) or 1
        rule_level = np.full((R, V), -1, dtype=np.int64)
        rule_candidate = np.full((R, V), -1, dtype=np.int64)
        for r, pairs in enumerate(rule_levels):
            for j, (level, candidate) in enumerate(pairs):
                rule_level[r, j], rule_candidate[r, j] = level, candidate
        cand_pos, cand_neg = _literal_table(levels.candidates, self.TRUE, self.FALSE)
        return GroundRules(pos, neg, np.array(changing, dtype=bool),
                           np.array(lifted, dtype=np.int64), np.array(noise, dtype=float),
                           s[:, 0].astype(np.int64), s[:, 1].astype(np.int64), s[:, 2],
                           s[:, 3], cand_pos, cand_neg,
                           np.array(levels.starts, dtype=np.int64), rule_level, rule_candidate)

    @staticmethod
    def _bind(pattern, args) -> dict | None:
        sub: dict[str, str] = {}
        for p, a in zip(pattern, args, strict=True):
            if is_variable(p):
                if sub.get(p, a) != a or (p not in sub and a in sub.values()):
                    return None
                sub[p] = a
            elif p != a:
                return None
        return sub

    def _context(self, items, sub) -> list[tuple[int, bool]] | None:
        """Context literals as (column, positive); ``None`` if a static test fails."""
        lits = []
        for item in items:
            i, positive = self.position(item.substitute(sub))
            if i == self.FALSE:
                return None
            if i != self.TRUE:
                lits.append((i, positive))
        return lits

    def _support(self, rule, sub, r) -> list[tuple]:
        """(ground rule, atom, P(set true), P(touched)) of every atom the outcomes change."""
        effects: dict[int, list[float]] = {}  # atom -> [P(set true), P(touched)]
        for outcome in rule.outcomes:
            for change in outcome.changes:
                i = self.index[change.atom.substitute(sub)]
                e = effects.setdefault(i, [0.0, 0.0])
                e[1] += outcome.probability
                if change.positive:
                    e[0] += outcome.probability
        return [(r, i, *effects[i]) for i in sorted(effects)]

    # ---- beliefs -------------------------------------------------------------------------

    def marginals(self, state: State | Mapping[Atom, float]) -> np.ndarray:
        """Primitive marginals of a state (0/1) or of a factored distribution."""
        P = np.zeros(self.n_primitive)
        items = ({a: 1.0 for a in state.atoms}.items() if isinstance(state, State)
                 else state.items())
        for atom, p in items:
            i = self.index.get(atom)
            if i is None or i >= self.n_primitive:
                if self.signature.is_derived(atom.predicate):
                    continue
                raise GroundingError(f"{atom} is not a primitive atom over the objects "
                                     f"{', '.join(self.objects)}")
            if not 0.0 <= p <= 1.0:
                raise GroundingError(f"P({atom}) = {p} is not a probability")
            P[i] = p
        return P


def static_atoms(rules: RuleSet, start: State | Mapping[Atom, float]) -> frozenset[Atom] | None:
    """The true atoms of the predicates no rule changes, if the start knows each of them
    (a state always does; atom probabilities only when every such atom is 0 or 1), else
    ``None``: the model then keeps them as variables."""
    fixed = {d.name for d in rules.signature.primitive("predicate")} - rules.changing_predicates
    if isinstance(start, State):
        return frozenset(a for a in start.atoms if a.predicate in fixed)
    values = {a: p for a, p in start.items() if a.predicate in fixed}
    if any(0.0 < p < 1.0 for p in values.values()):
        return None
    return frozenset(a for a, p in values.items() if p == 1.0)


def _literal_table(rows: list[list[tuple[int, bool]]], true: int, false: int
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Rows of (column, positive) literals as padded index arrays of the positive and the
    negative ones (padding: the always-true and the always-false column)."""
    L = max((len(c) for c in rows), default=0) or 1
    pos = np.full((len(rows), L), true, dtype=np.int64)
    neg = np.full((len(rows), L), false, dtype=np.int64)
    for r, lits in enumerate(rows):
        p = [i for i, positive in lits if positive]
        n = [i for i, positive in lits if not positive]
        pos[r, :len(p)], neg[r, :len(n)] = p, n
    return pos, neg


class _Levels:
    """The candidates of every resolution level met while grounding one action: a level is a
    rule's reference (or its context's free variables) under the objects bound before it."""

    def __init__(self, model: GroundModel) -> None:
        self.model = model
        self.candidates: list[list[tuple[int, bool]]] = []
        self.starts: list[int] = []
        self._levels: dict[tuple, tuple[int, dict[tuple, int]]] = {}

    def own(self, rule: int, stage: int, variables: list[str], literals: list,
            before: list[str], full: dict[str, str]) -> tuple[int, int]:
        """(level, candidate) of the ground rule ``full`` at one stage of its rule: the
        stage's ``variables`` resolve by ``literals`` given the variables bound ``before``."""
        prefix = tuple((v, full[v]) for v in before)
        key = (rule, stage, prefix)
        if key not in self._levels:
            bound = dict(prefix)
            used = set(bound.values())
            others = [o for o in self.model.objects if o not in used]
            members: dict[tuple, int] = {}
            start = len(self.candidates)
            for values in itertools.permutations(others, len(variables)):
                lits = self.model._context(literals,
                                           dict(bound, **dict(zip(variables, values,
                                                                  strict=True))))
                if lits is not None:  # statically false: never a candidate
                    members[values] = len(self.candidates)
                    self.candidates.append(lits)
            self.starts.append(start)
            self._levels[key] = (len(self.starts) - 1, members)
        level, members = self._levels[key]
        return level, members[tuple(full[v] for v in variables)]
