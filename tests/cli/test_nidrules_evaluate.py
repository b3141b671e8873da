"""``nidrules evaluate`` through the runner: a rerun reuses every task, another grid in the
same folder is refused, each task is drawn from its own seed, the rules are kept in
``rules/``, and a terminal sees the progress bar."""

import csv
import sys

import pytest

from nidrules import evaluation_experiment
from nidrules.cli import main
from nidrules.evaluation import evaluate

OPTIONS = {"domains": "exploding", "sizes": "20,30", "seeds": "2", "test": "30", "jobs": "1"}


def grid(out, **changes: str) -> list[str]:
    """The arguments of a small grid into ``out``, with some options changed."""
    options = {**OPTIONS, **changes}
    return ["evaluate", *(x for k, v in options.items() for x in (f"--{k}", v)), "--out",
            str(out)]


def _rows(out) -> list[dict]:
    """results.csv without its timings."""
    with open(out / "results.csv", newline="") as fh:
        return [{k: v for k, v in row.items() if "seconds" not in k} for row in csv.DictReader(fh)]


@pytest.fixture
def learned(monkeypatch):
    """The tasks learned in this process (the runs are in-process with --jobs 1)."""
    calls = []
    real = evaluation_experiment.evaluate

    def counted(spec, size, seed, *args, **kwargs):
        calls.append((spec, size, seed))
        return real(spec, size, seed, *args, **kwargs)

    monkeypatch.setattr(evaluation_experiment, "evaluate", counted)
    return calls


def test_a_rerun_reuses_every_task_and_writes_the_same_results(tmp_path, learned, capsys):
    """Catches a rerun that learns again (a resume cache keyed by something that changes
    between calls), or one whose finishing step loses the tables or the rules it reused."""
    out = tmp_path / "ev"
    assert main(grid(out)) == 0
    assert sorted(learned) == sorted(("exploding", n, s) for n in (20, 30) for s in (0, 1))
    first, rules = _rows(out), sorted(p.name for p in (out / "rules").iterdir())
    (out / "results.csv").unlink()
    learned.clear()
    assert main(grid(out)) == 0
    assert learned == []
    assert _rows(out) == first
    assert sorted(p.name for p in (out / "rules").iterdir()) == rules


@pytest.mark.parametrize("change", [{"sizes": "20"}, {"seeds": "3"}, {"test": "31"},
                                    {"concepts": "invent"}, {"alpha": "1"}])
def test_another_grid_in_the_same_folder_is_refused(tmp_path, learned, capsys, change):
    """Catches reuse of runs made with other tasks or other score options (their rows would
    be reported as this grid's), and a refusal that has already overwritten the results."""
    out = tmp_path / "ev"
    assert main(grid(out)) == 0
    before = (out / "results.csv").read_text()
    capsys.readouterr()
    learned.clear()
    assert main(grid(out, **change)) == 2
    err = capsys.readouterr().err
    assert "holds results of a different experiment" in err and "choose another --out" in err
    assert learned == [] and (out / "results.csv").read_text() == before


def test_each_task_is_drawn_from_its_own_seed(tmp_path, capsys):
    """The row of a task is ``evaluate`` at the task's seed, whatever the grid around it and
    the number of workers. Catches runs seeded by the runner's spawned seeds (which depend
    on the task's index and the number of tasks) or a task given another task's seed."""
    small, large = tmp_path / "small", tmp_path / "large"
    assert main(grid(small, sizes="20", seeds="1")) == 0
    assert main(grid(large, jobs="2")) == 0
    direct = evaluate("exploding", 20, 1, test=30)
    rows = {(r["n"], r["seed"]): r for r in _rows(large)}
    assert float(rows["20", "1"]["loglik_learned"]) == pytest.approx(direct["loglik_learned"],
                                                                    rel=1e-12)
    assert _rows(small) == [rows["20", "0"]]


def test_the_rules_of_each_task_are_kept_in_rules(tmp_path, capsys):
    """Catches rules left only in the runner's folders, or copied under another task's name:
    ``rules/DOMAIN-nN-sSEED.nid`` is what that task learned."""
    out = tmp_path / "ev"
    assert main(grid(out)) == 0
    evaluate("exploding", 30, 1, test=30, rules_out=tmp_path / "direct.nid")
    assert sorted(p.name for p in (out / "rules").iterdir()) == [
        f"exploding-n{n}-s{s}.nid" for n in (20, 30) for s in (0, 1)]
    assert (out / "rules" / "exploding-n30-s1.nid").read_text() == \
        (tmp_path / "direct.nid").read_text()


@pytest.mark.parametrize("terminal", [True, False])
def test_the_progress_bar_shows_on_a_terminal_only(tmp_path, capsys, monkeypatch, terminal):
    """Catches a bar that is never shown, or one that fills a log that is not a terminal."""
    monkeypatch.setattr(sys.stderr, "isatty", lambda: terminal)
    assert main(grid(tmp_path / "ev", sizes="20", seeds="1")) == 0
    assert ("evaluate: 100%" in capsys.readouterr().err) == terminal
