"""The canonical printer: parse(format(x)) == x and formatting is idempotent, for the shipped
examples and for random rule sets, states and data sets; comments survive; every derived type
prints in our language."""

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from nidrules import (
    Action,
    Dataset,
    Signature,
    Trajectory,
    format_data,
    format_document,
    format_rules,
    format_state,
    parse_data,
    parse_document,
    parse_rules,
    parse_state,
)
from nidrules.examples import example_path
from nidrules.printer import format_derivation, format_signature
from tests.libprada_symbols import DERIVED, PRIMITIVES
from tests.strategies import OBJECTS, SIG, rule_sets, states


@pytest.mark.parametrize("name", ["robot.nid", "robot_state.nid", "pickup.nid"])
def test_canonical_form_is_idempotent_and_round_trips(name):
    text = example_path(name).read_text()
    doc = parse_document(text, name)
    once = format_document(doc)
    again = parse_document(once, name)
    assert format_document(again) == once
    assert again.rules == doc.rules and again.states == doc.states
    assert again.signature == doc.signature


@settings(max_examples=150, suppress_health_check=[HealthCheck.too_slow])
@given(rule_sets())
def test_rule_sets_round_trip(rs):
    text = format_rules(rs)
    back = parse_rules(text)
    assert back == rs
    assert format_rules(back) == text


@settings(max_examples=100)
@given(states())
def test_states_round_trip(state):
    text = format_state(state)
    back = parse_state(text, signature=SIG)
    assert back == state
    assert format_state(back) == text


@settings(max_examples=50)
@given(st.data())
def test_data_sets_round_trip(data):
    trajectories = []
    for _ in range(data.draw(st.integers(1, 3))):
        objects = data.draw(st.lists(st.sampled_from(OBJECTS), min_size=2, max_size=4,
                                     unique=True))
        n = data.draw(st.integers(1, 3))
        sts = [data.draw(states(objects)) for _ in range(n + 1)]
        acts = [Action("grab", (data.draw(st.sampled_from(objects)),)) for _ in range(n)]
        trajectories.append(Trajectory(tuple(sts), tuple(acts)))
    ds = Dataset(tuple(trajectories), SIG)
    text = format_data(ds)
    back = parse_data(text)
    assert back == ds
    assert format_data(back) == text


@settings(max_examples=40)
@given(st.lists(st.sampled_from(["# a", "# b c", "#"]), min_size=1, max_size=6),
       st.lists(st.integers(0, 6), min_size=1, max_size=6))
def test_comments_survive_formatting(comments, places):
    """Property: wherever comments sit (own lines or line ends), formatting keeps every one
    and formatting again changes nothing."""
    lines = ["predicates: on/2", "objects: a, b", "state: on(a, b)", "goal: on(b, a)"]
    for comment, place in zip(comments, places, strict=False):
        k = min(place, len(lines))
        if place % 2 and k < len(lines):
            lines[k] += "  " + comment
        else:
            lines.insert(k, comment)
    text = "\n".join(lines) + "\n"
    once = format_document(parse_document(text))
    assert once.count("#") == text.count("#")  # each comment has one '#'
    for comment in set(comments[:len(places)]):
        assert once.count(comment) >= text.count(comment)
    assert format_document(parse_document(once)) == once


def test_every_derived_type_prints_in_our_language():
    """Catches a printer that writes a derived symbol our parser reads differently."""
    sig = Signature({p.name: p for p in PRIMITIVES}, tuple(DERIVED))
    for d in DERIVED:
        text = format_signature(sig) + "\n"
        assert format_derivation(d) in text
    assert parse_document(format_signature(sig) + "\n").signature == sig
