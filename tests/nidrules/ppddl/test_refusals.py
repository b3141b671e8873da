"""IPPC files made wrong: each refusal at the file's line and column, saying what is wrong
(the files hold several definitions, so a position must be the file's, not the
definition's)."""

from pathlib import Path

import pytest

from cliargs import FileError
from nidrules.cli import main
from nidrules.ppddl import read_problems
from nidrules.ppddl.files import import_files

IPPC = Path(__file__).parents[3] / "benchmarks" / "data" / "ippc"
TRIANGLE = IPPC / "2008" / "triangle-tireworld" / "p01.pddl"  # domain lines 1-21, problem 23-27


def _refusal(tmp_path: Path, old: str, new: str, source: Path = TRIANGLE) -> str:
    """The error of the file ``source`` with ``old`` replaced by ``new``."""
    text = source.read_text()
    assert old in text
    bad = tmp_path / "bad.pddl"
    bad.write_text(text.replace(old, new, 1))
    with pytest.raises(FileError) as e:
        read_problems([bad])
    return str(e.value).replace(str(bad), "bad.pddl")


def test_a_syntax_error_in_the_problem_is_at_the_files_line(tmp_path):
    """Catches positions counted from the start of the definition rather than of the file
    (line 5 instead of 27) for the second definition of a file."""
    assert _refusal(tmp_path, "(:goal-reward 100)", "(:goal-reward)").startswith(
        "bad.pddl:27:60: error: syntax error at ')'; expected a number")


def test_what_stands_between_definitions_is_refused_where_it_is(tmp_path):
    """Catches a splitter that skips text outside the definitions (or reports it at the
    start of the file): a stray name before the problem's define."""
    assert _refusal(tmp_path, "\n(define (problem", "\nx (define (problem").startswith(
        "bad.pddl:23:1: error: syntax error at 'x'; expected '(define'")
    assert _refusal(tmp_path, "(define (problem p01)", "(define (task p01)").startswith(
        "bad.pddl:23:10: error: syntax error at 'task'; expected domain or problem")


def test_a_file_cut_short_ends_too_early(tmp_path):
    """Catches a splitter that drops a definition left open instead of letting the grammar
    say what is missing."""
    text = TRIANGLE.read_text()
    cut = tmp_path / "cut.pddl"
    cut.write_text(text[:text.rindex(")")])
    with pytest.raises(FileError, match=r"cut.pddl:27:\d+: error: the file ends too early"):
        read_problems([cut])


def test_a_problem_without_its_domain_is_refused_at_its_domain_name(tmp_path):
    """Catches a problem read against whatever domain came before it (or a crash): the
    domain named must be one read before the problem."""
    assert _refusal(tmp_path, "(:domain triangle-tire)", "(:domain triangle)").startswith(
        "bad.pddl:24:20: error: no domain triangle before this problem (read: triangle-tire); "
        "give its domain file first")
    alone = IPPC / "2006" / "tireworld" / "p01.pddl"
    with pytest.raises(FileError, match=r"p01.pddl:2:3: error: no domain tire before this "):
        read_problems([alone])


def test_a_metric_other_than_the_goal_reward_is_refused(tmp_path):
    """Catches an importer that drops every metric: a planner would then maximise the goal
    reward where the file asks to minimise a cost."""
    assert _refusal(tmp_path, "(:metric maximize (reward))",
                    "(:metric minimize (total-cost))").startswith(
        "bad.pddl:27:66: error: (:metric minimize (total-cost)) has no NID form")


def test_a_0ary_action_does_not_see_the_previous_actions_parameters(tmp_path):
    """Catches a free variable (here loadtire's ?loc, which ``pddl`` would lend changetire,
    an action without :parameters) taken for a NID deictic reference instead of refused."""
    assert _refusal(tmp_path, ":precondition (hasspare)",
                    ":precondition (spare-in ?loc)").startswith(
        "bad.pddl:18:19: error: action changetire: ?loc is no parameter of the action")


def test_one_nid_file_holds_one_problem(tmp_path, capsys):
    """Catches ``convert --from ppddl`` writing two states and goals into one NID file (which
    pairs them with nothing) instead of refusing the second problem at its define; one 2008
    file alone converts."""
    second = IPPC / "2008" / "triangle-tireworld" / "p02.pddl"
    with pytest.raises(FileError, match=r"p02.pddl:23:1: error: a second problem"):
        import_files(str(TRIANGLE), str(second))
    assert main(["convert", "--from", "ppddl", "--to", "nid", str(TRIANGLE), "-o", "-"]) == 0
    assert capsys.readouterr().out.rstrip().endswith("goal: vehicle_at(l_1_3)")
