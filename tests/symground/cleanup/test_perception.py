"""The cleanup's perception: what the robot sees of a scene, through the oracle or through a
learned symbol only."""

import pytest

from nidrules import Atom
from symground.cleanup.domain import goal_literals, signature
from symground.cleanup.perception import Perception
from symground.cleanup.stages import LabelledPool
from symground.grounding import GroundedSymbol
from tests.cleanup_cases import KNOWN, Constant
from worlds.cleanup import BLUE_TRAY, RED_TRAY, CleanupParams, cleanup_pool
from worlds.sampler import ProposalParams


def test_perceiving_a_known_scene():
    percept = Perception.oracle(colours="all")(KNOWN, held="o2")
    expected = {Atom("ball", ("o1",)), Atom("green", ("o1",)), Atom("box", ("o2",)),
                Atom("blue", ("o2",)), Atom("tray", (BLUE_TRAY,)), Atom("blue", (BLUE_TRAY,)),
                Atom("tray", (RED_TRAY,)), Atom("red", (RED_TRAY,)), Atom("inhand", ("o2",)),
                Atom("inside", ("o1", BLUE_TRAY))}
    assert percept.state.atoms == expected
    assert percept.state.objects == {"o1", "o2", BLUE_TRAY, RED_TRAY}
    assert percept.probabilities[Atom("inside", ("o2", RED_TRAY))] == 0.0
    # with the trays' colours only: the objects' colours are gone, the trays' stay
    trays_only = Perception.oracle(colours="trays")(KNOWN, held="o2").state.atoms
    assert trays_only == expected - {Atom("green", ("o1",)), Atom("blue", ("o2",))}
    with pytest.raises(ValueError, match="unknown colours 'some'"):
        Perception.oracle(colours="some")
    # every perceived predicate is one of the vocabulary's
    sig = signature()
    assert all(sig.symbol(a.predicate) is not None for a in percept.probabilities)
    # the goal: the ball in the blue tray, the blue box in the red one (colour is no hint)
    assert {str(lit) for lit in goal_literals(KNOWN)} == {f"inside(o1, {BLUE_TRAY})",
                                                          f"inside(o2, {RED_TRAY})"}


def test_perception_reads_inside_from_the_learned_symbol_only():
    # catches a perception that falls back on the oracle's inside when given a symbol
    pool = LabelledPool.of(cleanup_pool(20, 3, CleanupParams(objects=2),
                                        ProposalParams(p_in_tray=0.5)))
    symbol = GroundedSymbol.for_pool("inside", pool.samples.X).fit(
        pool.samples.X[:6], 1 - pool.labels[:6])  # taught the opposite of the truth
    learned = Perception(symbol)(KNOWN, held=None)
    wanted = {Atom("inside", g): p for g, p in symbol.probabilities(KNOWN).items()}
    assert {a: p for a, p in learned.probabilities.items() if a.predicate == "inside"} == wanted
    assert learned.state.atoms - {a for a in learned.state.atoms if a.predicate == "inside"} \
        == Perception.oracle()(KNOWN, None).state.atoms - {Atom("inside", ("o1", BLUE_TRAY))}
    # thresholding: everything inside at p = 0.9, nothing at p = 0.1
    sure = Perception(Constant(0.9))(KNOWN, None)
    assert sum(a.predicate == "inside" for a in sure.state.atoms) == 4
    unsure = Perception(Constant(0.1))(KNOWN, None).state
    assert not any(a.predicate == "inside" for a in unsure.atoms)
