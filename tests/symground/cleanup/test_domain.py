"""The cleanup's domain: actions as primitives, and colour literals counted."""

import numpy as np
import pytest

from nidrules import parse_rules
from symground.cleanup.domain import execute, signature
from symground.cleanup.perception import Perception
from tests.cleanup_cases import KNOWN
from worlds.cleanup import BLUE_TRAY
from worlds.hand import ManipulationWorld


def test_execute_maps_actions_to_primitives():
    from nidrules import Action

    with ManipulationWorld(np.random.default_rng(0)) as world:
        world.build(KNOWN)
        assert execute(world, Action("puton", (BLUE_TRAY,))).primitive == "openHandOver"
        assert execute(world, Action("grab", ("o2",))).primitive == "closeHandAround"
        with pytest.raises(ValueError, match="no action drop"):
            execute(world, Action("drop", ("o2",)))


def test_colour_literals_are_counted_and_only_object_colours_the_perception_gives_count():
    """Catches a count that misses colours in references, and an object-colour share that
    counts the trays' colours when the robot's state gives movable objects none (mutant:
    ``object_colours`` always every colour) or ignores them when it does (always none)."""
    from symground.cleanup.domain import colour_literals

    rules = parse_rules("""
rule grab(X): {Y: blue(Y), tray(Y)}
    not orange(X), inhandNil()
  -> 1: inhand(X), not inside(X, Y)

rule puton(X): {Y: inhand(Y)}, {Z: blue(Z)}
    inside(X, Z)
  -> 1: inside(Y, Z), not inhand(Y)

rule puton(X): {Y: inhand(Y)}
    tray(X)
  -> 1: inside(Y, X), not inhand(Y)
""", signature=signature())
    assert [colour_literals(r) for r in rules.rules] == [2, 1, 0]
    assert [colour_literals(r, {"orange"}) for r in rules.rules] == [1, 0, 0]
    trays, everyone = Perception(colours="trays"), Perception(colours="all")
    assert [colour_literals(r, trays.object_colours) for r in rules.rules] == [0, 0, 0]
    assert [colour_literals(r, everyone.object_colours) for r in rules.rules] == [2, 1, 0]
