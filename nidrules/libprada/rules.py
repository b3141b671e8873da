"""libPRADA 1.2's rule files (``rules.dat``): blocks of ``ACTION:``, ``CONTEXT:`` and
``OUTCOMES:`` lines.

Read as libPRADA's reader takes them: comment lines and blank lines anywhere, indented or not,
``\\r\\n`` line ends; a context of ``--`` (or ``-``) is empty; outcomes are ``p literals``,
``p <no-change>`` and ``p <noise>``, and a rule without a noise outcome gives the rest of the
probability to noise. Probabilities that sum to 1 within libPRADA's tolerance (0.05; its own
files round them to three digits) are completed by the noise outcome. A file without a
``default()`` rule gets libPRADA's generated one (0.5 no change, 0.5 noise).

Written so that libPRADA reads it: the default rule first, negative context literals last,
variables named X, Y, Z, V, W, U, 6, ... . Variables of the context that are not action
arguments are deictic references in libPRADA; an explicit ``{Y: ...}`` reference of ours is
written into the context when that keeps its meaning (the variable occurs in no other context
literal), and refused otherwise; so is a deictic variable that libPRADA's planner refuses
(one that only negative literals or only functions mention).
"""

from __future__ import annotations

from cliargs import ConfigError, Diagnostic, FileError

from ..logic import Action, Atom, ContextItem, Literal, format_number, is_variable
from ..rules import (
    PROBABILITY_TOLERANCE,
    InvalidRule,
    Outcome,
    Rule,
    RuleProblem,
    RuleSet,
    rule_problems,
    signature_problems,
)
from ..signature import Declaration, Signature
from .common import (
    FALLBACK_ID,
    Reader,
    order_items,
    variable_names,
    write_atom,
    write_items,
)

SECTIONS = ("ACTION", "CONTEXT", "OUTCOMES")
LIBPRADA_TOLERANCE = 0.05  # Rule::sanityCheck
GENERATED_DEFAULT = Rule.default(0.5)  # Rule::generateDefaultRule's noise 0.5


def read_rules(text: str, path: str = "rules.dat", signature: Signature | None = None) -> RuleSet:
    """A libPRADA rule file; the signature (from ``symbols.dat``) checks and completes it."""
    reader = Reader(text, path)
    blocks: list[dict] = []
    section = None
    for n, line in reader.lines():
        word = line.strip().rstrip(":")
        if word in SECTIONS:
            if word == "ACTION":
                blocks.append({"line": n, "ACTION": [], "CONTEXT": [], "OUTCOMES": []})
            elif not blocks:
                reader.error(n, 1, f"{word}: before the first ACTION:")
                continue
            section = word
            continue
        if section is None or not blocks:
            reader.error(n, 1, "expected ACTION:, CONTEXT: or OUTCOMES:")
            continue
        blocks[-1][section].append((n, line))
    rules: list[Rule] = []
    default: Rule | None = None
    for block in blocks:
        found = _read_rule(reader, block, signature)
        if found is None:
            continue
        if found.is_default:
            if default is not None:
                reader.error(block["line"], 1, "a second default() rule")
            default = found
        else:
            rules.append(found)
    reader.raise_errors()
    signature = signature if signature is not None else _infer_signature(rules)
    try:
        return RuleSet(tuple(rules), default or GENERATED_DEFAULT, signature)
    except InvalidRule as e:
        raise FileError([Diagnostic(path, 0, 0, str(e))]) from None


def _read_rule(reader: Reader, block: dict, signature: Signature | None) -> Rule | None:
    n0 = len(reader.errors)
    where: dict[tuple, tuple[int, int]] = {}
    action_lines = block["ACTION"]
    if len(action_lines) != 1:
        reader.error(block["line"], 1, "ACTION: must be followed by exactly one action line")
        return None
    n, text = action_lines[0]
    tokens = reader.literals(n, text, ground=False)
    if len(tokens) != 1 or not isinstance(tokens[0].item, Literal) or not tokens[0].item.positive:
        reader.error(n, 1, "expected one action such as grab(X)")
        return None
    atom = tokens[0].item.atom
    action = Action("default") if atom.predicate == "default" else Action(atom.predicate,
                                                                           atom.args)
    where[("action",)] = (n, tokens[0].column)
    context: list[ContextItem] = []
    for n, text in block["CONTEXT"]:
        if text.strip() in ("--", "-"):
            continue
        for t in reader.literals(n, text, ground=False):
            where[("context", len(context))] = (n, t.column)
            context.append(t.item)
    outcomes, noise, noise_given = [], 0.0, False
    for n, text in block["OUTCOMES"]:
        head, _, rest = text.strip().partition(" ")
        column = text.find(head) + 1
        try:
            p = float(head)
        except ValueError:
            reader.error(n, column, f"expected a probability, found '{head}'")
            continue
        where.setdefault(("probabilities",), (n, column))
        rest = rest.strip()
        if rest.startswith("REWARD") or "= REWARD" in rest:
            reader.error(n, text.find("REWARD") + 1, "rewards of outcomes are not supported")
            continue
        if rest == "<noise>":
            noise, noise_given = noise + p, True
            where[("noise",)] = (n, column)
        elif rest in ("<no-change>", ""):
            where[("outcome", len(outcomes), "probability")] = (n, column)
            outcomes.append(Outcome(p))
        else:
            k = len(outcomes)
            where[("outcome", k, "probability")] = (n, column)
            found = reader.literals(n, rest, False, text.find(rest))
            for j, t in enumerate(found):
                where[("outcome", k, "change", j)] = (n, t.column)
            outcomes.append(Outcome(p, tuple(t.item for t in found)))
    if len(reader.errors) != n0:
        return None
    noise = _complete(sum(o.probability for o in outcomes), noise, noise_given)
    outcomes = _rescale(outcomes, noise)
    rule = Rule.__new__(Rule)
    for name, value in (("action", action), ("context", tuple(context)),
                        ("outcomes", tuple(outcomes)), ("noise", noise), ("references", ())):
        object.__setattr__(rule, name, value)
    problems = rule_problems(rule)
    if signature is not None:
        problems += signature_problems(rule, signature)
    for problem in problems:
        reader.error(*_locate(problem, where, block["line"]), problem.message)
    if problems:
        return None
    return Rule(action, tuple(context), tuple(outcomes), noise)


def _complete(total: float, noise: float, given: bool) -> float:
    """The noise probability: the rest when no noise outcome is given, and completed to sum
    to 1 when the probabilities are within libPRADA's tolerance of it."""
    rest = 1.0 - total - noise
    if not given:
        return max(noise + rest, 0.0) if rest > -LIBPRADA_TOLERANCE else noise
    if PROBABILITY_TOLERANCE < abs(rest) <= LIBPRADA_TOLERANCE and noise + rest >= 0:
        return noise + rest
    return noise


def _rescale(outcomes: list[Outcome], noise: float) -> list[Outcome]:
    """Outcomes whose rounded probabilities exceed 1 - noise by at most libPRADA's tolerance
    (its learner writes 0.405 and 0.596 beside a noise of 0) scaled down to sum to it, as
    libPRADA accepts them; anything further off is left for the check to report."""
    total = sum(o.probability for o in outcomes)
    excess = total + noise - 1.0
    if PROBABILITY_TOLERANCE < excess <= LIBPRADA_TOLERANCE and total > 0 and noise < 1:
        scale = (1.0 - noise) / total
        return [Outcome(o.probability * scale, o.changes) for o in outcomes]
    return outcomes


def _locate(problem: RuleProblem, where: dict, line: int) -> tuple[int, int]:
    key = problem.where
    while key:
        if key in where:
            return where[key]
        key = key[:-1]
    return line, 1


def _infer_signature(rules: list[Rule]) -> Signature:
    decls: dict[str, Declaration] = {}
    for rule in rules:
        decls.setdefault(rule.action.name, Declaration(rule.action.name, len(rule.action.args),
                                                       "action"))
        for item in rule.context + tuple(c for o in rule.outcomes for c in o.changes):
            if isinstance(item, Literal):
                decls.setdefault(item.atom.predicate,
                                 Declaration(item.atom.predicate, len(item.atom.args)))
            else:
                decls.setdefault(item.function.predicate,
                                 Declaration(item.function.predicate, len(item.function.args),
                                             "function"))
    return Signature(decls)


# ---- writing ---------------------------------------------------------------------------------


def write_rules(rules: RuleSet) -> str:
    blocks = [_write_rule(rules.default)] + [_write_rule(r) for r in rules.rules]
    return "\n\n".join(blocks) + "\n"


def _context(rule: Rule) -> list[ContextItem]:
    """The context with explicit references folded in (when that keeps their meaning)."""
    context = list(rule.context)
    for ref in rule.references:
        others = [i for i in rule.context
                  + tuple(x for r in rule.references if r is not ref for x in r.restriction)]
        if any(ref.variable in i.variables() for i in others):
            raise ConfigError(
                f"rule {rule.action}: the deictic reference {{{ref.variable}: ...}} cannot be "
                "written in libPRADA's format without changing its meaning (the variable occurs "
                "in other context literals)")
        context = list(ref.restriction) + context
    return order_items(context)


def _check_deictic(rule: Rule, context: list[ContextItem]) -> None:
    """libPRADA's planner refuses deictic variables that no positive literal binds."""
    bound = set(rule.action.args)
    bound |= {v for i in context if isinstance(i, Literal) and i.positive for v in i.variables()}
    loose = sorted({v for i in context for v in i.variables()} - bound)
    if loose:
        raise ConfigError(f"rule {rule.action}: libPRADA refuses the deictic variable"
                         f"{'s' if len(loose) > 1 else ''} {', '.join(loose)}, which no positive "
                         "literal of the context binds (its 'negated or non-binary free deictic "
                         "references are not allowed')")


def _write_rule(rule: Rule) -> str:
    context = _context(rule)
    _check_deictic(rule, context)
    terms = set(rule.action.args) | {a for i in context + [c for o in rule.outcomes
                                                         for c in o.changes]
                                      for a in (i.atom if isinstance(i, Literal)
                                                else i.function).args}
    objects = sorted(t for t in terms if not is_variable(t)
                     and not (t.isdigit() and int(t) >= FALLBACK_ID))
    if objects:
        raise ConfigError(f"rule {rule.action}: libPRADA's rules name objects by numbers from "
                         f"{FALLBACK_ID} to 99, not {', '.join(objects)}")
    names = variable_names(rule.variables())
    action = "default()" if rule.is_default else write_atom(
        Atom(rule.action.name, rule.action.args), names)
    lines = ["ACTION:", f"  {action}", "CONTEXT:",
             f"  {write_items(context, names) if context else '--'}", "OUTCOMES:"]
    for o in rule.outcomes:
        body = write_items(o.changes, names) if o.changes else "<no-change>"
        lines.append(f"  {format_number(o.probability)} {body}")
    if rule.noise > 0 or not rule.outcomes:
        lines.append(f"  {format_number(rule.noise)} <noise>")
    return "\n".join(lines)
