"""ndr's learned rules as NID rules (benchmarks.peers.ndr_calls): the conversion of the
runner's JSON on hand-made rules (no peer needed), and, when ndr is built, its rules learned
from glibblocks transitions predicting held-out ones."""

import numpy as np
import pytest

from benchmarks.peers import ndr_python, not_built
from benchmarks.peers.ndr_calls import first_applicable, learn_rules_with_ndr, rules_from_ndr
from nidrules import Action, Atom, Literal, Outcome, Rule, RuleSet, State, Transition
from nidrules.ppddl.gym import pddlgym_domain
from nidrules.rollout import RandomExplorer, RuleSetWorld
from nidrules.signature import Declaration, Signature

SIGNATURE = Signature({d.name: d for d in [
    Declaration("on", 2), Declaration("ontable", 1), Declaration("clear", 1),
    Declaration("handempty", 1), Declaration("handfull", 1), Declaration("holding", 1),
    Declaration("pickup", 1, "action"), Declaration("putdown", 1, "action")]})


def _lit(predicate, args, positive=True):
    return [predicate, list(args), positive]


def _pickup_rules(noise=0.2):
    """pickup(?x0) with the robot a deictic variable ?x1 and a noise outcome."""
    return {"arity": 1, "variables": ["?x0"], "transitions": 10, "rules": [{
        "action": ["?x0"],
        "preconditions": [_lit("clear", ["?x0"]), _lit("ontable", ["?x0"]),
                          _lit("handempty", ["?x1"])],
        "outcomes": [
            {"probability": 1 - noise, "noise": False,
             "effects": [_lit("holding", ["?x0"]), _lit("handfull", ["?x1"]),
                         _lit("ontable", ["?x0"], False), _lit("clear", ["?x0"], False),
                         _lit("handempty", ["?x1"], False)]},
            {"probability": noise, "noise": True, "effects": []}]}],
        "default": {"outcomes": [{"probability": 1.0, "noise": False, "effects": []},
                                 {"probability": 0.0, "noise": True, "effects": []}],
                    "transitions": 4}}


def _state(*atoms):
    return State([Atom(p, tuple(args)) for p, *args in atoms])


TABLE = _state(("clear", "a"), ("ontable", "a"), ("clear", "b"), ("on", "b", "c"),
               ("handempty", "robot"))


def test_a_pickup_rule_with_a_deictic_robot_predicts_the_successor():
    """Catches the deictic variable left unbound or bound to the wrong object (the robot's
    atoms would not change), a deletion (``Anti``) read as an addition, and the noise
    outcome's probability lost: picking up ``a`` makes the robot's hand full with 0.8, the
    rest is noise."""
    rules = rules_from_ndr({"actions": {"pickup": _pickup_rules()}}, SIGNATURE)
    dist = rules.successors(TABLE, Action("pickup", ("a",)))
    assert not dist.rule.is_default and dist.noise == pytest.approx(0.2)
    expected = _state(("holding", "a"), ("handfull", "robot"), ("clear", "b"),
                      ("on", "b", "c"))
    assert dist.outcomes == ((expected, pytest.approx(0.8)),)
    # b is on c, not on the table: no rule covers, the default rule changes nothing
    assert rules.successors(TABLE, Action("pickup", ("b",))).rule.is_default


def test_the_default_rule_pools_ndr_s_per_action_defaults():
    """Catches one action's default taken for all (or an unweighted mean): 4 transitions
    with "no change" for sure and 12 with noise for sure pool to 4/16 "no change"."""
    putdown = {"arity": 1, "variables": ["?x0"], "transitions": 12, "rules": [],
               "default": {"outcomes": [{"probability": 1.0, "noise": True, "effects": []}],
                           "transitions": 12}}
    rules = rules_from_ndr({"actions": {"pickup": _pickup_rules(), "putdown": putdown}},
                           SIGNATURE)
    assert rules.default.noise == pytest.approx(0.75)
    assert rules.default.outcomes == (Outcome(0.25),)


def _rule(*context, change):
    return Rule(Action("pickup", ("X0",)), tuple(context), (Outcome(1.0, (change,)),))


CLEAR, ONTABLE = Literal(Atom("clear", ("X0",))), Literal(Atom("ontable", ("X0",)))
HOLDING = Literal(Atom("holding", ("X0",)))


def test_a_later_rule_excludes_the_earlier_ones_as_ndr_s_first_applicable_rule():
    """Catches the rules kept as ndr lists them (where both apply, NID's coverage falls to
    the default rule, while ndr takes the first) and a split that drops the later rule's
    own cases: ``clear(a), ontable(a)`` is the first rule's, ``ontable(b)`` alone the
    second's."""
    first = _rule(CLEAR, change=HOLDING)
    second = _rule(ONTABLE, change=HOLDING.negate())
    rules, overlapping = first_applicable([first, second])
    assert overlapping == 0 and rules[0] == first
    assert [r.context for r in rules[1:]] == [(ONTABLE, CLEAR.negate())]
    both = RuleSet(tuple(rules), signature=SIGNATURE)
    state = _state(("clear", "a"), ("ontable", "a"), ("ontable", "b"))
    assert both.covering(state, Action("pickup", ("a",))).rule == first
    assert both.covering(state, Action("pickup", ("b",))).rule.context == (ONTABLE,
                                                                         CLEAR.negate())


def test_ndr_s_rule_order_decides_where_two_of_its_rules_apply():
    """Catches the converted rules left as ndr lists them, without the exclusion: where
    both of ndr's rules apply to ``pickup(a)``, the first one's outcome is predicted, not
    the default rule's "no change"."""
    entry = {"arity": 1, "variables": ["?x0"], "transitions": 2, "rules": [
        {"action": ["?x0"], "preconditions": [_lit("clear", ["?x0"])],
         "outcomes": [{"probability": 1.0, "noise": False,
                       "effects": [_lit("holding", ["?x0"])]}]},
        {"action": ["?x0"], "preconditions": [_lit("ontable", ["?x0"])],
         "outcomes": [{"probability": 1.0, "noise": False,
                       "effects": [_lit("ontable", ["?x0"], False)]}]}],
        "default": {"outcomes": [{"probability": 1.0, "noise": False, "effects": []}],
                    "transitions": 0}}
    rules = rules_from_ndr({"actions": {"pickup": entry}}, SIGNATURE)
    state = _state(("clear", "a"), ("ontable", "a"), ("ontable", "b"))
    [(after, p)] = rules.successors(state, Action("pickup", ("a",))).outcomes
    assert after.atoms - state.atoms == {Atom("holding", ("a",))} and p == 1.0
    [(after, p)] = rules.successors(state, Action("pickup", ("b",))).outcomes
    assert state.atoms - after.atoms == {Atom("ontable", ("b",))} and p == 1.0


def test_a_negated_precondition_of_split_on_lits_stays_negated():
    """Catches ndr's ``Not`` (a precondition literal with ``positive`` false) read as the
    positive literal: of ndr's split pair ``clear, ontable`` / ``clear, not ontable``, the
    second covers a clear block that is not on the table, the first one that is."""
    def rule(positive, change):
        return {"action": ["?x0"],
                "preconditions": [_lit("clear", ["?x0"]), _lit("ontable", ["?x0"], positive)],
                "outcomes": [{"probability": 1.0, "noise": False, "effects": [change]}]}
    entry = {"arity": 1, "variables": ["?x0"], "transitions": 2,
             "rules": [rule(True, _lit("holding", ["?x0"])),
                       rule(False, _lit("clear", ["?x0"], False))],
             "default": {"outcomes": [{"probability": 1.0, "noise": False, "effects": []}],
                         "transitions": 0}}
    rules = rules_from_ndr({"actions": {"pickup": entry}}, SIGNATURE)
    assert len(rules.rules) == 2  # the literal it negates keeps them apart: no split
    for block, change in (("a", Atom("holding", ("a",))), ("b", Atom("clear", ("b",)))):
        [(after, _)] = rules.successors(TABLE, Action("pickup", (block,))).outcomes
        assert after.atoms ^ TABLE.atoms == {change}


def test_a_shadowed_rule_disappears_and_a_deictic_one_stays_overlapping():
    """Catches a rule that the first one covers entirely kept (NID would then never apply
    the first where both hold), and an exclusion written for an earlier rule with a deictic
    variable (``not on(X0, X1)`` with X1 free is no negation of "X0 is on something")."""
    first = _rule(CLEAR, change=HOLDING)
    shadowed = _rule(CLEAR, ONTABLE, change=HOLDING.negate())
    assert first_applicable([first, shadowed]) == ([first], 0)
    deictic = _rule(Literal(Atom("on", ("X0", "X1"))), change=HOLDING)
    assert first_applicable([deictic, shadowed]) == ([deictic, shadowed], 1)


def test_an_atom_an_outcome_both_adds_and_deletes_is_dropped():
    """Catches ndr's self-contradictory outcome passed on (NID refuses the rule) or read as
    one of its two changes (ndr matches it as if neither were there)."""
    entry = _pickup_rules(noise=0.0)
    entry["rules"][0]["outcomes"][0]["effects"] += [_lit("on", ["?x0", "?x1"]),
                                                    _lit("on", ["?x0", "?x1"], False)]
    rule = rules_from_ndr({"actions": {"pickup": entry}}, SIGNATURE).rules[0]
    assert all(c.atom.predicate != "on" for c in rule.outcomes[0].changes)
    assert len(rule.outcomes[0].changes) == 5


@pytest.mark.parametrize("change, message", [
    (lambda e: e["rules"][0]["preconditions"].append(_lit("tall", ["?x0"])),
     r"actions.pickup.rules\[0\]: undeclared predicate tall"),
    (lambda e: e["rules"][0]["outcomes"][1].update(probability=0.5),
     r"actions.pickup.rules\[0\].outcomes: the probabilities sum to 1.3"),
    (lambda e: e["rules"][0]["outcomes"][0]["effects"].append(_lit("on", ["?x0", "?x7"])),
     r"outcomes\[0\].effects\[5\]: .* uses '\?x7'"),
    (lambda e: e["rules"][0].update(action=["?x0", "?x1"]),
     r"actions.pickup.rules\[0\]: the rule's action variables"),
])
def test_malformed_ndr_rules_are_errors_naming_the_entry(change, message):
    """Catches a silent wrong rule set from a runner's JSON that does not fit the
    signature or the rule language."""
    entry = _pickup_rules()
    change(entry)
    with pytest.raises(ValueError, match=message):
        rules_from_ndr({"actions": {"pickup": entry}}, SIGNATURE)


def _random_transitions(domain, n, seed, episode=25):
    """Random typed actions in the true world, episodes from the training problems (GLIB's
    protocol's interaction with the random explorer)."""
    rng = np.random.default_rng(seed)
    world = RuleSetWorld(domain.rules, domain.train[0].state, rng)
    explorer, out, length = RandomExplorer(), [], episode
    for _ in range(n):
        if length >= episode:
            world.reset(domain.train[int(rng.integers(len(domain.train)))].state)
            length = 0
        state = world.state
        action = explorer.choose(state, domain.actions(state), rng).action
        out.append(Transition(state, action, world.step(action)))
        length += 1
    return out


def _most_likely(rules, t):
    outcomes = rules.successors(t.state, t.action).outcomes
    return max(outcomes, key=lambda o: o[1])[0] if outcomes else None


@pytest.fixture(scope="module")
def learned_glibblocks(tmp_path_factory):
    """glibblocks, and the rules ndr learns from 200 random transitions (with its call)."""
    peer = ndr_python()
    if peer is None:
        pytest.skip(not_built("ndr"))
    domain = pddlgym_domain("glibblocks")
    rules, call = learn_rules_with_ndr(*peer, tmp_path_factory.mktemp("ndr"),
                                       domain.rules.signature,
                                       _random_transitions(domain, 200, 0), timeout=600)
    assert rules is not None, call.reason()
    return domain, rules, call


def test_ndr_s_rules_learned_from_glibblocks_predict_held_out_successors(learned_glibblocks):
    """Catches the runner's rules mis-read (an Anti as an addition, the deictic robot
    unbound, rules of one action given to another): the rules ndr learns from 200 random
    glibblocks transitions predict the true successor of most held-out transitions, and of
    most of those where the state changed (a rule set of the default rule alone predicts
    none of these; with Anti read as an addition, 91% of all and none of these)."""
    domain, rules, call = learned_glibblocks
    assert call.lines_of("ndr")[0]["rules"] >= 4 and rules.signature is domain.rules.signature
    held_out = _random_transitions(domain, 300, 1)
    right = [_most_likely(rules, t) == t.next_state for t in held_out]
    changed = [r for r, t in zip(right, held_out, strict=True) if t.next_state != t.state]
    assert len(changed) >= 20
    assert np.mean(right) >= 0.9 and np.mean(changed) >= 0.8


def test_ndr_s_rules_plan_in_glib_s_protocol(learned_glibblocks):
    """Catches converted rules that FF-Replan's grounding in GLIB's protocol cannot take
    (``success_rate`` skips a problem whose rules it refuses), or whose deictic robot it
    cannot bind (a constant in its place: none solved): the rules ndr learns from 200
    random glibblocks transitions solve most test problems (no rules solve none,
    ``tests/benchmarks/test_glib.py``)."""
    pytest.importorskip("pyperplan")
    from benchmarks.glib.protocol import success_rate

    domain, rules, _ = learned_glibblocks
    assert success_rate(rules, domain, 25, np.random.default_rng(0), 5.0) >= 0.8
