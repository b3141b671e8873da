"""The benchmark's figure: success per problem, one panel per domain, each planner's rate
with its 95% interval and the optimum's exact probability as a line."""

from __future__ import annotations

from pathlib import Path

import matplotlib

from .protocol import OPTIMUM

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def plot_success(records: list[dict], path: Path) -> None:
    """Write the figure of ``records`` (the benchmark's results) to ``path``."""
    domains = list(dict.fromkeys(r["domain"] for r in records))
    planners = [p for p in dict.fromkeys(r["planner"] for r in records) if p != OPTIMUM]
    fig, axes = plt.subplots(len(domains), 1, figsize=(10, 3.2 * len(domains)), squeeze=False,
                             layout="constrained")
    width = 0.8 / max(len(planners), 1)
    for ax, domain in zip(axes[:, 0], domains, strict=True):
        mine = [r for r in records if r["domain"] == domain]
        problems = list(dict.fromkeys(r["problem"] for r in mine))
        x = {p: k for k, p in enumerate(problems)}
        for j, planner in enumerate(planners):
            rows = [r for r in mine if r["planner"] == planner]
            xs = [x[r["problem"]] - 0.4 + width * (j + 0.5) for r in rows]
            ys = [r["success"] for r in rows]
            errors = [[r["success"] - r["low"] for r in rows],
                      [r["high"] - r["success"] for r in rows]]
            ax.errorbar(xs, ys, yerr=errors, fmt="o", ms=4, capsize=2, label=planner)
        best = [r for r in mine if r["planner"] == OPTIMUM and r["success"] is not None]
        if best:
            ax.hlines([r["success"] for r in best], [x[r["problem"]] - 0.45 for r in best],
                      [x[r["problem"]] + 0.45 for r in best], colors="black",
                      label="optimum (value iteration)")
        ax.set_xticks(range(len(problems)), problems, rotation=45, ha="right", fontsize=8)
        ax.set_ylim(-0.05, 1.05)
        ax.set_ylabel("success rate")
        ax.set_title(domain)
    axes[0, 0].legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8)
    fig.savefig(path, dpi=110)
    plt.close(fig)
