"""The IPPC-2006/2008 files (benchmarks/data/ippc), as the competitions ship them, import to
NID rules, start states and goals through :func:`nidrules.ppddl.read_problems`."""

from pathlib import Path

import pytest

from nidrules import Action
from nidrules.logic import Atom, Literal
from nidrules.ppddl import PpddlProblem, read_problems
from nidrules.ppddl.files import import_files
from tests.conversions import load_text

IPPC = Path(__file__).parents[3] / "benchmarks" / "data" / "ippc"
FILES = sorted(IPPC.glob("*/*/*.pddl"))


def _paths(file: Path) -> list[Path]:
    """What a benchmark passes for one file: IPPC-2006 problems need their domain file first;
    the 2008 files hold their domain."""
    if file.parent.parent.name == "2006" and file.name != "domain.pddl":
        return [file.parent / "domain.pddl", file]
    return [file]


def _problem(relative: str) -> PpddlProblem:
    (problem,) = read_problems(_paths(IPPC / relative))
    return problem


def atom(text: str) -> Atom:
    name, _, args = text.partition("(")
    return Atom(name, tuple(a.strip() for a in args.rstrip(")").split(",") if a.strip()))


def test_all_four_sets_are_there():
    """Catches a copy that lost files (the parametrized test below would shrink silently):
    16 files in each set but triangle-tireworld's 11, 55 problems in all."""
    counts = {f"{d.parent.name}/{d.name}": len(list(d.glob("*.pddl")))
              for d in sorted(IPPC.glob("*/*"))}
    assert counts == {"2006/ex-blocksworld": 16, "2006/tireworld": 16,
                      "2008/ex-blocksworld": 16, "2008/triangle-tireworld": 11}
    assert (IPPC / "LICENSE").read_text().startswith("The MIT License")


@pytest.mark.parametrize("file", FILES, ids=lambda f: str(f.relative_to(IPPC)))
def test_every_ippc_file_imports_unchanged(file):
    """Catches an importer that refuses a competition file: an action without :parameters
    (the tire worlds' changetire), a domain and a problem in one file (every 2008 file),
    (:goal-reward N) and (:metric maximize (reward)); and an import whose NID text does not
    read back."""
    problems = read_problems(_paths(file))
    if file.name == "domain.pddl":
        assert problems == []
        assert load_text(import_files(str(file))).rules is not None
        return
    (problem,) = problems
    assert problem.path == file
    doc = load_text(problem.nid_text())
    assert doc.states[0].atoms == problem.state.atoms
    assert doc.goals[0].items == problem.goal.items


def test_reading_all_55_problems_is_fast():
    """Catches an import slow enough to stall the benchmark (a grammar built per file, a
    domain imported per problem of a 2006 set): all 55 problems well under a few seconds."""
    import time

    start = time.perf_counter()
    count = 0
    for folder in sorted(IPPC.glob("*/*")):
        problems = sorted(folder.glob("p*.pddl"))
        if folder.parent.name == "2006":
            problems = [folder / "domain.pddl", *problems]
        count += len(read_problems(problems))
    assert count == 55
    assert time.perf_counter() - start < 5.0


def test_a_2006_problem_is_the_files_state_and_goal():
    """Catches a problem read from the wrong place (another file's, the domain's) or with its
    atoms renamed wrongly: tireworld p01's start and goal, no goal reward (2006 has none)."""
    p = _problem("2006/tireworld/p01.pddl")
    assert (p.domain, p.problem, p.goal_reward, p.metric) == ("tire", "tire_17_0_28460", None,
                                                             None)
    assert p.domain_path == IPPC / "2006/tireworld/domain.pddl"
    assert {atom(a) for a in ("vehicle_at(n2)", "road(n0, n12)", "road(n12, n0)",
                              "spare_in(n4)", "spare_in(n16)", "not_flattire()",
                              "location(n16)")} <= p.state.atoms
    assert atom("hasspare()") not in p.state.atoms
    assert len(p.state.objects) == 17
    assert p.goal.items == (Literal(atom("vehicle_at(n0)")),)
    blocks = _problem("2006/ex-blocksworld/p01.pddl")
    assert blocks.goal.items == (Literal(atom("on(b3, b4)")), Literal(atom("on(b5, b2)")))
    assert atom("on(b3, b5)") in blocks.state.atoms


@pytest.mark.parametrize("number", range(1, 11))
def test_every_triangle_problem_earns_100(number):
    """Catches a goal reward dropped, or taken from another problem or the domain's copy in
    the same file: every triangle-tireworld problem says (:goal-reward 100)."""
    p = _problem(f"2008/triangle-tireworld/p{number:02}.pddl")
    assert (p.domain, p.problem) == ("triangle-tire", f"p{number:02}")
    assert (p.goal_reward, p.metric) == (100.0, "maximize (reward)")
    assert p.domain_path == p.path
    assert atom("vehicle_at(l_1_1)") in p.state.atoms


def test_a_2008_blocks_problem_is_the_files():
    """Catches the wrong problem of a file of two definitions, or names spelled as NID
    (``_``) rather than as the file writes them: p11's name, reward 1, start and goal."""
    p = _problem("2008/ex-blocksworld/p11-n11-N13-s11.pddl")
    assert (p.domain, p.problem, p.goal_reward) == ("exploding-blocksworld", "ex_bw_13_p11",
                                                    1.0)
    assert {atom(a) for a in ("emptyhand()", "on(b2, b12)", "on_table(b1)", "clear(b10)",
                              "no_destroyed_table()")} <= p.state.atoms
    assert len(p.goal.items) == 11
    assert p.goal.items[0] == Literal(atom("on(b2, b3)"))
    assert p.goal.items[-1] == Literal(atom("on(b12, b4)"))


def test_one_file_of_a_domain_and_several_problems(tmp_path):
    """Catches a reader that takes only the first problem of a file, or loses the domain for
    the problems after the first: the tire domain and two of its problems in one file."""
    both = tmp_path / "tire.pddl"
    both.write_text("\n".join((IPPC / "2006/tireworld" / name).read_text()
                              for name in ("domain.pddl", "p01.pddl", "p02.pddl")))
    problems = read_problems([both])
    assert [p.problem for p in problems] == ["tire_17_0_28460", "tire_19_0_28845"]
    assert problems[0].rules is problems[1].rules
    assert atom("vehicle_at(n12)") in problems[1].state.atoms  # p02 starts at n12


@pytest.mark.parametrize("year, keep", [("2006", 0.5), ("2008", 0.0)])
def test_changetire_becomes_a_0ary_rule(year, keep):
    """Catches a 0-ary action lost, given another action's parameters, or imported without
    its precondition or effects: changetire() needs hasspare() and fixes the tire (with
    probability 1/2 in 2006, always in 2008)."""
    folder = "tireworld" if year == "2006" else "triangle-tireworld"
    p = _problem(f"{year}/{folder}/p01.pddl")
    assert p.rules.signature.declarations["changetire"].arity == 0
    (rule,) = [r for r in p.rules.rules if r.action.name == "changetire"]
    assert rule.action.args == ()
    assert rule.context == (Literal(atom("hasspare()")),)
    flat = p.state.replace_atoms((p.state.atoms - {atom("not_flattire()")})
                                 | {atom("hasspare()")})
    outcomes = {frozenset(t.atoms ^ flat.atoms): q
                for t, q in p.rules.successors(flat, Action("changetire", ())).outcomes}
    fixed = frozenset({atom("not_flattire()"), atom("hasspare()")})
    assert outcomes == pytest.approx({fixed: 1 - keep, frozenset(): keep} if keep
                                     else {fixed: 1.0})
    no_spare = p.rules.successors(p.state, Action("changetire", ())).outcomes
    assert [t.atoms for t, _ in no_spare] == [p.state.atoms]
