"""pddlgym's domains as pddlgym means them: its action predicates are the NID actions, each
operator a rule of one, the action literals out of the state; every one of its 87 domain
files imports or is refused for a stated reason (the files: ``nidrules/examples/pddlgym``)."""

from pathlib import Path

import numpy as np
import pytest

from cliargs import FileError
from nidrules import Action, Atom
from nidrules.ppddl import read_problems

DATA = Path(__file__).parents[3] / "nidrules" / "examples" / "pddlgym"
DOMAINS = DATA / "domains"
GLIB = ("glibblocks", "tireworld", "explodingblocks", "glibdoors", "easygripper")

# The files refused, and why: what has no NID form, or a file that is broken.
REFUSED = {
    "derivedblocks": "derived predicates are not read from PPDDL yet",
    "equalityblocks": "'forall' has no NID form",
    "fridge": "'exists' has no NID form",
    "manyblockssmallpilesnoclear": "'forall' has no NID form",
    "manyblockssmallpilesnoclearhand": "'forall' has no NID form",
    "manyblockssmallpilesnohand": "'forall' has no NID form",
    "quantifiedblocks": "'forall' has no NID form",
    "quantifiedblocks2": "a negated 'exists' has no NID form",
    "snake": "an equality with a constant",
    **{f"navigation{k}": "is never closed: 1 ')' missing" for k in range(2, 11)},
}


def _problem(name: str, test: bool = True, index: int = 0):
    folder = DATA / "problems" / (f"{name}_test" if test else name)
    files = sorted(folder.glob("*.pddl"))
    return read_problems([DOMAINS / f"{name}.pddl", files[index]])[0]


def test_every_domain_file_imports_or_is_refused_for_its_reason():
    """Catches a crash (a raw exception instead of a refusal), a domain that stops importing,
    and a refusal whose reason changes: 87 files, 18 refused, each for the reason listed."""
    files = sorted(DOMAINS.glob("*.pddl"))
    assert len(files) == 87
    refused = {}
    for path in files:
        try:
            read_problems([path])
        except FileError as e:
            refused[path.stem] = str(e)
    assert sorted(refused) == sorted(REFUSED)
    for name, reason in REFUSED.items():
        assert reason in refused[name], (name, refused[name])
        assert refused[name].startswith(f"{DOMAINS / name}.pddl:") and ":0:0:" not in refused[name]


def test_action_predicates_are_the_actions_and_operators_their_rules():
    """Catches the operator taken for the action (``pick_up(X, Robot)``), the action literal
    kept as a context literal (then no state, which lacks it, would ever let ``pickup`` act)
    and the literals of :init kept in the state."""
    p = _problem("glibblocks")
    actions = {(r.action.name, len(r.action.args)) for r in p.rules.rules}
    assert actions == {("pickup", 1), ("putdown", 1), ("stack", 2), ("unstack", 1)}
    assert p.rules.signature.declarations["pickup"].kind == "action"
    assert not any(a.predicate in {"pickup", "putdown", "stack", "unstack"}
                   for a in p.state.atoms)
    pickup = next(r for r in p.rules.rules if r.action.name == "pickup")
    assert pickup.action.args == ("X",)
    assert all(lit.atom.predicate != "pickup" for lit in pickup.context)
    assert "Robot" in {a for lit in pickup.context for a in lit.atom.args}  # deictic
    clear = sorted(a.args[0] for a in p.state.atoms if a.predicate == "clear"
                   and Atom("ontable", a.args) in p.state.atoms)
    successor = p.rules.successors(p.state, Action("pickup", (clear[0],)))
    assert not successor.rule.is_default
    (after, probability), = successor.outcomes
    assert probability == 1.0 and Atom("holding", (clear[0],)) in after.atoms


def test_several_operators_of_one_action_stay_apart_by_their_contexts():
    """Catches rules of one action whose contexts overlap (the default rule would then cover
    every state): explodingblocks' operators each name their own action literal, and the
    probabilistic put-down keeps its 0.1 of destroying the table."""
    p = _problem("explodingblocks")
    putdown = [r for r in p.rules.rules if r.action.name == "putdown"]
    assert len(putdown) == 1
    probabilities = sorted(o.probability for o in putdown[0].outcomes)
    assert probabilities == pytest.approx([0.1, 0.9])


def test_a_type_called_like_a_predicate_is_a_predicate_of_its_own():
    """Catches the easygripper clash (type and predicate ``room``) refused, or the two merged:
    the type's predicate is ``room_type``, held by every room object, and the predicate
    ``room`` holds where :init says it does."""
    p = _problem("easygripper")
    decls = p.rules.signature.declarations
    assert decls["room_type"].arity == 1 and decls["room"].arity == 1
    rooms = {a.args[0] for a in p.state.atoms if a.predicate == "room_type"}
    assert rooms and rooms == {a.args[0] for a in p.state.atoms if a.predicate == "room"}
    move = next(r for r in p.rules.rules if r.action.name == "move")
    predicates = {lit.atom.predicate for lit in move.context}
    assert {"room", "room_type", "at_robby"} <= predicates


@pytest.mark.parametrize("name", GLIB)
def test_the_glib_domains_test_problems_plan_with_the_true_operators(name):
    """Catches an import whose rules differ from the domain's meaning so that its goals are
    out of reach (an effect or a deictic reference lost): FF-Replan's method on the true
    operators reaches the goal of each domain's first test problem within GLIB's step limit
    (25; 100 for easygripper) in every round (tireworld: in some, its flat tyres can leave no
    way on)."""
    pytest.importorskip("pyperplan")
    from benchmarks.ippc.protocol import PlannerSettings, play_rounds

    p = _problem(name)
    steps = 100 if name == "easygripper" else 25
    n = 10 if name == "tireworld" else 3
    rounds = play_rounds("ff-replan", p.rules, p.state, p.goal, steps, n, PlannerSettings(),
                         np.random.SeedSequence(0))
    assert rounds.successes >= 1 if name == "tireworld" else rounds.successes == n


def test_action_predicates_that_are_no_predicates_are_refused_at_the_comment(tmp_path):
    """Catches a comment naming an undeclared predicate read as a 0-ary action (or ignored):
    the refusal stands at the comment's line and column."""
    text = (DOMAINS / "glibblocks.pddl").read_text()
    bad = tmp_path / "bad.pddl"
    bad.write_text(text.replace("(:actions pickup putdown", "(:actions pickup grab putdown"))
    with pytest.raises(FileError, match=r"bad.pddl:21:5: error: \(:actions \.\.\.\) names grab, "
                                        "which is no predicate of the domain"):
        read_problems([bad])


def test_an_operator_without_its_action_literal_is_refused(tmp_path):
    """Catches an operator without an action literal imported as a rule of no action (or of
    the operator's name, mixing the two conventions)."""
    text = (DOMAINS / "glibblocks.pddl").read_text()
    bad = tmp_path / "bad.pddl"
    bad.write_text(text.replace("(pickup ?x) \n", "\n", 1))
    with pytest.raises(FileError, match=r"operator pick-up: its precondition has no action "
                                        "literal; the domain's \\(:actions \\.\\.\\.\\) are "
                                        "pickup, putdown, stack, unstack"):
        read_problems([bad])
