"""PRADA, A-PRADA, UCT and SST: the plans they find, their values by libPRADA's convention
(computed by hand from its sources), and no action when nothing earns reward."""

import numpy as np
import pytest

from nidrules import (
    Action,
    Atom,
    Goal,
    Literal,
    MaximizeGoal,
    State,
    parse_document,
    parse_goal_text,
)
from prada import PRADA, SST, UCT, GoalReward, Plan, reward_for
from tests.prada_problems import PUSH


def test_prada_plans_two_steps_fast(robot, robot_state):
    reward = GoalReward(parse_goal_text("on(c, a)", robot.signature))
    planner = PRADA(robot, horizon=4, samples=300)
    plan = planner.plan(robot_state, reward, np.random.default_rng(0))
    assert [str(a) for a in plan.actions[:2]] == ["grab(c)", "puton(a)"]
    assert plan.value > 1.0
    # replanning after the first action reuses the shifted plan
    after = robot.successors(robot_state, plan.actions[0]).outcomes[0][0]
    again = planner.plan(after, reward, np.random.default_rng(1), previous=plan)
    assert str(again.action) == "puton(a)"


def test_samples_sharing_a_belief_keep_their_own_value(robot, robot_state):
    """PRADA runs the frontier once per distinct action prefix: the best sample's value must be
    the value of its own action sequence evaluated alone. Catches a sample mapped to another
    prefix's belief, and a reward credited to the wrong sample."""
    reward = GoalReward(parse_goal_text("on(d, c), on(a, b)", robot.signature))
    planner = PRADA(robot, 4, 200)
    for seed in range(5):
        plan = planner.plan(robot_state, reward, np.random.default_rng(seed))
        assert len(plan.actions) == 4
        assert plan.value == pytest.approx(planner.value(robot_state, reward, plan.actions),
                                           rel=1e-12)


def test_aprada_drops_an_action_that_delays_the_goal(robot, robot_state):
    """The accept branch of A-PRADA: the only sampled plan (the previous plan shifted, with
    samples=1) wastes its first step on puton(t) with nothing in the hand; A-PRADA must drop
    that step and report the shorter plan's own value. Catches a shortening that never
    accepts, one that keeps the old value, and one that drops the wrong action."""
    reward = GoalReward(parse_goal_text("on(d, c)", robot.signature))
    wasteful = [Action("puton", ("t",)), Action("grab", ("d",)), Action("puton", ("c",))]
    previous = Plan([Action("grab", ("a",)), *wasteful], 0.0)
    plain = PRADA(robot, 4, 1).plan(robot_state, reward, np.random.default_rng(0), previous)
    assert plain.actions[:3] == wasteful
    adaptive = PRADA(robot, 4, 1, adaptive=True)
    shorter = adaptive.plan(robot_state, reward, np.random.default_rng(0), previous)
    assert shorter.actions[:2] == wasteful[1:]
    assert len(shorter.actions) < len(plain.actions)
    assert shorter.value > plain.value + 1e-6
    assert shorter.value == pytest.approx(adaptive.value(robot_state, reward, shorter.actions))


def test_aprada_keeps_a_plan_it_cannot_improve(robot, robot_state):
    """The reject branch: a plan with no wasted step keeps its length and value."""
    reward = GoalReward(parse_goal_text("on(d, c)", robot.signature))
    direct = [Action("grab", ("d",)), Action("puton", ("c",))]
    previous = Plan([Action("grab", ("a",)), *direct], 0.0)
    planner = PRADA(robot, 2, 1, adaptive=True)
    kept = planner.plan(robot_state, reward, np.random.default_rng(0), previous)
    assert kept.actions == direct
    assert kept.value == pytest.approx(planner.value(robot_state, reward, direct))


def test_planning_from_uncertain_symbols(robot, robot_state):
    """A factored initial distribution: c may or may not already be in the hand."""
    belief = {a: 1.0 for a in robot_state.atoms}
    belief[Atom("inhand", ("c",))] = 0.5
    belief[Atom("on", ("c", "t"))] = 0.5
    reward = GoalReward(parse_goal_text("on(c, a)", robot.signature))
    plan = PRADA(robot, 4, 300).plan(belief, reward, np.random.default_rng(0))
    assert plan.action in (Action("grab", ("c",)), Action("puton", ("a",)))
    assert plan.value > 0


def test_uct_and_sst_find_the_first_action(robot, robot_state):
    from collections import Counter

    reward = GoalReward(parse_goal_text("on(c, a)", robot.signature))
    # over seeds grab(c) is UCT's most frequent first action (it is a sampled search)
    firsts = Counter(UCT(robot, 4, 600).plan(robot_state, reward,
                                             np.random.default_rng(s)).action for s in range(6))
    assert firsts.most_common(1)[0][0] == Action("grab", ("c",))
    assert SST(robot, 2, 2).plan(robot_state, reward, np.random.default_rng(0)).action == \
        Action("grab", ("c",))


CHAIN = """
predicates: at/1, next/2
actions: move/2

rule move(X, Y)
    at(X), next(X, Y)
  -> 1: at(Y), not at(X)
"""


def test_prada_samples_the_actions_that_can_apply():
    """PRADA draws each action of a sampled sequence in proportion to the probability that
    a rule applies to it. On a chain of ten places only one of the 90 ground moves applies
    at each step, so five samples find the four-step plan to p4 (uniform sampling would need
    about 90^4 = 6.6e7 samples). Catches a PRADA that samples actions uniformly."""
    doc = parse_document(CHAIN + "objects: " + ", ".join(f"p{k}" for k in range(10)) + "\n"
                         + "state: at(p0), " + ", ".join(f"next(p{k}, p{k + 1})"
                                                         for k in range(9)))
    rules, state = doc.rules, doc.states[0]
    assert len(rules.ground_actions(state)) == 90
    reward = GoalReward(parse_goal_text("at(p4)", rules.signature))
    for seed in range(5):
        plan = PRADA(rules, horizon=4, samples=5).plan(state, reward,
                                                      np.random.default_rng(seed))
        assert [str(a) for a in plan.actions] == [f"move(p{k}, p{k + 1})" for k in range(4)]


def test_a_plan_says_why_it_takes_no_action_and_how_long_it_took(robot, robot_state):
    """A goal that already holds earns nothing more: no action, the reason with both values;
    a state where no rule applies: no action applies. ``seconds`` lies within the call's wall
    time. Catches a decision that drops its reason, returns the value of the wrong branch, or
    times from the wrong end (a negative or absurd ``seconds``)."""
    import time

    reward = GoalReward(parse_goal_text("on(a, b)", robot.signature))
    t0 = time.perf_counter()
    plan = PRADA(robot, samples=20).plan(robot_state, reward, np.random.default_rng(0))
    wall = time.perf_counter() - t0
    assert plan.actions == [] and plan.action is None
    assert plan.reason.startswith("no sampled plan earns more reward than doing nothing")
    assert f"doing nothing {plan.baseline:.6g}" in plan.reason and plan.value <= plan.baseline
    assert 0.0 <= plan.seconds <= wall
    empty = robot_state.replace_atoms(frozenset())
    plan = PRADA(robot, samples=20).plan(empty, reward, np.random.default_rng(0))
    assert plan.actions == [] and plan.value == plan.baseline == 0.0
    assert plan.reason is not None


def test_planner_defaults_and_a_plan_of_foreign_actions(robot, robot_state):
    """make_planner's defaults are libPRADA's demo's (UCT horizon 4, SST horizon 2); valuing
    a plan with an action the problem does not have is refused; UCT's plan is never longer
    than its horizon. Catches other defaults, a value() that skips the check, and a plan
    read from the tree one level too deep."""
    from prada import make_planner

    assert make_planner("uct", robot).horizon == 4 and make_planner("sst", robot).horizon == 2
    reward = GoalReward(parse_goal_text("on(c, a)", robot.signature))
    with pytest.raises(ValueError, match="ground actions"):
        PRADA(robot).value(robot_state, reward, [Action("grab", ("zz",))])
    plan = UCT(robot, horizon=2, episodes=300).plan(robot_state, reward,
                                                     np.random.default_rng(0))
    assert 1 <= len(plan.actions) <= 2


G = 0.95


@pytest.fixture(scope="module")
def push():
    doc = parse_document(PUSH + "objects: a, b\nstate: done(b)\n")
    return doc.rules, doc.states[0]


def test_a_fixed_plan_has_libprada_s_value(push):
    """push(a) twice. libPRADA's network: P(done(a)) is 0, then 0.5, then (the rule applies
    with 0.5 and leaves done(a) at its marginal otherwise, inferState) 0.5 * 0.5 + 0.5 *
    (0.5 + 0.5 * 0.5) = 0.625; its value sums gamma^t R_t from t = 0. Catches counting the
    reward one step later (value / 0.95) and leaving out the start state's reward (the
    second case)."""
    rules, state = push
    planner = PRADA(rules, horizon=2, samples=10)
    twice = [Action("push", ("a",))] * 2
    goal = reward_for(Goal((Literal(Atom("done", ("a",))),)))
    assert planner.value(state, goal, twice) == pytest.approx(G * 0.5 + G**2 * 0.625)
    both = reward_for(Goal((Literal(Atom("done", ("a",))), Literal(Atom("done", ("b",)))),
                           "sum"))
    assert planner.value(state, both, twice) == pytest.approx(1 + G * 1.5 + G**2 * 1.625)
    # one action: the belief after it persists to the horizon
    assert planner.value(state, goal, twice[:1]) == pytest.approx(G * 0.5 + G**2 * 0.5)


def test_sampled_planners_use_the_same_convention():
    """A deterministic push: SST and UCT value push(a) at R(s0) + gamma R(s1) (+ gamma^2 R(s2)
    for UCT's horizon 2). Catches a planner that discounts from the first action on."""
    doc = parse_document("predicates: done/1\nactions: push/1\n"
                         "rule push(X) not done(X) -> 1: done(X)\nobjects: a\nstate:\n")
    rules, state = doc.rules, doc.states[0]
    goal = reward_for(Goal((Literal(Atom("done", ("a",))),)))
    sst = SST(rules, horizon=1, branching=1).plan(state, goal, np.random.default_rng(0))
    assert sst.action == Action("push", ("a",)) and sst.value == pytest.approx(G)
    uct = UCT(rules, horizon=2, episodes=20).plan(state, goal, np.random.default_rng(0))
    assert uct.action == Action("push", ("a",)) and uct.value == pytest.approx(G + G**2)


@pytest.mark.parametrize("planner", [PRADA, UCT, SST])
def test_no_action_when_nothing_earns_reward(push, planner):
    """done(b) already holds and nothing undoes it: no plan earns more than doing nothing.
    Catches a planner that returns an arbitrary action (today's puton with an empty hand)."""
    rules, state = push
    goal = reward_for(Goal((Literal(Atom("done", ("b",))),)))
    plan = planner(rules, 2).plan(state, goal, np.random.default_rng(0))
    assert plan.action is None and "doing nothing" in plan.reason
    assert plan.baseline == pytest.approx(1 + G + G**2)


def test_maximizing_a_sum_of_counts_side_by_side_with_libprada_by_hand(tower):
    """'Build a high tower': maximize sum_height() = sum of height(X) = count Y above(X, Y).
    By hand with libPRADA's network (noise as no change, the transitive closure as the
    noisy-or of chains, counts and sums as expectations). From the table, after grab(a),
    puton(b): P(on(a, b)) = 0.56, P(on(a, t)) = 0.2, P(above(a, t)) = 1 - 0.8 * (1 - 0.56) =
    0.648, E[height(a)] = 1.208, E[sum_height] = 3.208 (after grab(a) alone 2.2): the plan is
    worth less than doing nothing (3 for three steps), so libPRADA's planner (value above
    doing nothing) takes no action, nor do we. With a in the hand, puton(b) gives
    E[height(a)] = 0.7 + 0.7 and E[sum_height] = 3.4, puton(t) only 2.7: the chosen action
    and its value are libPRADA's. Catches expectations of counts or sums computed from the
    most likely state, and a closure that is not libPRADA's noisy-or."""
    rules, state = tower
    goal = reward_for(MaximizeGoal(Atom("sum_height", ())))
    planner = PRADA(rules, horizon=2, samples=300)
    plan = [Action("grab", ("a",)), Action("puton", ("b",))]
    assert planner.value(state, goal, plan) == pytest.approx(3 + G * 2.2 + G**2 * 3.208)
    assert planner.plan(state, goal, np.random.default_rng(0)).action is None
    holding = State(state.atoms - {Atom("on", ("a", "t"))} | {Atom("inhand", ("a",))},
                    state.functions, state.objects)
    chosen = PRADA(rules, horizon=1, samples=50).plan(holding, goal, np.random.default_rng(0))
    assert chosen.action in (Action("puton", ("b",)), Action("puton", ("c",)))
    assert chosen.value == pytest.approx(2 + G * 3.4)
    assert chosen.baseline == pytest.approx(2 + G * 2)


CORRIDOR = """
predicates: at/1, next/2
actions: walk/1

rule walk(Y): {X: at(X)}
    next(X, Y)
  -> 1: at(Y), not at(X)

objects: c0, c1, c2, c3, c4, c5, c6
state: at(c0), next(c0, c1), next(c1, c2), next(c2, c3), next(c3, c4), next(c4, c5),
       next(c5, c6)
goal: at(c6)
"""


def test_prada_doubles_its_horizon_up_to_reach_when_nothing_earns_within_it():
    """Catches a planner that waits when the goal lies beyond its horizon although ``reach``
    allows a longer one (six steps down a corridor with horizon 2), one that lengthens its
    horizon beyond ``reach``, and one that lengthens it in a dead end, where no action
    applies (it would only spend time)."""
    doc = parse_document(CORRIDOR, "<corridor>")
    rules, start = doc.rules, doc.states[0]
    reward = GoalReward(doc.goals[0])
    waits = PRADA(rules, horizon=2, samples=200).plan(start, reward, np.random.default_rng(0))
    assert waits.action is None and waits.waits
    short = PRADA(rules, horizon=2, samples=200, reach=4).plan(start, reward,
                                                               np.random.default_rng(0))
    assert short.action is None  # six steps are beyond 4 too
    far = PRADA(rules, horizon=2, samples=400, reach=8).plan(start, reward,
                                                             np.random.default_rng(0))
    assert far.action == Action("walk", ("c1",)) and len(far.actions) == 8
    end = start.replace_atoms(frozenset({a for a in start.atoms if a.predicate == "next"}
                                        | {Atom("at", ("c6",))}))
    stuck = PRADA(rules, horizon=2, samples=50, reach=8).plan(
        end, GoalReward(parse_goal_text("at(c0)", rules.signature)), np.random.default_rng(0))
    assert stuck.action is None and not stuck.waits
