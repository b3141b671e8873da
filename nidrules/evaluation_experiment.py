"""The learner's evaluation (:mod:`nidrules.evaluation`) as an experiment of the runner.

The task grid (domain, training size, seed, concepts) and the score's options are the
experiment's identity: a folder holding another grid is refused, and a rerun with the same
one reuses every finished task. Run ``i`` is task ``i``, drawn from the task's own seed, so
that a task's data and results do not depend on the grid around it; its learned rules are
the run's file, copied to ``rules/`` when the experiment finishes.
"""

from __future__ import annotations

import csv
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from runner import Results, RunOutput, Summary

from .evaluation import concept_targets, evaluate, format_summary, plot, summarize, targets

RULES_FILE = "rules.nid"  # a run's learned rules, among its files


@dataclass(frozen=True)
class Task:
    """One learning run: a domain (``spec`` as given: a built-in name, ``RULES`` or
    ``RULES:STATES``; ``domain`` its name), a training size, a seed and the concepts mode."""

    spec: str
    domain: str
    n: int
    seed: int
    concepts: str

    @property
    def stem(self) -> str:
        """The name of its rules in ``rules/``: ``DOMAIN-nN-sSEED``, ``-CONCEPTS`` unless
        the concepts are given."""
        suffix = "" if self.concepts == "given" else f"-{self.concepts}"
        return f"{self.domain}-n{self.n}-s{self.seed}{suffix}"


@dataclass(frozen=True)
class LearnerEvaluation:
    """Every task of a grid, each measured on ``test`` held-out transitions with the score's
    options; ``domains`` and ``concepts`` give the order of the tables' rows."""

    tasks: tuple[Task, ...]
    domains: tuple[str, ...]
    concepts: tuple[str, ...]
    test: int
    alpha: float
    p_min: float
    p_min_default: float
    criterion: str
    name: str = "evaluate"

    def identity(self) -> dict:
        return {"tasks": [[t.spec, t.n, t.seed, t.concepts] for t in self.tasks],
                "test": self.test, "alpha": self.alpha, "p_min": self.p_min,
                "p_min_default": self.p_min_default, "criterion": self.criterion}

    def run(self, index: int, seed: np.random.SeedSequence) -> RunOutput:
        """Task ``index`` at its own seed (the runner's ``seed`` is not used)."""
        task = self.tasks[index]
        with tempfile.TemporaryDirectory() as tmp:
            rules = Path(tmp) / RULES_FILE
            row = evaluate(task.spec, task.n, task.seed, self.test, self.alpha, self.p_min,
                           self.p_min_default, self.criterion, rules_out=rules,
                           concepts=task.concepts)
            return RunOutput([row], {RULES_FILE: rules.read_text()})

    def finish(self, results: Results, out: Path) -> Summary:
        """Write ``results.csv`` (a row per task), ``summary.csv`` (mean and spread over
        seeds), ``learner.png`` and each task's rules to ``rules/``; the summary (with the
        targets) and its table."""
        rules = out / "rules"
        rules.mkdir(exist_ok=True)
        for index, task in enumerate(self.tasks):
            shutil.copyfile(results.files(index)[RULES_FILE], rules / f"{task.stem}.nid")
        rows = sorted(results.rows, key=lambda r: (
            self.domains.index(r["domain"]), self.concepts.index(r["concepts"]), r["n"],
            r["seed"]))
        _write_csv(out / "results.csv", rows, [k for k in rows[0] if k != "run"])
        summary = summarize(rows)
        met, concept_met = targets(summary), concept_targets(summary)
        _write_csv(out / "summary.csv", summary, list(summary[0]))
        plot(summary, out / "learner.png")
        lines = [format_summary(summary, met, concept_met),
                 f"wrote {out}/results.csv, summary.csv, summary.json, learner.png, rules/, "
                 f"runs/; {results.describe()}"]
        return Summary({"summary": summary, "targets": met, "concept_targets": concept_met},
                       lines)


def _write_csv(path: Path, rows: list[dict], fields: list[str]) -> None:
    with open(path, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=fields, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
