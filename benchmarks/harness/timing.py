"""Timing with ``time.perf_counter``: a stopwatch for a stretch of code, one callable timed
over repeats (minimum, median, mean), and calls per second over a list of items."""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

Clock = Callable[[], float]


class Stopwatch:
    """Seconds since :meth:`start` (or entering ``with``), frozen at :meth:`stop` (or
    leaving it); read while running, it gives the seconds so far (for a time budget)."""

    def __init__(self, clock: Clock = time.perf_counter) -> None:
        self.clock = clock
        self._start: float | None = None
        self._stop: float | None = None

    def start(self) -> Stopwatch:
        self._start, self._stop = self.clock(), None
        return self

    def stop(self) -> float:
        self._stop = self.clock()
        return self.seconds

    @property
    def seconds(self) -> float:
        if self._start is None:
            raise RuntimeError("the stopwatch was never started")
        end = self.clock() if self._stop is None else self._stop
        return end - self._start

    def __enter__(self) -> Stopwatch:
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()


@dataclass(frozen=True)
class Timing:
    """The seconds of each timed call of one callable."""

    seconds: tuple[float, ...]

    @property
    def min(self) -> float:
        return min(self.seconds)

    @property
    def median(self) -> float:
        return statistics.median(self.seconds)

    @property
    def mean(self) -> float:
        return statistics.fmean(self.seconds)

    def to_dict(self) -> dict:
        return {"repeats": len(self.seconds), "min": self.min, "median": self.median,
                "mean": self.mean}


def time_calls(fn: Callable[[], object], repeats: int, warmup: int = 0,
               clock: Clock = time.perf_counter) -> Timing:
    """Call ``fn`` ``warmup`` times untimed (caches filled, code loaded), then ``repeats``
    times, each call timed on its own."""
    if repeats < 1:
        raise ValueError(f"time_calls needs at least one repeat, got {repeats}")
    for _ in range(warmup):
        fn()
    seconds = []
    for _ in range(repeats):
        with Stopwatch(clock) as watch:
            fn()
        seconds.append(watch.seconds)
    return Timing(tuple(seconds))


def calls_per_second(fn: Callable[[object], object], items: Sequence, min_seconds: float = 0.5,
                     clock: Clock = time.perf_counter) -> float:
    """Calls per second of ``fn`` over ``items``, passing over all of them again until
    ``min_seconds`` have passed (calls too short to time one by one)."""
    if not items:
        raise ValueError("calls_per_second needs at least one item")
    calls, watch = 0, Stopwatch(clock).start()
    while True:
        for item in items:
            fn(item)
        calls += len(items)
        elapsed = watch.seconds
        if elapsed >= min_seconds:
            return calls / elapsed
