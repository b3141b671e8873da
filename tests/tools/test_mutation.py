"""The mutation score's bookkeeping (tools/mutation.py): which exit codes count as
killed, how equivalent mutants leave the denominator, and the seeded sample per module; and
its command line without its optional dependency."""

from pathlib import Path

import pytest

from tools import mutation
from tools.mutation import sample, tallies

CHECKOUT = Path(__file__).resolve().parents[2]

CODES = {
    "prada.planners.x_plan__mutmut_1": 1,  # a test failed
    "prada.planners.x_plan__mutmut_2": 36,  # timed out: killed, as mutmut counts it
    "prada.planners.x_plan__mutmut_3": 0,  # survived
    "prada.planners.x_plan__mutmut_4": 0,  # survived, listed as equivalent
    "prada.frontier.x_step__mutmut_1": 5,  # no test reaches it
    "prada.frontier.x_step__mutmut_2": None,  # not checked yet
    "nidrules.rules.x_sample__mutmut_1": 1,
}


def test_scores_count_timeouts_as_killed_and_leave_equivalents_out():
    """planners: 2 killed of 4, one equivalent -> 2/3; frontier: a mutant without tests counts
    against the score, an unchecked one not at all; the package adds its modules. Catches a
    score that counts a timeout as a survivor, keeps equivalents in the denominator, or drops
    mutants that no test reaches."""
    t = tallies(CODES, {"prada.planners.x_plan__mutmut_4"})
    assert t["prada.planners"].score == pytest.approx(2 / 3)
    assert t["prada.frontier"].score == 0.0 and t["prada.frontier"].unchecked == 1
    assert (t["prada"].killed, t["prada"].survived, t["prada"].no_tests) == (2, 2, 1)
    assert t["prada"].score == pytest.approx(2 / 4)
    assert t["nidrules"].score == 1.0


def test_sample_draws_per_module_and_repeats_with_its_seed():
    """Two per module of the matching ones, the same for the same seed. Catches a sample over
    all mutants at once (a module could get none) or one that ignores the patterns."""
    chosen = sample(CODES, ["prada.*"], 2, seed=3)
    assert sum(n.startswith("prada.planners.") for n in chosen) == 2
    assert sum(n.startswith("prada.frontier.") for n in chosen) == 2
    assert not any(n.startswith("nidrules.") for n in chosen)
    assert chosen == sample(CODES, ["prada.*"], 2, seed=3)


@pytest.mark.parametrize("argv", [["run"], ["run", "--sample", "1"], ["run", "prada.*"]])
def test_run_without_mutmut_says_how_to_install_it(monkeypatch, capsys, argv):
    """mutmut missing (its name swapped for one nothing has). Catches the tracebacks of
    today's run without the extra: FileNotFoundError for the ``mutmut`` command,
    ModuleNotFoundError with --sample; and a message that does not say how to install it."""
    monkeypatch.chdir(CHECKOUT)  # the checkout's root, where the tool runs
    monkeypatch.setattr(mutation, "MUTMUT", "mutmut_not_installed_anywhere")
    assert mutation.main(argv) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and "mutmut_not_installed_anywhere is not installed" in err
    assert 'pip install -e ".[mutation]"' in err
    assert not (CHECKOUT / "mutants").exists()  # refused before any work


def test_run_elsewhere_than_the_checkout_root_is_refused(tmp_path, monkeypatch, capsys):
    """Catches a refusal that leaves the program with SystemExit instead of run_command's
    status (and one that does not name the folder it was run in)."""
    monkeypatch.chdir(tmp_path)
    assert mutation.main(["report"]) == 2
    assert f"{tmp_path} has none" in capsys.readouterr().err
