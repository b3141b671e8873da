"""The factored frontier: exact on known states (the robot example, and random covered
problems), deictic references that resolve uniquely, the noise softener."""

import contextlib

import numpy as np
import pytest
from hypothesis import event, given, settings
from hypothesis import strategies as st

from nidrules import (
    Action,
    Atom,
    InvalidRule,
    Literal,
    Rule,
    RuleSet,
    State,
    parse_document,
    sample_trajectory,
)
from prada import Frontier, GroundModel
from tests.strategies import SIG, probabilities, states
from tests.strategies import rules as random_rules


def exact_marginals(rules, state, action, m):
    """Marginals of the exact successor distribution, the noise outcome as no change."""
    dist = rules.successors(state, action)
    P = np.zeros(m.n_primitive)
    for successor, p in dist.outcomes:
        P += p * m.marginals(successor)
    return P + dist.noise * m.marginals(state)


def test_frontier_is_exact_on_known_states(robot, robot_state, model):
    m, fr = model
    traj = sample_trajectory(robot, robot_state, 40, np.random.default_rng(2))
    for s in traj.states:
        P = m.marginals(s)[None, :]
        u = fr.coverage(m.complete(P))
        for action in robot.ground_actions(s)[::3]:
            a = m.action_index[action]
            got = fr.step(P, u, np.array([a]))[0]
            assert np.allclose(got, exact_marginals(robot, s, action, m), atol=1e-9), action


def test_a_rule_whose_deictic_reference_is_not_unique_does_not_block_another():
    # catches a frontier that takes each assignment of a rule's deictic variable W as a rule
    # of its own: with two assignments of the second rule, the first would seem not unique
    from nidrules import parse_rules, parse_state
    from prada import Frontier, GroundModel

    rules = parse_rules("""
    predicates: big/1, on/2
    actions: grab/1
    rule grab(X)
      -> 0.5: not big(X)
         0.5: noise
    rule grab(X)
        not on(X, W)
      -> 1: on(X, W)
    """)
    state = parse_state("objects: a, b, c\nstate: big(a)", signature=rules.signature)
    assert rules.successors(state, Action("grab", ("a",))).rule == rules.rules[0]
    model = GroundModel(rules, ["a", "b", "c"])
    frontier = Frontier(model)
    P = model.marginals(state)[None, :]
    u = frontier.coverage(model.complete(P))
    after = frontier.step(P, u, np.array([model.action_index[Action("grab", ("a",))]]))[0]
    assert after[model.index[Atom("big", ("a",))]] == pytest.approx(0.5)
    assert after[model.index[Atom("on", ("a", "b"))]] == pytest.approx(0.0, abs=1e-12)


def test_a_reference_with_two_candidates_does_not_resolve_even_if_one_fails_the_context():
    """b stands on a and on c, so {Z: on(X, Z)} does not resolve for put(b, d) and only the
    default rule applies, though size(Z) = 0 holds for a alone. Catches uniqueness counted
    over the restriction and the context together (libPRADA's reading of a context)."""
    doc = parse_document("""predicates: on/2, big/1
functions: size/1
actions: put/2
rule put(X, Y): {Z: on(X, Z)}
    size(Z) = 0
  -> 1: big(X)
default
  -> 1: no change
objects: a, b, c, d
state: on(b, a), on(b, c), size(a) = 0
""")
    rules, state = doc.rules, doc.states[0]
    action = Action("put", ("b", "d"))
    assert rules.successors(state, action).rule is rules.default
    model = GroundModel(rules, state.sorted_objects(), state.functions)
    frontier = Frontier(model)
    P = model.marginals(state)[None, :]
    after = frontier.step(P, frontier.coverage(model.complete(P)),
                          np.array([model.action_index[action]]))[0]
    assert after[model.index[Atom("big", ("b",))]] == pytest.approx(0.0, abs=1e-9)


def test_the_noise_softener_spreads_the_noise_outcome_by_hand(robot, robot_state):
    """grab(c) on the table: rule 1 applies with noise 0.1; with softener s each of the n
    changeable atoms moves by s 0.1 / n (1 - 2 P) beside the rule's own outcome (one atom's
    P is 0.3, where multiplying and dividing by 1 - 2 P differ). Catches a spread that divides
    by (1 - 2 P) or ignores the noise probability."""
    m = GroundModel(robot, robot_state.sorted_objects(), robot_state.functions)
    plain, soft = Frontier(m), Frontier(m, noise_softener=0.5)
    P = m.marginals(robot_state)[None, :]
    P[0, m.index[Atom("on", ("d", "e"))]] = 0.3  # uncertain, and outside grab(c)'s context
    ext = m.complete(P)
    a = np.array([m.action_index[Action("grab", ("c",))]])
    before = plain.step(P, plain.coverage(ext), a)[0]
    after = soft.step(P, soft.coverage(ext), a)[0]
    n = int(m.changeable.sum())
    c = 0.5 * 0.1 / n
    expected = np.where(m.changeable, before + c * (1.0 - 2.0 * P[0]), before)
    assert after == pytest.approx(np.clip(expected, 0.0, 1.0))


OBJECTS = ["a", "b", "c", "d"]


def _variables(rule: Rule) -> list[str]:
    names = set(rule.action.args) | {ref.variable for ref in rule.references}
    for item in rule.context:
        names |= set(item.variables())
    for ref in rule.references:
        for item in ref.restriction:
            names |= set(item.variables())
    return sorted(names)


def _ground(atom: Atom, binding: dict[str, str]) -> Atom:
    return Atom(atom.predicate, tuple(binding.get(a, a) for a in atom.args))


@st.composite
def covered_problems(draw) -> tuple[RuleSet, State]:
    """A state and a rule set of which most rules cover some ground action in it."""
    state = draw(states(OBJECTS))
    drawn = [r for r in draw(st.lists(random_rules(), min_size=1, max_size=5)) if r is not None]
    atoms = set(state.atoms)
    chosen = []  # (rule, binding) of the rules made to cover
    for rule in drawn:
        names = _variables(rule)
        if len(names) > len(OBJECTS) or not draw(st.integers(0, 3)):
            chosen.append((rule, None))  # a quarter stay as drawn
            continue
        binding = dict(zip(names, draw(st.permutations(OBJECTS)), strict=False))
        for ref in rule.references:  # the restriction holds for exactly this object
            for item in ref.restriction:
                if isinstance(item, Literal):
                    g = _ground(item.atom, binding)
                    at = item.atom.args.index(ref.variable)
                    atoms -= {a for a in atoms if a.predicate == g.predicate
                              and a.args[:at] + a.args[at + 1:] == g.args[:at] + g.args[at + 1:]}
                    atoms.add(g)
        chosen.append((rule, binding))
    state = State(atoms, state.functions, state.objects)
    truth = SIG.view(state).atoms
    rules, keys = [], set()
    for rule, binding in chosen:
        if binding is not None:
            context = tuple(Literal(item.atom, _ground(item.atom, binding) in truth)
                            for item in rule.context if isinstance(item, Literal))
            with contextlib.suppress(InvalidRule):  # then the rule stays as drawn
                rule = Rule(rule.action, context, rule.outcomes, rule.noise, rule.references)
        key = (rule.action, rule.references, frozenset(rule.context))
        if key not in keys:
            keys.add(key)
            rules.append(rule)
    no_change, noise = draw(probabilities(1))
    return RuleSet(tuple(rules), Rule.default(no_change, noise), SIG), state


@settings(max_examples=120, deadline=None)
@given(covered_problems())
def test_frontier_exact_on_known_states(problem):
    """Catches a frontier that mixes up rule columns, keeps a rule whose coverage is not
    unique, drops the noise mass or applies an outcome's deletions wrongly."""
    rs, state = problem
    model = GroundModel(rs, state.sorted_objects(), state.functions)
    frontier = Frontier(model)
    P = model.marginals(state)[None, :]
    u = frontier.coverage(model.complete(P))
    covered = 0
    for action in model.actions:
        got = frontier.step(P, u, np.array([model.action_index[action]]))[0]
        dist = rs.successors(state, action)
        covered += dist.rule is not rs.default
        want = dist.noise * model.marginals(state)
        for successor, p in dist.outcomes:
            want = want + p * model.marginals(successor)
        assert np.allclose(got, want, atol=1e-9), action
    event("some rule covers an action" if covered else "only the default rule applies")
