"""The teaching page's web application through Flask's test client: the token on every route,
bodies it refuses, the files it serves, earlier answers changed and exported, and token errors
a person can read."""

import csv
import io
import json
import os
import re

import pytest

from symground.grounding.session import TeachingSession
from symground.web import create_app
from tests.teaching import TOKEN, answers, web

SAMPLE_VALUES = {"path": "x", "default": "x", "string": "x", "int": "1", "filename": "x"}


@pytest.fixture
def served(tmp_path, pool):
    """A sitting with one answer given, and a client that sends no token by itself."""
    sitting, client = web(TeachingSession.open(tmp_path / "s", "on", None, pool, None, 0))
    key = client.get("/api/state").get_json()["question"]["key"]
    client.post("/api/answer", json={"question": key, "answer": "yes"})
    yield sitting, create_app(sitting, TOKEN)
    sitting.close()


def _routes(app):
    """(method, path) of every route of the app, its variables filled with sample values."""
    for rule in app.url_map.iter_rules():
        path = re.sub(r"<(?:(\w+):)?\w+>",
                      lambda m: SAMPLE_VALUES[m.group(1) or "default"], rule.rule)
        for method in sorted(rule.methods - {"HEAD", "OPTIONS"}):
            yield method, path


def test_every_route_refuses_a_missing_or_wrong_token_wherever_it_is_sent(served, tmp_path):
    """Walks the app's url_map. Catches the token check skipped on one route (an undo
    without the token deleted a saved answer), and a check that compares only the URL's token
    (a wrong header or cookie would pass), for every route the app has now or gets later."""
    sitting, app = served
    routes = list(_routes(app))
    assert {path for _, path in routes} >= {"/", "/api/state", "/api/answer", "/api/undo",
                                             "/api/change", "/answers.csv", "/files/x",
                                             "/assets/x"}
    client = app.test_client()
    body = {"records": 1, "question": "0:o1,o2", "answer": "no", "record": 0}
    for method, path in routes:
        send = {"method": method, "json": body}
        assert client.open(path, **send).status_code == 401, (method, path)
        assert client.open(f"{path}?token={TOKEN}x", **send).status_code == 403, (method, path)
        assert client.open(path, headers={"X-Token": "wrong"}, **send).status_code == 403
        client.set_cookie("symground_token", "wrong")
        assert client.open(path, **send).status_code == 403, (method, path)
        client.delete_cookie("symground_token")
    assert answers(tmp_path / "s") == [True]  # no request without the token changed a thing
    right = app.test_client()
    right.set_cookie("symground_token", TOKEN)
    assert right.get("/api/state").status_code == 200
    assert right.get("/assets/teach.js", headers={"X-Token": TOKEN}).status_code == 200


def test_large_deep_or_malformed_bodies_are_refused_without_echo(served, tmp_path):
    """Catches a server without a size limit (a 50 MB key was accepted and echoed back), a
    deep JSON document answered with a 500 RecursionError, and errors that repeat what the
    request sent (a file name too long for the file system, or with a NUL, was a 500 that
    repeated the name and the session's path)."""
    _, app = served
    client = app.test_client()
    client.environ_base["HTTP_X_TOKEN"] = TOKEN
    marker = "zqxj" * 20
    huge = client.post("/api/answer", data=json.dumps({"question": marker * 20000,
                                                       "answer": "yes"}),
                       content_type="application/json")
    assert huge.status_code == 413 and "error" in huge.get_json()
    deep = client.post("/api/undo", data="[" * 30000 + "]" * 30000,
                       content_type="application/json")
    assert deep.status_code == 400 and "expected a JSON object" in deep.get_json()["error"]
    for path, sent in (("/api/answer", {"question": marker, "answer": "yes"}),
                       ("/api/answer", {"question": "0:o1,o2", "answer": marker}),
                       ("/api/change", {"record": 0, "question": marker, "answer": "no"})):
        reply = client.post(path, json=sent)
        assert reply.status_code in (400, 404, 409) and marker not in reply.get_data(True)
    for name in (f"{marker}.png", marker * 4, f"{marker}%00.png"):  # 320 characters: too long
        missing = client.get(f"/files/{name}")
        assert missing.status_code == 404 and marker not in missing.get_data(True), name
        assert str(tmp_path) not in missing.get_data(True)
    broken = client.post("/api/answer", data="{not json", content_type="application/json")
    assert broken.status_code == 400


def test_files_are_served_only_from_inside_the_session_folder(served, tmp_path):
    """Catches a symbolic link in the session's folder served wherever it points (werkzeug's
    safe join checks the name, not where a link leads)."""
    sitting, app = served
    client = app.test_client()
    client.environ_base["HTTP_X_TOKEN"] = TOKEN
    picture = client.get("/api/state").get_json()["question"]["image"]
    assert client.get(f"/{picture}").status_code == 200
    secret = tmp_path / "secret.txt"
    secret.write_text("not for the page")
    os.symlink(secret, sitting.session.directory / "link.png")
    os.symlink(sitting.session.directory / picture.removeprefix("files/"),
               sitting.session.directory / "inside.png")
    assert client.get("/files/link.png").status_code == 404
    assert client.get("/files/inside.png").status_code == 200  # a link within the folder
    assert client.get("/files/").status_code == 404  # the folder itself is no file


def test_relative_session_folders_are_served_from_where_the_session_is(tmp_path, pool,
                                                                        monkeypatch):
    """Catches the folder resolved against Flask's root (the symground/web package) instead
    of the working directory: every picture of a relative --session was a 404."""
    monkeypatch.chdir(tmp_path)
    from pathlib import Path

    sitting, client = web(TeachingSession.open(Path("relative"), "on", None, pool, None, 0))
    try:
        picture = client.get("/api/state").get_json()["question"]["image"]
        reply = client.get(f"/{picture}")
        assert reply.status_code == 200 and reply.data[:4] == b"\x89PNG"
    finally:
        sitting.close()


def test_an_earlier_answer_is_changed_in_its_place_and_exported(tmp_path, pool):
    """Catches a change appended as a new record (or applied to another record), a change
    from a tab that no longer shows that record, a symbol not refitted after a change, and an
    export that loses the order or the skipped questions."""
    folder = tmp_path / "s"
    sitting, client = web(TeachingSession.open(folder, "on", None, pool, None, 0), queries=5)
    try:
        for reply in ("yes", "skip", "no"):
            key = client.get("/api/state").get_json()["question"]["key"]
            client.post("/api/answer", json={"question": key, "answer": reply})
        state = client.get("/api/state").get_json()
        history = state["history"]
        assert [h["answer"] for h in history] == ["yes", "skip", "no"]
        before = json.loads((folder / "symbol.json").read_text())
        changed = client.post("/api/change", json={"record": 0, "question": history[0]["key"],
                                                   "answer": "no"})
        assert changed.status_code == 200
        assert [h["answer"] for h in changed.get_json()["history"]] == ["no", "skip", "no"]
        assert answers(folder) == [False, None, False]
        assert json.loads((folder / "symbol.json").read_text()) != before
        assert changed.get_json()["sitting"]["asked"] == 3  # a change asks nothing more
        stale = client.post("/api/change", json={"record": 1, "question": history[0]["key"],
                                                 "answer": "yes"})
        assert stale.status_code == 409 and answers(folder) == [False, None, False]
        beyond = client.post("/api/change", json={"record": 7, "question": history[0]["key"],
                                                  "answer": "yes"})
        assert beyond.status_code == 409
        assert beyond.get_json()["error"].startswith("the session holds 3 records")
        negative = client.post("/api/change", json={"record": -1, "question": history[0]["key"],
                                                    "answer": "yes"})
        assert negative.status_code == 400 and answers(folder) == [False, None, False]
        old = client.post("/api/change", json={"record": 0, "question": history[0]["key"],
                                               "answer": "yes", "revision": state["revision"]})
        assert old.status_code == 409 and answers(folder) == [False, None, False]
        exported = client.get("/answers.csv")
        assert exported.mimetype == "text/csv"
        rows = list(csv.DictReader(io.StringIO(exported.get_data(True))))
        assert [r["answer"] for r in rows] == ["no", "skip", "no"]
        assert [r["record"] for r in rows] == ["1", "2", "3"]
        assert rows[1]["atom"] == history[1]["atom"]
    finally:
        sitting.close()


def test_the_rate_starts_at_the_share_the_oracle_calls_no(tmp_path, pool):
    """Catches the page's explanation of the rate before any answer ("the robot says no to
    everything, which scores the share of the pool the oracle calls no") made untrue: a
    symbol that does not say no everywhere before its first answer."""
    session = TeachingSession.open(tmp_path / "s", "on", None, pool, None, 0)
    first = session.learning()[0]
    assert first["answers"] == 0
    assert session.symbol().predict_proba(session.samples.X).max() <= 0.5
    assert first["rate"] == pytest.approx(float((session.labels() != 1).mean()))


def test_an_undo_from_a_tab_that_did_not_see_the_last_answer_is_refused(tmp_path, pool):
    """Catches an undo guarded by the number of records alone: another tab undid the last
    answer and gave another (the count is the same again), and the first tab's undo took
    back an answer it never saw."""
    folder = tmp_path / "s"
    sitting, client = web(TeachingSession.open(folder, "on", None, pool, None, 0), queries=5)
    try:
        for reply in ("yes", "yes"):
            key = client.get("/api/state").get_json()["question"]["key"]
            client.post("/api/answer", json={"question": key, "answer": reply})
        seen = client.get("/api/state").get_json()  # the first tab's view
        assert client.post("/api/undo", json={"records": 2}).status_code == 200  # another tab
        key = client.get("/api/state").get_json()["question"]["key"]
        client.post("/api/answer", json={"question": key, "answer": "skip"})
        assert answers(folder) == [True, None]
        stale = client.post("/api/undo", json={"records": seen["records"],
                                               "revision": seen["revision"]})
        assert stale.status_code == 409 and answers(folder) == [True, None]
        now = stale.get_json()["state"]
        assert client.post("/api/undo", json={"records": now["records"],
                                              "revision": now["revision"]}).status_code == 200
        assert answers(folder) == [True]
    finally:
        sitting.close()


def test_a_browser_without_the_token_gets_a_page_and_the_api_json(served):
    """Catches token errors shown to a person as raw JSON."""
    _, app = served
    client = app.test_client()
    page = client.get("/", headers={"Accept": "text/html,*/*;q=0.8"})
    assert page.status_code == 401 and page.mimetype == "text/html"
    assert "<h1>401 Unauthorized</h1>" in page.get_data(True)
    assert "open the address that" in page.get_data(True)
    wrong = client.get("/?token=nope", headers={"Accept": "text/html"})
    assert wrong.status_code == 403 and "Open the address it printed last" in wrong.get_data(True)
    api = client.get("/api/state", headers={"Accept": "text/html"})
    assert api.status_code == 401 and "error" in api.get_json()
