"""The thesis's experiments. Each is a frozen configuration and an experiment object that the
runner (:mod:`runner`) runs: ``run(index, seed)`` makes one seeded run, ``finish(results,
out)`` writes its tables and plots and returns the :class:`Summary`; the command line only
builds the configuration and prints the summary."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

import runner


@dataclass
class Summary:
    """What an experiment's runs show: the data of ``summary.json`` (and ``--json``) and the
    lines a person reads."""

    data: dict
    lines: list[str]


class Experiment(runner.Experiment, Protocol):
    """A runner's experiment that also makes its results into files and a summary."""

    def finish(self, results: runner.Results, out: Path) -> Summary: ...
