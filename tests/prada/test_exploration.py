"""REX (prada.exploration): the counts, direct and planned exploration, balanced wandering,
relearning."""

import numpy as np
import pytest

from nidrules import Action, Atom, State, Transition, parse_document
from prada.exploration import (
    ContextCounts,
    RandomExplorer,
    Rex,
    RexSettings,
    UnknownContextReward,
    explore_rules_world,
)
from prada.ground import GroundModel
from tests.prada_problems import CORRIDOR, PLACES, at


@pytest.fixture(scope="module")
def corridor():
    return parse_document(CORRIDOR, "<corridor>").rules


def step(rules, place: str, action: Action) -> Transition:
    state = at(place)
    return Transition(state, action, rules.sample(state, action, np.random.default_rng(0)))


def move(a: str, b: str) -> Action:
    return Action("move", (a, b))


def press(a: str) -> Action:
    return Action("press", (a,))


def test_counts_match_a_hand_computed_case(corridor):
    """Counts by the covering rule and argument context, the default rule's by the action's name
    (and argument context once the action surprised it), against hand-computed ones.
    Catches: a count by the covering rule alone (move(p3, p4) before the button was never
    tried: 0, not the move rule's 3), an enumerative count of the exact (s, a) (move(p1, p2)
    in the middle of the corridor was seen at p1 and, in the same context, at p2: 2, not 1),
    the default rule counted by every argument context (move(p1, p3) is a default move like
    move(p0, p2): 1, not 0), the default rule's pairs pooled over action names (1 move, not
    the 3 default experiences), no split after the default rule was surprised (press(p0) lit
    the lamp once: press(p0) counts 1, not the 2 default presses), and the split only in the
    surprising context (press(p3) in the middle is counted with press(p1): 1, not 2)."""
    lit = State(at("p0").atoms | {Atom("lit", ("p0",))})
    experience = [step(corridor, "p0", move("p0", "p1")), step(corridor, "p1", move("p1", "p2")),
                  step(corridor, "p2", move("p2", "p3")), step(corridor, "p0", move("p0", "p2")),
                  step(corridor, "p1", press("p1")), step(corridor, "p4", press("p4")),
                  Transition(at("p0"), press("p0"), lit)]  # something no rule explains
    counts = ContextCounts(corridor, experience)
    assert counts.count(at("p3"), move("p3", "p4")) == 0  # the move rule, before the button
    assert counts.count(at("p1"), move("p1", "p2")) == 2  # ... in the middle (p1 and p2)
    assert counts.count(at("p1"), move("p1", "p3")) == 1  # default moves: move(p0, p2)
    assert counts.count(at("p3"), press("p3")) == 1  # press surprised: by context, as p1's
    assert counts.count(at("p0"), press("p0")) == 1  # ... as the one that lit the lamp
    assert counts.count(at("p4"), press("p4")) == 1  # the press rule
    assert counts.unknown_rules(2) == [1]  # the move rule's 3 experiences, the press rule's 1
    np.testing.assert_array_equal(
        counts.counts(at("p4"), [move("p3", "p4"), press("p4")]), [1, 1])


def test_without_pooling_the_default_rule_counts_by_argument_context(corridor):
    """``pool=False`` counts the default rule's pairs by argument context, surprised or not
    (glibdoors' ``pick(key)``, which changes nothing until tried where the key lies). Catches:
    the option ignored (move(p1, p3) would count the default move(p0, p2): 1, not 0; press(p0)
    at the corridor's end the two idle presses in its middle: 2, not 0), and the rules' pairs
    counted otherwise (the move rule's middle context still counts 2)."""
    idle = [Transition(at("p1"), press("p1"), at("p1")), Transition(at("p3"), press("p3"),
                                                                    at("p3"))]
    experience = [step(corridor, "p0", move("p0", "p2")), step(corridor, "p1", move("p1", "p2")),
                  step(corridor, "p2", move("p2", "p3")), *idle]
    pooled, apart = ContextCounts(corridor, experience), ContextCounts(corridor, experience,
                                                                       pool=False)
    assert pooled.count(at("p1"), move("p1", "p3")) == 1
    assert apart.count(at("p1"), move("p1", "p3")) == 0
    assert pooled.count(at("p0"), press("p0")) == 2
    assert apart.count(at("p0"), press("p0")) == 0  # p0 has no left neighbour: a new context
    assert apart.count(at("p2"), press("p2")) == 2  # the middle, as p1's and p3's presses
    assert apart.count(at("p1"), move("p1", "p2")) == 2
    assert not apart.surprised("press")
    assert RexSettings(pool_default=False) != RexSettings()


def test_the_default_rule_is_surprised_only_beyond_its_noise(corridor):
    """A change the default rule's noise explains does not split the action's default pairs
    by context; changes beyond it do, and at level 1 every change does. With a default rule
    whose noise is 0.5, one press out of two that lit a lamp is likely noise (P(X >= 1) =
    0.75), four of four are not (0.06), at level 0.5. Catches: every change surprising
    whatever the level (press(p3) would count 1, as p1's, not the 2 default presses), the
    rule set's noise ignored (taken as 0: the same), an off-by-one p-value (P(X > 1) = 0.25
    for one of two: surprised), surprise never declared (four of four would leave press(p3)
    at 4, not 0), the tries pooled over action names (four of the eight default experiences
    changed the state: P = 0.64, not surprised), a surprise that more tries changing nothing
    do not withdraw, and level 1 going by a p-value that rounds to 1 (one change in 60)."""
    noisy = parse_document(CORRIDOR + "default\n  -> 0.5: no change\n     0.5: noise\n",
                           "<corridor with a noisy default rule>").rules
    lit = State(at("p0").atoms | {Atom("lit", ("p0",))})
    lit_once = Transition(at("p0"), press("p0"), lit)
    unlit = Transition(at("p1"), press("p1"), at("p1"))  # a press that changed nothing
    once = [lit_once, unlit]
    assert ContextCounts(noisy, once, 0.5).count(at("p3"), press("p3")) == 2  # pooled
    assert ContextCounts(noisy, once, 1.0).count(at("p3"), press("p3")) == 1  # as p1's
    idle_moves = [Transition(at("p0"), move("p0", "p2"), at("p0"))] * 4  # default moves
    counts = ContextCounts(noisy, idle_moves + [lit_once] * 4, 0.5)
    assert counts.surprised("press") and not counts.surprised("move")
    assert counts.count(at("p3"), press("p3")) == 0  # a context of its own
    assert counts.count(at("p0"), press("p0")) == 4
    counts = ContextCounts(noisy, [lit_once], 0.6)  # P(X >= 1) = 0.5 in one try
    assert counts.surprised("press")
    for _ in range(3):
        counts.add(unlit)
    assert not counts.surprised("press")  # one in four: 0.94
    assert ContextCounts(noisy, [lit_once] + [unlit] * 59, 1.0).surprised("press")
    with pytest.raises(ValueError, match="surprise_level"):
        ContextCounts(noisy, once, 0.0)


def fixed(rules):
    """A learner that always returns the given rules (the tests fix what is learned)."""
    return lambda transitions: rules


def test_direct_exploration_takes_the_least_known_action(corridor):
    """In a state with unknown actions REX takes the least known one. Catches: a random
    action among all (press has 25 ground actions' company), the most known of the unknown
    ones (move(p0, p1), count 1, over the presses, count 0), and ignoring the threshold (with
    every press known, only move(p0, p1) is unknown and must be taken every time)."""
    actions = corridor.ground_actions(at("p0"))
    moves = [step(corridor, "p0", move("p0", "p1"))] + [
        step(corridor, "p0", a) for a in actions for _ in range(2)
        if a.name == "move" and a != move("p0", "p1")]
    rex = Rex(corridor.signature, fixed(corridor), RexSettings(zeta=2), moves)
    picks = [rex.choose(at("p0"), actions, np.random.default_rng(s)) for s in range(20)]
    assert {d.kind for d in picks} == {"direct"}
    assert {d.action.name for d in picks} == {"press"}  # count 0 before move(p0, p1)'s 1
    presses = [step(corridor, "p0", a) for a in actions for _ in range(2) if a.name == "press"]
    rex = Rex(corridor.signature, fixed(corridor), RexSettings(zeta=2), moves + presses)
    picks = [rex.choose(at("p0"), actions, np.random.default_rng(s)) for s in range(20)]
    assert {d.action for d in picks} == {move("p0", "p1")}


def known_start(corridor):
    """Experience in which every action everywhere is known (zeta = 2) but the button's
    rule, never seen."""
    return [step(corridor, p, a) for p in PLACES for a in corridor.ground_actions(at(p))
            for _ in range(2) if (p, a) != ("p4", press("p4"))]


def test_planned_exploration_reaches_an_unknown_context(corridor):
    """With every action at p0 known, REX plans with PRADA to the button, whose rule is
    unknown, and presses it; random actions for as many steps rarely get there. Catches:
    planned exploration left out (or replaced by random actions), and an exploration
    reward on the known contexts instead of the unknown ones (the move rule's context holds
    at the start, so no plan beats doing nothing and REX wanders)."""
    reached = {"rex": 0, "random": 0}
    for seed in range(10):
        for name in reached:
            explorer = (Rex(corridor.signature, fixed(corridor),
                            RexSettings(zeta=2, relearn_every=1000, horizon=5, samples=50),
                            known_start(corridor))
                        if name == "rex" else RandomExplorer())
            transitions, decisions = explore_rules_world(
                corridor, [at("p0")], 6, explorer, np.random.default_rng(seed), episode=6)
            reached[name] += any(Atom("lit", ("p4",)) in t.next_state for t in transitions)
            if name == "rex":
                assert decisions[0].kind == "planned"
    assert reached["rex"] >= 9
    assert reached["random"] <= 1


def test_exploration_reward_on_a_known_state_is_the_rules_coverage(corridor):
    """On a known state the expected reward PRADA sees (the ground rules' contexts in the
    network) equals the concrete one: 1 exactly where an unknown rule covers an action.
    Catches: negative context literals read as positive, and the table built from the
    known rules instead of the unknown ones."""
    reward = UnknownContextReward(corridor, (1,))
    model = GroundModel(corridor, PLACES, {}, None)
    for place in PLACES:
        ext = model.complete(model.marginals(at(place))[None, :])
        assert reward.expected(model, ext)[0] == pytest.approx(reward(at(place),
                                                                      corridor.signature))
    assert reward(at("p4"), corridor.signature) == 1.0
    assert reward(at("p2"), corridor.signature) == 0.0


def test_balanced_wandering_takes_the_least_known_action_when_nothing_is_unknown(corridor):
    """With every action known and every rule known (nothing to plan towards), REX takes
    the least known action of the state (E3's balanced wandering): at p2 the one move the
    move rule covers (3 experiences in its context) over the default rule's moves and
    presses (pooled: hundreds). Catches: a uniformly random action in that branch (24 of 25
    actions are the default rule's), and the first action of the list (a default move)."""
    experience = [step(corridor, p, a) for p in PLACES for a in corridor.ground_actions(at(p))
                  for _ in range(3)]
    rex = Rex(corridor.signature, fixed(corridor), RexSettings(zeta=2), experience)
    actions = corridor.ground_actions(at("p2"))
    assert actions[0] != move("p2", "p3")
    picks = [rex.choose(at("p2"), actions, np.random.default_rng(s)) for s in range(20)]
    assert {d.kind for d in picks} == {"wander"}
    assert {d.action for d in picks} == {move("p2", "p3")}


def test_ties_are_broken_at_random(corridor):
    """Among equally known unknown actions REX picks at random with its generator. Catches:
    the first of the least known (every seed would take the same press)."""
    actions = corridor.ground_actions(at("p0"))
    rex = Rex(corridor.signature, fixed(corridor), RexSettings(zeta=2))
    picks = {rex.choose(at("p0"), actions, np.random.default_rng(s)).action for s in range(20)}
    assert len(picks) > 1


def test_experience_between_relearnings_is_counted_and_the_rules_relearned_every_k(corridor):
    """Each observed step counts at once (before the next relearning), and the rules are
    relearned from all experience every K steps. Catches: steps counted only when the rules
    are relearned (REX would repeat the same unknown action until then), and relearning
    every step or never."""
    calls = []

    def learn(transitions):
        calls.append(len(transitions))
        return corridor

    rex = Rex(corridor.signature, learn, RexSettings(zeta=2, relearn_every=3))
    t = step(corridor, "p0", move("p0", "p1"))
    rex.observe(t)
    # no rules yet: the default rule, surprised by the move, counts moves by context
    assert rex.counts.count(at("p0"), move("p0", "p1")) == 1
    assert rex.counts.count(at("p0"), move("p0", "p2")) == 0
    rex.observe(step(corridor, "p0", press("p0")))
    rex.observe(t)
    assert calls == [3]  # relearned once, after the third step, from all three
    assert rex.counts.count(at("p0"), move("p0", "p1")) == 2  # the move rule, its context
    for _ in range(3):
        rex.observe(t)
    assert calls == [3, 6]
    assert rex.counts.count(at("p0"), move("p0", "p1")) == 5


def test_the_exploration_reward_is_the_largest_unknown_context_not_their_sum(corridor):
    """Where two unknown ground rules' contexts hold, the reward is still at most 1 (the
    largest probability, as the concrete reward's "some unknown rule covers some action").
    Catches the contexts summed: a state with two moves on (p1 to p0 and to p2) then earns 2,
    and a belief in which each holds with 0.5 earns 1 instead of 0.5."""
    reward = UnknownContextReward(corridor, (0,))  # the move rule unknown
    forked = State(at("p1").atoms | {Atom("next", ("p1", "p0"))})
    model = GroundModel(corridor, PLACES, {}, None)
    ext = model.complete(model.marginals(forked)[None, :])
    assert reward(forked, corridor.signature) == 1.0
    assert reward.expected(model, ext)[0] == pytest.approx(1.0)
    half = model.marginals(forked).copy()
    half[model.index[Atom("at", ("p1",))]] = 0.5
    assert reward.expected(model, model.complete(half[None, :]))[0] == pytest.approx(0.5)


GRABS = """
predicates: block/1, inhand/1, inhandNil/0
actions: grab/1
rule grab(X)
    block(X)
  -> 1.0: inhand(X), not inhandNil()
"""


def test_the_argument_context_keeps_the_0_ary_atoms():
    """A grab rule tried only with an empty hand is unknown with a full one: the argument
    context holds ``inhandNil()``, which mentions no argument. Catches the 0-ary atoms
    dropped from x(s, a): both hands would then count the empty hand's experience."""
    from prada.exploration import argument_context

    rules = parse_document(GRABS, "<grabs>").rules
    empty = State(frozenset({Atom("block", ("a",)), Atom("block", ("b",)),
                             Atom("inhandNil", ())}))
    full = State(frozenset({Atom("block", ("a",)), Atom("block", ("b",)),
                            Atom("inhand", ("b",))}))
    grab = Action("grab", ("a",))
    assert ("inhandNil", ()) in argument_context(rules.signature, empty, grab)
    assert ("inhandNil", ()) not in argument_context(rules.signature, full, grab)
    counts = ContextCounts(rules, [Transition(empty, grab, rules.sample(
        empty, grab, np.random.default_rng(0)))])
    assert counts.count(empty, grab) == 1
    assert counts.count(full, grab) == 0


PICKUPS = """
predicates: block/1, robot/1, holding/1, handempty/1
actions: pickup/1
rule pickup(X): {Y: robot(Y)}
    block(X)
  -> 1.0: holding(X), not handempty(Y)
"""


def test_the_argument_context_holds_the_atoms_of_the_rule_s_references():
    """pddlgym's robot is a deictic reference: a pickup tried only with the robot's hand
    empty is unknown with it full. Catches the argument context of the action's arguments
    alone (``handempty(robot)`` mentions none: both hands then count the empty hand's
    experience, and REX never tries the other; on glibblocks 4 of 10 runs stayed below 0.5
    success for it)."""
    rules = parse_document(PICKUPS, "<pickups>").rules
    atoms = {Atom("block", ("a",)), Atom("robot", ("r",))}
    empty = State(frozenset(atoms | {Atom("handempty", ("r",))}))
    full = State(frozenset(atoms))
    pickup = Action("pickup", ("a",))
    counts = ContextCounts(rules, [Transition(empty, pickup, rules.sample(
        empty, pickup, np.random.default_rng(0)))])
    assert counts.count(empty, pickup) == 1
    assert counts.count(full, pickup) == 0


DOORS = """
predicates: at/1, keyat/2, unlocked/1, keyfor/2
actions: pick/1
default
  -> 1.0: no change
"""


def test_a_linked_context_sees_where_the_key_lies():
    """glibdoors: ``pick(key)`` works only where the key lies, and the robot's place is no
    argument of it. With ``linked=True`` the context holds the atoms of the place that
    ``keyat(key, place)`` links (``at(place)``: the robot is there), as :data:`LINKED`, so
    a pick there is unknown after picks elsewhere. Catches: the option ignored (the two
    states' contexts equal, the count 1 not 0), linked objects' atoms kept with a wildcard
    (``at(*)``: the robot is somewhere, true in both), the linked objects' own links
    followed (where the other key of k's room lies would appear), and the
    cache of a state's atoms kept for another state (the second count would be the first
    state's)."""
    from prada.exploration import LINKED, argument_context

    rules = parse_document(DOORS, "<doors>").rules
    base = {Atom("keyat", ("k", "l1")), Atom("keyfor", ("k", "r1")),
            Atom("keyfor", ("k2", "r1")), Atom("keyat", ("k2", "l2"))}
    there = State(frozenset(base | {Atom("at", ("l1",))}))
    elsewhere = State(frozenset(base | {Atom("at", ("l2",))}))
    pick = Action("pick", ("k",))
    near = argument_context(rules.signature, there, pick, linked=True)
    assert ("at", (LINKED,)) in near
    assert ("keyfor", (None, LINKED)) in near  # another key opens k's room
    assert ("keyat", (None, None)) not in near  # where that key lies: two links away
    far = argument_context(rules.signature, elsewhere, pick, linked=True)
    assert ("at", (LINKED,)) not in far and ("at", (None,)) not in far
    assert argument_context(rules.signature, there, pick) == \
        argument_context(rules.signature, elsewhere, pick)  # unlinked: alike
    picked = Transition(elsewhere, pick, elsewhere)  # nothing happens away from the key
    counts = ContextCounts(rules, [picked], pool=False, linked=True)
    assert counts.count(elsewhere, pick) == 1
    assert counts.count(there, pick) == 0
    assert ContextCounts(rules, [picked], pool=False).count(there, pick) == 1
