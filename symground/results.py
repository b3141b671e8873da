"""Experiment results: CSV tables, curves with confidence bands, and their plots."""

from __future__ import annotations

import csv
import math
from collections import defaultdict
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy import stats

FIRST_COLUMNS = ("run", "strategy", "query")


def write_csv(rows: Sequence[dict], path: str | Path) -> None:
    """Rows as CSV; the columns are the union of the rows' keys, run/strategy/query first."""
    keys = sorted({k for row in rows for k in row})
    columns = [k for k in FIRST_COLUMNS if k in keys] + [k for k in keys if k not in FIRST_COLUMNS]
    with open(path, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=columns)
        writer.writeheader()
        for row in rows:
            writer.writerow({k: row.get(k, "") for k in columns})


@dataclass(frozen=True)
class Metric:
    """A measured column, its axis label and its possible range (bands are clipped to it).
    A bound may name a column instead of a number: the rows then say what is possible
    (``high="joints"``: no more correct joints than the environment has), and the widest of
    their values bounds the metric (:meth:`resolved`)."""

    name: str
    label: str
    low: float | str = -math.inf
    high: float | str = math.inf

    def resolved(self, rows: Sequence[dict]) -> Metric:
        """This metric with numeric bounds (a column bound: its extreme over the rows,
        unbounded if no row has it)."""
        def bound(value, pick, unbounded):
            if not isinstance(value, str):
                return value
            found = [float(r[value]) for r in rows if r.get(value) not in (None, "")]
            return pick(found) if found else unbounded

        return Metric(self.name, self.label, bound(self.low, min, -math.inf),
                      bound(self.high, max, math.inf))

    @property
    def difference_bounds(self) -> tuple[float, float]:
        """What a difference of two values can be (numeric bounds: see :meth:`resolved`)."""
        return self.low - self.high, self.high - self.low


RATE = (0.0, 1.0)  # the range of rates and probabilities
NON_NEGATIVE = (0.0, math.inf)  # entropies, errors, counts


@dataclass(frozen=True)
class Curve:
    """Mean of a metric per step with a two-sided confidence interval (Student t), clipped
    to the metric's possible range."""

    steps: np.ndarray
    mean: np.ndarray
    low: np.ndarray
    high: np.ndarray
    n: np.ndarray


def _values_by_run(rows: Sequence[dict], metric: str, group: str, step: str
                   ) -> dict[str, dict[int, dict[int, float]]]:
    """group -> step -> run -> value (missing and NaN values left out)."""
    values: dict[str, dict[int, dict[int, float]]] = defaultdict(lambda: defaultdict(dict))
    for k, row in enumerate(rows):
        v = row.get(metric)
        if v is None or v == "" or (isinstance(v, float) and math.isnan(v)):
            continue
        values[row[group]][int(row[step])][row.get("run", k)] = float(v)
    return values


def curves(rows: Sequence[dict], metric: str | Metric, confidence: float = 0.95,
           group: str = "strategy", step: str = "query", band: str = "ci") -> dict[str, Curve]:
    """Per group, the mean of ``metric`` at every step over runs, with its confidence
    interval (``band="ci"``) or plus and minus one standard deviation of the runs
    (``band="std"``), clipped to the metric's range."""
    m = (metric if isinstance(metric, Metric) else Metric(metric, metric)).resolved(rows)
    out = {}
    for name, by_step in _values_by_run(rows, m.name, group, step).items():
        steps = np.array(sorted(by_step))
        data = [np.array(list(by_step[s].values())) for s in steps]
        mean = np.array([d.mean() for d in data])
        n = np.array([len(d) for d in data])
        if band == "std":
            half = np.array([d.std(ddof=1) if len(d) > 1 else 0.0 for d in data])
        else:
            half = np.array([interval_half_width(d, confidence) for d in data])
        out[name] = Curve(steps, mean, np.clip(mean - half, m.low, m.high),
                          np.clip(mean + half, m.low, m.high), n)
    return out


def interval_half_width(values: np.ndarray, confidence: float = 0.95) -> float:
    """Half the width of the Student-t confidence interval of the mean (0 for one value)."""
    n = len(values)
    if n < 2:
        return 0.0
    return float(stats.t.ppf(0.5 + confidence / 2, n - 1) * np.std(values, ddof=1)
                 / np.sqrt(n))


def mean_interval(values, confidence: float = 0.95,
                  bounds: tuple[float, float] = (-math.inf, math.inf)) -> dict:
    """``{"mean", "low", "high", "n"}`` of the finite values, the interval clipped to
    ``bounds`` (``None``s if there are no values)."""
    v = np.asarray([x for x in values if x is not None and np.isfinite(x)], dtype=float)
    if not len(v):
        return {"mean": None, "low": None, "high": None, "n": 0}
    half = interval_half_width(v, confidence)
    return {"mean": float(v.mean()), "low": float(max(v.mean() - half, bounds[0])),
            "high": float(min(v.mean() + half, bounds[1])), "n": int(len(v))}


def paired_difference(a: dict, b: dict, confidence: float = 0.95,
                      bounds: tuple[float, float] = (-math.inf, math.inf)) -> dict:
    """The mean of a[k] - b[k] over the keys (runs) both have, with its standard error and
    confidence interval clipped to the possible ``bounds`` of a difference;
    ``{"mean": None, ...}`` without common keys."""
    d = np.array([a[k] - b[k] for k in a if k in b], dtype=float)
    d = d[np.isfinite(d)]
    if not len(d):
        return {"mean": None, "se": None, "low": None, "high": None, "n": 0}
    se = float(d.std(ddof=1) / np.sqrt(len(d))) if len(d) > 1 else 0.0
    half = interval_half_width(d, confidence)
    return {"mean": float(d.mean()), "se": se, "low": float(max(d.mean() - half, bounds[0])),
            "high": float(min(d.mean() + half, bounds[1])), "n": int(len(d))}


def verdict(first: str, other: str, diff: dict) -> str:
    """'A higher than B' only where the paired difference exceeds two standard errors;
    differences without spread (every run the same, e.g. a noise-free world) are no
    evidence: "identical runs"."""
    if diff["mean"] is None or diff["n"] < 2:
        return "too few runs to compare"
    if diff["se"] == 0:
        return ("identical runs" if diff["mean"] == 0 else
                "identical runs: every run differs by the same amount, no evidence")
    if abs(diff["mean"]) <= 2 * diff["se"]:
        return "no difference beyond two standard errors"
    return f"{first} {'higher' if diff['mean'] > 0 else 'lower'} than {other}"


def _final_and_area(by_step: dict[int, dict[int, float]]) -> tuple[dict, dict]:
    """Per run: the value at the last step, and the mean over the steps (runs seen at all)."""
    runs = set.intersection(*(set(v) for v in by_step.values()))
    area = {r: float(np.mean([by_step[s][r] for s in by_step])) for r in runs}
    return by_step[max(by_step)], area


def compare(rows: Sequence[dict], metrics: Sequence[Metric], first: str,
            group: str = "strategy", step: str = "query", at: Sequence[int] = ()
            ) -> dict[str, dict]:
    """For every group against ``first``: the paired difference (same runs) of each metric's
    final value, of its mean over the steps (the normalised area under the curve), and of
    its value at each step of ``at``."""
    out: dict[str, dict] = defaultdict(dict)
    for m in (metric.resolved(rows) for metric in metrics):
        values = _values_by_run(rows, m.name, group, step)
        bounds = m.difference_bounds
        if first not in values:
            continue

        base_final, base_area = _final_and_area(values[first])
        for other in values:
            if other == first:
                continue
            final, area = _final_and_area(values[other])
            d_final = paired_difference(base_final, final, bounds=bounds)
            d_area = paired_difference(base_area, area, bounds=bounds)
            out[other][m.name] = {"final_difference": d_final, "area_difference": d_area,
                                  "final": verdict(first, other, d_final),
                                  "area": verdict(first, other, d_area),
                                  "at": {int(t): paired_difference(values[first][t],
                                                                   values[other][t],
                                                                   bounds=bounds)
                                         for t in at if t in values[first]
                                         and t in values[other]}}
    return dict(out)


def plot_curves(rows: Sequence[dict], metrics: Sequence[Metric], path: str | Path,
                title: str, confidence: float = 0.95, xlabel: str = "number of queries",
                band: str = "ci", step: str = "query",
                colours: Mapping[str, str] | None = None) -> None:
    """One panel per metric: the mean per strategy with its band (see :func:`curves`),
    whole-number ticks for the steps; ``colours`` fixes a strategy's colour (matplotlib's
    cycle otherwise)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator

    fig, axes = plt.subplots(1, len(metrics), figsize=(5.2 * len(metrics), 4), squeeze=False)
    for ax, metric in zip(axes[0], metrics, strict=True):
        for name, c in sorted(curves(rows, metric, confidence, step=step, band=band).items()):
            line, = ax.plot(c.steps, c.mean, label=name, color=(colours or {}).get(name))
            ax.fill_between(c.steps, c.low, c.high, color=line.get_color(), alpha=0.2)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(metric.label)
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.grid(alpha=0.3)
    axes[0][0].legend()
    what = "one standard deviation" if band == "std" else f"{confidence:.0%} confidence band"
    fig.suptitle(f"{title} (mean, {what})")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def summarize(rows: Sequence[dict], metrics: Sequence[Metric], confidence: float = 0.95,
              group: str = "strategy", step: str = "query") -> dict:
    """Per strategy and metric: the final mean with its interval (clipped to the metric's
    range) and the mean over all steps (the normalised area under the curve)."""
    summary: dict[str, dict] = defaultdict(dict)
    for metric in metrics:
        for name, c in curves(rows, metric, confidence, group, step).items():
            summary[name][metric.name] = {
                "final": float(c.mean[-1]), "final_low": float(c.low[-1]),
                "final_high": float(c.high[-1]), "mean_over_queries": float(c.mean.mean()),
                "runs": int(c.n[-1]),
            }
    return dict(summary)


CHECKPOINTS = (5, 10, 15, 30)  # steps at which summaries also compare strategies


def strategy_summary(rows: list[dict], metrics: Sequence[Metric],
                     confidence: float = 0.95) -> dict:
    """Every strategy's metrics, and the paired differences of the first-named strategy to
    each other (at the end, over the curve, and at :data:`CHECKPOINTS`)."""
    first = rows[0]["strategy"] if rows else ""
    return {"strategies": summarize(rows, metrics, confidence), "compared_with": first,
            "comparisons": compare(rows, metrics, first, at=CHECKPOINTS)}


def comparison_lines(comparisons: dict, first: str) -> list[str]:
    """One line per rival and metric: the paired difference to the first-named strategy."""
    lines = []
    for other, by_metric in comparisons.items():
        for metric, c in by_metric.items():
            d = c["final_difference"]
            if d["mean"] is None:
                continue
            lines.append(f"  {first} - {other}, {metric}: final {d['mean']:+.3f} "
                         f"(se {d['se']:.3f}; {c['final']}), area "
                         f"{c['area_difference']['mean']:+.3f} "
                         f"(se {c['area_difference']['se']:.3f}; {c['area']})")
    return lines
