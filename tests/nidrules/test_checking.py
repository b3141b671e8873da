"""The checker's universe: the objects a state, an action or a goal may name, given by an
``objects:`` item or by the caller, and refused the same way on every route that checks
ground atoms."""

import pytest

from nidrules import FileError, parse_action, parse_document, parse_goal_text

HEADER = "predicates: on/2, clear/1\nactions: grab/1\n"
REFUSED = "unknown object z (objects: a, b)"


def _refusals(text: str, **kwargs) -> list[tuple[int, int, str]]:
    with pytest.raises(FileError) as caught:
        parse_document(HEADER + text, "f.nid", **kwargs)
    return [(d.line - 2, d.column, d.message) for d in caught.value.diagnostics]


@pytest.mark.parametrize("text, column", [
    ("objects: a, b\nstate: on(a, z)\n", 14),                            # a lone state
    ("objects: a, b\ntrajectory\nstate: on(a, z)\naction: grab(a)\nstate: clear(a)\n", 14),
    ("objects: a, b\ntrajectory\nstate: on(a, b)\naction: grab(z)\nstate: clear(a)\n", 14),
    ("objects: a, b\ngoal: on(a, z)\n", 13),                             # a goal's literal
    ("objects: a, b\ngoal sum: clear(a), on(z, b)\n", 24),
    ("objects: a, b\ngoal avoid: [on(a, z)]\n", 20),                     # a situation to avoid
])
def test_an_object_outside_the_objects_item_is_refused_on_every_route(text, column):
    """Catches a universe handed to states but not to actions, goals or avoided situations
    (each then accepts ``z``), or one that names other objects than the item's."""
    line = text.splitlines().index(next(ln for ln in text.splitlines() if "z" in ln)) + 1
    assert _refusals(text) == [(line, column, REFUSED)]


def test_the_callers_objects_bound_states_actions_goals_and_objects_items():
    """Catches a caller's universe (``objects=``) that only some routes see: a state, an
    action and an inline goal are refused alike, and an ``objects:`` item may list only the
    caller's objects."""
    allowed = frozenset({"a", "b"})
    assert _refusals("state: on(a, z)\n", objects=allowed) == [(1, 14, REFUSED)]
    assert _refusals("objects: a, z\n", objects=allowed) == [(1, 13, REFUSED)]
    with pytest.raises(FileError, match=r"<action>:1:6: error: unknown object z \(objects: "
                                        r"a, b\)"):
        parse_action("grab(z)", objects=allowed)
    with pytest.raises(FileError, match=r"<goal>:1:7: error: unknown object z \(objects: "
                                        r"a, b\)"):
        parse_goal_text("on(a, z)", objects=allowed)


def test_each_objects_item_replaces_the_universe_and_is_checked_against_the_callers():
    """An ``objects:`` item holds until the next one, which replaces it (not adds to it) and
    whose objects are checked against the caller's universe, not the previous item's.
    Catches a universe that is never reset (the second item's ``b`` refused as unknown
    among ``a``) or that keeps the first item's objects (``a`` accepted on line 4)."""
    text = "objects: a\nstate: clear(a)\nobjects: b\nstate: clear(a)\ngoal: clear(a)\n"
    assert _refusals(text, objects=frozenset({"a", "b"})) == [
        (4, 14, "unknown object a (objects: b)"), (5, 13, "unknown object a (objects: b)")]
    doc = parse_document(HEADER + "objects: a\nstate: clear(a)\nobjects: a, b\nstate: on(a, b)\n")
    assert [sorted(s.objects) for s in doc.states] == [["a"], ["a", "b"]]


def test_without_an_objects_item_any_object_may_be_named():
    """Catches a universe that defaults to the empty set (every object then unknown)."""
    doc = parse_document(HEADER + "state: on(a, z)\ngoal: clear(q)\n")
    assert sorted(doc.states[0].objects) == ["a", "z"] and len(doc.goals) == 1
