"""``python -m nidrules convert``: the round trip through libPRADA's files, and what PPDDL
cannot say refused at its place."""

from pathlib import Path

from nidrules.cli import main
from nidrules.examples import example_path

ROBOT = str(example_path("robot.nid"))


def test_convert_round_trip_through_libprada(tmp_path):
    rules_dat, symbols_dat = tmp_path / "rules.dat", tmp_path / "symbols.dat"
    assert main(["convert", "--from", "nid", "--to", "libprada", ROBOT, "-o", str(rules_dat),
                 "--symbols-out", str(symbols_dat)]) == 0
    back = tmp_path / "back.nid"
    assert main(["convert", "--from", "libprada", "--to", "nid", str(rules_dat),
                 "--symbols", str(symbols_dat), "-o", str(back)]) == 0
    again = tmp_path / "again.dat"
    assert main(["convert", "--from", "nid", "--to", "libprada", str(back),
                 "-o", str(again)]) == 0
    assert again.read_text() == rules_dat.read_text()


def test_what_ppddl_cannot_say_is_refused_at_its_place(tmp_path, capsys):
    robot = str(example_path("robot.nid"))
    assert main(["convert", "--from", "nid", "--to", "ppddl", robot, "-o",
                 str(tmp_path / "r")]) == 1
    err = capsys.readouterr().err
    assert f"{robot}:5:12: error: no PPDDL form: size: functions" in err
    assert not (tmp_path / "r" / "domain.pddl").exists()
    bad = tmp_path / "bad.pddl"
    bad.write_text("(define (domain x)\n  (:requirements :non-deterministic)\n"
                   "  (:predicates (p ?a))\n  (:action a :parameters (?x)\n"
                   "   :effect (oneof (p ?x) (not (p ?x)))))\n")
    assert main(["convert", "--from", "ppddl", "--to", "nid", str(bad), "-o", "-"]) == 1
    assert f"{bad}:5:12: error: a 'oneof' effect has no probabilities" in \
        capsys.readouterr().err
    broken = Path(tmp_path / "broken.pddl")
    broken.write_text("(define (domain x)\n  (:predicates (p ?a)\n")
    assert main(["convert", "--from", "ppddl", "--to", "nid", str(broken), "-o", "-"]) == 1
    assert f"{broken}:2:21: error: the file ends too early; expected '(', ')'" in \
        capsys.readouterr().err
