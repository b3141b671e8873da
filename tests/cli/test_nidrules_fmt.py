"""``python -m nidrules fmt``: the canonical form written or checked, comments kept, and a
domain's declarations not copied into the files read with it."""

from nidrules import parse_rules
from nidrules.cli import main
from nidrules.examples import example_path

ROBOT = str(example_path("robot.nid"))
STATE = str(example_path("robot_state.nid"))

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


def test_fmt_and_fmt_check(tmp_path, capsys):
    messy = tmp_path / "messy.nid"
    messy.write_text("rule p(X)   q(X)\n->1:no change\n")
    assert main(["fmt", "--check", str(messy)]) == 1
    assert main(["fmt", str(messy)]) == 0
    canonical = capsys.readouterr().out
    tidy = tmp_path / "tidy.nid"
    tidy.write_text(canonical)
    assert main(["fmt", "--check", str(tidy)]) == 0
    assert parse_rules(canonical) == parse_rules(messy.read_text())
