"""prada: planning with NID rules (Lang & Toussaint 2010). Grounding a rule set into a dynamic
Bayesian network, factored-frontier inference, PRADA and A-PRADA, the UCT and SST baselines,
rewards (libPRADA 1.2's types) and closed-loop execution. Imports only ``nidrules``.
"""

from nidrules.rollout import RuleSetWorld

from .execution import Episode, run_episode, timed_plan
from .frontier import Frontier
from .ground import GroundingError, GroundModel
from .planners import PRADA, SST, UCT, Plan, Planner, do_nothing_value, make_planner
from .rewards import (
    AvoidReward,
    GoalReward,
    MaximizeReward,
    ProductReward,
    Reward,
    SumReward,
    reward_for,
)

__all__ = [
    "PRADA", "SST", "UCT", "AvoidReward", "Episode", "Frontier", "GoalReward", "GroundModel",
    "GroundingError", "MaximizeReward", "Plan", "Planner", "ProductReward", "Reward",
    "RuleSetWorld", "SumReward", "do_nothing_value", "make_planner", "reward_for",
    "run_episode",
    "timed_plan",
]
