"""The pybullet cleanup world in the rollout loop (symground.cleanup.environment) and stage
2's experience gathered through it (stages.gather_experience)."""

import numpy as np

from nidrules import Transition
from nidrules.rollout import Decision
from symground.cleanup.environment import ManipulationEnvironment
from symground.cleanup.perception import Perception
from symground.cleanup.stages import gather_experience, perceive
from worlds.cleanup import CleanupParams, cleanup_pool
from worlds.hand import ManipulationWorld


class Looking:
    """Random actions that say they looked (kind ``direct``), recording what they were
    shown: the states they chose in and the transitions."""

    def __init__(self) -> None:
        self.states: list = []
        self.shown: list[Transition] = []

    def choose(self, state, actions, rng) -> Decision:
        self.states.append(state)
        return Decision(actions[int(rng.integers(len(actions)))], "direct")

    def observe(self, transition: Transition) -> None:
        self.shown.append(transition)


def test_an_explorer_sees_the_perceived_transitions_that_stage_two_learns_from():
    """The explorer is shown, step by step, the transitions that perceiving the recorded
    steps afterwards gives, and each step keeps the decision's kind. Catches a step whose
    next state is perceived before its primitive ran (or from the scene of the step
    before, which the world's final scene then contradicts), a hand whose holding is not
    read again after a primitive, and decisions recorded as random whatever the explorer
    said."""
    starts = cleanup_pool(2, 5, CleanupParams(objects=2))
    perception = Perception.oracle()
    explorer = Looking()
    with ManipulationWorld(np.random.default_rng(0)) as world:
        episodes = gather_experience(world, [(starts[0], None), (starts[1], "o1")], 3,
                                     np.random.default_rng(1), total=5, explorer=explorer,
                                     perception=perception)
        last = episodes[-1][-1]
        assert (last.next_scene, last.next_held) == (world.scene(), world.held_name)
    assert [len(e) for e in episodes] == [3, 2]
    assert explorer.shown == perceive(episodes, perception)
    assert explorer.states == [t.state for t in explorer.shown]
    assert any(t.next_state != t.state for t in explorer.shown)  # something happened
    assert {s.decision for e in episodes for s in e} == {"direct"}
    done = [s for e in episodes for s in e if s.result.success]  # here: putting o1 down
    assert done and all(s.next_held == (s.action.args[0] if s.action.name == "grab" else None)
                        for s in done)


def test_without_a_perception_nothing_is_observed():
    """Random actions need no perception: the explorer chooses from no state and is shown
    nothing. Catches an environment that perceives through a default (the oracle) when no
    perception is given."""
    starts = cleanup_pool(1, 5, CleanupParams(objects=2))
    explorer = Looking()
    with ManipulationWorld(np.random.default_rng(0)) as world:
        env = ManipulationEnvironment(world)
        env.reset((starts[0], None))
        assert env.observe() is None
        episodes = gather_experience(world, [(starts[0], None)], 3, np.random.default_rng(1),
                                     explorer=explorer)
    assert explorer.states == [None] * 3 and explorer.shown == []
    assert len(episodes[0]) == 3
