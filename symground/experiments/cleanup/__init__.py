"""The tabletop cleanup, end to end (thesis Sec. 5.6.4, Fig. 5.5).

A run, for every condition (a grounding of ``inside``, a question budget and an exploration
of stage 2; :class:`CleanupConfig`):

1. learns ``inside`` from a pool of feasible cleanup scenes (objects half of the time in a
   tray), and measures it on held-out scenes;
2. perceives the run's exploration (primitives in pybullet, in short episodes, each from a
   fresh scene where objects may start in a tray or in the hand: the robot sees what putting
   into an occupied tray and grabbing out of one do) through that symbol, and learns NID rules
   from the perceived transitions; their log likelihood is measured on further random
   primitives, perceived the same way;
3. plans with PRADA and those rules, one primitive per step, from a fresh scene, starting
   from the thresholded perceived state or the atoms' probabilities. The reported reward of
   step t is discount^(t-1) times the number of objects the oracle finds in their tray.

The modules: ``config`` (the settings and conditions), ``run`` (one run), ``film`` (run 0's
pictures), ``analysis`` (summaries and paired differences), ``plots``, ``report``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cliargs.settings import to_dict
from runner import Configured, Results, RunOutput, Summary

from .analysis import ablation_shares, comparisons, exploration_differences, summarize
from .config import (
    GROUNDINGS,
    MAX_OBJECTS,
    QUESTIONLESS,
    CleanupConfig,
    Condition,
    ExperienceSettings,
    LearnerSettings,
    PlannerSettings,
    SymbolSettings,
    condition_name,
)
from .report import report_lines, write_results
from .run import RunData, run_condition, run_data

__all__ = ["GROUNDINGS", "MAX_OBJECTS", "QUESTIONLESS", "CleanupConfig", "CleanupExperiment",
           "Condition", "ExperienceSettings", "LearnerSettings", "PlannerSettings", "RunData",
           "SymbolSettings", "condition_name", "run_data"]


@dataclass(frozen=True)
class CleanupExperiment(Configured):
    """The cleanup as the runner runs it: every condition of the configuration in each run,
    paired (:mod:`.run`)."""

    config: CleanupConfig
    name: str = "cleanup"

    def run(self, index: int, seed: np.random.SeedSequence) -> RunOutput:
        data = run_data(self.config, seed)
        rows: list[dict] = []
        files: dict[str, str | bytes] = {}
        for condition in self.config.conditions(ablations=False):
            run_condition(self.config, index, condition, data, rows, files)
        return RunOutput(rows, files)

    def finish(self, results: Results, out: Path) -> Summary:
        """The tables, plots and run 0's pictures in ``out``; the summary of every condition
        and the paired differences."""
        rows, config = results.rows, self.config
        written = write_results(rows, config, out, results.files(0))
        summary = {"config": to_dict(config), "runs": results.runs, "seed": results.seed,
                   "conditions": summarize(rows, config),
                   "comparisons": comparisons(rows, config),
                   "exploration_comparisons": exploration_differences(rows, config),
                   "ablations": ablation_shares(rows, config)}
        # every output the folder holds: the tables and plots, the summary, the runner's record
        # and each run's files
        written += ["summary.json", "experiment.json", "runs/"]
        return Summary(summary, report_lines(summary, config, written, out, results.describe()))
