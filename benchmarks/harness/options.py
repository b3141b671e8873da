"""The options every benchmark takes, on ``cliargs.Parser``: ``--out DIR`` for the run's
record, ``--quick`` for a small run that shows the benchmark works (each benchmark names its
small values), and ``--seed`` where the benchmark draws random numbers; and how a benchmark
runs (:meth:`BenchmarkParser.run`: through ``cliargs.run_command``, so that bad input is a
message and an exit status, not a traceback)."""

from __future__ import annotations

import argparse
from collections.abc import Callable, Sequence

from cliargs import Parser, output_folder, random_seed, run_command

from .record import BenchmarkRun


class BenchmarkParser(Parser):
    """The parser of ``python -m benchmarks.NAME``: the benchmark's own options plus the
    shared ones; :meth:`run` parses, starts the run whose record ``--out`` keeps, and measures
    it."""

    def __init__(self, name: str, doc: str, seed: bool = False) -> None:
        super().__init__(prog=f"python -m benchmarks.{name}", description=doc.split("\n\n")[0])
        self.name = name
        self._quick: dict[str, str] = {}
        self.add_argument("--out", type=output_folder, default=None, metavar="DIR",
                          help=f"write the run's record (its arguments and figures, the "
                               f"machine, the commit) to DIR/{name}.json")
        self._quick_flag = self.add_argument(
            "--quick", action="store_true", help="a small run that shows the benchmark works")
        if seed:
            self.add_argument("--seed", type=random_seed, default=0,
                              help="seed of the benchmark's random choices")

    def quick(self, **values: str) -> None:
        """The values of ``--quick``, written as on the command line (``sizes="10"`` for
        ``--sizes 10``); a flag given with ``--quick`` keeps its value."""
        actions = {a.dest: a for a in self._actions}
        unknown = sorted(set(values) - set(actions))
        if unknown:
            raise ValueError(f"--quick sets options the parser does not have: {unknown}")
        self._quick.update(values)
        flags = " ".join(f"{actions[d].option_strings[0]} {v}" for d, v in self._quick.items())
        self._quick_flag.help = f"a small run that shows the benchmark works: {flags}"

    def parse_known_args(self, args=None, namespace=None):
        # the checks (add_check) see the values the run uses: with --quick, its own
        checks, self._checks = self._checks, []
        try:
            parsed, extras = super().parse_known_args(args, namespace)
        finally:
            self._checks = checks
        if not (parsed.quick and self._quick):
            for check in self._checks:
                message = check(parsed)
                if message:
                    self.error(message)
            return parsed, extras
        actions = {a.dest: a for a in self._actions}
        small = argparse.Namespace(**vars(namespace or argparse.Namespace()))
        for dest, text in self._quick.items():  # argparse keeps what a namespace holds
            convert = actions[dest].type or str   # unless the flag is given
            setattr(small, dest, convert(text))
        return super().parse_known_args(args, small)

    def run(self, argv: Sequence[str] | None,
            measure: Callable[[BenchmarkRun], int | None]) -> int:
        """Parse ``argv``, start the run and ``measure`` it, with the exit statuses of
        ``cliargs.run_command``: a file whose contents cannot be used is 1 with its
        diagnostics, a ``ConfigError`` (a value the benchmark cannot use) 2 with its
        message, Ctrl-C 130; any other exception stays a bug (70, with its traceback)."""
        self.set_defaults(run=lambda args: measure(BenchmarkRun(self.name, args)) or 0)
        return run_command(self, argv)
