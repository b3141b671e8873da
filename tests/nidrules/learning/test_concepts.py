"""Concept invention: the concept language, which proposals the data keep, and the search that
keeps what improves the score."""

import numpy as np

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
