"""``nidrules evaluate`` through the runner: a rerun reuses every task, another grid in the
same folder is refused, each task is drawn from its own seed, the rules are kept in
``rules/``, and a terminal sees the progress bar."""

import csv
import json
import sys

import pytest

from nidrules import evaluation_experiment, load
from nidrules.cli import main
from nidrules.evaluation import evaluate
from nidrules.examples import example_path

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


def test_evaluate_keeps_runs_and_rules_and_reads_user_domains(tmp_path, capsys):
    """Several seeds per size with mean and spread (fewer at one size with --seeds-at),
    learned rule files kept, finished runs reused by a second call, and a user's rule file
    with its own start state."""
    user = tmp_path / "mine.nid"
    user.write_text(example_path("slippery.nid").read_text()
                    + example_path("slippery_state.nid").read_text())
    out = tmp_path / "ev"
    args = ["evaluate", "--domains", f"exploding,{user}", "--sizes", "20,40", "--seeds", "2",
            "--seeds-at", "20=1", "--test", "30", "--jobs", "1", "--out", str(out)]
    assert main(args) == 0
    printed = capsys.readouterr().out
    summary = json.loads((out / "summary.json").read_text())
    rows = {(r["domain"], r["n"]): r for r in summary["summary"]}
    assert set(rows) == {("exploding", 20), ("exploding", 40), ("mine", 20), ("mine", 40)}
    assert {n: r["seeds"] for (_, n), r in rows.items()} == {20: 1, 40: 2}
    assert all(r["gap_sd"] >= 0 and r["cpu_seconds"] > 0 for r in rows.values())
    assert "worst gap from N = 300" not in printed and "mine" in printed
    files = sorted(p.name for p in (out / "rules").iterdir())
    assert files[0] == "exploding-n20-s0.nid" and len(files) == 6
    assert load(out / "rules" / "mine-n40-s1.nid").rules is not None
    stamps = {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*.json")}
    assert main(args) == 0
    assert {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*.json")} == stamps


def test_evaluate_reports_concepts_given_and_invented(tmp_path, capsys, monkeypatch):
    """``--concepts given,invent`` with a primitive-only variant: one series per domain and
    concepts, the primitive variant's learner told no derived symbol, and issue 24's target
    (invented against given at N = CONCEPT_N) printed per primitive series. Catches an
    evaluation that hands the primitive variant the true concepts, drops a concepts mode, or
    compares against the wrong series."""
    from nidrules import evaluation

    monkeypatch.setattr(evaluation, "CONCEPT_N", 40)
    told = []
    real = evaluation.learn_rules
    monkeypatch.setattr(evaluation, "learn_rules", lambda train, sig, *a, **k: (
        told.append((len(sig.derived), k["concepts"])), real(train, sig, *a, **k))[1])
    out = tmp_path / "ev"
    assert main(["evaluate", "--domains", "slippery,slippery-primitive", "--concepts",
                 "given,invent", "--sizes", "40", "--seeds", "1", "--test", "50", "--jobs", "1",
                 "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    summary = json.loads((out / "summary.json").read_text())
    series = {(r["domain"], r["concepts"]) for r in summary["summary"]}
    assert series == {(d, c) for d in ("slippery", "slippery-primitive")
                      for c in ("given", "invent")}
    assert sorted(told) == [(0, "given"), (0, "invent"), (2, "given"), (2, "invent")]
    gaps = {(r["domain"], r["concepts"]): r["gap"] for r in summary["summary"]}
    targets = {t["concepts"]: t for t in summary["concept_targets"]}
    assert set(targets) == {"given", "invent"}
    assert targets["invent"]["difference"] == pytest.approx(
        gaps["slippery-primitive", "invent"] - gaps["slippery", "given"])
    assert "slippery-primitive" in printed and "vs" in printed
    assert (out / "rules" / "slippery-primitive-n40-s0-invent.nid").is_file()


def test_evaluate_refuses_a_rule_file_without_start_states(tmp_path, capsys):
    rules_only = tmp_path / "r.nid"
    rules_only.write_text(example_path("slippery.nid").read_text())
    assert main(["evaluate", "--domains", str(rules_only), "--out", str(tmp_path / "o")]) == 1
    assert "holds no state to start episodes from" in capsys.readouterr().err
