"""Argument types for argparse: each refuses a bad value with what was expected (argparse
prefixes the flag's name, ``argument --flag:``)."""

from __future__ import annotations

import argparse
import math
import os
import re
import sys
from collections.abc import Callable, Sequence


def number(kind: type = int, low: float | None = None, high: float | None = None,
           low_open: bool = False, high_open: bool = False) -> Callable[[str], float]:
    """An argparse type for a finite number of ``kind`` in a range (open or closed ends)."""
    lo = "" if low is None else ("(" if low_open else "[") + f"{low:g}"
    hi = "" if high is None else f"{high:g}" + (")" if high_open else "]")
    what = "a whole number" if kind is int else "a number"
    if low is not None and high is not None:
        expected = f"{what} in {lo}, {hi}"
    elif low is not None:
        expected = f"{what} {'above' if low_open else 'of at least'} {low:g}"
    elif high is not None:
        expected = f"{what} {'below' if high_open else 'of at most'} {high:g}"
    else:
        expected = what

    def parse(text: str):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {expected}, got {text!r}") from None
        if isinstance(value, float) and not math.isfinite(value):
            raise argparse.ArgumentTypeError(f"expected {expected}, got {text!r}")
        too_low = low is not None and (value <= low if low_open else value < low)
        too_high = high is not None and (value >= high if high_open else value > high)
        if too_low or too_high:
            raise argparse.ArgumentTypeError(f"expected {expected}, got {text!r}")
        return value

    parse.__name__ = expected  # argparse names the type in some messages
    return parse


positive_int = number(int, 1)
non_negative_int = number(int, 0)
random_seed = number(int, 0)  # numpy's seeds are non-negative
probability = number(float, 0.0, 1.0)
positive_float = number(float, 0.0, low_open=True)
non_negative_float = number(float, 0.0)
discount = number(float, 0.0, 1.0, low_open=True)
MAX_HORIZON = 50  # a planning horizon beyond it is no plan anyone waits for
horizon = number(int, 1, MAX_HORIZON)
MAX_SAMPLES = 100_000  # PRADA's samples per call: beyond it a call takes minutes per object
planner_samples = number(int, 1, MAX_SAMPLES)


def available_cores() -> int:
    """The cores this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def jobs(text: str) -> int:
    """``--jobs``: worker processes, at least 1 and capped at this machine's cores (saying
    so), so that a typo cannot start thousands of processes."""
    value = positive_int(text)
    cores = available_cores()
    if value > cores:
        print(f"note: --jobs {value} is more than the {cores} cores of this machine; using "
              f"{cores}", file=sys.stderr)
        return cores
    return value


jobs.__name__ = "a whole number of at least 1"


def int_list(text: str) -> list[int]:
    """Comma-separated whole numbers of at least 1 (sorted, each once)."""
    parts = [p.strip() for p in text.split(",") if p.strip()]
    try:
        values = [int(p) for p in parts]
    except ValueError:
        values = []
    if not values or min(values) < 1:
        raise argparse.ArgumentTypeError(f"expected comma-separated whole numbers of at least "
                                         f"1, got {text!r}")
    return sorted(set(values))


NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


def symbol_name(text: str) -> str:
    """A name as the rule language writes predicates: a letter or '_', then letters, digits
    or '_' (it also names folders and files)."""
    if not NAME.match(text):
        raise argparse.ArgumentTypeError(
            f"expected a name of letters, digits and '_' that starts with a letter, got "
            f"{text!r}")
    return text


def name_list(allowed: Sequence[str], what: str) -> Callable[[str], list[str]]:
    """An argparse type: a comma-separated list of names from ``allowed``, each once (in the
    order given)."""
    def parse(text: str) -> list[str]:
        names = [s.strip() for s in text.split(",") if s.strip()]
        unknown = [s for s in names if s not in allowed]
        if unknown or not names:
            raise argparse.ArgumentTypeError(
                f"unknown {what} {', '.join(unknown) or '(none given)'}; expected a "
                f"comma-separated list of {', '.join(allowed)}")
        twice = sorted({s for s in names if names.count(s) > 1})
        if twice:  # each would be run, and counted, twice
            raise argparse.ArgumentTypeError(f"{', '.join(twice)} given twice in {text!r}")
        return names

    parse.__name__ = f"a list of {what}"
    return parse
