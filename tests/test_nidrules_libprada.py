"""libPRADA 1.2 interoperability: its rules, states, symbols and learner data files."""

import pytest

from nidrules import Action, Atom, FileError, format_rules, libprada, parse_rules

SYMBOLS = """on 2 primitive binary
inhand 1 primitive binary
upright 1 primitive binary
table 1 primitive binary
size 1 primitive integers
grab 1 action binary
puton 1 action binary
clear 1 conjunction binary  <-- All Y  -on(Y X)
inhandNil 0 conjunction binary  <-- All X  -inhand(X)
above 2 transclosure binary <-- + on
height 1 count integers <-- Num Y  above(X Y)
"""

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


@pytest.fixture
def signature():
    return libprada.read_symbols(SYMBOLS)


def test_symbols(signature):
    assert signature.symbol("on").arity == 2
    assert signature.symbol("size").kind == "function"
    assert signature.symbol("grab").kind == "action"
    assert [d.name for d in signature.derived] == ["clear", "inhandNil", "above", "height"]
    assert signature.derived[0].quantifier == "forall"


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


def test_state_with_derived_atoms_is_recomputed(signature):
    s = libprada.read_state("on(66,72) upright(65) table(60) size(65)=1 clear(66) "
                            "inhandNil()\n", signature=signature)
    assert Atom("clear", ("66",)) not in s.atoms  # derived atoms are not stored ...
    view = signature.view(s)
    assert Atom("clear", ("66",)) in view.atoms  # ... but recomputed
    assert s.functions[Atom("size", ("65",))] == 1.0


def test_names_survive_the_integer_ids():
    from nidrules import State
    s = State([Atom("on", ("a", "b")), Atom("on", ("b", "7"))])
    text = libprada.write_state(s)
    assert "on(" in text and "a" not in text.splitlines()[-1]
    assert libprada.read_state(text) == s


def test_data_file(signature):
    text = "on(1,2) table(2)\ngrab(1)\ninhand(1) table(2)\nputon(2)\non(1,2) table(2)\n"
    ds = libprada.read_data(text, signature=signature)
    (t1, t2) = ds.transitions()
    assert t1.action == Action("grab", ("1",)) and Atom("inhand", ("1",)) in t1.next_state
    assert t2.next_state == t1.state
    assert libprada.read_data(libprada.write_data(ds), signature=signature) == ds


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
