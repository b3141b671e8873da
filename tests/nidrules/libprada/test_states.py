"""libPRADA 1.2's states and learner data: derived atoms recomputed, names through the integer
ids, both data forms."""

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from nidrules import Action, Atom, Dataset, FileError, State, Trajectory, libprada
from tests.libprada_symbols import SYMBOLS
from tests.strategies import OBJECTS, SIG, states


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


def test_many_objects_are_numbered_from_10_and_too_many_are_refused():
    """Catches a numbering that runs past libPRADA's 99 or starts below 10."""
    state = State([Atom("block", (f"o{i}",)) for i in range(60)])
    ids = [int(a.split("(")[1].rstrip(")")) for a in
           libprada.write_state(state).splitlines()[-1].split()]
    assert min(ids) == 10 and max(ids) == 69
    with pytest.raises(ValueError, match="too many"):
        libprada.write_state(State([Atom("block", (f"o{i}",)) for i in range(91)]))


def test_states_with_function_values_and_object_lists():
    """libPRADA's state with values (size(65)=1) and its optional object list: catches a
    reader that drops objects no atom names, or takes a second line libPRADA ignores."""
    sig = libprada.read_symbols("on 2 primitive binary\nsize 1 primitive integers\n")
    s = libprada.read_state("[60 61 62] on(60 61) size(61)=2\n", signature=sig)
    assert s.objects == {"60", "61", "62"} and s.functions[Atom("size", ("61",))] == 2.0
    with pytest.raises(FileError, match="st.dat:2:1: error: a libPRADA state is one line"):
        libprada.read_state("on(60 61)\non(61 60)\n", "st.dat", sig)


def test_both_data_forms():
    """read_SASAS and read_SAS_SAS (rewards, trailing comments after actions): catches a
    reader that takes a reward line for a state or a transition's post-state for an action."""
    sig = libprada.read_symbols(SYMBOLS)
    sasas = libprada.read_data("block(60) on(60 61)\ngrab(60)\nblock(60) inhand(60)\n",
                               signature=sig)
    sas_sas = libprada.read_data(
        "#0\nblock(60) on(60 61)\ngrab(60)  # pick it\nblock(60) inhand(60)\n-0.01\n\n"
        "#1\nblock(60) inhand(60)\nputon(61)\nblock(60) on(60 61)\n1.0\n", signature=sig)
    assert sasas.transitions() == sas_sas.transitions()[:1]
    assert [str(t.action) for t in sas_sas.transitions()] == ["grab(60)", "puton(61)"]
    again = libprada.read_data(libprada.write_data(sas_sas), signature=sig)
    assert again.transitions() == sas_sas.transitions()


@settings(max_examples=100)
@given(states())
def test_states_round_trip_through_libprada(state):
    from nidrules import libprada

    back = libprada.read_state(libprada.write_state(state), signature=SIG)
    assert back.atoms == state.atoms and back.functions == state.functions


@settings(max_examples=50)
@given(st.data())
def test_data_round_trips_through_libprada(data):
    from nidrules import libprada

    objects = data.draw(st.lists(st.sampled_from(OBJECTS), min_size=2, max_size=4, unique=True))
    n = data.draw(st.integers(1, 4))
    sts = [data.draw(states(objects)) for _ in range(n + 1)]
    acts = [Action("grab", (data.draw(st.sampled_from(objects)),)) for _ in range(n)]
    ds = Dataset((Trajectory(tuple(sts), tuple(acts)),), SIG)
    back = libprada.read_data(libprada.write_data(ds), signature=SIG)
    assert [t.action for t in back.transitions()] == acts
    for a, b in zip(back.trajectories[0].states, sts, strict=True):
        assert a.atoms == b.atoms and a.functions == b.functions
