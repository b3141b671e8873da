"""The cleanup world as a Gymnasium environment (symground.cleanup.gym): it passes
Gymnasium's checker, its observations are the perceived relational state, its reward the
oracle's tidy count, and it sees through a learned symbol when given one."""

import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from symground.cleanup.gym import ENV_ID, CleanupEnv, state_of


@pytest.fixture
def env():
    made = gym.make(ENV_ID, objects=2, max_steps=4, render_mode="rgb_array")
    yield made.unwrapped
    made.close()


def test_gymnasium_s_checker_passes_without_a_warning(env):
    """Catches spaces the observations leave (an int64 vector in MultiBinary), a reset that
    ignores its seed (the checker resets twice with one seed and compares), and render's
    picture missing."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env)
    frame = env.render()
    assert frame.shape == (360, 480, 3) and frame.dtype == np.uint8


def test_the_observation_is_the_perceived_state_and_the_reward_the_tidy_count(env):
    """Catches an observation vector whose entries are not the state's atoms, a reward of the
    belief rather than the oracle, an action index mapped to the wrong primitive, and a
    step counter that never truncates: grab the first ball, put it on its tray."""
    observation, info = env.reset(seed=3)
    assert state_of(env, observation) == info["state"]
    ball = next(k for k, name in enumerate(env.names)
                if f"ball({name})" in info["atoms"])
    assert str(env.action(ball)) == f"grab({env.names[ball]})"
    observation, reward, terminated, truncated, info = env.step(ball)
    assert f"inhand({env.names[ball]})" in info["atoms"] and reward == info["tidy"] == 0
    blue = env.names.index("blue_tray")
    observation, reward, terminated, truncated, info = env.step(len(env.names) + blue)
    assert f"inside({env.names[ball]}, blue_tray)" in info["atoms"]
    assert reward == info["tidy"] >= 1
    assert state_of(env, observation) == info["state"]
    while not (terminated or truncated):
        observation, reward, terminated, truncated, info = env.step(0)
    assert terminated or env._steps == 4


def test_it_is_registered_and_refuses_what_is_no_action():
    """``gymnasium.make`` finds it (the module registers it), and an action outside the
    space is a clear error, not a primitive of some object."""
    made = gym.make(ENV_ID, objects=1)
    try:
        made.reset(seed=0)
        with pytest.raises(ValueError, match=r"expected an integer in \[0, 6\)"):
            made.unwrapped.step(6)
    finally:
        made.close()


def test_a_learned_symbol_is_what_the_environment_sees_with(tmp_path):
    """Catches the ``symbol`` option ignored (the oracle's inside seen instead): a symbol
    taught that nothing is ever inside a tray sees no inside atom where the oracle does."""
    from symground.grounding import GroundedSymbol, scene_samples
    from worlds.cleanup import cleanup_pool

    scenes = cleanup_pool(3, 5)
    X = np.vstack([scene_samples(s, 2, "tray", "mirrored-pairs")[0] for s in scenes])
    never = GroundedSymbol.for_pool("inside", X, features="mirrored-pairs").fit(
        X, np.zeros(len(X), dtype=int))
    never.save(tmp_path / "symbol.json")
    seeing = CleanupEnv(objects=1, symbol=tmp_path / "symbol.json")
    oracle = CleanupEnv(objects=1)
    try:
        for made in (seeing, oracle):
            made.reset(seed=3)
            made.step(0)  # grab o1
            made.step(len(made.names) + made.names.index("blue_tray"))
        inside = [[a for a in made._observe()[1]["atoms"] if a.startswith("inside")]
                  for made in (seeing, oracle)]
        tidy = [made._observe()[1]["tidy"] for made in (seeing, oracle)]
    finally:
        seeing.close()
        oracle.close()
    assert tidy[0] == tidy[1]  # the same world
    assert inside[1] and not inside[0]
