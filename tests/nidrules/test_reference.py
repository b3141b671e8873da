"""Differential test: the fast semantics agree with the brute-force reference."""

import numpy as np
import pytest

from nidrules import Action, reference, sample_trajectory


def test_fast_and_reference_likelihoods_agree(robot, robot_state):
    rng = np.random.default_rng(11)
    traj = sample_trajectory(robot, robot_state, 150, rng)
    for t in traj.transitions():
        assert robot.likelihood(t.state, t.action, t.next_state) == pytest.approx(
            reference.likelihood(robot, t.state, t.action, t.next_state), rel=1e-12, abs=0)
        fast_rule = robot.covering(t.state, t.action)
        ref_rule, ref_sub = reference.covering(robot, t.state, t.action)
        assert fast_rule.rule == ref_rule and fast_rule.substitution == ref_sub


def test_fast_and_reference_derived_predicates_agree(robot, robot_state):
    rng = np.random.default_rng(5)
    traj = sample_trajectory(robot, robot_state, 60, rng)
    for s in traj.states:
        view = robot.signature.view(s)
        atoms, functions = reference.complete(robot.signature, s)
        assert set(view.atoms) == atoms
        assert {tuple(k): v for k, v in view.functions.items()} == {
            tuple(k): v for k, v in functions.items()}
    assert Action("grab", ("a",)) in robot.ground_actions(robot_state)
