"""The benchmark's figure: success per problem, one panel per domain, each planner's rate
with its 95% interval and the optimum's exact probability as a line."""

from __future__ import annotations

from pathlib import Path

import matplotlib

from .protocol import OPTIMUM

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def problem_labels(records: list[dict]) -> dict[tuple[str, str], str]:
    """Each record's problem, by (domain, file), as the table and the plot name it: its name,
    with its file's stem where several files of a domain give the same name (pddlgym's
    problems of a domain often share one)."""
    files = {}
    for r in records:
        files.setdefault((r["domain"], r["problem"]), []).append(r["file"])
    labels = {}
    for r in records:
        shared = len(set(files[r["domain"], r["problem"]])) > 1
        labels[r["domain"], r["file"]] = (f"{r['problem']} ({Path(r['file']).stem})" if shared
                                          else r["problem"])
    return labels


def plot_success(records: list[dict], path: Path) -> None:
    """Write the figure of ``records`` (the benchmark's results) to ``path``."""
    domains = list(dict.fromkeys(r["domain"] for r in records))
    planners = [p for p in dict.fromkeys(r["planner"] for r in records) if p != OPTIMUM]
    fig, axes = plt.subplots(len(domains), 1, figsize=(10, 3.2 * len(domains)), squeeze=False,
                             layout="constrained")
    width = 0.8 / max(len(planners), 1)
    label = problem_labels(records)
    for ax, domain in zip(axes[:, 0], domains, strict=True):
        mine = [r for r in records if r["domain"] == domain]
        problems = list(dict.fromkeys(r["file"] for r in mine))
        x = {p: k for k, p in enumerate(problems)}
        for j, planner in enumerate(planners):
            rows = [r for r in mine if r["planner"] == planner]
            xs = [x[r["file"]] - 0.4 + width * (j + 0.5) for r in rows]
            ys = [r["success"] for r in rows]
            errors = [[r["success"] - r["low"] for r in rows],
                      [r["high"] - r["success"] for r in rows]]
            ax.errorbar(xs, ys, yerr=errors, fmt="o", ms=4, capsize=2, label=planner)
        best = [r for r in mine if r["planner"] == OPTIMUM and r["success"] is not None]
        if best:
            ax.hlines([r["success"] for r in best], [x[r["file"]] - 0.45 for r in best],
                      [x[r["file"]] + 0.45 for r in best], colors="black",
                      label="optimum (value iteration)")
        ax.set_xticks(range(len(problems)), [label[domain, f] for f in problems], rotation=45,
                      ha="right", fontsize=8)
        ax.set_ylim(-0.05, 1.05)
        ax.set_ylabel("success rate")
        ax.set_title(domain)
    axes[0, 0].legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8)
    fig.savefig(path, dpi=110)
    plt.close(fig)
