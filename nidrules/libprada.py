"""Reading and writing libPRADA 1.2's files: ``symbols.dat``, ``rules.dat``, ``state.dat`` and
the learner's data files (a state line, an action line, a state line, ...).

libPRADA's formats are line-based: literals are ``on(X Y)`` or ``on(66,72)``, negations start
with ``-``, function values read ``size(65)=1``, an empty context is ``--`` and the special
outcomes are ``<no-change>`` and ``<noise>``. Variables in a rule's context that are not action
arguments are deictic references; explicit ``{Y: ...}`` references of our language are written
into the context when that keeps the meaning (the variable occurs in no other context literal),
and refused otherwise. libPRADA objects are integers: names are numbered on writing and the
numbering is kept in a ``# objects:`` comment, so that reading the file back restores them.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass

from .data import Dataset, Trajectory
from .diagnostics import Diagnostic, InputError, SourceText
from .logic import (
    Action,
    Atom,
    Comparison,
    ContextItem,
    Literal,
    State,
    format_number,
    is_variable,
    object_sort_key,
)
from .rules import InvalidRule, Outcome, Rule, RuleSet, signature_problems
from .signature import Conjunction, Count, Declaration, Signature, TransitiveClosure

VARIABLE_ORDER = ("X", "Y", "Z", "V", "W", "U")  # libPRADA's names of variables 0, 1, 2, ...

_LITERAL = re.compile(
    r"(?P<neg>-)?(?P<name>[A-Za-z_]\w*)\((?P<args>[^()]*)\)"
    r"(?:(?P<op>!=|<=|>=|=|<|>)(?P<value>[-+]?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?))?"
)
_OBJECTS_COMMENT = re.compile(r"^#\s*objects:\s*(.*)$")


@dataclass
class _Token:
    item: ContextItem
    column: int


class _Reader:
    """Shared line handling: positions, comments and literal parsing with diagnostics."""

    def __init__(self, text: str, path: str) -> None:
        self.src = SourceText(text, path)
        self.errors: list[Diagnostic] = []
        self.names: dict[str, str] = {}
        for line in self.src.lines:
            m = _OBJECTS_COMMENT.match(line.strip())
            if m:
                for pair in m.group(1).split():
                    number, _, name = pair.partition("=")
                    if number and name:
                        self.names[number] = name

    def error(self, line: int, column: int, message: str) -> None:
        self.errors.append(self.src.diagnostic(line, column, message))

    def lines(self) -> Iterable[tuple[int, str]]:
        """(line number, text) of the lines that are neither blank nor comments."""
        for i, raw in enumerate(self.src.lines, start=1):
            text = raw.split("#", 1)[0] if not raw.lstrip().startswith("#") else ""
            if text.strip():
                yield i, text

    def literals(self, line: int, text: str, ground: bool) -> list[_Token]:
        out = []
        pos = 0
        while pos < len(text):
            if text[pos] in " \t,\r":
                pos += 1
                continue
            m = _LITERAL.match(text, pos)
            if m is None:
                end = pos
                while end < len(text) and not text[end].isspace():
                    end += 1
                self.error(line, pos + 1, f"cannot read '{text[pos:end]}' as a literal; "
                                          "expected name(args), -name(args) or f(args)=value")
                pos = end
                continue
            args = tuple(self.object(a) if ground else a
                         for a in re.split(r"[\s,]+", m.group("args").strip()) if a)
            atom = Atom(m.group("name"), args)
            if ground and any(is_variable(a) for a in args):
                self.error(line, pos + 1, f"{atom} is not ground")
            if m.group("op"):
                if m.group("neg"):
                    self.error(line, pos + 1, "a function value cannot be negated")
                out.append(_Token(Comparison(atom, m.group("op"), float(m.group("value"))),
                                  pos + 1))
            else:
                out.append(_Token(Literal(atom, not m.group("neg")), pos + 1))
            pos = m.end()
        return out

    def object(self, name: str) -> str:
        return self.names.get(name, name)

    def raise_errors(self) -> None:
        if self.errors:
            raise InputError(self.errors)


# ---- symbols.dat -----------------------------------------------------------------------------


def read_symbols(text: str, path: str = "symbols.dat") -> Signature:
    """libPRADA symbol definitions: primitive, action, conjunction, transclosure and count."""
    reader = _Reader(text, path)
    decls: dict[str, Declaration] = {}
    derived = []
    for n, line in reader.lines():
        stripped = line.strip()
        if stripped.startswith("["):
            reader.error(n, 1, "argument type sections are not supported")
            break
        head, _, definition = stripped.partition("<--")
        fields = head.split()
        if len(fields) < 4 or not fields[1].isdigit():
            reader.error(n, 1, "expected 'name arity type range [<-- definition]'")
            continue
        name, arity, kind, value_range = fields[0], int(fields[1]), fields[2], fields[3]
        column = line.find("<--") + 4
        if kind == "action":
            decls[name] = Declaration(name, arity, "action")
        elif kind == "primitive":
            decls[name] = Declaration(name, arity,
                                      "predicate" if value_range == "binary" else "function")
        elif kind in ("conjunction", "count"):
            words = definition.split()
            quantifier = "exists"
            while words and words[0][:1].isupper() and "(" not in words[0]:
                word = words.pop(0)
                if word == "All":
                    quantifier = "forall"
                elif word == "Num":
                    quantifier = "count"
            tokens = reader.literals(n, " ".join(words), ground=False)
            head_vars = VARIABLE_ORDER[:arity]
            body = tuple(t.item for t in tokens)
            free = tuple(sorted({v for b in body for v in b.variables()} - set(head_vars),
                                key=_variable_key))
            head_atom = Atom(name, head_vars)
            if kind == "count":
                derived.append(Count(head_atom, free, body))
            else:
                derived.append(Conjunction(head_atom, "forall" if quantifier == "forall"
                                           else "exists", free, body))
        elif kind == "transclosure":
            words = definition.split()
            if len(words) != 2 or words[0] != "+":
                reader.error(n, column, "expected '<-- + base' for a transitive closure")
                continue
            derived.append(TransitiveClosure(Atom(name, ("X", "Y")), words[1]))
        else:
            reader.error(n, len(fields[0]) + len(fields[1]) + 3,
                         f"symbol type '{kind}' is not supported (supported: primitive, action, "
                         "conjunction, transclosure, count)")
    reader.raise_errors()
    try:
        return Signature(decls, tuple(derived))
    except ValueError as e:
        raise InputError([Diagnostic(path, 0, 0, str(e))]) from None


def _variable_key(v: str) -> tuple:
    return (VARIABLE_ORDER.index(v), "") if v in VARIABLE_ORDER else (len(VARIABLE_ORDER), v)


def write_symbols(signature: Signature) -> str:
    lines = []
    for d in signature.declarations.values():
        kind = "action" if d.kind == "action" else "primitive"
        value_range = "integers" if d.kind == "function" else "binary"
        lines.append(f"{d.name} {d.arity} {kind} {value_range}")
    for d in signature.derived:
        mapping = _libprada_variables(d.head.args, _derived_variables(d))
        arity = len(d.head.args)
        if isinstance(d, TransitiveClosure):
            lines.append(f"{d.name} {arity} transclosure binary <-- + {d.base}")
        elif isinstance(d, Count):
            body = d.body
            if len(body) != 1 or not isinstance(body[0], Literal) or not body[0].positive:
                # libPRADA counts one positive literal: name the conjunction and count that.
                aux = Atom(f"{d.name}_body", d.head.args + d.variables)
                lines.append(f"{aux.predicate} {len(aux.args)} conjunction binary <-- "
                             f"{_write_items(body, mapping)}")
                body = (Literal(aux),)
            names = " ".join(mapping[v] for v in d.variables)
            lines.append(f"{d.name} {arity} count integers <-- Num {names}  "
                         f"{_write_items(body, mapping)}")
        else:
            prefix = ("All " if d.quantifier == "forall" else "Ex ") if d.variables else ""
            names = " ".join(mapping[v] for v in d.variables)
            lines.append(f"{d.name} {arity} conjunction binary <-- {prefix}{names}  "
                         f"{_write_items(d.body, mapping)}".replace("<--   ", "<-- "))
    return "\n".join(lines) + "\n"


def _derived_variables(d) -> list[str]:
    if isinstance(d, TransitiveClosure):
        return []
    return list(d.variables)


def _libprada_variables(head: Iterable[str], others: Iterable[str]) -> dict[str, str]:
    """Rename variables to libPRADA's X, Y, Z, V, W, U in order (head arguments first)."""
    order = list(head) + [v for v in others if v not in head]
    if len(order) > len(VARIABLE_ORDER):
        raise ValueError(f"libPRADA names at most {len(VARIABLE_ORDER)} variables; "
                         f"got {len(order)}")
    return dict(zip(order, VARIABLE_ORDER, strict=False))


def _write_atom(atom: Atom, mapping: dict[str, str], sep: str = " ") -> str:
    return f"{atom.predicate}({sep.join(mapping.get(a, a) for a in atom.args)})"


def _write_items(items, mapping: dict[str, str], sep: str = " ") -> str:
    out = []
    for i in items:
        if isinstance(i, Literal):
            out.append(("" if i.positive else "-") + _write_atom(i.atom, mapping, sep))
        else:
            out.append(f"{_write_atom(i.function, mapping, sep)}{i.operator}"
                       f"{format_number(i.value)}")
    return " ".join(out)


# ---- rules.dat ------------------------------------------------------------------------------


def read_rules(text: str, path: str = "rules.dat", signature: Signature | None = None) -> RuleSet:
    """A libPRADA rule file; the signature (from ``symbols.dat``) checks and completes it."""
    reader = _Reader(text, path)
    blocks: list[dict] = []
    section = None
    for n, line in reader.lines():
        word = line.strip()
        if word in ("ACTION:", "CONTEXT:", "OUTCOMES:"):
            if word == "ACTION:":
                blocks.append({"line": n, "ACTION:": [], "CONTEXT:": [], "OUTCOMES:": []})
            elif not blocks:
                reader.error(n, 1, f"{word} before the first ACTION:")
                continue
            section = word
            continue
        if section is None or not blocks:
            reader.error(n, 1, "expected ACTION:, CONTEXT: or OUTCOMES:")
            continue
        blocks[-1][section].append((n, line))
    rules: list[Rule] = []
    rule_lines: list[int] = []
    default: Rule | None = None
    default_line = 0
    for block in blocks:
        rule = _read_rule(reader, block)
        if rule is None:
            continue
        if rule.is_default:
            if default is not None:
                reader.error(block["line"], 1, "a second default() rule")
            default, default_line = rule, block["line"]
        else:
            rules.append(rule)
            rule_lines.append(block["line"])
    if signature is not None:
        for rule, line in zip([*rules, default], [*rule_lines, default_line], strict=True):
            for problem in signature_problems(rule, signature) if rule is not None else ():
                reader.error(line, 1, problem.message)
    reader.raise_errors()
    signature = signature if signature is not None else _infer_signature(rules)
    try:
        return RuleSet(tuple(rules), default or Rule.default(), signature)
    except InvalidRule as e:
        raise InputError([Diagnostic(path, 0, 0, str(e))]) from None


def _read_rule(reader: _Reader, block: dict) -> Rule | None:
    n0 = len(reader.errors)
    action_lines = block["ACTION:"]
    if len(action_lines) != 1:
        reader.error(block["line"], 1, "ACTION: must be followed by exactly one action line")
        return None
    n, text = action_lines[0]
    tokens = reader.literals(n, text, ground=False)
    if len(tokens) != 1 or not isinstance(tokens[0].item, Literal) or not tokens[0].item.positive:
        reader.error(n, 1, "expected one action such as grab(X)")
        return None
    atom = tokens[0].item.atom
    action = Action(atom.predicate, atom.args)
    context: list[ContextItem] = []
    for n, text in block["CONTEXT:"]:
        if text.strip() == "--":
            continue
        context.extend(t.item for t in reader.literals(n, text, ground=False))
    outcomes, noise = [], 0.0
    for n, text in block["OUTCOMES:"]:
        head, _, rest = text.strip().partition(" ")
        try:
            p = float(head)
        except ValueError:
            reader.error(n, text.find(head) + 1, f"expected a probability, found '{head}'")
            continue
        rest = rest.strip()
        if rest == "<noise>":
            noise += p
        elif rest in ("<no-change>", ""):
            outcomes.append(Outcome(p))
        else:
            offset = text.find(rest)
            tokens = reader.literals(n, " " * offset + rest, ground=False)
            outcomes.append(Outcome(p, tuple(t.item for t in tokens)))
    if len(reader.errors) != n0:
        return None
    if action.name == "default":
        action = Action("default")
    try:
        return Rule(action, tuple(context), tuple(outcomes), noise)
    except InvalidRule as e:
        for problem in e.problems:
            reader.error(block["line"], 1, problem.message)
        return None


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


def write_rules(rules: RuleSet) -> str:
    blocks = [_write_rule(rules.default)] + [_write_rule(r) for r in rules.rules]
    return "\n\n".join(blocks) + "\n"


def _write_rule(rule: Rule) -> str:
    context = list(rule.context)
    for ref in rule.references:
        others = [i for i in rule.context
                  + tuple(x for r in rule.references if r is not ref for x in r.restriction)]
        if any(ref.variable in i.variables() for i in others):
            raise ValueError(
                f"rule {rule.action}: the deictic reference {{{ref.variable}: ...}} cannot be "
                "written in libPRADA's format without changing its meaning (the variable occurs "
                "in other context literals)")
        context = list(ref.restriction) + context
    variables = rule.variables()
    if all(v in VARIABLE_ORDER for v in variables):
        mapping = {v: v for v in variables}
    else:
        mapping = _libprada_variables(rule.action.args, variables)
    action = "default()" if rule.is_default else _write_atom(
        Atom(rule.action.name, rule.action.args), mapping)
    lines = ["ACTION:", f"  {action}", "CONTEXT:",
             f"  {_write_items(context, mapping) if context else '--'}", "OUTCOMES:"]
    for o in rule.outcomes:
        body = _write_items(o.changes, mapping) if o.changes else "<no-change>"
        lines.append(f"  {format_number(o.probability)} {body}")
    if rule.noise > 0 or not rule.outcomes:
        lines.append(f"  {format_number(rule.noise)} <noise>")
    return "\n".join(lines)


# ---- states and data ------------------------------------------------------------------------


def _state_from_tokens(reader: _Reader, n: int, tokens: list[_Token],
                       signature: Signature | None):
    atoms, functions = [], {}
    for t in tokens:
        item = t.item
        if isinstance(item, Comparison):
            if item.operator != "=":
                reader.error(n, t.column, "a state gives function values with '='")
                continue
            name = item.function.predicate
            decl = signature.symbol(name) if signature else None
            if signature is not None and decl is None:
                reader.error(n, t.column, f"undeclared function {name}")
            elif signature is not None and signature.is_derived(name):
                continue  # recomputed from the symbol definitions
            functions[item.function] = item.value
            continue
        name = item.atom.predicate
        if signature is not None:
            decl = signature.symbol(name)
            if decl is None:
                reader.error(n, t.column, f"undeclared predicate {name}")
                continue
            if decl.arity != len(item.atom.args):
                reader.error(n, t.column, f"{name} takes {decl.arity} arguments, "
                                          f"given {len(item.atom.args)}")
                continue
            if signature.is_derived(name):
                continue  # libPRADA lists derived atoms; ours are recomputed
        if item.positive:
            atoms.append(item.atom)
        elif item.atom in atoms:
            reader.error(n, t.column, f"{item.atom} is both true and false")
    return atoms, functions


def read_state(text: str, path: str = "state.dat", signature: Signature | None = None) -> State:
    """A libPRADA state: its (first) line of ground literals."""
    reader = _Reader(text, path)
    lines = list(reader.lines())
    if not lines:
        reader.error(0, 0, "the file holds no state")
        reader.raise_errors()
    atoms, functions = [], {}
    for n, text_line in lines:
        if text_line.strip() == "--":  # an empty state, as written by write_state
            continue
        a, f = _state_from_tokens(reader, n, reader.literals(n, text_line, ground=True),
                                  signature)
        atoms += a
        functions.update(f)
    reader.raise_errors()
    return State(atoms, functions)


def read_data(text: str, path: str = "data.dat", signature: Signature | None = None) -> Dataset:
    """A libPRADA learner data file: state, action, state, action, ..., state (one per line)."""
    reader = _Reader(text, path)
    parts: list = []
    for k, (n, line) in enumerate(reader.lines()):
        tokens = [] if line.strip() == "--" else reader.literals(n, line, ground=True)
        if k % 2 == 0:
            parts.append(_state_from_tokens(reader, n, tokens, signature))
        else:
            if len(tokens) != 1 or not isinstance(tokens[0].item, Literal):
                reader.error(n, 1, "expected an action line such as grab(66)")
                parts.append(None)
                continue
            atom = tokens[0].item.atom
            if signature is not None and signature.primitive("action"):
                decl = signature.symbol(atom.predicate)
                if decl is None or decl.kind != "action":
                    reader.error(n, 1, f"undeclared action {atom.predicate}")
            parts.append(Action(atom.predicate, atom.args))
    if parts and len(parts) % 2 == 0:
        reader.error(len(reader.src.lines), 1, "the data end with an action; expected a state")
    if not parts:
        reader.error(0, 0, "the file holds no data")
    reader.raise_errors()
    universe = {a for atoms, fns in parts[::2] for x in atoms for a in x.args}
    universe |= {a for atoms, fns in parts[::2] for x in fns for a in x.args}
    universe |= {a for act in parts[1::2] for a in act.args}
    states = tuple(State(atoms, fns, universe) for atoms, fns in parts[::2])
    sig = signature if signature is not None else _infer_data_signature(parts)
    return Dataset((Trajectory(states, tuple(parts[1::2])),), sig)


def _infer_data_signature(parts: list) -> Signature:
    decls: dict[str, Declaration] = {}
    for k, part in enumerate(parts):
        if k % 2:
            decls.setdefault(part.name, Declaration(part.name, len(part.args), "action"))
        else:
            for atom in part[0]:
                decls.setdefault(atom.predicate, Declaration(atom.predicate, len(atom.args)))
            for fn in part[1]:
                decls.setdefault(fn.predicate, Declaration(fn.predicate, len(fn.args),
                                                           "function"))
    return Signature(decls)


def _numbering(objects: Iterable[str]) -> dict[str, str]:
    """Objects to libPRADA's integer ids: integers stay, names get the next free numbers."""
    objects = sorted(set(objects), key=object_sort_key)
    taken = {int(o) for o in objects if o.isdigit()}
    mapping, nxt = {}, 1
    for o in objects:
        if o.isdigit():
            mapping[o] = o
            continue
        while nxt in taken:
            nxt += 1
        mapping[o] = str(nxt)
        taken.add(nxt)
    return mapping


def _objects_comment(mapping: dict[str, str]) -> list[str]:
    renamed = [f"{num}={name}" for name, num in mapping.items() if num != name]
    return [f"# objects: {' '.join(renamed)}"] if renamed else []


def _state_line(state: State, mapping: dict[str, str]) -> str:
    atoms = sorted(state.atoms, key=lambda a: (a.predicate, [object_sort_key(x) for x in a.args]))
    parts = [_write_atom(a, mapping, ",") for a in atoms]
    parts += [f"{_write_atom(f, mapping, ',')}={format_number(v)}"
              for f, v in sorted(state.functions.items())]
    return " ".join(parts)


def write_state(state: State) -> str:
    """The state on one line (``--`` for a state where nothing holds)."""
    mapping = _numbering(state.objects)
    line = _state_line(state, mapping) or "--"
    return "\n".join(_objects_comment(mapping) + [line]) + "\n"


def write_data(data: Dataset) -> str:
    if len(data.trajectories) != 1:
        raise ValueError(f"a libPRADA data file holds one sequence; this data set has "
                         f"{len(data.trajectories)} trajectories")
    traj = data.trajectories[0]
    mapping = _numbering(traj.objects)
    lines = _objects_comment(mapping)
    for i, state in enumerate(traj.states):
        lines.append(_state_line(state, mapping) or "--")
        if i < len(traj.actions):
            lines.append(_write_atom(Atom(traj.actions[i].name, traj.actions[i].args), mapping))
    return "\n".join(lines) + "\n"
