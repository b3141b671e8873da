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
