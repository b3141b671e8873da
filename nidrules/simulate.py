"""Acting in a rule set used as the world: random-action experience for the learner."""

from __future__ import annotations

import numpy as np
from tqdm import tqdm

from cliargs import ConfigError

from .data import Trajectory
from .logic import State
from .rules import RuleSet, flip_one_atom, keep_state

NOISE_MODELS = {"flip": flip_one_atom, "keep": keep_state}


def sample_trajectory(rules: RuleSet, state: State, steps: int, rng: np.random.Generator,
                      noise: str = "flip", progress: bool = False) -> Trajectory:
    """``steps`` uniformly random ground actions from ``state`` and the sampled successors.

    ``noise`` says what a noise outcome does: ``flip`` one random atom of a predicate that
    some outcome changes, or ``keep`` the state.
    """
    noise_model = NOISE_MODELS[noise]
    actions = rules.ground_actions(state)
    if not actions:
        raise ConfigError("the rule set declares no actions to take")
    states, taken = [state], []
    for _ in tqdm(range(steps), disable=not progress, desc="sampling", unit="step"):
        action = actions[int(rng.integers(len(actions)))]
        states.append(rules.sample(states[-1], action, rng, noise_model))
        taken.append(action)
    return Trajectory(tuple(states), tuple(taken))
