"""The tabletop cleanup, end to end (thesis Sec. 5.6.4, Fig. 5.5).

A run, for every condition (a grounding of ``inside`` and a question budget):

1. learns ``inside`` from a pool of feasible cleanup scenes (``pool`` scenes, objects half
   of the time in a tray), and measures it on ``test`` held-out scenes;
2. perceives the run's random exploration (``explore`` primitives in pybullet, in episodes of
   ``episode`` steps, each from a fresh scene where objects start in a tray with probability
   ``start_in_tray`` and one object starts in the hand with probability ``start_held``:
   the robot sees what putting into an occupied tray and grabbing out of one do) through
   that symbol and learns NID rules from the
   perceived transitions; their log likelihood is measured on ``heldout`` further random
   primitives, perceived the same way;
3. plans with PRADA and those rules for ``steps`` primitives from a fresh scene, starting
   from the thresholded perceived state and, separately, from the atoms' probabilities.

Conditions are paired within a run: they see the same question pool and first positive
example, the same random questions (passive budgets are nested), the same physical
exploration (random actions do not depend on what is perceived), the same learner seed, the
same start scene and the same random numbers for the hand's noise and, separately, for the
planner; a condition's results do not depend on which other conditions run. The held-out
log likelihood is measured on the held-out primitives as each condition perceives them. The
reported reward of step t is discount^(t-1) times the number of objects the oracle finds in
their correct tray.
"""

from __future__ import annotations

import itertools
import json
import math
import shutil
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import NamedTuple

import numpy as np

from cliargs import plural
from nidrules import format_rules
from nidrules.evaluation import mean_loglik
from nidrules.learning import DEFAULT_P_MIN_DEFAULT
from nidrules.rules import DEFAULT_P_MIN
from prada.exploration import (
    DECISIONS,
    DEFAULT_HORIZON,
    DEFAULT_RELEARN_EVERY,
    DEFAULT_SAMPLES,
    DEFAULT_ZETA,
    Explorer,
    RexSettings,
    make_explorer,
)
from runner import RunOutput, run_path
from worlds import Camera, Scene
from worlds.cleanup import QUESTION_PROPOSAL, CleanupParams, cleanup_pool
from worlds.hand import ManipulationWorld
from worlds.render import captioned, gif, snapshot, strip_png
from worlds.sampler import color_name

from ..cleanup.domain import DISCOUNT, colour_literals, signature
from ..cleanup.perception import Perception
from ..cleanup.stages import (  # noqa: F401  (the command line's choices)
    EXPLORER_ALPHA,
    STAGE2_ALPHA,
    STARTS,
    LabelledPool,
    PlannerSettings,
    classification_rate,
    clean_up,
    discounted,
    gather_experience,
    learn_inside,
    learn_model,
    outcome_caption,
    perceive,
    perception_rate,
)
from ..cleanup.stages import GROUNDINGS as ASKING_GROUNDINGS
from ..grounding import GroundedSymbol
from ..results import (
    RATE,
    Metric,
    curves,
    mean_interval,
    paired_difference,
    plot_curves,
    write_csv,
)

FIRST_ANSWERS = 5  # the summary reports how often these first questions were answered yes
MAX_OBJECTS = 6  # balls and boxes that fit on the table beside the trays
EPISODE_CAMERA = Camera(width=240, height=180, distance=1.0, pitch=-50.0)

# beside stage 1's groundings: a symbol a person taught (python -m symground teach), which
# the run takes as it is (config["taught"]: its session, answers and the symbol itself)
GROUNDINGS = (*ASKING_GROUNDINGS, "taught")
QUESTIONLESS = ("oracle", "taught")  # groundings that ask no questions in a run

DEFAULTS = {
    "groundings": ["active", "passive", "oracle"], "questions": [5], "explore": 100,
    "episode": 5, "scenes": None, "start_in_tray": 0.25, "start_held": 0.25,
    "steps": 10, "objects": 3, "pool": 60, "test": 40, "heldout": 20,
    "starts": ["state"], "horizon": 4, "samples": 300,
    "discount": DISCOUNT, "pictures": True, "criterion": "likelihood",
    "alpha": STAGE2_ALPHA, "colours": "trays", "explorations": ["random"],
    "zeta": DEFAULT_ZETA, "relearn_every": DEFAULT_RELEARN_EVERY, "rex_horizon": DEFAULT_HORIZON,
    "rex_samples": DEFAULT_SAMPLES, "rex_explore": None, "rex_alpha": EXPLORER_ALPHA,
    # every change surprises the default rule: the cleanup's tuning seeds did best so (the
    # perceived changes of the physical world are not noise outcomes; docs/RESULTS.md)
    "surprise_level": 1.0,
}


class Condition(NamedTuple):
    """A grounding of ``inside``, its question budget (``None``: the oracle and a taught
    symbol ask none) and the exploration of stage 2."""

    grounding: str
    questions: int | None
    exploration: str = "random"


def conditions(config: dict) -> list[Condition]:
    """Every exploration for every (grounding, questions) pair; the oracle and taught
    groundings ask no questions."""
    pairs = [(g, q) for g in config["groundings"] if g not in QUESTIONLESS
             for q in config["questions"]]
    pairs += [(g, None) for g in QUESTIONLESS if g in config["groundings"]]
    return [Condition(g, q, e) for e in config.get("explorations", ["random"]) for g, q in pairs]


def condition_name(grounding: str, questions: int | None, exploration: str = "random") -> str:
    """``active Q=5``, ``oracle``; another exploration than random is named after them
    (``oracle rex``)."""
    name = grounding if questions is None else f"{grounding} Q={questions}"
    return name if exploration == "random" else f"{name} {exploration}"


def _seed(sequence: np.random.SeedSequence) -> int:
    return int(sequence.generate_state(1)[0])


def run(config: dict, index: int, seed: np.random.SeedSequence) -> RunOutput:
    data = run_data(config, seed)
    rows: list[dict] = []
    files: dict[str, str | bytes] = {}
    for condition in conditions(config):
        _condition(config, index, condition, data, rows, files)
    return RunOutput(rows, files)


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


def _children(seed: np.random.SeedSequence, n: int) -> list[np.random.SeedSequence]:
    """The first ``n`` children ``seed.spawn(n)`` gives a fresh seed, without spawning (which
    would change ``seed``, and so what a second call gets)."""
    return [np.random.SeedSequence(seed.entropy, spawn_key=(*seed.spawn_key, k),
                                   pool_size=seed.pool_size) for k in range(n)]


def exploration_shape(primitives: int, config: dict) -> tuple[int, int]:
    """(episodes, distinct start scenes) of ``primitives`` exploration primitives."""
    episodes = math.ceil(primitives / config["episode"])
    return episodes, config["scenes"] or episodes


def run_data(config: dict, seed: np.random.SeedSequence) -> RunData:
    """The shared data of the run with this seed (the same for the same seed, every call)."""
    # the seventh child once seeded the learner, which needs none: skipped so that the
    # others keep their streams
    (pool_seed, test_seed, explore_seed, heldout_seed, start_seed, ground_seed, _,
     *shared) = _children(seed, 10)
    params = CleanupParams(objects=config["objects"])
    episodes = _explore(config["explore"], config, explore_seed, params)
    # the oracle needs no pools (a taught symbol is measured on the held-out scenes)
    asks = any(g != "oracle" for g in config["groundings"])

    def pool(size: int, seed: np.random.SeedSequence) -> LabelledPool | None:
        return LabelledPool.of(cleanup_pool(size, _seed(seed), params, QUESTION_PROPOSAL)) \
            if asks else None

    return RunData(
        pool=pool(config["pool"], pool_seed), test=pool(config["test"], test_seed),
        episodes=episodes,
        heldout=_explore(config["heldout"], dict(config, scenes=None), heldout_seed, params),
        start=cleanup_pool(1, _seed(start_seed), params)[0], seeds=Seeds(ground_seed, *shared),
        truth=perceive(episodes, Perception.oracle(config["colours"])),
        exploration_seed=explore_seed)


def _condition(config: dict, index: int, condition: Condition, data: RunData,
               rows: list[dict], files: dict) -> None:
    """The three stages for one condition; appends its rows and files."""
    grounding, questions, exploration = condition
    name = condition_name(*condition)
    tag = {"condition": name, "grounding": grounding, "questions": questions or 0,
           "exploration": exploration}
    if grounding == "taught":
        symbol, curve = GroundedSymbol.from_dict(config["taught"]["symbol"]), []
    elif grounding.endswith("built"):
        with ManipulationWorld(data.seeds.rng("build")) as world:
            symbol, curve = learn_inside(grounding, questions, data.pool, data.test,
                                         data.seeds.rng("ground"), world)
    else:
        symbol, curve = learn_inside(grounding, questions or 0, data.pool, data.test,
                                     data.seeds.rng("ground"))
    rows += [dict(r, table="grounding", **tag) for r in curve]
    perception = Perception(symbol, colours=config["colours"])

    def learn(transitions, alpha=config["alpha"]):
        return learn_model(transitions, config["criterion"], alpha)

    episodes, truth = data.episodes, data.truth
    if exploration != "random":  # the robot chooses by what it perceives: its own episodes
        explorer = make_explorer(exploration, signature(),
                                 lambda t: learn(t, config["rex_alpha"]).rules,
                                 rex_settings(config))
        episodes = _explore(explore_budget(config, exploration), config, data.exploration_seed,
                            CleanupParams(objects=config["objects"]), explorer, perception)
        truth = perceive(episodes, Perception.oracle(config["colours"]))
    transitions = perceive(episodes, perception)
    learned = learn(transitions)
    rate, class_mean = classification_rate(symbol, data.test)
    grasps = [s.result.success for e in episodes for s in e if s.action.name == "grab"
              and s.held is None and not s.scene.objects[s.scene.index(s.action.args[0])].static]
    summary = dict(
        tag, table="runs", inside_rate=rate, inside_class_mean_rate=class_mean,
        perception_rate=perception_rate(transitions, truth),
        transitions=len(transitions), rules=len(learned.rules.rules),
        colour_rules=_share([colour_literals(r) > 0 for r in learned.rules.rules]),
        object_colour_rules=_share([colour_literals(r, perception.object_colours) > 0
                                    for r in learned.rules.rules]),
        heldout_loglik=mean_loglik(learned.rules, perceive(data.heldout, perception),
                                   DEFAULT_P_MIN, DEFAULT_P_MIN_DEFAULT),
        learn_seconds=learned.seconds,
        grasp_success=_share(grasps),
        **{f"share_{kind}": _share([s.decision == kind for e in episodes for s in e])
           for kind in DECISIONS})
    slug = name.replace(" Q=", "-q").replace(" ", "-")
    files[f"{slug}/rules.nid"] = format_rules(learned.rules)
    if symbol is not None:
        files[f"{slug}/inside.json"] = json.dumps(symbol.to_dict())
    planner = PlannerSettings(config["horizon"], config["samples"])
    for start_from in config["starts"]:
        record = config["pictures"] and index == 0 and start_from == config["starts"][0]
        film = EpisodeFilm() if record else None
        with ManipulationWorld(data.seeds.rng("hand")) as world:
            steps = clean_up(world, data.start, learned.rules, perception, config["steps"],
                             data.seeds.rng("planner"), start_from, planner,
                             config["discount"], film)
        rewards = discounted(steps, config["discount"])
        rows += [dict(r, table="steps", start=start_from, reward=w, **tag)
                 for r, w in zip(steps, rewards, strict=True)]
        summary[f"return_{start_from}"] = float(sum(rewards))
        summary[f"tidy_{start_from}"] = steps[-1]["tidy"] if steps else 0
        if film is not None:
            images, captions = zip(*film.stills, strict=True)
            legend = ", ".join(f"{o.name} {color_name(o.color)} {o.kind}"
                               for o in data.start.objects if not o.static)
            files[f"{slug}/episode.png"] = strip_png(
                list(images), list(captions), title=f"{name}: PRADA from the perceived "
                f"{start_from} ({legend})")
            files[f"{slug}/episode.gif"] = gif(film.frames, film.seconds)
    rows.append(summary)


def _share(flags: list) -> float:
    return float(np.mean(flags)) if flags else float("nan")


def explore_budget(config: dict, exploration: str) -> int:
    """Stage 2's primitives for an exploration: ``rex_explore`` for rex when given (to
    compare rex with fewer primitives against random with ``explore``), else ``explore``."""
    if exploration == "rex" and config.get("rex_explore"):
        return config["rex_explore"]
    return config["explore"]


def rex_settings(config: dict) -> RexSettings:
    """REX's settings of stage 2 from the experiment's configuration."""
    return RexSettings(config["zeta"], config["relearn_every"], config["rex_horizon"],
                       config["rex_samples"], surprise_level=config["surprise_level"])


def _explore(primitives: int, config: dict, seed: np.random.SeedSequence,
             params: CleanupParams, explorer: Explorer | None = None,
             perception: Perception | None = None) -> list:
    """Primitives, ``config["episode"]`` per episode, ``primitives`` in all, random or chosen
    by ``explorer`` through ``perception`` (the same start scenes and hand for a seed
    either way). Each
    episode starts from a fresh scene (``config["scenes"]`` of them, taken in turn; default
    one per episode; the held-out primitives always take one per episode) whose objects are
    each in a tray with probability ``config["start_in_tray"]``; with probability
    ``config["start_held"]`` one of its objects starts in the hand."""
    if primitives <= 0:
        return []
    scenes_seed, world_seed, action_seed, held_seed = _children(seed, 4)
    episodes, count = exploration_shape(primitives, config)
    if count > episodes:
        raise ValueError(f"{count} start scenes for {episodes} exploration episodes: at most "
                         "one scene per episode")
    proposal = replace(params.proposal, p_in_tray=config["start_in_tray"])
    scenes = cleanup_pool(count, _seed(scenes_seed), params, proposal)
    rng = np.random.default_rng(held_seed)
    starts = []
    for k in range(episodes):
        scene = scenes[k % count]
        movable = [o.name for o in scene.objects if not o.static]
        held = (movable[int(rng.integers(len(movable)))] if rng.random() < config["start_held"]
                else None)
        starts.append((scene, held))
    with ManipulationWorld(np.random.default_rng(world_seed)) as world:
        return gather_experience(world, starts, config["episode"],
                                 np.random.default_rng(action_seed), primitives, explorer,
                                 perception)


@dataclass
class EpisodeFilm:
    """Stage 3 of one condition in pictures (an :class:`EpisodeObserver`): a still after
    each step for the strip, and for the GIF the hand's motion within each primitive,
    filmed every ``every`` physics steps (0.2 simulated seconds) and shown at twice the
    speed, each frame captioned with its primitive, each step's end held for a second."""

    every: int = 48
    shown: float = 0.1  # seconds each filmed frame is shown
    held: float = 1.0  # seconds each step's end is shown
    stills: list = field(default_factory=list)
    frames: list = field(default_factory=list)
    seconds: list = field(default_factory=list)

    def _frame(self, world: ManipulationWorld, caption: str, seconds: float) -> np.ndarray:
        image = snapshot(world, EPISODE_CAMERA)
        self.frames.append(captioned(image, caption))
        self.seconds.append(seconds)
        return image

    def started(self, world: ManipulationWorld, tidy: int) -> None:
        caption = f"start\n{tidy} tidy"
        self.stills.append((self._frame(world, caption, self.held), caption))

    def acting(self, world: ManipulationWorld, step: int, action) -> None:
        caption = f"{step}. {action}\n..."
        world.watch(lambda w: self._frame(w, caption, self.shown), self.every)

    def finished(self, world: ManipulationWorld, row: dict) -> None:
        world.watch(None)
        caption = outcome_caption(row)
        self.stills.append((self._frame(world, caption, self.held), caption))


# ---- results ---------------------------------------------------------------------------------


def tables(rows: list[dict]) -> dict[str, list[dict]]:
    """The rows of each table: ``steps`` (stage 3), ``grounding`` (stage 1), ``runs``."""
    out: dict[str, list[dict]] = {"steps": [], "grounding": [], "runs": []}
    for row in rows:
        out[row["table"]].append({k: v for k, v in row.items() if k != "table"})
    return out


def most_return(config: dict) -> float:
    """The largest possible return: every object tidy from the first step on."""
    return config["objects"] * sum(config["discount"] ** t for t in range(config["steps"]))


def summarize(rows: list[dict], config: dict) -> dict:
    """Per condition: the stage-1 rate, stage-2 perception and rules, and per start the
    stage-3 return (sum of the reported rewards) and tidy objects at the end, with 95%
    confidence intervals over runs."""
    parts = tables(rows)
    runs = parts["runs"]
    out = {}
    for condition in conditions(config):
        grounding = condition.grounding
        name = condition_name(*condition)
        mine = [r for r in runs if r["condition"] == name]
        entry = {key: mean_interval([r[key] for r in mine], bounds=bounds) for key, bounds in (
            ("inside_rate", RATE), ("inside_class_mean_rate", RATE), ("perception_rate", RATE),
            ("rules", (0, math.inf)), ("colour_rules", RATE), ("object_colour_rules", RATE),
            ("heldout_loglik", (-math.inf, 0.0)),
            ("grasp_success", RATE))}
        entry["heldout_loglik_infinite"] = sum(not np.isfinite(r["heldout_loglik"])
                                               for r in mine)
        asked = [r for r in parts["grounding"] if r["condition"] == name and r["question"] > 0]
        if asked:  # how often the teacher said yes to the first five questions, per run
            first: dict[int, list[int]] = {}
            for r in asked:
                if r["question"] <= FIRST_ANSWERS:
                    first.setdefault(r["run"], []).append(r["answer"])
            entry["first_answers_positive"] = mean_interval(
                [np.mean(v) for v in first.values()], bounds=RATE)
        if grounding.endswith("built"):
            for key in ("built_offset", "label_changed", "build_steps"):
                entry[key] = mean_interval([r[key] for r in asked], bounds=(0, math.inf))
        most = most_return(config)
        for start in config["starts"]:
            entry[f"return_{start}"] = mean_interval([r[f"return_{start}"] for r in mine],
                                                     bounds=(0.0, most))
            entry[f"tidy_{start}"] = mean_interval([r[f"tidy_{start}"] for r in mine],
                                                   bounds=(0, config["objects"]))
        out[name] = entry
    return out


def paired_differences(rows: list[dict], config: dict, first: str, second: str,
                       exploration: str = "random") -> dict[str, dict]:
    """Per question budget: the paired difference ``first`` minus ``second`` (same runs, both
    with ``exploration``) of the held-out rate after the last question (and the mean of its
    two classes' rates), of the mean rate over the questions (the area under stage 1's
    learning curve), and of the return from each start of stage 3."""
    parts = tables(rows)
    out = {}
    for q in config["questions"]:
        a, b = condition_name(first, q, exploration), condition_name(second, q, exploration)

        def per_run(table: str, key: str, name: str, question: bool = False) -> dict:
            by_run: dict[int, list[float]] = {}
            for r in parts[table]:
                if r["condition"] == name and (not question or r["question"] > 0):
                    by_run.setdefault(r["run"], []).append(r[key])
            return {k: float(np.mean(v)) for k, v in by_run.items()}

        most = most_return(config)
        measures = [("final_rate", "runs", "inside_rate", False, (-1.0, 1.0)),
                    ("final_class_mean_rate", "runs", "inside_class_mean_rate", False,
                     (-1.0, 1.0)),
                    ("mean_rate", "grounding", "rate", True, (-1.0, 1.0))]
        measures += [(f"return_{s}", "runs", f"return_{s}", False, (-most, most))
                     for s in config["starts"]]
        out[f"Q={q}"] = {
            label: paired_difference(per_run(table, key, a, question),
                                     per_run(table, key, b, question), bounds=bounds)
            for label, table, key, question, bounds in measures}
    return out


def comparisons(rows: list[dict], config: dict) -> dict[str, dict]:
    """The paired differences a reader asks for: each active grounding minus passive, and
    each built grounding minus its twin that asks about the pool's scenes as they are."""
    g = config["groundings"]
    out = {}
    for active in ("active", "active-local"):
        if active in g and "passive" in g:
            out[f"{active} - passive"] = paired_differences(rows, config, active, "passive")
    for kind in ("active", "passive"):
        if kind in g and f"{kind}-built" in g:
            out[f"{kind}-built - {kind}"] = paired_differences(rows, config,
                                                               f"{kind}-built", kind)
    return out


def exploration_differences(rows: list[dict], config: dict) -> dict[str, dict]:
    """Per grounding (and budget) and each exploration other than random: the paired
    difference to random exploration (same runs) of the rules' held-out log likelihood
    and of the return from each start."""
    runs = tables(rows)["runs"]
    others = [e for e in config.get("explorations", ["random"]) if e != "random"]
    if "random" not in config.get("explorations", ["random"]):
        return {}
    out = {}
    for c in conditions(dict(config, explorations=others)):
        mine = condition_name(*c)
        base = condition_name(c.grounding, c.questions)
        entry = {}
        for key, bounds in [("heldout_loglik", (-math.inf, math.inf))] + [
                (f"return_{s}", (-most_return(config), most_return(config)))
                for s in config["starts"]]:
            a = {r["run"]: r[key] for r in runs if r["condition"] == mine
                 and np.isfinite(r[key])}
            b = {r["run"]: r[key] for r in runs if r["condition"] == base
                 and np.isfinite(r[key])}
            entry[key] = paired_difference(a, b, bounds=bounds)
        out[f"{mine} - {base}"] = entry
    return out


GROUNDING_COLOURS = {"active": "C0", "passive": "C1", "oracle": "C2", "active-built": "C3",
                     "passive-built": "C4", "active-local": "C5",
                     "taught": "C6"}  # the same in every plot
EXPLORATION_LINES = {"random": "-", "rex": "--"}


def plot_reward(rows: list[dict], config: dict, path) -> None:
    """Fig. 5.5: the mean reported reward per step for every grounding, one panel per
    question budget (rows: planning from the state, from probabilities), with a 95%
    confidence band clipped to the possible range [0, objects * discount^(t-1)]."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator

    steps = tables(rows)["steps"]
    budgets = (config["questions"] if any(g not in QUESTIONLESS for g in config["groundings"])
               else [None])
    starts = config["starts"]
    fig, axes = plt.subplots(len(starts), len(budgets), squeeze=False,
                             figsize=(4.6 * len(budgets), 3.6 * len(starts)), sharey=True)
    for r, start in enumerate(starts):
        for c, q in enumerate(budgets):
            ax = axes[r][c]
            for grounding, exploration in itertools.product(
                    config["groundings"], config.get("explorations", ["random"])):
                name = condition_name(grounding, None if grounding in QUESTIONLESS else q,
                                      exploration)
                mine = [s for s in steps if s["condition"] == name and s["start"] == start]
                curve = curves(mine, "reward", group="condition", step="step").get(name)
                if curve is None:
                    continue
                cap = config["objects"] * config["discount"] ** (curve.steps - 1)
                colour = GROUNDING_COLOURS.get(grounding)
                label = grounding if exploration == "random" else f"{grounding} {exploration}"
                ax.plot(curve.steps, curve.mean, color=colour, label=label,
                        ls=EXPLORATION_LINES.get(exploration, "-"))
                ax.fill_between(curve.steps, np.clip(curve.low, 0, cap),
                                np.clip(curve.high, 0, cap), color=colour,
                                alpha=0.2)
            ax.set_title(f"{'Q = ' + str(q) if q else 'no questions'}, PRADA from the "
                         f"{'state' if start == 'state' else 'probabilities'}", fontsize=9)
            ax.set_xlabel("step")
            ax.xaxis.set_major_locator(MaxNLocator(integer=True))
            ax.grid(alpha=0.3)
        axes[r][0].set_ylabel("discounted reward (objects in their tray)")
    axes[0][0].legend(fontsize=8)
    fig.suptitle(f"cleanup with {config['objects']} objects (mean over runs, 95% band)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_grounding(rows: list[dict], config: dict, path) -> None:
    """Stage 1's learning curves on held-out scenes, one per grounding (the largest budget:
    a smaller one's curve is its beginning, the runs' seeds being shared)."""
    largest = max(config["questions"])
    first = config.get("explorations", ["random"])[0]  # stage 1 does not depend on it
    names = {condition_name(g, largest, first): g for g in config["groundings"]
             if g not in QUESTIONLESS}
    grounding = [dict(r, strategy=names[r["condition"]]) for r in tables(rows)["grounding"]
                 if r["condition"] in names]
    if grounding:
        plot_curves(grounding, [Metric("rate", "classification rate", *RATE),
                                Metric("class_mean_rate", "mean of the two classes' rates",
                                       *RATE)],
                    path, "learning inside(X, T) for the cleanup", xlabel="questions",
                    step="question", colours=GROUNDING_COLOURS)


def write_results(rows: list[dict], config: dict, out: Path) -> list[str]:
    """The tables as CSV, the two plots, and run 0's episode pictures; the names written."""
    parts = tables(rows)
    written = []
    for name, table in (("results.csv", parts["steps"]), ("grounding.csv", parts["grounding"]),
                        ("runs.csv", parts["runs"])):
        if table:
            write_csv(table, out / name)
            written.append(name)
    plot_reward(rows, config, out / "reward.png")
    written.append("reward.png")
    if parts["grounding"]:
        plot_grounding(rows, config, out / "grounding.png")
        written.append("grounding.png")
    pictures = sorted(run_path(out, 0).with_suffix("").glob("*/episode.*"))
    if pictures:
        (out / "episodes").mkdir(exist_ok=True)
        for picture in pictures:
            shutil.copyfile(picture, out / "episodes" / f"{picture.parent.name}{picture.suffix}")
        written.append("episodes/")
    return written


def report(summary: dict, written: list[str], out: Path, runs: str) -> list[str]:
    """What each stage did, condition by condition, for a person to read (``runs``: how many
    runs, and what computing them took)."""
    config, conds = summary["config"], summary["conditions"]

    def ci(entry: dict, digits: int = 2) -> str:
        if entry["mean"] is None:
            return "n/a"
        return f"{entry['mean']:.{digits}f} [{entry['low']:.{digits}f}, {entry['high']:.{digits}f}]"

    def mean(entry: dict, form: str = ".2f") -> str:
        return "n/a" if entry["mean"] is None else format(entry["mean"], form)

    width = max(len(n) for n in conds)
    lines = [f"cleanup: {runs}, each of {plural(len(conds), 'condition')} with "
             f"{plural(config['objects'], 'object')}; wrote {out}/: " + ", ".join(written),
             "stage 1, grounding inside(X, T): classification rate on "
             f"{plural(config['test'], 'held-out scene')} (mean [95% interval] over runs; its "
             f"first questions: the first {FIRST_ANSWERS})"]
    for n, c in conds.items():
        built = ""
        if "built_offset" in c:
            built = (f"  (built: objects {mean(c['built_offset'], '.3f')} m from where "
                     f"asked, {mean(c['label_changed'], '.1%')} of answers changed)")
        first = ""
        if "first_answers_positive" in c:
            first = f"  (yes to {mean(c['first_answers_positive'], '.0%')} of its first questions)"
        if n == "taught":
            taught = config["taught"]
            first = f"  (taught: {plural(taught['answers'], 'answer')} in {taught['session']})"
        lines.append(f"  {n:{width}s}  {ci(c['inside_rate'])}{first}{built}")
    grasp = mean(next(iter(conds.values()))["grasp_success"], ".0%")
    episodes, scenes = exploration_shape(config["explore"], config)
    explorations = " or ".join(f"{e} {explore_budget(config, e)}"
                               for e in config.get("explorations", ["random"]))
    rex_alpha = (f", rex's own while it explores {config['rex_alpha']:g}"
                 if "rex" in config.get("explorations", []) and "rex_alpha" in config else "")
    lines.append(f"stage 2, {plural(config['explore'], 'primitive')} ({explorations}) in "
                 f"pybullet in "
                 f"{plural(episodes, 'episode')} from {plural(scenes, 'scene')} (grasps with "
                 f"an empty hand succeeded: {grasp}), perceived through each stage-1 "
                 f"symbol; NID rules learned from the perceived transitions (alpha "
                 f"{config['alpha']:g}{rex_alpha}; rules testing a colour: any, one that "
                 "movable objects carry)")
    for n, c in conds.items():
        infinite = (f", {plural(c['heldout_loglik_infinite'], 'run')} -inf"
                    if c["heldout_loglik_infinite"] else "")
        lines.append(f"  {n:{width}s}  inside perceived right {mean(c['perception_rate'])}, "
                     f"{mean(c['rules'], '.1f')} rules (colour {mean(c['colour_rules'], '.0%')}"
                     f", an object's {mean(c['object_colour_rules'], '.0%')}), held-out "
                     f"log likelihood {ci(c['heldout_loglik'])} per transition{infinite}")
    lines.append(f"stage 3, PRADA with each stage-2 rule set from the perceived state, "
                 f"{plural(config['steps'], 'primitive')}; reward from the oracle in the physical "
                 f"scene (return: sum of discount^(t-1) x tidy objects)")
    for s in config["starts"]:
        lines.append(f"  planning from the {'thresholded state' if s == 'state' else s}:")
        lines += [f"    {n:{width}s}  return {ci(c['return_' + s])}, tidy at the end "
                  f"{mean(c['tidy_' + s])} of {config['objects']}" for n, c in conds.items()]
    if summary.get("exploration_comparisons"):
        lines.append("exploration against random primitives, paired over runs (mean [95% "
                     "interval]):")
        for pair, d in summary["exploration_comparisons"].items():
            returns = ", ".join(f"return from the {s} {ci(d['return_' + s])}"
                                for s in config["starts"])
            lines.append(f"  {pair}: held-out log likelihood {ci(d['heldout_loglik'], 3)}, "
                         f"{returns}")
    if summary.get("comparisons"):
        lines.append("paired differences over runs (mean [95% interval]; an interval "
                     "without 0 is a difference the runs show):")
        for pair, budgets in summary["comparisons"].items():
            for q, d in budgets.items():
                returns = ", ".join(f"return from the {s} {ci(d['return_' + s])}"
                                    for s in config["starts"])
                lines.append(f"  {pair} at {q}: rate after the last question "
                             f"{ci(d['final_rate'], 3)} (mean of the two classes' rates "
                             f"{ci(d['final_class_mean_rate'], 3)}), mean rate over the questions "
                             f"{ci(d['mean_rate'], 3)}, {returns}")
    return lines
