"""The JSON record of one benchmark run: its name, arguments and measured figures, the
machine, the commit of the checkout its code came from, when it ran and how long it took;
and JSON lines, for a benchmark that keeps every call as it ends."""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import subprocess
from dataclasses import dataclass, field
from datetime import UTC, datetime
from importlib import metadata
from pathlib import Path

import numpy as np

from cliargs import available_cores, write_atomic

from .timing import Stopwatch

CHECKOUT = Path(__file__).resolve().parents[2]  # the checkout holding benchmarks/
THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


def checkout_state(folder: Path = CHECKOUT) -> dict | None:
    """``{"hash": HEAD, "dirty": whether a tracked file differs from it}`` of the git
    checkout holding ``folder`` (files git does not track do not count); ``None`` outside a
    git checkout or without git."""
    def git(*args: str) -> str | None:
        try:
            done = subprocess.run(["git", "-C", str(folder), *args], capture_output=True,
                                  text=True, timeout=60)
        except (OSError, subprocess.TimeoutExpired):
            return None
        return done.stdout if done.returncode == 0 else None

    head = git("rev-parse", "HEAD")
    if head is None:
        return None
    status = git("status", "--porcelain", "--untracked-files=no")
    return {"hash": head.strip(), "dirty": None if status is None else bool(status.strip())}


def _processor() -> str:
    """The CPU's model name (Linux's /proc/cpuinfo), else what ``platform`` knows."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def _memory_bytes() -> int | None:
    try:
        return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    except (AttributeError, ValueError, OSError):
        return None


def _version(package: str) -> str | None:
    try:
        return metadata.version(package)
    except metadata.PackageNotFoundError:
        return None


def machine() -> dict:
    """What the figures depend on besides the code: the platform, the processor, the cores
    this process may use, the versions of Python, numpy and scipy, the memory, the load and
    the BLAS threads asked for."""
    return {"platform": platform.platform(), "processor": _processor(),
            "architecture": platform.machine(), "cores": available_cores(),
            "python": platform.python_version(), "numpy": np.__version__,
            "scipy": _version("scipy"), "memory_bytes": _memory_bytes(),
            "load_average": list(os.getloadavg()) if hasattr(os, "getloadavg") else None,
            "threads": {k: os.environ[k] for k in THREAD_VARIABLES if k in os.environ}}


def plain(value):
    """``value`` as JSON can hold it: numpy numbers and arrays as Python's, paths as text,
    tuples and sets as lists, keys as text, and a number that is not finite as ``None``."""
    if isinstance(value, dict):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple | set | frozenset | np.ndarray):
        items = sorted(value) if isinstance(value, set | frozenset) else value
        return [plain(v) for v in items]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, Path):
        return str(value)
    return value


HANDLER_KEYS = ("run", "started")  # what cliargs.run_command adds: how it ran, not what


def arguments(args: argparse.Namespace) -> dict:
    """The parsed arguments as JSON, without the handler's keys."""
    return plain({k: v for k, v in vars(args).items() if k not in HANDLER_KEYS})


@dataclass
class BenchmarkRun:
    """One run of a benchmark from its parsed arguments on; :meth:`finish` makes its record
    and writes it to ``--out``."""

    name: str
    args: argparse.Namespace
    timestamp: str = field(
        default_factory=lambda: datetime.now(UTC).isoformat(timespec="seconds"))
    watch: Stopwatch = field(default_factory=lambda: Stopwatch().start())

    def record(self, figures: dict) -> dict:
        return {"benchmark": self.name, "arguments": arguments(self.args),
                "figures": plain(figures), "seconds": self.watch.seconds,
                "machine": machine(), "commit": checkout_state(CHECKOUT),
                "timestamp": self.timestamp}

    def finish(self, figures: dict) -> Path | None:
        """Write the record to ``--out``/NAME.json when ``--out`` was given (saying where);
        returns its path."""
        out = getattr(self.args, "out", None)
        if out is None:
            return None
        path = Path(out) / f"{self.name}.json"
        path.parent.mkdir(parents=True, exist_ok=True)
        write_atomic(path, json.dumps(self.record(figures), indent=1, allow_nan=False) + "\n")
        print(f"record: {path}")
        return path


def append_json_line(path: Path, row: dict) -> None:
    """Append ``row`` to ``path`` as one line of JSON (what ends is kept at once)."""
    with Path(path).open("a") as f:
        f.write(json.dumps(plain(row), allow_nan=False) + "\n")
