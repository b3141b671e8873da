"""The learner's search operators, one behaviour each: every test below fails when its operator
is taken out of ``nidrules.learning.operators.OPERATORS`` (the mutant its docstring names).

The data come from small rule sets written here, sampled as ``evaluate`` samples its domains;
tests that start the search from given rules (``learn_rules(start=...)``) put it where one
operator's move is the one that helps.
"""

import numpy as np
import pytest

from nidrules import Action, parse_document, parse_rules, parse_state
from nidrules.evaluation import Domain, sample_transitions
from nidrules.learning import learn_rules

# Toys rattle when shaken inside a box (whichever): only a deictic reference to the box
# tells the cases apart, no literal over the shaken toy does.
BOX = """
predicates: box/1, inside/2, rattled/1, toy/1
actions: shake/1, tip/1

rule shake(X): {Y: inside(X, Y)}
    toy(X), not rattled(X)
  -> 0.9: rattled(X)
     0.1: no change

rule tip(X)
    rattled(X)
  -> 1: not rattled(X)

default
  -> 1: no change

objects: a, b, c, p, q
state: toy(a), toy(b), toy(c), box(p), box(q), inside(a, p), inside(b, q)

objects: a, b, c, p, q
state: toy(a), toy(b), toy(c), box(p), box(q), inside(c, p)

objects: a, b, c, p, q
state: toy(a), toy(b), toy(c), box(p), box(q), inside(b, p), inside(c, p)
"""

# What weighs at most 2 can be lifted; the data show weights 0, 2, 3 and 4, never 1.
WEIGHTS = """
predicates: lifted/1
functions: weight/1
actions: lift/1, lower/1

rule lift(X)
    not lifted(X), weight(X) <= 2
  -> 0.9: lifted(X)
     0.1: no change

rule lower(X)
    lifted(X)
  -> 1: not lifted(X)

default
  -> 1: no change

objects: a, c, d
state: weight(a) = 2, weight(c) = 3, weight(d) = 4

objects: a, c, d
state: weight(a) = 2, weight(c) = 4, weight(d) = 3

objects: a, b, c
state: weight(a) = 2, weight(b) = 0, weight(c) = 3
"""

# Paint takes on wood, seldom on metal (``metal``: no wood, no literal of its own).
PAINT = """
predicates: wood/1, painted/1
actions: paint/1, wash/1

rule paint(X)
    wood(X), not painted(X)
  -> 0.9: painted(X)
     0.1: no change

rule paint(X)
    not wood(X), not painted(X)
  -> METAL: painted(X)
     REST: no change

rule wash(X)
    painted(X)
  -> 1: not painted(X)

default
  -> 1: no change

objects: a, b, c, d
state: wood(a), wood(b)
"""


def data(text: str, n: int, seed: int, **replacements: str) -> tuple[Domain, list]:
    for key, value in replacements.items():
        text = text.replace(key, value)
    doc = parse_document(text)
    dom = Domain("test", doc.rules, tuple(doc.states))
    return dom, sample_transitions(dom, n, np.random.default_rng(seed))


def probability(rules, objects: str, before: str, action: str, after: str) -> float:
    """P(``after`` | ``before``, ``action``) under the rules, states given by their atoms."""
    sig = rules.signature
    name, _, args = action[:-1].partition("(")
    return rules.likelihood(parse_state(f"objects: {objects}\nstate: {before}", signature=sig),
                            Action(name, tuple(args.split(", "))),
                            parse_state(f"objects: {objects}\nstate: {after}", signature=sig))


@pytest.fixture(scope="module")
def box():
    return data(BOX, 100, 0)


def test_explain_examples_makes_the_rules(box):
    """Mutant: ExplainExamples removed (no operator creates a rule, the result is the default
    rule alone). The learned rules predict a shaken toy's rattle."""
    dom, train = box
    learned = learn_rules(train, dom.rules.signature).rules
    assert len(learned) >= 2
    assert probability(learned, "a, p", "toy(a), box(p), inside(a, p)", "shake(a)",
                       "toy(a), box(p), inside(a, p), rattled(a)") > 0.7


def test_add_refs_finds_the_box_the_toy_is_in(box):
    """Mutant: AddRefs removed. Only a reference ``{Y: inside(X, Y)}`` separates a toy in a
    box (it rattles) from one outside (nothing happens); without it the shake rule gives both
    about even odds."""
    dom, train = box
    learned = learn_rules(train, dom.rules.signature).rules
    inside = "toy(a), box(p), inside(a, p)"
    assert probability(learned, "a, p", inside, "shake(a)", inside + ", rattled(a)") > 0.7
    assert probability(learned, "a, p", "toy(a), box(p)", "shake(a)", "toy(a), box(p)") > 0.9


def test_drop_rules_removes_a_rule_that_predicts_nothing(box):
    """Mutant: DropRules removed. A rule for shaking boxes (nothing ever happens: the default
    rule says as much without its literal) leaves the rule set; no other operator removes it
    (dropping its literal would make it overlap the toys' rule)."""
    dom, train = box
    start = parse_rules("""
rule shake(X): {Y: inside(X, Y)}
    not rattled(X)
  -> 1: rattled(X)

rule shake(X)
    box(X)
  -> 1: no change

rule tip(X)
    rattled(X)
  -> 1: not rattled(X)
""", signature=dom.rules.signature)
    learned = learn_rules(train, dom.rules.signature, start=start).rules
    assert not any("box" in str(item) for r in learned.rules for item in r.context)
    assert len(learned) == 2


def test_drop_refs_removes_a_reference_the_rule_does_not_need(box):
    """Mutant: DropRefs removed. Tipping a rattled toy calms it wherever it is; the start
    rule's reference to its box (every rattled toy is in one: coverage does not change) costs
    a literal, and DropLits cannot empty a reference's restriction."""
    dom, train = box
    start = parse_rules("""
rule shake(X): {Y: inside(X, Y)}
    not rattled(X)
  -> 1: rattled(X)

rule tip(X): {Y: inside(X, Y)}
    rattled(X)
  -> 1: not rattled(X)
""", signature=dom.rules.signature)
    learned = learn_rules(train, dom.rules.signature, start=start).rules
    tip = [r for r in learned.rules if r.action.name == "tip"]
    assert len(tip) == 1 and tip[0].references == ()


def test_drop_lits_removes_a_literal_that_excludes_nothing(box):
    """Mutant: DropLits removed. ``not box(X)`` holds of every toy shaken in a box, so it
    costs a literal and excludes no example of the rule: it goes."""
    dom, train = box
    start = parse_rules("""
rule shake(X): {Y: inside(X, Y)}
    not rattled(X), not box(X)
  -> 1: rattled(X)

rule tip(X)
    rattled(X)
  -> 1: not rattled(X)
""", signature=dom.rules.signature)
    learned = learn_rules(train, dom.rules.signature, start=start).rules
    shake = [r for r in learned.rules if r.action.name == "shake"]
    assert len(shake) == 1 and all("box" not in str(i) for i in shake[0].context)


def test_generalize_equality_widens_a_weight_to_an_unseen_one():
    """Mutant: GeneralizeEquality removed. From a rule for weight 2, the data of weights 0
    and 2 widen ``weight(X) = 2`` to ``weight(X) <= 2``, which predicts that weight 1 (never
    seen) lifts too; without the operator weight 0 gets a rule of its own and weight 1 falls to
    the default rule."""
    dom, train = data(WEIGHTS, 100, 0)
    start = parse_rules("""
rule lift(X)
    not lifted(X), weight(X) = 2
  -> 1: lifted(X)
""", signature=dom.rules.signature)
    learned = learn_rules(train, dom.rules.signature, start=start).rules
    assert probability(learned, "b", "weight(b) = 1", "lift(b)",
                       "lifted(b), weight(b) = 1") > 0.7
    assert probability(learned, "b", "weight(b) = 3", "lift(b)",
                       "lifted(b), weight(b) = 3") < 0.1


def test_split_on_lits_separates_wood_from_metal():
    """Mutant: SplitOnLits removed. Paint takes on wood with 0.9 and on metal with 0.3; a rule
    for painting anything gives both about 0.6, and restricting it to wood alone (AddLits)
    leaves metal's changes to the default rule's noise. Only the split gives both their
    probability."""
    dom, train = data(PAINT, 300, 0, METAL="0.3", REST="0.7")
    start = parse_rules("""
rule paint(X)
    not painted(X)
  -> 1: painted(X)
""", signature=dom.rules.signature)
    learned = learn_rules(train, dom.rules.signature, start=start).rules
    wood = probability(learned, "a", "wood(a)", "paint(a)", "wood(a), painted(a)")
    metal = probability(learned, "c", "", "paint(c)", "painted(c)")
    assert wood > 0.8 and 0.15 < metal < 0.45


def test_add_lits_restricts_a_rule_to_where_it_acts():
    """Mutant: AddLits removed. Paint never takes on metal: one move from the rule for painting
    anything, the best is to restrict it to wood (the default rule predicts metal's "no
    change" as well as a rule of its own would, for no literal); without AddLits the best
    move is the split, which pays for a rule ``not wood(X)`` besides."""
    dom, train = data(PAINT, 200, 0, METAL="0", REST="1")
    start = parse_rules("""
rule paint(X)
    not painted(X)
  -> 1: painted(X)

rule wash(X)
    painted(X)
  -> 1: not painted(X)
""", signature=dom.rules.signature)
    learned = learn_rules(train, dom.rules.signature, start=start, max_steps=1).rules
    paint = [r for r in learned.rules if r.action.name == "paint"]
    assert len(paint) == 1 and any(str(i) == "wood(X)" for i in paint[0].context)
