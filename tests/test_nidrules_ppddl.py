"""PPDDL in and out: pddlgym (an independent PPDDL reader and simulator) samples exported
domains with our distributions, an IPPC-style domain imports to exact rules PRADA plans with,
round trips keep the semantics, and what PPDDL cannot say is refused at its place."""

import warnings
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
from scipy.stats import chisquare

from nidrules import Action, load, parse_document
from nidrules.cli import main
from nidrules.examples import example_path
from nidrules.ppddl.files import import_files
from nidrules.ppddl.parsing import parse_domain
from nidrules.ppddl.writer import write_domain
from nidrules.rules import keep_state
from prada import RuleSetWorld, make_planner, reward_for, run_episode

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
BLOCKS = str(example_path("exploding_blocks.pddl"))
BLOCKS_P1 = str(example_path("exploding_blocks_p1.pddl"))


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


def load_text(text: str):
    return parse_document(text, "<converted>")


def test_exploding_blocks_imports_to_exact_rules():
    # 'when' inside 'probabilistic' splits put_on_block in the detonated and the intact case;
    # would fail for an importer that ignored the condition (destroying in both cases) or
    # the mass the probabilistic effect leaves to no change
    doc = load_text(import_files(BLOCKS, BLOCKS_P1))
    rules, state = doc.rules, doc.states[0]
    base = {("emptyhand", ()), ("on", ("b2", "b3"))}

    def changes(s):
        dist = rules.successors(s, Action("put_on_block", ("b2", "b3")))
        return {(frozenset(t.atoms - s.atoms), frozenset(s.atoms - t.atoms)): p
                for t, p in dist.outcomes}

    holding = state.replace_atoms((state.atoms - {("emptyhand", ()), ("on", ("b2", "b1"))})
                                  | {("holding", ("b2",)), ("clear", ("b1",))})
    lost = frozenset({("holding", ("b2",)), ("clear", ("b3",))})
    intact = changes(holding)
    assert intact == pytest.approx({
        (frozenset(base), lost): 0.9,
        (frozenset(base), lost | {("no_destroyed", ("b3",)), ("no_detonated", ("b2",))}): 0.1})
    detonated = holding.replace_atoms(holding.atoms - {("no_detonated", ("b2",))})
    assert changes(detonated) == pytest.approx({(frozenset(base), lost): 1.0})
    assert doc.goals[0].items[0].atom == ("on", ("b1", "b3"))


def test_prada_plans_on_the_imported_domain():
    # would fail for an importer that loses the types, swaps parameters or drops an action:
    # the four-step plan (unstack b2, put it down, pick b1 up, put it on b3) is then missing
    doc = load_text(import_files(BLOCKS, BLOCKS_P1))
    rules, state = doc.rules, doc.states[0]
    reward = reward_for(doc.goals)
    planner = make_planner("prada", rules, samples=300)
    rng = np.random.default_rng(0)
    episodes = [run_episode(planner, RuleSetWorld(rules, state, rng, keep_state), reward,
                            rules.signature, 8, rng) for _ in range(5)]
    assert sum(e.success for e in episodes) >= 4
    assert [str(a) for a in episodes[0].actions[:2]] == ["pick_up(b2, b1)", "put_down(b2)"]


def test_deictic_references_and_several_rules_take_the_general_form():
    # the example domain's deictic references and alternative rules need 'when'/'forall';
    # the pddl package (an independent parser) reads the result
    rules = load(example_path("exploding.nid")).rules
    text = write_domain(rules, "exploding")
    domain = parse_domain(text).value
    assert {a.name for a in domain.actions} == {"pickup", "puton"}
    assert ":conditional-effects" in text and "(forall (?x) (when" in text
    assert "0.3 (and (on ?x ?y) (not (holding ?x)) (detonated ?x) (destroyed ?y))" in text


def test_what_ppddl_cannot_say_is_refused_at_its_place(tmp_path, capsys):
    robot = str(example_path("robot.nid"))
    assert main(["convert", "--from", "nid", "--to", "ppddl", robot, "-o",
                 str(tmp_path / "r")]) == 1
    err = capsys.readouterr().err
    assert f"{robot}:5:12: error: no PPDDL form: size: functions" in err
    assert not (tmp_path / "r" / "domain.pddl").exists()
    bad = tmp_path / "bad.pddl"
    bad.write_text("(define (domain x)\n  (:requirements :non-deterministic)\n"
                   "  (:predicates (p ?a))\n  (:action a :parameters (?x)\n"
                   "   :effect (oneof (p ?x) (not (p ?x)))))\n")
    assert main(["convert", "--from", "ppddl", "--to", "nid", str(bad), "-o", "-"]) == 1
    assert f"{bad}:5:12: error: a 'oneof' effect has no probabilities" in \
        capsys.readouterr().err
    broken = Path(tmp_path / "broken.pddl")
    broken.write_text("(define (domain x)\n  (:predicates (p ?a)\n")
    assert main(["convert", "--from", "ppddl", "--to", "nid", str(broken), "-o", "-"]) == 1
    assert f"{broken}:2:21: error: the file ends too early; expected '(', ')'" in \
        capsys.readouterr().err


def test_a_problem_gives_the_objects_their_types():
    # would fail for an importer that forgets the typed objects' type atoms (no rule with a
    # typed parameter would ever apply)
    doc = load_text(import_files(BLOCKS, BLOCKS_P1))
    state = doc.states[0]
    assert state.objects == {"b1", "b2", "b3"}
    assert {("block", (b,)) for b in ("b1", "b2", "b3")} <= state.atoms
