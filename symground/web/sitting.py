"""A teaching session served to browsers: this sitting's budget, the current question, the
answers and the learning picture, as JSON-ready dictionaries. Every call holds one lock (the
requests come on threads, and pybullet renders the pictures) and the session's file lock,
with the answers read afresh: a second tab, a second server or the terminal teacher may have
answered meanwhile."""

from __future__ import annotations

import hashlib
import json
import threading
from dataclasses import dataclass, field

from cliargs import ConfigError, plural
from worlds import TabletopWorld

from ..grounding.session import (
    ANSWER_WORDS,
    Question,
    TeachingSession,
    atom_text,
    describe,
    question_key,
)
from ..strategies import Strategy

CLOSE_WAIT = 10.0  # seconds a stopping server waits for a request in flight

REPLIES = {"yes": True, "no": False, "skip": None}


class UnknownQuestion(LookupError):
    """A question that is no grounding of the session's pool."""


class QuestionConflict(Exception):
    """A request about a question or answer that is no longer the current one (another tab
    answered first); ``state`` is the session as it is now."""

    def __init__(self, message: str, state: dict) -> None:
        super().__init__(message)
        self.state = state


def _check_reply(reply: str) -> None:
    """A reply the page can send, or a ConfigError (a 400) that does not repeat it."""
    if reply not in REPLIES:
        raise ConfigError("expected the answer yes, no or skip")


def _key(answer: dict) -> str:
    """The question a record answers, named as :attr:`Question.key` names it."""
    return question_key(answer["scene"], answer["grounding"])


def _revision(answers: list[dict]) -> str:
    """A short fingerprint of the session's records: any answer added, taken back or changed
    gives another."""
    return hashlib.sha256(json.dumps(answers).encode()).hexdigest()[:16]


@dataclass
class Sitting:
    """The session, how questions are chosen, and how many this sitting asks (``budget``):
    the sitting counts the answers and skips given since it began, less those undone."""

    session: TeachingSession
    strategy_name: str
    budget: int
    world: TabletopWorld = field(default_factory=TabletopWorld)
    lock: threading.Lock = field(default_factory=threading.Lock, repr=False)
    start: int = field(init=False)
    strategy: Strategy = field(init=False)
    keys: dict[str, Question] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        s = self.session
        self.start = len(s.answers)
        self.strategy = s.strategy(self.strategy_name)
        self.keys = {q.key: q for q in (Question(k, int(s.samples.scene[k]),
                                                 tuple(s.samples.groundings[k]))
                                        for k in range(len(s.samples)))}

    def close(self, wait: float = CLOSE_WAIT) -> bool:
        """Close the world once no request renders with it (pybullet must not be disconnected
        under a rendering thread), waiting at most ``wait`` seconds for a request in flight:
        a stopping server does not wait for ever on one that hangs (the process's end frees
        the world). Whether the world was closed."""
        if not self.lock.acquire(timeout=wait):
            return False
        try:
            self.world.close()
            return True
        finally:
            self.lock.release()

    # ---- requests ------------------------------------------------------------------------

    def state(self) -> dict:
        with self.lock, self.session.locked():
            return self._state()

    def answer(self, key: str, reply: str) -> dict:
        """Record ``reply`` (yes, no or skip) to the question ``key``, which must be the
        current one."""
        _check_reply(reply)
        if key not in self.keys:
            raise UnknownQuestion("no question of that name in the session's pool")
        with self.lock, self.session.locked():
            current = self._current()
            if current is None or current.key != key:
                raise QuestionConflict(
                    f"question {key} is not the one asked now (answered in another tab?); "
                    "the page shows the current question", self._state())
            self.session.record(current, REPLIES[reply])
            return self._state()

    def undo(self, answers: int | None = None, revision: str | None = None) -> dict:
        """Take back the last answer; with ``answers``, only if the session holds that many,
        with ``revision``, only if its answers are the ones of that revision (so that a tab
        cannot undo an answer it has not seen)."""
        with self.lock, self.session.locked():
            if answers is not None and answers != len(self.session.answers):
                raise QuestionConflict(
                    f"the session holds {len(self.session.answers)} answers, not {answers} "
                    "(changed in another tab?); nothing was undone", self._state())
            self._check_revision(revision, "undone")
            if self.session.undo() is None:
                raise QuestionConflict("there is no answer to undo", self._state())
            return self._state()

    def change(self, record: int, key: str, reply: str, revision: str | None = None) -> dict:
        """Change the answer of an earlier record (0: the first), which must still be the
        question ``key`` (and, with ``revision``, the answers those of that revision), so
        that a tab cannot change a record it has not seen."""
        _check_reply(reply)
        if record < 0:
            raise ConfigError("expected a record number from 0, the first")
        with self.lock, self.session.locked():
            answers = self.session.answers
            if record >= len(answers):
                raise QuestionConflict(f"the session holds {plural(len(answers), 'record')} "
                                       "(changed in another tab?); nothing was changed",
                                       self._state())
            if _key(answers[record]) != key:
                raise QuestionConflict(
                    f"record {record + 1} is no longer the question the page shows (changed in "
                    "another tab?); nothing was changed", self._state())
            self._check_revision(revision, "changed")
            self.session.change(record, REPLIES[reply])
            return self._state()

    def answers_csv(self) -> str:
        """The session's answers as CSV, read afresh under the locks."""
        with self.lock, self.session.locked():
            return self.session.answers_csv()

    def _check_revision(self, revision: str | None, verb: str) -> None:
        if revision is not None and revision != _revision(self.session.answers):
            raise QuestionConflict(f"the answers changed since the page showed them (in "
                                   f"another tab?); nothing was {verb}", self._state())

    # ---- what a browser sees -------------------------------------------------------------

    @property
    def asked(self) -> int:
        """Questions answered or skipped in this sitting."""
        return max(0, len(self.session.answers) - self.start)

    def _current(self) -> Question | None:
        if self.asked >= self.budget:
            return None
        return self.session.next_question(self.strategy)

    def _state(self) -> dict:
        s = self.session
        answered = s.answered
        yes = sum(a["answer"] for a in answered)
        question = self._current()
        last = s.answers[-1] if s.answers else None
        return {
            "symbol": s.symbol_name, "session": str(s.directory),
            "answers": len(answered), "yes": yes, "no": len(answered) - yes,
            "skipped": len(s.answers) - len(answered), "records": len(s.answers),
            "sitting": {"asked": self.asked, "budget": self.budget},
            "question": None if question is None else self._describe(question),
            "finished": None if question is not None else (
                "every grounding of the pool has been asked" if self.asked < self.budget
                else f"this sitting's {self.budget} questions are answered"),
            "last": None if last is None else self._record(last),
            "history": [self._record(a) for a in s.answers],
            "revision": _revision(s.answers),
            "learning": s.learning(), "oracle": s.labels() is not None,
        }

    def _record(self, answer: dict) -> dict:
        """A record as the page lists it: its question, scene, atom, answer and picture."""
        picture = self.session.picture_path(answer["scene"], answer["grounding"])
        return {"key": _key(answer), "scene": answer["scene"],
                "answer": ANSWER_WORDS[answer["answer"]],
                "atom": atom_text(self.session.symbol_name, answer["grounding"]),
                "image": f"files/{picture.name}" if picture.exists() else None}

    def _describe(self, question: Question) -> dict:
        s = self.session
        scene = s.scenes[question.scene]
        picture = s.picture(question, self.world)
        objects = [describe(scene, name) for name in question.grounding]
        return {"key": question.key, "number": len(s.answers) + 1, "text": s.words(question),
                "atom": s.atom(question), "objects": objects,
                "image": f"files/{picture.name}"}
