"""The experiment runner: seeding, resuming, refusing foreign directories, dask."""

import json
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pytest

from runner import ExperimentError, RunOutput, RunSettings, run_experiment, run_path
from tests.processes import as_from_a_terminal


@dataclass(frozen=True)
class Job:
    """An experiment made of a module-level function and a JSON configuration."""

    name: str
    function: Callable
    config: dict
    runs: int
    seed: int = 0

    def identity(self) -> dict:
        return self.config

    def run(self, index, seed):
        return self.function(self.config, index, seed)


def run(job: Job, out, **settings):
    return run_experiment(job, out, RunSettings(job.runs, job.seed, **settings))


def draw(config, index, seed):
    rng = np.random.default_rng(seed)
    return [{"strategy": "s", "query": q, "value": float(rng.random()) * config["scale"]}
            for q in range(3)]


def boom(config, index, seed):
    if index == config["fail_at"]:
        raise RuntimeError("interrupted")
    return draw(config, index, seed)


def with_files(config, index, seed):
    return RunOutput(draw(config, index, seed), {"model.txt": f"run {index}",
                                                 "pictures/frame.png": bytes([index, 255])})


def test_files_of_a_run_are_kept_beside_its_rows_and_survive_a_resume(tmp_path):
    experiment = Job("f", with_files, {"scale": 1.0}, runs=3)
    rows = run(experiment, tmp_path, jobs=1).rows
    assert len(rows) == 9
    for i in range(3):
        folder = run_path(tmp_path, i).with_suffix("")
        assert (folder / "model.txt").read_text() == f"run {i}"
        assert (folder / "pictures" / "frame.png").read_bytes() == bytes([i, 255])
    (folder / "model.txt").write_text("kept")  # a resumed experiment recomputes nothing
    again = run(experiment, tmp_path, jobs=1)
    assert again.rows == rows and (folder / "model.txt").read_text() == "kept"


def test_results_do_not_depend_on_the_number_of_workers(tmp_path):
    a = run(Job("e", draw, {"scale": 2.0}, runs=6, seed=3), tmp_path / "a",
                       jobs=1).rows
    b = run(Job("e", draw, {"scale": 2.0}, runs=6, seed=3), tmp_path / "b",
                       jobs=2).rows
    assert a == b
    assert {r["run"] for r in a} == set(range(6))
    c = run(Job("e", draw, {"scale": 2.0}, runs=6, seed=4), tmp_path / "c",
                       jobs=1).rows
    assert a != c


def test_interrupted_experiment_resumes_without_recomputing(tmp_path):
    out = tmp_path / "out"
    config = {"scale": 1.0, "fail_at": 3}
    with pytest.raises(RuntimeError):
        run(Job("e", boom, config, runs=5), out, jobs=1)
    marked = json.loads(run_path(out, 0).read_text())
    marked[0]["value"] = -1.0
    run_path(out, 0).write_text(json.dumps(marked))
    config_ok = dict(config, fail_at=-1)
    with pytest.raises(ExperimentError, match="different experiment"):
        run(Job("e", boom, config_ok, runs=5), out, jobs=1)
    # the same experiment, now without the failure: resumes runs 3 and 4 only
    import runner as runner_module

    calls = []

    def counting(config, index, seed):
        calls.append(index)
        return draw(config, index, seed)

    original = runner_module._run_one
    try:
        runner_module._run_one = lambda e, i, s: original(
            Job(e.name, counting, e.config, e.runs), i, s)
        resumed = run(Job("e", boom, config, runs=5), out, jobs=1,
                                 backend="sequential")
    finally:
        runner_module._run_one = original
    assert sorted(calls) == [3, 4] and resumed.reused == 3
    rows = resumed.rows
    assert rows[0]["value"] == -1.0
    fresh = run(Job("e", draw, config, runs=5), tmp_path / "fresh", jobs=1).rows
    assert [r["value"] for r in rows[3:]] == [r["value"] for r in fresh[3:]]


def slow(config, index, seed):
    import time

    time.sleep(0.05)
    return draw(config, index, seed)


def test_a_rerun_says_it_reused_the_runs_and_keeps_the_first_invocations_cost(tmp_path):
    """Catches a rerun that reports its own second as what the runs cost, or that does not
    say it computed nothing."""
    experiment = Job("e", slow, {"scale": 1.0}, runs=4)
    first = run(experiment, tmp_path, jobs=1, backend="sequential")
    assert first.reused == 0 and first.seconds >= 0.2
    assert first.describe() == f"4 runs in {first.seconds:.1f} s"
    again = run(experiment, tmp_path, jobs=1)
    assert again.reused == 4 and again.rows == first.rows
    assert again.seconds == pytest.approx(first.seconds, abs=1e-3)
    assert again.describe() == (f"4 runs (all 4 reused from an earlier invocation; computing "
                                f"them took {first.seconds:.1f} s)")
    # runs of an invocation that did not record their cost are not said to have cost 0 s
    manifest = json.loads((tmp_path / "experiment.json").read_text())
    del manifest["compute_seconds"]
    (tmp_path / "experiment.json").write_text(json.dumps(manifest))
    unknown = run(experiment, tmp_path, jobs=1)
    assert unknown.seconds is None and "took an unrecorded time" in unknown.describe()


def test_dask_local_cluster_gives_the_same_results(tmp_path):
    pytest.importorskip("dask.distributed")
    exp = Job("e", draw, {"scale": 1.5}, runs=4, seed=9)
    local = run(exp, tmp_path / "local", jobs=1)
    dask = run(exp, tmp_path / "dask", jobs=2, backend="dask", scheduler="local")
    assert dask.rows == local.rows


def test_unknown_backend(tmp_path):
    with pytest.raises(ExperimentError, match="unknown backend"):
        run(Job("e", draw, {"scale": 1.0}, runs=1), tmp_path, backend="mpi")


def test_a_failed_experiment_that_finished_nothing_leaves_nothing_behind(tmp_path):
    """Catches a refused or crashed first run that leaves a folder whose experiment.json
    then blocks the corrected command ("holds results of a different experiment")."""
    out = tmp_path / "new" / "out"
    with pytest.raises(RuntimeError):
        run(Job("e", boom, {"scale": 1.0, "fail_at": 0}, runs=1), out,
                       jobs=1)
    assert not out.exists()
    # a folder the user made, holding a record of an experiment that finished no run
    out.mkdir(parents=True)
    with pytest.raises(RuntimeError):
        run(Job("e", boom, {"scale": 1.0, "fail_at": 0}, runs=1), out,
                       jobs=1)
    assert out.is_dir()  # not removed: it existed before
    done = run(Job("e", draw, {"scale": 2.0}, runs=2), out, jobs=1)
    assert done.reused == 0 and len(done.rows) == 6


def test_a_scheduler_is_only_for_dask(tmp_path):
    with pytest.raises(ExperimentError, match="for the dask backend, not loky"):
        run(Job("e", draw, {"scale": 1.0}, runs=1), tmp_path / "o",
                       scheduler="tcp://127.0.0.1:1")
    assert not (tmp_path / "o").exists()


# A command line whose runs sleep (or fail), for counting the processes it leaves behind:
# every process it starts inherits the marker in its environment.
SCRIPT = """
import sys, time
from cliargs import Parser, run_command
from runner import RunSettings, run_experiment

class Work:
    name = "e"

    def __init__(self, mode):
        self.config = {"fail": mode == "error", "sleep": 0.1 if mode == "done" else 60}

    def identity(self):
        return self.config

    def run(self, index, seed):
        if self.config["fail"] and index == 1:
            time.sleep(0.3)
            raise RuntimeError("run 1 failed")
        time.sleep(self.config["sleep"])
        return [{"strategy": "s", "query": 0, "value": index}]

def command(args):
    run_experiment(Work(args.mode), args.out, RunSettings(4, jobs=2))
    return 0

parser = Parser()
parser.add_argument("mode")
parser.add_argument("out")
parser.set_defaults(run=command, resumable=True)
sys.exit(run_command(parser, sys.argv[1:]))
"""


def _marked(marker: str) -> list[int]:
    """The processes whose environment holds the marker."""
    import os

    found = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/environ", "rb") as fh:
                if marker.encode() in fh.read():
                    found.append(int(pid))
        except OSError:  # gone, or not ours to read
            continue
    return found


def _wait(condition, seconds: float) -> bool:
    import time

    end = time.monotonic() + seconds
    while time.monotonic() < end:
        if condition():
            return True
        time.sleep(0.1)
    return condition()


@pytest.mark.skipif(not __import__("os").path.exists("/proc/self/environ"),
                    reason="counts processes through /proc")
@pytest.mark.parametrize("mode, signal_name, status", [
    ("done", None, 0), ("error", None, 70), ("sleep", "SIGINT", 130),
    ("sleep", "SIGTERM", 143)])
def test_no_worker_outlives_its_command(tmp_path, mode, signal_name, status):
    """Catches workers left running after the command ends: done, failed, Ctrl-C, SIGTERM; and
    a failed run (a bug, not the user's mistake) reported without its traceback."""
    import os
    import signal
    import subprocess
    import sys
    import uuid
    from pathlib import Path

    marker = f"RUNNER_TEST_MARK={uuid.uuid4().hex}"
    name, value = marker.split("=")
    root = str(Path(__file__).resolve().parents[2])
    env = dict(os.environ, **{name: value},
               PYTHONPATH=os.pathsep.join([root, os.environ.get("PYTHONPATH", "")]))
    process = subprocess.Popen([sys.executable, "-c", SCRIPT, mode, str(tmp_path / "out")],
                               env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               preexec_fn=as_from_a_terminal)
    try:
        if signal_name:
            # the command and its two workers are running
            assert _wait(lambda: len(_marked(marker)) >= 3, 60), "the workers never started"
            process.send_signal(getattr(signal, signal_name))
        _, err = process.communicate(timeout=60)
    finally:
        if process.poll() is None:
            process.kill()
    assert process.returncode == status, err.decode()
    assert (b"Traceback" in err) == (mode == "error"), err.decode()
    if mode == "error":
        assert b"RuntimeError: run 1 failed" in err and b"a bug of the toolkit" in err
    assert _wait(lambda: not _marked(marker), 15), f"left behind: {_marked(marker)}"
    for pid in _marked(marker):  # never reached when the test passes
        os.kill(pid, signal.SIGKILL)
