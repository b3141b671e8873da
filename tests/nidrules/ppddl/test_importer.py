"""PPDDL domains and problems as NID rule sets: exploding blocks imports to exact rules that
PRADA plans with, and a problem's objects get their types."""

import numpy as np
import pytest

from nidrules import Action
from nidrules.examples import example_path
from nidrules.ppddl.files import import_files
from nidrules.rules import keep_state
from prada import RuleSetWorld, make_planner, reward_for, run_episode
from tests.conversions import load_text

BLOCKS = str(example_path("exploding_blocks.pddl"))
BLOCKS_P1 = str(example_path("exploding_blocks_p1.pddl"))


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


def test_a_problem_gives_the_objects_their_types():
    # would fail for an importer that forgets the typed objects' type atoms (no rule with a
    # typed parameter would ever apply)
    doc = load_text(import_files(BLOCKS, BLOCKS_P1))
    state = doc.states[0]
    assert state.objects == {"b1", "b2", "b3"}
    assert {("block", (b,)) for b in ("b1", "b2", "b3")} <= state.atoms
