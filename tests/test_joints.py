"""Furniture with locks, the joint dependency belief, and the Ch. 6 experiment."""

import json
from dataclasses import replace

import numpy as np
import pytest

from symground.cli import main
from symground.experiments import joints
from symground.joints import JointDependencyBelief, dependency_prior, segment_borders
from symground.strategies import MaxCE
from worlds.furniture import FurnitureWorld, Piece, random_environment


@pytest.fixture(scope="module")
def world():
    pieces = [Piece("cupboard-lock", (0.0, 0.0, 0.0), (np.radians(60), np.radians(80))),
              Piece("drawer-handle", (1.2, 0.0, 0.0), (0.0, np.radians(4.8)))]
    w = FurnitureWorld(pieces, rng=np.random.default_rng(0))
    yield w
    w.close()


def test_locks_block_motion_until_the_master_unlocks(world):
    world.reset(np.zeros(4))
    assert world.locked(0) and not world.locked(2)  # the handle starts at its unlocking end
    world.move_to([np.radians(90), 0.0, 0.2, 0.0])
    q = world.configuration()
    assert q[0] < 0.01 and q[2] > 0.15  # the door did not move; the drawer did
    world.move_to([0.0, np.radians(70), q[2], np.radians(60)])  # key into its window
    assert not world.locked(0) and world.locked(2)  # the handle left its end
    world.move_to([np.radians(90), np.radians(70), 0.0, np.radians(60)])
    q = world.configuration()
    assert q[0] > np.radians(80) and q[2] > 0.15  # the door opens; the drawer stays out
    assert world.masters() == [1, None, 3, None]


def test_force_profile_has_change_points_at_the_window(world):
    world.reset(np.zeros(4))
    trace = world.sweep(1)
    lo, hi = world.ranges()[1]
    borders = segment_borders(trace.positions, trace.torques, lo, hi)
    cells = np.argsort(borders)[-2:]
    at = lo + (cells + 0.5) / len(borders) * (hi - lo)
    assert np.allclose(np.sort(np.degrees(at)), [60, 80], atol=4)
    assert borders[cells].min() > 0.3


def test_virtual_friction_recovers_a_known_friction():
    # a joint of inertia 0.5 pushed by a torque that grows, against a friction that changes
    # from 0.2 to 0.6 half way: Eq. 6.19 reads the friction off the motion; the raw torque
    # (catches a signal that still carries the applied torque's ramp) does not
    from symground.joints.dependency import virtual_friction

    dt, inertia = 0.01, 0.5
    tau = np.linspace(1.0, 2.0, 201)
    friction = np.where(np.arange(201) < 100, 0.2, 0.6)
    v = np.zeros(202)
    v[0] = 0.3
    for t in range(201):  # exact energy balance per step
        v[t + 1] = np.sqrt(v[t] ** 2 + 2.0 * (tau[t] - friction[t]) * v[t] * dt / inertia)
    q = np.concatenate([[0.0], np.cumsum(v * dt)])  # positions, one more than velocities
    cf = virtual_friction(q, np.concatenate([[tau[0]], tau, [tau[-1]]]), inertia, dt)
    assert np.allclose(cf[:-1], friction[:len(cf) - 1], atol=1e-9)


def test_virtual_friction_sees_fewer_spurious_borders_than_the_torque(world):
    world.reset(np.zeros(4))
    trace = world.sweep(1)  # the key, its window at 60-80 degrees
    lo, hi = world.ranges()[1]
    cells = np.degrees(lo + (np.arange(400) + 0.5) / 400 * (hi - lo))
    near = (np.abs(cells - 60) < 9) | (np.abs(cells - 80) < 9)
    mass = {}
    for signal in ("friction", "torque"):
        b = segment_borders(trace.positions, trace.torques, lo, hi, signal=signal,
                            inertia=world.specs[1].inertia)
        mass[signal] = (b[near].sum(), b[~near].sum())
        assert b[near].sum() > 1.0  # both find the window's two borders
    assert mass["friction"][1] < mass["torque"][1]


def test_key_windows_keep_away_from_the_range_ends():
    from worlds.furniture import KEY_MARGIN, KEY_WINDOW, random_piece

    for seed in range(200):
        piece = random_piece("cupboard-lock", (0, 0, 0), np.random.default_rng(seed))
        lo, hi = piece.unlock
        assert hi - lo == pytest.approx(KEY_WINDOW)
        assert lo >= KEY_MARGIN - 1e-12 and hi <= np.radians(180) - KEY_MARGIN + 1e-12


def test_the_thesis_protocol_observes_every_joint_at_the_start(world):
    # catches a protocol that spends chosen actions on the first observations
    config = joints.DependencyConfig(actions=3, candidates=10, alpha=0.1, protocol="thesis")
    rows = []
    belief = joints.explore_dependencies(world, None, "maxce", "off", config,
                                         np.random.default_rng(0), rows)
    assert len(belief.joint) == world.n_joints + 3
    assert list(belief.joint[:world.n_joints]) == list(range(world.n_joints))
    assert np.all(belief.configs[:world.n_joints] == 0.0)
    assert [r["query"] for r in rows] == [0, 1, 2, 3]
    warm = joints.explore_dependencies(world, None, "maxce", "off",
                                       replace(config, protocol="warmup"),
                                       np.random.default_rng(0), [])
    assert len(warm.joint) == 3  # the warm-up spends the actions themselves


def test_prior_of_eq_6_18():
    pos = np.array([[0, 0, 0], [1, 0, 0], [3, 0, 0]], dtype=float)
    prior = dependency_prior(pos)
    assert np.allclose(prior[:, 3], 0.7) and np.allclose(np.diag(prior[:, :3]), 0)
    assert prior[0, 1] / prior[0, 2] == pytest.approx(3.0)  # 1 / distance
    assert np.allclose(prior.sum(1), 1)


def test_posterior_learns_a_dependency_and_counts_each_observation_once():
    pos = np.array([[0, 0, 0], [0.3, 0, 0], [5, 0, 0]], dtype=float)
    ranges = np.array([[0, 1.0], [0, 1.0], [0, 1.0]])
    borders = np.zeros((3, 100))
    borders[1, 50] = 1.0  # joint 1 has a segment border in the middle
    belief = JointDependencyBelief(pos, ranges, borders)
    rng = np.random.default_rng(0)
    for _ in range(12):  # joint 0 is unlocked exactly when joint 1 is in its upper half
        q = rng.uniform(0, 1, 3)
        belief.update(np.append(q, 0), int(q[1] < 0.5))
    post = belief.hypothesis_posterior()
    assert post[0, 1] > 0.9
    # the independent model's evidence is the plain Dirichlet-multinomial of the counts
    k = int(belief.state.sum())
    from scipy.special import betaln
    a = belief.alpha[0]  # the authors' concentration 0.1 by default
    assert a == pytest.approx(0.1)
    assert belief.log_marginal[0, 3] == pytest.approx(betaln(a + k, a + 12 - k) - betaln(a, a))


def test_outcome_model_and_strategy_pick_configuration_and_joint():
    pos = np.random.default_rng(1).random((4, 3))
    borders = np.zeros((4, 50))
    borders[:, 25] = 0.9  # every joint has a likely segment border in the middle
    belief = JointDependencyBelief(pos, np.tile([0.0, 1.0], (4, 1)), borders)
    belief.update(np.array([0.2, 0.8, 0.1, 0.5, 0]), 1)
    cand = joints.candidates(belief.ranges, 30, np.random.default_rng(0))
    model = belief.outcome_model(cand)
    assert model.log_likelihood.shape == (120, 2, 5)
    H = belief.entropies()
    assert np.allclose(model.offset, H.sum() - H[cand[:, -1].astype(int)])
    assert np.allclose(model.mass.sum(1), 1)
    idx = MaxCE().query(belief, cand, np.random.default_rng(0))
    assert int(cand[idx, -1]) == 0  # only joint 0 has an observation to compare with


def test_dependency_graph(tmp_path):
    from symground.joints import draw_graph
    belief = JointDependencyBelief(np.eye(3), np.tile([0.0, 1.0], (3, 1)))
    g = belief.graph()
    assert set(g.nodes) == {0, 1, 2} and g.has_edge(1, 0)
    assert g.nodes[0]["independent"] == pytest.approx(0.7)
    draw_graph(g, tmp_path / "g.png")
    assert (tmp_path / "g.png").read_bytes()[:4] == b"\x89PNG"


def test_random_environments_have_six_joints():
    pieces = random_environment(np.random.default_rng(3))
    assert len(pieces) == 3
    with FurnitureWorld(pieces) as w:
        assert w.n_joints == 6 and len(w.positions()) == 6


def test_joints_command_small_run(tmp_path, capsys):
    out = tmp_path / "j"
    argv = ["joints", "dependency", "--envs", "2", "--actions", "8", "--candidates", "20",
            "--strategies", "maxce,random", "--cpd", "both", "--out", str(out), "--json"]
    assert main(argv) == 0
    summary = json.loads(capsys.readouterr().out)
    assert set(summary["strategies"]) == {"maxce+cpd", "maxce", "random+cpd", "random"}
    for f in ("results.csv", "dependency.png", "graph.png", "summary.json"):
        assert (out / f).exists()
    assert main(argv) == 0  # resumes


def test_changepoints_command(tmp_path, capsys):
    rng = np.random.default_rng(0)
    x = np.concatenate([rng.normal(0, 1, 30), rng.normal(5, 1, 30)])
    path = tmp_path / "s.csv"
    path.write_text("force\n" + "\n".join(map(str, x)))
    assert main(["changepoints", str(path), "--json"]) == 0
    cp = json.loads(capsys.readouterr().out)["cp_prob"]
    assert len(cp) == 59 and int(np.argmax(cp)) == 29
    png = tmp_path / "plots" / "signal.png"
    assert main(["changepoints", str(path), "--segments", "--json", "--plot", str(png)]) == 0
    assert json.loads(capsys.readouterr().out)["segments"] == [[0, 30], [30, 60]]
    assert png.read_bytes()[:4] == b"\x89PNG"
    assert main(["changepoints", str(path), "--segments"]) == 0
    text = capsys.readouterr().out
    assert text.startswith("# i\tP(a change between point i and point i + 1)")
    assert "[0, 30), [30, 60)" in text
    assert main(["changepoints", str(path), "--likelihood", "bayescd", "--prior-p", "0.25"]) == 2
    assert "improper" in capsys.readouterr().err
    path.write_text("1\n2\nx\n")
    assert main(["changepoints", str(path)]) == 1  # a file's contents: exit 1, at line:col
    assert "s.csv:3:1: error: 'x' is not a number" in capsys.readouterr().err
