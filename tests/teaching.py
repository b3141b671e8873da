"""What the teaching tests share: a browser's side of a session through Flask's test client, the
answers a session's folder holds, and a session of ``inside`` taught through the web API (by the
oracle, or wrongly on purpose) with the symbol fitted directly to its answers."""

import json

from symground.grounding import GroundedSymbol
from symground.grounding.session import TeachingSession
from symground.web import Sitting, create_app
from worlds import label, write_pool
from worlds.cleanup import QUESTION_PROPOSAL, CleanupParams, cleanup_pool

TOKEN = "t0ken"


def web(session: TeachingSession, queries: int = 5):
    """A sitting of the session and a test client that sends its token."""
    sitting = Sitting(session, "local", queries)
    client = create_app(sitting, TOKEN).test_client()
    client.environ_base["HTTP_X_TOKEN"] = TOKEN
    return sitting, client


def answers(folder) -> list:
    """The answers in a session's folder, in order (``None``: skipped)."""
    return [json.loads(line)["answer"]
            for line in (folder / "answers.jsonl").read_text().splitlines()]


def teach_through_the_web(folder, count: int, wrong: bool = False):
    """A session of ``inside`` on cleanup scenes, ``count`` of its questions answered through
    the web API with the oracle's label (or its opposite); the session's folder."""
    pool = folder / "pool.jsonl"
    write_pool(cleanup_pool(15, 4, CleanupParams(objects=2), QUESTION_PROPOSAL), pool)
    session = TeachingSession.open(folder / "inside", "inside", None, str(pool), None, 0)
    sitting = Sitting(session, "global", count)
    client = create_app(sitting, TOKEN).test_client()
    headers = {"X-Token": TOKEN}
    try:
        for _ in range(count):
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
