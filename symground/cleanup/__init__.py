"""Sec. 5.6.4: the tabletop cleanup. The robot's vocabulary, actions and goal (``domain``),
perceiving a physical scene through grounded symbols (``perception``), and the three stages
that chain grounding, rule learning and planning (``stages``)."""

from .domain import execute, goal_literals, goal_reward, ground_actions, signature
from .perception import Percept, Perception
from .stages import (
    QUESTION_GROUNDINGS,
    STARTS,
    LabelledPool,
    PlannerSettings,
    build_query,
    clean_up,
    gather_experience,
    learn_inside,
    learn_model,
    perceive,
)

__all__ = [
    "QUESTION_GROUNDINGS", "STARTS", "LabelledPool", "Percept", "Perception", "PlannerSettings",
    "build_query", "clean_up", "execute", "gather_experience", "goal_literals", "goal_reward",
    "ground_actions", "learn_inside", "learn_model", "perceive", "signature",
]
