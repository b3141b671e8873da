"""PRADA as libPRADA 1.2 plans: its plan values, every reward type, maximizing a sum of counts,
and no action when nothing earns reward. Values are computed by hand from libPRADA's
semantics (its sources: prada.cpp's inferStateRewards_limited_sum and calcDerived1); each
test names the wrong implementation it catches."""

import json

import numpy as np
import pytest

from nidrules import Action, Atom, AvoidGoal, Goal, Literal, MaximizeGoal, State, parse_document
from nidrules.examples import example_path
from prada import PRADA, SST, UCT, GroundModel, reward_for
from prada.cli import main

G = 0.95
PUSH = """predicates: done/1
actions: push/1
rule push(X) not done(X) -> 0.5: done(X)
                            0.5: no change
"""


@pytest.fixture(scope="module")
def push():
    doc = parse_document(PUSH + "objects: a, b\nstate: done(b)\n")
    return doc.rules, doc.states[0]


def test_a_fixed_plan_has_libprada_s_value(push):
    """push(a) twice. libPRADA's network: P(done(a)) is 0, then 0.5, then (the rule applies
    with 0.5 and leaves done(a) at its marginal otherwise, inferState) 0.5 * 0.5 + 0.5 *
    (0.5 + 0.5 * 0.5) = 0.625; its value sums gamma^t R_t from t = 0. Catches counting the
    reward one step later (value / 0.95) and leaving out the start state's reward (the
    second case)."""
    rules, state = push
    planner = PRADA(rules, horizon=2, samples=10)
    twice = [Action("push", ("a",))] * 2
    goal = reward_for(Goal((Literal(Atom("done", ("a",))),)))
    assert planner.value(state, goal, twice) == pytest.approx(G * 0.5 + G**2 * 0.625)
    both = reward_for(Goal((Literal(Atom("done", ("a",))), Literal(Atom("done", ("b",)))),
                           "sum"))
    assert planner.value(state, both, twice) == pytest.approx(1 + G * 1.5 + G**2 * 1.625)
    # one action: the belief after it persists to the horizon
    assert planner.value(state, goal, twice[:1]) == pytest.approx(G * 0.5 + G**2 * 0.5)


def test_sampled_planners_use_the_same_convention():
    """A deterministic push: SST and UCT value push(a) at R(s0) + gamma R(s1) (+ gamma^2 R(s2)
    for UCT's horizon 2). Catches a planner that discounts from the first action on."""
    doc = parse_document("predicates: done/1\nactions: push/1\n"
                         "rule push(X) not done(X) -> 1: done(X)\nobjects: a\nstate:\n")
    rules, state = doc.rules, doc.states[0]
    goal = reward_for(Goal((Literal(Atom("done", ("a",))),)))
    sst = SST(rules, horizon=1, branching=1).plan(state, goal, np.random.default_rng(0))
    assert sst.action == Action("push", ("a",)) and sst.value == pytest.approx(G)
    uct = UCT(rules, horizon=2, episodes=20).plan(state, goal, np.random.default_rng(0))
    assert uct.action == Action("push", ("a",)) and uct.value == pytest.approx(G + G**2)


@pytest.mark.parametrize("planner", [PRADA, UCT, SST])
def test_no_action_when_nothing_earns_reward(push, planner):
    """done(b) already holds and nothing undoes it: no plan earns more than doing nothing.
    Catches a planner that returns an arbitrary action (today's puton with an empty hand)."""
    rules, state = push
    goal = reward_for(Goal((Literal(Atom("done", ("b",))),)))
    plan = planner(rules, 2).plan(state, goal, np.random.default_rng(0))
    assert plan.action is None and "doing nothing" in plan.reason
    assert plan.baseline == pytest.approx(1 + G + G**2)


def test_cli_says_so(capsys, tmp_path):
    """JSON: action null with a reason; text: a message; exit 0 either way."""
    domain = tmp_path / "push.nid"
    domain.write_text(PUSH)
    state = tmp_path / "s.nid"
    state.write_text(PUSH.split("rule")[0] + "objects: a, b\nstate: done(b)\n")
    args = ["plan", "--rules", str(domain), "--state", str(state), "--goal", "done(b)"]
    assert main(args + ["--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["action"] is None and out["plan"] == [] and "doing nothing" in out["reason"]
    assert main(args) == 0
    assert capsys.readouterr().out.startswith("no action: no sampled plan earns more reward")


TOWER = example_path("tower.nid").read_text()


@pytest.fixture(scope="module")
def tower():
    doc = parse_document(TOWER + "objects: a, b, c, t\nstate: block(a), block(b), block(c), "
                         "table(t), on(a, t), on(b, t), on(c, t)\n")
    return doc.rules, doc.states[0]


def test_maximizing_a_sum_of_counts_side_by_side_with_libprada_by_hand(tower):
    """'Build a high tower': maximize sum_height() = sum of height(X) = count Y above(X, Y).
    By hand with libPRADA's network (noise as no change, the transitive closure as the
    noisy-or of chains, counts and sums as expectations). From the table, after grab(a),
    puton(b): P(on(a, b)) = 0.56, P(on(a, t)) = 0.2, P(above(a, t)) = 1 - 0.8 * (1 - 0.56) =
    0.648, E[height(a)] = 1.208, E[sum_height] = 3.208 (after grab(a) alone 2.2): the plan is
    worth less than doing nothing (3 for three steps), so libPRADA's planner (value above
    doing nothing) takes no action, nor do we. With a in the hand, puton(b) gives
    E[height(a)] = 0.7 + 0.7 and E[sum_height] = 3.4, puton(t) only 2.7: the chosen action
    and its value are libPRADA's. Catches expectations of counts or sums computed from the
    most likely state, and a closure that is not libPRADA's noisy-or."""
    rules, state = tower
    goal = reward_for(MaximizeGoal(Atom("sum_height", ())))
    planner = PRADA(rules, horizon=2, samples=300)
    plan = [Action("grab", ("a",)), Action("puton", ("b",))]
    assert planner.value(state, goal, plan) == pytest.approx(3 + G * 2.2 + G**2 * 3.208)
    assert planner.plan(state, goal, np.random.default_rng(0)).action is None
    holding = State(state.atoms - {Atom("on", ("a", "t"))} | {Atom("inhand", ("a",))},
                    state.functions, state.objects)
    chosen = PRADA(rules, horizon=1, samples=50).plan(holding, goal, np.random.default_rng(0))
    assert chosen.action in (Action("puton", ("b",)), Action("puton", ("c",)))
    assert chosen.value == pytest.approx(2 + G * 3.4)
    assert chosen.baseline == pytest.approx(2 + G * 2)


def test_expectations_of_derived_functions_are_exact_on_known_states(tower):
    """On a state known for sure the network's expectations are the state's values; catches
    a grounding of counts, sums, averages, maxima, differences or reward functions that
    differs from their meaning in nidrules."""
    doc = parse_document(TOWER.split("\nrule")[0] + """
functions: size/1
derived mean() <- avg size
derived tallest() <- max height
derived rise(X) <- size(Y) - size(X): on(X, Y)
derived bonus() <- reward 3: on(X, Y), block(Y)
derived stacked() <- count X, Y: on(X, Y), block(Y)
objects: a, b, c, t
state: block(a), block(b), block(c), table(t), on(a, b), on(b, t), on(c, t),
       size(a) = 1, size(b) = 3
""")
    state, sig = doc.states[0], doc.signature
    from nidrules import RuleSet

    rules = RuleSet((), signature=sig)
    model = GroundModel(rules, state.sorted_objects(), state.functions)
    names = {"sum_height", "mean", "tallest", "rise", "bonus", "stacked"}
    model.require_derived(names)
    ext = model.complete(model.marginals(state)[None, :])[0]
    truth = sig.view(state).functions
    for (name, args), value in truth.items():
        if name in names:
            assert ext[model.index[Atom(name, args)]] == pytest.approx(value), (name, args)


def test_every_reward_type_in_expectation():
    """On a belief with P(done(a)) = 0.3, P(done(b)) = 0.6, by hand (libPRADA's formulas):
    all 0.18, sum 0.9, any max(0.3, 0.6) = 0.6, avoid the state {done(a)}: 1 - 0.3 * 0.4,
    maximize count(done) 0.9, and the product of 'any' and 'avoid'. Catches a reward that is
    evaluated on the most likely state, and a product that adds."""
    doc = parse_document("predicates: done/1\nactions: push/1\n"
                         "derived n() <- count X: done(X)\n"
                         "rule push(X) not done(X) -> 1: done(X)\n")
    model = GroundModel(doc.rules, ["a", "b"])
    lits = (Literal(Atom("done", ("a",))), Literal(Atom("done", ("b",))))
    avoid = AvoidGoal((State([Atom("done", ("a",))]),))
    cases = [(Goal(lits), 0.18), (Goal(lits, "sum"), 0.9), (Goal(lits, "any"), 0.6),
             (avoid, 1 - 0.3 * 0.4), (MaximizeGoal(Atom("n", ())), 0.9),
             ([Goal(lits, "any"), avoid], 0.6 * (1 - 0.3 * 0.4))]
    for goal, expected in cases:
        reward = reward_for(goal)
        reward.prepare(model)
        P = np.zeros((1, model.n_primitive))
        P[0, model.index[lits[0].atom]], P[0, model.index[lits[1].atom]] = 0.3, 0.6
        assert reward.expected(model, model.complete(P))[0] == pytest.approx(expected), goal


def test_libprada_demo_style_files_plan_unchanged(tmp_path, capsys):
    """A libPRADA domain with count and sum symbols and a maximize-function reward, in its
    own files and flags (discount, horizon, samples, noise softener); the same action and
    value as the same domain in our language. Catches a libPRADA path that reads any file
    differently from ours."""
    from nidrules import libprada

    rules = parse_document(TOWER).rules
    (tmp_path / "symbols.dat").write_text(libprada.write_symbols(rules.signature))
    (tmp_path / "rules.dat").write_text(libprada.write_rules(rules))
    state = parse_document(TOWER.split("\nrule")[0] + "\nobjects: a, b, c, t\nstate: "
                           "block(a), block(b), block(c), table(t), on(a, t), on(b, t), "
                           "on(c, t)\n").states[0]
    (tmp_path / "state.dat").write_text(libprada.write_state(state))
    (tmp_path / "reward.dat").write_text("2\nsum_height()\n")
    flags = ["--discount", "0.9", "--horizon", "3", "--samples", "200", "--noise-softener",
             "0.5", "--json"]
    assert main(["plan", "--from", "libprada", "--symbols", str(tmp_path / "symbols.dat"),
                 "--rules", str(tmp_path / "rules.dat"), "--state", str(tmp_path / "state.dat"),
                 "--goal", str(tmp_path / "reward.dat"), *flags]) == 0
    theirs = json.loads(capsys.readouterr().out)
    (tmp_path / "r.nid").write_text(TOWER)
    (tmp_path / "s.nid").write_text("objects: a, b, c, t\nstate: block(a), block(b), "
                                    "block(c), table(t), on(a, t), on(b, t), on(c, t)\n")
    assert main(["plan", "--rules", str(tmp_path / "r.nid"), "--state",
                 str(tmp_path / "s.nid"), "--goal", "maximize: sum_height()", *flags]) == 0
    ours = json.loads(capsys.readouterr().out)
    assert theirs["plan"] == ours["plan"] and theirs["value"] == pytest.approx(ours["value"])
    assert theirs["action"].startswith("grab(")
