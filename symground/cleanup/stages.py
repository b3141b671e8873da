"""The three stages of the tabletop cleanup (thesis Sec. 5.6.4), each consuming the last.

1. :func:`learn_inside`: ground ``inside(X, T)`` from a teacher's answers about feasible
   cleanup scenes, actively (by default the global criterion, Eq. 5.3-5.4; ``active-local``:
   the local criterion, Eq. 5.5), passively (random questions), or
   not at all (the oracle grounding). Optionally each question's scene is first *built* by the
   robot with its primitives (:func:`build_query`), so the teacher labels what was built.
2. :func:`gather_experience` and :func:`perceive`: primitives in pybullet, random or chosen by REX
   (:mod:`prada.exploration`), in short episodes from many fresh scenes (some with objects
   already in a tray or in the hand); every state is perceived through stage 1's symbol;
   :func:`learn_model` learns NID rules from the perceived transitions.
3. :func:`clean_up`: PRADA plans with the learned rules from the perceived state (thresholded,
   or the atoms' probabilities), one primitive per step, replanning each step. The robot's
   reward is its belief's; the reported reward is the oracle's count of tidy objects in the
   physical scene.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Protocol

import numpy as np

from cliargs import ConfigError, planner_samples
from cliargs import horizon as horizon_value
from cliargs.settings import setting
from nidrules import Action, Atom, RuleSet, Transition
from nidrules.learning import LearnResult, learn_rules
from nidrules.rollout import Explorer, RandomExplorer, rollouts
from prada import PRADA, Plan, timed_plan
from worlds import Pose, Scene
from worlds.cleanup import cleanup_reward
from worlds.hand import ManipulationWorld
from worlds.placement import footprints, freest_point

from ..grounding import GroundedSymbol, Samples, SymbolBelief, pool_samples
from ..grounding.questioning import ask_questions, oracle_labels
from ..strategies import Strategy, make_strategy
from .domain import DISCOUNT, execute, goal_reward, signature
from .environment import ManipulationEnvironment, Step
from .perception import Perception

QUESTION_GROUNDINGS = ("active", "active-local", "passive", "oracle", "active-built",
                       "passive-built")  # the groundings stage 1 learns (or the oracle)
STARTS = ("state", "probabilities")


# ---- stage 1 ---------------------------------------------------------------------------------


@dataclass(frozen=True)
class LabelledPool:
    """Scenes, the (object, tray) samples of their ``inside`` groundings (in a feature set)
    and true labels."""

    scenes: list[Scene]
    samples: Samples
    labels: np.ndarray
    features: str = "objects-pairs"

    @classmethod
    def of(cls, scenes: list[Scene], features: str = "objects-pairs") -> LabelledPool:
        samples = pool_samples(scenes, 2, "tray", features)
        return cls(scenes, samples, oracle_labels(scenes, samples, "inside"), features)

    def in_features(self, features: str) -> LabelledPool:
        """The same groundings and labels in another feature set (a taught symbol's own)."""
        if features == self.features:
            return self
        return LabelledPool(self.scenes, pool_samples(self.scenes, 2, "tray", features),
                            self.labels, features)


def classification_rate(symbol: GroundedSymbol | None, pool: LabelledPool) -> tuple[float, float]:
    """(rate, mean of the two classes' rates) of a symbol on a labelled pool (oracle: 1, 1)."""
    if symbol is None:
        return 1.0, 1.0
    pool = pool.in_features(symbol.features)
    correct = (symbol.predict_proba(pool.samples.X) > 0.5) == (pool.labels == 1)
    pos, neg = correct[pool.labels == 1], correct[pool.labels == 0]
    rates = [r.mean() for r in (pos, neg) if len(r)]
    return float(correct.mean()), float(np.mean(rates))


def learn_inside(grounding: str, questions: int, pool: LabelledPool, test: LabelledPool,
                 rng: np.random.Generator, world: ManipulationWorld | None = None
                 ) -> tuple[GroundedSymbol | None, list[dict]]:
    """Stage 1: the grounded ``inside`` after one positive example and ``questions`` answers,
    with its learning curve on ``test`` (rows per question, with the teacher's answer).
    ``*-built`` groundings build each question's scene in ``world`` (a
    :class:`ManipulationWorld`) first."""
    if grounding == "oracle":
        return None, []
    if grounding not in QUESTION_GROUNDINGS:
        raise ValueError(f"unknown grounding {grounding!r}; expected one of "
                         f"{', '.join(QUESTION_GROUNDINGS)}")
    if grounding.endswith("built") and world is None:
        raise ValueError(f"the {grounding} grounding builds its questions: it needs a world")
    X, y = pool.samples.X, pool.labels
    symbol = GroundedSymbol.for_pool("inside", X, features=pool.features)
    belief = SymbolBelief(symbol)
    positives = np.flatnonzero(y == 1)
    if not len(positives):
        raise ConfigError(f"the question pool's {len(pool.scenes)} scenes hold no object in a "
                          "tray, the positive example stage 1 starts from; give more --pool "
                          "scenes")
    first = int(rng.choice(positives))
    belief.update(X[first], y[first])
    asked = np.zeros(len(X), dtype=bool)
    asked[first] = True
    strategy = question_strategy(grounding, X)
    built: list[BuiltQuery] = []
    answers: list[int] = []

    def ask(i: int) -> tuple[np.ndarray, int]:
        if not grounding.endswith("built"):
            answers.append(int(y[i]))
            return X[i], int(y[i])
        query = build_query(world, pool, i)
        built.append(query)
        answers.append(query.label)
        return query.features, query.label

    def measure(q: int) -> dict:
        rate, class_mean = classification_rate(symbol, test)
        row = {"question": q, "rate": rate, "class_mean_rate": class_mean,
               "answer": answers[-1] if q else 1}  # question 0: the given positive example
        if built:
            row.update(built_offset=built[-1].offset, build_steps=built[-1].physics_steps,
                       label_changed=int(built[-1].label != y[built[-1].index]))
        return row

    return symbol, ask_questions(belief, strategy, X, ask, questions, rng, asked, measure)


QUESTION_STRATEGIES = {"active": "global", "active-built": "global", "active-local": "local"}


def question_strategy(grounding: str, pool: np.ndarray) -> Strategy:
    """How a grounding chooses its questions from the pool's samples. ``active`` (and
    ``active-built``): the global criterion (Eq. 5.3-5.4), the expected reduction of the
    predictive entropy summed over the pool. ``active-local``: the thesis's local criterion
    (Eq. 5.5), the predictive entropy at the candidate, which is not the default because
    after the one positive example the classifier leans to "yes" everywhere, so the most
    uncertain candidates are those farthest from it, outliers whose (mostly negative) answers
    inform little of the pool. Else: random questions."""
    return make_strategy(QUESTION_STRATEGIES.get(grounding, "random"), reference=pool)


@dataclass(frozen=True)
class BuiltQuery:
    """A question's scene as the robot built it: the features and label of what it built."""

    index: int
    features: np.ndarray
    label: int
    offset: float  # m between the wanted and the built position of the object, tray-relative
    physics_steps: int


def build_query(world: ManipulationWorld, pool: LabelledPool, index: int) -> BuiltQuery:
    """Build sample ``index`` of the pool before asking about it (beyond the thesis, the flaw
    Sec. 5.6.3 names): the robot sees the sample's scene with the queried object moved to the
    freest spot of the table, grasps it (up to three tries) and opens its hand where the
    object stood in the sample (openHandAt: on the table or inside the tray). The teacher
    labels the built scene, and the built features are what the symbol learns from."""
    scene = pool.scenes[pool.samples.scene[index]]
    obj, tray = pool.samples.groundings[index]
    i = scene.index(obj)
    poses = list(scene.poses)
    half_z = scene.objects[i].world_half_extents(poses[i].orientation)[2]
    poses[i] = Pose((*_free_spot(scene, i), half_z + 0.001), poses[i].orientation)
    world.build(Scene(scene.objects, tuple(poses), scene.table))
    steps = 0
    for _ in range(3):
        result = world.close_hand_around(obj)
        steps += result.physics_steps
        if result.success:
            break
    target = np.asarray(scene.poses[i].position[:2])
    if world.held is not None:
        steps += world.open_hand_at((float(target[0]), float(target[1]))).physics_steps
    built = world.scene()
    samples = pool_samples([built], 2, "tray", pool.features)
    k = samples.groundings.index((obj, tray))
    label = int(oracle_labels([built], samples, "inside", world)[k])
    offset = float(np.linalg.norm(np.asarray(built.poses[i].position[:2]) - target))
    return BuiltQuery(index, samples.X[k], label, offset, steps)


def _free_spot(scene: Scene, i: int) -> tuple[float, float]:
    """Where object ``i`` is farthest from every other object on the table (5 cm from its
    edges)."""
    others = [k for k in range(len(scene.objects)) if k != i]
    own = scene.objects[i].world_half_extents(scene.poses[i].orientation)[:2]
    room = (scene.table.width / 2 - 0.05, scene.table.depth / 2 - 0.05)
    return tuple(freest_point((0.0, 0.0), room, own, *footprints(scene, others)))


# ---- stage 2 ---------------------------------------------------------------------------------


def gather_experience(world: ManipulationWorld, starts: Sequence[tuple[Scene, str | None]],
                      length: int, rng: np.random.Generator, total: int | None = None,
                      explorer: Explorer | None = None, perception: Perception | None = None
                      ) -> list[list[Step]]:
    """Stage 2's experience: from each start (a scene and what the hand holds in it, or
    ``None``), ``length`` primitives (``total`` in all: the last episode may be shorter)
    chosen by ``explorer`` (default: uniformly random), a :class:`Step` each. An explorer
    that looks at the state (REX) sees it through ``perception`` and learns from the
    perceived transitions; random actions need no perception."""
    env = ManipulationEnvironment(world, perception)
    episodes = rollouts(env, explorer or RandomExplorer(), starts, length, rng, total)
    return [[replace(s.outcome, decision=s.decision.kind) for s in steps] for steps in episodes]


def perceive(episodes: list[list[Step]], perception: Perception) -> list[Transition]:
    """The experience as the robot perceives it: symbolic transitions (s, a, s')."""
    out = []
    for steps in episodes:
        if not steps:
            continue
        state = perception(steps[0].scene, steps[0].held).state
        for step in steps:
            next_state = perception(step.next_scene, step.next_held).state
            out.append(Transition(state, step.action, next_state))
            state = next_state
    return out


def perception_rate(seen: Sequence[Transition], truth: Sequence[Transition]) -> float:
    """Fraction of the ``inside(X, T)`` groundings (X an object, T a tray) that the perceived
    states get right, against the same experience perceived by the oracle (every state
    once: a transition's state is the previous one's next state within an episode)."""
    hits, total = 0, 0
    for k, (a, b) in enumerate(zip(seen, truth, strict=True)):
        pairs = [(a.next_state, b.next_state)]
        if k == 0 or seen[k - 1].next_state is not a.state:  # an episode's first state
            pairs.append((a.state, b.state))
        for state, true in pairs:
            trays = {x.args[0] for x in true.atoms if x.predicate == "tray"}
            groundings = [(x, t) for x in true.objects - trays for t in trays]
            hits += sum((Atom("inside", g) in state) == (Atom("inside", g) in true)
                        for g in groundings)
            total += len(groundings)
    return hits / total if total else float("nan")


STAGE2_ALPHA = 2.0  # the learner's penalty per literal in stage 2 (libPRADA's default: 0.5)
# The penalty of the rules REX relearns while it explores (its own model, not stage 2's
# rules): libPRADA's. At stage 2's 2 the few transitions seen so far give coarse rules that
# leave much of what changes to the default rule, whose surprises then split the action's
# pairs by argument context and send REX to try them again.
EXPLORER_ALPHA = 0.5


def learn_model(transitions: Sequence[Transition], criterion: str = "likelihood",
                alpha: float = STAGE2_ALPHA) -> LearnResult:
    """NID rules of the perceived transitions (Pasula et al. 2007, ``nidrules.learning``).

    By default with Pasula's likelihood, not the learner's leave-one-out default: 100 random
    primitives show putting an object down in a given situation only a handful of times, too
    few for the leave-one-out score to keep those rules. And with a penalty of ``alpha = 2``
    nats per literal, not libPRADA's 0.5: at 0.5 a literal that singles out one or two
    examples pays for itself, so the rules pick up coincidences of the few scenes seen
    (``not orange(X)`` in the grab rule when every object's colour is perceived)."""
    return learn_rules(transitions, signature(), alpha=alpha, criterion=criterion)


# ---- stage 3 ---------------------------------------------------------------------------------


@dataclass(frozen=True)
class PlannerSettings:
    """PRADA's settings in stage 3: libPRADA's demo's horizon, and 300 sampled sequences a
    step (its demo samples 500)."""

    horizon: int = setting(4, type=horizon_value, help="PRADA's horizon")
    samples: int = setting(300, type=planner_samples, help="PRADA's action sequences per step")


class EpisodeObserver(Protocol):
    """Watches stage 3 (e.g. to film it): called at the start, before each planned primitive
    and after each step."""

    def started(self, world: ManipulationWorld, tidy: int) -> None: ...

    def acting(self, world: ManipulationWorld, step: int, action: Action) -> None: ...

    def finished(self, world: ManipulationWorld, row: dict) -> None: ...


def clean_up(world: ManipulationWorld, start: Scene, rules: RuleSet, perception: Perception,
             steps: int, rng: np.random.Generator, start_from: str = "state",
             planner: PlannerSettings = PlannerSettings(), discount: float = DISCOUNT,
             observer: EpisodeObserver | None = None) -> list[dict]:
    """Stage 3: ``steps`` planned primitives from ``start``; a row per step with the action
    (empty when PRADA finds no rewarding plan) and PRADA's value of its plan (libPRADA's
    expected discounted reward from the start it planned from), whether its primitive
    succeeded, how many
    objects the robot believed tidy when it planned (``believed``) and after the step
    (``belief_reward``), and the oracle's count of tidy objects. ``rng`` draws the planner's
    samples (the world has its own for the hand).

    The loop of :func:`prada.execution.run_episode` (the same :func:`prada.timed_plan` per
    step), but not that function: the robot plans from what it perceives (a state
    or atom probabilities) rather than from the world's state, is rewarded by the oracle in
    the physical scene rather than by its goal, and goes on for all ``steps`` (a step
    without a rewarding plan waits and plans again from fresh samples) where an episode
    stops at its goal or at the first step without an action."""
    if start_from not in STARTS:
        raise ValueError(f"unknown start {start_from!r}; expected one of {', '.join(STARTS)}")
    world.build(start)
    reward = goal_reward(start, discount)
    sig = rules.signature
    # the paper's ranking of the sampled sequences, as the cleanup was measured with
    # (docs/RESULTS.md: the conditioned ranking there)
    prada = PRADA(rules, planner.horizon, planner.samples, condition=False)
    rows: list[dict] = []
    previous: Plan | None = None
    percept = perception(world.scene(), world.held_name)
    if observer:
        observer.started(world, cleanup_reward(world.scene()))
    for t in range(1, steps + 1):
        origin = percept.state if start_from == "state" else percept.probabilities
        plan, seconds = timed_plan(prada, origin, reward, rng, previous)
        row = {"step": t, "plan_seconds": seconds,
               "action": str(plan.action or ""), "plan_value": plan.value,
               "goals": len(reward.literals()), "believed": reward(percept.state, sig)}
        if plan.action is not None:
            if observer:
                observer.acting(world, t, plan.action)
            result = execute(world, plan.action)
            row.update(success=int(result.success), reason=result.reason)
        percept = perception(world.scene(), world.held_name)
        row.update(tidy=cleanup_reward(world.scene()),
                   belief_reward=reward(percept.state, sig))
        rows.append(row)
        previous = plan
        if observer:
            observer.finished(world, row)
    return rows


def outcome_caption(row: dict) -> str:
    """What a step did, for a person, in two lines: "3. puton(blue_tray)" and "ok: 2 tidy";
    a step without a plan says whether the robot believed it was done."""
    if row["action"]:
        mark = "ok" if row.get("success") else row.get("reason") or "failed"
        return f"{row['step']}. {row['action']}\n{mark}: {row['tidy']} tidy"
    believed = int(round(row["believed"]))
    what = ("nothing left to do" if believed >= row["goals"] else "no rewarding plan found")
    return f"{row['step']}. {what}\n(believes {believed} tidy): {row['tidy']} tidy"


def discounted(rows: list[dict], discount: float) -> list[float]:
    """The reported reward of each step t = 1, 2, ...: discount^(t-1) * tidy objects."""
    return [discount ** (r["step"] - 1) * r["tidy"] for r in rows]

