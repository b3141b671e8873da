"""The cleanup's results, held: one small run of every kind of condition (active, passive and
the oracle's grounding; random and REX exploration; planning from the state and from the
probabilities) must give exactly the rows and the rule and symbol files that the reference
(``tests/data/cleanup_reference.json``) records, every value but the timings.

The reference was made by the code before the application layer was restructured (commit
5b4ab47, with that version's flat configuration); a change that is meant to change the
cleanup's results rewrites it on purpose (``python -m
tests.symground.experiments.cleanup.test_results``) and says so in its commit."""

import json
import math
import sys
from pathlib import Path

import numpy as np

from cliargs.settings import replaced
from symground.experiments.cleanup import CleanupConfig, CleanupExperiment

REFERENCE = Path(__file__).parents[3] / "data" / "cleanup_reference.json"
CONFIG = replaced(CleanupConfig(), {
    "symbol.grounding": ("active", "passive", "oracle"), "symbol.questions": (3,),
    "symbol.features": "objects-pairs",  # the reference's: the default before mirrored-pairs
    "symbol.pool": 12, "symbol.test": 6, "experience.explore": 12, "experience.episode": 4,
    "experience.heldout": 6, "experience.exploration": ("random", "rex"),
    "experience.rex.relearn_every": 4, "steps": 3, "objects": 2,
    "start": ("state", "probabilities"), "planner.samples": 40, "planner.horizon": 3,
    "pictures": False})


def results() -> dict:
    """Run 0 of :data:`CONFIG` with seed 7: its rows without timings and its text files."""
    out = CleanupExperiment(CONFIG).run(0, np.random.SeedSequence(7))
    rows = [{k: v for k, v in r.items() if not k.endswith("seconds")} for r in out.rows]
    files = {k: v for k, v in sorted(out.files.items()) if isinstance(v, str)}
    return json.loads(json.dumps({"rows": rows, "files": files}))


def _same(a, b) -> bool:
    if isinstance(a, float) and isinstance(b, float):
        return a == b or (math.isnan(a) and math.isnan(b))
    return a == b


def test_the_cleanup_gives_the_reference_results():
    """Catches any change to what a cleanup run computes (a seed spent in another order, a
    setting read from the wrong section, a default that moved, a stage fed another stage's
    output), on every kind of condition at once."""
    expected = json.loads(REFERENCE.read_text())
    got = results()
    assert got["files"] == expected["files"]
    assert len(got["rows"]) == len(expected["rows"])
    for row, want in zip(got["rows"], expected["rows"], strict=True):
        assert row.keys() == want.keys(), (row, want)
        wrong = {k: (row[k], want[k]) for k in row if not _same(row[k], want[k])}
        assert not wrong, (want.get("condition"), want.get("table"), wrong)


if __name__ == "__main__":  # rewrite the reference on purpose
    REFERENCE.write_text(json.dumps(results(), indent=1, sort_keys=True))
    sys.exit(0)
