"""The regression from a reward that focuses PRADA's proposal: depths by the cheapest way to the
goal within the horizon, and the plans the focus finds among many objects."""

import numpy as np

from nidrules import parse_document, parse_goal_text
from nidrules.examples import example_path
from prada import PRADA, GoalReward, reward_for


def _robot_start(objects: str, facts: str):
    doc = parse_document(example_path("robot.nid").read_text()
                         + f"objects: {objects}\nstate: {facts}\n")
    return doc.rules, doc.states[0]


def _depths(rules, state, goal: str, horizon: int = 4) -> dict[str, float]:
    from prada.relevance import Relevance

    reward = GoalReward(parse_goal_text(goal, rules.signature))
    planner = PRADA(rules)
    model, frontier = planner.grounded(state, reward)
    depths = Relevance(model, frontier).depths(
        reward, horizon, model.complete(model.marginals(state)[None, :])[0])
    return {str(a): d for a, d in zip(model.actions, depths, strict=True)}


STACK = ("t, c1, c2, c3, c4", "table(t), cube(c1), cube(c2), cube(c3), cube(c4), "
         "on(c1, t), on(c2, t), on(c3, c2), on(c4, t)")


def test_regression_depths_follow_the_cheapest_way_to_the_goal():
    """For on(c1, c2) with c3 on c2: puton(c2) makes the goal (depth 0); grab(c1) and
    grab(c3), which clears c2, come one step before (1); grabbing c3 fills the hand that
    grabbing c1 needs empty, so putting c3 (or c1) down anywhere clear comes before that (2);
    grab(c2) and grab(c4) cannot matter. Each wrong regression was run against this table:
    one that ignores the start (grab(c4): 1, as if c4 could be on c2), one that follows every
    rule serving a literal rather than the cheapest (grab(c2), grab(c4): 3, grabbing c1 from
    on top of them), one without threats (every puton but c2's: inf), and one that ignores
    the signs of a derived literal's body (clear(c2) would need on(., c2); grab(c3): inf)."""
    rules, state = _robot_start(*STACK)
    inf = np.inf
    assert _depths(rules, state, "on(c1, c2)") == {
        "grab(c1)": 1, "grab(c2)": inf, "grab(c3)": 1, "grab(c4)": inf, "grab(t)": inf,
        "puton(c1)": 2, "puton(c2)": 0, "puton(c3)": 2, "puton(c4)": 2, "puton(t)": 2}


def test_regression_of_a_goal_that_holds_follows_nothing():
    """A start where the goal holds needs no action: every depth is inf (and PRADA then draws
    every sample from the paper's proposal). Catches a regression that serves held goals."""
    rules, state = _robot_start(*STACK)
    assert set(_depths(rules, state, "on(c3, c2)").values()) == {np.inf}


def test_regression_depths_stop_at_the_horizon():
    """With a horizon of 2, only what can reach the goal in two steps has a depth: putting c3
    down (depth 2) is out. Catches a regression that ignores the horizon."""
    rules, state = _robot_start(*STACK)
    d = _depths(rules, state, "on(c1, c2)", horizon=2)
    assert d["grab(c3)"] == 1 and d["puton(t)"] == np.inf


def test_focused_prada_finds_the_plan_among_many_objects():
    """At 40 objects about 30 grab actions apply and one starts the plan for on(c1, c2), so
    the paper's proposal rarely samples grab(c1), puton(c2) in 100 samples; the focused half
    of the samples draws it. Catches a PRADA whose focus is ignored (focus=0: no plan in
    most seeds) or drawn from the wrong depths."""
    cubes = [f"c{k}" for k in range(1, 40)]
    rules, state = _robot_start(", ".join(["t", *cubes]), ", ".join(
        ["table(t)"] + [f"cube({c}), on({c}, t)" for c in cubes]))
    reward = GoalReward(parse_goal_text("on(c1, c2)", rules.signature))
    focused, paper = PRADA(rules, samples=100), PRADA(rules, samples=100, focus=0.0)
    found = {"focused": 0, "paper": 0}
    for seed in range(4):
        for name, planner in (("focused", focused), ("paper", paper)):
            plan = planner.plan(state, reward, np.random.default_rng(seed))
            found[name] += [str(a) for a in plan.actions[:2]] == ["grab(c1)", "puton(c2)"]
    assert found["focused"] == 4 and found["paper"] <= 1


def test_focus_keeps_a_maximised_function_planning():
    """A maximised function (the tower's sum of heights) regresses through its aggregate,
    count and closure to the on() literals with either value: every grab and puton of a
    block can change it (depth 0), putting a block on the table frees the hand for the next
    grab (1), and grabbing the table does nothing. Catches a regression that drops a
    function's or a closure's inputs (every depth inf)."""
    from prada.relevance import Relevance

    blocks = ["b1", "b2", "b3"]
    doc = parse_document(example_path("tower.nid").read_text() + "objects: t, b1, b2, b3\n"
                         + "state: table(t), " + ", ".join(f"block({b}), on({b}, t)"
                                                             for b in blocks) + "\n")
    rules, state = doc.rules, doc.states[0]
    reward = reward_for(parse_goal_text("maximize: sum_height()", rules.signature))
    model, frontier = PRADA(rules).grounded(state, reward)
    depths = Relevance(model, frontier).depths(
        reward, 4, model.complete(model.marginals(state)[None, :])[0])
    by_name = {str(a): d for a, d in zip(model.actions, depths, strict=True)}
    assert by_name == {**{f"{verb}({b})": 0 for verb in ("grab", "puton") for b in blocks},
                       "grab(t)": np.inf, "puton(t)": 1}, by_name
