"""``python -m symground maxce``: results written and resumed, and the criteria over a binary
belief."""

import csv
import json

import numpy as np

from symground.cli import main
from symground.experiments import maxce


def test_maxce_command_writes_results_and_resumes(tmp_path, capsys):
    out = tmp_path / "out"
    argv = ["maxce", "--task", "classification", "--runs", "2", "--queries", "3",
            "--strategies", "maxce,bed,random", "--pool", "25", "--out", str(out), "--json"]
    assert main(argv) == 0
    summary = json.loads(capsys.readouterr().out)
    assert set(summary["strategies"]) == {"maxce", "bed", "random"}
    assert "accuracy" in summary["strategies"]["maxce"]
    with open(out / "results.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 2 * 3 * 4
    assert (out / "classification.png").stat().st_size > 1000
    before = (out / "runs" / "run_00000.json").stat().st_mtime_ns
    assert main(argv) == 0  # resumes: nothing to recompute
    assert (out / "runs" / "run_00000.json").stat().st_mtime_ns == before


def test_criteria_over_a_binary_belief_show_the_pathologies(tmp_path, capsys):
    info = maxce.criteria_values(0.25, points=399)
    q = info["posterior"]
    at = lambda v: int(np.argmin(np.abs(q - v)))  # noqa: E731
    # cross entropy is least where nothing changed, and grows in both directions
    assert abs(q[np.argmin(info["cross_entropy"])] - 0.25) < 0.01
    # change of entropy: zero at no change and at the flipped belief 0.75, a local maximum
    # at the flat 0.5 (Sec. 3.2's two pathologies)
    change = info["change_of_entropy"]
    assert change[at(0.25)] < 1e-3 and change[at(0.75)] < 1e-3
    assert change[at(0.5)] > change[at(0.4)] and change[at(0.5)] > change[at(0.6)]
    # neg. entropy does not depend on the prior; cross entropy does (Fig. 3.2)
    assert np.allclose(info["neg_entropy_grid"][0], info["neg_entropy_grid"][-1])
    assert not np.allclose(info["cross_entropy_grid"][0], info["cross_entropy_grid"][-1])
    assert main(["maxce", "--task", "criteria", "--out", str(tmp_path)]) == 0
    assert (tmp_path / "criteria.png").stat().st_size > 1000
    with open(tmp_path / "criteria.csv") as fh:
        assert len(list(csv.DictReader(fh))) == 199
