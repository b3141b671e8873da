"""``nidrules evaluate``: learn known domains from N transitions and compare with their true
rules, through the runner (:mod:`nidrules.evaluation_experiment`)."""

from __future__ import annotations

import argparse

from cliargs import ConfigError, available_cores, int_list, positive_int
from runner.command import add_runner_options, run_and_report

from .common import add_score_options


def add_evaluate(sub) -> None:
    from ..evaluation import EVALUATION, domain_list

    p = sub.add_parser("evaluate", help="learn known domains from N transitions and compare "
                                        "with their true rules")
    p.add_argument("--domains", type=domain_list, default=",".join(EVALUATION),
                   help="comma-separated domains: built-in names, rule files holding start "
                        "states, or RULES:STATES")
    p.add_argument("--sizes", type=int_list, default="25,100,300,1000,3000",
                   help="training sizes N")
    p.add_argument("--seeds", type=positive_int, default=5,
                   help="seeds per size (--seed, --seed + 1, ...)")
    p.add_argument("--seeds-at", type=seeds_at, default={}, metavar="N=K,...",
                   help="fewer (or more) seeds at some sizes, e.g. 3000=2")
    p.add_argument("--test", type=positive_int, default=1000, help="held-out transitions")
    p.add_argument("--concepts", type=concept_modes, default="given",
                   help="comma-separated: given (learn over the symbols the domain gives; "
                        "NAME-primitive domains give only primitive ones), invent (invent "
                        "concepts too)")
    add_score_options(p)
    add_runner_options(p, runs=None, jobs_default=min(2, available_cores()),
                       seed_help="the first seed of each size",
                       out_help="output folder (a rerun of the same domains, sizes, seeds, "
                                "concepts and score options reuses its finished runs; a "
                                "folder holding other ones is refused)")
    p.set_defaults(run=cmd_evaluate)


def cmd_evaluate(args: argparse.Namespace) -> int:
    from ..evaluation import domain
    from ..evaluation_experiment import LearnerEvaluation, Task

    names = {spec: domain(spec).name for spec in args.domains}  # every file read first
    if len(set(names.values())) < len(names):
        raise ConfigError("--domains: two domains have the same name; rename a file")
    unknown = sorted(set(args.seeds_at) - set(args.sizes))
    if unknown:
        raise ConfigError(f"--seeds-at: {', '.join(map(str, unknown))} is not one of --sizes "
                          f"({', '.join(map(str, args.sizes))})")
    tasks = sorted((Task(spec, names[spec], n, k, c) for spec in args.domains
                    for c in args.concepts for n in args.sizes
                    for k in range(args.seed, args.seed + args.seeds_at.get(n, args.seeds))),
                   key=lambda t: -t.n)  # the longest first
    experiment = LearnerEvaluation(tuple(tasks), tuple(names.values()), tuple(args.concepts),
                                   args.test, args.alpha, args.pmin, args.pmin_default,
                                   args.criterion)
    return run_and_report(args, experiment, runs=len(tasks))


def concept_modes(text: str) -> list[str]:
    """Comma-separated concept modes of the learner (each one of ``CONCEPT_MODES``)."""
    from ..learning import CONCEPT_MODES

    modes = list(dict.fromkeys(m.strip() for m in text.split(",") if m.strip()))
    wrong = [m for m in modes if m not in CONCEPT_MODES]
    if not modes or wrong:
        raise argparse.ArgumentTypeError(
            f"expected comma-separated {' or '.join(CONCEPT_MODES)}, got {text!r}")
    return modes


def seeds_at(text: str) -> dict[int, int]:
    """``N=K,...``: K seeds at size N (each at least 1)."""
    out: dict[int, int] = {}
    for part in (p.strip() for p in text.split(",") if p.strip()):
        size, _, count = part.partition("=")
        try:
            n, k = int(size), int(count)
        except ValueError:  # not whole numbers: refused below
            n = k = 0
        if n < 1 or k < 1:
            raise argparse.ArgumentTypeError(f"expected N=K (whole numbers of at least 1), "
                                             f"got {part!r}")
        out[n] = k
    return out
