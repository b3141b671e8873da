"""``python -m symground explore-rules``."""

import csv

from symground.cli import main
from symground.experiments import exploration


def test_explore_rules_measures_both_explorations_on_the_same_held_out_transitions(
        tmp_path, monkeypatch):
    """``symground explore-rules``: per exploration and budget a row of learned-rule quality
    on the run's held-out random transitions. Catches: rex rows that come from random
    actions (no direct decision), held-out transitions drawn per exploration (the true rules'
    held-out likelihood would differ between them), budgets that are not prefixes of one
    exploration stream (the random rows' shares and explore time would differ per size),
    and REX's options not reaching the explorer (``--rex-surprise-level``,
    ``--rex-relearn-every``)."""
    made = []

    def recording(name, signature, learn, settings):
        made.append((name, settings))
        return make(name, signature, learn, settings)

    make = exploration.make_explorer
    monkeypatch.setattr(exploration, "make_explorer", recording)
    out = tmp_path / "er"
    assert main(["explore-rules", "--domains", "robot", "--random-sizes", "10,30",
                 "--rex-sizes", "10,30", "--heldout", "40", "--rex-relearn-every", "10",
                 "--rex-surprise-level", "0.3", "--runs", "1", "--out", str(out), "--json",
                 "--jobs", "1"]) == 0
    settings = dict(made)["rex"]
    assert (settings.surprise_level, settings.relearn_every) == (0.3, 10)
    with open(out / "results.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert sorted((r["strategy"], r["query"]) for r in rows) == [
        ("random", "10"), ("random", "30"), ("rex", "10"), ("rex", "30")]
    assert len({r["loglik_true"] for r in rows}) == 1
    rex = [r for r in rows if r["strategy"] == "rex"]
    assert all(float(r["share_direct"]) > 0 for r in rex)
    assert len({r["explore_seconds"] for r in rex}) == 1  # one stream, measured at two sizes
    assert (out / "exploration.png").exists()
