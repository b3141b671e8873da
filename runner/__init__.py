"""The experiment runner: many independent runs, each seeded from one master seed.

An :class:`Experiment` says what one run does (``run(index, seed)``) and what decides its
results (``identity()``); :class:`RunSettings` say how the runs are made; the runner owns the
folder's layout and the seeds:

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
  ``experiment.json``), so a rerun reports the first invocation's cost, not its own, and
  where each run's files are (:meth:`Results.files`).

It sits below the four packages (it imports only :mod:`cliargs`), so that every command that
makes independent runs, ``nidrules``' included, makes them the same way.
"""

from __future__ import annotations

import contextlib
import json
import multiprocessing
import shutil
import signal
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

import numpy as np
from joblib import Parallel, delayed, parallel_config
from joblib.externals.loky import get_reusable_executor
from tqdm import tqdm

from cliargs import ConfigError, FileError, plural, read_text, write_atomic
from cliargs.settings import identity


@dataclass
class RunOutput:
    """What a run may return instead of bare rows: rows plus files (relative path -> text or
    bytes) to keep beside them."""

    rows: list[dict]
    files: dict[str, str | bytes] = field(default_factory=dict)


class Experiment(Protocol):
    """What the runner runs: ``run`` is one seeded run (called in worker processes, so the
    experiment must pickle); ``identity`` is the JSON that decides its results (its
    configuration), which a folder must match to be resumed; ``finish`` makes the finished
    runs' results into files and a :class:`Summary`."""

    name: str

    def identity(self) -> dict: ...

    def run(self, index: int, seed: np.random.SeedSequence) -> RunOutput | list[dict]: ...

    def finish(self, results: Results, out: Path) -> Summary: ...


@dataclass
class Summary:
    """What an experiment's runs show: the data of ``summary.json`` (and ``--json``) and the
    lines a person reads."""

    data: dict
    lines: list[str]


@dataclass(frozen=True)
class Configured:
    """An experiment made of a frozen configuration, which is also its identity: what decides
    its runs' results (:func:`cliargs.settings.identity`)."""

    config: Any

    def identity(self) -> dict:
        return identity(self.config)


@dataclass(frozen=True)
class RunSettings:
    """How the runs are made, which never changes their results: how many, the master seed,
    the worker processes and the joblib backend (``scheduler``: a dask scheduler's address)."""

    runs: int
    seed: int = 0
    jobs: int = 1
    backend: str = "loky"
    scheduler: str | None = None
    progress: bool = False


@dataclass
class Results:
    """The rows of every run, how many runs were reused from disk, the wall seconds spent
    computing the runs (over every invocation that computed some), where each run's files are
    (:meth:`files`), and the runs' number and master seed."""

    rows: list[dict]
    reused: int
    seconds: float | None  # None: runs reused from an invocation that did not record it
    folder: Path
    runs: int
    seed: int

    def files(self, index: int) -> dict[str, Path]:
        """The files run ``index`` kept (:attr:`RunOutput.files`), by their relative names."""
        root = run_path(self.folder, index).with_suffix("")
        return {p.relative_to(root).as_posix(): p for p in sorted(root.rglob("*"))
                if p.is_file()}

    def describe(self) -> str:
        """"10 runs in 31.2 s", or "10 runs (all 10 reused from an earlier invocation;
        computing them took 31.2 s)"."""
        runs = plural(self.runs, "run")
        took = "an unrecorded time" if self.seconds is None else f"{self.seconds:.1f} s"
        if not self.reused:
            return f"{runs} in {took}"
        which = f"all {self.runs}" if self.reused == self.runs else f"{self.reused} of {self.runs}"
        return f"{runs} ({which} reused from an earlier invocation; computing them took {took})"


SCHEDULER_TIMEOUT = 10  # seconds to wait for a dask scheduler


class ExperimentError(ConfigError):
    """An experiment that cannot run as asked (mismatched output directory, bad backend)."""


def _run_one(experiment: Experiment, index: int,
             seed: np.random.SeedSequence) -> tuple[int, RunOutput]:
    if (multiprocessing.parent_process() is not None  # a worker: Ctrl-C is the parent's
            and threading.current_thread() is threading.main_thread()):
        signal.signal(signal.SIGINT, signal.SIG_IGN)
    out = experiment.run(index, seed)
    if not isinstance(out, RunOutput):
        out = RunOutput(out)
    return index, RunOutput([dict(row, run=index) for row in out.rows], out.files)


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


def run_experiment(experiment: Experiment, out: str | Path, settings: RunSettings) -> Results:
    """Run (or resume) every run of ``experiment`` into ``out``: the rows of all runs (by
    run), with how many were reused, what computing them took and where their files are."""
    out = Path(out)
    with fresh_folder(out, keep=lambda: _finished(out)):
        return _run_experiment(experiment, out, settings)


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


class _Manifest:
    """``OUT/experiment.json``: what was run (name, master seed, the experiment's identity),
    how many runs, and the seconds computing them took over every invocation."""

    def __init__(self, out: Path, experiment: Experiment, settings: RunSettings) -> None:
        self.path = out / "experiment.json"
        self.identity = {"name": experiment.name, "seed": settings.seed,
                         "config": experiment.identity()}
        self.runs = settings.runs

    def previous_seconds(self) -> float | None:
        """The seconds recorded by earlier invocations (``None``: one did not record them);
        a folder holding another experiment's runs is refused."""
        if self.path.exists() and not _finished(self.path.parent):
            self.path.unlink()  # an experiment that finished no run: nothing to keep or resume
        if not self.path.exists():
            return 0.0
        try:
            previous = json.loads(read_text(self.path))
        except json.JSONDecodeError as e:
            raise FileError.at(self.path, e.lineno, e.colno,
                               f"not JSON: {e.msg} (remove the folder or choose another "
                               "--out)") from None
        if not isinstance(previous, dict):
            raise FileError.at(self.path, 0, 0, "not an experiment's record")
        if {k: previous.get(k) for k in self.identity} != self.identity:
            raise ExperimentError(
                f"{self.path.parent} holds results of a different experiment "
                f"({previous.get('name')}, seed {previous.get('seed')}, config "
                f"{json.dumps(previous.get('config'))}); choose another --out or remove it")
        recorded = previous.get("compute_seconds")
        return float(recorded) if recorded is not None else None

    def record(self, seconds: float | None) -> None:
        write_atomic(self.path, json.dumps(dict(
            self.identity, runs=self.runs,
            compute_seconds=None if seconds is None else round(seconds, 3)), indent=2))


def _run_experiment(experiment: Experiment, out: Path, settings: RunSettings) -> Results:
    if settings.scheduler is not None and settings.backend != "dask":
        raise ExperimentError(f"a scheduler ({settings.scheduler}) is for the dask backend, "
                              f"not {settings.backend}")
    (out / "runs").mkdir(parents=True, exist_ok=True)
    manifest = _Manifest(out, experiment, settings)
    spent = manifest.previous_seconds()
    manifest.record(spent)
    todo = [i for i in range(settings.runs) if not run_path(out, i).exists()]
    bar = tqdm(total=settings.runs, initial=settings.runs - len(todo), unit="run",
               desc=experiment.name, disable=not settings.progress)
    if todo:
        start = time.perf_counter()

        def kept(index: int, output: RunOutput) -> None:  # a run's files, then its rows
            for name, content in output.files.items():
                path = run_path(out, index).with_suffix("") / name
                path.parent.mkdir(parents=True, exist_ok=True)
                write_atomic(path, content)
            write_atomic(run_path(out, index), json.dumps(output.rows))
            manifest.record(None if spent is None else spent + time.perf_counter() - start)
            bar.update(1)

        _compute(experiment, settings, todo, kept)
        if spent is not None:  # kept as recorded, so that a rerun reports the same figure
            spent = round(spent + time.perf_counter() - start, 3)
        manifest.record(spent)
    bar.close()
    return Results(load_rows(out, settings.runs), settings.runs - len(todo), spent, out,
                   settings.runs, settings.seed)


def _compute(experiment: Experiment, settings: RunSettings, todo: list[int],
             kept: Callable[[int, RunOutput], None]) -> None:
    """The runs ``todo`` through joblib, each handed to ``kept`` as it finishes; on Ctrl-C,
    SIGTERM or a failed run the workers are stopped at once."""
    seeds = np.random.SeedSequence(settings.seed).spawn(settings.runs)
    jobs = max(1, min(settings.jobs, len(todo)))
    with _backend(settings.backend, settings.scheduler, jobs), _executor_thread_errors() as held:
        results = None
        try:
            results = Parallel(return_as="generator_unordered")(
                delayed(_run_one)(experiment, i, seeds[i]) for i in todo)
            for index, output in results:
                kept(index, output)
        except BaseException as e:
            held.interrupted = isinstance(e, KeyboardInterrupt)
            if results is not None:
                results.close()
            if isinstance(e, RuntimeError) and isinstance(e.__context__, KeyboardInterrupt):
                # joblib aborting an executor whose thread the interrupt caught starting
                raise e.__context__ from None
            raise
        finally:  # done or not, no worker outlives the experiment (loky keeps them idle)
            if settings.backend == "loky":
                _stop_loky_workers()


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
