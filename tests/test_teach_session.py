"""One teaching session, taught in the terminal and through the web API in turn (in-process:
Flask's test client), and the command line of ``teach --web``."""

import io
import json
import socket
import threading

import pytest

from symground.cli import main
from symground.grounding.session import TeachingSession, phrase
from symground.web import Sitting, create_app
from worlds import ObjectSpec, PoolRequest, Pose, Scene, sample_pool, write_pool
from worlds.sampler import PALETTE

TOKEN = "t0ken"


@pytest.fixture
def pool(tmp_path):
    path = tmp_path / "pool.jsonl"
    write_pool(sample_pool(PoolRequest(count=8, n_objects=2, seed=2)).scenes, path)
    return str(path)


def web(session: TeachingSession, queries: int = 5):
    sitting = Sitting(session, "local", queries)
    client = create_app(sitting, TOKEN).test_client()
    client.environ_base["HTTP_X_TOKEN"] = TOKEN
    return sitting, client


def answers(folder) -> list:
    return [json.loads(line)["answer"]
            for line in (folder / "answers.jsonl").read_text().splitlines()]


def test_a_session_moves_between_the_terminal_and_the_browser(tmp_path, pool):
    """Catches a browser that keeps its own record of the answers (or caches them) instead of
    the session's files: each side sees and extends what the other answered."""
    folder = tmp_path / "s"
    terminal = TeachingSession.open(folder, "on", None, pool, None, 0)
    terminal.run("local", 1, input_fn=lambda _: "y", output=io.StringIO())
    browser = TeachingSession.open(folder, "on", None, None, None, None)
    sitting, client = web(browser)
    try:
        state = client.get("/api/state").get_json()
        assert state["answers"] == 1 and state["yes"] == 1
        reply = client.post("/api/answer", json={"question": state["question"]["key"],
                                                 "answer": "no"})
        assert reply.status_code == 200 and reply.get_json()["answers"] == 2
        # the terminal goes on from both answers, and the browser sees its third
        terminal.run("local", 1, input_fn=lambda _: "y", output=io.StringIO())
        assert answers(folder) == [True, False, True]
        assert client.get("/api/state").get_json()["answers"] == 3
    finally:
        sitting.close()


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
        terminal.run("local", 1, input_fn=answer_in_the_browser_first, output=out)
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


def test_web_flags_need_web_and_a_busy_port_is_refused(tmp_path, pool, capsys):
    """Catches --port or --no-browser silently ignored without --web (the terminal teacher
    would start), and a port in use answered with a traceback."""
    base = ["teach", "--symbol", "on", "--session", str(tmp_path / "s"), "--pool", pool]
    for flags in (["--port", "9000"], ["--no-browser"], ["--host", "0.0.0.0"]):
        assert main(base + flags) == 2
        assert f"{flags[0]} is for --web" in capsys.readouterr().err
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen()
        port = busy.getsockname()[1]
        assert main(base + ["--web", "--no-browser", "--port", str(port)]) == 2
    err = capsys.readouterr().err
    assert f"--port {port}: cannot listen there" in err and "Traceback" not in err


def test_an_answer_waits_for_the_sessions_lock_and_then_sees_what_was_written(tmp_path, pool):
    """Catches a server that changes the session's files without taking the session's lock,
    or without reading the answers again under it: while another teacher (another server,
    the terminal) holds the lock and answers the same question, the browser's answer waits,
    and is then refused as stale instead of appended as a second answer to one question."""
    folder = tmp_path / "s"
    other = TeachingSession.open(folder, "on", None, pool, None, 0)
    sitting, client = web(TeachingSession.open(folder, "on", None, None, None, None))
    done = []
    try:
        key = client.get("/api/state").get_json()["question"]["key"]

        def answer():
            done.append(client.post("/api/answer", json={"question": key, "answer": "yes"}))
        with other.locked():
            waiting = threading.Thread(target=answer)
            waiting.start()
            waiting.join(1.0)
            assert not done  # the request waits for the lock
            question = other.next_question(other.strategy("local"))
            assert question.key == key
            other.record(question, False)
        waiting.join(30)
    finally:
        sitting.close()
    assert done[0].status_code == 409 and done[0].get_json()["state"]["answers"] == 1
    assert answers(folder) == [False]


def test_a_sitting_stops_asking_at_its_budget_and_an_undo_reopens_it(tmp_path, pool):
    """Catches a sitting that asks beyond --queries (or counts skips and undone answers
    wrongly), and one that accepts an answer once it has stopped asking."""
    folder = tmp_path / "s"
    sitting, client = web(TeachingSession.open(folder, "on", None, pool, None, 0), queries=2)
    try:
        for reply in ("skip", "yes"):
            key = client.get("/api/state").get_json()["question"]["key"]
            assert client.post("/api/answer", json={"question": key,
                                                    "answer": reply}).status_code == 200
        state = client.get("/api/state").get_json()
        assert state["question"] is None and state["sitting"] == {"asked": 2, "budget": 2}
        assert state["finished"] == "this sitting's 2 questions are answered"
        assert (state["answers"], state["skipped"], state["records"]) == (1, 1, 2)
        assert client.post("/api/answer", json={"question": key,
                                                "answer": "no"}).status_code == 409
        reopened = client.post("/api/undo", json={"records": 2}).get_json()
        assert reopened["question"]["key"] == key and reopened["sitting"]["asked"] == 1
        assert [r["answers"] for r in reopened["learning"]] == [0]
    finally:
        sitting.close()
    assert answers(folder) == [None]
