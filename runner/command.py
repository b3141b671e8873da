"""The runner on a command line: its options, and running an experiment and printing what
its ``finish`` returns (every experiment verb of every package does it this way)."""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from cliargs import Parser, jobs, output_folder, positive_int, random_seed, write_atomic

from . import Experiment, Results, RunSettings, Summary, run_experiment


def add_runner_options(p: Parser, runs: int | None, jobs_default: int = 1,
                       out: str | None = None, runs_flag: str = "--runs", runs_group=None,
                       seed_help: str = "master seed of all runs",
                       out_help: str = "output folder (an interrupted experiment resumes "
                                       "there)") -> None:
    """The runner's options (runs, seed, workers, backend, output folder), with the checks
    that relate them; ``runs=None``: the experiment knows its number of runs (no flag)."""
    if runs is not None:
        (runs_group or p).add_argument(runs_flag, dest="runs", type=positive_int,
                                       default=runs, help="independent runs")
    p.add_argument("--seed", type=random_seed, default=0, help=seed_help)
    p.add_argument("--jobs", type=jobs, default=jobs_default,
                   help="worker processes (at most the machine's cores)")
    p.add_argument("--backend", choices=("loky", "dask", "ray"), default="loky",
                   help="joblib backend; dask or ray for clusters")
    p.add_argument("--scheduler", default=None,
                   help="with --backend dask: the scheduler's address (tcp://host:8786) or "
                        "'local' (the default: a local cluster)")
    p.add_argument("--out", required=out is None, default=out, type=output_folder,
                   help=out_help)
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(resumable=True)
    p.add_check(lambda a: f"--scheduler is for --backend dask, not --backend {a.backend}"
                if a.scheduler is not None and a.backend != "dask" else None)


def run_settings(args: argparse.Namespace, runs: int | None = None) -> RunSettings:
    """How the runs are made, from the runner's options (``runs``: the experiment's own
    number of runs, where it has no ``--runs``)."""
    return RunSettings(args.runs if runs is None else runs, args.seed, args.jobs,
                       args.backend, args.scheduler, progress=sys.stderr.isatty())


def run_and_report(args: argparse.Namespace, experiment: Experiment,
                   runs: int | None = None) -> int:
    """Run (or resume) ``experiment`` into ``--out``, let it finish, and write and print its
    summary (``--json``: as JSON) with what the runs and this command cost."""
    out = Path(args.out)
    results = run_experiment(experiment, out, run_settings(args, runs))
    summary = experiment.finish(results, out)
    report(out, Summary({**summary.data, **timing(results, args)}, summary.lines), args.json)
    return 0


def report(out: Path, summary: Summary, as_json: bool) -> None:
    """Write ``summary.json``; print it (``as_json``) or the summary's lines."""
    write_atomic(out / "summary.json", json.dumps(summary.data, indent=2))
    print(json.dumps(summary.data, indent=2) if as_json else "\n".join(summary.lines))


def timing(results: Results, args: argparse.Namespace) -> dict:
    """The summary's record of the cost: seconds spent computing the runs (over every
    invocation; ``None`` if an older invocation did not record it), how many runs this
    invocation found finished, and this invocation's own seconds (data, runs, plots)."""
    seconds = None if results.seconds is None else round(results.seconds, 2)
    return {"seconds": seconds, "reused_runs": results.reused,
            "command_seconds": round(time.perf_counter() - args.started, 2)}

