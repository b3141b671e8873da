"""Reading the rule language: Eq. 5.1 verbatim, diagnostics (every problem at once, at its line
and column), goals, and no text that fails with anything but a FileError."""

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from nidrules import Action, FileError, parse_document, parse_rules
from nidrules.examples import example_path


def errors(text: str, path: str = "bad.nid") -> list[str]:
    with pytest.raises(FileError) as info:
        parse_document(text, path)
    return [d.format() for d in info.value.diagnostics]


def test_equation_5_1_almost_verbatim():
    rs = parse_rules(example_path("pickup.nid").read_text(), "pickup.nid")
    (rule,) = rs.rules
    assert rule.action == Action("pickup", ("X",))
    assert [r.variable for r in rule.references] == ["Y"]
    assert [str(i) for i in rule.context] == ["block(X)", "on(X, Y)"]
    assert [o.probability for o in rule.outcomes] == [0.6, 0.3]
    assert rule.outcomes[1].changes == ()
    assert rule.noise == 0.1


def test_unicode_and_ascii_spellings_mean_the_same():
    a = parse_rules("rule p(X) q(X) → 1: ¬q(X)")
    b = parse_rules("rule p(X) q(X) -> 1: not q(X)")
    c = parse_rules("rule p(X) q(X) -> 1: -q(X)")
    assert a == b == c


def test_syntax_error_names_what_was_found_and_expected():
    (msg,) = errors("rule grab(X) on(X, Y)\n  -> 0.5 inhand(X)\n")
    assert msg.startswith("bad.nid:2:10: error: unexpected 'inhand'; expected ':'")
    assert "\n      -> 0.5 inhand(X)\n" in msg
    assert msg.endswith("\n             ^")


def test_all_errors_are_reported_at_once():
    text = """predicates: on/2, inhand/1
actions: grab/1

rule grab(X) on(X, Y)
  -> 0.5: inhand(X)
     0.4: no change

rule grab(X) on(X) -> 1: inhand(X)

rule grab(X) on(X, Y) inhand(X) -> 1: inhand(X)

rule grab(X) on(X, Y) -> 1: fly(X), inhand(Z), inhand(X), not inhand(X)

rule grab(X) on(X, Y)
  -> 0.5: inhand(X)
     0.5: noise
"""
    msgs = errors(text)
    joined = "\n".join(msgs)
    assert "bad.nid:5:6: error: outcome probabilities sum to 0.9, not 1" in joined
    assert "bad.nid:8:14: error: on takes 2 arguments, given 1" in joined
    assert "bad.nid:10:23: error: unexpected 'inhand'" in joined
    assert "bad.nid:12:29: error: undeclared predicate fly" in joined
    assert "bad.nid:12:37: error: outcome uses Z, which the action" in joined
    assert "bad.nid:12:59: error: contradictory outcome: inhand(X)" in joined
    assert "bad.nid:12:1: error: duplicate rule: the rule at line 4" in joined
    assert "bad.nid:14:1: error: duplicate rule: the rule at line 4" in joined
    assert len(msgs) == 8


def test_probabilities_within_tolerance_are_accepted():
    parse_rules("rule p(X) q(X) -> 0.3333333: no change\n 0.6666667: noise")
    (msg,) = errors("rule p(X) q(X) -> 0.333: no change\n 0.666: noise")
    assert "sum to 0.999" in msg


def test_inferred_signature_catches_arity_mismatch():
    (msg,) = errors("rule p(X) on(X, Y) -> 1: not on(X)")
    assert "on takes 2 arguments, given 1" in msg


def test_states_must_be_ground_and_primitive():
    msgs = errors("""predicates: on/2
derived clear(X) <- forall Y: not on(Y, X)
state: on(a, B), clear(a)
""")
    assert any("B is a variable" in m for m in msgs)
    assert any("clear is derived" in m for m in msgs)


def test_trajectories_alternate_states_and_actions():
    doc = parse_document("""objects: a, b
state: on(a, b)
action: grab(a)
state: inhand(a)
trajectory
state:
action: grab(b)
state:
""")
    assert [len(t.actions) for t in doc.trajectories] == [1, 1]
    assert doc.trajectories[0].states[1].objects == {"a", "b"}
    msgs = errors("state: on(a, b)\naction: grab(a)\n")
    assert any("ends with an action" in m for m in msgs)


def test_unknown_characters_are_reported():
    (msg,) = errors("rule p(X) q(X) -> 1: no change $\n")
    assert "unexpected character '$'" in msg


def test_comments_and_layout_do_not_matter():
    a = parse_rules("rule p(X) q(X) -> 1: no change")
    b = parse_rules("# a comment\nrule p(X)   # the action\n   q(X)\n -> 1:\n no change\n")
    assert a == b


def test_goal_files_conjunctions_and_sums():
    from nidrules import format_document
    doc = parse_document("goal: on(a, b), not inhand(a)\ngoal sum: on(a, t), on(b, t)\n")
    conj, total = doc.goals
    assert not conj.sum and total.sum and len(total.items) == 2
    again = parse_document(format_document(doc))
    assert again.goals == doc.goals


def test_parse_goal_and_wrong_kinds():
    from nidrules import parse_goal, parse_state
    goal = parse_goal("goal: on(a, b)")
    assert len(goal.items) == 1
    with pytest.raises(FileError, match="expected exactly one goal"):
        parse_goal("state: on(a, b)")
    with pytest.raises(FileError, match="expected exactly one state"):
        parse_state("goal: on(a, b)")


def test_a_restriction_with_an_unbound_variable_is_named_where_it_is():
    """The reference's restriction, at its own column, says which variable nothing binds.
    Catches a problem reported without its message or without its place in the rule."""
    (msg,) = errors("rule p(X): {Y: on(Y, Z)} q(X) -> 1: no change")
    assert msg.startswith("bad.nid:1:16: error: restriction of Y uses Z, which is bound "
                          "neither by the action nor by an earlier reference")


def test_an_outcome_may_not_change_a_derived_predicate():
    """Outcomes change primitive atoms; a derived one is refused at its place. Catches a
    check that never recognises the changed predicate as derived."""
    (msg,) = errors("predicates: on/2\nderived clear(X) <- forall Y: not on(Y, X)\n"
                    "rule p(X) on(X, Y) -> 1: clear(X)")
    assert msg.startswith("bad.nid:3:26: error: clear is derived; outcomes can only change "
                          "primitive predicates")


@pytest.mark.parametrize("text, where, message", [
    # an outcome cut short in the middle of a file: at its line, not the rule's start
    ("predicates: on/2, inhand/1\nactions: grab/1\n\nrule grab(X) inhand(X) -> 1: no change"
     "\n\nrule grab(X) on(X, Y)\n  -> 0.5: inhand(X)\n     0.5:\n# about the next rule\n\n"
     "rule grab(X) on(Y, X) -> 1: no change\n", "bad.nid:8:10", "unexpected end of item"),
    # a missing ')' at a line's end: there, not at the next line's first token
    ("predicates: on/2, inhand/1\nrule grab(X) on(X, Y)\n  -> 0.5: inhand(X\n     0.5: noise\n",
     "bad.nid:3:19", "expected ')'"),
])
def test_syntax_errors_at_their_line(text, where, message):
    """Catches positions counted from a re-parsed item's start, and an error reported at a
    comment line after the broken item."""
    with pytest.raises(FileError) as info:
        parse_document(text, "bad.nid")
    (d,) = info.value.diagnostics
    assert d.format().startswith(f"{where}: error: {message}")


TOKENS = ["rule", "default", "state", "action", "goal", "goal sum", "objects", "predicates",
          "functions", "actions", "derived", "trajectory", "forall", "exists", "count", "not",
          "sum", "avg", "max", "reward", "any", "maximize", "avoid", "[", "]", "reals",
          "integer_set",
          "no change", "noise", "on", "inhand", "X", "Y", "a", "b", "12", "0.5", "1", "-",
          "->", "<-", "+", ":", ",", "(", ")", "{", "}", "/", "=", "<", "\n", " ", "#", "¬"]


@settings(max_examples=400, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.sampled_from(TOKENS), max_size=40))
def test_language_parser_only_raises_input_errors(tokens):
    try:
        parse_document(" ".join(tokens), "fuzz.nid")
    except FileError as e:
        assert e.diagnostics and all(d.path == "fuzz.nid" for d in e.diagnostics)
