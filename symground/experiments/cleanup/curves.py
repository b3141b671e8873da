"""The cleanup against stage 2's budget: the return and the rules' held-out log likelihood
from several ``symground cleanup`` output folders, one budget (``--explore``) each."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np

from cliargs import ConfigError, FileError, read_text
from cliargs.settings import from_dict, identity

from ...results import Metric, plot_curves
from ..exploration import COLOURS
from .config import CleanupConfig

# settings that change which conditions a folder holds, not a run's results (conditions are
# paired and independent; a budget is in the row's query)
SAME_RUNS_APART = (("symbol", "grounding"), ("symbol", "questions"), ("start",),
                   ("experience", "exploration"), ("experience", "explore"),
                   ("experience", "rex_explore"), ("pictures",))
REX_ONLY = (("experience", "rex"), ("experience", "rex_alpha"))  # what random does not read


def _without(settings: dict, paths) -> dict:
    """``settings`` (nested dicts) without the entries at ``paths``."""
    out = {k: dict(v) if isinstance(v, dict) else v for k, v in settings.items()}
    for *sections, key in paths:
        table = out
        for s in sections:
            table = table[s]
        table.pop(key, None)
    return out


def read_summary(folder: Path) -> tuple[dict, CleanupConfig]:
    """A cleanup folder's summary and the configuration it records; a summary that is no
    JSON, or whose configuration this version does not know, is refused naming it."""
    path = folder / "summary.json"
    try:
        summary = json.loads(read_text(path))
    except json.JSONDecodeError as e:
        raise FileError.at(path, e.lineno, e.colno, f"not JSON: {e.msg}") from None
    if not isinstance(summary, dict) or "config" not in summary or "seed" not in summary:
        raise FileError.at(path, 0, 0, "not the summary of a symground cleanup run")
    config = from_dict(CleanupConfig, summary["config"], str(path))
    if "state" not in config.start:
        raise ConfigError(f"{folder} planned from {', '.join(config.start)} only; the curves "
                          "show the return from the state (--start state)")
    return summary, config


def cleanup_curve_rows(folders: list[Path]) -> list[dict]:
    """The runs tables of several ``symground cleanup`` output folders (one budget of stage 2
    each), one row per run and exploration with its budget (``query``: the primitives it
    explored, ``strategy``: the condition). A run that two folders hold (the same condition,
    budget, seed, run and settings, REX's own ignored for random's runs, e.g. random's 100
    primitives beside rex's 60 and beside rex's 80) counts once; if their results differ,
    the folders do not come from one code version or setting, and a ConfigError says so."""
    rows, seen = [], {}
    for folder in folders:
        summary, config = read_summary(folder)
        seed = summary["seed"]
        apart = _without(identity(config), SAME_RUNS_APART)
        settings = {"random": json.dumps(_without(apart, REX_ONLY), sort_keys=True),
                    "rex": json.dumps(apart, sort_keys=True)}
        with open(folder / "runs.csv") as fh:
            for r in csv.DictReader(fh):
                exploration = r.get("exploration") or "random"
                row = {"run": int(r["run"]), "exploration": exploration,
                       "strategy": f"{r['condition'].removesuffix(' ' + exploration)} "
                                   f"{exploration}",
                       "query": config.experience.budget(exploration),
                       "return_state": float(r["return_state"]),
                       "heldout_loglik": float(r["heldout_loglik"]),
                       "most": config.most_return()}
                key = (row["strategy"], row["query"], row["run"], seed,
                       settings["random" if exploration == "random" else "rex"])
                if key in seen:
                    first, other = seen[key]
                    if not np.array_equal([other["return_state"], other["heldout_loglik"]],
                                          [row["return_state"], row["heldout_loglik"]],
                                          equal_nan=True):
                        raise ConfigError(
                            f"{first} and {folder} both hold run {row['run']} of "
                            f"{row['strategy']!r} with {row['query']} primitives (seed "
                            f"{seed}) but with different results; plot folders of one code "
                            "version, setting and machine")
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
