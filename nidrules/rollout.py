"""Acting in a world step by step: one loop for random experience and for exploration.

An :class:`Environment` offers the actions that can be taken now, takes one, and shows what
is observed (a state, or nothing where no one looks); an :class:`Explorer` chooses each action
and is shown each observed transition before it chooses the next. :func:`rollout` is one
episode, :func:`rollouts` episodes from a sequence of starts within a total budget.
:class:`RuleSetWorld` is a rule set used as the world, and :func:`explore_rule_set` runs
episodes in it from random start states.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from typing import Generic, Protocol, TypeVar

import numpy as np

from .data import Transition
from .logic import Action, State
from .rules import NoiseModel, RuleSet, flip_one_atom, keep_state

StartT = TypeVar("StartT", contravariant=True)
OutcomeT = TypeVar("OutcomeT", covariant=True)
RecordT = TypeVar("RecordT")


@dataclass(frozen=True)
class Decision:
    """A chosen action and how it was chosen (``random``, or an explorer's own kinds, such as
    REX's ``direct``, ``planned`` and ``wander``), with the count of the chosen pair (NaN when
    not counted)."""

    action: Action
    kind: str
    count: float = float("nan")


class Explorer(Protocol):
    """Chooses actions and learns from what they did."""

    def choose(self, state: State | None, actions: Sequence[Action],
               rng: np.random.Generator) -> Decision: ...

    def observe(self, transition: Transition) -> None: ...


class RandomExplorer:
    """Uniformly random actions (the state is not looked at: it may be ``None``)."""

    def choose(self, state: State | None, actions: Sequence[Action],
               rng: np.random.Generator) -> Decision:
        return Decision(actions[int(rng.integers(len(actions)))], "random")

    def observe(self, transition: Transition) -> None:
        pass


class Environment(Protocol[StartT, OutcomeT]):
    """A world to act in: put it in a start, ask what can be done now, do it (the world's own
    record of the step comes back), and look (``None``: the state is not observed)."""

    def reset(self, start: StartT) -> None: ...

    def actions(self) -> Sequence[Action]: ...

    def step(self, action: Action) -> OutcomeT: ...

    def observe(self) -> State | None: ...


@dataclass(frozen=True)
class RolloutStep(Generic[RecordT]):
    """One action of a rollout: the observed state before and after (``None``: not
    observed), the decision, and the environment's record of the step."""

    state: State | None
    decision: Decision
    outcome: RecordT
    next_state: State | None

    @property
    def action(self) -> Action:
        return self.decision.action

    @property
    def transition(self) -> Transition:
        """(s, a, s') as observed."""
        if self.state is None or self.next_state is None:
            raise ValueError("the states of this step were not observed")
        return Transition(self.state, self.action, self.next_state)


def rollout(env: Environment, explorer: Explorer, steps: int, rng: np.random.Generator
            ) -> Iterator[RolloutStep]:
    """``steps`` actions in ``env`` from where it is, each chosen by ``explorer`` among the
    actions available then; every transition whose states were both observed is shown to the
    explorer before it chooses again. ``rng`` draws the explorer's choices."""
    state = env.observe()
    for _ in range(steps):
        decision = explorer.choose(state, env.actions(), rng)
        outcome = env.step(decision.action)
        next_state = env.observe()
        if state is not None and next_state is not None:
            explorer.observe(Transition(state, decision.action, next_state))
        yield RolloutStep(state, decision, outcome, next_state)
        state = next_state


def rollouts(env: Environment, explorer: Explorer, starts: Iterable, length: int,
             rng: np.random.Generator, total: int | None = None) -> list[list[RolloutStep]]:
    """Episodes of ``length`` actions (:func:`rollout`), one from each start in turn, until
    the starts run out or ``total`` actions were taken (the last episode may be shorter).

    The next start is taken from ``starts`` only when an episode is to begin, so starts
    drawn at random (:func:`random_starts`) draw nothing after the last episode."""
    if length < 1:
        raise ValueError(f"an episode takes at least one action, got length {length}")
    episodes: list[list[RolloutStep]] = []
    left = float("inf") if total is None else total
    if left <= 0:
        return episodes
    for start in starts:
        env.reset(start)
        episode = list(rollout(env, explorer, int(min(length, left)), rng))
        episodes.append(episode)
        left -= len(episode)
        if left <= 0:
            break
    return episodes


def random_starts(starts: Sequence, rng: np.random.Generator) -> Iterator:
    """Starts drawn uniformly from ``starts``, each one when it is asked for."""
    while True:
        yield starts[int(rng.integers(len(starts)))]


@dataclass
class RuleSetWorld:
    """A world whose dynamics are a rule set: each action's successor is sampled from the
    rules with ``rng``; the noise outcome leaves the state unchanged unless another noise
    model is given. The state is always observed."""

    rules: RuleSet
    state: State
    rng: np.random.Generator
    noise: NoiseModel = keep_state

    def reset(self, start: State) -> None:
        self.state = start

    def actions(self) -> list[Action]:
        return self.rules.ground_actions(self.state)

    def step(self, action: Action) -> State:
        self.state = self.rules.sample(self.state, action, self.rng, self.noise)
        return self.state

    def observe(self) -> State:
        return self.state


def explore_rule_set(rules: RuleSet, starts: Sequence[State], total: int, explorer: Explorer,
                     rng: np.random.Generator, episode: int,
                     noise: NoiseModel = flip_one_atom) -> list[RolloutStep]:
    """``total`` actions chosen by ``explorer`` in the world of ``rules`` (:class:`RuleSetWorld`
    with ``noise``), in episodes of ``episode`` actions, each from a start state drawn at
    random from ``starts``; one generator draws the starts, the choices and the outcomes."""
    world = RuleSetWorld(rules, starts[0], rng, noise)
    episodes = rollouts(world, explorer, random_starts(starts, rng), episode, rng, total)
    return [step for steps in episodes for step in steps]
