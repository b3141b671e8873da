"""NID rule sets as PPDDL domains: pddlgym samples the exported transitions with our
distribution, reading them back keeps every successor distribution, and deictic references take
the general form."""

import warnings
from collections import Counter

import numpy as np
import pytest
from scipy.stats import chisquare

from nidrules import Action, load
from nidrules.cli import main
from nidrules.examples import example_path
from nidrules.ppddl.files import import_files
from nidrules.ppddl.parsing import parse_domain
from nidrules.ppddl.writer import write_domain
from tests.conversions import load_text

PAINT = """predicates: block/1, holding/1, painted/1, wet/0, ontable/1
actions: pickup/1, paint/1, dry/0

rule pickup(X)
    block(X), ontable(X), not wet()
  -> 0.7: holding(X), not ontable(X)
     0.2: no change
     0.1: noise

rule paint(X)
    block(X), holding(X)
  -> 0.5: painted(X), wet()
     0.3: painted(X)
     0.2: wet()

rule dry()
    wet()
  -> 0.8: not wet()
     0.2: no change
"""
PAINT_STATE = "objects: a, b\nstate: block(a), block(b), holding(a), ontable(b), wet()\n"


@pytest.fixture
def paint(tmp_path):
    rules_file, state_file = tmp_path / "paint.nid", tmp_path / "state.nid"
    rules_file.write_text(PAINT)
    state_file.write_text(PAINT_STATE)
    assert main(["convert", "--from", "nid", "--to", "ppddl", str(rules_file), "--state",
                 str(state_file), "-o", str(tmp_path / "out")]) == 0
    rules = load(rules_file).rules
    return rules, load(state_file, rules.signature).states[0], tmp_path / "out"


def _ours(rules, state, action):
    """Our successor distribution with the noise outcome as no change (PPDDL's encoding)."""
    dist = rules.successors(state, action)
    probs = Counter({s.atoms: p for s, p in dist.outcomes})
    probs[state.atoms] += dist.noise
    return probs


def test_pddlgym_samples_exported_transitions_with_our_distribution(paint):
    # A chi-square test per action. It would fail for an exporter that renormalised the
    # outcomes without the noise mass (0.7/0.2 -> 0.78/0.22), swapped probabilities between
    # outcomes, or dropped an outcome's change; the last assert shows the test has the power
    # to see the first of these.
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        from pddlgym.core import PDDLEnv
    rules, state, out = paint
    (out / "problems").mkdir()
    (out / "problem.pddl").rename(out / "problems" / "problem.pddl")
    env = PDDLEnv(str(out / "domain.pddl"), str(out / "problems"), operators_as_actions=True)
    start, _ = env.reset()
    objects = {o.name: o for o in start.objects}
    predicates = {p.name: p for p in env.action_predicates}
    np.random.seed(0)  # pddlgym draws outcomes from numpy's global generator
    n = 3000
    for name, args in [("paint", ("a",)), ("pickup", ("b",)), ("dry", ())]:
        ours = _ours(rules, state.replace_atoms(state.atoms - {("wet", ())})
                     if name == "pickup" else state, Action(name, args))
        counts = Counter()
        for _ in range(n):
            begin = start if name != "pickup" else start.with_literals(
                {lit for lit in start.literals if lit.predicate.name != "wet"})
            env.set_state(begin)
            after, *_ = env.step(predicates[name](*(objects[a] for a in args)))
            counts[frozenset((lit.predicate.name, tuple(o.name for o in lit.variables))
                             for lit in after.literals)] += 1
        assert set(counts) <= set(ours)
        keys = sorted(ours, key=sorted)
        observed = [counts[k] for k in keys]
        expected = [n * ours[k] for k in keys]
        assert chisquare(observed, expected).pvalue > 1e-3, (name, observed, expected)
        if name == "pickup":
            renormalised = [n * ours[k] / 0.9 if k != state.atoms - {("wet", ())} else
                            n * (ours[k] - 0.1) / 0.9 for k in keys]
            assert chisquare(observed, renormalised).pvalue < 1e-6


def test_plain_round_trip_keeps_every_successor_distribution(paint):
    # would fail for a writer or reader that loses a probability, a change or a context
    # literal (each changes some action's distribution in some state below)
    rules, state, out = paint
    back = load_text(import_files(str(out / "domain.pddl"), str(out / "problem.pddl")))
    assert back.states[0] == state
    states = [state, state.replace_atoms(state.atoms - {("wet", ())}),
              state.replace_atoms(frozenset({("block", ("a",)), ("ontable", ("a",))}))]
    for s in states:
        for action in rules.ground_actions(s):
            assert _ours(back.rules, s, action) == pytest.approx(_ours(rules, s, action))


def test_deictic_references_and_several_rules_take_the_general_form():
    # the example domain's deictic references and alternative rules need 'when'/'forall';
    # the pddl package (an independent parser) reads the result
    rules = load(example_path("exploding.nid")).rules
    text = write_domain(rules, "exploding")
    domain = parse_domain(text).value
    assert {a.name for a in domain.actions} == {"pickup", "puton"}
    assert ":conditional-effects" in text and "(forall (?x) (when" in text
    assert "0.3 (and (on ?x ?y) (not (holding ?x)) (detonated ?x) (destroyed ?y))" in text
