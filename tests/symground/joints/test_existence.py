"""Sec. 6.1: the belief over joints with nil values, its entropies, its outcome model and its
strategies."""

import math

import numpy as np
import pytest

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
