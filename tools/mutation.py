"""Mutation testing of the core modules: mutmut, configured in ``pyproject.toml``
(``[tool.mutmut]``: which modules it mutates), run from the checkout's root; then the mutation
score per package and per module. A tool for the toolkit's tests, not a benchmark, and not
part of the installed packages.

    python -m tools.mutation run [PATTERN ...] [--jobs 2] [--sample N] [--seed S]
    python -m tools.mutation report [--csv FILE]

A mutant is one small wrong change that mutmut makes to one function (an operator swapped, a
constant changed, an argument dropped, a statement removed). It is *killed* when a test fails
on it (a timeout counts as killed, as mutmut counts it), *survives* when every test that
reaches its function passes, and has *no tests* when none reaches it. The score of a module is
killed / (killed + survived + no tests - equivalent), where the equivalent mutants are those
listed in ``tools/mutation_equivalent.txt``, each with the reason no test can tell it from the
code (``name  # why``); every other survivor counts against the score.

``run`` checks the mutants whose names match the patterns (``prada.*``, ``symground.belief.*``;
all of the configured modules without one); ``--sample N`` checks N of each matching module's
mutants, drawn with ``--seed`` (for modules whose tests drive pybullet, where each mutant
costs the whole cleanup test); the drawn names are kept in ``mutants/sample.json`` and the
report is then on them alone (mutmut checks its fastest mutants first, so the ones checked by
an interrupted full run are no fair sample). mutmut keeps its results under ``mutants/``, so
runs add up and ``report`` prints what has been checked so far. It is not part of CI: a full
run takes hours on two cores.
"""

from __future__ import annotations

import argparse
import csv
import importlib.util
import json
import shutil
import subprocess
import sys
from collections import defaultdict
from dataclasses import dataclass
from fnmatch import fnmatch
from pathlib import Path

import numpy as np

from cliargs import ConfigError, Parser, jobs, non_negative_int, positive_int, run_command

MUTMUT = "mutmut"  # the optional dependency: its module and its command
INSTALL = 'pip install -e ".[mutation]"'  # the extra of pyproject.toml that pins it
MUTANTS = Path("mutants")
SAMPLE = MUTANTS / "sample.json"
EQUIVALENT = Path(__file__).with_name("mutation_equivalent.txt")
KILLED = {1, 3, 36, -24, 24, 152, 255}  # mutmut's exit codes of a failed or timed-out test run
SURVIVED, NO_TESTS = {0}, {5, 33}


@dataclass
class Tally:
    killed: int = 0
    survived: int = 0
    no_tests: int = 0
    equivalent: int = 0
    unchecked: int = 0

    @property
    def score(self) -> float:
        counted = self.killed + self.survived + self.no_tests - self.equivalent
        return self.killed / counted if counted else float("nan")


def equivalent_mutants(path: Path = EQUIVALENT) -> set[str]:
    """Names of the mutants listed as equivalent (one per line, ``#`` starts the reason)."""
    if not path.exists():
        return set()
    return {line.split("#")[0].strip() for line in path.read_text().splitlines()
            if line.split("#")[0].strip()}


def exit_codes() -> dict[str, int | None]:
    """Every generated mutant's exit code (``None``: not checked yet)."""
    codes: dict[str, int | None] = {}
    for meta in sorted(MUTANTS.rglob("*.meta")):
        codes.update(json.loads(meta.read_text())["exit_code_by_key"])
    return codes


def module_of(mutant: str) -> str:
    return mutant.split(".x")[0]


def tallies(codes: dict[str, int | None], equivalent: set[str]) -> dict[str, Tally]:
    """Per module and per package (its first name), what came of its mutants."""
    out: dict[str, Tally] = defaultdict(Tally)
    for name, code in codes.items():
        module = module_of(name)
        for key in (module, module.split(".")[0]):
            t = out[key]
            if code is None:
                t.unchecked += 1
                continue
            if code in KILLED:
                t.killed += 1
            elif code in SURVIVED:
                t.survived += 1
                t.equivalent += name in equivalent
            elif code in NO_TESTS:
                t.no_tests += 1
            else:
                t.unchecked += 1  # interrupted, skipped or suspicious: not a verdict
    return dict(out)


def sample(codes: dict[str, int | None], patterns: list[str], n: int, seed: int) -> list[str]:
    """N mutants of each module matching the patterns, drawn with the seed."""
    by_module: dict[str, list[str]] = defaultdict(list)
    for name in sorted(codes):
        if not patterns or any(fnmatch(name, p) for p in patterns):
            by_module[module_of(name)].append(name)
    rng = np.random.default_rng(seed)
    chosen: list[str] = []
    for module in sorted(by_module):
        names = by_module[module]
        chosen += sorted(rng.choice(names, size=min(n, len(names)), replace=False).tolist())
    return chosen


def check_mutmut() -> None:
    """``run`` needs mutmut, the ``mutation`` extra, as a module and as a command: without
    it, a :class:`ConfigError` saying how to install it (not a traceback at the first call)."""
    if importlib.util.find_spec(MUTMUT) is None or shutil.which(MUTMUT) is None:
        raise ConfigError(f"{MUTMUT} is not installed (the mutation tool's optional "
                          f"dependency, the \"mutation\" extra of pyproject.toml); install it "
                          f"from the checkout's root with {INSTALL}")


def generate() -> None:
    """Let mutmut write the mutants of new or changed modules without checking any (for
    ``--sample``)."""
    try:
        from mutmut.__main__ import (  # mutmut 3.10's steps of ``mutmut run``
            config,
            copy_also_copy_files,
            copy_src_dir,
            create_mutants,
            setup_source_paths,
        )
    except ImportError as e:  # another version of mutmut, whose steps are named otherwise
        raise ConfigError(f"--sample uses the steps of mutmut 3.10.0, which this mutmut does "
                          f"not have ({e}); install the pinned one with {INSTALL}") from None

    config()
    MUTANTS.mkdir(exist_ok=True)
    copy_src_dir()
    copy_also_copy_files()
    setup_source_paths()
    create_mutants(1)


def sampled() -> set[str]:
    """The mutants drawn by ``run --sample`` so far (the report is then on them alone)."""
    return set(json.loads(SAMPLE.read_text())) if SAMPLE.exists() else set()


def run(patterns: list[str], jobs: int, n: int | None, seed: int) -> int:
    """Check the mutants matching ``patterns`` (``n`` of each module when given); mutmut's
    exit status."""
    check_mutmut()
    names = patterns
    if n is not None:
        generate()  # mutants of new or changed modules, so that the sample can draw them
        codes = exit_codes()
        chosen = sample(codes, patterns, n, seed)
        SAMPLE.write_text(json.dumps(sorted(sampled() | set(chosen)), indent=0))
        names = [name for name in chosen if codes[name] not in KILLED]  # new tests may kill
        print(f"{len(chosen)} sampled mutants (seed {seed}), {len(names)} not killed yet",
              flush=True)
        if not names:
            return 0
    return subprocess.call([MUTMUT, "run", "--max-children", str(jobs), *names])


def report(csv_path: Path | None) -> None:
    codes, drawn = exit_codes(), sampled()
    if drawn:
        codes = {name: code for name, code in codes.items() if name in drawn}
        print(f"on the {len(codes)} mutants drawn by --sample (mutants/sample.json)")
    table = tallies(codes, equivalent_mutants())
    if not table:
        print("no mutants yet: python -m tools.mutation run")
        return
    header = ("module", "killed", "survived", "no_tests", "equivalent", "score", "unchecked")
    print(f"{'module':34s} {'killed':>7s} {'survived':>8s} {'no tests':>8s} {'equiv.':>6s} "
          f"{'score':>6s} {'unchecked':>9s}")
    rows = []
    for key in sorted(table, key=lambda k: (k.split(".")[0], "." in k, k)):
        t = table[key]
        label = key if "." in key else f"{key} (package)"
        print(f"{label:34s} {t.killed:7d} {t.survived:8d} {t.no_tests:8d} {t.equivalent:6d} "
              f"{t.score:6.1%} {t.unchecked:9d}")
        rows.append((key, t.killed, t.survived, t.no_tests, t.equivalent, f"{t.score:.4f}",
                     t.unchecked))
    if csv_path is not None:
        with csv_path.open("w", newline="") as f:
            csv.writer(f).writerows([header, *rows])


def build_parser() -> Parser:
    """The command line: ``run`` and ``report``."""
    parser = Parser(prog="python -m tools.mutation", description=__doc__.split("\n\n")[0])
    verbs = parser.add_subparsers(dest="verb", required=True)
    p = verbs.add_parser("run", help="check mutants with mutmut, then report")
    p.add_argument("patterns", nargs="*", metavar="PATTERN",
                   help="mutant names to check (fnmatch, e.g. 'prada.*'); default: all")
    p.add_argument("--jobs", type=jobs, default=2,
                   help="mutants checked at once (at most this machine's cores)")
    p.add_argument("--sample", type=positive_int, default=None, metavar="N",
                   help="check N mutants per module, drawn with --seed")
    p.add_argument("--seed", type=non_negative_int, default=0, help="seed of --sample")
    p.add_argument("--csv", type=Path, default=None, help="also write the scores here")
    r = verbs.add_parser("report", help="the scores of the mutants checked so far")
    r.add_argument("--csv", type=Path, default=None, help="also write the scores here")
    parser.set_defaults(run=command)
    return parser


def command(args: argparse.Namespace) -> int:
    """``run`` (then the report) or ``report``, from the checkout's root."""
    if not Path("pyproject.toml").exists():
        raise ConfigError(f"run it from the checkout's root (mutmut reads pyproject.toml "
                          f"there; {Path.cwd()} has none)")
    if args.verb == "run":
        status = run(args.patterns, args.jobs, args.sample, args.seed)
        if status not in (0, 1):
            return status
    report(args.csv)
    return 0


def main(argv: list[str] | None = None) -> int:
    """Run the command line: exit 2 for what the user can change (mutmut missing, another
    folder than the checkout's root)."""
    return run_command(build_parser(), argv)


if __name__ == "__main__":
    sys.exit(main())
