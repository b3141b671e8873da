"""libPRADA 1.2's rule files: read exactly, in every style libPRADA reads, written as libPRADA
reads them, errors at their place."""

import pytest
from hypothesis import HealthCheck, given, settings

from nidrules import (
    Action,
    Atom,
    Comparison,
    FileError,
    Literal,
    Rule,
    RuleSet,
    State,
    format_rules,
    libprada,
    parse_rules,
)
from tests.libprada_symbols import SYMBOLS
from tests.strategies import rule_sets

RULES = """ACTION:
  default()
CONTEXT:
  --
OUTCOMES:
  0.9 <no-change>
  0.1 <noise>

ACTION:
  grab(X)
CONTEXT:
  on(X Y) upright(X) upright(Y) inhandNil() -table(Y)
OUTCOMES:
  0.666 inhand(X) -on(X Y) -upright(X)
  0.334 <noise>

ACTION:
  puton(X)
CONTEXT:
  inhand(Y) clear(X) size(X)=1
OUTCOMES:
  0.7 on(Y X) -inhand(Y)
  0.2 <no-change>
  0.1 <noise>
"""


def test_rules_read_exactly(signature):
    rs = libprada.read_rules(RULES, signature=signature)
    grab, puton = rs.rules
    assert grab.action == Action("grab", ("X",))
    assert [str(c) for c in grab.context] == [
        "on(X, Y)", "upright(X)", "upright(Y)", "inhandNil()", "not table(Y)"]
    assert grab.outcomes[0].probability == 0.666 and grab.noise == 0.334
    assert str(puton.context[2]) == "size(X) = 1"
    assert rs.default.outcomes[0].probability == 0.9


def test_libprada_to_ours_and_back_keeps_everything(signature):
    rs = libprada.read_rules(RULES, signature=signature)
    ours = format_rules(rs)
    back = parse_rules(ours)
    assert back == rs
    assert libprada.write_rules(back) == RULES


def test_errors_name_line_and_column(signature):
    with pytest.raises(FileError) as info:
        libprada.read_rules("ACTION:\n  grab(X)\nCONTEXT:\n  on(X Y) up$right(X)\nOUTCOMES:\n"
                            "  0.5 inhand(X)\n  half <noise>\n", "r.dat", signature)
    text = info.value.format()
    assert "r.dat:4:11: error: cannot read 'up$right(X)'" in text
    assert "r.dat:7:3: error: expected a probability, found 'half'" in text
    with pytest.raises(FileError, match="s.dat:1:9: error: unknown symbol type 'summ'"):
        libprada.read_symbols("total 0 summ integers <-- Sum size\n", "s.dat")


def test_explicit_references_are_written_only_when_meaning_is_kept():
    rs = parse_rules("rule grab(X): {Y: on(X, Y)} big(X) -> 1: not on(X, Y)")
    assert "on(X Y) big(X)" in libprada.write_rules(rs)
    tangled = parse_rules("rule grab(X): {Y: on(X, Y)} big(Y) -> 1: not on(X, Y)")
    with pytest.raises(ValueError, match="cannot be written"):
        libprada.write_rules(tangled)


def test_rules_are_checked_against_the_symbols(signature):
    # at the literal, not at the rule's first line (catches errors placed at a block's start)
    with pytest.raises(FileError, match="r.dat:4:3: error: undeclared predicate fly"):
        libprada.read_rules("ACTION:\n  grab(X)\nCONTEXT:\n  fly(X)\nOUTCOMES:\n  1 <no-change>\n",
                            "r.dat", signature)


@pytest.mark.parametrize("second, noise, readable", [("0.596", "0", True), ("0.66", "0", False),
                                                     ("0.5", "0.096", True)])
def test_rounded_probabilities_over_one_are_read_as_libprada_reads_them(signature, second, noise,
                                                                      readable):
    """libPRADA's learner writes probabilities rounded to three digits, which may sum to 1.001
    beside a noise of 0; libPRADA accepts them (tolerance 0.05) and so must we, scaled to sum
    to 1. Catches a reader that refuses libPRADA's own learned rules, and one that accepts
    any sum (0.405 + 0.66 is beyond the tolerance)."""
    text = ("ACTION:\n  grab(X)\nCONTEXT:\n  on(X Y)\nOUTCOMES:\n  0.405 inhand(X) -on(X Y)\n"
            f"  {second} <no-change>\n  {noise} <noise>\n")
    if not readable:
        with pytest.raises(FileError, match="sum to 1.065"):
            libprada.read_rules(text, "learned.dat", signature)
        return
    rule = libprada.read_rules(text, "learned.dat", signature).rules[0]
    total = sum(o.probability for o in rule.outcomes) + rule.noise
    assert total == pytest.approx(1.0, abs=1e-12)
    assert rule.outcomes[0].probability / rule.outcomes[1].probability == pytest.approx(
        0.405 / float(second))


def test_rule_files_in_every_style_libprada_reads():
    """Comment lines anywhere, blank lines, tabs, CRLF, '-' for an empty context, digits as
    variables, no noise outcome (the rest is noise), probabilities rounded to three digits
    (libPRADA's own files) and no default rule (libPRADA generates 0.5/0.5). Catches a reader
    that takes a comment for a rule line, that refuses rounded probabilities or that gives a
    missing default rule other probabilities than libPRADA."""
    sig = libprada.read_symbols(SYMBOLS)
    text = ("# learned rules\r\n#rules = 2\r\n\r\nACTION:\r\n# the action\r\n\tgrab(0)\r\n"
            "CONTEXT:\r\n  block(0) clear(0) on(0 1)\r\nOUTCOMES:\r\n  0.333 inhand(0) -on(0 1)\r\n"
            "  0.333 <no-change>\r\n  0.333 <noise>\r\n\r\n"
            "ACTION:\n  puton(X)\nCONTEXT:\n  -\nOUTCOMES:\n  0.7 -inhand(X)\n")
    rules = libprada.read_rules(text, "r.dat", sig)
    grab, puton = rules.rules
    assert str(grab.action) == "grab(X)" and str(grab.context[2]) == "on(X, Y)"
    assert sum(o.probability for o in grab.outcomes) + grab.noise == pytest.approx(1.0)
    assert grab.noise == pytest.approx(0.334)
    assert puton.context == () and puton.noise == pytest.approx(0.3)
    assert rules.default.outcomes[0].probability == 0.5 and rules.default.noise == 0.5


def test_written_rules_are_what_libprada_reads():
    """The two reasons libPRADA halted on our files: negative literals among positive ones
    and objects numbered below 10. Catches a writer with either fault."""
    from nidrules import parse_rules

    rs = parse_rules("predicates: on/2, inhand/1, block/1\nactions: grab/1\n"
                     "rule grab(X) not inhand(X), on(X, Y), not block(Y), block(X) "
                     "-> 0.9: inhand(X)\n   0.1: noise\n")
    context = libprada.write_rules(rs).split("CONTEXT:\n")[-1].splitlines()[0]
    assert context == "  on(X Y) block(X) -inhand(X) -block(Y)"
    state = State([Atom("on", (str(i), str(i + 1))) for i in range(1, 8)])
    line = libprada.write_state(state).splitlines()[-1]
    assert min(int(n) for n in line.replace("on(", " ").replace(")", " ").split()) == 60
    with pytest.raises(ValueError, match="libPRADA refuses the deictic variable Y"):
        libprada.write_rules(parse_rules("rule grab(X) not on(X, Y) -> 1: no change"))
    with pytest.raises(ValueError, match="libPRADA has no '!='"):
        libprada.write_rules(parse_rules("functions: size/1\nactions: grab/1\n"
                                         "rule grab(X) size(X) != 1 -> 1: no change"))


def _libprada_writable(rule: Rule) -> bool:
    """What libPRADA can read: no '!=', and every deictic variable bound by a positive
    literal of the context."""
    bound = set(rule.action.args) | {v for i in rule.context if isinstance(i, Literal)
                                     and i.positive for v in i.variables()}
    return (all(not isinstance(i, Comparison) or i.operator != "!="
                for i in rule.context)
            and all(v in bound for i in rule.context for v in i.variables()))


@settings(max_examples=100, suppress_health_check=[HealthCheck.too_slow])
@given(rule_sets())
def test_rule_sets_round_trip_through_libprada(rs):
    """Writable rules come back with libPRADA's context order (positives, comparisons,
    negatives); the others are refused with a reason. Catches a writer that puts negative
    literals among positive ones (libPRADA halts: "negative literals should come last") and
    one that writes what libPRADA cannot read."""
    from nidrules import libprada
    from nidrules.libprada.common import order_items

    plain = RuleSet(tuple(r for r in rs.rules if not r.references), rs.default, rs.signature)
    if not all(_libprada_writable(r) for r in plain.rules):
        with pytest.raises(ValueError, match="libPRADA"):
            libprada.write_rules(plain)
        return
    text = libprada.write_rules(plain)
    back = libprada.read_rules(text, signature=plain.signature)
    ordered = tuple(Rule(r.action, tuple(order_items(r.context)), r.outcomes, r.noise)
                    for r in plain.rules)
    assert back == RuleSet(ordered, plain.default, plain.signature)
    assert libprada.write_rules(back) == text
    for rule in back.rules:
        signs = [0 if isinstance(i, Literal) and i.positive else
                 1 if isinstance(i, Comparison) else 2 for i in rule.context]
        assert signs == sorted(signs)
