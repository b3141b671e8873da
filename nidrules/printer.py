"""The canonical printer of the rule language: ``parse(format(x)) == x`` and formatting is
idempotent. Layout: a header of declarations, derived predicates, then one rule per block
with its context on the second line and one outcome per line."""

from __future__ import annotations

from .data import Dataset, Trajectory
from .goals import Goal
from .logic import (
    Action,
    Atom,
    Comparison,
    ContextItem,
    Literal,
    State,
    format_number,
    object_sort_key,
)
from .rules import Rule, RuleSet
from .signature import Conjunction, Count, Declaration, Signature, TransitiveClosure


def format_atom(atom: Atom | Action) -> str:
    return f"{atom[0]}({', '.join(atom[1])})"


def format_item(item: ContextItem) -> str:
    if isinstance(item, Literal):
        text = format_atom(item.atom)
        return text if item.positive else f"not {text}"
    assert isinstance(item, Comparison)
    return f"{format_atom(item.function)} {item.operator} {format_number(item.value)}"


def format_items(items) -> str:
    return ", ".join(format_item(i) for i in items)


def _declaration(d: Declaration) -> str:
    if d.types is not None:
        return f"{d.name}({', '.join(d.types)})"
    return f"{d.name}/{d.arity}"


def format_signature(signature: Signature) -> str:
    """The header: declarations by kind, then the derived predicates."""
    lines = []
    for kind, keyword in (("predicate", "predicates"), ("function", "functions"),
                          ("action", "actions")):
        decls = signature.primitive(kind)
        if decls:
            lines.append(f"{keyword}: " + ", ".join(_declaration(d) for d in decls))
    if signature.derived and lines:
        lines.append("")
    for d in signature.derived:
        head = format_atom(d.head)
        if isinstance(d, TransitiveClosure):
            body = f"+ {d.base}"
        elif isinstance(d, Count):
            body = f"count {', '.join(d.variables)}: {format_items(d.body)}"
        else:
            assert isinstance(d, Conjunction)
            if d.variables:
                body = f"{d.quantifier} {', '.join(d.variables)}: {format_items(d.body)}"
            else:
                body = format_items(d.body)
        lines.append(f"derived {head} <- {body}")
    return "\n".join(lines)


def _outcome_lines(rule: Rule) -> list[str]:
    lines = []
    for o in rule.outcomes:
        body = format_items(o.changes) if o.changes else "no change"
        lines.append(f"{format_number(o.probability)}: {body}")
    if rule.noise > 0 or not rule.outcomes:
        lines.append(f"{format_number(rule.noise)}: noise")
    return lines


def format_rule(rule: Rule) -> str:
    if rule.is_default:
        head = "default"
    else:
        head = f"rule {format_atom(rule.action)}"
        if rule.references:
            refs = ", ".join(f"{{{r.variable}: {format_items(r.restriction)}}}"
                             for r in rule.references)
            head += f": {refs}"
    lines = [head]
    if rule.context:
        lines.append(f"    {format_items(rule.context)}")
    outcomes = _outcome_lines(rule)
    lines.append(f"  -> {outcomes[0]}")
    lines.extend(f"     {o}" for o in outcomes[1:])
    return "\n".join(lines)


def format_rules(rules: RuleSet) -> str:
    blocks = [format_signature(rules.signature)] if _has_symbols(rules.signature) else []
    blocks += [format_rule(r) for r in rules.rules]
    blocks.append(format_rule(rules.default))
    return "\n\n".join(blocks) + "\n"


def _has_symbols(signature: Signature) -> bool:
    return bool(signature.declarations or signature.derived)


def _objects_line(objects) -> str:
    return "objects: " + ", ".join(sorted(objects, key=object_sort_key))


LINE_WIDTH = 96


def _state_line(state: State) -> str:
    """``state: ...`` with the facts sorted, wrapped at :data:`LINE_WIDTH` columns."""
    facts = sorted((format_atom(a) for a in state.atoms), key=_fact_key)
    facts += sorted(f"{format_atom(f)} = {format_number(v)}" for f, v in state.functions.items())
    lines, line = [], "state:"
    for i, fact in enumerate(facts):
        piece = fact + ("," if i < len(facts) - 1 else "")
        if len(line) + 1 + len(piece) > LINE_WIDTH and line.strip() != "state:":
            lines.append(line)
            line = "      "
        line += " " + piece
    lines.append(line)
    return "\n".join(lines)


def _fact_key(text: str) -> tuple:
    name, _, rest = text.partition("(")
    return (name, [object_sort_key(a.strip()) for a in rest.rstrip(")").split(",")])


def format_state(state: State, signature: Signature | None = None) -> str:
    blocks = [format_signature(signature)] if signature and _has_symbols(signature) else []
    blocks.append(_objects_line(state.objects) + "\n" + _state_line(state))
    return "\n\n".join(blocks) + "\n"


def _trajectory(traj: Trajectory) -> str:
    lines = ["trajectory", _objects_line(traj.objects)]
    for i, state in enumerate(traj.states):
        lines.append(_state_line(state))
        if i < len(traj.actions):
            lines.append(f"action: {format_atom(traj.actions[i])}")
    return "\n".join(lines)


def format_data(data: Dataset) -> str:
    blocks = [format_signature(data.signature)] if _has_symbols(data.signature) else []
    blocks += [_trajectory(t) for t in data.trajectories]
    return "\n\n".join(blocks) + "\n"


def format_document(doc) -> str:
    """Every item of a parsed file, canonically: header, rules, states, trajectories, goals."""
    blocks = [format_signature(doc.signature)] if _has_symbols(doc.signature) else []
    if doc.rules is not None:
        blocks += [format_rule(r) for r in doc.rules.rules] + [format_rule(doc.rules.default)]
    blocks += [_objects_line(s.objects) + "\n" + _state_line(s) for s in doc.states]
    blocks += [_trajectory(t) for t in doc.trajectories]
    blocks += [_goal_line(g) for g in doc.goals]
    return "\n\n".join(blocks) + "\n"


def _goal_line(goal: Goal) -> str:
    return f"goal{' sum' if goal.sum else ''}: {format_items(goal.items)}"


def format_goal(goal: Goal, signature: Signature | None = None) -> str:
    blocks = [format_signature(signature)] if signature and _has_symbols(signature) else []
    blocks.append(_goal_line(goal))
    return "\n\n".join(blocks) + "\n"
