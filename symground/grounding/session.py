"""Teaching a symbol by answering yes or no about scenes the robot picks (thesis Sec. 5.5).

A session lives in a directory: ``session.json`` (the symbol and the pool), ``pool.jsonl``
(feasible scenes, sampled once unless a pool is given; for ``inside``, cleanup scenes),
``answers.jsonl`` (one line per answer, written as it comes: the scene, the grounding and the
answer, ``null`` for a skipped question) and ``symbol.json`` (the learned symbol, saved after
every answer), beside each question's picture. Running the command again resumes the session,
in the terminal (:mod:`symground.grounding.terminal`) or in a browser (``symground.web``):
both change the files only under the session's lock (``session.lock``), re-reading the answers
first, so that two teachers of one session cannot corrupt its files.

Which question comes next depends only on the session and its answers so far, so a session
resumed, or shown in a second browser tab, asks the same question.
"""

from __future__ import annotations

import csv
import fcntl
import io
import json
import os
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from cliargs import ConfigError, FileError, read_text, write_atomic
from worlds import (
    PREDICATES,
    ObjectParams,
    PoolRequest,
    Scene,
    TabletopWorld,
    highlighted,
    read_pool,
    sample_pool,
    save_png,
    write_pool,
)
from worlds.cleanup import QUESTION_PROPOSAL, CleanupParams, cleanup_pool
from worlds.sampler import color_name

from ..information import bernoulli_entropy
from ..strategies import GlobalEntropy, LocalEntropy, Random, Strategy
from .features import Samples, pool_samples
from .questioning import oracle_labels
from .symbols import DEFAULT_ARITY, SECOND_KIND, GroundedSymbol, SymbolBelief

POOL_SCENES = 200
REFERENCES = 100  # pool samples at which the global criterion measures the entropy
CLEANUP_SYMBOLS = ("inside",)  # symbols taught on the cleanup's scenes (objects and trays)
ANSWER_WORDS = {True: "yes", False: "no", None: "skip"}
PREDICATE_WORDS = {"on": "on", "inside": "inside", "close": "close to", "upright": "upright"}


class SessionError(ConfigError):
    """A session directory that does not fit the request."""


def describe(scene: Scene, name: str) -> str:
    o = scene.objects[scene.index(name)]
    return f"{name}: {color_name(o.color)} {o.kind}, {max(o.size) * 100:.0f} cm"


def _called(scene: Scene, name: str) -> str:
    """"the red box", with the object's name when another object looks the same."""
    o = scene.objects[scene.index(name)]
    look = (color_name(o.color), o.kind)
    twins = sum((color_name(x.color), x.kind) == look for x in scene.objects)
    return f"the {look[0]} {look[1]}" + (f" {name}" if twins > 1 else "")


def phrase(scene: Scene, predicate: str, grounding: tuple[str, ...]) -> str:
    """The question in words: "Is the red box on the green cylinder?"."""
    things = [_called(scene, n) for n in grounding]
    if predicate in PREDICATE_WORDS:
        words = PREDICATE_WORDS[predicate]
        return f"Is {things[0]} {words}{' ' + things[1] if len(things) > 1 else ''}?"
    return f"Does {predicate}({', '.join(things)}) hold?"


@dataclass(frozen=True)
class Question:
    """A grounding of the pool to ask about: ``sample`` indexes the session's samples."""

    sample: int
    scene: int
    grounding: tuple[str, ...]

    @property
    def key(self) -> str:
        """The question's name in the browser's requests: "12:o1,o2" (scene, grounding)."""
        return question_key(self.scene, self.grounding)


def question_key(scene: int, grounding: Sequence[str]) -> str:
    """The name of the question about ``grounding`` in scene ``scene``: "12:o1,o2"."""
    return f"{scene}:{','.join(grounding)}"


def atom_text(symbol: str, grounding: Sequence[str]) -> str:
    """The atom asked about, as the rule language writes it: "on(o1, o2)"."""
    return f"{symbol}({', '.join(grounding)})"


def _read_answers(path: Path) -> list[dict]:
    """The answers file's records; a line that is no answer is a file error at its place."""
    if not path.exists():
        return []
    answers = []
    for n, line in enumerate(read_text(path).splitlines(), start=1):
        if not line.strip():
            continue
        try:
            answer = json.loads(line)
        except json.JSONDecodeError as e:
            raise FileError.at(path, n, e.colno, f"not JSON: {e.msg}", line) from None
        if not (isinstance(answer, dict) and isinstance(answer.get("scene"), int)
                and isinstance(answer.get("grounding"), list)
                and answer.get("answer") in (True, False, None)):
            raise FileError.at(path, n, 1, 'expected {"scene": N, "grounding": [...], '
                            '"answer": true, false or null}', line)
        answers.append(answer)
    return answers


def _pool_scenes(symbol: str, objects: int, seed: int) -> list[Scene]:
    """A new session's pool: cleanup scenes (two trays) for the cleanup's symbols, else
    scenes of ``objects`` objects (with a tray for a symbol whose second argument is one)."""
    if symbol in CLEANUP_SYMBOLS:
        return cleanup_pool(POOL_SCENES, seed, CleanupParams(objects=objects), QUESTION_PROPOSAL)
    request = PoolRequest(count=POOL_SCENES, n_objects=objects, seed=seed,
                          objects=ObjectParams(trays=1 if symbol in SECOND_KIND else 0))
    return sample_pool(request).scenes


def _read_json(path: Path) -> dict:
    """A session's record; one that is no JSON object is a file error at its place."""
    try:
        value = json.loads(read_text(path))
    except json.JSONDecodeError as e:
        raise FileError.at(path, e.lineno, e.colno, f"not JSON: {e.msg}") from None
    if not isinstance(value, dict) or "symbol" not in value:
        raise FileError.at(path, 0, 0, "not a teaching session's record")
    return value


def _samples(scenes: list[Scene], arity: int, symbol: str, where: str) -> Samples:
    samples = pool_samples(scenes, arity, SECOND_KIND.get(symbol))
    if not len(samples):
        raise SessionError(f"{where} has no groundings of a "
                           f"{'unary' if arity == 1 else 'binary'} symbol")
    return samples


@dataclass
class TeachingSession:
    """A teaching session's pool, samples and answers (skipped questions included, with the
    answer ``None``), and the files in its directory."""

    directory: Path
    symbol_name: str
    arity: int
    scenes: list[Scene]
    samples: Samples
    answers: list[dict]
    seed: int
    _fits: dict = field(default_factory=dict, repr=False)  # answers so far -> their symbol
    _labels: np.ndarray | None = field(default=None, repr=False)
    _measured: dict = field(default_factory=dict, repr=False)  # answers -> learning row
    _next: dict = field(default_factory=dict, repr=False)  # (strategy, answers) -> question

    @classmethod
    def open(cls, directory: Path, symbol: str, arity: int | None, pool: str | None,
             objects: int | None, seed: int | None) -> TeachingSession:
        """Resume the session in ``directory``, or start one there. A new session's inputs
        are checked before anything is written; for an existing one, an explicit setting
        that differs from the one it was started with is an error."""
        meta_path = directory / "session.json"
        if meta_path.exists():
            meta = _read_json(meta_path)
            if meta["symbol"] != symbol:
                raise SessionError(f"{directory} is a session teaching {meta['symbol']!r}, "
                                   f"not {symbol!r}; choose another --session")
            asked = {"--arity": (arity, meta["arity"]), "--seed": (seed, meta["seed"]),
                     "--objects": (objects, meta.get("objects")),
                     "--pool": (pool and str(Path(pool).resolve()), meta["pool"])}
            conflicts = [f"{flag} {given} (the session's: {had})"
                         for flag, (given, had) in asked.items()
                         if given is not None and given != had]
            if conflicts:
                raise SessionError(f"{directory} was started with other settings: "
                                   f"{'; '.join(conflicts)}. Run without them to go on, or "
                                   f"start afresh with another --session (or remove "
                                   f"{directory})")
            scenes = read_pool(meta["pool"])
            samples = _samples(scenes, meta["arity"], symbol, meta["pool"])
        else:
            arity = arity or DEFAULT_ARITY.get(symbol, 2)
            seed = 0 if seed is None else seed
            if objects is None:
                objects = CleanupParams().objects if symbol in CLEANUP_SYMBOLS else 2
            scenes = _pool_scenes(symbol, objects, seed) if pool is None else read_pool(pool)
            samples = _samples(scenes, arity, symbol, pool or "the sampled pool")
            directory.mkdir(parents=True, exist_ok=True)
            if pool is None:
                pool = str(directory / "pool.jsonl")
                write_pool(scenes, pool)
            meta = {"symbol": symbol, "arity": arity, "pool": str(Path(pool).resolve()),
                    "seed": seed, "objects": objects}
            meta_path.write_text(json.dumps(meta, indent=2))
        session = cls(directory, symbol, meta["arity"], scenes, samples, [], meta["seed"])
        session.reload()
        return session

    # ---- the files -----------------------------------------------------------------------

    @property
    def answers_path(self) -> Path:
        return self.directory / "answers.jsonl"

    @property
    def symbol_path(self) -> Path:
        return self.directory / "symbol.json"

    def reload(self) -> None:
        """Read the answers again (another teacher of the session may have written)."""
        answers = _read_answers(self.answers_path)
        for a in answers:
            self._index(a)  # every answer is about a grounding of the pool
        self.answers = answers

    @contextmanager
    def locked(self) -> Iterator[TeachingSession]:
        """Hold the session's lock (across processes and threads: each call opens its own
        lock file) with the answers read afresh."""
        with open(self.directory / "session.lock", "a") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            try:
                self.reload()
                yield self
            finally:
                fcntl.flock(lock, fcntl.LOCK_UN)

    def record(self, question: Question, reply: bool | None) -> None:
        """Append an answer (``None``: skipped) and save the symbol; call under
        :meth:`locked`."""
        answer = {"scene": question.scene, "grounding": list(question.grounding),
                  "answer": reply}
        with open(self.answers_path, "a") as fh:
            fh.write(json.dumps(answer) + "\n")
            fh.flush()
            os.fsync(fh.fileno())
        self.answers.append(answer)
        self._save_symbol()

    def undo(self) -> dict | None:
        """Take back the last answer (or skip), if any, and save the symbol; call under
        :meth:`locked`."""
        if not self.answers:
            return None
        last = self.answers.pop()
        self._rewrite_answers()
        self._save_symbol()
        return last

    def change(self, record: int, reply: bool | None) -> dict:
        """Replace the answer of record ``record`` (0: the first; ``None``: skipped), keeping
        its place, and save the symbol; call under :meth:`locked`. The changed record."""
        if not 0 <= record < len(self.answers):
            raise SessionError(f"the session holds {len(self.answers)} records; there is no "
                               f"record {record + 1}")
        self.answers[record] = {**self.answers[record], "answer": reply}
        self._rewrite_answers()
        self._save_symbol()
        return self.answers[record]

    def answers_csv(self) -> str:
        """The answers as CSV, one row per record in the order given: its number, the scene,
        the objects, the atom and yes, no or skip."""
        out = io.StringIO()
        rows = csv.writer(out, lineterminator="\n")
        rows.writerow(["record", "scene", "objects", "atom", "answer"])
        for n, a in enumerate(self.answers, start=1):
            rows.writerow([n, a["scene"], " ".join(a["grounding"]),
                           atom_text(self.symbol_name, a["grounding"]),
                           ANSWER_WORDS[a["answer"]]])
        return out.getvalue()

    def _rewrite_answers(self) -> None:
        write_atomic(self.answers_path, "".join(json.dumps(a) + "\n" for a in self.answers))

    def _save_symbol(self) -> None:
        write_atomic(self.symbol_path, json.dumps(self.symbol().to_dict()))

    # ---- learning ------------------------------------------------------------------------

    def _index(self, answer: dict) -> int:
        for k in np.flatnonzero(self.samples.scene == answer["scene"]):
            if list(self.samples.groundings[k]) == answer["grounding"]:
                return int(k)
        raise SessionError(f"answer {answer} does not match the pool")

    @staticmethod
    def _key(answers: list[dict]) -> tuple:
        return tuple((a["scene"], tuple(a["grounding"]), a["answer"]) for a in answers)

    @property
    def answered(self) -> list[dict]:
        """The answers that say yes or no (not the skipped questions)."""
        return [a for a in self.answers if a["answer"] is not None]

    def symbol(self, answers: list[dict] | None = None) -> GroundedSymbol:
        """The symbol fitted to ``answers`` (default: all of the session's yes and no)."""
        answers = self.answered if answers is None else answers
        key = self._key(answers)
        if key not in self._fits:
            symbol = GroundedSymbol.for_pool(self.symbol_name, self.samples.X, self.arity)
            if answers:
                idx = [self._index(a) for a in answers]
                symbol.fit(self.samples.X[idx], [int(a["answer"]) for a in answers])
            self._fits[key] = symbol
        return self._fits[key]

    def strategy(self, name: str) -> Strategy:
        """How questions are chosen: ``local`` (Eq. 5.5), ``global`` (Eq. 5.3-5.4, at
        ``REFERENCES`` samples of the pool drawn with the session's seed) or ``random``."""
        if name == "global":
            rng = np.random.default_rng(self.seed)
            X = self.samples.X
            return GlobalEntropy(X[rng.choice(len(X), min(REFERENCES, len(X)), replace=False)])
        return LocalEntropy() if name == "local" else Random()

    def next_question(self, strategy: Strategy) -> Question | None:
        """The question the strategy asks after the answers so far (``None`` when every
        grounding of the pool has been asked); the same for the same answers."""
        key = (id(strategy), self._key(self.answers))
        if key not in self._next:
            self._next[key] = self._choose(strategy)
        return self._next[key]

    def _choose(self, strategy: Strategy) -> Question | None:
        asked = {self._index(a) for a in self.answers}
        free = np.array([k for k in range(len(self.samples)) if k not in asked], dtype=int)
        if not len(free):
            return None
        rng = np.random.default_rng([self.seed, len(self.answers)])
        belief = SymbolBelief(self.symbol())
        pick = int(free[strategy.query(belief, self.samples.X[free], rng)])
        return Question(pick, int(self.samples.scene[pick]), tuple(self.samples.groundings[pick]))

    def labels(self) -> np.ndarray | None:
        """The oracle's labels of the pool's samples where it knows the symbol, else
        ``None``."""
        if self.symbol_name not in PREDICATES:
            return None
        if self._labels is None:
            self._labels = oracle_labels(self.scenes, self.samples, self.symbol_name)
        return self._labels

    def learning(self) -> list[dict]:
        """The learning picture after each yes or no: the symbol's mean predictive entropy
        over the pool's samples (bits per grounding; 1 is a coin toss) and, where the oracle
        knows the symbol, the share of the pool it classifies as the oracle does."""
        labels, answered = self.labels(), self.answered
        rows = []
        for k in range(len(answered) + 1):
            key = self._key(answered[:k])
            if key not in self._measured:
                p = self.symbol(answered[:k]).predict_proba(self.samples.X)
                self._measured[key] = {
                    "answers": k, "uncertainty": float(bernoulli_entropy(p).mean() / np.log(2)),
                    "rate": (None if labels is None
                             else float(np.mean((p > 0.5) == (labels == 1))))}
            rows.append(self._measured[key])
        return rows

    # ---- asking --------------------------------------------------------------------------

    def words(self, question: Question) -> str:
        return phrase(self.scenes[question.scene], self.symbol_name, question.grounding)

    def atom(self, question: Question) -> str:
        return atom_text(self.symbol_name, question.grounding)

    def picture_path(self, scene_index: int, grounding: Sequence[str]) -> Path:
        """Where the picture of the question about ``grounding`` in that scene is (or goes)."""
        scene = self.scenes[scene_index]
        idx = "_".join(str(scene.index(n)) for n in grounding)
        return self.directory / f"question_{scene_index:03d}_{idx}.png"

    def picture(self, question: Question, world: TabletopWorld | None = None) -> Path:
        """The question's picture in the session's folder (drawn once): the scene framed on
        the objects in question, each outlined and named."""
        scene = self.scenes[question.scene]
        path = self.picture_path(question.scene, question.grounding)
        if not path.exists():
            labels = {n: f"{n}: {color_name(scene.objects[scene.index(n)].color)} "
                         f"{scene.objects[scene.index(n)].kind}" for n in question.grounding}
            save_png(highlighted(scene, labels, world=world), path)
        return path


def taught_symbol(directory: Path, predicate: str) -> GroundedSymbol:
    """The symbol that the session in ``directory`` taught, fitted to its answers (to use it,
    e.g. in the cleanup); a folder that holds no session of ``predicate``, or none with an
    answer, is a :class:`SessionError`."""
    if not (directory / "session.json").is_file():
        raise SessionError(f"{directory} holds no teaching session (no session.json); teach "
                           f"one with: python -m symground teach --symbol {predicate} "
                           f"--session {directory}")
    taught = _read_json(directory / "session.json")["symbol"]
    if taught != predicate:
        raise SessionError(f"{directory} is a session teaching {taught!r}, not {predicate!r}")
    session = TeachingSession.open(directory, predicate, None, None, None, None)
    if not session.answered:
        raise SessionError(f"{directory}: the session has no answer yet; teach it with: "
                           f"python -m symground teach --symbol {predicate} --session "
                           f"{directory}")
    return session.symbol()
