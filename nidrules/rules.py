"""Noisy indeterministic deictic (NID) rules and rule sets with their exact semantics.

A rule (thesis Eq. 5.1; Pasula, Zettlemoyer & Kaelbling 2007) is

    action(X..) : {Y : restriction} ...   context   ->  p_1 : outcome_1 ... p_noise : noise

* The action's variables bind to the action's objects; distinct variables denote distinct
  objects, here and everywhere else.
* Each explicit deictic reference ``{Y : restriction}`` must resolve, in order, to exactly one
  object, or the rule does not apply.
* Variables of the context that are neither action arguments nor explicit references are
  deictic references too (as in libPRADA's files): the context must then hold for exactly one
  assignment of them.
* A rule set covers (s, a) by the unique rule that applies; when none or several apply, the
  default rule (no change or noise) covers it.
* P(s' | s, a) = sum of the probabilities of the outcomes that turn s into s' (overlapping
  outcomes add up) + p_noise * p_min, with p_min the noise outcome's probability of any one
  state (Pasula et al. 2007, Sec. 4).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from .logic import Action, Atom, Comparison, ContextItem, Literal, State, is_variable
from .query import Query, StateView
from .signature import Signature

PROBABILITY_TOLERANCE = 1e-6
DEFAULT_P_MIN = 1e-10
DEFAULT_ACTION = "default"


class RuleProblem(NamedTuple):
    """A reason a rule is invalid; ``where`` locates it (e.g. ``("outcome", 1, "change", 0)``)."""

    message: str
    where: tuple = ()


class InvalidRule(ValueError):
    """Raised when a rule or rule set built in code breaks the rules of the language."""

    def __init__(self, problems: Sequence[RuleProblem], what: str = "rule") -> None:
        self.problems = list(problems)
        super().__init__(f"invalid {what}: " + "; ".join(p.message for p in self.problems))


@dataclass(frozen=True)
class Outcome:
    """A conjunction of changes with its probability; no changes means "no change"."""

    probability: float
    changes: tuple[Literal, ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "probability", float(self.probability))
        object.__setattr__(self, "changes", tuple(self.changes))


@dataclass(frozen=True)
class DeicticReference:
    """``{variable : restriction}``: the unique object satisfying the restriction."""

    variable: str
    restriction: tuple[ContextItem, ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "restriction", tuple(self.restriction))


@dataclass(frozen=True)
class Rule:
    """One NID rule. ``noise`` is the probability of the noise outcome.

    The default rule has the action ``default()``, no context and only the "no change"
    outcome besides noise.
    """

    action: Action
    context: tuple[ContextItem, ...] = ()
    outcomes: tuple[Outcome, ...] = ()
    noise: float = 0.0
    references: tuple[DeicticReference, ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "action", Action(self.action.name, tuple(self.action.args)))
        object.__setattr__(self, "context", tuple(self.context))
        object.__setattr__(self, "outcomes", tuple(self.outcomes))
        object.__setattr__(self, "noise", float(self.noise))
        object.__setattr__(self, "references", tuple(self.references))
        problems = rule_problems(self)
        if problems:
            raise InvalidRule(problems)

    @classmethod
    def default(cls, no_change: float = 1.0, noise: float | None = None) -> Rule:
        """The default rule: "no change" with ``no_change``, noise with the rest."""
        noise = 1.0 - no_change if noise is None else noise
        outcomes = (Outcome(no_change),) if no_change > 0 else ()
        return cls(Action(DEFAULT_ACTION), (), outcomes, noise)

    @property
    def is_default(self) -> bool:
        return self.action.name == DEFAULT_ACTION

    def variables(self) -> list[str]:
        """Every variable of the rule, in order of first binding."""
        seen: list[str] = []
        items: list[Iterable[str]] = [self.action.args]
        items += [(r.variable,) for r in self.references]
        items += [i.variables() for i in self.context]
        for group in items:
            for v in group:
                if is_variable(v) and v not in seen:
                    seen.append(v)
        return seen

    def size(self) -> int:
        """Literals in context and outcomes: Pasula et al.'s complexity penalty PEN(r)."""
        return (
            len(self.context)
            + sum(len(r.restriction) for r in self.references)
            + sum(len(o.changes) for o in self.outcomes)
        )


def rule_problems(rule: Rule) -> list[RuleProblem]:
    """Everything wrong with a rule that needs no signature to see."""
    problems: list[RuleProblem] = []
    if rule.is_default:
        if rule.action.args or rule.context or rule.references:
            problems.append(RuleProblem("the default rule takes no arguments, references or "
                                        "context", ("action",)))
        for i, o in enumerate(rule.outcomes):
            if o.changes:
                problems.append(RuleProblem("the default rule's outcomes can only be 'no change' "
                                            "and 'noise'", ("outcome", i)))
    bound = {a for a in rule.action.args if is_variable(a)}
    for i, ref in enumerate(rule.references):
        v = ref.variable
        if not is_variable(v):
            problems.append(RuleProblem(f"deictic reference {v} must be a variable "
                                        "(upper-case initial)", ("reference", i)))
        elif v in bound:
            problems.append(RuleProblem(f"deictic reference {v} is already bound",
                                        ("reference", i)))
        for j, item in enumerate(ref.restriction):
            unbound = [w for w in item.variables() if w not in bound and w != v]
            if unbound:
                problems.append(RuleProblem(
                    f"restriction of {v} uses {', '.join(unbound)}, which is bound neither by the "
                    "action nor by an earlier reference", ("reference", i, "restriction", j)))
        if not any(v in item.variables() for item in ref.restriction):
            problems.append(RuleProblem(f"the restriction of {v} does not mention {v}",
                                        ("reference", i)))
        bound.add(v)
    bound |= {w for item in rule.context for w in item.variables()}
    for i, outcome in enumerate(rule.outcomes):
        if not 0.0 <= outcome.probability <= 1.0:
            problems.append(RuleProblem(f"probability {outcome.probability:g} is outside [0, 1]",
                                        ("outcome", i, "probability")))
        seen: dict[Atom, tuple[bool, int]] = {}
        for j, change in enumerate(outcome.changes):
            if not isinstance(change, Literal):
                problems.append(RuleProblem("outcomes change atoms, not function values",
                                            ("outcome", i, "change", j)))
                continue
            unbound = [w for w in change.variables() if w not in bound]
            if unbound:
                problems.append(RuleProblem(
                    f"outcome uses {', '.join(unbound)}, which the action, the deictic references "
                    "and the context do not bind", ("outcome", i, "change", j)))
            if change.atom in seen and seen[change.atom][0] != change.positive:
                problems.append(RuleProblem(f"contradictory outcome: {change.atom} is both made "
                                            "true and made false", ("outcome", i, "change", j)))
            seen[change.atom] = (change.positive, j)
    if not 0.0 <= rule.noise <= 1.0:
        problems.append(RuleProblem(f"noise probability {rule.noise:g} is outside [0, 1]",
                                    ("noise",)))
    total = sum(o.probability for o in rule.outcomes) + rule.noise
    if abs(total - 1.0) > PROBABILITY_TOLERANCE:
        problems.append(RuleProblem(f"outcome probabilities sum to {total:.10g}, not 1 "
                                    f"(tolerance {PROBABILITY_TOLERANCE:g})", ("probabilities",)))
    return problems


def signature_problems(rule: Rule, signature: Signature) -> list[RuleProblem]:
    """Undeclared symbols, arity mismatches and changes of derived symbols or functions."""
    problems: list[RuleProblem] = []

    def check(name: str, arity: int, kind: str, where: tuple) -> None:
        decl = signature.symbol(name)
        if decl is None:
            problems.append(RuleProblem(f"undeclared {kind} {name}", where))
        elif decl.kind != kind:
            problems.append(RuleProblem(f"{name} is declared as a {decl.kind}, used as a {kind}",
                                        where))
        elif decl.arity != arity:
            problems.append(RuleProblem(f"{name} takes {decl.arity} argument"
                                        f"{'' if decl.arity == 1 else 's'}, given {arity}", where))

    def check_item(item: ContextItem, where: tuple) -> None:
        if isinstance(item, Comparison):
            check(item.function.predicate, len(item.function.args), "function", where)
        else:
            check(item.atom.predicate, len(item.atom.args), "predicate", where)

    if not rule.is_default:
        check(rule.action.name, len(rule.action.args), "action", ("action",))
    for i, ref in enumerate(rule.references):
        for j, item in enumerate(ref.restriction):
            check_item(item, ("reference", i, "restriction", j))
    for j, item in enumerate(rule.context):
        check_item(item, ("context", j))
    for i, outcome in enumerate(rule.outcomes):
        for j, change in enumerate(outcome.changes):
            where = ("outcome", i, "change", j)
            n = len(problems)
            check_item(change, where)
            if len(problems) == n and signature.is_derived(change.atom.predicate):
                problems.append(RuleProblem(f"{change.atom.predicate} is derived; outcomes can "
                                            "only change primitive predicates", where))
    return problems


class Coverage(NamedTuple):
    """The rule that covers (s, a) and the substitution of its variables."""

    rule: Rule
    substitution: dict[str, str]


@dataclass(frozen=True)
class SuccessorDistribution:
    """The exact distribution over successor states; ``noise`` is the mass of unknown states."""

    rule: Rule
    substitution: dict[str, str]
    outcomes: tuple[tuple[State, float], ...]
    noise: float

    def probability(self, state: State) -> float:
        return sum(p for s, p in self.outcomes if s == state)


NoiseModel = Callable[[State, np.random.Generator, "RuleSet"], State]


def flip_one_atom(state: State, rng: np.random.Generator, rules: RuleSet) -> State:
    """Noise as a random perturbation: flip one uniformly drawn ground atom of a primitive
    predicate that some rule outcome changes (static predicates, such as an object's type,
    stay as they are)."""
    objects = state.sorted_objects()
    changing = rules.changing_predicates
    preds = [d for d in rules.signature.primitive("predicate")
             if d.arity <= len(objects) and d.name in changing]
    if not preds:
        return state
    decl = preds[int(rng.integers(len(preds)))]
    args = tuple(objects[i] for i in rng.permutation(len(objects))[: decl.arity])
    atom = Atom(decl.name, args)
    return state.replace_atoms(state.atoms ^ {atom})


def keep_state(state: State, rng: np.random.Generator, rules: RuleSet) -> State:
    """Noise that leaves the state as it is."""
    return state


class _Compiled:
    """A rule prepared for matching: queries for references and context, outcome templates."""

    __slots__ = ("rule", "pattern", "references", "context", "required", "templates")

    def __init__(self, rule: Rule) -> None:
        self.rule = rule
        self.pattern = rule.action.args
        known = {a for a in self.pattern if is_variable(a)}
        self.references = []
        for ref in rule.references:
            self.references.append((ref.variable, Query(ref.restriction, known)))
            known = known | {ref.variable}
        self.context = Query(rule.context, known)
        self.required = {
            i.atom.predicate
            for i in rule.context + tuple(x for r in rule.references for x in r.restriction)
            if isinstance(i, Literal) and i.positive
        }
        self.templates = [
            (o.probability,
             tuple((c.atom.predicate, c.atom.args) for c in o.changes if c.positive),
             tuple((c.atom.predicate, c.atom.args) for c in o.changes if not c.positive))
            for o in rule.outcomes
        ]

    def match(self, action: Action, view: StateView) -> dict[str, str] | None:
        pattern = self.pattern
        if len(pattern) != len(action.args):
            return None
        sub: dict[str, str] = {}
        for p, a in zip(pattern, action.args, strict=True):
            if is_variable(p):
                if p in sub:
                    if sub[p] != a:
                        return None
                elif a in sub.values():
                    return None
                else:
                    sub[p] = a
            elif p != a:
                return None
        for _variable, query in self.references:
            found = query.solutions(sub, view, limit=2)
            if len(found) != 1:
                return None
            sub = found[0]
        found = self.context.solutions(sub, view, limit=2)
        return found[0] if len(found) == 1 else None

    def ground(self, sub: dict[str, str]):
        """Per outcome: (probability, atoms made true, atoms made false) under ``sub``."""
        get = sub.get
        new = tuple.__new__
        return [
            (p,
             frozenset([new(Atom, (q, tuple([get(a, a) for a in args]))) for q, args in adds]),
             frozenset([new(Atom, (q, tuple([get(a, a) for a in args]))) for q, args in dels]))
            for p, adds, dels in self.templates
        ]


@dataclass(frozen=True, eq=False)
class RuleSet:
    """Rules, one default rule and the signature they speak in.

    Rules are indexed by action name, and a rule whose context needs a predicate that has no
    true atom in the state is skipped without matching, so cost does not grow with rules that
    cannot apply.
    """

    rules: tuple[Rule, ...] = ()
    default: Rule = field(default_factory=Rule.default)
    signature: Signature = field(default_factory=Signature)

    def __post_init__(self) -> None:
        object.__setattr__(self, "rules", tuple(self.rules))
        if not self.default.is_default:
            raise InvalidRule([RuleProblem("the default rule must have the action default()")],
                              "rule set")
        by_action: dict[str, list[_Compiled]] = {}
        for rule in self.rules:
            if rule.is_default:
                raise InvalidRule([RuleProblem("a rule set has exactly one default rule")],
                                  "rule set")
            by_action.setdefault(rule.action.name, []).append(_Compiled(rule))
        object.__setattr__(self, "_by_action", by_action)
        object.__setattr__(self, "_default", _Compiled(self.default))
        used = {i.atom.predicate if isinstance(i, Literal) else i.function.predicate
                for r in self.rules
                for i in r.context + tuple(x for ref in r.references for x in ref.restriction)}
        # coverage computes only the derived symbols the rules look at
        object.__setattr__(self, "_needed", self.signature.needed(used))
        object.__setattr__(self, "changing_predicates", frozenset(
            c.atom.predicate for r in (*self.rules, self.default) for o in r.outcomes
            for c in o.changes))  # the predicates some outcome changes; the others are static

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, RuleSet):
            return NotImplemented
        return (self.rules, self.default, self.signature) == (
            other.rules, other.default, other.signature)

    def __hash__(self) -> int:
        return hash((self.rules, self.default, self.signature))

    def __len__(self) -> int:
        return len(self.rules)

    def __iter__(self):
        return iter(self.rules)

    # ---- semantics -----------------------------------------------------------------------

    def _cover(self, state: State, action: Action) -> tuple[_Compiled, dict[str, str]]:
        view = self.signature.view(state, self._needed)
        index = view.index
        found = None
        for compiled in self._by_action.get(action.name, ()):
            if not all(p in index for p in compiled.required):
                continue
            sub = compiled.match(action, view)
            if sub is not None:
                if found is not None:
                    return self._default, {}
                found = (compiled, sub)
        return found if found is not None else (self._default, {})

    def covering(self, state: State, action: Action) -> Coverage:
        """The rule covering (state, action) (the default rule when no rule covers uniquely)."""
        compiled, sub = self._cover(state, action)
        return Coverage(compiled.rule, sub)

    def successors(self, state: State, action: Action) -> SuccessorDistribution:
        """The exact successor distribution; outcomes leading to the same state add up."""
        compiled, sub = self._cover(state, action)
        merged: dict[frozenset, float] = {}
        for p, adds, dels in compiled.ground(sub):
            atoms = (state.atoms - dels) | adds
            merged[atoms] = merged.get(atoms, 0.0) + p
        outcomes = tuple((state.replace_atoms(a) if a != state.atoms else state, p)
                         for a, p in merged.items())
        return SuccessorDistribution(compiled.rule, sub, outcomes, compiled.rule.noise)

    def likelihood(
        self,
        state: State,
        action: Action,
        next_state: State,
        p_min: float = DEFAULT_P_MIN,
        p_min_default: float | None = None,
    ) -> float:
        """P(next_state | state, action) with the noise outcome's p_min (Pasula et al.).

        ``p_min_default`` is the default rule's p_min (libPRADA uses a smaller one); it
        defaults to ``p_min``.
        """
        compiled, sub = self._cover(state, action)
        rule = compiled.rule
        pm = p_min if not rule.is_default or p_min_default is None else p_min_default
        total = rule.noise * pm
        if next_state.functions != state.functions or next_state.objects != state.objects:
            return total
        before, after = state.atoms, next_state.atoms
        added = after - before
        deleted = before - after
        for p, adds, dels in compiled.ground(sub):
            if (added <= adds and deleted <= dels and adds <= after
                    and dels.isdisjoint(after)):
                total += p
        return total

    def sample(
        self,
        state: State,
        action: Action,
        rng: np.random.Generator,
        noise: NoiseModel = flip_one_atom,
    ) -> State:
        """Draw a successor; the noise outcome is drawn from ``noise`` (default: flip an atom)."""
        compiled, sub = self._cover(state, action)
        u = rng.random()
        acc = 0.0
        for p, adds, dels in compiled.ground(sub):
            acc += p
            if u < acc:
                atoms = (state.atoms - dels) | adds
                return state if atoms == state.atoms else state.replace_atoms(atoms)
        if compiled.rule.noise > 0.0:
            return noise(state, rng, self)
        return state

    def ground_actions(self, objects: State | Iterable[str]) -> list[Action]:
        """Every ground action over a state's (or the given) objects, distinct arguments; the
        actions are the signature's, or else those the rules name."""
        actions = self.signature.primitive("action") or [
            _Decl(name, len(group[0].pattern)) for name, group in self._by_action.items()
        ]
        names = objects.objects if isinstance(objects, State) else objects
        return self.signature.ground_actions(names, actions)


class _Decl(NamedTuple):
    name: str
    arity: int
