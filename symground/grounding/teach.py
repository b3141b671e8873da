"""Teaching a symbol by answering yes or no about scenes the robot picks (thesis Sec. 5.5).

A session lives in a directory: ``session.json`` (the symbol and the pool), ``pool.jsonl``
(feasible scenes, sampled once unless a pool is given), ``answers.jsonl`` (one line per answer,
written as it comes) and ``symbol.json`` (the learned symbol, saved after every answer). Running
the command again resumes the session.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TextIO

import numpy as np

from cliargs import FileError, read_text
from worlds import (
    ObjectParams,
    PoolRequest,
    Scene,
    read_pool,
    render,
    sample_pool,
    save_png,
    write_pool,
)
from worlds.sampler import color_name

from ..strategies import GlobalEntropy, LocalEntropy, Random
from .features import Samples, pool_samples
from .symbols import DEFAULT_ARITY, SECOND_KIND, GroundedSymbol, SymbolBelief

POOL_SCENES = 200
MAX_INVALID_ANSWERS = 5


class SessionError(Exception):
    """A session directory that does not fit the request."""


def describe(scene: Scene, name: str) -> str:
    o = scene.objects[scene.index(name)]
    return f"{name}: {color_name(o.color)} {o.kind}, {max(o.size) * 100:.0f} cm"


def _read_json(path: Path) -> dict:
    """A session's record; one that is no JSON object is a file error at its place."""
    try:
        value = json.loads(read_text(path))
    except json.JSONDecodeError as e:
        raise FileError(path, e.lineno, e.colno, f"not JSON: {e.msg}") from None
    if not isinstance(value, dict) or "symbol" not in value:
        raise FileError(path, 0, 0, "not a teaching session's record")
    return value


def _samples(scenes: list[Scene], arity: int, symbol: str, where: str) -> Samples:
    samples = pool_samples(scenes, arity, SECOND_KIND.get(symbol))
    if not len(samples):
        raise SessionError(f"{where} has no groundings of a "
                           f"{'unary' if arity == 1 else 'binary'} symbol")
    return samples


@dataclass
class TeachingSession:
    directory: Path
    symbol_name: str
    arity: int
    scenes: list[Scene]
    samples: Samples
    answers: list[dict]
    seed: int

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
            objects = 2 if objects is None else objects
            if pool is None:
                request = PoolRequest(count=POOL_SCENES, n_objects=objects, seed=seed,
                                      objects=ObjectParams(trays=1 if symbol in SECOND_KIND
                                                           else 0))
                scenes = sample_pool(request).scenes
            else:
                scenes = read_pool(pool)
            samples = _samples(scenes, arity, symbol, pool or "the sampled pool")
            directory.mkdir(parents=True, exist_ok=True)
            if pool is None:
                pool = str(directory / "pool.jsonl")
                write_pool(scenes, pool)
            meta = {"symbol": symbol, "arity": arity, "pool": str(Path(pool).resolve()),
                    "seed": seed, "objects": objects}
            meta_path.write_text(json.dumps(meta, indent=2))
        answers_path = directory / "answers.jsonl"
        answers = ([json.loads(line) for line in answers_path.read_text().splitlines()
                    if line.strip()] if answers_path.exists() else [])
        return cls(directory, symbol, meta["arity"], scenes, samples, answers, meta["seed"])

    def _index(self, answer: dict) -> int:
        for k in np.flatnonzero(self.samples.scene == answer["scene"]):
            if list(self.samples.groundings[k]) == answer["grounding"]:
                return int(k)
        raise SessionError(f"answer {answer} does not match the pool")

    def symbol(self) -> GroundedSymbol:
        symbol = GroundedSymbol.for_pool(self.symbol_name, self.samples.X, self.arity)
        if self.answers:
            idx = [self._index(a) for a in self.answers]
            symbol.fit(self.samples.X[idx], [int(a["answer"]) for a in self.answers])
        return symbol

    def run(self, strategy_name: str, queries: int, input_fn: Callable[[str], str],
            output: TextIO) -> int:
        symbol = self.symbol()
        belief = SymbolBelief(symbol)
        rng = np.random.default_rng([self.seed, len(self.answers)])
        asked = {self._index(a) for a in self.answers}
        X = self.samples.X
        if strategy_name == "global":
            reference = X[rng.choice(len(X), min(100, len(X)), replace=False)]
            strategy = GlobalEntropy(reference)
        else:
            strategy = LocalEntropy() if strategy_name == "local" else Random()
        print(f"Teaching {self.symbol_name} ({len(self.answers)} answers so far). "
              "Answer y(es), n(o) or q(uit).", file=output)
        for _ in range(queries):
            free = np.array([k for k in range(len(X)) if k not in asked])
            if not len(free):
                print("Every grounding of the pool has been asked.", file=output)
                break
            pick = int(free[strategy.query(belief, X[free], rng)])
            scene_index = int(self.samples.scene[pick])
            grounding = self.samples.groundings[pick]
            scene = self.scenes[scene_index]
            n = len(self.answers) + 1
            png = save_png(render(scene), self.directory / f"query_{n:03d}.png")
            atom = f"{self.symbol_name}({', '.join(grounding)})"
            print(f"\nQuestion {n}: the scene is drawn in {png}", file=output)
            for name in grounding:
                print(f"  {describe(scene, name)}", file=output)
            reply = self._ask(f"Is {atom} true? [y/n/q] ", input_fn, output)
            if reply is None:
                break
            answer = {"scene": scene_index, "grounding": list(grounding), "answer": reply}
            with open(self.directory / "answers.jsonl", "a") as fh:
                fh.write(json.dumps(answer) + "\n")
            self.answers.append(answer)
            asked.add(pick)
            belief.update(X[pick], reply)
            symbol.save(self.directory / "symbol.json")
        positives = sum(a["answer"] for a in self.answers)
        print(f"\n{len(self.answers)} answers ({positives} yes); the symbol is saved in "
              f"{self.directory / 'symbol.json'}", file=output)
        return 0

    @staticmethod
    def _ask(prompt: str, input_fn, output) -> bool | None:
        for _ in range(MAX_INVALID_ANSWERS):
            try:
                text = input_fn(prompt).strip().lower()
            except EOFError:
                return None
            if text in ("y", "yes"):
                return True
            if text in ("n", "no"):
                return False
            if text in ("q", "quit"):
                return None
            print("Please answer y, n or q.", file=output)
        return None
