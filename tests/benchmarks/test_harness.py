"""The benchmarks' harness (benchmarks/harness): the commit and dirty flag of a checkout, the
timing helpers on a fake clock, ``--quick`` and the shared options, and a quick benchmark run
end to end that writes its record where its command line says."""

import json
import os
import subprocess
import sys
from datetime import datetime
from pathlib import Path

import pytest

from benchmarks.harness import (
    BenchmarkParser,
    Stopwatch,
    calls_per_second,
    checkout_state,
    plain,
    time_calls,
)
from cliargs import name_list

CHECKOUT = Path(__file__).resolve().parents[2]
RECORD_KEYS = {"benchmark", "arguments", "figures", "seconds", "machine", "commit", "timestamp"}
MACHINE_KEYS = {"platform", "processor", "architecture", "cores", "python", "numpy", "scipy",
                "memory_bytes", "load_average", "threads"}


def _git(folder: Path, *args: str) -> str:
    return subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@example.org",
                           "-C", str(folder), *args], check=True, capture_output=True,
                          text=True).stdout.strip()


@pytest.fixture
def repository(tmp_path, monkeypatch):
    """A git checkout with one committed file; the working directory is elsewhere."""
    repo = tmp_path / "repo"
    (repo / "sub").mkdir(parents=True)
    (repo / "tracked.txt").write_text("one\n")
    _git(repo, "init", "-q")
    _git(repo, "add", "tracked.txt")
    _git(repo, "commit", "-q", "-m", "first")
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    return repo


def test_the_commit_is_the_checkouts_and_dirty_means_a_changed_tracked_file(repository):
    """HEAD of the checkout that holds the folder (not of the working directory), clean with
    an untracked file beside it, dirty once a tracked file changes. Catches a lookup in the
    working directory, a dirty flag that counts untracked files (results written into the
    checkout) or that never looks at the files."""
    head = _git(repository, "rev-parse", "HEAD")
    assert checkout_state(repository) == {"hash": head, "dirty": False}
    assert checkout_state(repository / "sub") == {"hash": head, "dirty": False}
    (repository / "results.json").write_text("{}")
    assert checkout_state(repository)["dirty"] is False
    (repository / "tracked.txt").write_text("two\n")
    assert checkout_state(repository) == {"hash": head, "dirty": True}


def test_outside_a_git_checkout_there_is_no_commit(tmp_path):
    """Catches a record that fails, or invents a commit, where git has none to give."""
    assert checkout_state(tmp_path) is None


class FakeClock:
    """A clock that only moves when a timed call says how long it took."""

    def __init__(self) -> None:
        self.now = 0.0
        self.reads = 0

    def __call__(self) -> float:
        self.reads += 1
        return self.now


def test_time_calls_times_each_repeat_alone_after_the_untimed_warmup():
    """Repeats of 3, 1 and 2 s after two warm-up calls of 100 s: minimum 1, median 2. Catches
    a helper that times the warm-up, reports the whole loop over the repeats (its mean) as
    each one, or counts the time between calls."""
    clock = FakeClock()
    durations = iter([100.0, 100.0, 3.0, 1.0, 2.0])

    def call():
        clock.now += next(durations)

    timing = time_calls(call, repeats=3, warmup=2, clock=clock)
    assert timing.seconds == (3.0, 1.0, 2.0)
    assert (timing.min, timing.median, timing.mean) == (1.0, 2.0, 2.0)
    assert timing.to_dict() == {"repeats": 3, "min": 1.0, "median": 2.0, "mean": 2.0}
    with pytest.raises(ValueError, match="at least one repeat"):
        time_calls(call, repeats=0)


def test_a_stopwatch_runs_until_it_stops():
    """Catches a stopwatch that freezes at its first reading (a time budget would never end)
    or keeps running after the block it timed."""
    clock = FakeClock()
    with Stopwatch(clock) as watch:
        clock.now = 2.0
        assert watch.seconds == 2.0
        clock.now = 5.0
    clock.now = 9.0
    assert watch.seconds == 5.0


def test_calls_per_second_passes_over_every_item_until_the_time_is_up():
    """Two items of 0.1 s each and 0.5 s asked for: three whole passes, 6 calls in 0.6 s.
    Catches a rate that stops in the middle of a pass or counts passes as calls."""
    clock = FakeClock()
    seen = []

    def call(item):
        seen.append(item)
        clock.now += 0.1

    rate = calls_per_second(call, ["a", "b"], min_seconds=0.5, clock=clock)
    assert seen == ["a", "b"] * 3
    assert rate == pytest.approx(6 / 0.6)


def _parser() -> BenchmarkParser:
    parser = BenchmarkParser("bench_example", "An example benchmark.\n\nMore text.", seed=True)
    parser.add_argument("--size", type=int, default=100)
    parser.add_argument("--names", type=name_list(("a", "b"), "names"), default="a,b")
    parser.quick(size="3", names="a")
    return parser


def test_quick_sets_its_values_and_a_flag_given_with_it_wins():
    """Catches --quick that overrides a flag the user gave (before or after it), leaves its
    values as text, or changes a run without --quick."""
    parse = _parser().parse_args
    assert (parse([]).size, parse([]).names, parse([]).quick) == (100, ["a", "b"], False)
    assert (parse(["--quick"]).size, parse(["--quick"]).names) == (3, ["a"])
    assert parse(["--quick", "--size", "7"]).size == 7
    assert parse(["--size", "7", "--quick"]).size == 7
    assert parse([]).seed == 0 and parse([]).out is None
    with pytest.raises(ValueError, match="does not have"):
        _parser().quick(sizes="3")


def test_shared_options_refuse_bad_values_with_the_flag_named(capsys):
    """Catches a seed that takes what numpy cannot use, an ``--out`` that is a file, and
    abbreviated flags (a parser that is not ``cliargs.Parser``)."""
    for argv, flag in [(["--seed", "-1"], "--seed"), (["--out", __file__], "--out"),
                       (["--siz", "3"], "--siz")]:
        with pytest.raises(SystemExit) as stopped:
            _parser().parse_args(argv)
        assert stopped.value.code == 2 and flag in capsys.readouterr().err


def test_figures_become_plain_json():
    """Catches a record that fails on numpy numbers, paths or tuples, or writes NaN (no JSON)."""
    import numpy as np

    figures = {"rate": np.float64(2.5), "n": np.int64(3), "path": Path("a/b"),
               "pair": (1, float("nan")), 3: [np.array([1.0, np.inf])]}
    assert plain(figures) == {"rate": 2.5, "n": 3, "path": "a/b", "pair": [1, None],
                              "3": [[1.0, None]]}
    json.dumps(plain(figures), allow_nan=False)


def test_a_quick_benchmark_writes_its_record_where_its_command_says(tmp_path):
    """``python -m benchmarks.bench_joints --quick --out records`` from another folder: the
    figures printed, the record in that folder's ``records/`` with every key, the quick
    arguments, the machine, and the commit of the checkout the code came from. Catches
    ``--out`` taken from the checkout instead of the working directory, a commit looked up
    in the working directory (no checkout there), ``--quick`` ignored, a key left out."""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [str(CHECKOUT), *filter(None, [os.environ.get("PYTHONPATH")])]),
        OPENBLAS_NUM_THREADS="1")
    for other in ("OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        env.pop(other, None)
    done = subprocess.run([sys.executable, "-m", "benchmarks.bench_joints", "--quick",
                           "--out", "records"], cwd=tmp_path, env=env, capture_output=True,
                          text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    assert "change points on 200 points" in done.stdout
    record = json.loads((tmp_path / "records" / "bench_joints.json").read_text())
    assert set(record) == RECORD_KEYS and record["benchmark"] == "bench_joints"
    assert record["arguments"] == {"out": "records", "quick": True, "seed": 0, "points": 200}
    assert record["figures"]["changepoints"]["points"] == 200
    assert record["figures"]["maxce_action"]["median"] > 0
    assert set(record["machine"]) == MACHINE_KEYS and record["machine"]["cores"] >= 1
    assert record["machine"]["threads"] == {"OPENBLAS_NUM_THREADS": "1"}
    head = subprocess.run(["git", "-C", str(CHECKOUT), "rev-parse", "HEAD"],
                          capture_output=True, text=True)
    if head.returncode == 0:
        assert record["commit"]["hash"] == head.stdout.strip()
        assert isinstance(record["commit"]["dirty"], bool)
    else:
        assert record["commit"] is None
    assert datetime.fromisoformat(record["timestamp"]).tzinfo is not None
    assert record["seconds"] > 0
