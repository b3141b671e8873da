"""One run of the cleanup: every stage consumes the previous one's output, for every condition,
with the configured learner, from the starts its options say."""

import json

import numpy as np

from cliargs.settings import replaced
from nidrules import format_rules, parse_rules
from nidrules.evaluation import mean_loglik
from nidrules.learning import DEFAULT_P_MIN_DEFAULT
from nidrules.rules import DEFAULT_P_MIN
from symground.cleanup.domain import signature
from symground.cleanup.perception import Perception
from symground.cleanup.stages import clean_up, learn_inside, learn_model, perceive, perception_rate
from symground.experiments import cleanup
from symground.experiments.cleanup import analysis
from symground.experiments.cleanup import run as cleanup_run
from symground.grounding import GroundedSymbol
from tests.cleanup_cases import TINY, run
from tests.cleanup_cases import timeless as _timeless
from worlds.cleanup import CleanupParams
from worlds.hand import ManipulationWorld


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
    # tests/symground/experiments/test_cleanup.py (a session answered wrongly on purpose)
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


def test_a_run_reports_the_tidy_objects_at_the_end_and_the_discounted_return(monkeypatch):
    """Stage 3's steps as the world gave them: two objects tidy after step 1, one after step
    2 (the robot took one out again). Catches a summary that reports the best step's tidy
    objects rather than the last one's, and a return that is not the sum of each step's
    discounted reward."""
    steps = [{"step": 1, "tidy": 2, "action": "puton(t)"},
             {"step": 2, "tidy": 1, "action": "grab(o1)"}]
    monkeypatch.setattr(cleanup_run, "clean_up", lambda *args: [dict(r) for r in steps])
    config = replaced(TINY, {"start": ("state",), "pictures": False})
    data = cleanup_run.run_data(replaced(config, {"symbol.grounding": ("oracle",)}),
                                np.random.SeedSequence(3))
    rows: list[dict] = []
    condition = cleanup.Condition("oracle", None)
    cleanup_run.plan_and_act(config, 0, condition, data, None, Perception.oracle(),
                             cleanup_run._tag(condition), rows, {})
    summary = rows[-1]
    assert summary["tidy_state"] == 1
    assert summary["return_state"] == 2 + 1 * config.discount
    assert [r["reward"] for r in rows[:-1]] == [2, 1 * config.discount]
