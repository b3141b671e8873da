"""Running the benchmark over problem files: each problem measured by every planner (joblib
over problems, a progress bar over them), each record appended to ``DIR/results.jsonl`` as
it comes so that an interrupted run keeps what it measured, and a table printed at the end."""

from __future__ import annotations

import argparse
from dataclasses import asdict
from pathlib import Path

import numpy as np
from joblib import Parallel, delayed
from tqdm import tqdm

from nidrules.ppddl import PpddlProblem, read_problems

from ..harness import append_json_line
from .optimum import optimum
from .protocol import OPTIMUM, PlannerSettings, play_rounds
from .report import problem_labels

DATA = Path(__file__).resolve().parents[1] / "data" / "ippc"


def default_files() -> list[Path]:
    """The default set: IPPC-2008 ex-blocksworld p01-p15 and triangle-tireworld p01-p10 (each
    file a domain with its problem), IPPC-2006 tireworld p01-p15 (a domain file, then its
    problem files)."""
    sets = [sorted((DATA / "2008" / "ex-blocksworld").glob("p*.pddl")),
            sorted((DATA / "2008" / "triangle-tireworld").glob("p*.pddl")),
            [DATA / "2006" / "tireworld" / "domain.pddl",
             *sorted((DATA / "2006" / "tireworld").glob("p*.pddl"))]]
    return [f for files in sets for f in files]


def measure_problem(problem: PpddlProblem, planners: tuple[str, ...], args: argparse.Namespace,
                    seed: np.random.SeedSequence) -> list[dict]:
    """Every planner's record on one problem (the optimum's too, where it fits)."""
    base = {"domain": problem.domain, "problem": problem.problem, "file": str(problem.path)}
    settings = PlannerSettings(args.horizon, args.samples, args.reach or None,
                               args.search_seconds)
    records = []
    for name in planners:
        if name == OPTIMUM:
            best = optimum(problem.rules, problem.state, problem.goal, args.steps,
                           args.max_states)
            records.append({**base, "planner": OPTIMUM, "success": best.success,
                            "low": best.success, "high": best.success, "steps": None,
                            "seconds_per_decision": None, "states": best.states,
                            "reason": best.reason})
            continue
        rounds = play_rounds(name, problem.rules, problem.state, problem.goal, args.steps,
                             args.rounds, settings, seed)
        records.append({**base, "planner": name, "success": rounds.success,
                        **{k: v for k, v in asdict(rounds).items()
                           if k not in ("successes",)}})
    return records


def run_suite(files: list[Path], args: argparse.Namespace) -> list[dict]:
    """Every problem of ``files`` measured; the records, in the files' order."""
    problems = read_problems(files)
    seeds = np.random.SeedSequence(args.seed).spawn(len(problems))
    log = Path(args.out) / "results.jsonl" if args.out else None
    if log is not None:
        log.parent.mkdir(parents=True, exist_ok=True)
        log.write_text("")
    jobs = Parallel(n_jobs=args.jobs, return_as="generator")(  # in the problems' order
        delayed(measure_problem)(p, tuple(args.planners), args, s)
        for p, s in zip(problems, seeds, strict=True))
    records: list[dict] = []
    for measured in tqdm(jobs, total=len(problems), unit="problem"):
        for r in measured:
            if log is not None:
                append_json_line(log, r)
            records.append(r)
    print_table(records)
    return records


def print_table(records: list[dict]) -> None:
    """One line per problem: each planner's success rate (the optimum's probability)."""
    planners = list(dict.fromkeys(r["planner"] for r in records))
    problems = list(dict.fromkeys((r["domain"], r["file"]) for r in records))
    cell = {(r["domain"], r["file"], r["planner"]): r for r in records}
    label = problem_labels(records)
    print("success rate per problem (rounds reaching the goal; optimum: the exact probability, "
          "n/a where value iteration does not fit)")
    print(f"{'domain':28s} {'problem':24s} " + " ".join(f"{p:>9s}" for p in planners))
    for domain, file in problems:
        values = []
        for p in planners:
            r = cell.get((domain, file, p))
            values.append("n/a" if r is None or r["success"] is None else f"{r['success']:.2f}")
        print(f"{domain:28s} {label[domain, file]:24s} " + " ".join(f"{v:>9s}" for v in values))
