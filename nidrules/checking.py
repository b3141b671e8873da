"""Pass 2 of reading the rule language: items with positions to checked values.

The checker resolves the signature (declared in the file's header, or inferred from use when a
file has no header; declarations given from elsewhere, e.g. a domain file, count as the file's
own), checks every item against it and builds the immutable values of a :class:`Document`.
A declaration or definition that repeats one from elsewhere identically is that one
declaration; a conflicting one is an error at both places. Every problem is collected, so a
file's errors are reported at once.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from cliargs import Diagnostic, SourceText

from .data import Dataset, Trajectory
from .goals import AnyGoal, AvoidGoal, Goal, MaximizeGoal
from .logic import Action, Atom, Comparison, Literal, State, is_variable, object_sort_key
from .printer import format_derivation
from .rules import DeicticReference as Reference
from .rules import Outcome, Rule, RuleProblem, RuleSet, rule_problems, signature_problems
from .signature import (
    Aggregate,
    Conjunction,
    Count,
    Declaration,
    Derivation,
    Difference,
    InvalidSignature,
    RewardFunction,
    Signature,
    TransitiveClosure,
)
from .syntax import Comment, Loc, Parsed, Pos, RawItem, RawRule, RawSymbol

SECTION_KINDS = {"predicates": "predicate", "functions": "function", "actions": "action"}


@dataclass
class ItemComments:
    """The comments of one item: the lines just before it, and those on or inside it."""

    before: list[str] = field(default_factory=list)
    after: list[str] = field(default_factory=list)


@dataclass
class Document:
    """Everything a file defines; a file may hold any mix of items.

    ``signature`` is what the file speaks in (with declarations given from elsewhere);
    ``own`` is what the file itself declares, which is what formatting it prints.
    ``comments`` are keyed by the item they belong to (see :mod:`nidrules.printer`).
    """

    path: str
    signature: Signature
    rules: RuleSet | None = None
    states: list[State] = field(default_factory=list)
    trajectories: list[Trajectory] = field(default_factory=list)
    goals: list[AnyGoal] = field(default_factory=list)
    own: Signature = field(default_factory=Signature)
    comments: dict[tuple, ItemComments] = field(default_factory=dict)
    items: int = 0

    @property
    def kind(self) -> str:
        """``rules``, ``data``, ``state``, ``goal`` or ``symbols``: what the file mainly holds."""
        if self.rules is not None:
            return "rules"
        if self.trajectories:
            return "data"
        if self.states:
            return "state"
        if self.goals:
            return "goal"
        return "symbols"

    def dataset(self) -> Dataset:
        return Dataset(tuple(self.trajectories), self.signature)


def _describe(d: Declaration | Derivation) -> str:
    if isinstance(d, Declaration):
        return f"{d.kind} {d.name}/{d.arity}" + (f" {d.range}" if d.kind == "function" else "")
    return f"'{format_derivation(d)}'"


def _source_line(path: str, line: int) -> str | None:
    """A line of another file, for a diagnostic there (``None`` if it cannot be read)."""
    try:
        lines = Path(path).read_text(encoding="utf-8-sig").splitlines()
    except (OSError, UnicodeDecodeError):
        return None
    return lines[line - 1] if 0 < line <= len(lines) else None


class Checker:
    """Items to values, with signature resolution and every semantic check.

    ``universe``, when given, is the set of objects ground atoms may name (a command-line
    action or goal checked against a state's objects)."""

    def __init__(self, src: SourceText, external: Signature | None = None,
                 universe: frozenset[str] | None = None) -> None:
        self.src = src
        self.errors: list[Diagnostic] = []
        self.external = external
        self.universe = universe
        self.declared_symbols = external is not None
        self.declared_actions = bool(external and external.primitive("action"))

    def error(self, pos: Pos, message: str) -> None:
        self.errors.append(self.src.diagnostic(pos.line, pos.column, message))

    def _origin(self, name: str) -> str:
        path, line, column = self.external.origins.get(name, ("elsewhere", 0, 0))
        return f"{path}:{line}:{column}" if line else path

    def conflict(self, name: str, pos: Pos, here: str, there: str) -> None:
        """An error at both places of two different definitions of ``name``."""
        self.error(pos, f"conflicting definitions of {name}: {here} here, {there} at "
                        f"{self._origin(name)}")
        path, line, column = self.external.origins.get(name, (None, 0, 0))
        if path is not None:
            self.errors.append(Diagnostic(
                path, line, column, f"conflicting definitions of {name}: {there} here, {here} "
                f"at {self.src.path}:{pos.line}:{pos.column}", _source_line(path, line)))

    # ---- signature ---------------------------------------------------------------------------

    def build_signature(self, items: list) -> tuple[Signature, Signature]:
        """The file's signature (with the external one) and what the file itself declares."""
        external = self.external or Signature()
        decls: dict[str, Declaration] = dict(external.declarations)
        origins = dict(external.origins)
        own: dict[str, Declaration] = {}
        first: dict[str, Pos] = {}
        external_derived = {d.name: d for d in external.derived}
        for item in items:
            if not (isinstance(item, RawItem) and item.kind in SECTION_KINDS):
                continue
            kind = SECTION_KINDS[item.kind]
            if kind == "action":
                self.declared_actions = True
            else:
                self.declared_symbols = True
            for sym in item.payload:
                decl = self.declaration(sym, kind)
                if decl is None:
                    continue
                name = decl.name
                if name in own:
                    line = first[name].line
                    self.error(sym.pos, f"{name} is declared twice (first at line {line})")
                    continue
                if name in external_derived:
                    self.conflict(name, sym.pos, _describe(decl),
                                  _describe(external_derived[name]))
                    continue
                if name in decls and decls[name] != decl:
                    self.conflict(name, sym.pos, _describe(decl), _describe(decls[name]))
                    continue
                own[name], first[name] = decl, sym.pos
                if name not in decls:
                    decls[name] = decl
                    origins[name] = (self.src.path, sym.pos.line, sym.pos.column)
        self.decls = decls
        derived = list(external.derived)
        own_derived: list[Derivation] = []
        for item in items:
            if not (isinstance(item, RawItem) and item.kind == "derived"):
                continue
            d = self.derivation(item)
            if d is None:
                continue
            if d.name in own or any(x.name == d.name for x in own_derived):
                self.error(item.pos, f"{d.name} is defined twice in this file")
            elif d.name in external_derived:
                if external_derived[d.name] != d:
                    self.conflict(d.name, item.pos, _describe(d),
                                  _describe(external_derived[d.name]))
                    continue
                own_derived.append(d)
            elif d.name in decls:
                self.conflict(d.name, item.pos, _describe(d), _describe(decls[d.name]))
            else:
                derived.append(d)
                own_derived.append(d)
                origins[d.name] = (self.src.path, item.pos.line, item.pos.column)
        if not self.declared_symbols or not self.declared_actions:
            self.infer(items, derived)
        try:
            signature = Signature(self.decls, tuple(derived), origins)
            own_signature = Signature(own, tuple(own_derived))
        except InvalidSignature as e:
            self.error(Pos(1, 1), str(e))
            signature = own_signature = Signature(self.decls, ())
        return signature, own_signature

    def declaration(self, loc: Loc, kind: str) -> Declaration | None:
        sym: RawSymbol = loc.value
        if sym.arity is not None and not sym.arity.value.isdigit():
            self.error(sym.arity.pos, f"arity must be a whole number, got {sym.arity.value}")
            return None
        if sym.range is not None and kind != "function":
            self.error(loc.pos, f"{sym.name}: only functions have a range of values "
                                f"({sym.range})")
            return None
        levels = []
        for level in sym.levels:
            if not level.value.isdigit():
                self.error(level.pos, f"the levels of an integer_set are whole numbers, got "
                                      f"{level.value}")
                return None
            levels.append(int(level.value))
        if levels and sym.range != "integer_set":
            self.error(loc.pos, f"{sym.name}: levels belong to an integer_set range")
            return None
        arity = len(sym.types) if sym.arity is None else int(sym.arity.value)
        return Declaration(sym.name, arity, kind, sym.types, sym.range, tuple(levels))

    def infer(self, items: list, derived: list[Derivation]) -> None:
        """Declare, from their first use, the symbols of a file without a header."""
        defined = {d.name for d in derived}

        def use(name: str, arity: int, kind: str) -> None:
            declared = self.declared_actions if kind == "action" else self.declared_symbols
            if name not in defined and not declared and name not in self.decls:
                self.decls[name] = Declaration(name, arity, kind)

        def visit(loc: Loc) -> None:
            v = loc.value
            if v[0] == "lit":
                use(v[2].value[0], len(v[2].value[1]), "predicate")
            else:
                use(v[1].value[0], len(v[1].value[1]), "function")

        def visit_facts(facts: list[Loc]) -> None:
            for fact in facts:
                name, args = fact.value[1].value
                use(name, len(args), "predicate" if fact.value[0] == "atom" else "function")

        for item in items:
            if isinstance(item, RawRule):
                if not item.default:
                    name, args = item.action.value
                    use(name, len(args), "action")
                for x in [x for _, r in item.references for x in r] + item.context:
                    visit(x)
                for _, body in item.outcomes:
                    for x in body if isinstance(body, list) else ():
                        visit(x)
            elif isinstance(item, RawItem):
                if item.kind == "derived":
                    kind = item.payload[1][0]
                    if kind == "closure":
                        use(item.payload[1][1].value, 2, "predicate")
                    elif kind == "difference":
                        for a in item.payload[1][1:3]:
                            use(a.value[0], len(a.value[1]), "function")
                        for x in item.payload[1][3]:
                            visit(x)
                    elif kind != "aggregate":
                        for x in item.payload[1][-1]:
                            visit(x)
                elif item.kind == "state":
                    visit_facts(item.payload)
                elif item.kind == "action":
                    name, args = item.payload.value
                    use(name, len(args), "action")
                elif item.kind == "goal":
                    kind, body = item.payload
                    if kind == "maximize":
                        use(body.value[0], len(body.value[1]), "function")
                    elif kind == "avoid":
                        for situation in body:
                            visit_facts(situation.value)
                    else:
                        for x in body:
                            visit(x)

    # ---- terms, atoms, literals ----------------------------------------------------------

    def term(self, loc: Loc, ground: bool) -> str | None:
        t = loc.value
        if t[0].isdigit() and not t.isdigit():
            self.error(loc.pos, f"object {t} is not a name or a whole number")
            return None
        if ground and is_variable(t):
            self.error(loc.pos, f"{t} is a variable (upper-case initial); "
                                "states and goals name objects")
            return None
        if ground and self.universe is not None and t not in self.universe:
            known = ", ".join(sorted(self.universe, key=object_sort_key)) or "none"
            self.error(loc.pos, f"unknown object {t} (objects: {known})")
            return None
        return t

    def atom(self, loc: Loc, ground: bool = False) -> Atom | None:
        name, args = loc.value
        terms = [self.term(a, ground) for a in args]
        if any(t is None for t in terms):
            return None
        return Atom(name, tuple(terms))

    def item(self, loc: Loc, ground: bool = False):
        v = loc.value
        if v[0] == "lit":
            atom = self.atom(v[2], ground)
            return None if atom is None else Literal(atom, v[1])
        fn = self.atom(v[1], ground)
        value = self.number(v[3])
        if fn is None or value is None:
            return None
        return Comparison(fn, v[2], value)

    def number(self, loc: Loc) -> float | None:
        try:
            return float(loc.value)
        except ValueError:  # pragma: no cover - the grammar only lets numbers through
            self.error(loc.pos, f"{loc.value} is not a number")
            return None

    def check_symbol(self, signature: Signature, name: str, arity: int, kind: str,
                     pos: Pos) -> bool:
        decl = signature.symbol(name)
        if decl is None:
            self.error(pos, f"undeclared {kind} {name}")
            return False
        if decl.kind != kind:
            self.error(pos, f"{name} is declared as a {decl.kind}, used as a {kind}")
            return False
        if decl.arity != arity:
            self.error(pos, f"{name} takes {decl.arity} argument"
                            f"{'' if decl.arity == 1 else 's'}, given {arity}")
            return False
        return True

    def check_item_symbols(self, signature: Signature, loc: Loc) -> bool:
        v = loc.value
        atom = v[2] if v[0] == "lit" else v[1]
        name, args = atom.value
        kind = "predicate" if v[0] == "lit" else "function"
        return self.check_symbol(signature, name, len(args), kind, atom.pos)

    # ---- derived symbols -------------------------------------------------------------------

    def derivation(self, item: RawItem) -> Derivation | None:
        head_loc, definition = item.payload
        head = self.atom(head_loc)
        if head is None:
            return None
        n = len(self.errors)
        for a in head_loc.value[1]:
            if not is_variable(a.value):
                self.error(a.pos, f"arguments of a derived symbol's head are variables, "
                                  f"got {a.value}")
        if len(set(head.args)) != len(head.args):
            self.error(head_loc.pos, "the head's variables must be distinct")
        kind = definition[0]
        if kind == "closure":
            if len(head.args) != 2:
                self.error(head_loc.pos, "a transitive closure is a binary predicate")
            return TransitiveClosure(head, definition[1].value) if len(self.errors) == n else None
        if kind in ("aggregate", "reward") and head.args:
            what = definition[1] if kind == "aggregate" else "reward function"
            self.error(head_loc.pos, f"a {what} has no arguments (as in libPRADA): "
                                     f"{head.predicate}()")
        if kind == "aggregate":
            return Aggregate(head, definition[1], definition[2].value) \
                if len(self.errors) == n else None
        if kind == "reward":
            value, body = self.number(definition[1]), [self.item(b) for b in definition[2]]
            if value is None or any(b is None for b in body) or len(self.errors) != n:
                return None
            return RewardFunction(head, value, tuple(body))
        if kind == "difference":
            return self.difference(head, head_loc, definition, n)
        kind, var_locs, body_locs = definition
        variables = tuple(v.value for v in var_locs)
        for v in var_locs:
            if not is_variable(v.value):
                self.error(v.pos, f"quantified {v.value} must be a variable (upper-case initial)")
            elif v.value in head.args:
                self.error(v.pos, f"{v.value} is both in the head and quantified")
        body = [self.item(b) for b in body_locs]
        if any(b is None for b in body):
            return None
        body_vars = {w for b in body for w in b.variables()}
        for a, a_loc in zip(head.args, head_loc.value[1], strict=True):
            if a not in body_vars:
                self.error(a_loc.pos, f"head variable {a} does not occur in the body")
        if kind == "implicit":
            kind, variables = "exists", tuple(sorted(body_vars - set(head.args)))
        else:
            loose = sorted(body_vars - set(head.args) - set(variables))
            if loose:
                self.error(item.pos, f"variables {', '.join(loose)} are bound neither by the head "
                                     "nor by the quantifier")
        if len(self.errors) != n:
            return None
        if kind == "count":
            return Count(head, variables, tuple(body))
        return Conjunction(head, kind, variables, tuple(body))

    def difference(self, head: Atom, head_loc: Loc, definition: tuple,
                   n: int) -> Difference | None:
        _, minuend_loc, subtrahend_loc, restriction_locs = definition
        minuend, subtrahend = self.atom(minuend_loc), self.atom(subtrahend_loc)
        restriction = [self.item(b) for b in restriction_locs]
        if minuend is None or subtrahend is None or any(r is None for r in restriction):
            return None
        if len(self.errors) != n:
            return None
        try:
            return Difference(head, minuend, subtrahend, tuple(restriction))
        except InvalidSignature as e:
            self.error(minuend_loc.pos, str(e).split(": ", 1)[1])
            return None

    def check_derivations(self, signature: Signature, items: list) -> None:
        """Every symbol a definition uses is declared, with the right kind and arity."""
        for item in items:
            if not (isinstance(item, RawItem) and item.kind == "derived"):
                continue
            definition = item.payload[1]
            kind = definition[0]
            if kind == "closure":
                base = definition[1]
                decl = signature.symbol(base.value)
                if decl is None:
                    self.error(base.pos, f"undeclared predicate {base.value}")
                elif decl.kind != "predicate" or decl.arity != 2:
                    self.error(base.pos, f"{base.value} must be a binary predicate to take its "
                                         "transitive closure")
                continue
            if kind == "aggregate":
                base = definition[2]
                decl = signature.symbol(base.value)
                if decl is None:
                    self.error(base.pos, f"undeclared symbol {base.value}")
                elif decl.kind == "action":
                    self.error(base.pos, f"{base.value} is an action; a {definition[1]} takes "
                                         "a predicate or a function")
                continue
            if kind == "difference":
                for a in definition[1:3]:
                    self.check_symbol(signature, a.value[0], len(a.value[1]), "function", a.pos)
            for b in definition[-1]:
                self.check_item_symbols(signature, b)

    # ---- rules -------------------------------------------------------------------------------

    def rule(self, raw: RawRule, signature: Signature) -> tuple[Rule | None, tuple | None]:
        """The rule (``None`` if invalid) and the key that tells duplicates apart."""
        where: dict[tuple, Pos] = {("action",): raw.action.pos}
        n = len(self.errors)
        name, arg_locs = raw.action.value
        args = tuple(a.value for a in arg_locs)
        for a in arg_locs:
            self.term(a, ground=False)
        references = []
        for i, (var, restriction_locs) in enumerate(raw.references):
            where[("reference", i)] = var.pos
            restriction = []
            for j, loc in enumerate(restriction_locs):
                where[("reference", i, "restriction", j)] = loc.pos
                restriction.append(self.item(loc))
            references.append(Reference(var.value, tuple(restriction)))
        context = []
        for j, loc in enumerate(raw.context):
            where[("context", j)] = loc.pos
            context.append(self.item(loc))
        outcomes, noise = [], 0.0
        noise_seen = False
        for prob_loc, body in raw.outcomes:
            p = self.number(prob_loc)
            if p is None:
                continue
            if body == "noise":
                if noise_seen:
                    self.error(prob_loc.pos, "a rule has one noise outcome")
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
                    changes.append(self.item(loc))
            outcomes.append(Outcome(p, tuple(changes)))
        if raw.outcomes:
            where[("probabilities",)] = raw.outcomes[0][0].pos
        if len(self.errors) != n or any(
            c is None for c in context
            + [x for r in references for x in r.restriction]
            + [x for o in outcomes for x in o.changes]
        ):
            return None, None
        key = (Action(name, args), tuple(references), frozenset(context))
        rule = _unchecked_rule(Action(name, args), tuple(context), tuple(outcomes), noise,
                               tuple(references))
        problems = rule_problems(rule) + signature_problems(rule, signature)
        for problem in problems:
            self.error(_locate(problem, where, raw.pos), problem.message)
        if problems:
            return None, key
        return Rule(rule.action, rule.context, rule.outcomes, rule.noise, rule.references), key

    # ---- states, actions, goals ------------------------------------------------------------

    def facts(self, facts: list[Loc], signature: Signature):
        """(atoms, function values) of a state's facts, or ``None`` if one is wrong."""
        atoms, functions = [], {}
        ok = True
        for fact in facts:
            v = fact.value
            atom = self.atom(v[1], ground=True)
            if atom is None:
                ok = False
                continue
            kind = "predicate" if v[0] == "atom" else "function"
            if not self.check_symbol(signature, atom.predicate, len(atom.args), kind, v[1].pos):
                ok = False
                continue
            if signature.is_derived(atom.predicate):
                self.error(v[1].pos, f"{atom.predicate} is derived: it is computed, not given")
                ok = False
            elif kind == "predicate":
                atoms.append(atom)
            else:
                value = self.number(v[2])
                if atom in functions and functions[atom] != value:
                    self.error(v[1].pos, f"{atom} is given two values")
                    ok = False
                functions[atom] = value
        return (atoms, functions) if ok else None

    def action(self, loc: Loc, signature: Signature) -> Action | None:
        atom = self.atom(loc, ground=True)
        if atom is None:
            return None
        if (self.declared_actions or signature.primitive("action")) and not self.check_symbol(
                signature, atom.predicate, len(atom.args), "action", loc.pos):
            return None
        return Action(atom.predicate, atom.args)

    def goal(self, item: RawItem, signature: Signature) -> AnyGoal | None:
        kind, body = item.payload
        if kind == "maximize":
            atom = self.atom(body, ground=True)
            if atom is None or not self.check_symbol(signature, atom.predicate, len(atom.args),
                                                     "function", body.pos):
                return None
            return MaximizeGoal(atom)
        if kind == "avoid":
            states = []
            for situation in body:
                parts = self.facts(situation.value, signature)
                if parts is None:
                    return None
                atoms, functions = parts
                states.append(State(atoms, functions))
            return AvoidGoal(tuple(states))
        if not body:
            self.error(item.pos, "the goal is empty: it names no literal to reach")
            return None
        goal_items = []
        for loc in body:
            x = self.item(loc, ground=True)
            if x is None or not self.check_item_symbols(signature, loc):
                return None
            goal_items.append(x)
        if not self.goal_can_hold(goal_items, body, kind, signature):
            return None
        return Goal(tuple(goal_items), kind)

    def goal_can_hold(self, items: list, locs: list[Loc], kind: str,
                      signature: Signature) -> bool:
        """Errors for goal literals no state reached by rules can satisfy: an atom of a
        primitive predicate that names one object twice (rule variables denote distinct
        objects, and states describe distinct objects), and, in a goal of ``all`` literals, a
        literal beside its negation."""
        ok = True
        seen: dict[Literal, Loc] = {}
        for x, loc in zip(items, locs, strict=True):
            if not isinstance(x, Literal):
                continue
            args = x.atom.args
            repeated = sorted({a for a in args if args.count(a) > 1})
            if x.positive and repeated and not signature.is_derived(x.atom.predicate):
                self.error(loc.pos, f"{x.atom} names {', '.join(repeated)} twice: the objects "
                                    "of an atom are distinct, so this goal can never hold")
                ok = False
            opposite = seen.get(x.negate())
            if kind == "all" and opposite is not None:
                where = ("" if opposite.pos.line == loc.pos.line
                         else f" (line {opposite.pos.line})")
                self.error(loc.pos, f"{x} contradicts {x.negate()}{where}: this goal can "
                                    "never hold")
                ok = False
            seen.setdefault(x, loc)
        return ok

    # ---- the whole file --------------------------------------------------------------------

    def build(self, parsed: Parsed) -> Document:
        items = parsed.items
        signature, own = self.build_signature(items)
        self.check_derivations(signature, items)
        doc = Document(self.src.path, signature, own=own, items=len(items))
        keys = _Keys()
        rules: list[Rule] = []
        default: Rule | None = None
        seen: dict[tuple, Pos] = {}
        has_rules = False
        run = _Run(self, doc, keys)
        for item in items:
            if isinstance(item, RawRule):
                has_rules = True
                rule, key = self.rule(item, signature)
                if item.default:
                    if keys.has(("default",)):
                        self.error(item.pos, "a rule set has exactly one default rule; "
                                             "this is a second one")
                    keys.set(item, ("default",))
                    default = rule
                    continue
                if key is not None and key in seen:
                    self.error(item.pos, f"duplicate rule: the rule at line {seen[key].line} "
                                         "has the same action, references and context")
                    continue
                if key is not None:
                    seen[key] = item.pos
                keys.set(item, ("rule", len(rules)))
                if rule is not None:
                    rules.append(rule)
            elif item.kind in SECTION_KINDS:
                keys.set(item, ("section", item.kind))
            elif item.kind == "derived":
                keys.set(item, ("derived", item.payload[0].value[0]))
            elif item.kind == "goal":
                keys.set(item, ("goal", len(doc.goals)))
                goal = self.goal(item, signature)
                if goal is not None:
                    doc.goals.append(goal)
            else:
                run.add(item, signature)
        run.close(None)
        if has_rules and not self.errors:
            doc.rules = RuleSet(tuple(rules), default or Rule.default(), signature)
        doc.comments = keys.attach(parsed.comments)
        return doc


class _Keys:
    """Which printed item each raw item becomes, to give comments to their items."""

    def __init__(self) -> None:
        self.spans: list[tuple[int, int, tuple]] = []  # (first line, last line, key)

    def set(self, item, key: tuple) -> None:
        self.spans.append((item.pos.line, max(item.end_line, item.pos.line), key))

    def has(self, key: tuple) -> bool:
        return any(k == key for _, _, k in self.spans)

    def attach(self, comments: list[Comment]) -> dict[tuple, ItemComments]:
        """Each comment to the item whose lines hold it, else to the next item (else to the
        end of the file)."""
        out: dict[tuple, ItemComments] = {}
        spans = sorted(self.spans)
        for c in comments:
            inside = [k for first, last, k in spans if first <= c.line <= last]
            if inside:
                out.setdefault(inside[-1], ItemComments()).after.append(c.text)
                continue
            following = [k for first, _, k in spans if first > c.line]
            key = following[0] if following else ("end",)
            out.setdefault(key, ItemComments()).before.append(c.text)
        return out


class _Run:
    """The states and actions of one sequence (``objects:``, ``state:``, ``action:`` items up
    to the next ``trajectory`` or ``objects:``): lone states, or a trajectory."""

    def __init__(self, checker: Checker, doc: Document, keys: _Keys) -> None:
        self.checker, self.doc, self.keys = checker, doc, keys
        self.parts: list = []  # alternating (atoms, functions) | None and Action | None
        self.items: list[RawItem] = []
        self.objects: set[str] | None = None
        self.objects_item: RawItem | None = None
        self.trajectory_item: RawItem | None = None
        self.given_universe = checker.universe

    def add(self, item: RawItem, signature: Signature) -> None:
        checker = self.checker
        if item.kind == "objects":
            self.close(item.pos)
            checker.universe = self.given_universe
            self.objects, self.objects_item = set(), item
            for t in item.payload:
                name = checker.term(t, ground=True)
                if name is None:
                    continue
                if name in self.objects:
                    checker.error(t.pos, f"object {name} is listed twice")
                self.objects.add(name)
            checker.universe = frozenset(self.objects)
        elif item.kind == "trajectory":
            self.close(item.pos)
            self.trajectory_item = item
        elif item.kind == "state":
            if len(self.parts) % 2 == 1:  # a state after a state: those before are done
                self.close(item.pos)
            self.parts.append(checker.facts(item.payload, signature))
            self.items.append(item)
        elif item.kind == "action":
            if len(self.parts) % 2 == 0:
                checker.error(item.pos, "an action must follow a state")
                return
            self.parts.append(checker.action(item.payload, signature))
            self.items.append(item)

    def universe(self) -> set[str]:
        if self.objects is not None:
            return set(self.objects)
        names: set[str] = set()
        for x in self.parts:
            if isinstance(x, Action):
                names.update(x.args)
            elif x is not None:
                atoms, functions = x
                names.update(a for atom in atoms for a in atom.args)
                names.update(a for f in functions for a in f.args)
        return names

    def close(self, pos: Pos | None) -> None:
        """End the sequence: it was lone states or a trajectory. ``objects:`` stays in force
        until the next ``objects:`` item."""
        parts, items, checker, doc = self.parts, self.items, self.checker, self.doc
        if parts and len(parts) % 2 == 0:
            checker.error(pos or items[-1].pos, "the trajectory ends with an action; "
                                                "expected a state after it")
        elif parts and all(p is not None for p in parts):
            universe = self.universe()
            states = [State(x[0], x[1], universe) for x in parts[::2]]
            actions = tuple(parts[1::2])
            if actions:
                k = len(doc.trajectories)
                doc.trajectories.append(Trajectory(tuple(states), actions))
                self._keys(("trajectory", k), [("trajectory", k, kind, j // 2)
                                               for j, kind in enumerate(_kinds(items))])
            else:
                k = len(doc.states)
                doc.states.extend(states)
                self._keys(None, [("state", k + j) for j in range(len(states))],
                           ("state", k))
        self.parts, self.items = [], []
        self.trajectory_item = None

    def _keys(self, head: tuple | None, keys: list[tuple], objects_owner=None) -> None:
        if head is not None and self.trajectory_item is not None:
            self.keys.set(self.trajectory_item, head)
        if self.objects_item is not None:
            owner = head if head is not None else objects_owner
            self.keys.set(self.objects_item, (*owner, "objects"))
            self.objects_item = None
        for item, key in zip(self.items, keys, strict=True):
            self.keys.set(item, key)


def _kinds(items: list[RawItem]) -> list[str]:
    return [item.kind for item in items]


def _unchecked_rule(action, context, outcomes, noise, references) -> Rule:
    rule = object.__new__(Rule)
    for name, value in (("action", action), ("context", context), ("outcomes", outcomes),
                        ("noise", noise), ("references", references)):
        object.__setattr__(rule, name, value)
    return rule


def _locate(problem: RuleProblem, where: dict[tuple, Pos], fallback: Pos) -> Pos:
    key = problem.where
    while key:
        if key in where:
            return where[key]
        key = key[:-1]
    return fallback
