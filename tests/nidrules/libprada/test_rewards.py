"""libPRADA 1.2's reward files: every reward type, through its file and ours."""

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from nidrules import (
    Atom,
    AvoidGoal,
    FileError,
    Goal,
    Literal,
    MaximizeGoal,
    State,
    format_goal,
    libprada,
    parse_document,
)

OBJECTS = ["a", "b", "t"]


@st.composite
def goals(draw):
    """One reward of every libPRADA type, or a conjunction of some."""
    def literal():
        return Literal(Atom("on", tuple(draw(st.permutations(OBJECTS))[:2])), draw(st.booleans()))

    kinds = draw(st.lists(st.sampled_from(["all", "any", "maximize", "avoid"]), min_size=1,
                          max_size=3))
    out = []
    for kind in kinds:
        if kind == "maximize":
            out.append(MaximizeGoal(Atom("sum_height", ())))
        elif kind == "avoid":
            out.append(AvoidGoal(tuple(State([Atom("on", ("a", "b"))] if draw(st.booleans())
                                             else [], {}) for _ in range(draw(
                                                 st.integers(1, 2))))))
        else:
            items = tuple(dict.fromkeys(literal() for _ in range(draw(st.integers(1, 3)))))
            if kind == "all":  # a literal beside its negation can never hold: refused
                items = tuple(x for k, x in enumerate(items) if x.negate() not in items[:k])
            out.append(Goal(items, kind))
    return out


@settings(max_examples=60, suppress_health_check=[HealthCheck.too_slow])
@given(goals())
def test_rewards_round_trip_through_libprada_and_ours(gs):
    """Every reward type, alone or in a conjunction, comes back from libPRADA's file and from
    ours. Catches a reader that loses a literal's sign, a type, or a conjunction's parts."""
    sig = libprada.read_symbols("on 2 primitive binary\nheight 1 count integers <-- Num Y  "
                                "on(X Y)\nsum_height 0 sum integers <-- Sum height\n")
    text = libprada.write_reward(gs, OBJECTS)
    back = libprada.read_reward(text, "reward.dat", sig)
    assert [_plain(g) for g in back] == [_plain(g) for g in gs]
    ours = parse_document(format_goal(gs), signature=sig).goals
    assert [_plain(g) for g in ours] == [_plain(g) for g in gs]


def _plain(goal):
    """A goal compared by meaning: avoided states by their atoms and values."""
    if isinstance(goal, AvoidGoal):
        return ("avoid", tuple((s.atoms, tuple(sorted(s.functions.items())))
                               for s in goal.states))
    return goal


def test_reward_files_as_libprada_writes_and_reads_them():
    """Type 1 with libPRADA's count line, 2 with its trailing type line, 3 with its repeated
    type, 4 (one of), and the type-0 literal on the type's line. Catches a reader that takes
    the writer's extra lines for literals."""
    sig = libprada.read_symbols("on 2 primitive binary\ntotal 0 sum integers <-- Sum on\n")
    (g,) = libprada.read_reward("1\n# LiteralListReward\n2\non(60 61)\n-on(61 60)\n", "r", sig)
    assert g == Goal((Literal(Atom("on", ("60", "61"))),
                      Literal(Atom("on", ("61", "60")), False)))
    assert libprada.read_reward("2\n# MaximizeReward\ntotal()=1\n2\n", "r", sig) == [
        MaximizeGoal(Atom("total", ()))]
    (avoid,) = libprada.read_reward("3\n3\non(60 61)\n--\n", "r", sig)
    assert [s.atoms for s in avoid.states] == [{Atom("on", ("60", "61"))}, frozenset()]
    (any_of,) = libprada.read_reward("4\n2\non(60 61)\non(61 60)\n", "r", sig)
    assert any_of.kind == "any" and len(any_of.items) == 2
    assert libprada.read_reward("0 on(60 61)\n", "r", sig)[0].items[0].positive
    with pytest.raises(FileError, match="r:1:1: error: expected a reward type"):
        libprada.read_reward("7\non(60 61)\n", "r", sig)
    with pytest.raises(ValueError, match="no reward that counts"):
        libprada.write_reward([Goal((Literal(Atom("on", ("a", "b"))),), "sum")], OBJECTS)
