"""States: immutable values that survive pickling and print as the language reads them."""

import pytest

from nidrules import Atom, State


def test_states_are_immutable_values():
    s = State([Atom("on", ("a", "b"))])
    t = State([Atom("on", ("a", "b"))])
    assert s == t and hash(s) == hash(t) and len({s, t}) == 1
    with pytest.raises(AttributeError):
        s.atoms = frozenset()
    assert State([Atom("on", ("a", "b"))], objects=["a", "b", "c"]) != s
    with pytest.raises(ValueError, match="not ground"):
        State([Atom("on", ("X", "b"))])


def test_a_state_survives_pickling_with_its_atoms_functions_and_objects():
    """Catches a state that cannot be unpickled (its ``__setattr__`` refuses every attribute,
    so the default protocol fails) or that loses its objects or function values on the way:
    parallel runs pass states between processes."""
    import pickle

    state = State({Atom("on", ("a", "b"))}, {Atom("size", ("a",)): 2.0}, objects=["a", "b", "c"])
    copy = pickle.loads(pickle.dumps(state))
    assert copy == state and copy.objects == frozenset({"a", "b", "c"})
    assert copy.functions == {Atom("size", ("a",)): 2.0} and hash(copy) == hash(state)


def test_a_state_prints_its_atoms_then_its_function_values():
    """Atoms sorted, then ``f(x) = v`` sorted, integers without a point (the form the rule
    language reads back). Catches a state that leaves its function values out or prints
    them unsorted."""
    state = State([Atom("on", ("b", "t")), Atom("on", ("a", "t"))],
                  {Atom("size", ("b",)): 2.5, Atom("size", ("a",)): 1.0})
    assert str(state) == "on(a, t), on(b, t), size(a) = 1, size(b) = 2.5"
