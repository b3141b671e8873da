"""A sitting served to browsers, through Flask's test client: one session whose files the
terminal shares, its lock, its budget and undo."""

import io
import threading

from symground.grounding.session import TeachingSession
from symground.grounding.terminal import teach_in_terminal
from tests.teaching import answers, web


def test_a_session_moves_between_the_terminal_and_the_browser(tmp_path, pool):
    """Catches a browser that keeps its own record of the answers (or caches them) instead of
    the session's files: each side sees and extends what the other answered."""
    folder = tmp_path / "s"
    terminal = TeachingSession.open(folder, "on", None, pool, None, 0)
    teach_in_terminal(terminal, "local", 1, input_fn=lambda _: "y", output=io.StringIO())
    browser = TeachingSession.open(folder, "on", None, None, None, None)
    sitting, client = web(browser)
    try:
        state = client.get("/api/state").get_json()
        assert state["answers"] == 1 and state["yes"] == 1
        reply = client.post("/api/answer", json={"question": state["question"]["key"],
                                                 "answer": "no"})
        assert reply.status_code == 200 and reply.get_json()["answers"] == 2
        # the terminal goes on from both answers, and the browser sees its third
        teach_in_terminal(terminal, "local", 1, input_fn=lambda _: "y", output=io.StringIO())
        assert answers(folder) == [True, False, True]
        assert client.get("/api/state").get_json()["answers"] == 3
    finally:
        sitting.close()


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


def test_closing_waits_for_a_request_in_flight_but_not_for_ever(tmp_path, pool):
    """Catches a close that disconnects pybullet under a request still rendering with it,
    and one that waits without end for a request that never finishes (a stopped server that
    keeps running)."""
    import time

    sitting, _ = web(TeachingSession.open(tmp_path / "s", "on", None, pool, None, 0))
    busy = threading.Event()

    def request(seconds: float) -> None:
        with sitting.lock:  # as a request does while it renders
            busy.set()
            time.sleep(seconds)

    worker = threading.Thread(target=request, args=(1.0,))
    worker.start()
    busy.wait()
    t0 = time.monotonic()
    assert sitting.close(wait=5.0) is True  # waited for the request, then closed
    assert 0.5 < time.monotonic() - t0 < 5.0
    worker.join()
    stuck, _ = web(TeachingSession.open(tmp_path / "t", "on", None, pool, None, 0))
    stuck.lock.acquire()  # a request that never ends
    closed: list[bool] = []
    closing = threading.Thread(target=lambda: closed.append(stuck.close(wait=0.5)),
                               daemon=True)
    try:
        closing.start()
        closing.join(3.0)
        assert closed == [False]  # gave up waiting, the world left to the process's end
    finally:
        stuck.lock.release()
        closing.join()
        stuck.close()
