"""What the cleanup's runs show: per condition the stages' measures with 95% intervals over
runs, and the paired differences a reader asks for (active minus passive, built minus asked
as it is, another exploration minus random)."""

from __future__ import annotations

import math

import numpy as np

from ...results import RATE, mean_interval, paired_difference
from .config import CleanupConfig, condition_name

FIRST_ANSWERS = 5  # the summary reports how often these first questions were answered yes


def tables(rows: list[dict]) -> dict[str, list[dict]]:
    """The rows of each table: ``steps`` (stage 3), ``grounding`` (stage 1), ``runs``."""
    out: dict[str, list[dict]] = {"steps": [], "grounding": [], "runs": []}
    for row in rows:
        out[row["table"]].append({k: v for k, v in row.items() if k != "table"})
    return out


def summarize(rows: list[dict], config: CleanupConfig) -> dict:
    """Per condition: the stage-1 rate, stage-2 perception and rules, and per start the
    stage-3 return (sum of the reported rewards) and tidy objects at the end, with 95%
    confidence intervals over runs."""
    parts = tables(rows)
    runs = parts["runs"]
    out = {}
    for condition in config.conditions():
        grounding = condition.grounding
        name = condition.name
        mine = [r for r in runs if r["condition"] == name]
        entry = {key: mean_interval([r[key] for r in mine], bounds=bounds) for key, bounds in (
            ("inside_rate", RATE), ("inside_class_mean_rate", RATE), ("perception_rate", RATE),
            ("rules", (0, math.inf)), ("colour_rules", RATE), ("object_colour_rules", RATE),
            ("heldout_loglik", (-math.inf, 0.0)),
            ("grasp_success", RATE))}
        entry["heldout_loglik_infinite"] = sum(not np.isfinite(r["heldout_loglik"])
                                               for r in mine)
        asked = [r for r in parts["grounding"] if r["condition"] == name and r["question"] > 0]
        if asked:  # how often the teacher said yes to the first five questions, per run
            first: dict[int, list[int]] = {}
            for r in asked:
                if r["question"] <= FIRST_ANSWERS:
                    first.setdefault(r["run"], []).append(r["answer"])
            entry["first_answers_positive"] = mean_interval(
                [np.mean(v) for v in first.values()], bounds=RATE)
        if grounding.endswith("built"):
            for key in ("built_offset", "label_changed", "build_steps"):
                entry[key] = mean_interval([r[key] for r in asked], bounds=(0, math.inf))
        most = config.most_return()
        for start in config.start:
            entry[f"return_{start}"] = mean_interval([r[f"return_{start}"] for r in mine],
                                                     bounds=(0.0, most))
            entry[f"tidy_{start}"] = mean_interval([r[f"tidy_{start}"] for r in mine],
                                                   bounds=(0, config.objects))
        out[name] = entry
    return out


def paired_differences(rows: list[dict], config: CleanupConfig, first: str, second: str,
                       exploration: str = "random") -> dict[str, dict]:
    """Per question budget: the paired difference ``first`` minus ``second`` (same runs, both
    with ``exploration``) of the held-out rate after the last question (and the mean of its
    two classes' rates), of the mean rate over the questions (the area under stage 1's
    learning curve), and of the return from each start of stage 3."""
    parts = tables(rows)
    out = {}
    for q in config.symbol.questions:
        a, b = condition_name(first, q, exploration), condition_name(second, q, exploration)

        def per_run(table: str, key: str, name: str, question: bool = False) -> dict:
            by_run: dict[int, list[float]] = {}
            for r in parts[table]:
                if r["condition"] == name and (not question or r["question"] > 0):
                    by_run.setdefault(r["run"], []).append(r[key])
            return {k: float(np.mean(v)) for k, v in by_run.items()}

        most = config.most_return()
        measures = [("final_rate", "runs", "inside_rate", False, (-1.0, 1.0)),
                    ("final_class_mean_rate", "runs", "inside_class_mean_rate", False,
                     (-1.0, 1.0)),
                    ("mean_rate", "grounding", "rate", True, (-1.0, 1.0))]
        measures += [(f"return_{s}", "runs", f"return_{s}", False, (-most, most))
                     for s in config.start]
        out[f"Q={q}"] = {
            label: paired_difference(per_run(table, key, a, question),
                                     per_run(table, key, b, question), bounds=bounds)
            for label, table, key, question, bounds in measures}
    return out


def comparisons(rows: list[dict], config: CleanupConfig) -> dict[str, dict]:
    """The paired differences a reader asks for, within each exploration of stage 2 (named
    after it but for random's): each active grounding minus passive, and each built
    grounding minus its twin that asks about the pool's scenes as they are."""
    g = config.symbol.grounding
    pairs = [(active, "passive") for active in ("active", "active-local")
             if active in g and "passive" in g]
    pairs += [(f"{kind}-built", kind) for kind in ("active", "passive")
              if kind in g and f"{kind}-built" in g]
    return {f"{first} - {second}" + ("" if e == "random" else f" ({e})"):
            paired_differences(rows, config, first, second, e)
            for e in config.experience.exploration for first, second in pairs}


def exploration_differences(rows: list[dict], config: CleanupConfig) -> dict[str, dict]:
    """Per grounding (and budget) and each exploration other than random: the paired
    difference to random exploration (same runs) of the rules' held-out log likelihood
    and of the return from each start."""
    runs = tables(rows)["runs"]
    if "random" not in config.experience.exploration:
        return {}
    out = {}
    for c in [c for c in config.conditions() if c.exploration != "random"]:
        mine = c.name
        base = condition_name(c.grounding, c.questions)
        entry = {}
        for key, bounds in [("heldout_loglik", (-math.inf, math.inf))] + [
                (f"return_{s}", (-config.most_return(), config.most_return()))
                for s in config.start]:
            a = {r["run"]: r[key] for r in runs if r["condition"] == mine
                 and np.isfinite(r[key])}
            b = {r["run"]: r[key] for r in runs if r["condition"] == base
                 and np.isfinite(r[key])}
            entry[key] = paired_difference(a, b, bounds=bounds)
        out[f"{mine} - {base}"] = entry
    return out


def ablation_shares(rows: list[dict], config: CleanupConfig) -> dict[str, dict]:
    """Per condition with a learned symbol and per start: the oracle's return minus its own
    (the gap; paired over runs), and for each of its ablations the return it gains by taking
    that stage from the oracle (paired) and which share of the gap that is (``None`` where
    the oracle earns no more)."""
    runs = tables(rows)["runs"]
    most = config.most_return()
    out = {}
    for c in config.conditions(ablations=False):
        if c.grounding == "oracle" or not config.ablation:
            continue
        oracle = condition_name("oracle", None, c.exploration)
        entry = {}
        for s in config.start:
            key = f"return_{s}"

            def per_run(name: str, key: str = key) -> dict:
                return {r["run"]: r[key] for r in runs if r["condition"] == name}

            mine = per_run(c.name)
            gap = paired_difference(per_run(oracle), mine, bounds=(-most, most))
            entry[s] = {"gap": gap}
            for a in config.ablation:
                gained = paired_difference(per_run(c._replace(ablation=a).name), mine,
                                           bounds=(-most, most))
                share = (gained["mean"] / gap["mean"] + 0.0 if gap["mean"] and gap["mean"] > 0
                         and gained["mean"] is not None else None)
                entry[s][a] = {"gained": gained, "share_of_gap": share}
        out[c.name] = entry
    return out
