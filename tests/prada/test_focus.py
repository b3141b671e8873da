"""The focused proposal on goals that need a block cleared first: a six-block desk in
libPRADA's files (tests/data/desk6), where the focus must not cost success, and the pieces of
the focus (the steps an action's depth needs, the regression of a false derived literal, a
rule's own derived context)."""

from pathlib import Path

import numpy as np
import pytest

from nidrules import libprada, parse_document, parse_goal_text
from nidrules.examples import example_path
from nidrules.parser import read_text
from nidrules.rollout import RuleSetWorld
from prada import PRADA, GoalReward, run_episode
from prada.planners import in_time
from prada.relevance import Relevance

DESK = Path(__file__).parents[1] / "data" / "desk6"


def _desk():
    """The desk's rules, its start and the goal on(64, 63): 64 has 61 on top and can be
    grabbed from 66 as it is, but 63 must be cleared of 65 first (grab(65), puton(x),
    grab(64), puton(63): four steps, the horizon)."""
    symbols = libprada.read_symbols(read_text(DESK / "symbols.dat"), "symbols.dat")
    rules = libprada.read_rules(read_text(DESK / "rules.dat"), "rules.dat", symbols)
    state = libprada.read_state(read_text(DESK / "state.dat"), "state.dat", rules.signature)
    reward = GoalReward(parse_goal_text("on(64, 63)", rules.signature, objects=state.objects),
                        0.95)
    return rules, state, reward


def test_focused_prada_clears_the_target_first():
    """The factored frontier mixes grab(64)'s outcomes: after it the hand is 0.67 full, yet
    grab(65) still applies with 0.33 and puton(63) then combines 64 in hand with 63 clear,
    which never hold together; grab(64), grab(65), puton(63), puton(63) is valued 0.23
    against the real plan's 0.13, and the focused half of the samples finds it every time.
    Catches a PRADA that ranks its samples by the frontier's value alone (before issue 36:
    grab(64) first in every seed, the closed loop then never reaching the goal)."""
    rules, state, reward = _desk()
    planner = PRADA(rules, horizon=4, samples=300)
    for seed in range(5):
        plan = planner.plan(state, reward, np.random.default_rng(seed))
        assert [str(a) for a in plan.actions] in (
            ["grab(65)", f"puton({x})", "grab(64)", "puton(63)"] for x in (61, 62)), plan
        assert plan.value == pytest.approx(planner.value(state, reward, plan.actions))


def test_default_focus_reaches_the_goal_as_often_as_the_paper_s_proposal():
    """Closed loop, horizon 4, 300 samples, six episodes on the seeds ``prada run --seed 0``
    spawns: the default focus reaches the goal in all six, and no less often than
    ``focus=0``. Catches the focus losing on goals that need a block cleared first (before
    issue 36: 0 of 6, against 5 of 6 from `prada run --seed 0` with focus 0)."""
    rules, state, reward = _desk()
    reached = {}
    for focus in (0.5, 0.0):
        planner = PRADA(rules, horizon=4, samples=300, focus=focus)
        reached[focus] = 0
        for seed in np.random.SeedSequence(0).spawn(6):
            world_seed, plan_seed = seed.spawn(2)
            world = RuleSetWorld(rules, state, np.random.default_rng(world_seed))
            episode = run_episode(planner, world, reward, rules.signature, 20,
                                  np.random.default_rng(plan_seed))
            reached[focus] += episode.success
    assert reached[0.5] == 6 and reached[0.5] >= reached[0.0], reached


def test_a_one_step_plan_s_conditioned_value_is_the_frontier_s():
    """With the first outcome apart and nothing after it, the value is the frontier's (a
    one-literal goal is linear in the marginals). Catches branches weighted wrongly or the
    noise branch left out (its mass would be lost)."""
    rules, state, reward = _desk()
    planner = PRADA(rules, horizon=4)
    model, frontier = planner.grounded(state, reward)
    seqs = np.array([[model.action_index[a], 0, 0, 0] for a in model.actions])
    lengths = np.ones(len(seqs), dtype=np.int64)
    P0 = model.marginals(state)
    start_reward = float(reward.expected(model, model.complete(P0[None, :]))[0])
    assert planner.conditioned(model, frontier, state, seqs, lengths, reward, start_reward) \
        == pytest.approx(planner.evaluate(model, frontier, P0, seqs, lengths, reward))


def test_the_last_step_draws_only_what_makes_the_reward():
    """An action at depth d needs d actions after it: with s steps left (this one included)
    only depths below s are drawn, at the last step depth 0 alone. Catches the focus mask
    ``depths <= H - t`` (it draws an action at the last step that cannot reach the reward,
    and one too deep at every step)."""
    depths = np.array([0.0, 1.0, 2.0, 3.0, np.inf])
    assert in_time(depths, 1).tolist() == [True, False, False, False, False]
    assert in_time(depths, 3).tolist() == [True, True, True, False, False]
    assert not in_time(depths, 4)[-1]


def _robot_depths(goal: str) -> dict[str, float]:
    """Regression depths (horizon 4) in the robot domain from c3 on c2, the rest on t."""
    doc = parse_document(example_path("robot.nid").read_text() + (
        "objects: t, c1, c2, c3, c4\nstate: table(t), cube(c1), cube(c2), cube(c3), cube(c4), "
        "on(c1, t), on(c2, t), on(c3, c2), on(c4, t)\n"))
    rules, state = doc.rules, doc.states[0]
    reward = GoalReward(parse_goal_text(goal, rules.signature))
    model, frontier = PRADA(rules).grounded(state, reward)
    depths = Relevance(model, frontier).depths(
        reward, 4, model.complete(model.marginals(state)[None, :])[0])
    return {str(a): d for a, d in zip(model.actions, depths, strict=True)}


def test_a_false_conjunction_needs_one_of_its_body_literals_negated():
    """``not clear(c4)`` (clear(X) <- forall Y: not on(Y, X)) needs some on(Y, c4): putting
    a held cube on c4 makes it (depth 0), grabbing c1, c2 or c3 fills the hand (1), and
    the grabs fill each other's hand, so a puton elsewhere comes before (2); grab(c4) cannot
    matter. Catches a conjunction's body keeping its signs for a false head (it would need
    every not on(Y, c4), which holds: every depth inf)."""
    inf = np.inf
    assert _robot_depths("not clear(c4)") == {
        "grab(c1)": 1, "grab(c2)": 1, "grab(c3)": 1, "grab(c4)": inf, "grab(t)": inf,
        "puton(c1)": 2, "puton(c2)": 2, "puton(c3)": 2, "puton(c4)": 0, "puton(t)": 2}


def test_a_rule_s_own_derived_context_is_no_threat():
    """inhand(c4) needs grab(c4) alone (depth 0); its outcome fills the hand that its own
    context inhandNil() needs empty, which threatens no other rule, so no puton is needed.
    Catches a threat test that exempts only the literals a rule names and not those of its
    derived context (every puton at depth 1)."""
    d = _robot_depths("inhand(c4)")
    assert {a: v for a, v in d.items() if v < np.inf} == {"grab(c4)": 0}, d
