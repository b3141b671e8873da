"""Concept invention: the concept language, which proposals the data keep, and the search that
keeps what improves the score."""

import numpy as np
import pytest

from nidrules import format_rules, load, parse_document, parse_rules
from nidrules.evaluation import domain, mean_loglik
from nidrules.examples import example_path
from nidrules.learning import learn_rules
from nidrules.learning.concepts import distinct, proposals
from nidrules.rules import RuleSet
from nidrules.signature import Signature
from nidrules.simulate import sample_trajectory

BLOCKS = parse_document("""
predicates: on/2, inhand/1, table/1
actions: grab/1

derived clear(X) <- forall Y: not on(Y, X)
""").signature


def written(derivations, signature=BLOCKS) -> dict[str, str]:
    """Each derivation's name and its line as the printer writes it."""
    sig = Signature(signature.declarations, (*signature.derived, *derivations))
    text = format_rules(RuleSet((), parse_rules("default\n  -> 1: no change").default, sig))
    lines = [line for line in text.splitlines() if line.startswith("derived ")]
    return {line.split()[1].split("(")[0]: line for line in lines}


def test_the_concept_language_has_every_form_with_readable_names():
    """Catches a concept language without one of its forms (forall-not in either argument,
    zero-ary, exists over a conjunction, transitive closure, count with a conjunction, a
    threshold of a count), one that proposes a concept the signature defines already under
    another name (``clear``), and names that are not the definitions' own."""
    found = written(proposals(BLOCKS, {"on", "inhand", "table"},
                              {"n_on_plus_not_table": 3}))
    assert found["no_inhand"] == "derived no_inhand() <- forall X: not inhand(X)"
    assert found["on_nothing"] == "derived on_nothing(X) <- forall Y: not on(X, Y)"
    assert "nothing_on" not in found  # the signature's clear(X)
    assert found["on_a_table"] == "derived on_a_table(X) <- exists Y: on(X, Y), table(Y)"
    assert found["a_table_on"] == "derived a_table_on(X) <- exists Y: on(Y, X), table(Y)"
    assert found["on_plus"] == "derived on_plus(X, Y) <- + on"
    assert found["n_on_plus_not_table"] == \
        "derived n_on_plus_not_table(X) <- count Y: on_plus(X, Y), not table(Y)"
    assert found["n_on_plus_not_table_ge_3"] == \
        "derived n_on_plus_not_table_ge_3(X) <- n_on_plus_not_table(X) >= 3"
    assert "n_on_plus_not_table_ge_4" not in found


def test_a_proposal_named_like_a_symbol_gets_a_number():
    """Catches proposals that clash with a declared symbol (an error in any file)."""
    sig = parse_document("predicates: on/2, no_on/1\nactions: a/0").signature
    assert "no_on_2" not in written(proposals(sig, {"on"}), sig)
    unary = parse_document("predicates: p/1, no_p/0\nactions: a/0").signature
    assert written(proposals(unary, {"p"}), unary)["no_p_2"] == \
        "derived no_p_2() <- forall X: not p(X)"


def test_the_data_keep_concepts_that_tell_states_apart():
    """Catches a filter that keeps a concept that is constant on the data (no table is ever
    on anything: ``a_table_on`` is false everywhere) or one true exactly where an existing
    predicate is (with one stack of two, ``on_plus`` is ``on``), and one that drops the
    symbols a kept concept needs."""
    dom = domain("robot4")
    rng = np.random.default_rng(0)
    start = load(str(example_path("robot4_state.nid")), dom.rules.signature).states[0]
    transitions = list(sample_trajectory(dom.rules, start, 40, rng).transitions())
    sig = Signature(dom.rules.signature.declarations, ())
    kept = {d.name for d in distinct(sig, proposals(sig, {"on", "table", "inhand"},
                                                     {"n_on_plus_not_table": 2}),
                                     transitions)}
    assert {"no_inhand", "nothing_on"} <= kept
    assert "a_table_on" not in kept
    assert "n_on_plus_not_table_ge_2" in kept and "n_on_plus_not_table" in kept
    flat = parse_document("""
objects: a, b, c
state: on(a, b), table(c)
action: grab(a)
state: inhand(a), table(c)
action: grab(b)
state: inhand(a), on(b, c), table(c)
""", signature=BLOCKS).dataset().transitions()
    assert "on_plus" not in {d.name for d in distinct(BLOCKS, proposals(BLOCKS, {"on"}), flat)}


def test_invented_concepts_close_most_of_the_gap(tableset_primitive):
    """tableset's rules need clear(X) and handfree(); given only ``on`` and ``inhand`` the
    learner invents both (``nothing_on``, ``no_inhand``; in two rounds from so few
    transitions) and predicts held-out transitions far better. Catches a concept search
    that keeps nothing, keeps concepts that lower the score, or does not write the concepts
    the rules use."""
    dom, train, held_out = tableset_primitive
    plain = learn_rules(train, dom.learning_signature)
    invented = learn_rules(train, dom.learning_signature, concepts="invent", rounds=2)
    assert invented.score > plain.score
    names = {d.name for d in invented.rules.signature.derived}
    assert {"no_inhand", "nothing_on"} <= names
    used = {i.atom.predicate for r in invented.rules.rules
            for i in (*r.context, *(j for ref in r.references for j in ref.restriction))
            if hasattr(i, "atom")}
    assert names <= invented.rules.signature.needed(used)  # only what the rules need
    ll = [mean_loglik(r.rules, held_out, 1e-10, 1e-11) for r in (plain, invented)]
    assert ll[1] > ll[0] + 0.5
    assert invented.log[-1].score == invented.score
    assert parse_rules(format_rules(invented.rules)) == invented.rules


COVERED = parse_document("""
predicates: on/2, inhand/1
actions: grab/1

derived covered(X) <- exists Y: on(Y, X)
""").signature


def _grabs(n: int = 40) -> list:
    """grab(X) takes X in hand exactly when nothing is on X (``not covered(X)``)."""
    from nidrules import Action, Atom, State, Transition

    rng = np.random.default_rng(3)
    out = []
    for _ in range(n):
        on = {Atom("on", ("b", "a"))} if rng.random() < 0.5 else {Atom("on", ("a", "b"))}
        state = State(frozenset(on), objects=("a", "b"))
        x = str(rng.choice(["a", "b"]))
        covered = any(atom.args[1] == x for atom in on)
        after = state if covered else State(state.atoms | {Atom("inhand", (x,))},
                                            objects=("a", "b"))
        out.append(Transition(state, Action("grab", (x,)), after))
    return out


def test_a_concepts_gain_counts_its_negated_literal():
    """What ``not covered(X)`` gains, added to grab's context, is the concept's gain (the
    rule then covers exactly the grabs that succeed; splitting on the concept adds a second
    rule that says what the default rule says, and scores less). Catches the gain scored on
    the positive literal only (then it is the split's, below the negated literal's)."""
    from nidrules.learning.concepts import concept_gains
    from nidrules.learning.operators import Moves
    from nidrules.learning.problem import LearningExamples
    from nidrules.learning.scoring import (
        DEFAULT_ALPHA,
        DEFAULT_CRITERION,
        DEFAULT_NOISE_FLOOR,
        DEFAULT_P_MIN_DEFAULT,
    )
    from nidrules.learning.skeleton import Skeleton
    from nidrules.learning.vocabulary import Vocabulary
    from nidrules.logic import Action, Atom, Literal
    from nidrules.rules import DEFAULT_P_MIN

    transitions = _grabs()
    moves = Moves.of(LearningExamples(transitions, COVERED, DEFAULT_ALPHA, DEFAULT_P_MIN,
                                      DEFAULT_P_MIN_DEFAULT, DEFAULT_NOISE_FLOOR,
                                      DEFAULT_CRITERION), Vocabulary(COVERED, False))
    plain = parse_rules("rule grab(X)\n  -> 0.5: inhand(X)\n     0.5: no change\n"
                        "default\n  -> 1: no change", COVERED)
    rules = RuleSet(plain.rules, plain.default, COVERED)
    gain = concept_gains(moves, rules, ["covered"])["covered"]
    sk = Skeleton(Action("grab", ("X",)), (), ())
    st = moves.scorer.state([sk])
    lit = Literal(Atom("covered", ("X",)))

    def change(*contexts):
        return moves.scorer.change(st, [0], [Skeleton(sk.action, (), c) for c in contexts]
                                   )[0] - st.score

    negated, split = change((lit.negate(),)), change((lit,), (lit.negate(),))
    assert negated > split + 1e-6 and negated > change((lit,)) + 1e-6
    assert gain == pytest.approx(negated)


class _Scripted:
    """A learner whose scores are given in turn; its rules use the first unary concept the
    signature has (``grab(X)`` with ``on(X, Y)`` where it has none)."""

    def __init__(self, scores: list[float]) -> None:
        self.scores, self.signatures = list(scores), []

    def __call__(self, signature, begin):
        from types import SimpleNamespace

        self.signatures.append(signature)
        unary = [d.name for d in signature.derived if signature.symbol(d.name).arity == 1
                 and signature.symbol(d.name).kind == "predicate"]
        context = f"{unary[0]}(X)" if unary else "on(X, Y)"
        rules = parse_rules(f"rule grab(X)\n  {context}\n  -> 1: inhand(X)\n"
                            "default\n  -> 1: no change", signature)
        return SimpleNamespace(rules=rules, score=self.scores.pop(0))


def test_concepts_are_kept_only_when_the_score_improves(monkeypatch):
    """A round whose rules score no higher (from the default rule and from the current rules)
    keeps the signature without its concepts; one that scores higher keeps them. Catches the
    concepts accepted whatever the score (the last result would carry them at an equal
    score), and a search that never accepts (the better round dropped)."""
    from nidrules.learning import concepts as module

    transitions = _grabs()
    base = Signature(COVERED.declarations, ())
    monkeypatch.setattr(module, "concept_gains",
                        lambda moves, rules, names: dict.fromkeys(names, 1.0))
    equal = _Scripted([-10.0, -10.0, -10.0])
    results = module.learn_with_concepts(transitions, base, equal, lambda sig: None)
    assert len(equal.signatures) == 3 and equal.signatures[1].derived
    assert results[-1].score == -10.0 and not results[-1].rules.signature.derived
    better = _Scripted([-10.0, -5.0])
    results = module.learn_with_concepts(transitions, base, better, lambda sig: None)
    assert results[-1].score == -5.0 and results[-1].rules.signature.derived
