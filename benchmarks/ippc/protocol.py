"""The competition's protocol on one problem: rounds from the problem's start, each ending at
the goal, at the step limit, or when the policy takes no action (a dead end, or no plan),
against the rule set's exact semantics; a round is a success when it ends at the goal.

IPPC-2006/2008 ran 30 rounds a problem and counted the rounds that reached the goal; a round
there ended at the goal or when the planner's time ran out. Here the limit is a number of
steps (``--steps``), the same for every planner, and time is measured per decision.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from scipy.stats import binomtest

from nidrules import Goal, RuleSet, State
from nidrules.rollout import RuleSetWorld
from prada.planners import DEFAULT_REACH, Plan, Planner, make_planner
from prada.rewards import GoalReward, Reward

from .replanning import SEARCH_SECONDS, AllOutcomesReplanner

PLANNERS = ("prada", "aprada", "uct", "sst", "ff-replan", "random")
OPTIMUM = "optimum"  # value iteration's record, beside the planners'


@dataclass(frozen=True)
class PlannerSettings:
    """How the toolkit's planners plan here (``None``: each planner's own default)."""

    horizon: int | None = None
    samples: int | None = None
    reach: int | None = DEFAULT_REACH
    search_seconds: float = SEARCH_SECONDS  # FF-Replan's method: a classical search's limit


class RandomPolicy(Planner):
    """An applicable action drawn uniformly (one covered by the default rule is not
    applicable); no action in a dead end."""

    name = "random"

    def __init__(self, rules: RuleSet) -> None:
        self.rules = rules

    def plan(self, start: State, reward: Reward, rng: np.random.Generator,
             previous: Plan | None = None) -> Plan:
        applicable = [a for a in self.rules.ground_actions(start)
                      if not self.rules.covering(start, a).rule.is_default]
        if not applicable:
            return Plan([], 0.0, reason="no action applies")
        return Plan([applicable[int(rng.integers(len(applicable)))]], 0.0)


def make_policy(name: str, rules: RuleSet, goal: Goal, start: State,
                settings: PlannerSettings) -> Planner:
    """A fresh policy for one round (FF-Replan's keeps its plan across a round's steps)."""
    if name == "ff-replan":
        return AllOutcomesReplanner(rules, goal, start, settings.search_seconds)
    if name == "random":
        return RandomPolicy(rules)
    return make_planner(name, rules, settings.horizon, settings.samples,
                        reach=settings.reach)


@dataclass(frozen=True)
class Rounds:
    """A planner's rounds on a problem: successes of ``rounds``, the success rate's 95%
    interval (Wilson's), mean steps of the successful rounds, and seconds per decision."""

    successes: int
    rounds: int
    low: float
    high: float
    steps: float | None
    seconds_per_decision: float | None

    @property
    def success(self) -> float:
        return self.successes / self.rounds


def play_round(policy: Planner, rules: RuleSet, start: State, goal: Goal, steps: int,
               seed: np.random.SeedSequence) -> tuple[bool, int, list[float]]:
    """One round: (reached the goal, steps taken, seconds of each decision). The world and
    the policy draw from two children of ``seed``: every policy meets the same outcome draws
    (common random numbers)."""
    world_seed, policy_seed = seed.spawn(2)
    world = RuleSetWorld(rules, start, np.random.default_rng(world_seed))
    rng = np.random.default_rng(policy_seed)
    reward = GoalReward(goal)
    seconds: list[float] = []
    previous: Plan | None = None
    for t in range(steps):
        if goal.holds(world.state, rules.signature):
            return True, t, seconds
        t0 = time.perf_counter()
        plan = policy.plan(world.state, reward, rng, previous)
        seconds.append(time.perf_counter() - t0)
        if plan.action is None:
            return False, t, seconds
        world.step(plan.action)
        previous = plan
    return goal.holds(world.state, rules.signature), steps, seconds


def play_rounds(name: str, rules: RuleSet, start: State, goal: Goal, steps: int, rounds: int,
                settings: PlannerSettings, seed: np.random.SeedSequence) -> Rounds:
    """``rounds`` rounds of the planner ``name``, round k drawing from ``seed``'s k-th child
    (the same worlds' draws for every planner)."""
    successes, lengths, seconds = 0, [], []
    for k in range(rounds):  # not seed.spawn, which moves on: each planner gets the same
        child = np.random.SeedSequence(seed.entropy, spawn_key=(*seed.spawn_key, k))
        policy = make_policy(name, rules, goal, start, settings)
        reached, taken, decisions = play_round(policy, rules, start, goal, steps, child)
        successes += reached
        if reached:
            lengths.append(taken)
        seconds += decisions
    interval = binomtest(successes, rounds).proportion_ci(0.95, method="wilson")
    return Rounds(successes, rounds, float(interval.low), float(interval.high),
                  float(np.mean(lengths)) if lengths else None,
                  float(np.mean(seconds)) if seconds else None)
