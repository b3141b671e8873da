"""The cleanup's three stages (Sec. 5.6.4): stage 1's questions and answers, stage 2's
experience perceived through each symbol, stage 3's plans from what the robot perceives."""

import numpy as np
import pytest

from nidrules import parse_rules
from symground.cleanup.domain import signature
from symground.cleanup.perception import Perception
from symground.cleanup.stages import (
    LabelledPool,
    PlannerSettings,
    build_query,
    clean_up,
    discounted,
    gather_experience,
    learn_inside,
    perceive,
    perception_rate,
)
from symground.grounding import GroundedSymbol
from tests.cleanup_cases import KNOWN_SCATTERED, RULES, Constant
from worlds.cleanup import BLUE_TRAY, RED_TRAY, CleanupParams, cleanup_pool
from worlds.hand import HandParams, ManipulationWorld
from worlds.sampler import ProposalParams


def test_stage_two_perceives_the_same_physics_through_each_symbol():
    """Every object starts in a tray, so that what a symbol gets right can be counted: a
    symbol that says "inside" everywhere is right where an object is in a tray, one that
    never does everywhere else. Catches a stage 2 that perceives through the oracle whatever
    symbol stage 1 learned, and a perception rate that does not compare the perceived states
    with the oracle's (both would score 1)."""
    starts = cleanup_pool(2, 5, CleanupParams(objects=2), ProposalParams(p_in_tray=1.0))
    with ManipulationWorld(np.random.default_rng(0)) as world:
        episodes = gather_experience(world, [(starts[0], None), (starts[1], "o1")], 5,
                                     np.random.default_rng(1), total=8)
    assert [len(e) for e in episodes] == [5, 3]
    assert episodes[0][0].held is None and episodes[1][0].held == "o1"  # starts in the hand
    for steps in episodes:  # the scenes chain: each step starts where the last one ended
        for a, b in zip(steps, steps[1:], strict=False):
            assert a.next_scene == b.scene and a.next_held == b.held
    truth = perceive(episodes, Perception.oracle())
    always = perceive(episodes, Perception(Constant(0.9)))
    never = perceive(episodes, Perception(Constant(0.1)))
    assert len(truth) == len(always) == len(never) == 8
    assert [t.action for t in truth] == [t.action for t in always]
    assert all(sum(a.predicate == "inside" for a in t.state.atoms) == 4 for t in always)
    assert perception_rate(truth, truth) == 1.0
    # every state counted once (an episode's first, then each step's next), 2 x 2 groundings
    states = [s for episode in (truth[:5], truth[5:])
              for s in [episode[0].state] + [t.next_state for t in episode]]
    groundings = len(states) * 2 * 2
    in_trays = sum(a.predicate == "inside" for s in states for a in s.atoms)
    assert 0 < in_trays < groundings  # objects in trays, and not in both of them
    assert perception_rate(always, truth) == pytest.approx(in_trays / groundings)
    assert perception_rate(never, truth) == pytest.approx(1 - in_trays / groundings)


def test_perceiving_an_episode_follows_its_states():
    """Each perceived transition starts where the one before ended, and the first from the
    episode's first scene. Catches a perception that never advances (every transition from
    the episode's first state), which the learner would read as actions without effects."""
    starts = cleanup_pool(1, 5, CleanupParams(objects=2), ProposalParams(p_in_tray=0.5))
    with ManipulationWorld(np.random.default_rng(0)) as world:
        episodes = gather_experience(world, [(starts[0], None)], 6, np.random.default_rng(2))
    perception = Perception.oracle()
    seen = perceive(episodes, perception)
    steps = episodes[0]
    assert seen[0].state == perception(steps[0].scene, steps[0].held).state
    for step, t in zip(steps, seen, strict=True):
        assert t.state == perception(step.scene, step.held).state
        assert t.next_state == perception(step.next_scene, step.next_held).state
    for a, b in zip(seen, seen[1:], strict=False):
        assert b.state == a.next_state
    assert any(t.state != seen[0].state for t in seen[1:])  # the states did change


def test_the_reward_of_step_t_is_discounted_t_minus_one_times():
    """Catches a return discounted from the first step on (0.95^t instead of 0.95^(t-1)),
    which lowers every condition's return by 5% and the oracle's bound with it."""
    rows = [{"step": 1, "tidy": 1}, {"step": 2, "tidy": 2}, {"step": 3, "tidy": 2}]
    assert discounted(rows, 0.95) == pytest.approx([1.0, 2 * 0.95, 2 * 0.95**2])


def test_stage_three_hands_each_plan_to_the_next_step(monkeypatch):
    """PRADA replans every step from the plan it chose at the step before (its previous
    plan's rest is one of its samples). Catches a stage 3 that never hands the previous plan
    on (every step planning from scratch)."""
    import symground.cleanup.stages as stages

    handed, made = [], []
    real = stages.timed_plan

    def spy(planner, start, reward, rng, previous=None):
        handed.append(previous)
        plan, seconds = real(planner, start, reward, rng, previous)
        made.append(plan)
        return plan, seconds

    monkeypatch.setattr(stages, "timed_plan", spy)
    rules = parse_rules(RULES, signature=signature())
    with ManipulationWorld(np.random.default_rng(0)) as world:
        rows = clean_up(world, KNOWN_SCATTERED, rules, Perception.oracle(), 3,
                        np.random.default_rng(0), planner=PlannerSettings(3, 50))
    assert len(rows) == len(handed) == 3
    assert handed[0] is None
    assert all(h is m for h, m in zip(handed[1:], made, strict=False))


def test_stage_one_counts_its_questions_and_learns_from_the_answers():
    pool = LabelledPool.of(cleanup_pool(20, 7, CleanupParams(objects=2),
                                        ProposalParams(p_in_tray=0.5)))
    test = LabelledPool.of(cleanup_pool(10, 8, CleanupParams(objects=2),
                                        ProposalParams(p_in_tray=0.5)))
    symbol, curve = learn_inside("active", 12, pool, test, np.random.default_rng(0))
    assert symbol.n_examples == 13 and [r["question"] for r in curve] == list(range(13))
    # the answers are the teacher's labels of what was asked: the symbol learned them
    answers = np.array([r["answer"] for r in curve])
    assert answers[0] == 1 and sorted(symbol.model.y.astype(int)) == sorted(answers)
    # one positive example says "inside" everywhere (rate 0.2 here); the answers correct it
    assert curve[0]["rate"] == pytest.approx(test.labels.mean())
    assert curve[-1]["rate"] > curve[0]["rate"] + 0.4
    assert learn_inside("oracle", 6, pool, test, np.random.default_rng(0)) == (None, [])
    with pytest.raises(ValueError, match="unknown grounding"):
        learn_inside("psychic", 3, pool, test, np.random.default_rng(0))


def test_a_built_query_is_labelled_as_built():
    pool = LabelledPool.of(cleanup_pool(6, 9, CleanupParams(objects=2),
                                        ProposalParams(p_in_tray=0.5)))
    with ManipulationWorld(np.random.default_rng(0)) as world:
        queries = [build_query(world, pool, k) for k in range(4)]
        built = LabelledPool.of([world.scene()])  # the last query's scene, as built
    # its label is the oracle's of what was built, and its features are the built ones
    k = built.samples.groundings.index(pool.samples.groundings[3])
    assert queries[-1].label == built.labels[k]
    assert np.allclose(queries[-1].features, built.samples.X[k])
    assert not np.allclose(queries[-1].features, pool.samples.X[3])
    assert all(q.physics_steps > 0 for q in queries)
    # a hand whose every grasp slips leaves the object where the robot put it first (the
    # freest spot of the table): a question about an object in a tray gets the answer "no"
    positive = int(np.flatnonzero(pool.labels == 1)[0])
    with ManipulationWorld(np.random.default_rng(0), HandParams(slip_probability=1.0)) as world:
        failed = build_query(world, pool, positive)
    assert failed.label == 0 and failed.offset > 0.1
    assert np.median([q.offset for q in queries]) < 0.05


def test_stage_three_plans_from_what_the_robot_perceives():
    # catches a stage 3 that perceives through the oracle whatever symbol it is given: a
    # symbol that sees every object inside every tray makes the robot believe it is done
    rules = parse_rules(RULES, signature=signature())
    sure = HandParams(slip_probability=0.0, ball_slip_extra=0.0)  # no slips: this is about seeing
    with ManipulationWorld(np.random.default_rng(0), sure) as world:
        fooled = clean_up(world, KNOWN_SCATTERED, rules, Perception(Constant(0.9)), 2,
                          np.random.default_rng(0))
    with ManipulationWorld(np.random.default_rng(0), sure) as world:
        seeing = clean_up(world, KNOWN_SCATTERED, rules, Perception.oracle(), 2,
                          np.random.default_rng(0))
    assert [r["belief_reward"] for r in fooled] == [2.0, 2.0]
    assert [r["tidy"] for r in fooled] == [0, 0]
    # with the oracle's eyes the same rules grab the ball and put it into the blue tray
    assert [r["action"] for r in seeing] == ["grab(o1)", f"puton({BLUE_TRAY})"] or \
        [r["action"] for r in seeing] == ["grab(o2)", f"puton({RED_TRAY})"]
    assert seeing[-1]["tidy"] == seeing[-1]["belief_reward"] == 1


def test_planning_from_probabilities_hands_prada_the_probabilities():
    """Catches a stage 3 that plans from the thresholded state when asked to plan from the
    atoms' probabilities: a symbol 40% sure of every inside atom thresholds to a state where
    nothing is tidy (a plan worth only what it achieves: at most one object tidied within
    the horizon), while from the probabilities the robot already expects 0.4 per goal at
    every step of the horizon, more than any plan from the state can earn."""
    rules = parse_rules(RULES, signature=signature())
    values = {}
    for start in ("state", "probabilities"):
        with ManipulationWorld(np.random.default_rng(0)) as world:
            rows = clean_up(world, KNOWN_SCATTERED, rules, Perception(Constant(0.4)), 1,
                            np.random.default_rng(0), start, PlannerSettings(3, 100))
        values[start] = rows[0]["plan_value"]
        assert rows[0]["believed"] == 0  # the thresholded state has nothing inside
    expected_anyway = 2 * 0.4 * sum(0.95**t for t in range(4))
    assert values["state"] < expected_anyway <= values["probabilities"] + 1e-9


def test_the_active_grounding_asks_by_the_global_criterion_and_active_local_by_the_local():
    """Catches ``active`` asking by the local criterion (or at random), and ``active-local``
    by anything but the thesis's Eq. 5.5: the first question of each is the candidate its
    criterion ranks best, and the two criteria ask different first questions here."""
    from symground.cleanup.stages import question_strategy
    from symground.grounding import SymbolBelief
    from symground.strategies import GlobalEntropy, LocalEntropy

    pool = LabelledPool.of(cleanup_pool(20, 7, CleanupParams(objects=2),
                                        ProposalParams(p_in_tray=0.5)))
    X, y = pool.samples.X, pool.labels
    first = int(np.flatnonzero(y == 1)[0])

    def first_question(strategy):
        symbol = GroundedSymbol.for_pool("inside", X)
        belief = SymbolBelief(symbol)
        belief.update(X[first], 1)
        return int(np.argmax(strategy.utilities(belief, X, np.random.default_rng(0))))

    chosen = {}
    for grounding in ("active", "active-local"):
        curve = learn_inside(grounding, 1, pool, pool, np.random.default_rng(0))[1]
        assert curve[1]["answer"] in (0, 1)
        strategy = question_strategy(grounding, X)
        chosen[grounding] = first_question(strategy)
    assert chosen["active"] == first_question(GlobalEntropy(X))
    assert chosen["active-local"] == first_question(LocalEntropy())
    assert chosen["active"] != chosen["active-local"]


def test_a_pool_without_an_object_in_a_tray_is_refused_clearly():
    """Stage 1 starts from one positive example. Catches a pool without one reaching
    ``rng.choice`` of nothing (a traceback for what is a setting: too small a pool)."""
    from cliargs import ConfigError

    empty = LabelledPool.of(cleanup_pool(2, 7, CleanupParams(objects=2),
                                         ProposalParams(p_in_tray=0.0)))
    assert not empty.labels.any()
    with pytest.raises(ConfigError, match="no object in a tray.*--pool"):
        learn_inside("passive", 3, empty, empty, np.random.default_rng(0))
