"""The benchmark's summary and plots: each (domain, explorer) curve's mean success per
checkpoint with its 95% interval over seeds (Student's t), the area under it (the mean of
the checkpoints' success, per seed, then over seeds), and the first checkpoint whose mean is
1."""

from __future__ import annotations

from pathlib import Path

import matplotlib
import numpy as np

from symground.results import mean_interval

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def _interval(values: np.ndarray) -> tuple[float, float, float]:
    """Mean and 95% interval of success rates (Student's t, clipped to [0, 1])."""
    found = mean_interval(values, bounds=(0.0, 1.0))
    return found["mean"], found["low"], found["high"]


def summarize(records: list[dict]) -> dict:
    """``curves``: a row per (domain, explorer, steps) with mean, low, high and seeds;
    ``areas``: a row per (domain, explorer) with the area's mean and interval and
    ``solved_at``, the first steps whose mean success is 1 (None: never)."""
    keys = list(dict.fromkeys((r["domain"], r["explorer"]) for r in records))
    curves, areas = [], []
    for domain, explorer in keys:
        mine = [r for r in records if (r["domain"], r["explorer"]) == (domain, explorer)]
        steps = sorted({r["steps"] for r in mine})
        seeds = sorted({r["seed"] for r in mine})
        table = np.full((len(seeds), len(steps)), np.nan)
        for r in mine:
            table[seeds.index(r["seed"]), steps.index(r["steps"])] = r["success"]
        solved_at = None
        for j, n in enumerate(steps):
            mean, low, high = _interval(table[:, j])
            curves.append({"domain": domain, "explorer": explorer, "steps": n, "mean": mean,
                           "low": low, "high": high, "seeds": len(seeds)})
            if solved_at is None and mean >= 1.0 - 1e-12:
                solved_at = n
        mean, low, high = _interval(table.mean(axis=1))
        areas.append({"domain": domain, "explorer": explorer, "area": mean, "low": low,
                      "high": high, "solved_at": solved_at, "seeds": len(seeds)})
    return {"curves": curves, "areas": areas}


def plot_curves(summary: dict, domain: str, path: Path) -> None:
    """Success against interaction steps on ``domain``, a line and a band per explorer."""
    fig, ax = plt.subplots(figsize=(6.4, 4.0), layout="constrained")
    rows = [r for r in summary["curves"] if r["domain"] == domain]
    for explorer in dict.fromkeys(r["explorer"] for r in rows):
        mine = [r for r in rows if r["explorer"] == explorer]
        x = [r["steps"] for r in mine]
        ax.plot(x, [r["mean"] for r in mine], marker="o", ms=3,
                label=f"{explorer} ({mine[0]['seeds']} seeds)")
        ax.fill_between(x, [max(r["low"], 0) for r in mine], [min(r["high"], 1) for r in mine],
                        alpha=0.2)
    ax.set_xlabel("interaction steps")
    ax.set_ylabel("success on the test problems")
    ax.set_ylim(-0.05, 1.05)
    ax.set_title(f"{domain}: the toolkit's learner, FF-Replan's method on its rules")
    ax.legend(fontsize=8)
    fig.savefig(path, dpi=110)
    plt.close(fig)
