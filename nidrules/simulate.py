"""Random-action experience in a rule set used as the world, for the learner."""

from __future__ import annotations

import numpy as np
from tqdm import tqdm

from cliargs import ConfigError

from .data import Trajectory
from .logic import State
from .rollout import RandomExplorer, RuleSetWorld, rollout
from .rules import RuleSet, flip_one_atom, keep_state

NOISE_MODELS = {"flip": flip_one_atom, "keep": keep_state}


def sample_trajectory(rules: RuleSet, state: State, steps: int, rng: np.random.Generator,
                      noise: str = "flip", progress: bool = False) -> Trajectory:
    """``steps`` uniformly random ground actions from ``state`` and the sampled successors.

    ``noise`` says what a noise outcome does: ``flip`` one random atom of a predicate that
    some outcome changes, or ``keep`` the state.
    """
    if not rules.ground_actions(state):
        raise ConfigError("the rule set declares no actions to take")
    world = RuleSetWorld(rules, state, rng, NOISE_MODELS[noise])
    taken = list(tqdm(rollout(world, RandomExplorer(), steps, rng), total=steps,
                      disable=not progress, desc="sampling", unit="step"))
    return Trajectory((state, *(t.next_state for t in taken)), tuple(t.action for t in taken))
