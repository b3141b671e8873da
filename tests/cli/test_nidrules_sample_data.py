"""``python -m nidrules sample-data``: the same data for a seed, episodes that restart, static
predicates kept."""

from nidrules import Atom, parse_data
from nidrules.cli import main
from nidrules.examples import example_path

ROBOT = str(example_path("robot.nid"))
STATE = str(example_path("robot_state.nid"))


def test_sample_data_is_reproducible(tmp_path):
    a, b = tmp_path / "a.nid", tmp_path / "b.nid"
    for out in (a, b):
        assert main(["sample-data", ROBOT, "--state", STATE, "--steps", "20", "--seed", "4",
                     "-o", str(out)]) == 0
    assert a.read_text() == b.read_text()
    assert len(parse_data(a.read_text())) == 20


def test_sample_data_restarts_episodes_and_keeps_static_predicates(tmp_path):
    # catches a noise outcome that flips type predicates (no rule outcome changes them) and
    # --episodes that continues one trajectory instead of restarting from the start state
    noisy = tmp_path / "noisy.nid"
    noisy.write_text("predicates: on/2, inhand/1, cube/1\nactions: grab/1\n"
                     "rule grab(X)\n  -> 0.1: inhand(X)\n     0.9: noise\n")
    state = tmp_path / "s.nid"
    state.write_text("objects: a, b\nstate: cube(a), on(a, b)\n")
    out = tmp_path / "d.nid"
    assert main(["sample-data", str(noisy), "--state", str(state), "--steps", "30",
                 "--episodes", "4", "--seed", "1", "-o", str(out)]) == 0
    data = parse_data(out.read_text())
    assert len(data.trajectories) == 4 and len(data) == 120
    start = data.trajectories[0].states[0]
    flips = 0
    for traj in data.trajectories:
        assert traj.states[0] == start
        for s in traj.states:
            assert {a for a in s.atoms if a.predicate == "cube"} == {Atom("cube", ("a",))}
            flips += s.atoms != start.atoms
    assert flips > 0  # the noise did flip atoms of on/inhand
