"""The toolkit's planners on the probabilistic planning competition's own problems, beside the
optimum, FF-Replan's method and a random policy measured in the same run.

    python -m benchmarks.ippc [FILE ...] [--rounds 30] [--planners LIST] [--jobs N] [--out DIR]

Each FILE is a PPDDL file holding a domain and its problems, or a domain file followed by its
problem files; no FILE means IPPC-2008 ex-blocksworld p01-p15 and triangle-tireworld p01-p10
and IPPC-2006 tireworld p01-p15 (benchmarks/data/ippc, with their source and licence).
``DIR/results.json`` is a list of records (domain, problem, planner, success with its 95%
interval, steps, seconds per decision; the optimum's exact probability where value iteration
fits), ``DIR/success.png`` the success per problem.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from cliargs import (
    existing_file,
    horizon,
    name_list,
    non_negative_int,
    planner_samples,
    positive_float,
    positive_int,
    write_atomic,
)
from prada.planners import DEFAULT_REACH

from ..harness import BenchmarkParser, BenchmarkRun
from .protocol import OPTIMUM, PLANNERS
from .replanning import SEARCH_SECONDS
from .suite import default_files, run_suite


def build_parser() -> BenchmarkParser:
    p = BenchmarkParser("ippc", __doc__, seed=True)
    p.add_argument("files", nargs="*", type=existing_file, metavar="FILE",
                   help="PPDDL files: a domain with its problems, or a domain file followed "
                        "by its problem files (default: the IPPC set above)")
    p.add_argument("--rounds", type=positive_int, default=30,
                   help="rounds a problem, each from its start (the competition's 30)")
    p.add_argument("--steps", type=positive_int, default=100,
                   help="the step limit of a round")
    p.add_argument("--planners", type=name_list((*PLANNERS, OPTIMUM), "planners"),
                   default=(*PLANNERS, OPTIMUM),
                   help="what to measure: the toolkit's prada, aprada, uct and sst, "
                        "ff-replan (FF-Replan's method), random, and optimum (value "
                        "iteration)")
    p.add_argument("--horizon", type=horizon, default=None,
                   help="the toolkit planners' horizon (default: each planner's own)")
    p.add_argument("--samples", type=planner_samples, default=None,
                   help="the toolkit planners' samples (default: each planner's own)")
    p.add_argument("--reach", type=non_negative_int, default=DEFAULT_REACH,
                   help="PRADA and A-PRADA double their horizon up to this when no plan of "
                        "their own horizon earns (0: never)")
    p.add_argument("--search-seconds", type=positive_float, default=SEARCH_SECONDS,
                   help="FF-Replan's method: a classical search longer than this finds no "
                        "plan, and the round ends there unsuccessful")
    p.add_argument("--max-states", type=positive_int, default=3_000_000,
                   help="value iteration's bound on reachable states (beyond it the optimum "
                        "is left out, and the reason printed)")
    p.add_argument("--jobs", type=positive_int, default=1,
                   help="problems measured in parallel (joblib)")
    p.quick(rounds="3", steps="30", planners="ff-replan,random,prada,optimum",
            max_states="20000")
    return p


def measure(run: BenchmarkRun) -> int:
    args = run.args
    files = [Path(f) for f in args.files] or default_files()
    records = run_suite(files, args)
    out = Path(args.out) if args.out else None
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
        write_atomic(out / "results.json", json.dumps(records, indent=1) + "\n")
        from .report import plot_success

        plot_success(records, out / "success.png")
        print(f"wrote {out / 'results.json'} and {out / 'success.png'}")
    run.finish({"records": len(records)})
    return 0


def main(argv: list[str] | None = None) -> int:
    return build_parser().run(argv, measure)


if __name__ == "__main__":
    sys.exit(main())
