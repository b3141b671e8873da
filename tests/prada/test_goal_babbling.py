"""GLIB's goal babbling (prada.goal_babbling): novel goals, planned for with the learned
rules, the goal's action once its literals hold, random actions when nothing can be planned."""

import numpy as np

from nidrules import Action, Atom, Literal, Transition, parse_document
from prada.goal_babbling import BabbledGoal, GoalBabbler, make_goal_babbler
from tests.prada_problems import CORRIDOR, PLACES, at

RULES = parse_document(CORRIDOR, "<corridor>").rules


def test_a_goal_that_holds_gets_its_action_and_one_that_does_not_a_plan():
    """Catches the goal's action taken before its literals hold (or never), and the plan
    made with no rules instead of the learned ones: towards lit(p4) the babbler moves along
    the corridor, one planned step a decision, then presses."""
    babbler = GoalBabbler(RULES.signature, lambda experience: RULES, relearn_every=1)
    babbler.observe(Transition(at("p0"), Action("press", ("p0",)), at("p0")))  # learns RULES
    goal = BabbledGoal((Literal(Atom("at", ("p4",))),), Action("press", ("p4",)), "k")
    babbler.target, babbler._left = goal, 10
    state, kinds, rng = at("p0"), [], np.random.default_rng(0)
    for _ in range(6):
        decision = babbler.choose(state, RULES.ground_actions(state), rng)
        kinds.append(decision.kind)
        state = RULES.sample(state, decision.action, rng)
    assert kinds[:4] == ["toward"] * 4 and kinds[4] == "goal action"
    assert Atom("lit", ("p4",)) in state.atoms
    assert babbler.target is None


def test_goals_are_babbled_once_and_random_actions_fill_in():
    """Catches novelty not kept (the same goal babbled again) and a babbler that stops when
    it has nothing novel to babble: offered one goal over and over, which holds at the start,
    the babbler takes its action once and then random actions."""
    babbler = make_goal_babbler("glib-g1", RULES.signature, lambda experience: RULES)
    same = BabbledGoal((Literal(Atom("at", ("p1",))),), Action("move", ("p1", "p2")), "one")
    babbler._sample = lambda state, actions, rng: same
    rng, state = np.random.default_rng(1), at("p1")
    kinds = [babbler.choose(state, RULES.ground_actions(state), rng).kind for _ in range(5)]
    assert kinds == ["goal action"] + ["random"] * 4
    assert babbler.babbled == {"one"}


def test_lifted_goals_speak_of_the_action_s_objects():
    """GLIB-L's goals share a variable with their action, so novelty is over lifted goals
    (``next(X0, Z)`` then ``move(X0, X1)``), and each try's grounding binds the action's
    arguments. Catches a key of the ground goal (every grounding novel) and literals that say
    nothing of the action."""
    babbler = make_goal_babbler("glib-l2", RULES.signature, lambda e: RULES)
    rng = np.random.default_rng(2)
    actions = RULES.ground_actions(at("p0"))
    keys = set()
    for _ in range(200):
        goal = babbler._lifted(actions[int(rng.integers(len(actions)))], PLACES, rng)
        if goal is None:
            continue
        keys.add(goal.key)
        ground_args = {a for lit in goal.literals for a in lit.atom.args}
        assert ground_args & set(goal.action.args)
        assert all(not a[:1].isupper() for a in ground_args)  # ground
        assert 1 <= len(goal.literals) <= 2
    lifted_args = {a for predicates, _ in keys for _, args in predicates for a in args}
    assert lifted_args <= {"X0", "X1", "Z"}
    assert len(keys) < 200  # groundings of one lifted goal share its key


def test_a_goal_of_objects_gone_is_given_up():
    """Catches a goal kept into an episode of other objects (the planner then refuses a
    reward over objects the state does not have): GLIB's benchmark starts each episode in a
    training problem drawn at random."""
    babbler = GoalBabbler(RULES.signature, lambda experience: RULES)
    babbler.target = BabbledGoal((Literal(Atom("at", ("p9",))),), Action("press", ("p9",)),
                                 "gone")
    babbler._left = 5
    state = at("p0")
    decision = babbler.choose(state, RULES.ground_actions(state), np.random.default_rng(0))
    assert decision.action in RULES.ground_actions(state)
    assert babbler.target is None or babbler.target.key != "gone"


def test_a_plan_step_that_changes_nothing_ends_the_goal():
    """Catches a babbler that chases a goal its rules mispredict for all its patience
    (repeating an action that does nothing): a step without change drops the target."""
    babbler = GoalBabbler(RULES.signature, lambda experience: RULES)
    babbler.target = BabbledGoal((Literal(Atom("at", ("p4",))),), Action("press", ("p4",)),
                                 "far")
    babbler.observe(Transition(at("p0"), Action("move", ("p0", "p1")), at("p1")))
    assert babbler.target is not None
    babbler.observe(Transition(at("p1"), Action("move", ("p3", "p4")), at("p1")))
    assert babbler.target is None
