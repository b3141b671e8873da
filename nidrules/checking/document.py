"""A checked file (:class:`Document`) built from its items: the signature resolved first
(:mod:`.declarations`), then every item checked against it (:mod:`.items`).

States and actions come in sequences (``objects:``, ``state:``, ``action:`` items up to the
next ``trajectory`` or ``objects:``): lone states, or a trajectory. An ``objects:`` item
names the objects of what follows, until the next one: the universe its states, actions and
goals may name (the objects it lists must be among those a caller allows).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from cliargs import Diagnostic, SourceText

from ..data import Dataset, Trajectory
from ..goals import AnyGoal
from ..logic import Action, State
from ..rules import Rule, RuleSet
from ..signature import Signature
from ..syntax import Comment, Parsed, Pos, RawItem, RawRule
from .declarations import SECTION_KINDS, resolve_signature
from .items import action, facts, goal, rule
from .report import Report
from .terms import Universe, term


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


def check_document(parsed: Parsed, src: SourceText, external: Signature | None = None,
                   objects: Universe = None) -> tuple[Document, list[Diagnostic]]:
    """The document of a file's items and every problem found in them; ``external``:
    declarations from elsewhere; ``objects``: the only objects its ground atoms may name."""
    report = Report(src)
    return _build(parsed, report, external, objects), report.errors


def _build(parsed: Parsed, report: Report, external: Signature | None,
           objects: Universe) -> Document:
    items = parsed.items
    resolved = resolve_signature(items, report, external)
    signature = resolved.signature
    doc = Document(report.src.path, signature, own=resolved.own, items=len(items))
    keys = _Keys()
    rules = _Rules(report, keys)
    run = _Run(report, doc, keys, resolved.actions_declared)
    universe = objects
    for item in items:
        if isinstance(item, RawRule):
            rules.add(item, signature)
        elif item.kind in SECTION_KINDS:
            keys.set(item, ("section", item.kind))
        elif item.kind == "derived":
            keys.set(item, ("derived", item.payload[0].value[0]))
        elif item.kind == "goal":
            keys.set(item, ("goal", len(doc.goals)))
            checked = goal(report, item, signature, universe)
            if checked is not None:
                doc.goals.append(checked)
        elif item.kind == "objects":
            universe = run.set_objects(item, objects)
        else:
            run.add(item, signature, universe)
    run.close(None)
    if rules.found and not report.errors:
        doc.rules = RuleSet(tuple(rules.rules), rules.default or Rule.default(), signature)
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


class _Rules:
    """The rules of a file: one default rule at most, no two with the same action,
    references and context."""

    def __init__(self, report: Report, keys: _Keys) -> None:
        self.report, self.keys = report, keys
        self.found = False
        self.rules: list[Rule] = []
        self.default: Rule | None = None
        self.seen: dict[tuple, Pos] = {}

    def add(self, item: RawRule, signature: Signature) -> None:
        self.found = True
        checked, key = rule(self.report, item, signature)
        if item.default:
            if self.keys.has(("default",)):
                self.report.error(item.pos, "a rule set has exactly one default rule; "
                                            "this is a second one")
            self.keys.set(item, ("default",))
            self.default = checked
            return
        if key is not None and key in self.seen:
            self.report.error(item.pos, f"duplicate rule: the rule at line "
                                        f"{self.seen[key].line} has the same action, "
                                        "references and context")
            return
        if key is not None:
            self.seen[key] = item.pos
        self.keys.set(item, ("rule", len(self.rules)))
        if checked is not None:
            self.rules.append(checked)


class _Run:
    """The states and actions of one sequence: lone states, or a trajectory."""

    def __init__(self, report: Report, doc: Document, keys: _Keys,
                 actions_declared: bool) -> None:
        self.report, self.doc, self.keys = report, doc, keys
        self.actions_declared = actions_declared
        self.parts: list = []  # alternating (atoms, functions) | None and Action | None
        self.items: list[RawItem] = []
        self.objects: set[str] | None = None
        self.objects_item: RawItem | None = None
        self.trajectory_item: RawItem | None = None

    def set_objects(self, item: RawItem, allowed: Universe) -> frozenset[str]:
        """An ``objects:`` item ends the sequence before it; its objects (each of
        ``allowed``, when given) are the universe of what follows."""
        self.close(item.pos)
        self.objects, self.objects_item = set(), item
        for t in item.payload:
            name = term(self.report, t, ground=True, universe=allowed)
            if name is None:
                continue
            if name in self.objects:
                self.report.error(t.pos, f"object {name} is listed twice")
            self.objects.add(name)
        return frozenset(self.objects)

    def add(self, item: RawItem, signature: Signature, universe: Universe) -> None:
        """A ``trajectory``, ``state:`` or ``action:`` item, naming objects of ``universe``."""
        if item.kind == "trajectory":
            self.close(item.pos)
            self.trajectory_item = item
        elif item.kind == "state":
            if len(self.parts) % 2 == 1:  # a state after a state: those before are done
                self.close(item.pos)
            self.parts.append(facts(self.report, item.payload, signature, universe))
            self.items.append(item)
        elif item.kind == "action":
            if len(self.parts) % 2 == 0:
                self.report.error(item.pos, "an action must follow a state")
                return
            self.parts.append(action(self.report, item.payload, signature, universe,
                                     self.actions_declared))
            self.items.append(item)

    def state_objects(self) -> set[str]:
        """The objects of the sequence's states: the ``objects:`` item's, else those named."""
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
        parts, items, doc = self.parts, self.items, self.doc
        if parts and len(parts) % 2 == 0:
            self.report.error(pos or items[-1].pos, "the trajectory ends with an action; "
                                                    "expected a state after it")
        elif parts and all(p is not None for p in parts):
            objects = self.state_objects()
            states = [State(x[0], x[1], objects) for x in parts[::2]]
            actions = tuple(parts[1::2])
            if actions:
                k = len(doc.trajectories)
                doc.trajectories.append(Trajectory(tuple(states), actions))
                self._keys(("trajectory", k), [("trajectory", k, item.kind, j // 2)
                                               for j, item in enumerate(items)])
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
