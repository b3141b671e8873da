"""The cleanup experiment with a symbol a person taught: a session answered wrongly on purpose
changes what stage 2 perceives."""

import numpy as np

from cliargs.settings import replaced
from symground.experiments import cleanup
from symground.experiments.cleanup.analysis import tables
from symground.grounding.session import TeachingSession

TINY = replaced(cleanup.CleanupConfig(), {
    "symbol.questions": (3,), "symbol.pool": 12, "symbol.test": 12, "experience.explore": 12,
    "experience.episode": 6, "experience.heldout": 6, "steps": 2, "objects": 2,
    "start": ("state",), "planner.samples": 40, "planner.horizon": 3, "pictures": False})


def test_wrong_answers_change_what_stage_two_perceives(sessions):
    """Catches a stage 2 that perceives through the oracle (or one fixed symbol) whatever a
    person taught: a session answered wrongly on purpose sees the same exploration worse."""
    right, wrong = sessions
    rows = {}
    for name, folder in (("right", right), ("wrong", wrong)):
        symbol = TeachingSession.open(folder, "inside", None, None, None, None).symbol()
        taught = {"answers": symbol.n_examples, "symbol": symbol.to_dict()}
        config = replaced(TINY, {"symbol.grounding": ("taught",),
                                 "symbol.taught_symbol": taught})
        out = cleanup.CleanupExperiment(config).run(0, np.random.SeedSequence(3))
        rows[name] = tables(out.rows)["runs"][0]
    assert rows["right"]["transitions"] == rows["wrong"]["transitions"] == 12
    assert rows["wrong"]["perception_rate"] < rows["right"]["perception_rate"] - 0.2
    assert rows["wrong"]["inside_rate"] < rows["right"]["inside_rate"]
