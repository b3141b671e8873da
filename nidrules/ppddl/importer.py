"""PPDDL domains and problems to NID rule sets, states and goals.

A PPDDL action becomes one NID rule per combination of its ``when`` conditions:

* **parameters** become the rule's action variables (``?from`` is ``From``); a typed parameter
  adds its type as a context literal (``location(From)``), and every type is a unary
  predicate that an object's state holds for its type and the type's ancestors;
* the **precondition**, a conjunction of literals, is the context. NID variables always denote
  distinct objects, so ``(not (= ?a ?b))`` of two parameters goes without saying, and a
  grounding that repeats an object (``move(a, a)``) is no NID action; a precondition that
  fails leaves the state unchanged (the default rule, ``1: no change``), as a simulator does
  with an action that is not applicable;
* the **effect**: conjunctions are products of independent parts, ``(probabilistic p1 e1
  ...)`` draws one branch (the missing mass changes nothing), and ``(when c e)`` applies ``e``
  where ``c`` holds. Each ``when`` condition (a conjunction of literals) splits the rule in
  disjoint cases, the condition true, or its first failing literal; each case's outcomes are
  the exact distribution of change sets, identical change sets adding up. An atom an effect
  both deletes and adds ends up true (PDDL applies deletions first).

An action without parameters is a rule of a 0-ary action (``changetire()``). A problem's
``(:goal-reward N)`` is kept for the caller (:mod:`~nidrules.ppddl.problems`); its metric,
if any, must be ``(:metric maximize (reward))``, the reward that reaching the goal earns.

What NID rules cannot say is refused at the place it was written: ``or``, ``imply``,
``exists`` and ``forall`` in preconditions and conditions, ``forall`` and ``oneof`` effects,
numeric fluents, derived predicates, equalities other than two distinct parameters, other
metrics; so is a variable that is no parameter of its action (PDDL has no free variables;
NID would read it as a deictic reference).
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable

from pddl.action import Action as PddlAction
from pddl.core import Domain, Problem
from pddl.logic.base import And, Not, OneOf, Or, QuantifiedCondition
from pddl.logic.effects import When
from pddl.logic.functions import Metric, NumericFunction
from pddl.logic.predicates import EqualTo, Predicate
from pddl.logic.terms import Constant, Variable

from ..goals import Goal
from ..logic import Action, Atom, Literal, State, is_variable
from ..rules import InvalidRule, Outcome, Rule, RuleSet
from ..signature import Declaration, Signature
from .names import nid_name, nid_variable
from .parsing import Probabilistic, Read

OBJECT = "object"


class _Domain:
    """The symbols of a parsed domain: predicates, types and their ancestors, constants, and
    pddlgym's action predicates where the domain names them."""

    def __init__(self, read: Read) -> None:
        self.read = read
        domain: Domain = read.value
        if domain.functions:
            raise read.error(next(iter(domain.functions)), "numeric fluents have no NID form")
        if domain.derived_predicates:
            first = next(iter(domain.derived_predicates))
            raise read.error(first, "derived predicates are not read from PPDDL yet; write "
                                    "them as NID derived predicates")
        predicates = sorted(domain.predicates, key=read.reader.where)
        arity = {nid_name(p.name): p.arity for p in predicates}
        self.action_predicates = self._action_predicates(arity)
        self._typed = {nid_name(p.name): tuple(nid_name(min(term.type_tags))
                                               if term.type_tags else None for term in p.terms)
                       for p in predicates if nid_name(p.name) in self.action_predicates}
        kinds: dict[str, str] = {}  # each NID name, and what in the file it names
        decls = []
        for p in predicates:
            name = nid_name(p.name)
            kind = "action" if name in self.action_predicates else "predicate"
            decls.append(Declaration(name, p.arity, kind))
            kinds.setdefault(name, f"the {kind} predicate {p.name}")
        if not read.actions:
            for a in self.actions():
                decls.append(Declaration(nid_name(a.name), len(a.parameters), "action"))
                kinds.setdefault(nid_name(a.name), f"the action {a.name}")
        self.parents = {nid_name(t): (nid_name(p) if p else None)
                        for t, p in (domain.types or {}).items()}
        self.type_predicate = {t: self._type_predicate(t, kinds) for t in self.parents
                               if t != OBJECT}
        decls += [Declaration(name, 1) for name in self.type_predicate.values()]
        by_name: dict[str, Declaration] = {}
        for d in decls:
            if d.name in by_name:
                raise read.error(domain, f"two symbols are both called {d.name} in NID "
                                         f"({kinds[d.name]}, and another whose name differs "
                                         "only by '-' and '_')")
            by_name[d.name] = d
        self.signature = Signature(by_name)
        self.constants = {nid_name(c.name): self.types_of(c) for c in domain.constants}

    def _action_predicates(self, arity: dict[str, int]) -> frozenset[str]:
        """pddlgym's action predicates (``; (:actions ...)``), each a declared predicate."""
        named = self.read.actions
        if named is None:
            return frozenset()
        unknown = [n for n in named.names if nid_name(n) not in arity]
        if unknown:
            raise self.read.error_at(named.where, f"(:actions ...) names {unknown[0]}, which "
                                                  "is no predicate of the domain")
        return frozenset(nid_name(n) for n in named.names)

    @staticmethod
    def _type_predicate(type_name: str, kinds: dict[str, str]) -> str:
        """The unary predicate of a type: its own name, or ``<type>_type`` where a predicate
        or action is called like the type (pddlgym's easygripper has a type and a predicate
        ``room``: the two may hold of different objects, so they stay apart)."""
        if type_name not in kinds:
            return type_name
        kinds[f"{type_name}_type"] = f"the type {type_name}'s predicate"
        return f"{type_name}_type"

    def action_types(self) -> dict[str, tuple[str | None, ...]]:
        """Each NID action's argument types' predicates (None: untyped), as the domain
        declares them: pddlgym's action predicates', or the operators' parameters'."""
        if self.action_predicates:
            return {n: tuple(self.type_predicate.get(t) if t else None for t in types)
                    for n, types in self._typed.items()}
        return {nid_name(a.name): tuple(next(iter(self.types_of(v)), None)
                                        for v in a.parameters) for a in self.actions()}

    def actions(self) -> list[PddlAction]:
        return sorted(self.read.value.actions, key=self.read.reader.where)

    def ancestors(self, type_name: str) -> list[str]:
        """The unary predicates of a type and of its ancestors, the type's own first."""
        out = []
        while type_name is not None and type_name != OBJECT and type_name not in out:
            out.append(type_name)
            type_name = self.parents.get(type_name)
        return [self.type_predicate.get(t, t) for t in out]

    def types_of(self, term: Variable | Constant) -> list[str]:
        tags = sorted(nid_name(t) for t in term.type_tags)
        if len(tags) > 1:
            raise self.read.error(term, f"{term}: 'either' types have no NID form")
        return self.ancestors(tags[0]) if tags else []


def _term(term) -> str:
    return nid_variable(term.name) if isinstance(term, Variable) else nid_name(term.name)


def _atom(p: Predicate) -> Atom:
    return Atom(nid_name(p.name), tuple(_term(t) for t in p.terms))


def _conjuncts(formula) -> list:
    if isinstance(formula, And):
        return [x for op in formula.operands for x in _conjuncts(op)]
    if isinstance(formula, Or) and not formula.operands:  # pddl's empty precondition '()'
        return []
    return [formula]


def _literals(read: Read, formula, where: str) -> list[Literal]:
    """A conjunction of literals; two parameters' inequality is implied and dropped."""
    out = []
    for part in _conjuncts(formula):
        if isinstance(part, Predicate):
            out.append(Literal(_atom(part)))
        elif isinstance(part, Not) and isinstance(part.argument, Predicate):
            out.append(Literal(_atom(part.argument), False))
        elif (isinstance(part, Not) and isinstance(part.argument, EqualTo)
              and all(isinstance(t, Variable) for t in (part.argument.left,
                                                        part.argument.right))):
            continue  # NID variables always denote distinct objects
        else:
            raise read.error(part, f"{part}: {_construct(part)} has no NID form; a {where} "
                                   "maps to NID only as a conjunction of literals")
    return out


def _construct(part) -> str:
    """What a formula that is no literal is, in the words of a refusal."""
    inner = part.argument if isinstance(part, Not) else part
    if isinstance(inner, EqualTo):
        return "an equality with a constant (NID variables are distinct from each other only)"
    symbol = getattr(inner, "SYMBOL", None)  # forall, exists
    kind = (str(getattr(symbol, "value", symbol)) if isinstance(inner, QuantifiedCondition)
            else type(inner).__name__.lower())
    return f"'{kind}'" if inner is part else f"a negated '{kind}'"


def _conditions(read: Read, effect) -> list[tuple[Literal, ...]]:
    """Every ``when`` condition in an effect, each once, in the order written."""
    if isinstance(effect, And):
        found = [c for op in effect.operands for c in _conditions(read, op)]
    elif isinstance(effect, Probabilistic):
        found = [c for e in effect for c in _conditions(read, e)]
    elif isinstance(effect, When):
        found = [tuple(_literals(read, effect.condition, "'when' condition")),
                 *_conditions(read, effect.effect)]
    elif isinstance(effect, Predicate) or (isinstance(effect, Not)
                                           and isinstance(effect.argument, Predicate)):
        found = []
    else:
        what = "a 'oneof' effect has no probabilities" if isinstance(effect, OneOf) else (
            f"{effect}: this effect has no NID form (forall and numeric effects change "
            "more than an outcome's fixed literals)")
        raise read.error(effect, what)
    return list(dict.fromkeys(found))


Changes = frozenset[Literal]


def _combine(parts: Iterable[Changes]) -> Changes:
    """Change sets applied together; an atom both deleted and added ends up true."""
    merged = frozenset().union(*parts)
    added = {c.atom for c in merged if c.positive}
    return frozenset(c for c in merged if c.positive or c.atom not in added)


def _distribution(read: Read, effect, holds: dict[tuple[Literal, ...], bool]
                  ) -> dict[Changes, float]:
    """The exact distribution of change sets of an effect, the conditions decided."""
    if isinstance(effect, Predicate):
        return {frozenset({Literal(_atom(effect))}): 1.0}
    if isinstance(effect, Not):
        return {frozenset({Literal(_atom(effect.argument), False)}): 1.0}
    if isinstance(effect, When):
        condition = tuple(_literals(read, effect.condition, "'when' condition"))
        return _distribution(read, effect.effect, holds) if holds[condition] else {frozenset(): 1.0}
    if isinstance(effect, Probabilistic):
        out: dict[Changes, float] = {frozenset(): 1.0 - sum(p for p, _ in effect.branches)}
        for p, branch in effect.branches:
            for changes, q in _distribution(read, branch, holds).items():
                out[changes] = out.get(changes, 0.0) + p * q
        return out
    out = {frozenset(): 1.0}
    for op in effect.operands:  # And: independent parts
        part = _distribution(read, op, holds)
        product: dict[Changes, float] = {}
        for (a, p), (b, q) in itertools.product(out.items(), part.items()):
            key = _combine((a, b))
            product[key] = product.get(key, 0.0) + p * q
        out = product
    return out


def _cases(conditions: list[tuple[Literal, ...]]):
    """Disjoint cases of the conditions: (literals that hold, which conditions hold)."""
    options = []
    for c in conditions:
        fail = [(tuple(c[:i]) + (c[i].negate(),), False) for i in range(len(c))]
        options.append([(c, True), *fail])
    for combination in itertools.product(*options):
        literals = tuple(dict.fromkeys(lit for lits, _ in combination for lit in lits))
        atoms = {}
        if any(atoms.setdefault(lit.atom, lit.positive) != lit.positive for lit in literals):
            continue  # contradictory case
        yield literals, dict(zip(conditions, (h for _, h in combination), strict=True))


def _free_variable(read: Read, action: PddlAction, formula) -> None:
    """Refuse an atom of a precondition or effect (the forms the rules allow: quantifiers
    are refused before) with a variable that is no parameter of the action."""
    parameters = {v.name for v in action.parameters}
    if isinstance(formula, Predicate | EqualTo):
        terms = formula.terms if isinstance(formula, Predicate) else (formula.left,
                                                                      formula.right)
        free = [t for t in terms if isinstance(t, Variable) and t.name not in parameters]
        if free:
            raise read.error(formula, f"action {action.name}: ?{free[0].name} is no "
                                      "parameter of the action")
    elif isinstance(formula, And | Or):
        for op in formula.operands:
            _free_variable(read, action, op)
    elif isinstance(formula, Not):
        _free_variable(read, action, formula.argument)
    elif isinstance(formula, When):
        _free_variable(read, action, formula.condition)
        _free_variable(read, action, formula.effect)
    elif isinstance(formula, Probabilistic):
        for effect in formula:
            _free_variable(read, action, effect)


def _nid_action(symbols: _Domain, action: PddlAction, pre: list[Literal]
                ) -> tuple[Action, list[Literal]]:
    """The NID action of a PDDL action, and the rest of its precondition.

    An action is its own NID action, its parameters the action's arguments; in a domain
    with pddlgym's action predicates, an operator is a rule of the action its precondition's
    one action literal names (``pickup(X)`` for ``pick-up``), with that literal's arguments,
    its other parameters deictic references."""
    if not symbols.action_predicates:
        return Action(nid_name(action.name), tuple(nid_variable(v.name)
                                                   for v in action.parameters)), pre
    found = [lit for lit in pre if lit.atom.predicate in symbols.action_predicates]
    named = ", ".join(sorted(symbols.action_predicates))
    if len(found) != 1 or not found[0].positive:
        what = ("no action literal" if not found else "two action literals" if len(found) > 1
                else f"the action literal {found[0]} negated")
        raise symbols.read.error(action, f"operator {action.name}: its precondition has {what}; "
                                         f"the domain's (:actions ...) are {named}, and an "
                                         "operator's precondition holds one of them")
    atom = found[0].atom
    if any(not is_variable(term) for term in atom.args):
        raise symbols.read.error(action, f"operator {action.name}: the action literal {atom} "
                                         "has a constant; a NID action's arguments are "
                                         "variables")
    return Action(atom.predicate, atom.args), [lit for lit in pre if lit is not found[0]]


def _rules(symbols: _Domain, action: PddlAction) -> list[Rule]:
    read = symbols.read
    for part in (action.precondition, action.effect):
        _free_variable(read, action, part)
    typing = [Literal(Atom(t, (nid_variable(v.name),))) for v in action.parameters
              for t in symbols.types_of(v)[:1]]
    nid_action, pre = _nid_action(symbols, action,
                                  _literals(read, action.precondition, "precondition"))
    pre = typing + pre
    effect = action.effect if action.effect is not None else And()
    rules = []
    for case, holds in _cases(_conditions(read, effect)):
        context = list(dict.fromkeys(pre))
        if any(lit.negate() in context for lit in case):
            continue  # the precondition rules this case out
        context += [lit for lit in case if lit not in context]
        dist = _distribution(read, effect, holds)
        outcomes = tuple(Outcome(p, tuple(sorted(ch, key=lambda c: (not c.positive, c))))
                         for ch, p in dist.items() if p > 0.0)
        try:
            rules.append(Rule(nid_action, tuple(context), outcomes))
        except InvalidRule as e:  # e.g. a variable that is no parameter
            raise read.error(action, f"action {action.name}: {e}") from None
    return rules


def import_domain(read: Read) -> tuple[RuleSet, _Domain]:
    """The rules of a parsed domain, and its symbols (for reading a problem of it)."""
    symbols = _Domain(read)
    rules = [r for a in symbols.actions() for r in _rules(symbols, a)]
    return RuleSet(tuple(rules), Rule.default(), symbols.signature), symbols


def _check_metric(read: Read) -> None:
    """Only ``(:metric maximize (reward))``: the goal reward is what NID planners earn."""
    metric = read.value.metric
    if metric is None:
        return
    expression = metric.expression
    if (metric.optimization != Metric.MAXIMIZE or not isinstance(expression, NumericFunction)
            or expression.name != "reward" or expression.terms):
        raise read.error_at(read.part("metric"), f"(:metric {metric}) has no NID form; the "
                                                 "one that has is (:metric maximize (reward)): "
                                                 "the reward of reaching the goal")


def import_problem(read: Read, symbols: _Domain) -> tuple[State, Goal]:
    """A problem's initial state (objects with their types' atoms) and its goal."""
    problem: Problem = read.value
    types = dict(symbols.constants)
    types.update({nid_name(o.name): symbols.types_of(o) for o in problem.objects})
    atoms = {Atom(t, (o,)) for o, ts in types.items() for t in ts}
    for fact in problem.init:
        if isinstance(fact, Predicate):
            if nid_name(fact.name) not in symbols.action_predicates:  # pddlgym's: no state
                atoms.add(_atom(fact))
        elif not isinstance(fact, Not):  # closed world: a negative fact says nothing new
            raise read.error(fact, f"{fact}: numeric fluents have no NID form")
    state = State(atoms, objects=types)
    _check_metric(read)
    goal = problem.goal
    if isinstance(goal, Or) and goal.operands:
        items = [x for op in goal.operands for x in _literals(read, op, "disjunctive goal")]
        return state, Goal(tuple(items), "any")
    return state, Goal(tuple(_literals(read, goal, "goal")))
