"""Sec. 6.1: the belief with nil values and its entropies, the articulation fits, the pushed
room in pybullet, and the existence experiment."""

import json
import math

import numpy as np
import pytest

from symground.cli import main
from symground.experiments import existence
from symground.joints.articulation import fit, fit_circle, friction_and_limit
from symground.joints.existence import (
    PRISMATIC,
    ROTATIONAL,
    STATIC,
    ExistencePrior,
    ExpectedHatChange,
    JointExistenceBelief,
    MaxHatEntropy,
    ObjectBelief,
    Observation,
    RoundRobin,
)
from worlds.articulated import RoomObject, RoomWorld


def h(ps):
    return -sum(p * math.log(p) for p in ps if p > 0)


def gauss(sd):
    return 0.5 * math.log(2 * math.pi * math.e * sd * sd)


def test_hat_entropy_and_eq_6_3_of_a_fresh_object_by_hand():
    prior = ExistencePrior()
    o = ObjectBelief(prior)
    theta_p = sum(gauss(s) for s in prior.prismatic_sd)  # metres and radians
    theta_r = sum(gauss(s) for s in prior.rotational_sd)
    # Eq. 6.4-6.7: H[O] + p(movable) H[J | movable] + p(J = p) H[theta_p] + p(J = r) H[theta_r]
    hand = h([0.5, 0.5]) + 0.5 * h([0.5, 0.5]) + 0.25 * theta_p + 0.25 * theta_r
    assert o.hat_entropy() == pytest.approx(hand)
    # Eq. 6.1: J's marginal with its nil value
    assert np.allclose(o.p_type(), [0.5, 0.25, 0.25])
    # Eq. 6.3: marginal entropies; a parameter's marginal mixes its posterior (weight 1/4)
    # with the narrow nil Gaussian at the same mean
    nil = prior.nil_width**2
    mixed = sum(gauss(math.sqrt(0.25 * s * s + 0.75 * nil))
                for s in prior.prismatic_sd + prior.rotational_sd)
    assert o.independent_entropy() == pytest.approx(h([0.5, 0.5]) + h([0.5, 0.25, 0.25])
                                                    + mixed)


def test_a_certainly_static_object_has_only_its_type_entropy():
    # catches an H-hat that counts the entropy of joint parameters that do not exist
    o = ObjectBelief(ExistencePrior(object_counts=(1e-9, 50.0)))
    m = o.p_movable()
    assert o.p_type()[0] == pytest.approx(1.0)
    assert o.hat_entropy() == pytest.approx(h([m, 1 - m]), abs=1e-6)
    assert o.hat_entropy() < 1e-6


def test_units_shift_every_parameter_entropy_by_their_log():
    # catches a unit factor applied to the means but not to the variances (or the reverse)
    si, cm = ObjectBelief(), ObjectBelief(ExistencePrior(prismatic_unit=100.0))
    shift = cm.parameter_entropy() - si.parameter_entropy()
    assert shift[0] == pytest.approx(3 * math.log(100.0)) and shift[1] == pytest.approx(0.0)
    for o in (si, cm):
        o.update(Observation(PRISMATIC, np.array([-0.1, 0.1, 0.9])))
    assert cm.mean[0] == pytest.approx(100.0 * si.mean[0])


def test_the_expected_change_counts_only_the_parameters_a_push_tends_to_show():
    # limits show only when a push runs into them: an object whose pushes never showed its
    # upper limit is expected to learn less about it than one whose pushes always did
    never, always = ObjectBelief(), ObjectBelief()
    for _ in range(6):
        never.update(Observation(PRISMATIC, np.array([np.nan, np.nan, 1.0])))
        always.update(Observation(PRISMATIC, np.array([-0.2, 0.2, 1.0])))
    never.var[:] = always.var  # the same uncertainty now
    gain = [o.hat_entropy() - o.expected_hat_after(PRISMATIC) for o in (never, always)]
    assert gain[0] < gain[1]


def test_updates_count_types_and_condition_the_parameters():
    o = ObjectBelief()
    o.update(Observation(STATIC))
    assert o.object_counts.tolist() == [1.0, 2.0] and o.pushes == 1
    var_before = o.var[0].copy()
    noise = o.noise[0]
    o.update(Observation(PRISMATIC, np.array([-0.1, np.nan, 0.8])))  # the upper limit unseen
    assert o.object_counts.tolist() == [2.0, 2.0] and o.joint_counts.tolist() == [2.0, 1.0]
    assert o.var[0][1] == var_before[1]  # not observed: unchanged
    post = 1 / (1 / var_before[0] + 1 / noise[0])
    assert o.var[0][0] == pytest.approx(post)
    assert o.mean[0][0] == pytest.approx(post * (-0.2 / var_before[0] - 0.1 / noise[0]))
    with pytest.raises(ValueError, match="kind is one of"):
        Observation(7)


def test_the_change_criterion_prefers_the_movable_object_as_in_fig_6_2():
    belief = JointExistenceBelief(2)
    for _ in range(5):
        belief.update([0], Observation(STATIC))
        belief.update([1], Observation(PRISMATIC, np.array([-0.2, 0.2, 1.0])))
    cand = np.array([[0], [1]])
    rng = np.random.default_rng(0)
    change = ExpectedHatChange().utilities(belief, cand, rng)
    assert change[1] > change[0] > 0
    # by hand for the static object: pushes show static with p = 6/7, then counts (1, 7)
    o = belief.objects[0]
    after_static = ObjectBelief(o.prior)
    after_static.object_counts = np.array([1.0, 7.0])
    assert o.after(STATIC).hat_entropy() == pytest.approx(after_static.hat_entropy())
    assert MaxHatEntropy().query(belief, cand, rng) == int(np.argmax(belief.hat_entropies()))
    belief.update([0], Observation(STATIC))
    assert RoundRobin().query(belief, cand, rng) == 1  # the least pushed


def test_outcome_model_is_the_dirichlet_predictive():
    belief = JointExistenceBelief(3)
    belief.update([1], Observation(ROTATIONAL, np.array([-0.8, 0.8, 2.0])))
    model = belief.outcome_model(np.array([[1], [2]]))
    # after y the posterior is the counts updated by y (catches a fixed-noise likelihood)
    post = model.posterior()
    assert np.allclose(post[0, ROTATIONAL], belief.objects[1].after(ROTATIONAL).p_type())
    assert np.allclose(model.mass, model.prior)  # p(y) = p(type)
    assert np.allclose((model.mass[:, :, None] * post).sum(1), model.prior)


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


@pytest.fixture(scope="module")
def room():
    objects = [RoomObject("drawer", "drawer", (0.0, 0.0), (0.4, 0.3, 0.15), (0.0, 0.35), 1.5,
                          2.0),
               RoomObject("door", "door", (1.0, 0.0), (0.02, 0.5, 0.6), (0.0, 1.5), 0.3, 2.0),
               RoomObject("wall", "static", (2.0, 0.0), (0.4, 0.4, 0.4), mass=0.0)]
    with RoomWorld(objects) as world:
        yield world


@pytest.mark.parametrize("index, kind", [(0, "prismatic"), (1, "revolute"), (2, "rigid")])
def test_a_pushed_object_shows_its_joint(room, index, kind):
    kinds = set()
    for seed in range(6):
        room.reset()
        kinds.add(fit(room.push(index, np.random.default_rng(seed))).kind)
    # a push may fail to move a movable part (against its limit, or along no axis), but it
    # never shows the other joint type, and a wall never moves
    assert kind in kinds and kinds <= {kind, "rigid"}


def test_the_toy_experiment_focuses_on_the_movable_object_and_repeats():
    config = existence.ExistenceConfig(world="toy", noise=0.0, actions=12,
                                       strategies=("change", "roundrobin", "maxce"))
    rows = existence.run(config, 0, np.random.SeedSequence(3))
    assert len(rows) == 3 * 13
    last = {r["strategy"]: r for r in rows if r["query"] == 12}
    assert last["change"]["on_movable"] > last["roundrobin"]["on_movable"] == 0.5
    assert last["change"]["hat_entropy"] <= last["roundrobin"]["hat_entropy"]
    assert existence.run(config, 0, np.random.SeedSequence(3)) == rows


def test_existence_command(tmp_path, capsys):
    out = tmp_path / "ex"
    assert main(["joints", "existence", "--world", "sim", "--runs", "1", "--actions", "3",
                 "--strategies", "change,random", "--out", str(out), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert set(summary["strategies"]) == {"change", "random"}
    for name in ("results.csv", "existence.png", "belief.png", "summary.json"):
        assert (out / name).exists()
