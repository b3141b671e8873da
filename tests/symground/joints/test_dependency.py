"""Sec. 6.4: the joint dependency belief (its prior, posterior, outcome model and graph) and the
segment borders of force profiles."""

import numpy as np
import pytest

from symground.experiments import joints
from symground.joints import JointDependencyBelief, dependency_prior, segment_borders
from symground.strategies import MaxCE


def test_force_profile_has_change_points_at_the_window(world):
    world.reset(np.zeros(4))
    trace = world.sweep(1)
    lo, hi = world.ranges()[1]
    borders = segment_borders(trace.positions, trace.torques, lo, hi)
    cells = np.argsort(borders)[-2:]
    at = lo + (cells + 0.5) / len(borders) * (hi - lo)
    assert np.allclose(np.sort(np.degrees(at)), [60, 80], atol=4)
    assert borders[cells].min() > 0.3


def test_virtual_friction_recovers_a_known_friction():
    # a joint of inertia 0.5 pushed by a torque that grows, against a friction that changes
    # from 0.2 to 0.6 half way: Eq. 6.19 reads the friction off the motion; the raw torque
    # (catches a signal that still carries the applied torque's ramp) does not
    from symground.joints.dependency import virtual_friction

    dt, inertia = 0.01, 0.5
    tau = np.linspace(1.0, 2.0, 201)
    friction = np.where(np.arange(201) < 100, 0.2, 0.6)
    v = np.zeros(202)
    v[0] = 0.3
    for t in range(201):  # exact energy balance per step
        v[t + 1] = np.sqrt(v[t] ** 2 + 2.0 * (tau[t] - friction[t]) * v[t] * dt / inertia)
    q = np.concatenate([[0.0], np.cumsum(v * dt)])  # positions, one more than velocities
    cf = virtual_friction(q, np.concatenate([[tau[0]], tau, [tau[-1]]]), inertia, dt)
    assert np.allclose(cf[:-1], friction[:len(cf) - 1], atol=1e-9)


def test_virtual_friction_sees_fewer_spurious_borders_than_the_torque(world):
    world.reset(np.zeros(4))
    trace = world.sweep(1)  # the key, its window at 60-80 degrees
    lo, hi = world.ranges()[1]
    cells = np.degrees(lo + (np.arange(400) + 0.5) / 400 * (hi - lo))
    near = (np.abs(cells - 60) < 9) | (np.abs(cells - 80) < 9)
    mass = {}
    for signal in ("friction", "torque"):
        b = segment_borders(trace.positions, trace.torques, lo, hi, signal=signal,
                            inertia=world.specs[1].inertia)
        mass[signal] = (b[near].sum(), b[~near].sum())
        assert b[near].sum() > 1.0  # both find the window's two borders
    assert mass["friction"][1] < mass["torque"][1]


def test_prior_of_eq_6_18():
    pos = np.array([[0, 0, 0], [1, 0, 0], [3, 0, 0]], dtype=float)
    prior = dependency_prior(pos)
    assert np.allclose(prior[:, 3], 0.7) and np.allclose(np.diag(prior[:, :3]), 0)
    assert prior[0, 1] / prior[0, 2] == pytest.approx(3.0)  # 1 / distance
    assert np.allclose(prior.sum(1), 1)


def test_posterior_learns_a_dependency_and_counts_each_observation_once():
    pos = np.array([[0, 0, 0], [0.3, 0, 0], [5, 0, 0]], dtype=float)
    ranges = np.array([[0, 1.0], [0, 1.0], [0, 1.0]])
    borders = np.zeros((3, 100))
    borders[1, 50] = 1.0  # joint 1 has a segment border in the middle
    belief = JointDependencyBelief(pos, ranges, borders)
    rng = np.random.default_rng(0)
    for _ in range(12):  # joint 0 is unlocked exactly when joint 1 is in its upper half
        q = rng.uniform(0, 1, 3)
        belief.update(np.append(q, 0), int(q[1] < 0.5))
    post = belief.hypothesis_posterior()
    assert post[0, 1] > 0.9
    # the independent model's evidence is the plain Dirichlet-multinomial of the counts
    k = int(belief.state.sum())
    from scipy.special import betaln
    a = belief.alpha[0]  # the authors' concentration 0.1 by default
    assert a == pytest.approx(0.1)
    assert belief.log_marginal[0, 3] == pytest.approx(betaln(a + k, a + 12 - k) - betaln(a, a))


def test_outcome_model_and_strategy_pick_configuration_and_joint():
    pos = np.random.default_rng(1).random((4, 3))
    borders = np.zeros((4, 50))
    borders[:, 25] = 0.9  # every joint has a likely segment border in the middle
    belief = JointDependencyBelief(pos, np.tile([0.0, 1.0], (4, 1)), borders)
    belief.update(np.array([0.2, 0.8, 0.1, 0.5, 0]), 1)
    cand = joints.candidates(belief.ranges, 30, np.random.default_rng(0))
    model = belief.outcome_model(cand)
    assert model.log_likelihood.shape == (120, 2, 5)
    H = belief.entropies()
    assert np.allclose(model.offset, H.sum() - H[cand[:, -1].astype(int)])
    assert np.allclose(model.mass.sum(1), 1)
    idx = MaxCE().query(belief, cand, np.random.default_rng(0))
    assert int(cand[idx, -1]) == 0  # only joint 0 has an observation to compare with


def test_dependency_graph(tmp_path):
    from symground.joints import draw_graph
    belief = JointDependencyBelief(np.eye(3), np.tile([0.0, 1.0], (3, 1)))
    g = belief.graph()
    assert set(g.nodes) == {0, 1, 2} and g.has_edge(1, 0)
    assert g.nodes[0]["independent"] == pytest.approx(0.7)
    draw_graph(g, tmp_path / "g.png")
    assert (tmp_path / "g.png").read_bytes()[:4] == b"\x89PNG"
