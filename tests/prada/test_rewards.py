"""Rewards on beliefs and on concrete states: every libPRADA type in expectation, products,
discounts and regression targets."""

import numpy as np
import pytest

from nidrules import (
    Atom,
    AvoidGoal,
    Goal,
    Literal,
    MaximizeGoal,
    State,
    parse_document,
    parse_goal_text,
)
from prada import (
    PRADA,
    AvoidReward,
    GoalReward,
    GroundModel,
    MaximizeReward,
    ProductReward,
    SumReward,
    reward_for,
)


def test_sum_reward(robot, robot_state):
    items = tuple(Literal(Atom("on", (x, "t")), False) for x in ("c", "d"))
    reward = SumReward(items)
    assert reward(robot_state, robot.signature) == 0.0 and reward.maximum() == 2.0
    plan = PRADA(robot, 2, 200).plan(robot_state, reward, np.random.default_rng(0))
    assert plan.action.name == "grab" and plan.action.args[0] in ("c", "d")


def test_rewards_on_concrete_states_and_their_regression_targets(robot, robot_state):
    """The sampled-model planners and the world value concrete states: a product of rewards
    multiplies them (its maximum too), a maximised function is its value, an avoided state
    earns 0 and any other 1; for the regression a product needs every part's literals and one
    part that can look at any atom makes the product so. Catches a product that adds or keeps
    one part, a maximise or avoid reward that ignores the state, and targets that drop a part
    or ignore an unbounded one."""
    from nidrules import AvoidGoal, MaximizeGoal

    sig = robot.signature
    on_ab, on_ct = (parse_goal_text(g, sig) for g in ("on(a, b)", "on(c, t)"))
    both = ProductReward((GoalReward(on_ab), GoalReward(on_ct)))
    assert {Atom("on", ("a", "b")), Atom("on", ("c", "t"))} <= robot_state.atoms
    assert both(robot_state, sig) == 1.0 and both.maximum() == 1.0
    missing = ProductReward((GoalReward(on_ab), GoalReward(parse_goal_text("on(a, c)", sig))))
    assert missing(robot_state, sig) == 0.0
    assert [str(lit) for lit in both.literals()] == ["on(a, b)", "on(c, t)"]
    doubled = ProductReward((SumReward(on_ab.items + on_ct.items), GoalReward(on_ab)))
    assert doubled.maximum() == 2.0 and doubled(robot_state, sig) == 2.0

    size = MaximizeReward(MaximizeGoal(parse_goal_text("maximize: size(b)", sig).function))
    assert size(robot_state, sig) == 2.0
    avoid = AvoidReward(AvoidGoal((robot_state,)))
    assert avoid(robot_state, sig) == 0.0 and avoid.maximum() == 1.0
    moved = robot_state.replace_atoms(robot_state.atoms - {Atom("on", ("a", "b"))})
    assert avoid(moved, sig) == 1.0

    model = GroundModel(robot, robot_state.sorted_objects(), robot_state.functions)
    targets = both.targets(model)
    assert targets == [(model.index[Atom("on", ("a", "b"))], True),
                       (model.index[Atom("on", ("c", "t"))], True)]
    assert ProductReward((GoalReward(on_ab), avoid)).targets(model) is None


def test_reward_discounts_avoided_states_and_the_maximum_counts_as_achieved(robot, robot_state):
    """reward_for passes its discount to every part; an avoided state whose function values
    differ from the problem's cannot come about and is skipped without stopping the others;
    a reward exactly at its maximum is achieved. Catches a dropped discount, a loop that
    stops at the first impossible state, and a strict comparison."""
    from nidrules import AvoidGoal

    sig = robot.signature
    goals = [parse_goal_text(g, sig) for g in ("on(a, b)", "maximize: size(b)")]
    product = reward_for(goals, 0.9)
    assert product.discount == 0.9 and all(p.discount == 0.9 for p in product.parts)
    assert reward_for(goals[1], 0.8).discount == 0.8
    other = State(robot_state.atoms, {**robot_state.functions, Atom("size", ("a",)): 9.0},
                  robot_state.objects)
    avoid = AvoidReward(AvoidGoal((other, robot_state)))
    m = GroundModel(robot, robot_state.sorted_objects(), robot_state.functions)
    assert avoid.expected(m, m.complete(m.marginals(robot_state)[None, :]))[0] == 0.0
    assert GoalReward(goals[0]).achieved(robot_state, sig)


def test_every_reward_type_in_expectation():
    """On a belief with P(done(a)) = 0.3, P(done(b)) = 0.6, by hand (libPRADA's formulas):
    all 0.18, sum 0.9, any max(0.3, 0.6) = 0.6, avoid the state {done(a)}: 1 - 0.3 * 0.4,
    maximize count(done) 0.9, and the product of 'any' and 'avoid'. Catches a reward that is
    evaluated on the most likely state, and a product that adds."""
    doc = parse_document("predicates: done/1\nactions: push/1\n"
                         "derived n() <- count X: done(X)\n"
                         "rule push(X) not done(X) -> 1: done(X)\n")
    model = GroundModel(doc.rules, ["a", "b"])
    lits = (Literal(Atom("done", ("a",))), Literal(Atom("done", ("b",))))
    avoid = AvoidGoal((State([Atom("done", ("a",))]),))
    cases = [(Goal(lits), 0.18), (Goal(lits, "sum"), 0.9), (Goal(lits, "any"), 0.6),
             (avoid, 1 - 0.3 * 0.4), (MaximizeGoal(Atom("n", ())), 0.9),
             ([Goal(lits, "any"), avoid], 0.6 * (1 - 0.3 * 0.4))]
    for goal, expected in cases:
        reward = reward_for(goal)
        reward.prepare(model)
        P = np.zeros((1, model.n_primitive))
        P[0, model.index[lits[0].atom]], P[0, model.index[lits[1].atom]] = 0.3, 0.6
        assert reward.expected(model, model.complete(P))[0] == pytest.approx(expected), goal
