"""Peers for the benchmarks: libPRADA 1.2 (shoefer/mbrrl2, C++) and ndr (tomsilver/ndr,
Python), built from their repositories into a folder outside the checkout and called as
separate processes, one per call, each with a timeout, so that a crash or a hang is a
recorded result and not the end of a benchmark.

The folder is ``$PEERS_DIR``, by default ``peers`` beside the checkout (for a checkout in
``~/src/toolkit``: ``~/src/peers``); the sources are cloned into its ``sources`` folder, or
given (:mod:`benchmarks.peers.build`); from the checkout::

    git clone https://github.com/shoefer/mbrrl2 "${PEERS_DIR:-../peers}/sources/mbrrl2"
    git clone https://github.com/tomsilver/ndr "${PEERS_DIR:-../peers}/sources/ndr"
    python -m benchmarks.peers build            # both; --only libprada|ndr, --help for sources
    python -m benchmarks.peers status           # what is built where, and the sources

A benchmark asks :func:`libprada_harness` and :func:`ndr_python` for the built peers; each
returns ``None`` when its peer is not built, and the benchmark prints :func:`not_built`'s line.
The harness prints one line per call (``@peer<TAB>kind<TAB>key=value...``, read by
:func:`parse_lines`); :func:`run` runs one call.
"""

from __future__ import annotations

import os
import signal
import subprocess
import time
from dataclasses import dataclass, field
from pathlib import Path

CHECKOUT = Path(__file__).resolve().parents[2]
BUILD_COMMAND = "python -m benchmarks.peers build"
PREFIX = "@peer"


def peers_dir() -> Path:
    """Where the peers are built: ``$PEERS_DIR``, else ``peers`` beside the checkout."""
    env = os.environ.get("PEERS_DIR")
    return Path(env).expanduser().resolve() if env else CHECKOUT.parent / "peers"


def libprada_harness() -> Path | None:
    """The built harness over libPRADA, or None."""
    path = peers_dir() / "bin" / "libprada_harness"
    return path if path.is_file() and os.access(path, os.X_OK) else None


def ndr_python() -> tuple[Path, Path] | None:
    """(the interpreter with pddlgym, the folder holding the ``ndr`` package), or None."""
    python = peers_dir() / "ndr-venv" / "bin" / "python"
    source = peers_dir() / "src" / "ndr"
    if python.is_file() and (source / "ndr" / "learn.py").is_file():
        return python, source
    return None


def not_built(peer: str) -> str:
    """The line a benchmark prints for a peer that is not built."""
    only = {"libPRADA": "libprada", "ndr": "ndr"}[peer]
    where = f"PEERS_DIR={peers_dir()}"
    return f"peer not built: {peer} ({where}); build it with `{BUILD_COMMAND} --only {only}`"


@dataclass
class Call:
    """One peer process: ``status`` is ``ok``, ``failed`` (a non-zero exit or a signal, with
    ``returncode``: negative for a signal) or ``timeout``; ``lines`` are its parsed result
    lines."""

    status: str
    seconds: float
    returncode: int | None
    lines: list[dict] = field(default_factory=list)
    stdout: str = ""
    stderr: str = ""

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    def reason(self) -> str:
        """Why the call did not succeed, in a few words."""
        if self.status == "timeout":
            return f"timeout after {self.seconds:.0f} s"
        if self.returncode is not None and self.returncode < 0:
            try:
                name = signal.Signals(-self.returncode).name
            except ValueError:
                name = f"signal {-self.returncode}"
            halts = [line for line in self.stderr.splitlines() if "HALT" in line]
            return f"crashed ({name})" + (f": {halts[-1].strip()[:160]}" if halts else "")
        tail = (self.stderr.strip().splitlines() or ["no message"])[-1][:160]
        return f"exit {self.returncode}: {tail}"

    def lines_of(self, kind: str) -> list[dict]:
        return [line for line in self.lines if line["kind"] == kind]


def run(command: list[str], timeout: float, cwd: Path | str | None = None,
        env: dict | None = None) -> Call:
    """Run one peer call in its own process group; on timeout the whole group is killed."""
    if timeout <= 0:
        raise ValueError(f"a peer call needs a positive timeout, got {timeout}")
    t0 = time.perf_counter()
    proc = subprocess.Popen(command, cwd=cwd, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, errors="replace",
                            start_new_session=True)
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, err = proc.communicate()
        return Call("timeout", time.perf_counter() - t0, None, [], out, err)
    seconds = time.perf_counter() - t0
    status = "ok" if proc.returncode == 0 else "failed"
    try:
        lines = parse_lines(out)
    except ValueError as e:
        return Call("failed", seconds, proc.returncode, [], out, f"{err}\n{e}")
    return Call(status, seconds, proc.returncode, lines, out, err)


def parse_line(line: str) -> dict:
    """One result line, ``@peer<TAB>kind<TAB>key=value<TAB>...``, as a dict with ``kind``;
    numbers become floats (``nan`` too), other values stay text."""
    fields = line.rstrip("\n").split("\t")
    if fields[0] != PREFIX or len(fields) < 2 or not fields[1]:
        raise ValueError(f"not a peer result line: {line!r}")
    out: dict = {"kind": fields[1]}
    for f in fields[2:]:
        key, sep, value = f.partition("=")
        if not sep or not key:
            raise ValueError(f"field {f!r} of a peer result line is not key=value: {line!r}")
        if key in out:
            raise ValueError(f"field {key!r} given twice in a peer result line: {line!r}")
        out[key] = _value(value)
    return out


def _value(text: str):
    try:
        return float(text)
    except ValueError:
        return text


def parse_lines(output: str) -> list[dict]:
    """The result lines in a peer's output (anything else it prints is skipped)."""
    return [parse_line(line) for line in output.splitlines() if line.startswith(PREFIX)]
