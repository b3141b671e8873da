"""A teaching session served to browsers: this sitting's budget, the current question, the
answers and the learning picture, as JSON-ready dictionaries. Every call holds one lock (the
requests come on threads, and pybullet renders the pictures) and the session's file lock,
with the answers read afresh: a second tab, a second server or the terminal teacher may have
answered meanwhile."""

from __future__ import annotations

import threading
from dataclasses import dataclass, field

import numpy as np

from cliargs import ConfigError
from worlds import TabletopWorld

from ..grounding.session import (
    ANSWER_WORDS,
    Question,
    TeachingSession,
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
    if reply not in REPLIES:
        raise ConfigError("expected the answer yes, no or skip")


def _key(answer: dict) -> str:
    return question_key(answer["scene"], answer["grounding"])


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

    def undo(self, answers: int | None = None) -> dict:
        """Take back the last answer; with ``answers``, only if the session holds that many
        (so that a tab cannot undo an answer it has not seen)."""
        with self.lock, self.session.locked():
            if answers is not None and answers != len(self.session.answers):
                raise QuestionConflict(
                    f"the session holds {len(self.session.answers)} answers, not {answers} "
                    "(changed in another tab?); nothing was undone", self._state())
            if self.session.undo() is None:
                raise QuestionConflict("there is no answer to undo", self._state())
            return self._state()

    def change(self, record: int, key: str, reply: str) -> dict:
        """Change the answer of an earlier record (0: the first), which must still be the
        question ``key`` (so that a tab cannot change a record it has not seen)."""
        _check_reply(reply)
        with self.lock, self.session.locked():
            answers = self.session.answers
            if not 0 <= record < len(answers) or _key(answers[record]) != key:
                raise QuestionConflict(
                    f"record {record + 1} is no longer the question the page shows (changed in "
                    "another tab?); nothing was changed", self._state())
            self.session.change(record, REPLIES[reply])
            return self._state()

    def answers_csv(self) -> str:
        with self.lock, self.session.locked():
            return self.session.answers_csv()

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
        labels = s.labels()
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
            "learning": s.learning(), "oracle": labels is not None,
            # before any answer the symbol says no everywhere: the rate it starts from
            "baseline": None if labels is None else float(np.mean(labels != 1)),
        }

    def _record(self, answer: dict) -> dict:
        return {"key": _key(answer), "answer": ANSWER_WORDS[answer["answer"]],
                "atom": f"{self.session.symbol_name}({', '.join(answer['grounding'])})"}

    def _describe(self, question: Question) -> dict:
        s = self.session
        scene = s.scenes[question.scene]
        picture = s.picture(question, self.world)
        objects = [describe(scene, name) for name in question.grounding]
        return {"key": question.key, "number": len(s.answers) + 1, "text": s.words(question),
                "atom": s.atom(question), "objects": objects,
                "image": f"files/{picture.name}"}
