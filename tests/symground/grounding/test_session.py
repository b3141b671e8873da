"""A teaching session: the question in words, an answer given elsewhere meanwhile, the settings
a session keeps, and the cleanup's scenes for ``inside``."""

import io
from pathlib import Path

import numpy as np
import pytest

from symground.grounding.session import TeachingSession, phrase
from symground.grounding.terminal import teach_in_terminal
from tests.teaching import answers, web
from worlds import ObjectSpec, Pose, Scene
from worlds.sampler import PALETTE


@pytest.fixture
def files(pool):
    """The folder of the pool, ``pool.jsonl``."""
    return Path(pool).parent


def test_a_terminal_answer_to_a_question_answered_elsewhere_is_dropped(tmp_path, pool):
    """Catches a terminal teacher that appends its answer without re-reading the session
    (the question it asked was answered in the browser meanwhile: two answers to one)."""
    folder = tmp_path / "s"
    terminal = TeachingSession.open(folder, "on", None, pool, None, 0)
    sitting, client = web(TeachingSession.open(folder, "on", None, None, None, None))
    out = io.StringIO()

    def answer_in_the_browser_first(prompt):
        state = client.get("/api/state").get_json()
        client.post("/api/answer", json={"question": state["question"]["key"],
                                         "answer": "no"})
        return "y"
    try:
        teach_in_terminal(terminal, "local", 1, input_fn=answer_in_the_browser_first, output=out)
    finally:
        sitting.close()
    assert answers(folder) == [False]
    assert "answered elsewhere meanwhile" in out.getvalue()


def test_the_question_in_words():
    """Catches questions that name the predicate instead of asking it, or that cannot tell
    two objects apart that look the same."""
    box = ObjectSpec("o1", "box", (0.05,) * 3, PALETTE[0])
    cylinder = ObjectSpec("o2", "cylinder", (0.05,) * 3, PALETTE[2])
    twin = ObjectSpec("o3", "box", (0.05,) * 3, PALETTE[0])
    poses = (Pose((0, 0, 0.025)), Pose((0.2, 0, 0.025)), Pose((-0.2, 0, 0.025)))
    scene = Scene((box, cylinder), poses[:2])
    assert phrase(scene, "on", ("o1", "o2")) == "Is the red box on the green cylinder?"
    assert phrase(scene, "close", ("o2", "o1")) == "Is the green cylinder close to the red box?"
    assert phrase(scene, "upright", ("o2",)) == "Is the green cylinder upright?"
    assert phrase(scene, "near", ("o1", "o2")) == \
        "Does near(the red box, the green cylinder) hold?"
    twins = Scene((box, cylinder, twin), poses)
    assert phrase(twins, "on", ("o3", "o2")) == "Is the red box o3 on the green cylinder?"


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


def test_an_explicit_setting_that_disagrees_with_a_session_is_refused(files):
    from symground.grounding.session import SessionError, TeachingSession

    session = files / "teach-on"
    first = TeachingSession.open(session, "on", None, str(files / "pool.jsonl"), None, 3)
    assert first.seed == 3 and (session / "session.json").exists()
    # resuming without the flags, or with the same ones, is fine
    assert TeachingSession.open(session, "on", None, None, None, None).seed == 3
    assert TeachingSession.open(session, "on", 2, str(files / "pool.jsonl"), None, 3).seed == 3
    with pytest.raises(SessionError, match=r"--seed 4 \(the session's: 3\).*another --session"):
        TeachingSession.open(session, "on", None, None, None, 4)
    other = files / "other.jsonl"
    other.write_text((files / "pool.jsonl").read_text())
    with pytest.raises(SessionError, match="--pool"):
        TeachingSession.open(session, "on", None, str(other), None, None)
