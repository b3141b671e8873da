"""The rule learner: outcome learning, the score, the search and its command line."""

import json
import math

import numpy as np
import pytest

from nidrules import (
    Action,
    Atom,
    Dataset,
    Literal,
    State,
    Transition,
    format_rules,
    load,
    parse_rules,
    sample_trajectory,
)
from nidrules.cli import main
from nidrules.evaluation import domain, evaluate, sample_transitions, successor_distance, targets
from nidrules.examples import example_path
from nidrules.learning import learn_rules, score_rules
from nidrules.learning.search import WRITTEN
from nidrules.outcome_learning import (
    CoveredExample,
    OutcomeTable,
    covers,
    fit_probabilities,
    learn_outcomes,
    loo_loglik,
    rounded,
    with_seen_once,
)
from nidrules.rules import RuleSet


def ex(before, after, sub):
    objs = {o for a in before | after for o in a.args}
    return CoveredExample(State(before, objects=objs), State(after, objects=objs), sub)


ON_AB, HOLD_A = Atom("on", ("a", "b")), Atom("inhand", ("a",))


def test_outcomes_from_counts_and_noise():
    sub = {"X": "a", "Y": "b"}
    picked = ex({ON_AB}, {HOLD_A}, sub)
    stayed = ex({ON_AB}, {ON_AB}, sub)
    odd = ex({ON_AB}, {ON_AB, Atom("on", ("c", "d"))}, sub)  # names objects the rule does not
    table = OutcomeTable.from_examples([picked] * 6 + [stayed] * 3 + [odd])
    learned = learn_outcomes(table, alpha=0.1, p_min=1e-6)
    probs = {frozenset(map(str, o)): p for p, o in learned.outcomes}
    assert probs[frozenset({"inhand(X)", "not on(X, Y)"})] == pytest.approx(0.6)
    assert probs[frozenset()] == pytest.approx(0.3)
    assert learned.noise == pytest.approx(0.1)


def test_overlapping_outcomes_are_fitted_exactly():
    # rows: examples; outcome 0 covers 3 of them, outcome 1 covers 2, both cover 1
    cover = np.array([[1, 0], [1, 0], [1, 1], [0, 1], [0, 0]], dtype=bool)
    p, noise, ll = fit_probabilities(cover, 1e-9)
    assert p.sum() + noise == pytest.approx(1.0)
    assert noise == pytest.approx(0.2)
    # no other point of the simplex does better
    rng = np.random.default_rng(0)
    for _ in range(200):
        q = rng.dirichlet(np.ones(2)) * (1 - noise)
        per = cover @ q + noise * 1e-9
        assert np.log(per).sum() <= ll + 1e-9


@pytest.mark.parametrize("cover", [
    np.array([[1, 0], [0, 1], [0, 0]], dtype=bool),          # disjoint: closed form
    np.array([[1, 0], [1, 1], [0, 1], [0, 0]], dtype=bool),  # overlapping: refitted by EM
])
def test_leave_one_out_is_each_example_under_the_others_fit(cover):
    """Against refitting without each example by brute force; catches a closed form that
    forgets to remove the example from its own outcome's count (it would reward an outcome
    seen once) or from the noise count."""
    weights = np.array([3.0, 1.0, 2.0, 1.0][:len(cover)])
    expected = 0.0
    for r in range(len(cover)):
        rest = weights.copy()
        rest[r] -= 1
        p, noise, _ = fit_probabilities(cover, 1e-9, rest, noise_floor=0.01)
        expected += weights[r] * math.log(cover[r] @ p + noise * 1e-9)
    assert loo_loglik(cover, 1e-9, weights, noise_floor=0.01) == pytest.approx(expected,
                                                                                 rel=1e-6)


def test_an_outcome_seen_once_is_noise_to_leave_one_out():
    """The criterion's point: a singleton outcome earns the likelihood criterion log(1/n)
    instead of log(p_noise p_min), and leave-one-out nothing, so its literal is not worth
    keeping (catches a learner that explains single noisy changes with outcomes)."""
    sub = {"X": "a", "Y": "b"}
    table = OutcomeTable.from_examples([ex({ON_AB}, {HOLD_A}, sub)] * 8
                                       + [ex({ON_AB}, {ON_AB, HOLD_A}, sub)])
    plain = learn_outcomes(table, 0.5, 1e-10, 0.01, "likelihood")
    loo = learn_outcomes(table, 0.5, 1e-10, 0.01, "loo")
    assert len(plain.outcomes) == 2 and len(loo.outcomes) == 1


def test_an_outcome_seen_once_comes_back_for_prediction():
    """Leave-one-out leaves the outcome seen once out of the structure; the rule that is
    written predicts it with its maximum-likelihood probability 1/9 (catches a learner whose
    rules put a held-out recurrence down to noise, log(p_noise p_min) instead of log(1/9)),
    and counts its literals."""
    sub = {"X": "a", "Y": "b"}
    table = OutcomeTable.from_examples([ex({ON_AB}, {HOLD_A}, sub)] * 8
                                       + [ex({ON_AB}, {ON_AB, HOLD_A}, sub)])
    loo = learn_outcomes(table, 0.5, 1e-10, 0.01, "loo")
    kept = with_seen_once(loo, table, 1e-10, 0.01)
    probs = {frozenset(map(str, o)): p for p, o in kept.outcomes}
    assert probs == pytest.approx({frozenset({"inhand(X)", "not on(X, Y)"}): 8 / 9 * 0.99,
                                   frozenset({"inhand(X)"}): 1 / 9 * 0.99})
    assert kept.literals == loo.literals + 1
    assert with_seen_once(kept, table, 1e-10, 0.01) == kept


def test_probabilities_are_rounded_to_what_the_data_support():
    """Catches printing raw estimates (0.06896551724137931): three decimals, two significant
    digits for small probabilities, sums of exactly one, the noise floor kept."""
    probs, noise = rounded([20 / 29, 2 / 29, 1 / 3000], noise_floor=0.01)
    assert probs == (0.68966, 0.06897, 0.00033)
    assert sum(probs) + noise == pytest.approx(1.0, abs=1e-12)
    assert rounded([0.9, 1 / 15], 0.01) == ((0.9, 0.067), 0.033)
    assert rounded([0.99], 0.01) == ((0.99,), 0.01)
    assert rounded([0.9955], 0.01)[1] >= 0.01


def test_covers_is_the_likelihood_semantics():
    sub = {"X": "a", "Y": "b"}
    e = ex({ON_AB}, {HOLD_A}, sub)
    grab = frozenset({Literal(Atom("inhand", ("X",))), Literal(Atom("on", ("X", "Y")), False)})
    assert covers(grab, e, grab)
    assert not covers(frozenset(), e, grab)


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


def test_evaluation_improves_with_data():
    small = evaluate("slippery", 25, seed=0, test=200)
    large = evaluate("slippery", 200, seed=0, test=200)
    assert large["distance"] < small["distance"]
    assert large["loglik_learned"] > small["loglik_learned"]
    assert large["gap"] == pytest.approx(large["loglik_learned"] - large["loglik_true"])


def test_targets_are_checked_on_the_means():
    """Catches a monotonicity check that only compares neighbours in the wrong order or a gap
    check that starts before N = 300."""
    rows = [{"domain": "d", "n": n, "loglik_learned": ll, "gap": gap}
            for n, ll, gap in [(25, -9.0, -5.0), (100, -2.0, -0.5), (300, -1.5, -0.01),
                               (1000, -1.6, -0.015)]]
    (t,) = targets(rows)
    assert t["gap_met"] and t["worst_gap"] == -0.015
    assert not t["monotone"] and t["drops"] == [(300, 1000)]
    rows[3]["gap"] = -0.03
    assert not targets(rows)[0]["gap_met"]


def test_learn_and_score_commands(tmp_path, capsys):
    """The log of ``learn --log`` ends with the score of the file written, which ``score``
    reproduces; here rounding the probabilities changes the score, so a log that ends with
    the search's last move (not the rounding) fails."""
    rules_file = str(example_path("robot.nid"))
    data, out, log = tmp_path / "d.nid", tmp_path / "r.nid", tmp_path / "log.json"
    assert main(["sample-data", rules_file, "--state", str(example_path("robot_state.nid")),
                 "--steps", "60", "--seed", "2", "-o", str(data)]) == 0
    assert main(["learn", str(data), "-o", str(out), "--log", str(log)]) == 0
    entries = json.loads(log.read_text())
    assert entries and all({"step", "operator", "score"} <= set(e) for e in entries)
    capsys.readouterr()
    assert main(["score", str(out), str(data), "--json"]) == 0
    scored = json.loads(capsys.readouterr().out)
    assert set(scored) == {"n", "loglik", "penalty", "score"} and scored["n"] == 60
    assert scored["score"] == pytest.approx(entries[-1]["score"], abs=1e-6)
    assert entries[-1]["operator"] == WRITTEN
    assert abs(entries[-2]["score"] - entries[-1]["score"]) > 1e-3
    assert main(["score", rules_file, str(data), "--alpha", "0", "--json"]) == 0
    truth = json.loads(capsys.readouterr().out)
    assert truth["penalty"] == 0


def test_evaluate_keeps_runs_and_rules_and_reads_user_domains(tmp_path, capsys):
    """Several seeds per size with mean and spread (fewer at one size with --seeds-at),
    learned rule files kept, finished runs reused by a second call, and a user's rule file
    with its own start state."""
    user = tmp_path / "mine.nid"
    user.write_text(example_path("slippery.nid").read_text()
                    + example_path("slippery_state.nid").read_text())
    out = tmp_path / "ev"
    args = ["evaluate", "--domains", f"exploding,{user}", "--sizes", "20,40", "--seeds", "2",
            "--seeds-at", "20=1", "--test", "30", "--jobs", "1", "--out", str(out)]
    assert main(args) == 0
    printed = capsys.readouterr().out
    summary = json.loads((out / "summary.json").read_text())
    rows = {(r["domain"], r["n"]): r for r in summary["summary"]}
    assert set(rows) == {("exploding", 20), ("exploding", 40), ("mine", 20), ("mine", 40)}
    assert {n: r["seeds"] for (_, n), r in rows.items()} == {20: 1, 40: 2}
    assert all(r["gap_sd"] >= 0 and r["cpu_seconds"] > 0 for r in rows.values())
    assert "worst gap from N = 300" not in printed and "mine" in printed
    files = sorted(p.name for p in (out / "rules").iterdir())
    assert files[0] == "exploding-n20-s0.nid" and len(files) == 6
    assert load(out / "rules" / "mine-n40-s1.nid").rules is not None
    stamps = {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*.json")}
    assert main(args) == 0
    assert {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*.json")} == stamps


def test_evaluate_reports_concepts_given_and_invented(tmp_path, capsys, monkeypatch):
    """``--concepts given,invent`` with a primitive-only variant: one series per domain and
    concepts, the primitive variant's learner told no derived symbol, and issue 24's target
    (invented against given at N = CONCEPT_N) printed per primitive series. Catches an
    evaluation that hands the primitive variant the true concepts, drops a concepts mode, or
    compares against the wrong series."""
    from nidrules import evaluation

    monkeypatch.setattr(evaluation, "CONCEPT_N", 40)
    told = []
    real = evaluation.learn_rules
    monkeypatch.setattr(evaluation, "learn_rules", lambda train, sig, *a, **k: (
        told.append((len(sig.derived), k["concepts"])), real(train, sig, *a, **k))[1])
    out = tmp_path / "ev"
    assert main(["evaluate", "--domains", "slippery,slippery-primitive", "--concepts",
                 "given,invent", "--sizes", "40", "--seeds", "1", "--test", "50", "--jobs", "1",
                 "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    summary = json.loads((out / "summary.json").read_text())
    series = {(r["domain"], r["concepts"]) for r in summary["summary"]}
    assert series == {(d, c) for d in ("slippery", "slippery-primitive")
                      for c in ("given", "invent")}
    assert sorted(told) == [(0, "given"), (0, "invent"), (2, "given"), (2, "invent")]
    gaps = {(r["domain"], r["concepts"]): r["gap"] for r in summary["summary"]}
    targets = {t["concepts"]: t for t in summary["concept_targets"]}
    assert set(targets) == {"given", "invent"}
    assert targets["invent"]["difference"] == pytest.approx(
        gaps["slippery-primitive", "invent"] - gaps["slippery", "given"])
    assert "slippery-primitive" in printed and "vs" in printed
    assert (out / "rules" / "slippery-primitive-n40-s0-invent.nid").is_file()


def test_evaluate_refuses_a_rule_file_without_start_states(tmp_path, capsys):
    rules_only = tmp_path / "r.nid"
    rules_only.write_text(example_path("slippery.nid").read_text())
    assert main(["evaluate", "--domains", str(rules_only), "--out", str(tmp_path / "o")]) == 1
    assert "holds no state to start episodes from" in capsys.readouterr().err


def test_learner_reads_libprada_data(tmp_path, capsys):
    from nidrules import libprada
    rules = load(example_path("slippery.nid")).rules
    start = load(example_path("slippery_state.nid"), rules.signature).states[0]
    traj = sample_trajectory(rules, start, 30, np.random.default_rng(0))
    (tmp_path / "data.dat").write_text(libprada.write_data(Dataset((traj,), rules.signature)))
    (tmp_path / "symbols.dat").write_text(libprada.write_symbols(rules.signature))
    assert main(["learn", str(tmp_path / "data.dat"), "--from", "libprada", "--symbols",
                 str(tmp_path / "symbols.dat"), "-o", str(tmp_path / "r.nid")]) == 0
    assert load(tmp_path / "r.nid").rules is not None


def test_libprada_learning_makes_rules_libprada_reads(robot, robot_state):
    """With libprada=True every learned rule converts to libPRADA's format; catches a learner
    that leaves a reference libPRADA cannot hold (its variable in other literals, or bound
    by no positive literal: libPRADA halts on "negated free deictic references")."""
    from nidrules import libprada

    traj = sample_trajectory(robot, robot_state, 120, np.random.default_rng(1))
    result = learn_rules(list(traj.transitions()), robot.signature, libprada=True)
    libprada.write_rules(result.rules)  # raises ValueError for a rule libPRADA refuses
    assert len(result.rules) > 0


def test_evaluation_scores_the_learned_rules_on_held_out_transitions(tmp_path):
    """Catches an evaluation that scores the learned rules on their training transitions
    (which fit them better), one that draws its held-out transitions from the training
    stream (whose first N are the training set), or that reports a likelihood of other rules
    than those it writes: the reported value is the written rules' mean log likelihood on
    the held-out transitions the docstring names, and differs from the training set's."""
    from nidrules import load
    from nidrules.evaluation import mean_loglik
    from nidrules.learning import DEFAULT_P_MIN_DEFAULT
    from nidrules.rules import DEFAULT_P_MIN

    out = tmp_path / "learned.nid"
    row = evaluate("slippery", 40, seed=3, test=150, rules_out=out)
    dom = domain("slippery")
    learned = load(str(out), dom.rules.signature).rules
    held_out = sample_transitions(dom, 150, np.random.default_rng([3, 0]))
    train = sample_transitions(dom, 40, np.random.default_rng([3, 1]))
    on_held_out = mean_loglik(learned, held_out, DEFAULT_P_MIN, DEFAULT_P_MIN_DEFAULT)
    assert row["loglik_learned"] == pytest.approx(on_held_out, rel=1e-9)
    assert on_held_out != pytest.approx(mean_loglik(learned, train, DEFAULT_P_MIN,
                                                    DEFAULT_P_MIN_DEFAULT), rel=1e-3)
