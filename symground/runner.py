"""The experiment runner: many independent runs, each seeded from one master seed.

* Run ``i`` draws its randomness from ``SeedSequence(seed).spawn(runs)[i]``, so results do not
  depend on the number of workers or on which runs were resumed.
* Runs execute through joblib (``jobs`` worker processes). For a cluster, pass
  ``backend="dask"`` with the scheduler's address (``scheduler="tcp://host:8786"``, or
  ``"local"`` for a local cluster on this machine; needs ``pip install "dask[distributed]"``),
  or ``backend="ray"`` after ``pip install ray`` (joblib's ray backend).
* Every finished run is written at once to ``OUT/runs/run_NNNNN.json`` (atomically), so an
  interrupted experiment resumes where it stopped; a run that returns :class:`RunOutput`
  also has its files (learned models, pictures) written to ``OUT/runs/run_NNNNN/`` first;
  ``OUT/experiment.json`` records what was run and a directory holding another experiment's
  results is refused.
* A progress bar shows runs done and time left.
* :class:`Results` say how many runs were found finished on disk (a rerun reuses them) and
  how long computing all runs took, summed over the invocations that computed them (kept in
  ``experiment.json``), so a rerun reports the first invocation's cost, not its own.
"""

from __future__ import annotations

import contextlib
import json
import multiprocessing
import os
import shutil
import signal
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from joblib import Parallel, delayed, parallel_config
from joblib.externals.loky import get_reusable_executor
from tqdm import tqdm

from cliargs import ConfigError

from .results import plural


@dataclass
class RunOutput:
    """What a run may return instead of bare rows: rows plus files (relative path -> text or
    bytes) to keep beside them."""

    rows: list[dict]
    files: dict[str, str | bytes] = field(default_factory=dict)


@dataclass
class Results:
    """The rows of every run, how many runs were reused from disk, and the wall seconds spent
    computing the runs (over every invocation that computed some)."""

    rows: list[dict]
    reused: int
    seconds: float | None  # None: runs reused from an invocation that did not record it

    @property
    def runs(self) -> int:
        return len({r["run"] for r in self.rows})

    def describe(self) -> str:
        """"10 runs in 31.2 s", or "10 runs (all 10 reused from an earlier invocation;
        computing them took 31.2 s)"."""
        n = self.runs
        runs = plural(n, "run")
        took = "an unrecorded time" if self.seconds is None else f"{self.seconds:.1f} s"
        if not self.reused:
            return f"{runs} in {took}"
        which = f"all {n}" if self.reused == n else f"{self.reused} of {n}"
        return f"{runs} ({which} reused from an earlier invocation; computing them took {took})"


RunFunction = Callable[[dict, int, np.random.SeedSequence], "list[dict] | RunOutput"]


SCHEDULER_TIMEOUT = 10  # seconds to wait for a dask scheduler


class ExperimentError(ConfigError):
    """An experiment that cannot run as asked (mismatched output directory, bad backend)."""


@dataclass
class Experiment:
    """``runs`` calls of ``function(config, run_index, seed_sequence) -> rows``.

    ``function`` must be importable at module level (workers pickle it); ``config`` must be
    JSON-serialisable and, with ``name`` and ``seed``, identifies the experiment.
    """

    name: str
    function: RunFunction
    config: dict
    runs: int
    seed: int = 0
    metadata: dict = field(default_factory=dict)

    def identity(self) -> dict:
        return {"name": self.name, "seed": self.seed, "config": self.config}


def _run_one(function: RunFunction, config: dict, index: int,
             seed: np.random.SeedSequence) -> tuple[int, RunOutput]:
    if (multiprocessing.parent_process() is not None  # a worker: Ctrl-C is the parent's
            and threading.current_thread() is threading.main_thread()):
        signal.signal(signal.SIGINT, signal.SIG_IGN)
    out = function(config, index, seed)
    if not isinstance(out, RunOutput):
        out = RunOutput(out)
    return index, RunOutput([dict(row, run=index) for row in out.rows], out.files)


def _write_atomic(path: Path, content: str | bytes) -> None:
    tmp = path.with_suffix(path.suffix + ".tmp")
    if isinstance(content, bytes):
        tmp.write_bytes(content)
    else:
        tmp.write_text(content)
    os.replace(tmp, path)


def run_path(out: Path, index: int) -> Path:
    return out / "runs" / f"run_{index:05d}.json"


@contextlib.contextmanager
def _backend(backend: str, scheduler: str | None, jobs: int) -> Iterator[None]:
    if backend in ("loky", "threading", "sequential"):
        with parallel_config(backend=backend, n_jobs=jobs):
            yield
        return
    if backend == "dask":
        try:
            from dask.distributed import Client, LocalCluster
        except ImportError as e:
            raise ExperimentError('the dask backend needs: pip install "dask[distributed]"') from e
        if scheduler in (None, "local"):
            cluster = LocalCluster(n_workers=max(jobs, 1), threads_per_worker=1,
                                   processes=True, dashboard_address=None)
            client = Client(cluster)
        else:
            try:
                cluster, client = None, Client(scheduler, timeout=SCHEDULER_TIMEOUT)
            except (OSError, TimeoutError, ValueError) as e:
                raise ExperimentError(
                    f"cannot reach the dask scheduler at {scheduler} within "
                    f"{SCHEDULER_TIMEOUT} s ({e.__class__.__name__}: {e}); start it with "
                    "'dask scheduler' or use --scheduler local") from None
        try:
            with parallel_config(backend="dask", n_jobs=-1):
                yield
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
        return
    if backend == "ray":
        try:
            from ray.util.joblib import register_ray
        except ImportError as e:
            raise ExperimentError("the ray backend needs: pip install ray") from e
        register_ray()
        with parallel_config(backend="ray", n_jobs=jobs):
            yield
        return
    raise ExperimentError(f"unknown backend {backend!r}; expected loky, dask or ray")


def run_experiment(experiment: Experiment, out: str | Path, jobs: int = 1,
                   backend: str = "loky", scheduler: str | None = None,
                   progress: bool = True) -> Results:
    """Run (or resume) every run of ``experiment`` into ``out``: the rows of all runs (by
    run), with how many were reused and what computing them took."""
    out = Path(out)
    with fresh_folder(out, keep=lambda: _finished(out)):
        return _run_experiment(experiment, out, jobs, backend, scheduler, progress)


@contextlib.contextmanager
def fresh_folder(path: Path, keep: Callable[[], bool] = lambda: False) -> Iterator[None]:
    """Removes ``path`` again if the block fails, the folder did not exist before and
    ``keep()`` is false (no finished runs in it): a refused or failed command leaves nothing
    behind, an interrupted experiment keeps what it finished."""
    existed = path.exists()
    try:
        yield
    except BaseException:
        if not existed and path.is_dir() and not keep():
            shutil.rmtree(path, ignore_errors=True)
        raise


def _finished(out: Path) -> bool:
    return any((out / "runs").glob("run_*.json"))


def _run_experiment(experiment: Experiment, out: Path, jobs: int, backend: str,
                    scheduler: str | None, progress: bool) -> Results:
    if scheduler is not None and backend != "dask":
        raise ExperimentError(f"a scheduler ({scheduler}) is for the dask backend, not "
                              f"{backend}")
    (out / "runs").mkdir(parents=True, exist_ok=True)
    manifest = out / "experiment.json"
    identity = experiment.identity()
    spent = 0.0
    if manifest.exists() and not _finished(out):
        manifest.unlink()  # an experiment that finished no run: nothing to keep or resume
    if manifest.exists():
        previous = json.loads(manifest.read_text())
        if {k: previous.get(k) for k in identity} != identity:
            raise ExperimentError(
                f"{out} holds results of a different experiment ({previous.get('name')}, "
                f"seed {previous.get('seed')}, config {json.dumps(previous.get('config'))}); "
                "choose another --out or remove it")
        # runs of an invocation that did not record what they cost: unknown
        recorded = previous.get("compute_seconds")
        spent = float(recorded) if recorded is not None else None

    def record(seconds: float | None) -> None:
        _write_atomic(manifest, json.dumps(dict(
            identity, runs=experiment.runs,
            compute_seconds=None if seconds is None else round(seconds, 3),
            **experiment.metadata), indent=2))

    record(spent)
    seeds = np.random.SeedSequence(experiment.seed).spawn(experiment.runs)
    todo = [i for i in range(experiment.runs) if not run_path(out, i).exists()]
    bar = tqdm(total=experiment.runs, initial=experiment.runs - len(todo), unit="run",
               desc=experiment.name, disable=not progress)
    if todo:
        start = time.perf_counter()
        with _backend(backend, scheduler, max(1, min(jobs, len(todo)))), \
                _executor_thread_errors() as held:
            results = None
            try:
                results = Parallel(return_as="generator_unordered")(
                    delayed(_run_one)(experiment.function, experiment.config, i, seeds[i])
                    for i in todo)
                for index, output in results:
                    for name, content in output.files.items():
                        path = run_path(out, index).with_suffix("") / name
                        path.parent.mkdir(parents=True, exist_ok=True)
                        _write_atomic(path, content)
                    _write_atomic(run_path(out, index), json.dumps(output.rows))
                    record(None if spent is None else spent + time.perf_counter() - start)
                    bar.update(1)
            except BaseException as e:  # Ctrl-C, SIGTERM, a failed run: stop the workers now
                held.interrupted = isinstance(e, KeyboardInterrupt)
                if results is not None:
                    results.close()
                if isinstance(e, RuntimeError) and isinstance(e.__context__, KeyboardInterrupt):
                    # joblib aborting an executor whose thread the interrupt caught starting
                    raise e.__context__ from None
                raise
            finally:  # done or not, no worker outlives the experiment (loky keeps them idle)
                if backend == "loky":
                    _stop_loky_workers()
        if spent is not None:  # kept as recorded, so that a rerun reports the same figure
            spent = round(spent + time.perf_counter() - start, 3)
        record(spent)
    bar.close()
    return Results(load_rows(out, experiment.runs), experiment.runs - len(todo), spent)


@dataclass
class _HeldErrors:
    interrupted: bool = False
    errors: list = field(default_factory=list)


@contextlib.contextmanager
def _executor_thread_errors() -> Iterator[_HeldErrors]:
    """Hold back the exceptions of loky's manager thread while the runs go on, and drop them if
    an interrupt ends the runs: aborting mid-submission can trip that thread over work items
    the abort removed, which is no news to someone who pressed Ctrl-C. Otherwise they are
    printed as usual."""
    held, previous = _HeldErrors(), threading.excepthook

    def hook(args: threading.ExceptHookArgs) -> None:
        if args.thread is not None and args.thread.name == "ExecutorManagerThread":
            held.errors.append(args)
        else:
            previous(args)

    threading.excepthook = hook
    try:
        yield held
    finally:
        threading.excepthook = previous
        if not held.interrupted:
            for args in held.errors:
                previous(args)


def _stop_loky_workers(tries: int = 50) -> None:
    """Kill loky's workers. An interrupt can leave the executor's manager thread created but
    not yet started, which cannot be joined for a moment: retry rather than leave workers."""
    for _ in range(tries - 1):
        try:
            get_reusable_executor().shutdown(wait=True, kill_workers=True)
            return
        except RuntimeError:
            time.sleep(0.1)
    get_reusable_executor().shutdown(wait=True, kill_workers=True)


def load_rows(out: Path, runs: int) -> list[dict]:
    rows: list[dict] = []
    for i in range(runs):
        rows.extend(json.loads(run_path(out, i).read_text()))
    return rows
