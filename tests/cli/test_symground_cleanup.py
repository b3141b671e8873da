"""``python -m symground cleanup``: its outputs, a rerun that reuses the runs, the exploration
as a condition, and a symbol a person taught (``--grounding taught --taught DIR``: a session of
``inside`` answered through the teaching page's web API)."""

import csv
import json

import numpy as np
import pytest

from cliargs.settings import from_dict, replaced
from symground.cleanup.stages import classification_rate
from symground.cli import main
from symground.experiments import cleanup
from symground.experiments.cleanup import analysis
from symground.experiments.cleanup import run as cleanup_run
from symground.grounding import GroundedSymbol
from tests.cleanup_cases import TINY, run
from tests.cleanup_cases import timeless as _timeless
from tests.teaching import directly_fitted


def test_cleanup_command(tmp_path, capsys):
    args = ["cleanup", "--runs", "2", "--questions", "3", "--explore", "8", "--episode", "4",
            "--steps", "2", "--objects", "2", "--pool", "10", "--test", "5", "--samples", "40",
            "--grounding", "active,oracle", "--start", "state"]
    assert main(args + ["--out", str(tmp_path / "one"), "--jobs", "1"]) == 0
    text = capsys.readouterr().out
    for stage in ("stage 1", "stage 2", "stage 3"):
        assert stage in text
    out = tmp_path / "one"
    wrote = next(line for line in text.splitlines() if f"wrote {out}/" in line)
    for name in ("results.csv", "summary.json", "experiment.json", "runs/", "episodes/"):
        assert name in wrote, name  # the "wrote" line names every output
    for name in ("results.csv", "grounding.csv", "runs.csv", "summary.json", "reward.png",
                 "grounding.png", "episodes/oracle.gif", "runs/run_00001/oracle/rules.nid"):
        assert (out / name).exists(), name
    summary = json.loads((out / "summary.json").read_text())
    assert set(summary["conditions"]) == {"active Q=3", "oracle"}
    # a rerun reuses the finished runs, says so, and keeps what computing them took
    assert main(args + ["--out", str(out), "--jobs", "1"]) == 0
    assert "cleanup: 2 runs (all 2 reused from an earlier invocation; computing them took " \
        in capsys.readouterr().out
    again = json.loads((out / "summary.json").read_text())
    assert again["reused_runs"] == 2 and again["seconds"] == summary["seconds"]
    # the same seed gives the same results whatever the number of worker processes
    assert main(args + ["--out", str(tmp_path / "two"), "--jobs", "2", "--json"]) == 0

    def read(path):
        with open(path) as fh:
            return [{k: v for k, v in r.items() if not k.endswith("seconds")}
                    for r in csv.DictReader(fh)]
    for table in ("results.csv", "runs.csv", "grounding.csv"):
        assert read(out / table) == read(tmp_path / "two" / table)


def test_exploration_is_a_condition_dimension_paired_on_the_runs_seeds(tmp_path, capsys,
                                                                       monkeypatch):
    """``--exploration random,rex`` runs every grounding with each exploration on the same
    seeds, and runs.csv says which. Catches: a rex condition that reuses the run's random
    primitives (no decision of its own, or not as many primitives), a random condition that
    changes when rex runs beside it (e.g. rex's episodes written over the run's shared ones
    when rex runs first: the explorations would not be paired), the exploration option not
    reaching the
    experiment (or ``--rex-explore``, ``--relearn-every`` or ``--surprise-level`` not
    reaching rex), rex relearning its rules with ``--alpha`` instead of ``--rex-alpha`` or
    stage 2 learning rex's final rules with ``--rex-alpha``, a runs table without the
    ``exploration`` column, and decision shares that miss a kind of REX's decisions."""
    config = replaced(TINY, {"symbol.grounding": ("oracle",),
                             "experience.exploration": ("random", "rex"), "start": ("state",),
                             "pictures": False, "experience.rex.relearn_every": 4})
    both = run(config)
    alone = run(replaced(config, {"experience.exploration": ("random",),
                                  "experience.rex": TINY.experience.rex}))
    parts = analysis.tables(both.rows)
    runs = {r["exploration"]: r for r in parts["runs"]}
    assert {r["condition"] for r in parts["runs"]} == {"oracle", "oracle rex"}
    assert runs["random"]["share_random"] == 1.0
    assert runs["rex"]["share_direct"] > 0 and runs["rex"]["transitions"] == TINY.experience.explore
    assert sum(runs["rex"][f"share_{k}"] for k in ("direct", "planned", "wander")) == \
        pytest.approx(1.0)
    assert both.files["oracle-rex/rules.nid"] != both.files["oracle/rules.nid"]
    random_rows = [r for r in both.rows if r.get("exploration") == "random"]
    assert _timeless(random_rows) == _timeless(alone.rows)
    made = []

    def recording(name, signature, learn, settings):
        made.append(settings)
        return make(name, signature, learn, settings)

    alphas = []

    def learning(transitions, criterion, alpha):
        alphas.append(alpha)
        return learn(transitions, criterion, alpha)

    make, learn = cleanup_run.make_explorer, cleanup_run.learn_model
    monkeypatch.setattr(cleanup_run, "make_explorer", recording)
    monkeypatch.setattr(cleanup_run, "learn_model", learning)
    out = tmp_path / "explore"
    assert main(["cleanup", "--runs", "1", "--explore", "8", "--episode", "4", "--steps", "1",
                 "--objects", "2", "--samples", "30", "--grounding", "oracle", "--start",
                 "state", "--exploration", "random,rex", "--rex-relearn-every", "4",
                 "--rex-explore", "4", "--rex-surprise-level", "0.3", "--alpha", "1.5",
                 "--rex-alpha", "0.7", "--out", str(out), "--jobs", "1"]) == 0
    assert [(s.relearn_every, s.surprise_level) for s in made] == [(4, 0.3)]
    assert alphas.count(1.5) == 2 and alphas.count(0.7) >= 1  # stage 2 twice, rex relearning
    assert set(alphas) == {0.7, 1.5}
    printed = capsys.readouterr().out
    assert "oracle rex - oracle: held-out log likelihood" in printed
    assert "(alpha 1.5, rex's own while it explores 0.7;" in printed
    with open(out / "runs.csv") as fh:
        table = list(csv.DictReader(fh))
    assert sorted((r["exploration"], r["transitions"]) for r in table) == [
        ("random", "8"), ("rex", "4")]  # --rex-explore: rex's own budget
    assert {r["run"] for r in table} == {"0"}


def test_the_taught_grounding_perceives_with_the_answers_given_through_the_web(
        sessions, tmp_path, capsys):
    """Catches a taught grounding that ignores the session (perceiving through the oracle, or
    with a symbol learned anew in the run): stage 1's report, the run's saved symbol and the
    held-out rate are those of a symbol fitted directly to the session's answers; and
    catches a web API that records other answers than those it was sent."""
    right, _ = sessions
    answers = [json.loads(line) for line in (right / "answers.jsonl").read_text().splitlines()]
    assert len(answers) == 8 and {a["answer"] for a in answers} == {True, False}
    out = tmp_path / "out"
    assert main(["cleanup", "--grounding", "taught", "--taught", str(right), "--runs", "1",
                 "--explore", "12", "--episode", "6", "--steps", "2", "--objects", "2",
                 "--test", "12", "--heldout", "6", "--samples", "40", "--horizon", "3",
                 "--out", str(out), "--jobs", "1"]) == 0
    report = capsys.readouterr().out
    assert f"taught: 8 answers in {right.resolve()}" in report
    direct = directly_fitted(right)
    config = from_dict(cleanup.CleanupConfig,
                       json.loads((out / "experiment.json").read_text())["config"])
    saved = GroundedSymbol.load(out / "runs" / "run_00000" / "taught" / "inside.json")
    data = cleanup.run_data(config, np.random.SeedSequence(0).spawn(1)[0])
    test = data.test.in_features(saved.features)  # a session's symbol sees in its own
    assert np.array_equal(saved.predict_proba(test.samples.X),
                          direct.predict_proba(test.samples.X))
    summary = json.loads((out / "summary.json").read_text())
    rate = summary["conditions"]["taught"]["inside_rate"]["mean"]
    assert rate == pytest.approx(classification_rate(direct, data.test)[0])
    assert f"taught  {rate:.2f}" in report


def test_the_taught_grounding_needs_a_session_of_inside(sessions, tmp_path, capsys):
    """Catches a --taught that is silently ignored or accepts any folder (another symbol's
    session, no session at all) instead of refusing it before any run."""
    base = ["cleanup", "--runs", "1", "--out", str(tmp_path / "o")]
    assert main([*base, "--grounding", "taught"]) == 2
    assert "--grounding taught needs --taught DIR" in capsys.readouterr().err
    assert main([*base, "--grounding", "oracle", "--taught", str(sessions[0])]) == 2
    assert "--taught is for --grounding taught" in capsys.readouterr().err
    assert main([*base, "--grounding", "taught", "--taught", str(tmp_path)]) == 2
    assert "holds no teaching session" in capsys.readouterr().err
    on = tmp_path / "on"
    on.mkdir()
    (on / "session.json").write_text(json.dumps({"symbol": "on", "arity": 2, "seed": 0,
                                                 "pool": "p", "objects": 2}))
    assert main([*base, "--grounding", "taught", "--taught", str(on)]) == 2
    assert "teaching 'on', not 'inside'" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()
