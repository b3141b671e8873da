"""Exploration for the rules on symbolic domains: rule quality against the number
of exploration actions, REX against random actions, without pybullet.

A run, for every domain (:mod:`nidrules.evaluation`'s: true rules and start states) and every
exploration (:mod:`prada.exploration`), explores the world sampled from the true rules in
episodes of :data:`nidrules.evaluation.EPISODE` steps, each from a random start state, for
the largest budget of the exploration; the rules learned from the first N transitions (the
experience that budget N would have gathered) are measured on held-out transitions of
*random* actions (the evaluation's, the same for every exploration of the run): the
held-out log likelihood per transition, its gap to the true rules' and the mean
total-variation distance to the true successor distributions. The explorations of a run share
the seed of their start states and actions; the held-out transitions have their own.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cliargs import int_list, name_list, positive_int
from cliargs.settings import section, setting, to_dict
from nidrules import learn_rules
from nidrules.evaluation import (
    domain,
    domain_list,
    mean_loglik,
    sample_transitions,
    successor_distance,
)
from nidrules.learning import DEFAULT_P_MIN_DEFAULT
from nidrules.rules import DEFAULT_P_MIN
from prada.exploration import (
    DECISIONS,
    EXPLORATIONS,
    RexSettings,
    explore_rules_world,
    make_explorer,
)
from runner import Configured, Results, RunOutput, Summary

from ..results import RATE, Metric, curves, mean_interval, write_csv


@dataclass(frozen=True)
class ExploreRulesConfig:
    """The symbolic domains, the explorations compared with their numbers of actions, the
    held-out transitions, and REX's settings."""

    domains: tuple[str, ...] = setting(
        ("robot4", "robot4-10", "tableset", "tableset-10", "exploding"), type=domain_list,
        aliases=("--domain",),
        help="built-in domains of nidrules.evaluation, rule files, or pddlgym:NAME (a "
             "pddlgym domain shipped with its problems: glibblocks, tireworld, "
             "explodingblocks, glibdoors, easygripper)")
    exploration: tuple[str, ...] = setting(("random", "rex"),
                                           type=name_list(EXPLORATIONS, "explorations"),
                                           help="explorations to compare")
    random_sizes: tuple[int, ...] = setting((50, 100, 200, 400, 1000), type=int_list,
                                            help="numbers of random actions the rules are "
                                                 "learned from")
    rex_sizes: tuple[int, ...] = setting((50, 100, 200, 400), type=int_list,
                                         help="numbers of rex actions the rules are learned "
                                              "from")
    heldout: int = setting(500, type=positive_int,
                           help="held-out transitions of random actions")
    rex: RexSettings = section(lambda: RexSettings(relearn_every=50), prefix="rex")

    def sizes(self, exploration: str) -> tuple[int, ...]:
        """The numbers of actions an exploration's rules are learned from."""
        return self.random_sizes if exploration == "random" else self.rex_sizes


TARGET_RANDOM, TARGET_REX = 1000, 400  # the target: rex at <= 400 as good as random at 1000
METRICS = (Metric("loglik", "held-out log likelihood per transition", -math.inf, 0.0),
           Metric("distance", "total-variation distance to the true successors", *RATE))


def run(config: ExploreRulesConfig, index: int, seed: np.random.SeedSequence) -> RunOutput:
    explore_seed, heldout_seed = seed.spawn(2)
    rows = []
    for spec in config.domains:
        dom = domain(spec)
        heldout = sample_transitions(dom, config.heldout, np.random.default_rng(heldout_seed))
        true_ll = mean_loglik(dom.rules, heldout, DEFAULT_P_MIN, DEFAULT_P_MIN_DEFAULT)

        def learn(transitions, signature=dom.rules.signature):
            return learn_rules(transitions, signature).rules

        for name in config.exploration:
            sizes = config.sizes(name)
            explorer = make_explorer(name, dom.rules.signature, learn, config.rex)
            t0 = time.perf_counter()
            transitions, decisions = explore_rules_world(
                dom.rules, dom.starts, max(sizes), explorer,
                np.random.default_rng(explore_seed))
            seconds = time.perf_counter() - t0
            for n in sizes:
                learned = learn(transitions[:n])
                ll = mean_loglik(learned, heldout, DEFAULT_P_MIN, DEFAULT_P_MIN_DEFAULT)
                kinds = [d.kind for d in decisions[:n]]
                rows.append({
                    "domain": dom.name, "strategy": name, "query": n, "loglik": ll,
                    "loglik_true": true_ll, "gap": ll - true_ll,
                    "distance": float(np.mean([successor_distance(dom.rules, learned, t)
                                               for t in heldout])),
                    "rules": len(learned), "explore_seconds": seconds,
                    "seconds_per_decision": seconds / len(decisions),
                    **{f"share_{k}": kinds.count(k) / n for k in DECISIONS}})
    return RunOutput(rows, {})


def summarize(rows: list[dict], config: ExploreRulesConfig) -> dict:
    """Per domain and exploration and N: the mean held-out log likelihood and TV distance
    with 95% intervals over runs; per domain, the least N at which rex reaches random's mean
    at the largest N random ran, and whether that meets the target (:func:`_target`)."""
    out: dict = {}
    for name in dict.fromkeys(r["domain"] for r in rows):
        mine = [r for r in rows if r["domain"] == name]
        entry: dict = {}
        for strategy in config.exploration:
            entry[strategy] = {
                str(n): {m.name: mean_interval([r[m.name] for r in mine
                                                if r["strategy"] == strategy and r["query"] == n],
                                               bounds=(m.low, m.high)) for m in METRICS}
                for n in config.sizes(strategy)}
        if {"rex", "random"} <= set(config.exploration):
            entry["target"] = {m.name: _target(entry, config, m.name, m.name == "loglik")
                               for m in METRICS}
        out[name] = entry
    return out


def _target(entry: dict, config: ExploreRulesConfig, metric: str, higher: bool) -> dict:
    """Random's mean ``metric`` at the largest N it ran (``random_n``), the least N at which
    rex's mean is as good (``higher``: larger is better; ``None``: at none), and whether that
    meets the target, rex at N <= :data:`TARGET_REX` as good as random at
    :data:`TARGET_RANDOM` (``None``: random's largest N is another, so the run cannot tell)."""
    random_n = max(config.random_sizes)
    goal = entry["random"][str(random_n)][metric]["mean"]
    means = {n: entry["rex"][str(n)][metric]["mean"] for n in config.rex_sizes}
    reached = [n for n, m in means.items() if goal is not None and m is not None
               and (m >= goal if higher else m <= goal)]
    first = min(reached) if reached else None
    met = (first is not None and first <= TARGET_REX) if random_n == TARGET_RANDOM else None
    return {"random_n": random_n, "random_at_target": goal, "rex_first_n": first, "met": met}


def target_line(metric: str, t: dict, rex_sizes: tuple[int, ...]) -> str:
    """What :func:`_target` found, for a person: never an N that was not run."""
    if t["random_at_target"] is None:
        return (f"rex cannot be compared with random's N={t['random_n']} {metric}: no run "
                "measured it")
    reach = (f"rex reaches random's N={t['random_n']} {metric} at N={t['rex_first_n']}"
             if t["rex_first_n"] is not None else
             f"rex does not reach random's N={t['random_n']} {metric} at any N it ran "
             f"({', '.join(map(str, rex_sizes))})")
    if t["met"] is None:
        return (f"{reach}; the target (rex at N<={TARGET_REX} as good as random at "
                f"N={TARGET_RANDOM}) cannot be judged from random's largest N={t['random_n']}")
    return f"{reach} (target {'met' if t['met'] else 'missed'})"


COLOURS = {"random": "C1", "rex": "C0"}


TITLE = "learned rules against exploration actions (mean over runs, 95% band)"


def _plain_log_ticks(ax, sizes: list[int]) -> None:
    """A log axis of actions labelled at the numbers of actions run, in plain numbers (no
    minor labels such as 6x10^1 crowding each other), each label dropped that would overlap
    the last one kept (the figure's layout must be done: the labels' extents)."""
    from matplotlib.ticker import FixedLocator, NullLocator, ScalarFormatter

    ax.xaxis.set_major_locator(FixedLocator(sizes))
    ax.xaxis.set_major_formatter(ScalarFormatter())
    ax.xaxis.set_minor_locator(NullLocator())
    renderer = ax.figure.canvas.get_renderer()
    kept, last = [], None
    for size, label in zip(sizes, ax.xaxis.get_majorticklabels(), strict=True):
        extent = label.get_window_extent(renderer).expanded(1.15, 1.0)
        if last is None or not extent.overlaps(last):
            kept.append(size)
            last = extent
    ax.xaxis.set_major_locator(FixedLocator(kept))


def plot(rows: list[dict], path) -> None:
    """Per domain (columns): held-out log likelihood (the true rules' dashed) and TV distance
    (rows) against exploration actions, mean over runs with 95% bands clipped to range; the
    layout keeps the wrapped title and the labels inside the figure."""
    import textwrap

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(dict.fromkeys(r["domain"] for r in rows))
    width = max(4.4, 3.6 * len(names))
    fig, axes = plt.subplots(2, len(names), figsize=(width, 6.8), squeeze=False,
                             layout="constrained")
    for c, name in enumerate(names):
        mine = [r for r in rows if r["domain"] == name]
        for r_, metric in enumerate(METRICS):
            ax = axes[r_][c]
            for strategy, curve in sorted(curves(mine, metric).items()):
                colour = COLOURS.get(strategy)
                ax.plot(curve.steps, curve.mean, "o-", color=colour, label=strategy, ms=3)
                ax.fill_between(curve.steps, curve.low, curve.high, color=colour, alpha=0.2)
            if metric.name == "loglik":
                true = {r.get("run", 0): float(r["loglik_true"]) for r in mine}
                ax.axhline(np.mean(list(true.values())), color="k", ls="--", lw=0.8,
                           label="true rules (mean over runs)")
                ax.set_title(name, fontsize=10)
            ax.set_xscale("log")
            ax.set_xlabel("exploration actions")
            ax.grid(alpha=0.3)
        axes[0][c].legend(fontsize=7)
    for r_, metric in enumerate(METRICS):
        axes[r_][0].set_ylabel(textwrap.fill(metric.label, 36), fontsize=9)
    # about 0.6 of the font size per character: the title wrapped to the figure's width
    fig.suptitle(textwrap.fill(TITLE, int(width * 72 / (0.6 * 11))), fontsize=11)
    fig.canvas.draw()  # the layout, which the labels' extents need
    for c, name in enumerate(names):
        sizes = sorted({int(r["query"]) for r in rows if r["domain"] == name})
        for ax in axes[:, c]:
            _plain_log_ticks(ax, sizes)
    fig.savefig(path, dpi=110)
    plt.close(fig)


@dataclass(frozen=True)
class ExploreRulesExperiment(Configured):
    """Every domain and exploration in each run; then the curves and the least N at which
    rex reaches random's quality at random's largest N (the target: at :data:`TARGET_RANDOM`
    with at most :data:`TARGET_REX`)."""

    config: ExploreRulesConfig
    name: str = "explore-rules"

    def run(self, index: int, seed: np.random.SeedSequence) -> RunOutput:
        return run(self.config, index, seed)

    def finish(self, results: Results, out: Path) -> Summary:
        rows = results.rows
        write_csv(rows, out / "results.csv")
        plot(rows, out / "exploration.png")
        summary = {"config": to_dict(self.config), "runs": results.runs, "seed": results.seed,
                   "domains": summarize(rows, self.config)}
        lines = [f"wrote {out}/results.csv, exploration.png and summary.json; "
                 f"{results.describe()}"]
        for name, entry in summary["domains"].items():
            for strategy in self.config.exploration:
                cells = ", ".join(f"N={n}: {c['loglik']['mean']:.3f}"
                                  for n, c in entry[strategy].items())
                lines.append(f"  {name:12s} {strategy:6s} held-out log likelihood {cells}")
            for metric, t in entry.get("target", {}).items():
                lines.append(f"  {name:12s} {target_line(metric, t, self.config.rex_sizes)}")
        return Summary(summary, lines)
