"""The cleanup with a symbol a person taught: a session of ``inside`` answered through the
teaching page's web API (by the oracle, or wrongly on purpose) drives stages 2 and 3 of
``python -m symground cleanup --grounding taught --taught DIR``."""

import json

import numpy as np
import pytest

from cliargs.settings import from_dict, replaced
from symground.cleanup.stages import classification_rate
from symground.cli import main
from symground.experiments import cleanup
from symground.experiments.cleanup.analysis import tables
from symground.grounding import GroundedSymbol
from symground.grounding.session import TeachingSession
from symground.web import Sitting, create_app
from worlds import label, write_pool
from worlds.cleanup import QUESTION_PROPOSAL, CleanupParams, cleanup_pool

TOKEN = "secret"
TINY = replaced(cleanup.CleanupConfig(), {
    "symbol.questions": (3,), "symbol.pool": 12, "symbol.test": 12, "experience.explore": 12,
    "experience.episode": 6, "experience.heldout": 6, "steps": 2, "objects": 2,
    "start": ("state",), "planner.samples": 40, "planner.horizon": 3, "pictures": False})


def teach_through_the_web(folder, answers: int, wrong: bool = False):
    """A session of ``inside`` on cleanup scenes, its questions answered through the web API
    with the oracle's label (or its opposite); the session's folder."""
    pool = folder / "pool.jsonl"
    write_pool(cleanup_pool(15, 4, CleanupParams(objects=2), QUESTION_PROPOSAL), pool)
    session = TeachingSession.open(folder / "inside", "inside", None, str(pool), None, 0)
    sitting = Sitting(session, "global", answers)
    client = create_app(sitting, TOKEN).test_client()
    headers = {"X-Token": TOKEN}
    try:
        for _ in range(answers):
            question = client.get("/api/state", headers=headers).get_json()["question"]
            scene, names = question["key"].split(":")
            truth = label(None, session.scenes[int(scene)], "inside")[tuple(names.split(","))]
            reply = "yes" if bool(truth) != wrong else "no"
            response = client.post("/api/answer", headers=headers,
                                   json={"question": question["key"], "answer": reply})
            assert response.status_code == 200, response.get_json()
    finally:
        sitting.close()
    return folder / "inside"


def directly_fitted(folder) -> GroundedSymbol:
    """The symbol fitted to the session's answers here, without the session's code."""
    from symground.grounding import pool_samples
    from worlds import read_pool

    meta = json.loads((folder / "session.json").read_text())
    samples = pool_samples(read_pool(meta["pool"]), 2, "tray")
    rows, labels = [], []
    for line in (folder / "answers.jsonl").read_text().splitlines():
        a = json.loads(line)
        rows.append(next(k for k, g in enumerate(samples.groundings)
                         if samples.scene[k] == a["scene"] and list(g) == a["grounding"]))
        labels.append(int(a["answer"]))
    return GroundedSymbol.for_pool("inside", samples.X).fit(samples.X[rows], labels)


@pytest.fixture(scope="module")
def sessions(tmp_path_factory):
    right = teach_through_the_web(tmp_path_factory.mktemp("right"), 8)
    wrong = teach_through_the_web(tmp_path_factory.mktemp("wrong"), 8, wrong=True)
    return right, wrong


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


def test_wrong_answers_change_what_stage_two_perceives(sessions):
    """Catches a stage 2 that perceives through the oracle (or one fixed symbol) whatever a
    person taught: a session answered wrongly on purpose sees the same exploration worse."""
    right, wrong = sessions
    rows = {}
    for name, folder in (("right", right), ("wrong", wrong)):
        symbol = TeachingSession.open(folder, "inside", None, None, None, None).symbol()
        taught = {"session": str(folder), "answers": symbol.n_examples,
                  "symbol": symbol.to_dict()}
        config = replaced(TINY, {"symbol.grounding": ("taught",),
                                 "symbol.taught_symbol": taught})
        out = cleanup.CleanupExperiment(config).run(0, np.random.SeedSequence(3))
        rows[name] = tables(out.rows)["runs"][0]
    assert rows["right"]["transitions"] == rows["wrong"]["transitions"] == 12
    assert rows["wrong"]["perception_rate"] < rows["right"]["perception_rate"] - 0.2
    assert rows["wrong"]["inside_rate"] < rows["right"]["inside_rate"]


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


def test_inside_is_taught_on_the_cleanups_scenes(tmp_path):
    """Catches ``teach --symbol inside`` asking about scenes unlike the cleanup's (one tray,
    or pairs whose second object is no tray)."""
    session = TeachingSession.open(tmp_path / "s", "inside", None, None, None, None)
    names = {o.name for o in session.scenes[0].objects}
    assert {"blue_tray", "red_tray"} <= names and len(session.scenes) == 200
    kinds = [{o.name: o.kind for o in session.scenes[k].objects}
             for k in range(len(session.scenes))]
    assert all(kinds[s][g[1]] == "tray" and kinds[s][g[0]] in ("ball", "box")
               for s, g in zip(session.samples.scene, session.samples.groundings, strict=True))
    assert np.mean(session.labels()) > 0.2  # objects are often in a tray, as in the cleanup
