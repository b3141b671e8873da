"""One cleanup run: the data its conditions share (:func:`run_data`), then the three stages for
each condition (:func:`run_condition`), its rows and the files it keeps.

Conditions are paired within a run: they see the same question pool and first positive
example, the same random questions (passive budgets are nested), the same physical
exploration (random actions do not depend on what is perceived), the same start scene and
the same random numbers for the hand's noise and, separately, for the planner; a condition's
results do not depend on which other conditions run.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field, replace

import numpy as np

from nidrules import format_rules
from nidrules.evaluation import mean_loglik
from nidrules.learning import DEFAULT_P_MIN_DEFAULT, LearnResult
from nidrules.rules import DEFAULT_P_MIN
from prada.exploration import DECISIONS, Explorer, make_explorer
from worlds import Scene
from worlds.cleanup import QUESTION_PROPOSAL, CleanupParams, cleanup_pool
from worlds.hand import ManipulationWorld

from ...cleanup.domain import colour_literals, signature
from ...cleanup.perception import Perception
from ...cleanup.stages import (
    LabelledPool,
    classification_rate,
    clean_up,
    discounted,
    gather_experience,
    learn_inside,
    learn_model,
    perceive,
    perception_rate,
)
from ...grounding import GroundedSymbol
from .config import CleanupConfig, Condition, ExperienceSettings
from .film import EpisodeFilm, film_files


@dataclass(frozen=True)
class Seeds:
    """One seed per use, shared by every condition of a run (a fresh generator each time):
    the same first example and the same random questions (so budgets are nested), and the
    same noise for the hand and the planner (the rule learner's search is deterministic)."""

    ground: np.random.SeedSequence
    build: np.random.SeedSequence
    hand: np.random.SeedSequence
    planner: np.random.SeedSequence

    def rng(self, name: str) -> np.random.Generator:
        return np.random.default_rng(getattr(self, name))


@dataclass(frozen=True)
class RunData:
    """What every condition of a run shares: the question pool, the held-out scenes, the
    physical exploration and its held-out primitives (with the oracle's percepts of the
    exploration, against which each condition's perception is measured), the start scene
    of stage 3, and the seeds."""

    pool: LabelledPool | None  # None when only the oracle grounding runs
    test: LabelledPool | None
    episodes: list
    heldout: list
    start: Scene
    seeds: Seeds
    truth: list = field(default_factory=list)
    exploration_seed: np.random.SeedSequence | None = None  # what REX explores from anew


def _seed(sequence: np.random.SeedSequence) -> int:
    return int(sequence.generate_state(1)[0])


def _children(seed: np.random.SeedSequence, n: int) -> list[np.random.SeedSequence]:
    """The first ``n`` children ``seed.spawn(n)`` gives a fresh seed, without spawning (which
    would change ``seed``, and so what a second call gets)."""
    return [np.random.SeedSequence(seed.entropy, spawn_key=(*seed.spawn_key, k),
                                   pool_size=seed.pool_size) for k in range(n)]


def run_data(config: CleanupConfig, seed: np.random.SeedSequence) -> RunData:
    """The shared data of the run with this seed (the same for the same seed, every call)."""
    # the seventh child once seeded the learner, which needs none: skipped so that the
    # others keep their streams
    (pool_seed, test_seed, explore_seed, heldout_seed, start_seed, ground_seed, _,
     *shared) = _children(seed, 10)
    params = CleanupParams(objects=config.objects)
    experience = config.experience
    episodes = (explore_episodes(experience.explore, experience, explore_seed, params)
                if "random" in experience.exploration else [])  # others gather their own

    def pool(size: int, seed: np.random.SeedSequence) -> LabelledPool | None:
        return LabelledPool.of(cleanup_pool(size, _seed(seed), params, QUESTION_PROPOSAL),
                               config.symbol.features) if config.symbol.asks else None

    return RunData(
        pool=pool(config.symbol.pool, pool_seed), test=pool(config.symbol.test, test_seed),
        episodes=episodes,
        heldout=explore_episodes(experience.heldout, experience, heldout_seed, params,
                                 one_scene_each=True),
        start=cleanup_pool(1, _seed(start_seed), params)[0], seeds=Seeds(ground_seed, *shared),
        truth=perceive(episodes, Perception.oracle(config.colours)),
        exploration_seed=explore_seed)


def ground_symbol(config: CleanupConfig, condition: Condition, data: RunData
                  ) -> tuple[GroundedSymbol | None, list[dict]]:
    """Stage 1 for one condition: its symbol (``None``: the oracle's) and learning curve."""
    grounding, questions = condition.grounding, condition.questions
    if grounding == "taught":
        return GroundedSymbol.from_dict(config.symbol.taught_symbol["symbol"]), []
    if grounding.endswith("built"):
        with ManipulationWorld(data.seeds.rng("build")) as world:
            return learn_inside(grounding, questions, data.pool, data.test,
                                data.seeds.rng("ground"), world)
    return learn_inside(grounding, questions or 0, data.pool, data.test,
                        data.seeds.rng("ground"))


@dataclass(frozen=True)
class Learned:
    """What stages 1 and 2 of a condition give stage 3: the symbol (``None``: the oracle's),
    the perception through it, the experience and its perceived and true transitions, and
    the rules learned from the perceived ones."""

    symbol: GroundedSymbol | None
    perception: Perception
    episodes: list
    transitions: list
    truth: list
    rules: LearnResult


def run_condition(config: CleanupConfig, index: int, condition: Condition, data: RunData,
                  rows: list[dict], files: dict) -> None:
    """The three stages for one condition, and stage 3 again for each of its ablations
    (:data:`ABLATIONS`); appends their rows and files."""
    tag = _tag(condition)
    symbol, curve = ground_symbol(config, condition, data)
    rows += [dict(r, table="grounding", **tag) for r in curve]
    learned = learn_from_experience(config, condition, data, symbol)
    measures = _stage_two_measures(symbol, data, learned.perception, learned.episodes,
                                   learned.transitions, learned.truth, learned.rules)
    slug = _slug(condition)
    files[f"{slug}/rules.nid"] = format_rules(learned.rules.rules)
    if symbol is not None:
        files[f"{slug}/inside.json"] = json.dumps(symbol.to_dict())
    plan_and_act(config, index, condition, data, learned.rules.rules, learned.perception,
                 dict(tag, table="runs", **measures), rows, files)
    if symbol is None:
        return
    for ablation in config.ablation:
        ablated = condition._replace(ablation=ablation)
        rules, perception, own = learned.rules, learned.perception, dict(measures)
        if ablation == "oracle-rules":  # the same experience, perceived by the oracle
            rules = _learner(config)(learned.truth)
            own.update(_rule_measures(rules, data.heldout, Perception.oracle(config.colours)))
        else:  # "oracle-state": planning from what the oracle perceives
            perception = Perception.oracle(config.colours)
        plan_and_act(config, index, ablated, data, rules.rules, perception,
                     dict(_tag(ablated), table="runs", **own), rows, files)


def _tag(condition: Condition) -> dict:
    return {"condition": condition.name, "grounding": condition.grounding,
            "questions": condition.questions or 0, "exploration": condition.exploration,
            "ablation": condition.ablation}


def _slug(condition: Condition) -> str:
    return condition.name.replace(" Q=", "-q").replace(" ", "-")


def _learner(config: CleanupConfig, alpha: float | None = None):
    """Stage 2's rule learner with the configuration's criterion and penalty (``alpha``:
    another penalty, as REX's own)."""
    alpha = config.learner.alpha if alpha is None else alpha
    return lambda transitions: learn_model(transitions, config.learner.criterion, alpha)


def learn_from_experience(config: CleanupConfig, condition: Condition, data: RunData,
                          symbol: GroundedSymbol | None) -> Learned:
    """Stage 2 for one condition: the run's random exploration, or the condition's own
    (REX chooses by what it perceives), perceived through ``symbol``, and its rules."""
    perception = Perception(symbol, colours=config.colours)
    episodes, truth = data.episodes, data.truth
    experience = config.experience
    if condition.exploration != "random":
        explorer = make_explorer(condition.exploration, signature(),
                                 lambda t: _learner(config, experience.rex_alpha)(t).rules,
                                 experience.rex)
        episodes = explore_episodes(experience.budget(condition.exploration), experience,
                                    data.exploration_seed, CleanupParams(objects=config.objects),
                                    explorer, perception)
        truth = perceive(episodes, Perception.oracle(config.colours))
    transitions = perceive(episodes, perception)
    return Learned(symbol, perception, episodes, transitions, truth,
                   _learner(config)(transitions))


def plan_and_act(config: CleanupConfig, index: int, condition: Condition, data: RunData,
                 rules, perception: Perception, summary: dict, rows: list[dict],
                 files: dict) -> None:
    """Stage 3 from each start: PRADA with ``rules`` through ``perception``, rewarded by the
    oracle; appends the steps and ``summary`` with the returns (and run 0's pictures)."""
    tag = {k: summary[k] for k in _tag(condition)}
    for start_from in config.start:
        record = (config.pictures and index == 0 and start_from == config.start[0]
                  and not condition.ablation)
        film = EpisodeFilm() if record else None
        with ManipulationWorld(data.seeds.rng("hand")) as world:
            steps = clean_up(world, data.start, rules, perception, config.steps,
                             data.seeds.rng("planner"), start_from, config.planner,
                             config.discount, film)
        rewards = discounted(steps, config.discount)
        rows += [dict(r, table="steps", start=start_from, reward=w, **tag)
                 for r, w in zip(steps, rewards, strict=True)]
        summary[f"return_{start_from}"] = float(sum(rewards))
        summary[f"tidy_{start_from}"] = steps[-1]["tidy"] if steps else 0
        if film is not None:
            files.update(film_files(film, _slug(condition), condition.name, start_from,
                                    data.start))
    rows.append(summary)


def _stage_two_measures(symbol, data: RunData, perception: Perception, episodes: list,
                        transitions: list, truth: list, learned) -> dict:
    """The symbol's rates on the held-out scenes, how well it perceived the exploration,
    the learned rules' size, colours and held-out log likelihood, and how the explorer chose."""
    rate, class_mean = classification_rate(symbol, data.test)
    grasps = [s.result.success for e in episodes for s in e if s.action.name == "grab"
              and s.held is None and not s.scene.objects[s.scene.index(s.action.args[0])].static]
    return dict(
        inside_rate=rate, inside_class_mean_rate=class_mean,
        perception_rate=perception_rate(transitions, truth),
        transitions=len(transitions), **_rule_measures(learned, data.heldout, perception),
        grasp_success=_share(grasps),
        **{f"share_{kind}": _share([s.decision == kind for e in episodes for s in e])
           for kind in DECISIONS})


def _rule_measures(learned: LearnResult, heldout: list, perception: Perception) -> dict:
    """The learned rules' number, colours, held-out log likelihood (on the held-out
    primitives as ``perception`` sees them) and learning time."""
    rules = learned.rules.rules
    return dict(
        rules=len(rules), colour_rules=_share([colour_literals(r) > 0 for r in rules]),
        object_colour_rules=_share([colour_literals(r, perception.object_colours) > 0
                                    for r in rules]),
        heldout_loglik=mean_loglik(learned.rules, perceive(heldout, perception),
                                   DEFAULT_P_MIN, DEFAULT_P_MIN_DEFAULT),
        learn_seconds=learned.seconds)


def _share(flags: list) -> float:
    return float(np.mean(flags)) if flags else float("nan")


def explore_episodes(primitives: int, experience: ExperienceSettings,
                     seed: np.random.SeedSequence, params: CleanupParams,
                     explorer: Explorer | None = None, perception: Perception | None = None,
                     one_scene_each: bool = False) -> list:
    """Primitives, ``experience.episode`` per episode, ``primitives`` in all, random or
    chosen by ``explorer`` through ``perception`` (the same start scenes and hand for a seed
    either way). Each episode starts from a fresh scene (``experience.scenes`` of them, taken
    in turn; default, and with ``one_scene_each``, one per episode) whose objects are each in
    a tray with probability ``start_in_tray``; with probability ``start_held`` one of its
    objects starts in the hand."""
    if primitives <= 0:
        return []
    scenes_seed, world_seed, action_seed, held_seed = _children(seed, 4)
    episodes, count = experience.shape(primitives, one_scene_each)
    proposal = replace(params.proposal, p_in_tray=experience.start_in_tray)
    scenes = cleanup_pool(count, _seed(scenes_seed), params, proposal)
    rng = np.random.default_rng(held_seed)
    starts = []
    for k in range(episodes):
        scene = scenes[k % count]
        movable = [o.name for o in scene.objects if not o.static]
        held = (movable[int(rng.integers(len(movable)))] if rng.random() < experience.start_held
                else None)
        starts.append((scene, held))
    with ManipulationWorld(np.random.default_rng(world_seed)) as world:
        return gather_experience(world, starts, experience.episode,
                                 np.random.default_rng(action_seed), primitives, explorer,
                                 perception)

