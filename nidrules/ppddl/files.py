"""``convert --to ppddl`` and ``--from ppddl``: files in, files out, every refusal at the
line and column of the item it concerns."""

from __future__ import annotations

from pathlib import Path

from cliargs import Diagnostic, FileError, SourceText

from ..parser import load, read_text
from ..syntax import RawRule, parse_items
from .problems import nid_document, read_definitions
from .writer import Unsupported, write_domain, write_problem

DOMAIN_FILE = "domain.pddl"
PROBLEM_FILE = "problem.pddl"


def _located(path: str, error: Unsupported) -> FileError:
    """The diagnostic of a refusal, at the item of ``path`` that ``error.where`` names."""
    src = SourceText(read_text(path), path)
    kind, *key = error.where
    found = None
    rules = goals = 0
    for item in parse_items(src).items:
        if isinstance(item, RawRule):
            if kind == "rule" and not item.default and rules == key[0]:
                found = item.pos
            rules += not item.default
        elif item.kind == "goal":
            if kind == "goal" and goals == key[0]:
                found = item.pos
            goals += 1
        elif kind == "derived" and item.kind == "derived" and item.payload[0].value[0] == key[0]:
            found = item.pos
        elif kind == "declaration" and item.kind in ("predicates", "functions", "actions"):
            found = found or next((s.pos for s in item.payload if s.value.name == key[0]), None)
        elif kind == "state" and item.kind == "state":
            found = found or item.pos
    line, column = (found.line, found.column) if found else (0, 0)
    return FileError([src.diagnostic(line, column, f"no PPDDL form: {error}")])


def export(rules_path: str, out: str, state_path: str | None = None,
           goal_path: str | None = None, name: str = "nid") -> list[Path]:
    """Write ``domain.pddl`` (and, given a state, ``problem.pddl``) into the folder ``out``."""
    doc = load(rules_path)
    if doc.rules is None:
        raise FileError([Diagnostic(rules_path, 0, 0, "the file holds no rules")])
    try:
        domain = write_domain(doc.rules, name)
    except Unsupported as e:
        raise _located(rules_path, e) from None
    folder = Path(out)
    folder.mkdir(parents=True, exist_ok=True)
    written = [folder / DOMAIN_FILE]
    problem = None
    if state_path:
        states = load(state_path, doc.rules.signature).states
        if len(states) != 1:
            raise FileError([Diagnostic(state_path, 0, 0, f"expected one state, found "
                                                           f"{len(states)}")])
        goals = load(goal_path, doc.rules.signature, states[0].objects).goals if goal_path \
            else []
        try:
            problem = write_problem(states[0], goals, doc.rules, name, f"{name}-problem")
        except Unsupported as e:
            raise _located(goal_path if e.where[0] == "goal" else state_path, e) from None
        written.append(folder / PROBLEM_FILE)
    written[0].write_text(domain, encoding="utf-8")
    if problem is not None:
        written[1].write_text(problem, encoding="utf-8")
    return written


def import_files(domain_path: str, problem_path: str | None = None) -> str:
    """A NID file with a domain's rules and, given a problem, its objects, initial state
    and goal; it reads back (the conversion checks that it does).

    ``domain_path`` may hold the problem too (IPPC-2008 files do), ``problem_path`` its own
    copy of the domain. One NID file holds one problem: a second one is refused, and so are
    two domains without a problem (which one's rules?)."""
    domains, problems = read_definitions([p for p in (domain_path, problem_path) if p])
    if len(problems) > 1:
        second = problems[1].read
        raise second.error(second.value, "a second problem: one NID file holds one problem "
                                         "(convert them one by one, or read them all with "
                                         "nidrules.ppddl.read_problems)")
    if problems:
        return problems[0].imported().nid_text()
    if len(domains) > 1:  # (every file defines something, and a problem needs a domain)
        read = domains[1].read
        raise read.error(read.value, "a second domain and no problem: give the one domain "
                                     "to convert, or a problem of it")
    return nid_document(domains[0].rules, str(domains[0].path))
