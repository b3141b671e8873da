"""The summaries' statistics: paired comparisons, and intervals clipped to the bounds the rows
give."""

import numpy as np


def test_a_paired_comparison_without_spread_says_identical_runs():
    """Catches "lower" with se 0.000 from runs that were all the same (a noise-free world)."""
    from symground.results import Metric, compare

    rows = [{"run": r, "strategy": s, "query": q, "x": float(q) + (1.0 if s == "b" else 0.0)}
            for r in range(4) for s in ("a", "b") for q in range(3)]
    c = compare(rows, [Metric("x", "x")], "a")["b"]["x"]
    assert c["final_difference"]["se"] == 0 and c["final_difference"]["mean"] == -1.0
    assert c["final"].startswith("identical runs") and "lower" not in c["final"]
    same = [dict(r, x=float(r["query"])) for r in rows]
    assert compare(same, [Metric("x", "x")], "a")["b"]["x"]["final"] == "identical runs"
    rng = np.random.default_rng(0)  # with spread, a clear difference is named
    noisy = [dict(r, x=r["x"] + 0.01 * float(rng.standard_normal())) for r in rows]
    assert compare(noisy, [Metric("x", "x")], "a")["b"]["x"]["final"] == "a lower than b"


def test_intervals_are_clipped_to_the_bounds_the_rows_give():
    """Catches "35.3 of 6 correct" and entropy bands beyond N log N with few runs."""
    import math

    from symground.results import Metric, compare, curves, summarize

    rng = np.random.default_rng(1)
    rows = [{"run": r, "strategy": s, "query": 0, "correct": float(v), "joints": 6,
             "entropy": float(e), "max_entropy": 6 * math.log(6)}
            for r, (v, e) in enumerate(zip([0, 6, 6], [0.0, 10.0, 10.7], strict=True))
            for s in ("a", "b")]
    rows += [dict(r, strategy="c", correct=float(rng.integers(0, 7))) for r in rows[::2]]
    metrics = [Metric("correct", "correct", 0.0, "joints"),
               Metric("entropy", "entropy", 0.0, "max_entropy")]
    summary = summarize(rows, metrics, confidence=0.99)
    for st in summary.values():
        assert st["correct"]["final_low"] >= 0 and st["correct"]["final_high"] <= 6
        assert st["entropy"]["final_low"] >= 0
        assert st["entropy"]["final_high"] <= 6 * math.log(6) + 1e-12
    unclipped = curves(rows, Metric("correct", "correct"), 0.99)["a"]
    assert unclipped.high[-1] > 6  # the clipping above is what kept it in range
    for by_metric in compare(rows, metrics, "a").values():
        d = by_metric["correct"]["final_difference"]
        assert d["low"] >= -6 and d["high"] <= 6
    # rows without the bound's column: unbounded, not an error
    assert Metric("x", "x", 0.0, "joints").resolved([{"x": 1}]).high == math.inf
