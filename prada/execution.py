"""Closed-loop execution: plan, act in a world, observe, replan, until the goal or a step limit.

A world is anything with a ``state`` and a ``step(action) -> State`` method; a rule set can
serve as one (:class:`nidrules.rollout.RuleSetWorld`, which samples each action's outcome
from its rules).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from nidrules import Action, State

from .planners import Plan, Planner
from .rewards import Reward


class World(Protocol):
    state: State

    def step(self, action: Action) -> State:
        ...


@dataclass
class Episode:
    success: bool
    steps: int
    discounted_reward: float
    plan_seconds: list[float] = field(default_factory=list)
    actions: list[Action] = field(default_factory=list)
    stopped: str | None = None  # why the planner took no action, if it stopped early


def timed_plan(planner: Planner, start, reward: Reward, rng: np.random.Generator,
               previous: Plan | None = None) -> tuple[Plan, float]:
    """One closed-loop step's planning call (replanning from ``previous``) and its seconds."""
    t0 = time.perf_counter()
    plan = planner.plan(start, reward, rng, previous)
    return plan, time.perf_counter() - t0


def run_episode(planner: Planner, world: World, reward: Reward, signature, max_steps: int,
                rng: np.random.Generator) -> Episode:
    """Plan and act until the reward is maximal, ``max_steps`` actions were taken or the
    planner finds no action that earns reward.

    Not :func:`nidrules.rollout.rollout`: a plan depends on the reward and on the last plan,
    and the episode stops at the goal or when no action earns reward, not after a budget."""
    episode = Episode(False, 0, 0.0)
    previous: Plan | None = None
    for t in range(max_steps):
        if reward.achieved(world.state, signature):
            episode.success = True
            return episode
        plan, seconds = timed_plan(planner, world.state, reward, rng, previous)
        episode.plan_seconds.append(seconds)
        if plan.action is None:
            episode.stopped = plan.reason
            break
        state = world.step(plan.action)
        episode.actions.append(plan.action)
        episode.steps = t + 1
        episode.discounted_reward += reward.discount**t * reward(state, signature)
        previous = plan
    episode.success = reward.achieved(world.state, signature)
    return episode
