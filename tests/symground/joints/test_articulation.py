"""Articulation fits: the joint type and axis of noisy trajectories, friction and a limit."""

import numpy as np
import pytest

from symground.joints.articulation import fit, fit_circle, friction_and_limit


def test_fits_recover_the_type_and_axis_of_noisy_trajectories():
    rng = np.random.default_rng(0)
    t = np.linspace(0, 1, 200)[:, None]
    axis = np.array([0.6, 0.8, 0.0])
    line = np.array([1.0, 2.0, 0.5]) + 0.3 * t * axis + 0.001 * rng.standard_normal((200, 3))
    f = fit(line)
    assert f.kind == "prismatic" and abs(f.axis @ axis) > 0.999
    assert f.coordinate[-1] == pytest.approx(0.3, abs=0.01)
    angle = 1.2 * t[:, 0]
    centre, radius = np.array([0.0, 1.0, 0.5]), 0.25
    arc = centre + radius * np.stack([np.cos(angle), np.sin(angle), 0 * angle], 1)
    arc += 0.001 * rng.standard_normal(arc.shape)
    f = fit(arc)
    assert f.kind == "revolute" and abs(f.axis[2]) > 0.999
    assert f.coordinate[-1] == pytest.approx(1.2, abs=0.03)
    c, _, r, _ = fit_circle(arc)
    assert np.allclose(c, centre, atol=0.01) and r == pytest.approx(radius, abs=0.005)
    assert fit(np.ones((50, 3)) + 1e-4 * rng.standard_normal((50, 3))).kind == "rigid"


def test_friction_and_a_limit_from_a_point_mass_with_friction():
    dt, push = 0.01, 20
    v = np.concatenate([np.linspace(0, 1.0, push), 1.0 - 2.0 * np.arange(100) * dt])
    v = np.maximum(v, 0.0)  # coasting at 2 m/s^2 until it stops by itself
    s = np.cumsum(v) * dt
    friction, limit = friction_and_limit(s, dt, push)
    assert friction == pytest.approx(2.0, rel=0.05) and limit is None
    cut = np.where(s > 0.2, 0.2, s)  # the same motion stopped by a limit at 0.2
    friction, limit = friction_and_limit(cut, dt, push)
    assert limit == pytest.approx(0.2)
