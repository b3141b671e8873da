"""PPDDL problems as NID rules, a start state and a goal: what a benchmark over IPPC files
reads.

:func:`read_problems` takes files as the competitions ship them: a domain file followed by its
problem files (IPPC-2006), files that each hold a domain and then a problem (IPPC-2008), or
one file holding a domain and several problems. Each file may define any number of domains
and problems; a problem is of the domain its ``(:domain NAME)`` names, the one of that name
read last before it (earlier in its file, or in an earlier file). A problem whose domain was
not read before it is refused at its ``(:domain NAME)``; whatever has no NID form is refused
at its line and column (:mod:`~nidrules.ppddl.importer` says what that is).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from cliargs import ConfigError, Diagnostic, FileError, read_text

from ..checking import Document
from ..goals import Goal
from ..logic import State
from ..printer import format_document
from ..rules import RuleSet

if TYPE_CHECKING:
    from .importer import _Domain
    from .parsing import Read


@dataclass(frozen=True)
class PpddlProblem:
    """One problem, imported: its domain's NID rules, its start state and goal.

    ``domain`` and ``problem`` are the names as the file spells them (PDDL's, with ``-``);
    ``path`` is the file the problem is in, ``domain_path`` the file of its domain (the same
    file for IPPC-2008). ``goal_reward`` is ``(:goal-reward N)``, None where the problem
    has none (IPPC-2006); ``metric`` is ``"maximize (reward)"`` or None (no ``:metric``).
    """

    domain: str
    problem: str
    path: Path
    domain_path: Path
    rules: RuleSet
    state: State
    goal: Goal
    goal_reward: float | None
    metric: str | None

    def nid_text(self) -> str:
        """The problem as one NID file: the rules, then the objects and state, then the goal
        (none for an empty goal, ``(and)``), as ``convert --from ppddl`` writes it."""
        return nid_document(self.rules, str(self.domain_path), self.state, self.goal)


def nid_document(rules: RuleSet, path: str, state: State | None = None,
                 goal: Goal | None = None) -> str:
    """Rules and optionally a state and a goal as the text of one NID file."""
    doc = Document(path, rules.signature, rules, own=rules.signature)
    if state is not None:
        doc.states.append(state)
    if goal is not None and goal.items:  # an empty goal, (and), asks for nothing: no item
        doc.goals.append(goal)
    return format_document(doc)


@dataclass(frozen=True)
class DomainRead:
    """A domain read and imported: its rules, and the symbols its problems are read with."""

    read: Read
    path: Path
    rules: RuleSet
    symbols: _Domain


@dataclass(frozen=True)
class ProblemRead:
    """A problem parsed, with the domain it is of; :meth:`imported` maps it to NID."""

    read: Read
    path: Path
    domain: DomainRead

    def imported(self) -> PpddlProblem:
        state, goal = _modules()[0].import_problem(self.read, self.domain.symbols)
        problem, metric = self.read.value, self.read.value.metric
        return PpddlProblem(self.domain.read.name, self.read.name, self.path, self.domain.path,
                            self.domain.rules, state, goal, problem.goal_reward,
                            None if metric is None else str(metric))


def _modules():
    """The importer's modules, which need the optional ``pddl`` package."""
    try:
        from . import importer, parsing
    except ImportError as e:
        raise ConfigError(f"reading PPDDL needs the pddl package ({e.name} is missing): "
                          "pip install 'exploration-toolkit[ppddl]'") from None
    return importer, parsing


def read_definitions(paths: Sequence[str | Path]
                     ) -> tuple[list[DomainRead], list[ProblemRead]]:
    """Every domain the files define (imported), and every problem with the domain it is
    of, in the order written; a file that defines nothing is refused."""
    importer, parsing = _modules()
    domains: list[DomainRead] = []
    problems: list[ProblemRead] = []
    latest: dict[str, DomainRead] = {}
    for path in map(Path, paths):
        reads = parsing.parse_file(read_text(path), str(path))
        if not reads:
            raise FileError([Diagnostic(str(path), 0, 0, "the file defines no PPDDL domain "
                                                         "or problem")])
        for read in reads:
            if isinstance(read.value, parsing.Domain):
                domains.append(DomainRead(read, path, *importer.import_domain(read)))
                latest[str(read.value.name)] = domains[-1]
                continue
            wanted = str(read.value.domain_name)
            if wanted not in latest:
                known = f" (read: {', '.join(sorted(latest))})" if latest else ""
                raise read.error_at(read.part("domain_name"), f"no domain {wanted} before "
                                    f"this problem{known}; give its domain file first")
            problems.append(ProblemRead(read, path, latest[wanted]))
    return domains, problems


def read_problems(paths: Sequence[str | Path]) -> list[PpddlProblem]:
    """Every problem the files define, imported, in the order written (an empty list for
    domain files only). Raises :class:`cliargs.FileError` at the line and column of what
    cannot be read or has no NID form, :class:`cliargs.ConfigError` without ``pddl``."""
    return [problem.imported() for problem in read_definitions(paths)[1]]
