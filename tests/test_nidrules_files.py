"""Domains split over files, formatting that keeps comments, and errors where they are. Each
test names the wrong implementation it catches."""

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from nidrules import FileError, format_document, parse_document
from nidrules.cli import main
from nidrules.examples import example_path
from prada.cli import main as prada_main

ROBOT = str(example_path("robot.nid"))
STATE = str(example_path("robot_state.nid"))


@pytest.fixture
def files(tmp_path):
    data = tmp_path / "data.nid"
    assert main(["sample-data", ROBOT, "--state", STATE, "--steps", "4", "-o", str(data)]) == 0
    state = tmp_path / "state.nid"
    assert main(["convert", "--from", "nid", "--to", "nid", "--kind", "state", "--symbols",
                 ROBOT, STATE, "-o", str(state)]) == 0
    return tmp_path, data, state


def test_files_that_repeat_the_domain_are_read_with_it(files, capsys):
    """The tool's own sample-data output and converted states repeat the domain's header:
    every verb takes them with the domain. Catches "clear is defined twice" for identical
    repeated definitions."""
    d, data, state = files
    assert "derived clear(X)" in data.read_text() and "derived clear(X)" in state.read_text()
    assert main(["check", "--domain", ROBOT, str(data), str(state)]) == 0
    assert main(["outcomes", ROBOT, "--state", str(state), "--action", "grab(c)",
                 "--json"]) == 0
    assert json.loads(capsys.readouterr().out.split("\n", 1)[1])["action"] == "grab(c)"
    assert main(["sample-data", ROBOT, "--state", str(state), "--steps", "2", "-o",
                 str(d / "more.nid")]) == 0
    assert main(["score", ROBOT, str(data), "--symbols", ROBOT, "--json"]) == 0
    assert main(["learn", str(data), "--symbols", ROBOT, "-o", str(d / "learned.nid")]) == 0
    assert main(["convert", "--from", "nid", "--to", "libprada", "--symbols", ROBOT,
                 str(data), "-o", str(d / "data.dat")]) == 0
    goal = d / "goal.nid"
    goal.write_text(state.read_text().split("objects:")[0] + "goal: on(c, a)\n")
    capsys.readouterr()
    for verb in ("plan", "run"):
        extra = ["--episodes", "1", "--max-steps", "3"] if verb == "run" else []
        assert prada_main([verb, "--rules", ROBOT, "--state", str(state), "--goal", str(goal),
                           "--samples", "50", "--json", *extra]) == 0


def test_conflicting_declarations_are_an_error_at_both_places(tmp_path, capsys):
    """Catches a conflict reported only in one file, or a silent override."""
    bad = tmp_path / "bad.nid"
    bad.write_text("predicates: on/3\nderived clear(X) <- forall Y: not on(X, Y)\n")
    assert main(["check", "--domain", ROBOT, str(bad)]) == 1
    err = capsys.readouterr().err
    assert f"{bad}:1:13: error: conflicting definitions of on: predicate on/3 here, " \
           f"predicate on/2 at {ROBOT}:4:13" in err
    assert f"{ROBOT}:4:13: error: conflicting definitions of on" in err
    assert f"{bad}:2:1: error: conflicting definitions of clear" in err


def test_duplicates_in_one_file_empty_files_and_unknown_objects(tmp_path, capsys):
    """Catches a declaration or object listed twice being accepted, an empty file passing
    check, and an object outside 'objects:' silently joining the universe."""
    f = tmp_path / "f.nid"
    f.write_text("predicates: on/2, on/2\nobjects: a, b, a\nstate: on(a, zz)\n")
    assert main(["check", str(f)]) == 1
    err = capsys.readouterr().err
    assert f"{f}:1:19: error: on is declared twice (first at line 1)" in err
    assert f"{f}:2:16: error: object a is listed twice" in err
    assert f"{f}:3:14: error: unknown object zz (objects: a, b)" in err
    empty = tmp_path / "empty.nid"
    empty.write_text("# nothing but a comment\n")
    assert main(["check", str(empty)]) == 1
    assert "empty.nid: error: the file is empty" in capsys.readouterr().err


@pytest.mark.parametrize("argv, where", [
    (["outcomes", ROBOT, "--state", STATE, "--action", "grab(zz)"], "<action>:1:6"),
    (["plan", "--rules", ROBOT, "--state", STATE, "--goal", "on(c, zz)"], "<goal>:1:7"),
])
def test_commands_refuse_unknown_objects_at_their_column(argv, where, capsys):
    """Catches an action or goal naming an object the state lacks being planned or
    simulated as if it existed."""
    run = prada_main if argv[0] == "plan" else main
    assert run(argv) == 1
    assert f"{where}: error: unknown object zz" in capsys.readouterr().err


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


COMMENTED = """# The robot's domain
predicates: on/2, inhand/1  # relations
actions: grab/1

derived clear(X) <- forall Y: not on(Y, X)  # nothing on X

# grabbing
rule grab(X)  # the action
    # what must hold
    clear(X)
  -> 0.8: inhand(X)
     0.2: noise

default
  -> 1: no change

objects: a, b
# where we start
state: on(a, b)

# the end
"""


def test_fmt_keeps_comments_and_check_passes_on_its_output(tmp_path, capsys):
    """Catches a formatter that drops comments, moves them to other items, or whose output
    it does not accept as canonical."""
    f = tmp_path / "c.nid"
    f.write_text(COMMENTED)
    assert main(["fmt", "--check", str(f)]) == 0
    messy = tmp_path / "m.nid"
    messy.write_text(COMMENTED.replace("  # relations", "   # relations").replace(
        "    clear(X)", "clear(X)"))
    assert main(["fmt", "--check", str(messy)]) == 1
    capsys.readouterr()
    assert main(["fmt", str(messy)]) == 0
    assert capsys.readouterr().out == COMMENTED


def test_fmt_with_a_domain_does_not_copy_its_declarations(capsys):
    """Catches a formatter that writes the domain's header into the state file."""
    assert main(["fmt", "--domain", ROBOT, STATE]) == 0
    out = capsys.readouterr().out
    assert "predicates:" not in out and "derived" not in out
    assert out.startswith("# Three cubes") and "state: ball(d)" in out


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
