"""What the cleanup's tests share: a known scene of a ball, a box and the two trays (and the
same objects scattered), rules written for it, a stand-in symbol that says ``inside`` with one
probability everywhere, and the tiny configuration of a run."""

import numpy as np

from cliargs.settings import replaced
from symground.experiments import cleanup
from worlds import ObjectSpec, Pose, Scene
from worlds.cleanup import BLUE, BLUE_TRAY, RED, RED_TRAY
from worlds.sampler import PALETTE

BALL = ObjectSpec("o1", "ball", (0.05,) * 3, PALETTE[2], 0.05)  # green
BOX = ObjectSpec("o2", "box", (0.05,) * 3, BLUE, 0.1)  # a blue box belongs in the red tray
TRAYS = (ObjectSpec(BLUE_TRAY, "tray", (0.2, 0.2, 0.05), BLUE, 0.0),
         ObjectSpec(RED_TRAY, "tray", (0.2, 0.2, 0.05), RED, 0.0))
KNOWN = Scene((BALL, BOX) + TRAYS, (Pose((-0.2, 0.0, 0.036)), Pose((0.0, 0.3, 0.026)),
                                    Pose((-0.2, 0.0, 0.025)), Pose((0.2, 0.0, 0.025))))

KNOWN_SCATTERED = Scene(KNOWN.objects, (Pose((-0.25, 0.3, 0.026)), Pose((0.25, 0.3, 0.026)))
                        + KNOWN.poses[2:])
RULES = """
rule grab(X)
    inhandNil(), not tray(X)
  -> 1: inhand(X)

rule puton(T): {X: inhand(X)}
    tray(T)
  -> 1: inside(X, T), not inhand(X)
"""

TINY = replaced(cleanup.CleanupConfig(), {
    "symbol.questions": (3,), "symbol.pool": 12, "symbol.test": 6, "experience.explore": 12,
    "symbol.features": "objects-pairs",  # symbols that still misperceive at three questions
    "experience.episode": 6, "experience.heldout": 6, "steps": 3, "objects": 2,
    "start": ("state", "probabilities"), "planner.samples": 60, "planner.horizon": 3})


def run(config, seed=11):
    """Run 0 of the cleanup with ``config`` and this seed."""
    return cleanup.CleanupExperiment(config).run(0, np.random.SeedSequence(seed))


class Constant:
    """A stand-in symbol that says ``inside`` with one probability everywhere."""

    def __init__(self, p):
        self.p = p

    def probabilities(self, scene):
        return {(o.name, t.name): self.p for o in scene.objects if not o.static
                for t in scene.objects if t.kind == "tray"}


def timeless(rows):
    """The rows without their timings (the columns that end in ``seconds``)."""
    return [{k: v for k, v in r.items() if not k.endswith("seconds")} for r in rows]
