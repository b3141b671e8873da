"""The tabletop cleanup end to end: perception through grounded symbols, the three stages, the
experiment and its command line."""

import csv
import json
from pathlib import Path

import numpy as np
import pytest

from cliargs.settings import replaced
from nidrules import Atom, format_rules, parse_rules
from nidrules.evaluation import mean_loglik
from nidrules.learning import DEFAULT_P_MIN_DEFAULT
from nidrules.rules import DEFAULT_P_MIN
from symground.cleanup.domain import execute, goal_literals, signature
from symground.cleanup.perception import Perception
from symground.cleanup.stages import (
    LabelledPool,
    PlannerSettings,
    build_query,
    clean_up,
    gather_experience,
    learn_inside,
    learn_model,
    perceive,
    perception_rate,
)
from symground.cli import main
from symground.experiments import cleanup
from symground.experiments.cleanup import analysis, report
from symground.experiments.cleanup import run as cleanup_run
from symground.experiments.cleanup.film import EpisodeFilm
from symground.grounding import GroundedSymbol
from worlds import ObjectSpec, Pose, Scene
from worlds.cleanup import BLUE, BLUE_TRAY, RED, RED_TRAY, CleanupParams, cleanup_pool
from worlds.hand import HandParams, ManipulationWorld
from worlds.sampler import PALETTE, ProposalParams

BALL = ObjectSpec("o1", "ball", (0.05,) * 3, PALETTE[2], 0.05)  # green
BOX = ObjectSpec("o2", "box", (0.05,) * 3, BLUE, 0.1)  # a blue box belongs in the red tray
TRAYS = (ObjectSpec(BLUE_TRAY, "tray", (0.2, 0.2, 0.05), BLUE, 0.0),
         ObjectSpec(RED_TRAY, "tray", (0.2, 0.2, 0.05), RED, 0.0))
KNOWN = Scene((BALL, BOX) + TRAYS, (Pose((-0.2, 0.0, 0.036)), Pose((0.0, 0.3, 0.026)),
                                    Pose((-0.2, 0.0, 0.025)), Pose((0.2, 0.0, 0.025))))

KNOWN_SCATTERED = Scene(KNOWN.objects, (Pose((-0.25, 0.3, 0.026)), Pose((0.25, 0.3, 0.026)))
                        + KNOWN.poses[2:])
RULES = """
rule grab(X)
    inhandNil(), not tray(X)
  -> 1: inhand(X)

rule puton(T): {X: inhand(X)}
    tray(T)
  -> 1: inside(X, T), not inhand(X)
"""

TINY = replaced(cleanup.CleanupConfig(), {
    "symbol.questions": (3,), "symbol.pool": 12, "symbol.test": 6, "experience.explore": 12,
    "symbol.features": "objects-pairs",  # symbols that still misperceive at three questions
    "experience.episode": 6, "experience.heldout": 6, "steps": 3, "objects": 2,
    "start": ("state", "probabilities"), "planner.samples": 60, "planner.horizon": 3})


def run(config, seed=11):
    """Run 0 of the cleanup with ``config`` and this seed."""
    return cleanup.CleanupExperiment(config).run(0, np.random.SeedSequence(seed))


class Constant:
    """A stand-in symbol that says ``inside`` with one probability everywhere."""

    def __init__(self, p):
        self.p = p

    def probabilities(self, scene):
        return {(o.name, t.name): self.p for o in scene.objects if not o.static
                for t in scene.objects if t.kind == "tray"}


def test_perceiving_a_known_scene():
    percept = Perception.oracle(colours="all")(KNOWN, held="o2")
    expected = {Atom("ball", ("o1",)), Atom("green", ("o1",)), Atom("box", ("o2",)),
                Atom("blue", ("o2",)), Atom("tray", (BLUE_TRAY,)), Atom("blue", (BLUE_TRAY,)),
                Atom("tray", (RED_TRAY,)), Atom("red", (RED_TRAY,)), Atom("inhand", ("o2",)),
                Atom("inside", ("o1", BLUE_TRAY))}
    assert percept.state.atoms == expected
    assert percept.state.objects == {"o1", "o2", BLUE_TRAY, RED_TRAY}
    assert percept.probabilities[Atom("inside", ("o2", RED_TRAY))] == 0.0
    # with the trays' colours only: the objects' colours are gone, the trays' stay
    trays_only = Perception.oracle(colours="trays")(KNOWN, held="o2").state.atoms
    assert trays_only == expected - {Atom("green", ("o1",)), Atom("blue", ("o2",))}
    with pytest.raises(ValueError, match="unknown colours 'some'"):
        Perception.oracle(colours="some")
    # every perceived predicate is one of the vocabulary's
    sig = signature()
    assert all(sig.symbol(a.predicate) is not None for a in percept.probabilities)
    # the goal: the ball in the blue tray, the blue box in the red one (colour is no hint)
    assert {str(lit) for lit in goal_literals(KNOWN)} == {f"inside(o1, {BLUE_TRAY})",
                                                          f"inside(o2, {RED_TRAY})"}


def test_perception_reads_inside_from_the_learned_symbol_only():
    # catches a perception that falls back on the oracle's inside when given a symbol
    pool = LabelledPool.of(cleanup_pool(20, 3, CleanupParams(objects=2),
                                        ProposalParams(p_in_tray=0.5)))
    symbol = GroundedSymbol.for_pool("inside", pool.samples.X).fit(
        pool.samples.X[:6], 1 - pool.labels[:6])  # taught the opposite of the truth
    learned = Perception(symbol)(KNOWN, held=None)
    wanted = {Atom("inside", g): p for g, p in symbol.probabilities(KNOWN).items()}
    assert {a: p for a, p in learned.probabilities.items() if a.predicate == "inside"} == wanted
    assert learned.state.atoms - {a for a in learned.state.atoms if a.predicate == "inside"} \
        == Perception.oracle()(KNOWN, None).state.atoms - {Atom("inside", ("o1", BLUE_TRAY))}
    # thresholding: everything inside at p = 0.9, nothing at p = 0.1
    sure = Perception(Constant(0.9))(KNOWN, None)
    assert sum(a.predicate == "inside" for a in sure.state.atoms) == 4
    unsure = Perception(Constant(0.1))(KNOWN, None).state
    assert not any(a.predicate == "inside" for a in unsure.atoms)


def test_stage_two_perceives_the_same_physics_through_each_symbol():
    # catches a stage 2 that learns from the oracle's state whatever symbol stage 1 learned
    starts = cleanup_pool(2, 5, CleanupParams(objects=2))
    with ManipulationWorld(np.random.default_rng(0)) as world:
        episodes = gather_experience(world, [(starts[0], None), (starts[1], "o1")], 5,
                                     np.random.default_rng(1), total=8)
    assert [len(e) for e in episodes] == [5, 3]
    assert episodes[0][0].held is None and episodes[1][0].held == "o1"  # starts in the hand
    for steps in episodes:  # the scenes chain: each step starts where the last one ended
        for a, b in zip(steps, steps[1:], strict=False):
            assert a.next_scene == b.scene and a.next_held == b.held
    truth = perceive(episodes, Perception.oracle())
    wrong = perceive(episodes, Perception(Constant(0.9)))
    assert len(truth) == len(wrong) == 8
    assert [t.action for t in truth] == [t.action for t in wrong]
    assert all(sum(a.predicate == "inside" for a in t.state.atoms) == 4 for t in wrong)
    assert perception_rate(truth, truth) == 1.0
    # 2 objects x 2 trays: "inside everywhere" is right only where an object is in a tray
    in_trays = sum(a.predicate == "inside" for t in truth for s in (t.state, t.next_state)
                   for a in s.atoms)
    assert perception_rate(wrong, truth) == pytest.approx(in_trays / (8 * 2 * 4))


def test_execute_maps_actions_to_primitives():
    from nidrules import Action

    with ManipulationWorld(np.random.default_rng(0)) as world:
        world.build(KNOWN)
        assert execute(world, Action("puton", (BLUE_TRAY,))).primitive == "openHandOver"
        assert execute(world, Action("grab", ("o2",))).primitive == "closeHandAround"
        with pytest.raises(ValueError, match="no action drop"):
            execute(world, Action("drop", ("o2",)))


def test_stage_one_counts_its_questions_and_learns_from_the_answers():
    pool = LabelledPool.of(cleanup_pool(20, 7, CleanupParams(objects=2),
                                        ProposalParams(p_in_tray=0.5)))
    test = LabelledPool.of(cleanup_pool(10, 8, CleanupParams(objects=2),
                                        ProposalParams(p_in_tray=0.5)))
    symbol, curve = learn_inside("active", 12, pool, test, np.random.default_rng(0))
    assert symbol.n_examples == 13 and [r["question"] for r in curve] == list(range(13))
    # the answers are the teacher's labels of what was asked: the symbol learned them
    answers = np.array([r["answer"] for r in curve])
    assert answers[0] == 1 and sorted(symbol.model.y.astype(int)) == sorted(answers)
    # one positive example says "inside" everywhere (rate 0.2 here); the answers correct it
    assert curve[0]["rate"] == pytest.approx(test.labels.mean())
    assert curve[-1]["rate"] > curve[0]["rate"] + 0.4
    assert learn_inside("oracle", 6, pool, test, np.random.default_rng(0)) == (None, [])
    with pytest.raises(ValueError, match="unknown grounding"):
        learn_inside("psychic", 3, pool, test, np.random.default_rng(0))


def test_a_built_query_is_labelled_as_built():
    pool = LabelledPool.of(cleanup_pool(6, 9, CleanupParams(objects=2),
                                        ProposalParams(p_in_tray=0.5)))
    with ManipulationWorld(np.random.default_rng(0)) as world:
        queries = [build_query(world, pool, k) for k in range(4)]
        built = LabelledPool.of([world.scene()])  # the last query's scene, as built
    # its label is the oracle's of what was built, and its features are the built ones
    k = built.samples.groundings.index(pool.samples.groundings[3])
    assert queries[-1].label == built.labels[k]
    assert np.allclose(queries[-1].features, built.samples.X[k])
    assert not np.allclose(queries[-1].features, pool.samples.X[3])
    assert all(q.physics_steps > 0 for q in queries)
    # a hand whose every grasp slips leaves the object where the robot put it first (the
    # freest spot of the table): a question about an object in a tray gets the answer "no"
    positive = int(np.flatnonzero(pool.labels == 1)[0])
    with ManipulationWorld(np.random.default_rng(0), HandParams(slip_probability=1.0)) as world:
        failed = build_query(world, pool, positive)
    assert failed.label == 0 and failed.offset > 0.1
    assert np.median([q.offset for q in queries]) < 0.05


def test_stage_three_plans_from_what_the_robot_perceives():
    # catches a stage 3 that perceives through the oracle whatever symbol it is given: a
    # symbol that sees every object inside every tray makes the robot believe it is done
    rules = parse_rules(RULES, signature=signature())
    sure = HandParams(slip_probability=0.0, ball_slip_extra=0.0)  # no slips: this is about seeing
    with ManipulationWorld(np.random.default_rng(0), sure) as world:
        fooled = clean_up(world, KNOWN_SCATTERED, rules, Perception(Constant(0.9)), 2,
                          np.random.default_rng(0))
    with ManipulationWorld(np.random.default_rng(0), sure) as world:
        seeing = clean_up(world, KNOWN_SCATTERED, rules, Perception.oracle(), 2,
                          np.random.default_rng(0))
    assert [r["belief_reward"] for r in fooled] == [2.0, 2.0]
    assert [r["tidy"] for r in fooled] == [0, 0]
    # with the oracle's eyes the same rules grab the ball and put it into the blue tray
    assert [r["action"] for r in seeing] == ["grab(o1)", f"puton({BLUE_TRAY})"] or \
        [r["action"] for r in seeing] == ["grab(o2)", f"puton({RED_TRAY})"]
    assert seeing[-1]["tidy"] == seeing[-1]["belief_reward"] == 1


def test_a_tiny_pipeline_runs_end_to_end_and_repeats_for_a_seed():
    a = run(TINY)
    parts = analysis.tables(a.rows)
    names = {c.name for c in TINY.conditions()}
    assert {r["condition"] for r in parts["runs"]} == names
    assert all(r["transitions"] == 12 for r in parts["runs"])
    oracle = next(r for r in parts["runs"] if r["condition"] == "oracle")
    assert oracle["inside_rate"] == 1.0 and oracle["perception_rate"] == 1.0
    assert len(parts["steps"]) == len(names) * 2 * 3  # conditions x starts x steps
    assert all(0 <= r["tidy"] <= 2 for r in parts["steps"])
    for name in ("active-q3", "passive-q3", "oracle"):
        rules = parse_rules(a.files[f"{name}/rules.nid"])
        assert rules.signature == signature()
        assert a.files[f"{name}/episode.png"][:8] == b"\x89PNG\r\n\x1a\n"
        assert a.files[f"{name}/episode.gif"][:6] == b"GIF89a"
    assert json.loads(a.files["active-q3/inside.json"])["predicate"] == "inside"
    b = run(TINY)

    def timeless(rows):
        return [{k: v for k, v in r.items() if not k.endswith("seconds")} for r in rows]
    assert timeless(a.rows) == timeless(b.rows)


def test_cleanup_command(tmp_path, capsys):
    args = ["cleanup", "--runs", "2", "--questions", "3", "--explore", "8", "--episode", "4",
            "--steps", "2", "--objects", "2", "--pool", "10", "--test", "5", "--samples", "40",
            "--grounding", "active,oracle", "--start", "state"]
    assert main(args + ["--out", str(tmp_path / "one"), "--jobs", "1"]) == 0
    text = capsys.readouterr().out
    for stage in ("stage 1", "stage 2", "stage 3"):
        assert stage in text
    out = tmp_path / "one"
    wrote = next(line for line in text.splitlines() if f"wrote {out}/" in line)
    for name in ("results.csv", "summary.json", "experiment.json", "runs/", "episodes/"):
        assert name in wrote, name  # the "wrote" line names every output
    for name in ("results.csv", "grounding.csv", "runs.csv", "summary.json", "reward.png",
                 "grounding.png", "episodes/oracle.gif", "runs/run_00001/oracle/rules.nid"):
        assert (out / name).exists(), name
    summary = json.loads((out / "summary.json").read_text())
    assert set(summary["conditions"]) == {"active Q=3", "oracle"}
    # a rerun reuses the finished runs, says so, and keeps what computing them took
    assert main(args + ["--out", str(out), "--jobs", "1"]) == 0
    assert "cleanup: 2 runs (all 2 reused from an earlier invocation; computing them took " \
        in capsys.readouterr().out
    again = json.loads((out / "summary.json").read_text())
    assert again["reused_runs"] == 2 and again["seconds"] == summary["seconds"]
    # the same seed gives the same results whatever the number of worker processes
    assert main(args + ["--out", str(tmp_path / "two"), "--jobs", "2", "--json"]) == 0

    def read(path):
        with open(path) as fh:
            return [{k: v for k, v in r.items() if not k.endswith("seconds")}
                    for r in csv.DictReader(fh)]
    for table in ("results.csv", "runs.csv", "grounding.csv"):
        assert read(out / table) == read(tmp_path / "two" / table)


def test_stage_two_learns_with_the_configured_criterion(monkeypatch):
    """Catches a pipeline that ignores its criterion or its penalty and so runs the learner's
    defaults (leave-one-out, alpha 0.5), which lose the cleanup's rarely seen put-down rules
    or keep coincidences of colour (docs/RESULTS.md)."""
    import symground.cleanup.stages as stages

    seen = []
    real = stages.learn_rules

    def spy(*args, **kwargs):
        seen.append((kwargs["criterion"], kwargs["alpha"]))
        return real(*args, **kwargs)

    monkeypatch.setattr(stages, "learn_rules", spy)
    assert cleanup.LearnerSettings().criterion == "likelihood"
    for criterion, alpha in (("likelihood", 2.0), ("loo", 0.5)):
        run(replaced(TINY, {"symbol.grounding": ("oracle",), "learner.criterion": criterion,
                            "learner.alpha": alpha, "pictures": False}))
    assert seen == [("likelihood", 2.0), ("loo", 0.5)] and cleanup.LearnerSettings().alpha == 2.0


def _timeless(rows):
    return [{k: v for k, v in r.items() if not k.endswith("seconds")} for r in rows]


def test_every_stage_consumes_the_previous_ones_output():
    """Replays one condition stage by stage from the run's shared data and demands the
    pipeline's own results. Catches: perceiving through the oracle whatever symbol stage 1
    learned (perception rate and rules differ), learning the rules from the oracle's percepts,
    measuring the held-out likelihood on the training transitions, and stage 3 planning with
    other rules or through another perception than the condition's."""
    config = replaced(TINY, {"symbol.grounding": ("passive",), "pictures": False})
    seed = np.random.SeedSequence(11)
    out = run(config)
    data = cleanup.run_data(config, seed)  # the same seed gives the same data again
    runs = {r["condition"]: r for r in analysis.tables(out.rows)["runs"]}
    symbol, _ = learn_inside("passive", 3, data.pool, data.test, data.seeds.rng("ground"))
    assert json.loads(out.files["passive-q3/inside.json"]) == json.loads(
        json.dumps(symbol.to_dict()))
    perception = Perception(symbol)
    seen = perceive(data.episodes, perception)
    row = runs["passive Q=3"]
    assert row["perception_rate"] == perception_rate(seen, data.truth) < 1.0
    learned = learn_model(seen, config.learner.criterion)
    assert out.files["passive-q3/rules.nid"] == format_rules(learned.rules)
    oracle_rules = learn_model(data.truth, config.learner.criterion)
    assert format_rules(oracle_rules.rules) != format_rules(learned.rules)
    heldout = mean_loglik(learned.rules, perceive(data.heldout, perception), DEFAULT_P_MIN,
                          DEFAULT_P_MIN_DEFAULT)
    assert row["heldout_loglik"] == heldout
    assert heldout != mean_loglik(learned.rules, seen, DEFAULT_P_MIN, DEFAULT_P_MIN_DEFAULT)
    for start in ("state", "probabilities"):
        with ManipulationWorld(data.seeds.rng("hand")) as world:
            replay = clean_up(world, data.start, learned.rules, perception, config.steps,
                              data.seeds.rng("planner"), start,
                              config.planner)
        steps = [r for r in analysis.tables(out.rows)["steps"]
                 if r["condition"] == "passive Q=3" and r["start"] == start]
        assert _timeless([{k: r[k] for k in replay[0]} for r in steps]) == _timeless(replay)


class Inverted:
    """Stage 1 replaced by a symbol taught the opposite of the truth, for every grounding."""

    def __init__(self):
        self.seen = []

    def __call__(self, grounding, questions, pool, test, rng, world=None):
        self.seen.append(grounding)
        if grounding == "oracle":
            return None, []
        symbol = GroundedSymbol.for_pool("inside", pool.samples.X)
        return symbol.fit(pool.samples.X, 1 - pool.labels), [{"question": 0, "rate": 0.0,
                                                               "class_mean_rate": 0.0}]


def test_a_wrong_symbol_changes_what_every_condition_perceives_learns_and_believes(
        monkeypatch):
    """For every grounding, stage 1's symbol (here one taught the opposite of the truth) is
    what stages 2 and 3 see. Catches a condition that perceives through the oracle (its
    perception would be right), learns its rules from the oracle's percepts (the oracle's
    rules), or plans from the oracle's state (it would not believe the scattered objects
    tidy)."""
    wrong = Inverted()
    monkeypatch.setattr(cleanup_run, "learn_inside", wrong)
    # the taught grounding's symbol comes from a session, not stage 1: its own test is
    # tests/test_cleanup_taught.py (a session answered wrongly on purpose)
    groundings = [g for g in cleanup.GROUNDINGS if g not in cleanup.QUESTIONLESS] + ["oracle"]
    config = replaced(TINY, {"symbol.grounding": tuple(groundings), "start": ("state",),
                             "pictures": False})
    out = run(config)
    assert sorted(wrong.seen) == sorted(groundings)
    parts = analysis.tables(out.rows)
    runs = {r["grounding"]: r for r in parts["runs"]}
    assert runs["oracle"]["perception_rate"] == 1.0
    first = {r["grounding"]: r for r in parts["steps"] if r["step"] == 1}
    assert first["oracle"]["believed"] == 0  # nothing starts in a tray
    for g in groundings[:-1]:
        slug = cleanup.condition_name(g, 3).replace(" Q=", "-q")
        assert runs[g]["perception_rate"] < 0.5, g
        assert out.files[f"{slug}/rules.nid"] != out.files["oracle/rules.nid"], g
        assert first[g]["believed"] > 0, g  # it sees the objects on the table as inside


def test_planning_from_probabilities_hands_prada_the_probabilities():
    """Catches a stage 3 that plans from the thresholded state when asked to plan from the
    atoms' probabilities: a symbol 40% sure of every inside atom thresholds to a state where
    nothing is tidy (a plan worth only what it achieves: at most one object tidied within
    the horizon), while from the probabilities the robot already expects 0.4 per goal at
    every step of the horizon, more than any plan from the state can earn."""
    rules = parse_rules(RULES, signature=signature())
    values = {}
    for start in ("state", "probabilities"):
        with ManipulationWorld(np.random.default_rng(0)) as world:
            rows = clean_up(world, KNOWN_SCATTERED, rules, Perception(Constant(0.4)), 1,
                            np.random.default_rng(0), start, PlannerSettings(3, 100))
        values[start] = rows[0]["plan_value"]
        assert rows[0]["believed"] == 0  # the thresholded state has nothing inside
    expected_anyway = 2 * 0.4 * sum(0.95**t for t in range(4))
    assert values["state"] < expected_anyway <= values["probabilities"] + 1e-9


def test_colour_literals_are_counted_and_only_object_colours_the_perception_gives_count():
    """Catches a count that misses colours in references, and an object-colour share that
    counts the trays' colours when the robot's state gives movable objects none (mutant:
    ``object_colours`` always every colour) or ignores them when it does (always none)."""
    from symground.cleanup.domain import colour_literals

    rules = parse_rules("""
rule grab(X): {Y: blue(Y), tray(Y)}
    not orange(X), inhandNil()
  -> 1: inhand(X), not inside(X, Y)

rule puton(X): {Y: inhand(Y)}, {Z: blue(Z)}
    inside(X, Z)
  -> 1: inside(Y, Z), not inhand(Y)

rule puton(X): {Y: inhand(Y)}
    tray(X)
  -> 1: inside(Y, X), not inhand(Y)
""", signature=signature())
    assert [colour_literals(r) for r in rules.rules] == [2, 1, 0]
    assert [colour_literals(r, {"orange"}) for r in rules.rules] == [1, 0, 0]
    trays, everyone = Perception(colours="trays"), Perception(colours="all")
    assert [colour_literals(r, trays.object_colours) for r in rules.rules] == [0, 0, 0]
    assert [colour_literals(r, everyone.object_colours) for r in rules.rules] == [2, 1, 0]


def test_the_active_grounding_asks_by_the_global_criterion_and_active_local_by_the_local():
    """Catches ``active`` asking by the local criterion (or at random), and ``active-local``
    by anything but the thesis's Eq. 5.5: the first question of each is the candidate its
    criterion ranks best, and the two criteria ask different first questions here."""
    from symground.cleanup.stages import question_strategy
    from symground.grounding import SymbolBelief
    from symground.strategies import GlobalEntropy, LocalEntropy

    pool = LabelledPool.of(cleanup_pool(20, 7, CleanupParams(objects=2),
                                        ProposalParams(p_in_tray=0.5)))
    X, y = pool.samples.X, pool.labels
    first = int(np.flatnonzero(y == 1)[0])

    def first_question(strategy):
        symbol = GroundedSymbol.for_pool("inside", X)
        belief = SymbolBelief(symbol)
        belief.update(X[first], 1)
        return int(np.argmax(strategy.utilities(belief, X, np.random.default_rng(0))))

    chosen = {}
    for grounding in ("active", "active-local"):
        curve = learn_inside(grounding, 1, pool, pool, np.random.default_rng(0))[1]
        assert curve[1]["answer"] in (0, 1)
        strategy = question_strategy(grounding, X)
        chosen[grounding] = first_question(strategy)
    assert chosen["active"] == first_question(GlobalEntropy(X))
    assert chosen["active-local"] == first_question(LocalEntropy())
    assert chosen["active"] != chosen["active-local"]


def test_stage_two_starts_where_its_options_say(monkeypatch):
    """Catches an exploration that ignores --start-held (no episode starts in the hand),
    --start-in-tray (no object starts in a tray) or --scenes (every episode its own scene)."""
    seen = []
    monkeypatch.setattr(cleanup_run, "gather_experience",
                        lambda world, starts, length, rng, total, explorer, perception:
                        seen.extend(starts) or [])
    params = CleanupParams(objects=2)
    config = replaced(TINY, {"experience.episode": 2, "experience.scenes": 3,
                             "experience.start_held": 1.0, "experience.start_in_tray": 1.0})
    cleanup_run.explore_episodes(12, config.experience, np.random.SeedSequence(1), params)
    assert len(seen) == 6 and len({id(s) for s, _ in seen}) == 3
    assert all(held is not None for _, held in seen)  # every episode starts holding one
    in_trays = [sum(tidy_or_not for tidy_or_not in (
        inside_any(scene, i) for i, o in enumerate(scene.objects) if not o.static))
        for scene, _ in seen]
    assert min(in_trays) == 2  # with probability 1 every object starts in a tray
    seen.clear()
    cleanup_run.explore_episodes(
        12, replaced(config.experience, {"scenes": None, "start_held": 0.0,
                                         "start_in_tray": 0.0}),
        np.random.SeedSequence(1), params)
    assert len({id(s) for s, _ in seen}) == 6 and all(held is None for _, held in seen)
    assert all(not inside_any(s, i) for s, _ in seen for i, o in enumerate(s.objects)
               if not o.static)


def inside_any(scene, i):
    from worlds.oracle import inside

    return any(inside(scene, i, j) for j, o in enumerate(scene.objects) if o.kind == "tray")


def test_the_film_shows_the_hand_moving_and_says_what_each_step_did():
    """Catches a GIF of stills only (no frames while the hand travels) and captions that say
    "failed" when the robot believes it is done."""
    from symground.cleanup.stages import outcome_caption

    rules = parse_rules(RULES, signature=signature())
    film = EpisodeFilm()
    with ManipulationWorld(np.random.default_rng(0), HandParams(slip_probability=0.0,
                                                                ball_slip_extra=0.0)) as world:
        rows = clean_up(world, KNOWN_SCATTERED, rules, Perception.oracle(), 5,
                        np.random.default_rng(0), observer=film)
    assert len(film.stills) == 6 and len(film.frames) == len(film.seconds)
    moving = [s for s in film.seconds if s == film.shown]
    assert len(moving) > 10 * sum(r["action"] != "" for r in rows)  # >= 5 fps while acting
    assert rows[-1]["action"] == "" and rows[-1]["tidy"] == 2
    assert outcome_caption(rows[-1]) == "5. nothing left to do\n(believes 2 tidy): 2 tidy"
    assert outcome_caption(dict(rows[-1], believed=1)).startswith(
        "5. no rewarding plan found\n(believes 1 tidy)")
    assert outcome_caption(rows[0]) == f"1. {rows[0]['action']}\nok: 0 tidy"


def test_a_run_planning_from_probabilities_only_is_summarised_and_reported():
    """Catches comparisons and reports that read the return from the state whatever starts
    were run (a KeyError after every run was computed)."""
    config = replaced(TINY, {"symbol.grounding": ("active", "passive"),
                             "start": ("probabilities",), "pictures": False})
    rows = run(config, seed=3).rows
    rows = [dict(r, run=0) for r in rows]
    comparison = analysis.comparisons(rows, config)["active - passive"]["Q=3"]
    assert set(comparison) == {"final_rate", "final_class_mean_rate", "mean_rate",
                               "return_probabilities"}
    summary = {"config": config, "conditions": analysis.summarize(rows, config),
               "comparisons": analysis.comparisons(rows, config)}
    text = "\n".join(report.report_lines(summary, config, [], Path("out"), "1 run in 1.0 s"))
    assert "return from the probabilities" in text and "return from the state" not in text


def test_exploration_is_a_condition_dimension_paired_on_the_runs_seeds(tmp_path, capsys,
                                                                       monkeypatch):
    """``--exploration random,rex`` runs every grounding with each exploration on the same
    seeds, and runs.csv says which. Catches: a rex condition that reuses the run's random
    primitives (no decision of its own, or not as many primitives), a random condition that
    changes when rex runs beside it (e.g. rex's episodes written over the run's shared ones
    when rex runs first: the explorations would not be paired), the exploration option not
    reaching the
    experiment (or ``--rex-explore``, ``--relearn-every`` or ``--surprise-level`` not
    reaching rex), rex relearning its rules with ``--alpha`` instead of ``--rex-alpha`` or
    stage 2 learning rex's final rules with ``--rex-alpha``, a runs table without the
    ``exploration`` column, and decision shares that miss a kind of REX's decisions."""
    config = replaced(TINY, {"symbol.grounding": ("oracle",),
                             "experience.exploration": ("random", "rex"), "start": ("state",),
                             "pictures": False, "experience.rex.relearn_every": 4})
    both = run(config)
    alone = run(replaced(config, {"experience.exploration": ("random",)}))
    parts = analysis.tables(both.rows)
    runs = {r["exploration"]: r for r in parts["runs"]}
    assert {r["condition"] for r in parts["runs"]} == {"oracle", "oracle rex"}
    assert runs["random"]["share_random"] == 1.0
    assert runs["rex"]["share_direct"] > 0 and runs["rex"]["transitions"] == TINY.experience.explore
    assert sum(runs["rex"][f"share_{k}"] for k in ("direct", "planned", "wander")) == \
        pytest.approx(1.0)
    assert both.files["oracle-rex/rules.nid"] != both.files["oracle/rules.nid"]
    random_rows = [r for r in both.rows if r.get("exploration") == "random"]
    assert _timeless(random_rows) == _timeless(alone.rows)
    made = []

    def recording(name, signature, learn, settings):
        made.append(settings)
        return make(name, signature, learn, settings)

    alphas = []

    def learning(transitions, criterion, alpha):
        alphas.append(alpha)
        return learn(transitions, criterion, alpha)

    make, learn = cleanup_run.make_explorer, cleanup_run.learn_model
    monkeypatch.setattr(cleanup_run, "make_explorer", recording)
    monkeypatch.setattr(cleanup_run, "learn_model", learning)
    out = tmp_path / "explore"
    assert main(["cleanup", "--runs", "1", "--explore", "8", "--episode", "4", "--steps", "1",
                 "--objects", "2", "--samples", "30", "--grounding", "oracle", "--start",
                 "state", "--exploration", "random,rex", "--rex-relearn-every", "4",
                 "--rex-explore", "4", "--rex-surprise-level", "0.3", "--alpha", "1.5",
                 "--rex-alpha", "0.7", "--out", str(out), "--jobs", "1"]) == 0
    assert [(s.relearn_every, s.surprise_level) for s in made] == [(4, 0.3)]
    assert alphas.count(1.5) == 2 and alphas.count(0.7) >= 1  # stage 2 twice, rex relearning
    assert set(alphas) == {0.7, 1.5}
    printed = capsys.readouterr().out
    assert "oracle rex - oracle: held-out log likelihood" in printed
    assert "(alpha 1.5, rex's own while it explores 0.7;" in printed
    with open(out / "runs.csv") as fh:
        table = list(csv.DictReader(fh))
    assert sorted((r["exploration"], r["transitions"]) for r in table) == [
        ("random", "8"), ("rex", "4")]  # --rex-explore: rex's own budget
    assert {r["run"] for r in table} == {"0"}
