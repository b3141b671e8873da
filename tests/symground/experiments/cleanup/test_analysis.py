"""Summaries and paired comparisons of the cleanup's runs."""

from pathlib import Path

from cliargs.settings import replaced
from symground.experiments.cleanup import analysis, report
from tests.cleanup_cases import TINY, run


def test_a_run_planning_from_probabilities_only_is_summarised_and_reported():
    """Catches comparisons and reports that read the return from the state whatever starts
    were run (a KeyError after every run was computed)."""
    config = replaced(TINY, {"symbol.grounding": ("active", "passive"),
                             "start": ("probabilities",), "pictures": False})
    rows = run(config, seed=3).rows
    rows = [dict(r, run=0) for r in rows]
    comparison = analysis.comparisons(rows, config)["active - passive"]["Q=3"]
    assert set(comparison) == {"final_rate", "final_class_mean_rate", "mean_rate",
                               "return_probabilities"}
    summary = {"config": config, "conditions": analysis.summarize(rows, config),
               "comparisons": analysis.comparisons(rows, config)}
    text = "\n".join(report.report_lines(summary, config, [], Path("out"), "1 run in 1.0 s"))
    assert "return from the probabilities" in text and "return from the state" not in text


def test_the_groundings_are_compared_within_each_exploration():
    """Catches comparisons that look for random exploration's conditions only: with
    --exploration rex alone every comparison was n/a."""
    config = replaced(TINY, {"symbol.grounding": ("active", "passive"),
                             "experience.exploration": ("rex",), "start": ("state",),
                             "pictures": False})
    rows = [dict(r, run=k) for k in (0, 1) for r in run(config, seed=5 + k).rows]
    compared = analysis.comparisons(rows, config)
    assert list(compared) == ["active - passive (rex)"]
    assert all(d["mean"] is not None for d in compared["active - passive (rex)"]["Q=3"].values())
    both = replaced(config, {"experience.exploration": ("random", "rex")})
    assert set(analysis.comparisons([], both)) == {"active - passive",
                                                   "active - passive (rex)"}
