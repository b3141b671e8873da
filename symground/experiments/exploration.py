"""Exploration for the rules on symbolic domains (issue 23): rule quality against the number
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

import csv
import json
import math
import time
from pathlib import Path

import numpy as np

from cliargs import ConfigError
from nidrules import learn_rules
from nidrules.evaluation import domain, mean_loglik, sample_transitions, successor_distance
from nidrules.learning import DEFAULT_P_MIN_DEFAULT
from nidrules.rules import DEFAULT_P_MIN
from prada.exploration import (
    DECISIONS,
    DEFAULT_SURPRISE_LEVEL,
    RexSettings,
    explore_rules_world,
    make_explorer,
)
from runner import RunOutput

from ..results import RATE, Metric, curves, mean_interval, plot_curves
from .cleanup import explore_budget, most_return

DEFAULTS = {"domains": ["robot4", "robot4-10", "tableset", "tableset-10", "exploding"],
            "explorations": ["random", "rex"], "sizes": {"random": [50, 100, 200, 400, 1000],
                                                         "rex": [50, 100, 200, 400]},
            "heldout": 500, "zeta": 2.0, "relearn_every": 50, "horizon": 4, "samples": 100,
            "surprise_level": DEFAULT_SURPRISE_LEVEL}
TARGET_RANDOM, TARGET_REX = 1000, 400  # the issue's: rex at <= 400 as good as random at 1000
METRICS = (Metric("loglik", "held-out log likelihood per transition", -math.inf, 0.0),
           Metric("distance", "total-variation distance to the true successors", *RATE))


def run(config: dict, index: int, seed: np.random.SeedSequence) -> RunOutput:
    explore_seed, heldout_seed = seed.spawn(2)
    rows = []
    for spec in config["domains"]:
        dom = domain(spec)
        heldout = sample_transitions(dom, config["heldout"], np.random.default_rng(heldout_seed))
        true_ll = mean_loglik(dom.rules, heldout, DEFAULT_P_MIN, DEFAULT_P_MIN_DEFAULT)
        settings = RexSettings(config["zeta"], config["relearn_every"], config["horizon"],
                               config["samples"], surprise_level=config["surprise_level"])

        def learn(transitions, signature=dom.rules.signature):
            return learn_rules(transitions, signature).rules

        for name in config["explorations"]:
            sizes = config["sizes"][name]
            explorer = make_explorer(name, dom.rules.signature, learn, settings)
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


def summarize(rows: list[dict], config: dict) -> dict:
    """Per domain and exploration and N: the mean held-out log likelihood and TV distance
    with 95% intervals over runs; per domain, whether rex reaches random's mean log
    likelihood at :data:`TARGET_RANDOM` actions with at most :data:`TARGET_REX`, and the
    least N at which it does."""
    out: dict = {}
    for name in dict.fromkeys(r["domain"] for r in rows):
        mine = [r for r in rows if r["domain"] == name]
        entry: dict = {}
        for strategy in config["explorations"]:
            entry[strategy] = {
                str(n): {m.name: mean_interval([r[m.name] for r in mine
                                                if r["strategy"] == strategy and r["query"] == n],
                                               bounds=(m.low, m.high)) for m in METRICS}
                for n in config["sizes"][strategy]}
        if {"rex", "random"} <= set(config["explorations"]):
            entry["target"] = {m.name: _target(entry, config, m.name, m.name == "loglik")
                               for m in METRICS}
        out[name] = entry
    return out


def _target(entry: dict, config: dict, metric: str, higher: bool) -> dict:
    """Random's mean ``metric`` at :data:`TARGET_RANDOM` actions, the least N at which rex's
    mean is as good (``higher``: larger is better), and whether N <= :data:`TARGET_REX`."""
    goal = entry["random"].get(str(TARGET_RANDOM), {}).get(metric, {}).get("mean")
    reached = [n for n in config["sizes"]["rex"] if goal is not None and (
        entry["rex"][str(n)][metric]["mean"] >= goal if higher
        else entry["rex"][str(n)][metric]["mean"] <= goal)]
    return {"random_at_target": goal, "rex_first_n": min(reached) if reached else None,
            "met": bool(reached) and min(reached) <= TARGET_REX}


COLOURS = {"random": "C1", "rex": "C0"}


def plot(rows: list[dict], path) -> None:
    """Per domain (columns): held-out log likelihood (the true rules' dashed) and TV distance
    (rows) against exploration actions, mean over runs with 95% bands clipped to range."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(dict.fromkeys(r["domain"] for r in rows))
    fig, axes = plt.subplots(2, len(names), figsize=(3.6 * len(names), 6.4), squeeze=False)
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
    axes[0][0].set_ylabel(METRICS[0].label)
    axes[1][0].set_ylabel(METRICS[1].label)
    fig.suptitle("learned rules against exploration actions (mean over runs, 95% band)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# config keys that change which conditions a folder holds, not a run's results (conditions
# are paired and independent; a budget is in the row's query)
SAME_RUNS_APART = ("groundings", "questions", "starts", "explorations", "explore", "rex_explore",
                   "pictures")
REX_ONLY = ("zeta", "relearn_every", "rex_horizon", "rex_samples", "surprise_level",
            "rex_alpha")  # settings random exploration does not read


def cleanup_curve_rows(folders: list[Path]) -> list[dict]:
    """The runs tables of several ``symground cleanup`` output folders (one budget of stage 2
    each), one row per run and exploration with its budget (``query``: the primitives it
    explored, ``strategy``: the condition). A run that two folders hold (the same condition,
    budget, seed, run and settings, REX's own ignored for random's runs, e.g. random's 100
    primitives beside rex's 60 and beside rex's 80) counts once; if their results differ,
    the folders do not come from one code version or setting, and a ValueError says so."""
    rows, seen = [], {}
    for folder in folders:
        summary = json.loads((folder / "summary.json").read_text())
        config = summary["config"]
        settings = {e: json.dumps({k: v for k, v in config.items() if k not in SAME_RUNS_APART
                                   and (e != "random" or k not in REX_ONLY)}, sort_keys=True)
                    for e in ("random", "rex")}
        with open(folder / "runs.csv") as fh:
            for r in csv.DictReader(fh):
                exploration = r.get("exploration") or "random"
                row = {"run": int(r["run"]), "exploration": exploration,
                       "strategy": f"{r['condition'].removesuffix(' ' + exploration)} "
                                   f"{exploration}",
                       "query": explore_budget(config, exploration),
                       "return_state": float(r["return_state"]),
                       "heldout_loglik": float(r["heldout_loglik"]),
                       "most": most_return(config)}
                key = (row["strategy"], row["query"], row["run"], summary["seed"],
                       settings["random" if exploration == "random" else "rex"])
                if key in seen:
                    first, other = seen[key]
                    if not np.array_equal([other["return_state"], other["heldout_loglik"]],
                                          [row["return_state"], row["heldout_loglik"]],
                                          equal_nan=True):
                        raise ConfigError(
                            f"{first} and {folder} both hold run {row['run']} of "
                            f"{row['strategy']!r} with {row['query']} primitives (seed "
                            f"{summary['seed']}) but with different results; plot folders "
                            "of one code version, setting and machine")
                    continue
                seen[key] = (folder, row)
                rows.append(row)
    return rows


def plot_cleanup_curves(folders: list[Path], path) -> None:
    """The cleanup's return (planning from the state) and the rules' held-out log likelihood
    against stage 2's primitives, per condition: the mean over runs with 95% bands clipped
    to the possible range (return in [0, its most], log likelihood at most 0)."""
    rows = cleanup_curve_rows(folders)
    metrics = [Metric("return_state", "return (planning from the state)", 0.0, "most"),
               Metric("heldout_loglik", "held-out log likelihood per transition",
                      -math.inf, 0.0)]
    plot_curves(rows, metrics, path, "cleanup against exploration primitives",
                xlabel="exploration primitives of stage 2",
                colours={r["strategy"]: COLOURS.get(r["exploration"]) for r in rows})
