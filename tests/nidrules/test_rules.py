"""The exact semantics of NID rules and rule sets (Pasula et al. 2007; thesis Eq. 5.1):
coverage, deictic references, likelihoods, sampling and validation."""

import numpy as np
import pytest

from nidrules import Action, Atom, InvalidRule, Literal, Outcome, Rule, parse_rules, parse_state

DOMAIN = """
predicates: on/2, block/1, inhand/1, table/1
actions: pickup/1, puton/1
"""


def rules(text: str):
    return parse_rules(DOMAIN + text)


def state(text: str, rs):
    return parse_state(text, signature=rs.signature)


def test_action_arguments_bind_and_context_decides():
    rs = rules("""
rule pickup(X) block(X), on(X, Y)
  -> 0.6: not on(X, Y), inhand(X)
     0.3: no change
     0.1: noise
""")
    s = state("state: block(a), block(b), on(a, b), table(t), on(b, t)", rs)
    cov = rs.covering(s, Action("pickup", ("a",)))
    assert not cov.rule.is_default
    assert cov.substitution == {"X": "a", "Y": "b"}
    # t is not a block: no rule applies, the default rule covers
    assert rs.covering(s, Action("pickup", ("t",))).rule.is_default


def test_explicit_reference_must_resolve_to_exactly_one_object():
    rs = rules("""
rule pickup(X): {Y: on(X, Y)}
    block(X)
  -> 1: inhand(X), not on(X, Y)
""")
    one = state("state: block(a), on(a, b)", rs)
    none = state("objects: a, b\nstate: block(a)", rs)
    two = state("state: block(a), on(a, b), on(a, c)", rs)
    act = Action("pickup", ("a",))
    assert rs.covering(one, act).substitution == {"X": "a", "Y": "b"}
    assert rs.covering(none, act).rule.is_default
    assert rs.covering(two, act).rule.is_default


def test_implicit_deictic_variables_must_have_a_unique_assignment():
    rs = rules("""
rule puton(Y) inhand(X), block(Y)
  -> 1: on(X, Y), not inhand(X)
""")
    s1 = state("state: inhand(a), block(b)", rs)
    s2 = state("state: inhand(a), inhand(c), block(b)", rs)
    assert rs.covering(s1, Action("puton", ("b",))).substitution == {"X": "a", "Y": "b"}
    assert rs.covering(s2, Action("puton", ("b",))).rule.is_default


def test_distinct_variables_denote_distinct_objects():
    rs = rules("""
rule puton(Y) inhand(X)
  -> 1: on(X, Y), not inhand(X)
""")
    s = state("objects: a, b\nstate: inhand(a)", rs)
    # X would have to be a, the same object as the action's Y
    assert rs.covering(s, Action("puton", ("a",))).rule.is_default
    assert not rs.covering(s, Action("puton", ("b",))).rule.is_default


def test_two_covering_rules_leave_the_default_rule():
    rs = rules("""
rule pickup(X) block(X)
  -> 1: inhand(X)
rule pickup(X) on(X, Y)
  -> 1: inhand(X), not on(X, Y)
default -> 0.7: no change
           0.3: noise
""")
    both = state("state: block(a), on(a, b)", rs)
    only_first = state("state: block(a)", rs)
    assert rs.covering(both, Action("pickup", ("a",))).rule == rs.default
    assert rs.covering(only_first, Action("pickup", ("a",))).rule == rs.rules[0]


def test_overlapping_outcomes_add_up_and_likelihood_uses_p_min():
    rs = rules("""
rule pickup(X) block(X), on(X, Y)
  -> 0.5: inhand(X), not on(X, Y)
     0.2: not on(X, Y), inhand(X), block(X)
     0.2: no change
     0.1: noise
""")
    s = state("state: block(a), on(a, b)", rs)
    act = Action("pickup", ("a",))
    dist = rs.successors(s, act)
    picked = s.replace_atoms(frozenset({Atom("block", ("a",)), Atom("inhand", ("a",))}))
    assert dist.probability(picked) == pytest.approx(0.7)   # block(a) was already true
    assert dist.probability(s) == pytest.approx(0.2)
    assert len(dist.outcomes) == 2 and dist.noise == pytest.approx(0.1)
    assert rs.likelihood(s, act, picked, p_min=1e-3) == pytest.approx(0.7 + 0.1 * 1e-3)
    other = s.replace_atoms(frozenset({Atom("block", ("a",))}))
    assert rs.likelihood(s, act, other, p_min=1e-3) == pytest.approx(0.1 * 1e-3)


def test_default_rule_likelihood_has_its_own_p_min():
    rs = rules("default -> 0.8: no change\n  0.2: noise\n")
    s = state("state: block(a)", rs)
    changed = s.replace_atoms(frozenset())
    act = Action("pickup", ("a",))
    assert rs.likelihood(s, act, s, p_min=1e-2) == pytest.approx(0.8 + 0.2e-2)
    assert rs.likelihood(s, act, changed, p_min=1e-2, p_min_default=1e-5) == pytest.approx(2e-6)


def test_sampling_matches_the_exact_distribution(robot, robot_state):
    act = Action("grab", ("a",))
    dist = robot.successors(robot_state, act)
    rng = np.random.default_rng(7)
    draws = [robot.sample(robot_state, act, rng) for _ in range(4000)]
    for successor, p in dist.outcomes:
        freq = sum(d == successor for d in draws) / len(draws)
        assert abs(freq - p) < 0.03
    noise_freq = sum(all(d != s for s, _ in dist.outcomes) for d in draws) / len(draws)
    assert abs(noise_freq - dist.noise) < 0.03


def test_sampling_is_deterministic_for_a_seed(robot, robot_state):
    act = Action("grab", ("b",))
    a = [robot.sample(robot_state, act, np.random.default_rng(3)) for _ in range(5)]
    b = [robot.sample(robot_state, act, np.random.default_rng(3)) for _ in range(5)]
    assert a == b


def test_rules_are_validated_when_built_in_code():
    on = Atom("on", ("X", "Y"))
    with pytest.raises(InvalidRule, match="contradictory"):
        Rule(Action("pickup", ("X",)), (Literal(on),),
             (Outcome(1.0, (Literal(on), Literal(on, False))),))
    with pytest.raises(InvalidRule, match="sum to 0.9"):
        Rule(Action("pickup", ("X",)), (Literal(on),), (Outcome(0.9),))
    with pytest.raises(InvalidRule, match="do not bind"):
        Rule(Action("pickup", ("X",)), (), (Outcome(1.0, (Literal(on),)),))


def test_ground_actions_enumerate_declared_actions(robot, robot_state):
    actions = robot.ground_actions(robot_state)
    assert len(actions) == 2 * len(robot_state.objects)
    assert Action("grab", ("a",)) in actions


def test_rules_are_indexed_by_action(robot, robot_state):
    # Only grab rules are tried for grab: a puton rule never covers a grab action.
    for obj in robot_state.objects:
        rule = robot.covering(robot_state, Action("grab", (obj,))).rule
        assert rule.is_default or rule.action.name == "grab"
