"""Asking a teacher: the geometric oracle labels samples of scenes, and
:func:`ask_questions` asks a teacher the questions a strategy chooses."""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from worlds import Scene, TabletopWorld, label

from .features import Samples


def oracle_labels(scenes: Sequence[Scene], samples: Samples, predicate: str,
                  world: TabletopWorld | None = None) -> np.ndarray:
    """0/1 labels of ``samples`` (groundings of ``scenes``) by the oracle's ``predicate``
    (only ``close`` needs a physics world: pybullet's distance query)."""
    if world is None and predicate == "close":
        with TabletopWorld() as own:
            return oracle_labels(scenes, samples, predicate, own)
    truth = [label(world, s, predicate) for s in scenes]
    return np.array([int(truth[k][g]) for k, g in zip(samples.scene, samples.groundings,
                                                       strict=True)], dtype=int)


def ask_questions(belief, strategy, candidates: np.ndarray,
                  ask: Callable[[int], tuple[np.ndarray, int]], questions: int,
                  rng: np.random.Generator, asked: np.ndarray | None = None,
                  measure: Callable[[int], dict] | None = None) -> list[dict]:
    """The active learning loop of Sec. 5.5: ``questions`` times, the strategy picks a
    candidate not asked before, ``ask(index)`` answers with the features that were actually
    labelled and the label, and the belief is updated. ``measure(q)`` rows are taken before
    the first question and after each."""
    asked = np.zeros(len(candidates), dtype=bool) if asked is None else asked.copy()
    rows = [measure(0)] if measure else []
    for q in range(1, questions + 1):
        free = np.flatnonzero(~asked)
        if not len(free):
            break
        pick = int(free[strategy.query(belief, candidates[free], rng)])
        asked[pick] = True
        belief.update(*ask(pick))
        if measure:
            rows.append(measure(q))
    return rows
