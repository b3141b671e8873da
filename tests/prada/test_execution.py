"""Closed-loop runs: PRADA reaches the goal in a sampled world."""

import numpy as np

from nidrules import parse_goal_text
from prada import PRADA, GoalReward, RuleSetWorld, run_episode


def test_closed_loop_reaches_the_goal(robot, robot_state):
    reward = GoalReward(parse_goal_text("on(c, a)", robot.signature))
    planner = PRADA(robot, 4, 200)
    results = [run_episode(planner, RuleSetWorld(robot, robot_state,
                                                 np.random.default_rng(s)), reward,
                           robot.signature, 15, np.random.default_rng(100 + s))
               for s in range(5)]
    assert sum(r.success for r in results) >= 4
    assert all(r.steps >= 2 for r in results if r.success)
