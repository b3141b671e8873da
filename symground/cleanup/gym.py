"""The cleanup world as a Gymnasium environment (``symground/Cleanup-v0``), so that a
reinforcement-learning user can drive it: pybullet in DIRECT mode, the motor primitives as
discrete actions, the robot's relational state as observation.

* **Actions**: ``Discrete(2 n)`` over the scene's n objects (the movable ones, then the blue
  and the red tray): action k < n is ``grab`` of object k, action n + k ``puton`` object k.
* **Observations**: ``MultiBinary(len(atoms))``, one entry per ground atom the cleanup's
  vocabulary has over the n object slots (:attr:`CleanupEnv.atoms`, the names in order),
  1 where the perception sees it: the oracle's ``inside`` by default, or a learned symbol
  (``symbol=``: a saved :class:`~symground.grounding.GroundedSymbol` file, thresholded at
  0.5). ``info["state"]`` is the same state as a :class:`nidrules.State`, ``info["atoms"]``
  its atoms written out, ``info["tidy"]`` the oracle's count of tidy objects.
* **Reward**: the oracle's count of objects inside their correct tray after the step (the
  thesis's per-step cleanup reward); the episode terminates when all are tidy and is cut
  short (truncated) after ``max_steps``.
* ``render_mode="rgb_array"``: :meth:`render` returns the scene's picture (height, width, 3).

A start is a feasible scene of ``objects`` balls and boxes, sampled (:func:`worlds.cleanup.
cleanup_pool`) from the seed that ``reset(seed=...)`` gives or the environment's own
generator draws; the hand's noise has its own generator, from the same seed.
"""

from __future__ import annotations

import itertools
from pathlib import Path

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from nidrules import Action, Atom, State
from worlds.cleanup import CleanupParams, cleanup_pool, cleanup_reward
from worlds.hand import ManipulationWorld
from worlds.render import Camera, snapshot

from ..grounding import GroundedSymbol
from .domain import execute, signature
from .perception import Perception

ENV_ID = "symground/Cleanup-v0"


class CleanupEnv(gym.Env):
    """The cleanup world (module docstring)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 4}

    def __init__(self, objects: int = 3, max_steps: int = 10, symbol: str | Path | None = None,
                 render_mode: str | None = None, camera: Camera | None = None) -> None:
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"unknown render_mode {render_mode!r}; expected None or "
                             "'rgb_array'")
        self.params = CleanupParams(objects=objects)
        self.max_steps = max_steps
        self.render_mode = render_mode
        self.camera = camera or Camera()
        self.perception = (Perception.oracle() if symbol is None
                           else Perception(GroundedSymbol.load(symbol)))
        self.names = [f"o{k}" for k in range(1, objects + 1)] + ["blue_tray", "red_tray"]
        self.atoms = _vocabulary(self.names)
        self._index = {a: k for k, a in enumerate(self.atoms)}
        self.action_space = spaces.Discrete(2 * len(self.names))
        self.observation_space = spaces.MultiBinary(len(self.atoms))
        self._world: ManipulationWorld | None = None
        self._steps = 0

    def action(self, k: int) -> Action:
        """The symbolic action of action index ``k``."""
        n = len(self.names)
        return Action("grab" if k < n else "puton", (self.names[k % n],))

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        scene_seed, hand_seed = (int(x) for x in self.np_random.integers(2**31, size=2))
        scene = cleanup_pool(1, scene_seed, self.params)[0]
        if [o.name for o in scene.objects] != self.names:
            raise RuntimeError(f"the sampled scene's objects are {[o.name for o in scene.objects]}"
                               f", not the environment's {self.names}")
        if self._world is None:
            self._world = ManipulationWorld(np.random.default_rng(hand_seed))
        self._world.rng = np.random.default_rng(hand_seed)
        self._world.build(scene)
        self._steps = 0
        return self._observe()

    def step(self, action):
        if self._world is None:
            raise RuntimeError("call reset() before step()")
        if not self.action_space.contains(action):
            raise ValueError(f"{action!r} is no action of this environment; expected an "
                             f"integer in [0, {self.action_space.n})")
        result = execute(self._world, self.action(int(action)))
        self._steps += 1
        observation, info = self._observe()
        info["success"] = bool(result.success)
        reward = float(info["tidy"])
        terminated = info["tidy"] == self.params.objects
        truncated = not terminated and self._steps >= self.max_steps
        return observation, reward, terminated, truncated, info

    def _observe(self) -> tuple[np.ndarray, dict]:
        scene = self._world.scene()
        state = self.perception(scene, self._world.held_name).state
        observation = np.zeros(len(self.atoms), dtype=np.int8)
        for atom in state.atoms:
            if atom in self._index:
                observation[self._index[atom]] = 1
        return observation, {"state": state, "atoms": sorted(map(str, state.atoms)),
                             "tidy": cleanup_reward(scene)}

    def render(self):
        if self.render_mode != "rgb_array" or self._world is None:
            return None
        return snapshot(self._world, self.camera)

    def close(self) -> None:
        if self._world is not None:
            self._world.close()
            self._world = None


def _vocabulary(names: list[str]) -> list[Atom]:
    """Every ground atom of the cleanup's primitive predicates over the object slots."""
    atoms = []
    for d in signature().primitive("predicate"):
        for args in itertools.product(names, repeat=d.arity):
            if len(set(args)) == len(args):
                atoms.append(Atom(d.name, args))
    return atoms


def state_of(env: CleanupEnv, observation: np.ndarray) -> State:
    """The relational state an observation vector stands for."""
    return State(frozenset(env.atoms[k] for k in np.flatnonzero(observation)),
                 objects=env.names)


def register() -> None:
    """Register ``symground/Cleanup-v0`` with Gymnasium (done on importing this module, which
    ``gymnasium.make("symground.cleanup.gym:symground/Cleanup-v0")`` does itself)."""
    if ENV_ID not in gym.registry:
        gym.register(id=ENV_ID, entry_point="symground.cleanup.gym:CleanupEnv")


register()
