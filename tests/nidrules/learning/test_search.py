"""The learner's greedy search: the score it reports is the score of the rule file it writes
(also as a property over random rule sets, under both criteria), it repeats itself, and it finds
the rules of small domains."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from nidrules import Action, Atom, State, Transition, format_rules, parse_rules, sample_trajectory
from nidrules.evaluation import domain, sample_transitions, successor_distance
from nidrules.learning import CRITERIA, learn_rules, score_rules
from nidrules.learning.search import WRITTEN
from nidrules.rules import RuleSet
from tests.strategies import rule_sets, states


@pytest.fixture(scope="module")
def robot_data():
    dom = domain("robot")
    return dom.rules, sample_transitions(dom, 100, np.random.default_rng(3))


@pytest.mark.parametrize("criterion", ["loo", "likelihood"])
def test_learned_rules_score_as_the_search_said(robot_data, criterion):
    rules, data = robot_data
    result = learn_rules(data, rules.signature, criterion=criterion)
    assert result.log[0].operator == "default rule"
    assert result.log[-1].operator == WRITTEN
    steps = [e.score for e in result.log[:-1]]
    assert steps == sorted(steps)
    written = parse_rules(format_rules(result.rules))
    assert written == result.rules  # canonical, parseable rule sets
    assert score_rules(written, data, criterion=criterion)["score"] == pytest.approx(
        result.score, abs=1e-6) == result.log[-1].score
    empty = RuleSet((), rules.default, rules.signature)
    assert result.score > score_rules(empty, data, criterion=criterion)["score"]


def test_learning_is_reproducible_and_the_naive_variant_agrees(robot_data):
    rules, data = robot_data
    a = learn_rules(data[:80], rules.signature)
    b = learn_rules(data[:80], rules.signature)
    naive = learn_rules(data[:80], rules.signature, incremental=False)
    assert a.rules == b.rules == naive.rules
    assert naive.score == pytest.approx(a.score)


def _bin_data(n, rng):
    """tidy(X) moves X into the one bin, from whatever X stands on; other actions on the bin
    or the floor change nothing."""
    rules = parse_rules("""
predicates: on/2, bin/1, floor/1, box/1
actions: tidy/1
rule tidy(X): {Y: on(X, Y)}, {B: bin(B)}
    box(X)
  -> 1: on(X, B), not on(X, Y)
default -> 1: no change
""")
    data = []
    for _ in range(n):
        boxes = [f"b{k}" for k in range(4)]
        order = [str(o) for o in rng.permutation(boxes)]
        atoms = [Atom("bin", ("k",)), Atom("floor", ("f",))] + [Atom("box", (b,)) for b in boxes]
        below = "f"
        for b in order[: int(rng.integers(1, 4))]:  # a stack of 1-3 boxes on the floor
            atoms.append(Atom("on", (b, below)))
            below = b
        for b in order[len([a for a in atoms if a.predicate == "on"]):]:
            atoms.append(Atom("on", (b, "f" if rng.random() < 0.5 else "k")))
        s = State(atoms, objects=boxes + ["k", "f"])
        a = Action("tidy", (str(rng.choice(boxes + ["k", "f"])),))
        data.append(Transition(s, a, rules.sample(s, a, rng)))
    return rules, data


def test_learner_recovers_a_deterministic_rule_with_a_position_independent_reference():
    """The rule reaches the bin by ``{B: bin(B)}`` wherever X stands (on the floor, on a box
    of a stack, in the bin). On held-out transitions where the rule moves a box, an empty rule
    set (what a learner that learns nothing returns) is at TV distance 1; so is a learned rule
    that keeps more than the reference about what X stands on (``floor(Y)``, ``box(Y)``): the
    default rule covers the other positions."""
    truth, train = _bin_data(60, np.random.default_rng(0))
    _, test = _bin_data(200, np.random.default_rng(1))
    moved = [t for t in test if t.state != t.next_state]
    assert len(moved) > 50
    learned = learn_rules(train, truth.signature).rules
    empty = RuleSet((), truth.default, truth.signature)
    assert np.mean([successor_distance(truth, empty, t) for t in moved]) == pytest.approx(1.0)
    assert max(successor_distance(truth, learned, t) for t in test) < 0.05


def test_a_rule_never_seen_failing_still_predicts_no_change():
    """The bin domain's rule always moves the box. Catches a learner that leaves such a rule
    without a "no change" outcome (a held-out failure would cost log(p_noise p_min), about
    -27), and one whose pseudo-count does not vanish with data: no change gets 0.5 / (n + 0.5)
    of the mass that is not noise, n the rule's training examples."""
    truth, train = _bin_data(60, np.random.default_rng(0))
    learned = learn_rules(train, truth.signature).rules
    (mover,) = [r for r in learned.rules if any(o.changes for o in r.outcomes)]
    n = sum(learned.covering(t.state, t.action).rule is mover for t in train)
    assert n > 20
    failing = [o.probability for o in mover.outcomes if not o.changes]
    assert failing == [pytest.approx(0.5 / (n + 0.5) * (1 - mover.noise), abs=1e-3)]
    plain = learn_rules(train, truth.signature, no_change_count=0).rules
    (mover,) = [r for r in plain.rules if any(o.changes for o in r.outcomes)]
    assert all(o.changes for o in mover.outcomes)


def _ball_data(n, rng):
    """puton(Y) puts the held object onto Y, but onto a ball it puts it on the table: a
    special case beside a general rule."""
    rules = parse_rules("""
predicates: on/2, inhand/1, table/1, cube/1, ball/1
actions: puton/1
rule puton(Y): {X: inhand(X)}
    not ball(Y)
  -> 0.8: on(X, Y), not inhand(X)
     0.2: no change
rule puton(Y): {X: inhand(X)}, {T: table(T)}
    ball(Y)
  -> 0.8: on(X, T), not inhand(X)
     0.2: no change
default -> 1: no change
""")
    objects = ["c1", "c2", "c3", "b1", "b2"]
    data = []
    for _ in range(n):
        held, *rest = (str(o) for o in rng.permutation(objects))
        atoms = [Atom("table", ("t",)), Atom("inhand", (held,))]
        atoms += [Atom("cube" if o[0] == "c" else "ball", (o,)) for o in objects]
        below = "t"
        for o in rest:
            atoms.append(Atom("on", (o, below)))
            below = o if rng.random() < 0.7 else "t"
        s = State(atoms, objects=[*objects, "t"])
        a = Action("puton", (str(rng.choice([*rest, "t"])),))
        data.append(Transition(s, a, rules.sample(s, a, rng)))
    return rules, data


def test_a_special_case_is_split_off_beside_the_general_rule():
    """ExplainExamples on a ball example trims to a rule for every puton; with the rule it
    overlaps dropped (the paper's step 3), the search ends in three rules that split the
    general case by cube/table and estimate it twice (TV 0.1 to the truth). Splitting the
    special case off by ``ball(X)`` and narrowing the general rule by ``not ball(X)`` finds the
    truth's two rules."""
    truth, train = _ball_data(200, np.random.default_rng(0))
    _, test = _ball_data(300, np.random.default_rng(1))
    learned = learn_rules(train, truth.signature).rules
    assert len(learned) == 2
    assert np.mean([successor_distance(truth, learned, t) for t in test]) < 0.05


def test_libprada_learning_makes_rules_libprada_reads(robot, robot_state):
    """With libprada=True every learned rule converts to libPRADA's format; catches a learner
    that leaves a reference libPRADA cannot hold (its variable in other literals, or bound
    by no positive literal: libPRADA halts on "negated free deictic references")."""
    from nidrules import libprada

    traj = sample_trajectory(robot, robot_state, 120, np.random.default_rng(1))
    result = learn_rules(list(traj.transitions()), robot.signature, libprada=True)
    libprada.write_rules(result.rules)  # raises ValueError for a rule libPRADA refuses
    assert len(result.rules) > 0


@pytest.mark.parametrize("criterion", CRITERIA)
@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(rule_sets(), st.data())
def test_learned_score_is_the_written_rules_score(criterion, rs, data):
    start = data.draw(states(["a", "b", "c"]))
    traj = sample_trajectory(rs, start, 20, np.random.default_rng(data.draw(st.integers(0, 99))))
    transitions = list(traj.transitions())
    result = learn_rules(transitions, rs.signature, max_steps=20, criterion=criterion)
    written = parse_rules(format_rules(result.rules))
    assert score_rules(written, transitions, criterion=criterion)["score"] == pytest.approx(
        result.score, abs=1e-6)
