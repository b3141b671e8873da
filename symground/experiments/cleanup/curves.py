"""The cleanup against stage 2's budget: the return and the rules' held-out log likelihood
from several ``symground cleanup`` output folders, one budget (``--explore``) each."""

from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path

import numpy as np

from cliargs import ConfigError, FileError, read_text
from cliargs.settings import from_dict, identity

from ...results import Metric, curves
from .config import CleanupConfig
from .plots import EXPLORATION_LINES
from .report import ci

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
        for line, r in _runs_table(folder / "runs.csv"):
            exploration = r.get("exploration") or "random"
            try:
                row = {"run": int(r["run"]), "exploration": exploration,
                       "strategy": f"{r['condition'].removesuffix(' ' + exploration)} "
                                   f"{exploration}",
                       "query": config.experience.budget(exploration),
                       "return_state": float(r["return_state"]),
                       "heldout_loglik": float(r["heldout_loglik"]),
                       "most": config.most_return()}
            except KeyError as e:
                raise FileError.at(folder / "runs.csv", 1, 1, f"no column {e.args[0]!r}: not "
                                   "the runs table of 'python -m symground cleanup'") from None
            except (ValueError, TypeError):
                raise FileError.at(folder / "runs.csv", line, 1, "expected a run number, a "
                                   "return and a log likelihood (numbers)") from None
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


METRICS = (Metric("return_state", "return (planning from the state)", 0.0, "most"),
           Metric("heldout_loglik", "held-out log likelihood per transition", -math.inf, 0.0))
EXPLORATION_MARKERS = {"random": "o", "rex": "s"}


def folder_warnings(folders: list[Path]) -> list[str]:
    """Warnings for folders that differ in ``--runs`` or ``--grounding``. Merging them is
    right (a run is keyed by its condition, budget, seed and settings), but uneven: a budget's
    point stands on the runs of the folders that hold it, and a grounding has points only at
    the budgets of the folders that ran it; the warning names each value and its folders."""
    values: dict[str, dict[str, list[str]]] = {"--runs": {}, "--grounding": {}}
    for folder in folders:
        summary, config = read_summary(folder)
        values["--runs"].setdefault(str(summary.get("runs")), []).append(str(folder))
        values["--grounding"].setdefault(",".join(config.symbol.grounding), []).append(
            str(folder))
    why = {"--runs": "each budget's point is the mean over the runs its folders hold (the "
                     "table's runs column)",
           "--grounding": "a grounding has points only at the budgets of the folders that "
                          "ran it"}
    return [f"warning: the folders differ in {flag}: "
            + "; ".join(f"{value} in {', '.join(names)}" for value, names in by_value.items())
            + f"; merged anyway: {why[flag]}"
            for flag, by_value in values.items() if len(by_value) > 1]


def series_colours(rows: list[dict]) -> dict[str, str]:
    """Every series (``strategy``: grounding and exploration) its own colour, in the order of
    their names, so that every panel and the table's reader see the same one."""
    names = sorted({r["strategy"] for r in rows})
    palette = [f"C{i}" for i in range(10)] if len(names) <= 10 else _tab20()
    return {name: palette[i % len(palette)] for i, name in enumerate(names)}


def _tab20() -> list:
    """matplotlib's 20 paired colours (for more than 10 series)."""
    from matplotlib import colormaps

    return list(colormaps["tab20"].colors)


def curve_table(rows: list[dict]) -> list[dict]:
    """What the curves draw, one row per series and budget: its runs, and the mean return and
    held-out log likelihood with their 95% intervals (those of the figure)."""
    table: dict[tuple[str, int], dict] = {}
    for metric in METRICS:
        for name, c in curves(rows, metric).items():
            for k, step in enumerate(c.steps):
                row = table.setdefault((name, int(step)), {"series": name,
                                                           "primitives": int(step)})
                key = "return" if metric.name == "return_state" else metric.name
                row.update({key: float(c.mean[k]), f"{key}_low": float(c.low[k]),
                            f"{key}_high": float(c.high[k]),
                            "runs" if key == "return" else f"{key}_runs": int(c.n[k])})
    return [table[k] for k in sorted(table)]


TABLE_COLUMNS = ("series", "primitives", "runs", "return", "return_low", "return_high",
                 "heldout_loglik", "heldout_loglik_low", "heldout_loglik_high",
                 "heldout_loglik_runs")


def write_table(table: list[dict], path: Path) -> None:
    """The table as CSV (a missing value, e.g. a log likelihood no run measured, empty)."""
    with open(path, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=TABLE_COLUMNS)
        writer.writeheader()
        for row in table:
            writer.writerow({k: row.get(k, "") for k in TABLE_COLUMNS})


def table_lines(table: list[dict]) -> list[str]:
    """The table for a person: series, primitives, runs, mean [95% interval] of each (one
    run has no interval)."""
    def cell(row: dict, key: str) -> str:
        if key not in row:
            return "n/a"
        if row["runs" if key == "return" else f"{key}_runs"] < 2:
            return f"{row[key]:.2f} (one run)"
        return ci({"mean": row[key], "low": row[f"{key}_low"], "high": row[f"{key}_high"]})

    width = max([len("series"), *(len(r["series"]) for r in table)])
    lines = [f"{'series':{width}s} primitives runs  return (mean [95% interval])  "
             "held-out log likelihood"]
    for row in table:
        lines.append(f"{row['series']:{width}s} {row['primitives']:10d} {row.get('runs', 0):4d}  "
                     f"{cell(row, 'return'):28s}  {cell(row, 'heldout_loglik')}")
    return lines


def _draw_series(ax, curve, colour: str, exploration: str, label: str):
    """One series in a panel: a line through its budgets' means with markers and its band,
    or at one budget a marker with its interval as an error bar (a band of no width would
    not show); the artist the legend shows."""
    marker = EXPLORATION_MARKERS.get(exploration, "D")
    if len(curve.steps) == 1:
        return ax.errorbar(curve.steps, curve.mean,
                           yerr=[curve.mean - curve.low, curve.high - curve.mean],
                           fmt=marker, color=colour, capsize=4, label=label)
    line, = ax.plot(curve.steps, curve.mean, color=colour, marker=marker, ms=4, label=label,
                    ls=EXPLORATION_LINES.get(exploration, "-"))
    ax.fill_between(curve.steps, curve.low, curve.high, color=colour, alpha=0.2)
    return line


def plot_cleanup_curves(rows: list[dict], path) -> None:
    """The cleanup's return (planning from the state) and the rules' held-out log likelihood
    against stage 2's primitives, per series (grounding and exploration, each its own colour
    in both panels, named in one legend): the mean over runs with 95% bands clipped to the
    possible range (return in [0, its most], log likelihood at most 0)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator

    colours = series_colours(rows)
    exploration = {r["strategy"]: r["exploration"] for r in rows}
    fig, axes = plt.subplots(1, len(METRICS), figsize=(5.2 * len(METRICS) + 2, 4),
                             squeeze=False, layout="constrained")
    handles = {}
    for ax, metric in zip(axes[0], METRICS, strict=True):
        for name, c in sorted(curves(rows, metric).items()):
            handles.setdefault(name, _draw_series(ax, c, colours[name], exploration[name],
                                                  name))
        ax.set_xlabel("exploration primitives of stage 2")
        ax.set_ylabel(metric.label)
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.grid(alpha=0.3)
    names = sorted(handles)
    fig.legend([handles[n] for n in names], names, loc="outside right upper", fontsize=8)
    fig.suptitle("cleanup against exploration primitives (mean, 95% confidence band; one "
                 "budget: its interval)")
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _runs_table(path: Path) -> list[tuple[int, dict]]:
    """The rows of a cleanup's ``runs.csv`` with their line numbers; a file that is no text
    is a :class:`FileError` naming it."""
    reader = csv.DictReader(io.StringIO(read_text(path)))
    return [(reader.line_num, row) for row in reader]
