"""Reading PPDDL 1.0 text (Younes & Littman 2004) with the ``pddl`` package, extended by what
it lacks.

``pddl`` (a lark grammar and transformers to typed PDDL objects) reads PDDL 3.1 domains and
problems with ``oneof`` effects, but not PPDDL's probabilistic ones. This module extends its
own grammar (lark's ``%extend`` and ``%override``) and transformers by only that:

* the effect ``(probabilistic p1 e1 p2 e2 ...)``, anywhere an effect may stand, and inside
  ``when`` (PPDDL allows any effect there; ``pddl`` only literals);
* probabilities written as ``0.5``, ``.5``, ``1`` or ``1/3``;
* the requirements ``:probabilistic-effects`` and ``:rewards`` and a problem's
  ``(:goal-reward N)`` (IPPC problems carry one);
* actions without ``:parameters`` (PDDL lets an action leave them out; the IPPC tire worlds'
  ``changetire`` does);
* what pddlgym's files do: typing, equality, negative and quantified preconditions and
  conditional effects used without declaring them (read as if declared: the importer checks
  what has a NID form itself, at its place), ``:goal`` before ``:init``, and the comment
  ``; (:actions NAME ...)`` naming the domain's action predicates (:attr:`Read.actions`).

:func:`parse_file` reads a file of several definitions (the IPPC-2008 files hold a domain
and a problem each), every one at its own line and column in the file.

Errors come back as :class:`cliargs.FileError` at the file's line and column:
syntax errors where lark stopped, semantic ones (an undeclared constant, a missing
requirement) at the expression being read. Every value read keeps its position
(:attr:`Reader.positions`), so that mapping it to NID rules can refuse at the right place.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass, replace
from fractions import Fraction
from functools import cache
from typing import Any

from lark import Lark, Tree, UnexpectedInput
from lark.exceptions import VisitError
from pddl.core import Domain, Problem
from pddl.exceptions import PDDLError
from pddl.logic.base import Or
from pddl.parser import GRAMMAR_FILE, PARSERS_DIRECTORY
from pddl.parser.domain import DomainTransformer
from pddl.parser.problem import ProblemTransformer
from pddl.requirements import Requirements, _extend_domain_requirements

from cliargs import FileError, SourceText

EXTENSION = r"""
%extend c_effect: LPAR PROBABILISTIC (probability effect)+ RPAR
%override cond_effect: effect
%override action_def: LPAR ACTION NAME (PARAMETERS action_parameters | no_parameters) action_body_def RPAR
no_parameters:
%extend require_key: PROBABILISTIC_EFFECTS | REWARDS
%override problem_def: LPAR PROBLEM (NAME | NUMBER) RPAR
%override problem: LPAR DEFINE problem_def problem_domain [requirements] [objects] (init goal | goal init) [goal_reward] [metric_spec] RPAR
goal_reward: LPAR GOAL_REWARD PROBABILITY RPAR
probability: PROBABILITY
PROBABILISTIC: "probabilistic"
PROBABILISTIC_EFFECTS: ":probabilistic-effects"
REWARDS: ":rewards"
GOAL_REWARD: ":goal-reward"
PROBABILITY: /(\d+(\.\d*)?|\.\d+)(\/\d+)?/
"""  # noqa: E501
OUR_REQUIREMENTS = frozenset({":probabilistic-effects", ":rewards"})
# What pddlgym's domains use without declaring it (none of it changes what a file means).
IMPLIED_REQUIREMENTS = frozenset({Requirements.ADL, Requirements.TYPING, Requirements.EQUALITY})


@dataclass(frozen=True)
class Probabilistic:
    """``(probabilistic p1 e1 ...)``: effect ``e_i`` with probability ``p_i``; the rest of
    the mass (1 - sum p_i) changes nothing.

    Iterating yields the branch effects, so that ``pddl``'s type checker (which checks any
    iterable element by element) checks them like any other effect.
    """

    branches: tuple[tuple[float, Any], ...]

    def __iter__(self) -> Iterator[Any]:
        return iter(effect for _, effect in self.branches)

    def __str__(self) -> str:
        return "(probabilistic " + " ".join(f"{p:g} {e}" for p, e in self.branches) + ")"


class _Positions:
    """Mixin for lark transformers: remember where each value was written (by identity; the
    values are kept alive with their positions) and say where a failing rule was."""

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self.positions: dict[int, tuple[int, int]] = {}
        self.parts: dict[str, tuple[int, int]] = {}  # a problem's parts, by pddl's keys
        self._kept: list[Any] = []

    def _call_userfunc(self, tree: Tree, new_children=None):
        result = super()._call_userfunc(tree, new_children)
        meta = tree.meta
        if not meta.empty and not isinstance(result, str | int | float | type(None)):
            self.positions.setdefault(id(result), (meta.line, meta.column))
            self._kept.append(result)
        return result

    def where(self, value: Any) -> tuple[int, int]:
        return self.positions.get(id(value), (0, 0))


def _probability(token: str) -> float:
    return float(Fraction(token)) if "/" in token else float(token)


class _DomainReader(_Positions, DomainTransformer):
    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self._grant(set())

    def _grant(self, declared: set[Requirements]) -> None:
        """The requirements declared, and those pddlgym's files use without declaring."""
        self._requirements = set(declared) | IMPLIED_REQUIREMENTS
        self._extended_requirements = _extend_domain_requirements(self._requirements)

    def requirements(self, args):
        ours = [a for a in args[2:-1] if str(a) in OUR_REQUIREMENTS]
        super().requirements([a for a in args if a not in ours])
        self._grant(self._requirements)
        return dict(requirements=self._requirements)

    def probability(self, args):
        return _probability(str(args[0]))

    def no_parameters(self, args):
        """An action without ``:parameters``: none, and the previous action's are not in
        scope (``pddl`` looks a body's variables up among the last parameters read)."""
        self._current_parameters_by_name = {}
        return []

    def action_def(self, args):
        if len(args) == 6:  # no :parameters
            args = [*args[:3], ":parameters", *args[3:]]
        body = args[5]  # an action without :precondition: pddl's own form of '()' instead
        if isinstance(body, Tree):
            given = [c for c in body.children if c is not None]
            if ":precondition" not in [str(c) for c in given]:
                given = [":precondition", Or(), *given]
            body.children = given
        return super().action_def(args)

    def c_effect(self, args):
        if len(args) > 1 and str(args[1]) == "probabilistic":
            body = args[2:-1]
            return Probabilistic(tuple(zip(body[0::2], body[1::2], strict=True)))
        return super().c_effect(args)

    def cond_effect(self, args):
        return args[0]


class _ProblemReader(_Positions, ProblemTransformer):
    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        # the goal is read by a domain transformer of pddl's own, granted the same
        self._domain_transformer._extended_requirements = _extend_domain_requirements(
            set(IMPLIED_REQUIREMENTS))

    def problem_def(self, args):
        """A problem's name; pddlgym's names may be numbers (``(problem 0)``), which pddl's
        names may not be: such a name is read as ``problem-0`` (:attr:`Read.name` keeps the
        file's spelling)."""
        token = str(args[2])
        return "name", token if token[:1].isalpha() else f"problem-{token}"

    def requirements(self, args):
        ours = [a for a in args[2:-1] if str(a) in OUR_REQUIREMENTS]
        return super().requirements([a for a in args if a not in ours])

    def goal_reward(self, args):
        return "goal_reward", _probability(str(args[2]))

    def problem(self, args):
        parts = [a for a in args if isinstance(a, tuple)]  # pddl's (key, value) pairs
        self.parts = {part[0]: self.where(part) for part in parts}
        reward = [value for key, value in parts if key == "goal_reward"]
        problem = super().problem([a for a in args if not (isinstance(a, tuple)
                                                           and a[0] == "goal_reward")])
        problem.goal_reward = reward[0] if reward else None
        return problem


@cache
def _grammar(start: str) -> Lark:
    return Lark(GRAMMAR_FILE.read_text() + EXTENSION, parser="lalr", start=start,
                import_paths=[PARSERS_DIRECTORY], propagate_positions=True)


@dataclass(frozen=True)
class ActionPredicates:
    """pddlgym's ``; (:actions NAME ...)``: the predicates that are the domain's actions,
    and where the comment stands."""

    names: tuple[str, ...]
    where: tuple[int, int]


@dataclass
class Read:
    """A parsed domain or problem, with the positions of its parts; ``name`` is its name as
    the file spells it (``value.name`` is in lower case); ``actions``, pddlgym's action
    predicates where a domain names them."""

    value: Domain | Problem
    reader: _Positions
    src: SourceText
    name: str = ""
    actions: ActionPredicates | None = None

    def error(self, part: Any, message: str) -> FileError:
        """An error at the place ``part`` was written (the file as a whole if unknown)."""
        return self.error_at(self.reader.where(part), message)

    def error_at(self, where: tuple[int, int], message: str) -> FileError:
        """An error at a line and column of the file."""
        return FileError([self.src.diagnostic(where[0], where[1], message)])

    def part(self, key: str) -> tuple[int, int]:
        """Where a problem's part (``domain_name``, ``goal``, ``goal_reward``, ``metric``)
        was written."""
        return self.reader.parts.get(key, self.reader.where(self.value))


_NAME = re.compile(r"\(\s*define\s*\(\s*(?:domain|problem)\s+([^\s();]+)", re.IGNORECASE)
_ACTIONS = re.compile(r";[ \t;]*\(:actions\b([^)\n]*)\)", re.IGNORECASE)


def _action_predicates(text: str) -> ActionPredicates | None:
    """pddlgym's comment ``; (:actions NAME ...)`` in a domain's text, if there is one."""
    found = _ACTIONS.search(text)
    if found is None:
        return None
    offset = found.start()
    line = text.count("\n", 0, offset) + 1
    column = offset - (text.rfind("\n", 0, offset) + 1) + 1
    return ActionPredicates(tuple(found.group(1).lower().split()), (line, column))


def _parse(text: str, path: str, start: str, reader: _Positions,
           src: SourceText | None = None) -> Read:
    """Parse ``text`` as a ``start``; ``src`` is the whole file when ``text`` is one of its
    definitions (blanked around, so that lark's lines and columns are the file's)."""
    src = src or SourceText(text, path)
    try:
        tree = _grammar(start).parse(text.lower())  # PDDL's names ignore case
    except UnexpectedInput as e:
        raise FileError([src.diagnostic(e.line, e.column, _syntax_message(e))]) from None
    try:
        value = reader.transform(tree)
    except VisitError as e:
        meta = e.obj.meta if isinstance(e.obj, Tree) else None
        line, column = (meta.line, meta.column) if meta and not meta.empty else (0, 0)
        raise FileError([src.diagnostic(line, column, _semantic_message(e.orig_exc))]) from None
    spelled = _NAME.search(text)
    actions = _action_predicates(text) if start == "domain" else None
    return Read(value, reader, src, spelled.group(1) if spelled else str(value.name), actions)


_TERMINALS = {"LPAR": "'('", "RPAR": "')'", "NAME": "a name", "NUMBER": "a number",
              "PROBABILITY": "a number"}


def _syntax_message(e: UnexpectedInput) -> str:
    expected = sorted({_TERMINALS.get(t, t.lower().replace("_", "-"))
                       for t in (getattr(e, "expected", None) or getattr(e, "allowed", None)
                                 or ())})
    shown = ", ".join(expected[:6]) + (", ..." if len(expected) > 6 else "")
    got = getattr(e, "token", None) or getattr(e, "char", None)
    what = ("the file ends too early" if got is None or getattr(got, "type", "") == "$END"
            else f"syntax error at {str(got)!r}")
    return what + (f"; expected {shown}" if shown else "")


def _semantic_message(e: BaseException) -> str:
    if isinstance(e, PDDLError | ValueError | AssertionError) and str(e):
        return str(e).strip()
    return f"cannot read this expression ({type(e).__name__})"


def parse_domain(text: str, path: str = "<domain>") -> Read:
    """A PPDDL domain; raises :class:`FileError` at the line and column of a problem."""
    return _parse(text, path, "domain", _DomainReader())


def parse_problem(text: str, path: str = "<problem>") -> Read:
    """A PPDDL problem (its objects, initial state, goal and goal reward)."""
    return _parse(text, path, "problem", _ProblemReader())


_TOKEN = re.compile(r";[^\n]*|[()]|[^\s();]+")
_KINDS = {"domain": _DomainReader, "problem": _ProblemReader}  # by the grammar's start


def _definitions(src: SourceText) -> Iterator[tuple[int, int, str]]:
    """The top-level ``(define (domain|problem ...) ...)`` of a file: start, end, kind.
    Anything else at the top level is refused where it stands; a ``define`` left open runs
    to the end of the file (lark then says what is missing)."""
    depth, start, head = 0, 0, []
    for token in _TOKEN.finditer(src.text):
        text = token.group()
        if text.startswith(";"):
            continue
        if depth == 0:
            if text != "(":
                raise _error(src, token.start(), "a ')' that closes nothing" if text == ")"
                             else f"syntax error at {text!r}; expected '(define'")
            start, head = token.start(), []
        elif len(head) < 3:
            head.append((text.lower(), token.start()))
        depth += (text == "(") - (text == ")")
        if depth == 0:
            yield start, token.end(), _kind(src, head)
    if depth > 0:
        yield start, len(src.text), _kind(src, head)


def _kind(src: SourceText, head: list[tuple[str, int]]) -> str:
    """``domain`` or ``problem``, from a definition's first tokens: ``define ( KIND``."""
    for (word, at), expected in zip(head, ("define", "("), strict=False):
        if word != expected:
            raise _error(src, at, f"syntax error at {word!r}; expected {expected!r}")
    if len(head) < 3:
        return "domain"  # the file ends in the head: lark says where and what is missing
    word, at = head[2]
    if word not in _KINDS:
        raise _error(src, at, f"syntax error at {word!r}; expected domain or problem")
    return word


def _error(src: SourceText, offset: int, message: str) -> FileError:
    line = src.text.count("\n", 0, offset) + 1
    column = offset - (src.text.rfind("\n", 0, offset) + 1) + 1
    return FileError([src.diagnostic(line, column, message)])


def parse_file(text: str, path: str = "<file>") -> list[Read]:
    """Every domain and problem a file defines, in the order written; each is parsed alone
    but with the file's lines and columns, so that errors and positions are the file's."""
    src = SourceText(text, path)
    reads = []
    for start, end, kind in _definitions(src):
        line_start = text.rfind("\n", 0, start) + 1
        blank = "\n" * text.count("\n", 0, start) + " " * (start - line_start)
        try:
            reads.append(_parse(blank + text[start:end], path, kind, _KINDS[kind](), src))
        except FileError as e:
            if end < len(text) or "ends too early" not in str(e):
                raise
            raise _unclosed(src, start, kind, e) from None
    return reads


def _unclosed(src: SourceText, start: int, kind: str, error: FileError) -> FileError:
    """The error of a definition the file ends in, saying where it was opened and how many
    ')' it lacks (pddlgym's navigation domains lack their last)."""
    missing = sum((t.group() == "(") - (t.group() == ")")
                  for t in _TOKEN.finditer(src.text, start))
    line = src.text.count("\n", 0, start) + 1
    column = start - (src.text.rfind("\n", 0, start) + 1) + 1
    first = error.diagnostics[0]
    return FileError([replace(first, message=f"{first.message} (the {kind} opened at line "
                                               f"{line}, column {column}, is never closed: "
                                               f"{missing} ')' missing)")])
