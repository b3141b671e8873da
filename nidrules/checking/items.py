"""Item checking: rules, the facts of states, actions and goals, against a resolved signature.

Rules speak of variables; states, actions and goals name objects, of the universe when one
is given (:data:`~nidrules.checking.terms.Universe`): each check that builds ground atoms
takes it as an argument. A rule's own problems (:func:`nidrules.rules.rule_problems`) are
reported at the place of the rule they concern.
"""

from __future__ import annotations

from cliargs import Diagnostic, SourceText

from ..goals import AnyGoal, AvoidGoal, Goal, MaximizeGoal
from ..logic import Action, Literal, State
from ..rules import DeicticReference as Reference
from ..rules import Outcome, Rule, RuleProblem, rule_problems, signature_problems
from ..signature import Signature
from ..syntax import Loc, Pos, RawItem, RawRule
from .report import Report
from .terms import (
    Universe,
    atom,
    check_item_symbols,
    check_symbol,
    context_item,
    number,
    term,
)

Places = dict[tuple, Pos]  # where each part of a rule was written (keys as RuleProblem.where)


def rule(report: Report, raw: RawRule, signature: Signature
         ) -> tuple[Rule | None, tuple | None]:
    """The rule (``None`` if invalid) and the key that tells duplicates apart."""
    where: Places = {("action",): raw.action.pos}
    n = report.count
    name, arg_locs = raw.action.value
    args = tuple(a.value for a in arg_locs)
    for a in arg_locs:
        term(report, a)
    references = []
    for i, (var, restriction_locs) in enumerate(raw.references):
        where[("reference", i)] = var.pos
        restriction = []
        for j, loc in enumerate(restriction_locs):
            where[("reference", i, "restriction", j)] = loc.pos
            restriction.append(context_item(report, loc))
        references.append(Reference(var.value, tuple(restriction)))
    context = []
    for j, loc in enumerate(raw.context):
        where[("context", j)] = loc.pos
        context.append(context_item(report, loc))
    outcomes, noise = _outcomes(report, raw, where)
    if report.count != n or any(
        c is None for c in context
        + [x for r in references for x in r.restriction]
        + [x for o in outcomes for x in o.changes]
    ):
        return None, None
    key = (Action(name, args), tuple(references), frozenset(context))
    unchecked = _unchecked_rule(Action(name, args), tuple(context), tuple(outcomes), noise,
                                tuple(references))
    problems = rule_problems(unchecked) + signature_problems(unchecked, signature)
    for problem in problems:
        report.error(_locate(problem, where, raw.pos), problem.message)
    if problems:
        return None, key
    return Rule(unchecked.action, unchecked.context, unchecked.outcomes, unchecked.noise,
                unchecked.references), key


def _outcomes(report: Report, raw: RawRule, where: Places) -> tuple[list[Outcome], float]:
    """A rule's outcomes and its noise probability, with the places of their parts."""
    outcomes, noise = [], 0.0
    noise_seen = False
    for prob_loc, body in raw.outcomes:
        p = number(report, prob_loc)
        if p is None:
            continue
        if body == "noise":
            if noise_seen:
                report.error(prob_loc.pos, "a rule has one noise outcome")
            noise_seen = True
            noise += p
            where[("noise",)] = prob_loc.pos
            continue
        k = len(outcomes)
        where[("outcome", k)] = prob_loc.pos
        where[("outcome", k, "probability")] = prob_loc.pos
        changes = []
        if isinstance(body, list):
            for j, loc in enumerate(body):
                where[("outcome", k, "change", j)] = loc.pos
                changes.append(context_item(report, loc))
        outcomes.append(Outcome(p, tuple(changes)))
    if raw.outcomes:
        where[("probabilities",)] = raw.outcomes[0][0].pos
    return outcomes, noise


def facts(report: Report, written: list[Loc], signature: Signature, universe: Universe):
    """(atoms, function values) of a state's facts, or ``None`` if one is wrong."""
    atoms, functions = [], {}
    ok = True
    for fact in written:
        v = fact.value
        ground = atom(report, v[1], ground=True, universe=universe)
        if ground is None:
            ok = False
            continue
        kind = "predicate" if v[0] == "atom" else "function"
        if not check_symbol(report, signature, ground.predicate, len(ground.args), kind,
                            v[1].pos):
            ok = False
            continue
        if signature.is_derived(ground.predicate):
            report.error(v[1].pos, f"{ground.predicate} is derived: it is computed, not given")
            ok = False
        elif kind == "predicate":
            atoms.append(ground)
        else:
            value = number(report, v[2])
            if ground in functions and functions[ground] != value:
                report.error(v[1].pos, f"{ground} is given two values")
                ok = False
            functions[ground] = value
    return (atoms, functions) if ok else None


def action(report: Report, loc: Loc, signature: Signature, universe: Universe,
           actions_declared: bool) -> Action | None:
    """A ground action; its symbol is checked when actions are declared."""
    ground = atom(report, loc, ground=True, universe=universe)
    if ground is None:
        return None
    if (actions_declared or signature.primitive("action")) and not check_symbol(
            report, signature, ground.predicate, len(ground.args), "action", loc.pos):
        return None
    return Action(ground.predicate, ground.args)


def check_action(src: SourceText, loc: Loc, signature: Signature | None,
                 universe: Universe) -> tuple[Action | None, list[Diagnostic]]:
    """A lone ground action (as given on a command line) and the problems found in it."""
    report = Report(src)
    declared = bool(signature and signature.primitive("action"))
    return action(report, loc, signature or Signature(), universe, declared), report.errors


def goal(report: Report, item: RawItem, signature: Signature, universe: Universe
         ) -> AnyGoal | None:
    kind, body = item.payload
    if kind == "maximize":
        ground = atom(report, body, ground=True, universe=universe)
        if ground is None or not check_symbol(report, signature, ground.predicate,
                                              len(ground.args), "function", body.pos):
            return None
        return MaximizeGoal(ground)
    if kind == "avoid":
        states = []
        for situation in body:
            parts = facts(report, situation.value, signature, universe)
            if parts is None:
                return None
            atoms, functions = parts
            states.append(State(atoms, functions))
        return AvoidGoal(tuple(states))
    if not body:
        report.error(item.pos, "the goal is empty: it names no literal to reach")
        return None
    goal_items = []
    for loc in body:
        x = context_item(report, loc, ground=True, universe=universe)
        if x is None or not check_item_symbols(report, signature, loc):
            return None
        goal_items.append(x)
    if not _goal_can_hold(report, goal_items, body, kind, signature):
        return None
    return Goal(tuple(goal_items), kind)


def _goal_can_hold(report: Report, items: list, locs: list[Loc], kind: str,
                   signature: Signature) -> bool:
    """Errors for goal literals no state reached by rules can satisfy: an atom of a primitive
    predicate that names one object twice (rule variables denote distinct objects, and
    states describe distinct objects), and, in a goal of ``all`` literals, a literal beside
    its negation."""
    ok = True
    seen: dict[Literal, Loc] = {}
    for x, loc in zip(items, locs, strict=True):
        if not isinstance(x, Literal):
            continue
        args = x.atom.args
        repeated = sorted({a for a in args if args.count(a) > 1})
        if x.positive and repeated and not signature.is_derived(x.atom.predicate):
            report.error(loc.pos, f"{x.atom} names {', '.join(repeated)} twice: the objects "
                                  "of an atom are distinct, so this goal can never hold")
            ok = False
        opposite = seen.get(x.negate())
        if kind == "all" and opposite is not None:
            where = "" if opposite.pos.line == loc.pos.line else f" (line {opposite.pos.line})"
            report.error(loc.pos, f"{x} contradicts {x.negate()}{where}: this goal can never "
                                  "hold")
            ok = False
        seen.setdefault(x, loc)
    return ok


def _unchecked_rule(action, context, outcomes, noise, references) -> Rule:
    """A rule built without its validation, whose problems are then reported in place."""
    unchecked = object.__new__(Rule)
    for name, value in (("action", action), ("context", context), ("outcomes", outcomes),
                        ("noise", noise), ("references", references)):
        object.__setattr__(unchecked, name, value)
    return unchecked


def _locate(problem: RuleProblem, where: Places, fallback: Pos) -> Pos:
    key = problem.where
    while key:
        if key in where:
            return where[key]
        key = key[:-1]
    return fallback
