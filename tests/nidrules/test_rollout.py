"""The rollout loop (nidrules.rollout): states chained, budgets kept, explorers shown what
happened, and the random numbers drawn in the order of the loops it replaced."""

import numpy as np
import pytest

from nidrules import Action, Atom, State, Transition
from nidrules.evaluation import Domain, sample_transitions
from nidrules.rollout import (
    Decision,
    RandomExplorer,
    RuleSetWorld,
    explore_rule_set,
    random_starts,
    rollout,
    rollouts,
)
from nidrules.rules import flip_one_atom
from nidrules.simulate import sample_trajectory

TICK, TOCK = Action("tick", ()), Action("tock", ())


class Counter:
    """A world whose state names how many steps were taken since the start it was put in;
    ``observed=False``: nobody looks at it."""

    def __init__(self, observed: bool = True) -> None:
        self.observed = observed
        self.n = 0

    def reset(self, start: int) -> None:
        self.n = start

    def actions(self) -> list[Action]:
        return [TICK, TOCK]

    def step(self, action: Action) -> int:
        self.n += 1
        return self.n

    def observe(self) -> State | None:
        return counted(self.n) if self.observed else None


def counted(n: int) -> State:
    return State(frozenset({Atom("at", (f"n{n}",))}))


class Recorder:
    """A random explorer that records, in order, the states it chose in and the transitions
    it was shown."""

    def __init__(self) -> None:
        self.events: list[tuple[str, object]] = []

    def choose(self, state, actions, rng) -> Decision:
        self.events.append(("choose", state))
        return RandomExplorer().choose(state, actions, rng)

    def observe(self, transition: Transition) -> None:
        self.events.append(("observe", transition))


def test_each_step_starts_where_the_last_one_ended():
    """Catches a loop that never advances its state (every transition from the episode's
    first state) and one that records the state after the action as the state before."""
    env = Counter()
    env.reset(0)
    steps = list(rollout(env, RandomExplorer(), 4, np.random.default_rng(0)))
    assert [s.state for s in steps] == [counted(k) for k in range(4)]
    assert [s.next_state for s in steps] == [counted(k) for k in range(1, 5)]
    assert [s.outcome for s in steps] == [1, 2, 3, 4]


def test_the_explorer_is_shown_each_transition_before_it_chooses_again():
    """Catches an explorer never shown the transitions, one shown them only after the
    episode (REX would choose from counts that miss its own last steps), and one shown the
    transitions of another step."""
    env, explorer = Counter(), Recorder()
    env.reset(0)
    steps = list(rollout(env, explorer, 3, np.random.default_rng(1)))
    expected = []
    for s in steps:
        expected += [("choose", s.state), ("observe", s.transition)]
    assert explorer.events == expected


def test_an_unobserved_world_shows_the_explorer_nothing():
    """Catches a loop that shows the explorer transitions of states nobody observed (a
    random explorer in pybullet without a perception), and a step whose transition is made
    up of missing states."""
    env, explorer = Counter(observed=False), Recorder()
    env.reset(0)
    steps = list(rollout(env, explorer, 3, np.random.default_rng(2)))
    assert explorer.events == [("choose", None)] * 3
    assert [s.outcome for s in steps] == [1, 2, 3]
    with pytest.raises(ValueError, match="not observed"):
        _ = steps[0].transition


def test_episodes_keep_the_total_budget_and_draw_no_start_after_it():
    """With a total budget the episodes are full but the last, which takes what is left;
    no start is taken once the budget is spent. Catches an episode one step too long or too
    short, a trailing empty episode, and a loop that takes one start too many (with random
    starts, a draw that shifts every number the caller's generator gives later)."""
    taken: list[int] = []

    def starts():
        for k in range(0, 1000, 100):
            taken.append(k)
            yield k

    env = Counter()
    rng = np.random.default_rng(3)
    for total, lengths in ((10, [4, 4, 2]), (8, [4, 4]), (1, [1])):
        taken.clear()
        episodes = rollouts(env, RandomExplorer(), starts(), 4, rng, total)
        assert [len(e) for e in episodes] == lengths
        assert taken == [100 * k for k in range(len(lengths))]
        assert [e[0].state for e in episodes] == [counted(k) for k in taken]  # reset to each
    assert rollouts(env, RandomExplorer(), starts(), 4, rng, 0) == []


def test_without_a_total_every_start_gets_a_full_episode():
    """Catches a loop that stops before the starts run out, or shortens episodes, when no
    total budget is given."""
    episodes = rollouts(Counter(), RandomExplorer(), [0, 10, 20], 3, np.random.default_rng(4))
    assert [len(e) for e in episodes] == [3, 3, 3]
    assert [e[-1].next_state for e in episodes] == [counted(3), counted(13), counted(23)]
    with pytest.raises(ValueError, match="at least one action"):
        rollouts(Counter(), RandomExplorer(), [0], 0, np.random.default_rng(4))


def reference_trajectory(rules, state, steps, rng):
    """The random-action loop as first written: the actions of the start state, then per
    step a uniformly random one and its sampled successor, from one generator."""
    actions = rules.ground_actions(state)
    states, taken = [state], []
    for _ in range(steps):
        action = actions[int(rng.integers(len(actions)))]
        states.append(rules.sample(states[-1], action, rng, flip_one_atom))
        taken.append(action)
    return states, taken


def test_random_actions_draw_the_numbers_of_the_first_loop(robot, robot_state):
    """sample_trajectory through the rollout draws the same numbers in the same order as the
    loop it replaced: the same trajectory, and the generator left in the same state.
    Catches the outcome drawn before the action, a separate generator for the world, and a
    noise model other than the one asked for."""
    new, old = np.random.default_rng(5), np.random.default_rng(5)
    traj = sample_trajectory(robot, robot_state, 60, new)
    states, actions = reference_trajectory(robot, robot_state, 60, old)
    assert list(traj.states) == states and list(traj.actions) == actions
    assert new.integers(1 << 30) == old.integers(1 << 30)


def test_random_episodes_draw_each_start_before_its_episode(robot, robot_state):
    """Episodes from random starts: each start is drawn just before its episode, from the
    one generator, and the last episode takes what is left. Catches starts taken in turn
    rather than at random, all starts drawn up front, and a start drawn after the last
    episode."""
    starts = (robot_state, robot_state.replace_atoms(robot_state.atoms
                                                     - {Atom("on", ("a", "b"))}))
    old = np.random.default_rng(6)
    expected = []
    while len(expected) < 45:
        start = starts[int(old.integers(len(starts)))]
        states, actions = reference_trajectory(robot, start, min(20, 45 - len(expected)), old)
        expected += [Transition(s, a, t)
                     for s, a, t in zip(states[:-1], actions, states[1:], strict=True)]
    new = np.random.default_rng(6)
    assert sample_transitions(Domain("robot", robot, starts), 45, new) == expected
    assert new.integers(1 << 30) == old.integers(1 << 30)


def test_explore_rule_set_samples_with_the_given_noise(robot, robot_state):
    """The rule-set world draws a noise outcome with the noise model asked for. Catches a
    world that ignores it (the default keep_state): a noise outcome then changes nothing."""
    flips = explore_rule_set(robot, [robot_state], 300, RandomExplorer(),
                             np.random.default_rng(7), 20, flip_one_atom)
    world = RuleSetWorld(robot, robot_state, np.random.default_rng(7))
    kept = rollouts(world, RandomExplorer(), random_starts([robot_state], world.rng), 20,
                    world.rng, 300)
    kept = [s for e in kept for s in e]

    def unexplained(steps):
        """Steps that changed the state to no outcome of the covering rule."""
        return sum(s.next_state != s.state and all(
            o.atoms != s.next_state.atoms for o, _ in robot.successors(s.state, s.action).outcomes)
            for s in steps)

    assert unexplained(flips) > 0 and unexplained(kept) == 0
