"""Derived symbols: what they mean on a state, and cycles refused."""

import pytest

from nidrules import Atom, State, parse_rules


def test_derived_predicates(robot, robot_state):
    view = robot.signature.view(robot_state)
    assert Atom("clear", ("a",)) in view.atoms and Atom("clear", ("b",)) not in view.atoms
    assert Atom("inhandNil", ()) in view.atoms
    assert Atom("above", ("a", "t")) in view.atoms  # a on b on t
    assert Atom("above", ("t", "a")) not in view.atoms
    assert view.functions[("height", ("a",))] == 1.0  # above b (not the table)
    assert view.functions[("height", ("b",))] == 0.0
    held = robot_state.replace_atoms(robot_state.atoms | {Atom("inhand", ("c",))})
    assert Atom("inhandNil", ()) not in robot.signature.view(held).atoms


def test_exists_and_forall_with_several_literals():
    rs = parse_rules("""
predicates: on/2, red/1
derived onRed(X) <- exists Y: on(X, Y), red(Y)
derived allRedOnMe(X) <- forall Y: red(Y), on(Y, X)
""" + "rule noop() onRed(X) -> 1: no change\n")
    s = State([Atom("on", ("a", "b")), Atom("red", ("b",)), Atom("on", ("c", "a"))],
              objects=["a", "b", "c"])
    view = rs.signature.view(s)
    assert Atom("onRed", ("a",)) in view.atoms and Atom("onRed", ("c",)) not in view.atoms
    # forall Y != X: red(Y) and on(Y, X): nobody satisfies it here
    assert not [a for a in view.atoms if a[0] == "allRedOnMe"]
    s2 = State([Atom("red", ("b",)), Atom("on", ("b", "a"))], objects=["a", "b"])
    assert Atom("allRedOnMe", ("a",)) in rs.signature.view(s2).atoms


def test_cyclic_derived_predicates_are_rejected():
    from nidrules import FileError
    with pytest.raises(FileError, match="cycle"):
        parse_rules("""
predicates: on/2
derived p(X) <- exists Y: q(X, Y)
derived q(X, Y) <- on(X, Y), p(X)
rule a(X) p(X) -> 1: no change
""")
