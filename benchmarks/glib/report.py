"""The benchmark's summary and plots: each (domain, explorer, learner) curve's mean success
per checkpoint with its 95% interval over seeds (Student's t), the area under it (the mean of
the checkpoints' success, per seed, then over seeds), and the first checkpoint whose mean is
1. A failed learning run (success ``None``) is left out of its checkpoint's mean, and the
seed's area is left out; ``failures`` counts them."""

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
    """``curves``: a row per (domain, explorer, learner, steps) with mean, low, high and
    seeds; ``areas``: a row per (domain, explorer, learner) with the area's mean and interval,
    ``solved_at``, the first steps whose mean success is 1 (None: never), and ``failures``."""
    keys = list(dict.fromkeys((r["domain"], r["explorer"], r.get("learner", "toolkit"))
                              for r in records))
    curves, areas = [], []
    for domain, explorer, learner in keys:
        mine = [r for r in records if (r["domain"], r["explorer"], r.get("learner", "toolkit"))
                == (domain, explorer, learner)]
        failures = sum(r["success"] is None for r in mine)
        mine = [r for r in mine if r["success"] is not None]
        if not mine:
            areas.append({"domain": domain, "explorer": explorer, "learner": learner,
                          "area": float("nan"), "low": float("nan"), "high": float("nan"),
                          "solved_at": None, "seeds": 0, "failures": failures})
            continue
        steps = sorted({r["steps"] for r in mine})
        seeds = sorted({r["seed"] for r in mine})
        table = np.full((len(seeds), len(steps)), np.nan)
        for r in mine:
            table[seeds.index(r["seed"]), steps.index(r["steps"])] = r["success"]
        solved_at = None
        for j, n in enumerate(steps):
            column = table[:, j][~np.isnan(table[:, j])]
            mean, low, high = _interval(column)
            curves.append({"domain": domain, "explorer": explorer, "learner": learner,
                           "steps": n, "mean": mean, "low": low, "high": high,
                           "seeds": len(column)})
            if solved_at is None and mean >= 1.0 - 1e-12:
                solved_at = n
        complete = table[~np.isnan(table).any(axis=1)]
        mean, low, high = _interval(complete.mean(axis=1))
        areas.append({"domain": domain, "explorer": explorer, "learner": learner,
                      "area": mean, "low": low, "high": high, "solved_at": solved_at,
                      "seeds": len(complete), "failures": failures})
    return {"curves": curves, "areas": areas}


def plot_curves(summary: dict, domain: str, path: Path) -> None:
    """Success against interaction steps on ``domain``, a line and a band per explorer and
    learner (ndr's dashed)."""
    fig, ax = plt.subplots(figsize=(6.4, 4.0), layout="constrained")
    rows = [r for r in summary["curves"] if r["domain"] == domain]
    for explorer, learner in dict.fromkeys((r["explorer"], r["learner"]) for r in rows):
        mine = [r for r in rows if (r["explorer"], r["learner"]) == (explorer, learner)]
        x = [r["steps"] for r in mine]
        name = explorer if learner == "toolkit" else f"{explorer}, {learner}"
        ax.plot(x, [r["mean"] for r in mine], marker="o", ms=3,
                ls="-" if learner == "toolkit" else "--",
                label=f"{name} ({max(r['seeds'] for r in mine)} seeds)")
        ax.fill_between(x, [max(r["low"], 0) for r in mine], [min(r["high"], 1) for r in mine],
                        alpha=0.2)
    ax.set_xlabel("interaction steps")
    ax.set_ylabel("success on the test problems")
    ax.set_ylim(-0.05, 1.05)
    ax.set_title(f"{domain}: FF-Replan's method on the learned rules")
    ax.legend(fontsize=8)
    fig.savefig(path, dpi=110)
    plt.close(fig)
