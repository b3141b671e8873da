"""Reading the NID rule language (grammar in ``nid.lark``) into rule sets, states, data sets
and goals, with every problem of a file reported at once as ``FILE:LINE:COL: error: ...``.

Parsing happens in two passes. Lark turns the text into items with positions; the builder
then resolves the signature (declared in the file's header, or inferred from use when a file
has no header), checks every item against it and constructs the immutable values.
A syntax error does not stop the search for others: the file is re-parsed item by item
(every item starts with a keyword on a new line), so each broken item is reported.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Any

from lark import Lark, Transformer, UnexpectedCharacters, UnexpectedInput, v_args
from lark.exceptions import UnexpectedEOF, UnexpectedToken

from .data import Dataset, Trajectory
from .diagnostics import Diagnostic, InputError, SourceText
from .goals import Goal
from .logic import Action, Atom, Comparison, Literal, State, is_variable
from .rules import DeicticReference as Reference
from .rules import Outcome, Problem, Rule, RuleSet, rule_problems, signature_problems
from .signature import Conjunction, Count, Declaration, Derivation, Signature, TransitiveClosure


@cache
def _lark() -> Lark:
    grammar = resources.files("nidrules").joinpath("nid.lark").read_text(encoding="utf-8")
    return Lark(grammar, parser="lalr", lexer="contextual", propagate_positions=True,
                maybe_placeholders=True, start=["start", "lone_atom"])


# ---- raw items, as the grammar sees them ----------------------------------------------------


@dataclass
class Pos:
    line: int
    column: int


@dataclass
class Loc:
    """A value with the position it was written at."""

    value: Any
    pos: Pos


@dataclass
class RawRule:
    pos: Pos
    action: Loc  # Loc[Atom]
    references: list[tuple[Loc, list[Loc]]]  # (variable, restriction items)
    context: list[Loc]
    outcomes: list[tuple[Loc, Any]]  # (probability, "no change" | "noise" | list[Loc[Literal]])
    default: bool = False


@dataclass
class RawItem:
    kind: str
    pos: Pos
    payload: Any = None


_FRIENDLY = {"NAME": "a name", "NUMBER": "a number", "SIGNED_NUMBER": "a number",
             "$END": "end of file"}


@cache
def _terminal_texts() -> dict[str, str]:
    """How to name each terminal in a message: its literal text, or a word for patterns."""
    texts = {}
    for t in _lark().terminals:
        if t.name in _FRIENDLY:
            texts[t.name] = _FRIENDLY[t.name]
        elif t.pattern.type == "str":
            texts[t.name] = f"'{t.pattern.value}'"
    return texts


_ITEM_KEYWORDS = {f"'{k}'" for k in ("action", "actions", "default", "derived", "functions",
                                       "goal", "objects", "predicates", "rule", "state",
                                       "trajectory")}
_ALTERNATIVE_SPELLINGS = {"'→'", "'←'", "'¬'", "'∀'", "'∃'", "'~'"}


def _describe_expected(expected: set[str]) -> str:
    texts = _terminal_texts()
    names = {texts.get(t, _FRIENDLY.get(t, t.lower())) for t in expected if t != "COMMENT"}
    names -= _ALTERNATIVE_SPELLINGS
    if len(names & _ITEM_KEYWORDS) > 3:
        names = (names - _ITEM_KEYWORDS - {"end of file"}) | {"a new item (rule, state, ...)"}
    return ", ".join(sorted(names)) if names else "something else"


def _pos(meta_or_token) -> Pos:
    return Pos(getattr(meta_or_token, "line", 1), getattr(meta_or_token, "column", 1))


class _ToRaw(Transformer):
    """Lark tree to raw items with positions (no checking here)."""

    def __init__(self, line_offset: int = 0) -> None:
        super().__init__()
        self.offset = line_offset

    def _p(self, meta_or_token) -> Pos:
        p = _pos(meta_or_token)
        return Pos(p.line + self.offset, p.column)

    def start(self, items):
        return list(items)

    @v_args(meta=True)
    def term(self, meta, children):
        tok = children[0]
        return Loc(str(tok), self._p(tok))

    @v_args(meta=True)
    def atom(self, meta, children):
        name, *args = children
        args = [a for a in args if a is not None]
        return Loc((str(name), args), self._p(name))

    @v_args(meta=True)
    def positive(self, meta, children):
        return Loc(("lit", True, children[0]), self._p(meta))

    @v_args(meta=True)
    def negative(self, meta, children):
        return Loc(("lit", False, children[-1]), self._p(meta))

    @v_args(meta=True)
    def comparison(self, meta, children):
        atom, op, value = children
        return Loc(("cmp", atom, str(op), Loc(str(value), self._p(value))), self._p(meta))

    def body(self, children):
        return list(children)

    def variables(self, children):
        return [Loc(str(t), self._p(t)) for t in children]

    @v_args(meta=True)
    def symbol_arity(self, meta, children):
        name, arity = children
        return Loc((str(name), Loc(str(arity), self._p(arity)), None), self._p(name))

    @v_args(meta=True)
    def symbol_typed(self, meta, children):
        name, *types = children
        types = [str(t) for t in types if t is not None]
        return Loc((str(name), None, tuple(types)), self._p(name))

    @v_args(meta=True)
    def section(self, meta, children):
        kw, *symbols = children
        return RawItem(str(kw), self._p(meta), [s for s in symbols if s is not None])

    @v_args(meta=True)
    def objects(self, meta, children):
        return RawItem("objects", self._p(meta), [c for c in children if c is not None])

    @v_args(meta=True)
    def quantified(self, meta, children):
        q, variables, body = children
        return (q, variables, body)

    def forall(self, children):
        return "forall"

    def exists(self, children):
        return "exists"

    @v_args(meta=True)
    def count(self, meta, children):
        variables, body = children
        return ("count", variables, body)

    @v_args(meta=True)
    def closure(self, meta, children):
        return ("closure", Loc(str(children[0]), self._p(children[0])))

    @v_args(meta=True)
    def implicit(self, meta, children):
        return ("implicit", [], children[0])

    @v_args(meta=True)
    def derived(self, meta, children):
        head, definition = children
        return RawItem("derived", self._p(meta), (head, definition))

    @v_args(meta=True)
    def reference(self, meta, children):
        name, body = children
        return (Loc(str(name), self._p(name)), body)

    def references(self, children):
        return list(children)

    @v_args(meta=True)
    def no_change(self, meta, children):
        return "no change"

    @v_args(meta=True)
    def noise(self, meta, children):
        return "noise"

    @v_args(meta=True)
    def changes(self, meta, children):
        return list(children)

    @v_args(meta=True)
    def outcome(self, meta, children):
        prob, body = children
        return (Loc(str(prob), self._p(prob)), body)

    @v_args(meta=True)
    def rule(self, meta, children):
        action, refs, context, *outcomes = children
        return RawRule(self._p(meta), action, refs or [], context or [], outcomes)

    @v_args(meta=True)
    def default(self, meta, children):
        outcomes = [c for c in children if isinstance(c, tuple)]
        return RawRule(self._p(meta), Loc(("default", []), self._p(meta)), [], [], outcomes,
                       default=True)

    @v_args(meta=True)
    def fact_atom(self, meta, children):
        return Loc(("atom", children[0]), self._p(meta))

    @v_args(meta=True)
    def fact_value(self, meta, children):
        atom, _eq, value = children
        return Loc(("value", atom, Loc(str(value), self._p(value))), self._p(meta))

    @v_args(meta=True)
    def state(self, meta, children):
        return RawItem("state", self._p(meta), [c for c in children if c is not None])

    @v_args(meta=True)
    def action(self, meta, children):
        return RawItem("action", self._p(meta), children[0])

    @v_args(meta=True)
    def trajectory(self, meta, children):
        return RawItem("trajectory", self._p(meta))

    @v_args(meta=True)
    def goal(self, meta, children):
        kind, body = children
        return RawItem("goal", self._p(meta), (kind is not None, body or []))


_ITEM_START = re.compile(
    r"^[ \t]*(?:(?:predicates|functions|actions|objects|state|action|goal|goal[ \t]+sum)[ \t]*:"
    r"|(?:derived|rule)[ \t]+[A-Za-z_]|default\b|trajectory\b)"
)


def _syntax_diagnostic(src: SourceText, err: UnexpectedInput, offset: int) -> Diagnostic:
    line, column = err.line + offset, err.column
    if isinstance(err, UnexpectedToken):
        if err.token.type == "$END":
            found = "end of file"
            line, column = len(src.lines) or 1, (len(src.lines[-1]) + 1 if src.lines else 1)
        else:
            found = f"'{err.token}'"
        message = f"unexpected {found}; expected {_describe_expected(err.expected)}"
    elif isinstance(err, UnexpectedCharacters):
        char = src.lines[line - 1][column - 1] if 0 < line <= len(src.lines) else "?"
        message = f"unexpected character '{char}'"
        if err.allowed:
            message += f"; expected {_describe_expected(err.allowed)}"
    elif isinstance(err, UnexpectedEOF):
        line = len(src.lines) or 1
        column = len(src.lines[-1]) + 1 if src.lines else 1
        message = f"unexpected end of file; expected {_describe_expected(set(err.expected))}"
    else:  # pragma: no cover - lark has no other kinds
        message = str(err)
    return src.diagnostic(line, column, message)


def _parse_raw(src: SourceText) -> tuple[list, list[Diagnostic]]:
    parser = _lark()
    try:
        return _ToRaw().transform(parser.parse(src.text, start="start")), []
    except UnexpectedInput:
        pass
    # Re-parse item by item so that every broken item is reported.
    starts = [i for i, line in enumerate(src.lines) if _ITEM_START.match(line)]
    if not starts or starts[0] != 0:
        starts = [0] + starts
    items: list = []
    errors: list[Diagnostic] = []
    for k, begin in enumerate(starts):
        end = starts[k + 1] if k + 1 < len(starts) else len(src.lines)
        chunk = "\n".join(src.lines[begin:end])
        try:
            items.extend(_ToRaw(begin).transform(parser.parse(chunk, start="start")))
        except UnexpectedInput as err:
            errors.append(_syntax_diagnostic(SourceText(chunk, src.path), err, begin))
    # positions inside a chunk are relative to it; rebuild the source lines from the file
    errors = [src.diagnostic(d.line, d.column, d.message) for d in errors]
    return items, errors


# ---- the document ----------------------------------------------------------------------------


@dataclass
class Document:
    """Everything a file defines; a file may hold any mix of items."""

    path: str
    signature: Signature
    rules: RuleSet | None = None
    states: list[State] = field(default_factory=list)
    trajectories: list[Trajectory] = field(default_factory=list)
    goals: list[Goal] = field(default_factory=list)
    has_header: bool = False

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


class _Builder:
    """Raw items to values, with signature resolution and every semantic check."""

    def __init__(self, src: SourceText, external: Signature | None) -> None:
        self.src = src
        self.errors: list[Diagnostic] = []
        self.external = external

    def error(self, pos: Pos, message: str) -> None:
        self.errors.append(self.src.diagnostic(pos.line, pos.column, message))

    # -- signature --

    def build_signature(self, items: list) -> tuple[Signature, bool, bool]:
        decls: dict[str, Declaration] = dict(self.external.declarations) if self.external else {}
        declared_symbols = self.external is not None
        declared_actions = bool(self.external and self.external.primitive("action"))
        kinds = {"predicates": "predicate", "functions": "function", "actions": "action"}
        for item in items:
            if not (isinstance(item, RawItem) and item.kind in kinds):
                continue
            kind = kinds[item.kind]
            if kind == "action":
                declared_actions = True
            else:
                declared_symbols = True
            for sym in item.payload:
                name, arity_loc, types = sym.value
                if arity_loc is not None:
                    if not arity_loc.value.isdigit():
                        self.error(arity_loc.pos, f"arity must be a whole number, "
                                                  f"got {arity_loc.value}")
                        continue
                    arity = int(arity_loc.value)
                else:
                    arity = len(types)
                decl = Declaration(name, arity, kind, types if arity_loc is None else None)
                if name in decls and decls[name] != decl:
                    self.error(sym.pos, f"{name} is declared twice, differently")
                decls[name] = decl
        self.declared_symbols = declared_symbols
        self.declared_actions = declared_actions
        self.decls = decls
        derived = self.external.derived if self.external else ()
        derived = list(derived)
        for item in items:
            if isinstance(item, RawItem) and item.kind == "derived":
                d = self.build_derivation(item)
                if d is not None:
                    if d.name in decls or any(x.name == d.name for x in derived):
                        self.error(item.pos, f"{d.name} is defined twice")
                    else:
                        derived.append(d)
        if not declared_symbols or not declared_actions:
            self.infer(items, derived)
        try:
            signature = Signature(self.decls, tuple(derived))
        except ValueError as e:
            self.error(Pos(1, 1), str(e))
            signature = Signature(self.decls, ())
        return signature, declared_symbols, declared_actions

    def infer(self, items: list, derived: list[Derivation]) -> None:
        """Declare, from their first use, the symbols of a file without a header."""
        defined = {d.name for d in derived}

        def use(name: str, arity: int, kind: str, pos: Pos) -> None:
            if name in defined:
                return
            if kind == "action" and self.declared_actions:
                return
            if kind != "action" and self.declared_symbols:
                return
            if name not in self.decls:
                self.decls[name] = Declaration(name, arity, kind)

        def visit(loc: Loc) -> None:
            v = loc.value
            if v[0] == "lit":
                name, args = v[2].value
                use(name, len(args), "predicate", loc.pos)
            elif v[0] == "cmp":
                name, args = v[1].value
                use(name, len(args), "function", loc.pos)

        for item in items:
            if isinstance(item, RawRule):
                if not item.default:
                    name, args = item.action.value
                    use(name, len(args), "action", item.action.pos)
                for _, restriction in item.references:
                    for x in restriction:
                        visit(x)
                for x in item.context:
                    visit(x)
                for _, body in item.outcomes:
                    if isinstance(body, list):
                        for x in body:
                            visit(x)
            elif isinstance(item, RawItem):
                if item.kind == "derived":
                    head, definition = item.payload
                    if definition[0] == "closure":
                        use(definition[1].value, 2, "predicate", definition[1].pos)
                    else:
                        for x in definition[2]:
                            visit(x)
                elif item.kind == "state":
                    for fact in item.payload:
                        if fact.value[0] == "atom":
                            name, args = fact.value[1].value
                            use(name, len(args), "predicate", fact.pos)
                        else:
                            name, args = fact.value[1].value
                            use(name, len(args), "function", fact.pos)
                elif item.kind == "action":
                    name, args = item.payload.value
                    use(name, len(args), "action", item.payload.pos)
                elif item.kind == "goal":
                    for x in item.payload[1]:
                        visit(x)

    # -- terms, atoms, literals --

    def term(self, loc: Loc, ground: bool) -> str | None:
        t = loc.value
        if t[0].isdigit() and not t.isdigit():
            self.error(loc.pos, f"object {t} is not a name or a whole number")
            return None
        if ground and is_variable(t):
            self.error(loc.pos, f"{t} is a variable (upper-case initial); "
                                "states and goals name objects")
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

    # -- derived predicates --

    def build_derivation(self, item: RawItem) -> Derivation | None:
        head_loc, definition = item.payload
        head = self.atom(head_loc)
        if head is None:
            return None
        n = len(self.errors)
        for a in head_loc.value[1]:
            if not is_variable(a.value):
                self.error(a.pos, f"arguments of a derived predicate's head are variables, "
                                  f"got {a.value}")
        if len(set(head.args)) != len(head.args):
            self.error(head_loc.pos, "the head's variables must be distinct")
        if definition[0] == "closure":
            if len(head.args) != 2:
                self.error(head_loc.pos, "a transitive closure is a binary predicate")
            base = definition[1]
            return TransitiveClosure(head, base.value) if len(self.errors) == n else None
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

    def check_derivations(self, signature: Signature, items: list) -> None:
        for item in items:
            if not (isinstance(item, RawItem) and item.kind == "derived"):
                continue
            head_loc, definition = item.payload
            if definition[0] == "closure":
                base = definition[1]
                decl = signature.symbol(base.value)
                if decl is None:
                    self.error(base.pos, f"undeclared predicate {base.value}")
                elif decl.kind != "predicate" or decl.arity != 2:
                    self.error(base.pos, f"{base.value} must be a binary predicate to take its "
                                         "transitive closure")
                continue
            for b in definition[2]:
                self.check_item_symbols(signature, b)

    def check_item_symbols(self, signature: Signature, loc: Loc) -> None:
        v = loc.value
        if v[0] == "lit":
            name, args = v[2].value
            self.check_symbol(signature, name, len(args), "predicate", v[2].pos)
        else:
            name, args = v[1].value
            self.check_symbol(signature, name, len(args), "function", v[1].pos)

    # -- rules --

    def build_rule(self, raw: RawRule, signature: Signature) -> tuple[Rule | None, tuple | None]:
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

    # -- states, actions, goals --

    def build_state(self, item: RawItem, signature: Signature):
        atoms, functions = [], {}
        ok = True
        for fact in item.payload:
            v = fact.value
            atom = self.atom(v[1], ground=True)
            if atom is None:
                ok = False
                continue
            kind = "predicate" if v[0] == "atom" else "function"
            if not self.check_symbol(signature, atom.predicate, len(atom.args), kind, v[1].pos):
                ok = False
                continue
            if kind == "predicate":
                if signature.is_derived(atom.predicate):
                    self.error(v[1].pos, f"{atom.predicate} is derived: states list primitive "
                                         "atoms only; derived ones are computed")
                    ok = False
                atoms.append(atom)
            else:
                if signature.is_derived(atom.predicate):
                    self.error(v[1].pos, f"{atom.predicate} is derived: it is computed, "
                                         "not given")
                    ok = False
                value = self.number(v[2])
                if atom in functions and functions[atom] != value:
                    self.error(v[1].pos, f"{atom} is given two values")
                    ok = False
                functions[atom] = value
        return (atoms, functions) if ok else None

    def build_action(self, item: RawItem, signature: Signature) -> Action | None:
        atom = self.atom(item.payload, ground=True)
        if atom is None:
            return None
        if (self.declared_actions or signature.primitive("action")) and not self.check_symbol(
                signature, atom.predicate, len(atom.args), "action", item.payload.pos):
            return None
        return Action(atom.predicate, atom.args)

    def build_goal(self, item: RawItem, signature: Signature) -> Goal | None:
        is_sum, body = item.payload
        goal_items = []
        for loc in body:
            x = self.item(loc, ground=True)
            if x is None:
                return None
            n = len(self.errors)
            self.check_item_symbols(signature, loc)
            if len(self.errors) != n:
                return None
            goal_items.append(x)
        return Goal(tuple(goal_items), is_sum)

    # -- the whole file --

    def build(self, items: list) -> Document:
        signature, declared, _ = self.build_signature(items)
        self.check_derivations(signature, items)
        doc = Document(self.src.path, signature, has_header=declared)
        rules: list[Rule] = []
        default: Rule | None = None
        default_seen = False
        seen: dict[tuple, Pos] = {}
        has_rules = False
        objects: set[str] = set()
        run: list = []  # alternating (state parts, objects) / action of the current trajectory

        def close_run(pos: Pos | None) -> None:
            if not run:
                return
            if isinstance(run[-1], Action):
                self.error(pos or Pos(1, 1), "the trajectory ends with an action; expected a "
                                             "state after it")
                run.clear()
                return
            universe = set(objects)
            for x in run:
                if isinstance(x, Action):
                    universe.update(x.args)
                elif x is not None:
                    atoms, functions = x
                    universe.update(a for atom in atoms for a in atom.args)
                    universe.update(a for f in functions for a in f.args)
            states = [State(x[0], x[1], universe) for x in run[::2] if x is not None]
            actions = [x for x in run[1::2]]
            if len(states) == len(run[::2]) and all(a is not None for a in actions):
                if actions:
                    doc.trajectories.append(Trajectory(tuple(states), tuple(actions)))
                else:
                    doc.states.extend(states)
            run.clear()

        last_pos: Pos | None = None
        for item in items:
            if isinstance(item, RawRule):
                has_rules = True
                rule, key = self.build_rule(item, signature)
                if item.default:
                    if default_seen:
                        self.error(item.pos, "a rule set has exactly one default rule; "
                                             "this is a second one")
                    default_seen = True
                    default = rule
                    continue
                if key is not None and key in seen:
                    self.error(item.pos, f"duplicate rule: the rule at line {seen[key].line} "
                                         "has the same action, references and context")
                    continue
                if key is not None:
                    seen[key] = item.pos
                if rule is not None:
                    rules.append(rule)
            elif isinstance(item, RawItem):
                last_pos = item.pos
                if item.kind == "objects":
                    close_run(item.pos)
                    objects = set()
                    for t in item.payload:
                        name = self.term(t, ground=True)
                        if name is not None:
                            objects.add(name)
                elif item.kind == "state":
                    if run and not isinstance(run[-1], Action):
                        close_run(item.pos)
                    run.append(self.build_state(item, signature))
                elif item.kind == "action":
                    if not run or isinstance(run[-1], Action):
                        self.error(item.pos, "an action must follow a state")
                        continue
                    run.append(self.build_action(item, signature))
                elif item.kind == "trajectory":
                    close_run(item.pos)
                elif item.kind == "goal":
                    goal = self.build_goal(item, signature)
                    if goal is not None:
                        doc.goals.append(goal)
        close_run(last_pos)
        if has_rules and not self.errors:
            doc.rules = RuleSet(tuple(rules), default or Rule.default(), signature)
        return doc


def _unchecked_rule(action, context, outcomes, noise, references) -> Rule:
    rule = object.__new__(Rule)
    for name, value in (("action", action), ("context", context), ("outcomes", outcomes),
                        ("noise", noise), ("references", references)):
        object.__setattr__(rule, name, value)
    return rule


def _locate(problem: Problem, where: dict[tuple, Pos], fallback: Pos) -> Pos:
    key = problem.where
    while key:
        if key in where:
            return where[key]
        key = key[:-1]
    return fallback


# ---- public entry points ---------------------------------------------------------------------


def parse_document(text: str, path: str = "<string>",
                   signature: Signature | None = None) -> Document:
    """Parse any file of the language; raises :class:`InputError` with every problem found.

    ``signature`` supplies declarations from elsewhere (a state file read against a rule
    file's symbols); the file's own header may add to them.
    """
    src = SourceText(text, path)
    items, errors = _parse_raw(src)
    builder = _Builder(src, signature)
    doc = builder.build(items)
    errors += builder.errors
    if errors:
        raise InputError(errors)
    return doc


def _wrong_kind(doc: Document, what: str):
    holds = "only declarations" if doc.kind == "symbols" else f"a {doc.kind} file's content"
    raise InputError([Diagnostic(doc.path, 0, 0, f"expected {what}, but the file holds {holds}")])


def parse_rules(text: str, path: str = "<string>", signature: Signature | None = None) -> RuleSet:
    doc = parse_document(text, path, signature)
    if doc.rules is None:
        _wrong_kind(doc, "rules")
    return doc.rules


def parse_state(text: str, path: str = "<string>", signature: Signature | None = None) -> State:
    doc = parse_document(text, path, signature)
    if len(doc.states) != 1 or doc.trajectories:
        _wrong_kind(doc, "exactly one state")
    return doc.states[0]


def parse_data(text: str, path: str = "<string>", signature: Signature | None = None) -> Dataset:
    doc = parse_document(text, path, signature)
    if not doc.trajectories:
        _wrong_kind(doc, "a transition data set (states with actions between them)")
    return doc.dataset()


def parse_goal(text: str, path: str = "<string>", signature: Signature | None = None) -> Goal:
    doc = parse_document(text, path, signature)
    if len(doc.goals) != 1:
        _wrong_kind(doc, "exactly one goal")
    return doc.goals[0]


def _parse_fragment(keyword: str, text: str, path: str, signature: Signature | None) -> Document:
    """Parse a command-line fragment (an action, a goal) as if it followed ``keyword``."""
    prefix = f"{keyword}: "
    try:
        return parse_document(prefix + text, path, signature)
    except InputError as e:
        shifted = [Diagnostic(d.path, d.line, max(d.column - len(prefix), 1), d.message,
                              text if d.line == 1 else d.source_line) for d in e.diagnostics]
        raise InputError(shifted) from None


def parse_action(text: str, signature: Signature | None = None,
                 path: str = "<action>") -> Action:
    """A ground action written as on the command line: ``grab(a)``."""
    src = SourceText(text, path)
    try:
        tree = _lark().parse(text, start="lone_atom")
    except UnexpectedInput as err:
        raise InputError([_syntax_diagnostic(src, err, 0)]) from None
    loc = _ToRaw().transform(tree).children[0]
    builder = _Builder(src, signature)
    builder.declared_actions = bool(signature and signature.primitive("action"))
    action = builder.build_action(RawItem("action", loc.pos, loc), signature or Signature())
    if builder.errors:
        raise InputError(builder.errors)
    return action


def parse_goal_text(text: str, signature: Signature | None = None,
                    path: str = "<goal>") -> Goal:
    """An inline goal such as ``on(a, b), on(b, c)``."""
    doc = _parse_fragment("goal", text, path, signature)
    return doc.goals[0]


def read_text(path: str | Path) -> str:
    """A file's text; a missing or unreadable file is an :class:`InputError`, not a traceback."""
    try:
        return Path(path).read_text(encoding="utf-8")
    except OSError as e:
        raise InputError([Diagnostic(str(path), 0, 0, f"cannot read file: {e.strerror}")]) from None
    except UnicodeDecodeError as e:
        raise InputError([Diagnostic(str(path), 0, 0, f"not UTF-8 text ({e.reason})")]) from None


def load(path: str | Path, signature: Signature | None = None) -> Document:
    return parse_document(read_text(path), str(path), signature)

