"""``python -m nidrules check``: exit statuses, and every problem at its place (conflicting
declarations across files, duplicates, empty files, unknown objects)."""

from nidrules.cli import main
from nidrules.examples import example_path

ROBOT = str(example_path("robot.nid"))
STATE = str(example_path("robot_state.nid"))


def test_check_ok_and_failing(tmp_path, capsys):
    assert main(["check", ROBOT, STATE]) == 0
    bad = tmp_path / "bad.nid"
    bad.write_text("rule grab(X) on(X, Y)\n  -> 0.5: inhand(X)\n")
    assert main(["check", ROBOT, str(bad)]) == 1
    err = capsys.readouterr().err
    assert f"{bad}:2:6: error: outcome probabilities sum to 0.5" in err
    assert "Traceback" not in err


def test_check_missing_file_is_an_error_not_a_traceback(capsys):
    assert main(["check", "/no/such/file.nid"]) == 2  # a usage error, before any work
    assert "/no/such/file.nid: no such file" in capsys.readouterr().err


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
