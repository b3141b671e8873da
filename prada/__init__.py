"""prada: planning with NID rules (Lang & Toussaint 2010). Grounding a rule set into a dynamic
Bayesian network, factored-frontier inference, PRADA and A-PRADA, the UCT and SST baselines,
rewards and closed-loop execution. Imports only ``nidrules``.
"""

from .execution import Episode, RuleSetWorld, run_episode
from .frontier import Frontier
from .ground import GroundingError, GroundModel
from .planners import PRADA, SST, UCT, Plan, Planner, make_planner
from .rewards import GoalReward, Reward, SumReward, read_libprada_reward

__all__ = [
    "PRADA", "SST", "UCT", "Episode", "Frontier", "GoalReward", "GroundModel",
    "GroundingError", "Plan", "Planner", "Reward", "RuleSetWorld", "SumReward", "make_planner",
    "read_libprada_reward", "run_episode",
]
