"""libPRADA 1.2's symbol files: every symbol type and range, derived functions as libPRADA
computes them, errors on their line. Each test names the wrong implementation it catches."""

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from nidrules import Aggregate, Atom, FileError, Signature, State, libprada, parse_document
from nidrules.printer import format_signature
from tests.libprada_symbols import DERIVED, PRIMITIVES


@st.composite
def domains(draw) -> Signature:
    """A libPRADA domain: the primitives and a dependency-closed subset of DERIVED."""
    chosen = [d for d in DERIVED if draw(st.booleans())]
    names = {d.name for d in chosen}
    needed = Signature({p.name: p for p in PRIMITIVES}, tuple(DERIVED)).needed(names)
    return Signature({p.name: p for p in PRIMITIVES},
                     tuple(d for d in DERIVED if d.name in needed))


@settings(max_examples=60, suppress_health_check=[HealthCheck.too_slow])
@given(domains())
def test_libprada_domains_convert_to_ours_and_back_without_loss(signature):
    """libPRADA text -> signature -> our text -> signature -> libPRADA text is the identity.
    Catches a reader that drops a symbol type or a range (integer_set levels, reals), and a
    printer of ours that cannot say one of them."""
    text = libprada.write_symbols(signature)
    read = libprada.read_symbols(text)
    assert read == signature
    ours = format_signature(read) + "\n"
    back = parse_document(ours).signature
    assert back == signature
    assert libprada.write_symbols(back) == text


def test_the_demo_symbol_file_reads():
    """libPRADA's planning demo ends its symbols with a sum (the issue's first failure);
    catches a reader that refuses 'sum' or misreads its head or base."""
    sig = libprada.read_symbols(
        "on 2 primitive binary\ntable 1 primitive binary\n"
        "above 2 transclosure binary  <-- + on\n"
        "height 1 count integers  <-- Num Y  above(X Y)\n"
        "sum_height 0 sum integers <-- Sum height\n")
    assert sig.derived[-1] == Aggregate(Atom("sum_height", ()), "sum", "height")
    tower = State([Atom("on", ("a", "b")), Atom("on", ("b", "t")), Atom("table", ("t",))])
    # height(a) = 2, height(b) = 1, height(t) = 0
    assert sig.view(tower).functions[("sum_height", ())] == 3.0


def test_derived_functions_mean_what_libprada_computes():
    """By hand on one state. Catches: a sum that skips zero-valued atoms' objects (wrong
    average), an average over defined values instead of all argument tuples (libPRADA divides
    by n^arity), a difference with its operands swapped (libPRADA's f(Y)-f(X) for
    'f(X) f(Y)'), a reward function that ignores its body."""
    sig = libprada.read_symbols(
        "on 2 primitive binary\nblock 1 primitive binary\nsize 1 primitive integers\n"
        "total 0 sum integers <-- Sum size\nmean 0 avg reals <-- Avg size\n"
        "top 0 max integers <-- Max size\nblocks 0 sum integers <-- Sum block\n"
        "rise 1 function_difference integers <-- size(X) size(Y) on(X Y)\n"
        "bonus 0 function_reward reals <-- Reward 5  on(X Y) block(Y)\n")
    s = State([Atom("on", ("a", "b")), Atom("block", ("a",))],
              {Atom("size", ("a",)): 1.0, Atom("size", ("b",)): 4.0}, ["a", "b", "t"])
    f = sig.view(s).functions
    assert f[("total", ())] == 5.0 and f[("mean", ())] == pytest.approx(5 / 3)
    assert f[("top", ())] == 4.0 and f[("blocks", ())] == 1.0
    assert f[("rise", ("a",))] == 3.0 and ("rise", ("b",)) not in f  # b is on nothing
    assert f[("bonus", ())] == 0.0  # b is no block
    s2 = State(s.atoms | {Atom("block", ("b",))}, s.functions, s.objects)
    assert sig.view(s2).functions[("bonus", ())] == 5.0


@pytest.mark.parametrize("line, where, message", [
    ("c 1 function_change integers <-- Change size", "s.dat:2:5", "function_change has no "
     "definition in libPRADA 1.2"),
    ("c 1 primitive bits", "s.dat:2:15", "unknown range 'bits'"),
    ("Big 1 primitive binary", "s.dat:2:1", "symbols start with a small letter"),
    ("c 1 count integers <-- Num Y  on(X Y) on(Y X)", "s.dat:2:24", "libPRADA counts one "
     "literal"),
    ("c 1 conjunction binary <-- on(X Q)", "s.dat:2:28", "unknown variable Q"),
    ("[", "s.dat:2:1", "argument type sections are not supported"),
])
def test_symbol_errors_are_placed_on_their_line(line, where, message):
    """Catches errors reported at the file (or line 1) instead of the line and column."""
    with pytest.raises(FileError) as info:
        libprada.read_symbols("on 2 primitive binary\n" + line + "\n", "s.dat")
    assert f"{where}: error: {message}" in info.value.format()


def test_identical_repeated_symbols_are_one_and_conflicting_ones_an_error():
    """libPRADA's Symbol::get returns a symbol given twice identically and halts on a
    different one; catches a reader that refuses both or takes the second silently."""
    sig = libprada.read_symbols("on 2 primitive binary\non 2 primitive binary\n")
    assert list(sig.declarations) == ["on"]
    with pytest.raises(FileError, match="s.dat:2:1: error: on is defined differently at "
                                         "line 1"):
        libprada.read_symbols("on 2 primitive binary\non 3 primitive binary\n", "s.dat")


def test_symbols(signature):
    assert signature.symbol("on").arity == 2
    assert signature.symbol("size").kind == "function"
    assert signature.symbol("grab").kind == "action"
    assert [d.name for d in signature.derived] == ["clear", "inhandNil", "above", "height"]
    assert signature.derived[0].quantifier == "forall"
