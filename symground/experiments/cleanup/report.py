"""What the cleanup writes and says: its tables, plots and pictures, and what each stage did,
condition by condition, for a person to read."""

from __future__ import annotations

import shutil
from pathlib import Path

from cliargs import plural

from ...results import write_csv
from .analysis import FIRST_ANSWERS, tables
from .config import CleanupConfig
from .plots import plot_grounding, plot_reward


def write_results(rows: list[dict], config: CleanupConfig, out: Path,
                  run_files: dict[str, Path]) -> list[str]:
    """The tables as CSV, the two plots, and the episode pictures among ``run_files`` (run
    0's); the names written."""
    parts = tables(rows)
    written = []
    for name, table in (("results.csv", parts["steps"]), ("grounding.csv", parts["grounding"]),
                        ("runs.csv", parts["runs"])):
        if table:
            write_csv(table, out / name)
            written.append(name)
    plot_reward(rows, config, out / "reward.png")
    written.append("reward.png")
    if parts["grounding"]:
        plot_grounding(rows, config, out / "grounding.png")
        written.append("grounding.png")
    pictures = {name: path for name, path in run_files.items()
                if Path(name).stem == "episode" and len(Path(name).parts) == 2}
    if pictures:
        (out / "episodes").mkdir(exist_ok=True)
        for name, path in sorted(pictures.items()):
            shutil.copyfile(path, out / "episodes" / f"{Path(name).parent}{path.suffix}")
        written.append("episodes/")
    return written


def ci(entry: dict, digits: int = 2) -> str:
    """A mean with its interval, "0.72 [0.65, 0.79]" ("n/a" without runs)."""
    if entry["mean"] is None:
        return "n/a"
    return f"{entry['mean']:.{digits}f} [{entry['low']:.{digits}f}, {entry['high']:.{digits}f}]"


def mean(entry: dict, form: str = ".2f") -> str:
    """A mean alone ("n/a" without runs)."""
    return "n/a" if entry["mean"] is None else format(entry["mean"], form)


def report_lines(summary: dict, config: CleanupConfig, written: list[str], out: Path,
                 runs: str) -> list[str]:
    """What each stage did, condition by condition, for a person to read (``runs``: how many
    runs, and what computing them took)."""
    conds = summary["conditions"]
    width = max(len(n) for n in conds)
    lines = [f"cleanup: {runs}, each of {plural(len(conds), 'condition')} with "
             f"{plural(config.objects, 'object')}; wrote {out}/: " + ", ".join(written)]
    lines += _stage_one_lines(conds, config, width)
    lines += _stage_two_lines(conds, config, width)
    lines += _stage_three_lines(conds, config, width)
    if summary.get("exploration_comparisons"):
        lines.append("exploration against random primitives, paired over runs (mean [95% "
                     "interval]):")
        for pair, d in summary["exploration_comparisons"].items():
            returns = ", ".join(f"return from the {s} {ci(d['return_' + s])}"
                                for s in config.start)
            lines.append(f"  {pair}: held-out log likelihood {ci(d['heldout_loglik'], 3)}, "
                         f"{returns}")
    if summary.get("ablations"):
        lines += _ablation_lines(summary["ablations"])
    if summary.get("comparisons"):
        lines += _comparison_lines(summary["comparisons"], config)
    return lines


def _stage_one_lines(conds: dict, config: CleanupConfig, width: int) -> list[str]:
    lines = ["stage 1, grounding inside(X, T): classification rate on "
             f"{plural(config.symbol.test, 'held-out scene')} (mean [95% interval] over runs; "
             f"its first questions: the first {FIRST_ANSWERS})"]
    for n, c in conds.items():
        built = ""
        if "built_offset" in c:
            built = (f"  (built: objects {mean(c['built_offset'], '.3f')} m from where "
                     f"asked, {mean(c['label_changed'], '.1%')} of answers changed)")
        first = ""
        if "first_answers_positive" in c:
            first = f"  (yes to {mean(c['first_answers_positive'], '.0%')} of its first questions)"
        if n == "taught":
            answers = config.symbol.taught_symbol["answers"]
            first = (f"  (taught: {plural(answers, 'answer')} in "
                     f"{Path(config.symbol.taught).resolve()})")
        lines.append(f"  {n:{width}s}  {ci(c['inside_rate'])}{first}{built}")
    return lines


def _stage_two_lines(conds: dict, config: CleanupConfig, width: int) -> list[str]:
    grasp = mean(next(iter(conds.values()))["grasp_success"], ".0%")
    experience = config.experience

    def shape(exploration: str) -> str:
        budget = experience.budget(exploration)
        episodes, scenes = experience.shape(budget)
        return (f"{exploration} {plural(budget, 'primitive')} in "
                f"{plural(episodes, 'episode')} from {plural(scenes, 'scene')}")

    explorations = " or ".join(shape(e) for e in experience.exploration)
    rex_alpha = (f", rex's own while it explores {experience.rex_alpha:g}"
                 if "rex" in experience.exploration else "")
    lines = [f"stage 2, {explorations} in pybullet (grasps with an empty hand succeeded: "
             f"{grasp}), perceived through each stage-1 symbol; NID "
             f"rules learned from the perceived transitions (alpha "
             f"{config.learner.alpha:g}{rex_alpha}; rules testing a colour: any, one that "
             "movable objects carry)"]
    for n, c in conds.items():
        infinite = (f", {plural(c['heldout_loglik_infinite'], 'run')} -inf"
                    if c["heldout_loglik_infinite"] else "")
        lines.append(f"  {n:{width}s}  inside perceived right {mean(c['perception_rate'])}, "
                     f"{mean(c['rules'], '.1f')} rules (colour {mean(c['colour_rules'], '.0%')}"
                     f", an object's {mean(c['object_colour_rules'], '.0%')}), held-out "
                     f"log likelihood {ci(c['heldout_loglik'])} per transition{infinite}")
    return lines


def _stage_three_lines(conds: dict, config: CleanupConfig, width: int) -> list[str]:
    lines = [f"stage 3, PRADA with each stage-2 rule set from the perceived state, "
             f"{plural(config.steps, 'primitive')}; reward from the oracle in the physical "
             f"scene (return: sum of discount^(t-1) x tidy objects)"]
    for s in config.start:
        lines.append(f"  planning from the {'thresholded state' if s == 'state' else s}:")
        lines += [f"    {n:{width}s}  return {ci(c['return_' + s])}, tidy at the end "
                  f"{mean(c['tidy_' + s])} of {config.objects}" for n, c in conds.items()]
    return lines


def _comparison_lines(comparisons: dict, config: CleanupConfig) -> list[str]:
    lines = ["paired differences over runs (mean [95% interval]; an interval without 0 is a "
             "difference the runs show):"]
    for pair, budgets in comparisons.items():
        for q, d in budgets.items():
            returns = ", ".join(f"return from the {s} {ci(d['return_' + s])}"
                                for s in config.start)
            lines.append(f"  {pair} at {q}: rate after the last question "
                         f"{ci(d['final_rate'], 3)} (mean of the two classes' rates "
                         f"{ci(d['final_class_mean_rate'], 3)}), mean rate over the questions "
                         f"{ci(d['mean_rate'], 3)}, {returns}")
    return lines


ABLATION_WORDS = {"oracle-rules": "with rules learned from the oracle's percepts",
                  "oracle-state": "planning from the oracle's state"}


def _ablation_lines(ablations: dict) -> list[str]:
    """Per condition: the oracle's return minus its own, and what each ablation gains of it."""
    lines = ["ablations, what each stage costs of the oracle's return (paired over runs, mean "
             "[95% interval]; the share of the gap each one closes):"]
    for name, by_start in ablations.items():
        for start, entry in by_start.items():
            parts = [f"oracle - it {ci(entry['gap'])}"]
            for ablation, d in entry.items():
                if ablation == "gap":
                    continue
                share = ("" if d["share_of_gap"] is None
                         else f" ({d['share_of_gap']:.0%} of the gap)")
                parts.append(f"{ABLATION_WORDS[ablation]} {ci(d['gained'])}{share}")
            lines.append(f"  {name}, from the {start}: " + "; ".join(parts))
    return lines
