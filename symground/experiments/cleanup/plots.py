"""The cleanup's figures: the reward per step for every condition (Fig. 5.5) and stage 1's
learning curves."""

from __future__ import annotations

import itertools

import numpy as np

from ...results import RATE, Metric, curves, plot_curves
from .analysis import tables
from .config import QUESTIONLESS, CleanupConfig, condition_name

GROUNDING_COLOURS = {"active": "C0", "passive": "C1", "oracle": "C2", "active-built": "C3",
                     "passive-built": "C4", "active-local": "C5",
                     "taught": "C6"}  # the same in every plot
EXPLORATION_LINES = {"random": "-", "rex": "--"}


def plot_reward(rows: list[dict], config: CleanupConfig, path) -> None:
    """Fig. 5.5: the mean reported reward per step for every grounding, one panel per
    question budget (rows: planning from the state, from probabilities), with a 95%
    confidence band clipped to the possible range [0, objects * discount^(t-1)]."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator

    steps = tables(rows)["steps"]
    budgets = (config.symbol.questions
               if any(g not in QUESTIONLESS for g in config.symbol.grounding) else [None])
    starts = config.start
    fig, axes = plt.subplots(len(starts), len(budgets), squeeze=False,
                             figsize=(4.6 * len(budgets), 3.6 * len(starts)), sharey=True)
    for r, start in enumerate(starts):
        for c, q in enumerate(budgets):
            ax = axes[r][c]
            for grounding, exploration in itertools.product(
                    config.symbol.grounding, config.experience.exploration):
                name = condition_name(grounding, None if grounding in QUESTIONLESS else q,
                                      exploration)
                mine = [s for s in steps if s["condition"] == name and s["start"] == start]
                curve = curves(mine, "reward", group="condition", step="step").get(name)
                if curve is None:
                    continue
                cap = config.objects * config.discount ** (curve.steps - 1)
                colour = GROUNDING_COLOURS.get(grounding)
                label = grounding if exploration == "random" else f"{grounding} {exploration}"
                ax.plot(curve.steps, curve.mean, color=colour, label=label,
                        ls=EXPLORATION_LINES.get(exploration, "-"))
                ax.fill_between(curve.steps, np.clip(curve.low, 0, cap),
                                np.clip(curve.high, 0, cap), color=colour,
                                alpha=0.2)
            ax.set_title(f"{'Q = ' + str(q) if q else 'no questions'}, PRADA from the "
                         f"{'state' if start == 'state' else 'probabilities'}", fontsize=9)
            ax.set_xlabel("step")
            ax.xaxis.set_major_locator(MaxNLocator(integer=True))
            ax.grid(alpha=0.3)
        axes[r][0].set_ylabel("discounted reward (objects in their tray)")
    axes[0][0].legend(fontsize=8)
    fig.suptitle(f"cleanup with {config.objects} objects (mean over runs, 95% band)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_grounding(rows: list[dict], config: CleanupConfig, path) -> None:
    """Stage 1's learning curves on held-out scenes, one per grounding (the largest budget:
    a smaller one's curve is its beginning, the runs' seeds being shared)."""
    largest = max(config.symbol.questions)
    first = config.experience.exploration[0]  # stage 1 does not depend on it
    names = {condition_name(g, largest, first): g for g in config.symbol.grounding
             if g not in QUESTIONLESS}
    grounding = [dict(r, strategy=names[r["condition"]]) for r in tables(rows)["grounding"]
                 if r["condition"] in names]
    if grounding:
        plot_curves(grounding, [Metric("rate", "classification rate", *RATE),
                                Metric("class_mean_rate", "mean of the two classes' rates",
                                       *RATE)],
                    path, "learning inside(X, T) for the cleanup", xlabel="questions",
                    step="question", colours=GROUNDING_COLOURS)
