"""Exploring the existence of joints (thesis Sec. 6.1.4-6.1.6, Fig. 6.2-6.4).

Worlds:

* ``toy`` (Sec. 6.1.5): one static object and one on a prismatic joint; a push shows the
  true type, or with probability ``noise`` another one, and the joint's parameters with
  Gaussian noise of ``noise`` times their size (observations made directly, no physics);
* ``sim`` (Sec. 6.1.6): a pybullet room (:mod:`worlds.articulated`) with drawers, doors,
  static boxes and a free box, pushed by a simulated effector with controller noise; the type
  and parameters come from fitting the observed trajectory
  (:mod:`symground.joints.articulation`).

Every strategy explores the same world (same objects, same noise stream) for ``actions``
pushes; recorded per push: H-hat summed over objects (Eq. 6.4-6.7), Eq. 6.3's entropy, and
the share of pushes spent on movable objects so far.
"""

from __future__ import annotations

import io
import shutil
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cliargs import name_list, number, plural, positive_int, probability
from cliargs.settings import setting, to_dict
from runner import Configured, Results, RunOutput, Summary

from ..joints.existence import (
    PARAMETERS,
    PRISMATIC,
    STATIC,
    TYPES,
    ExistencePrior,
    ExpectedHatChange,
    JointExistenceBelief,
    MaxHatEntropy,
    Observation,
    RoundRobin,
)
from ..results import RATE, Metric, comparison_lines, plot_curves, strategy_summary, write_csv
from ..strategies import ExpectedEntropy, MaxCE, Random

STRATEGIES = {"change": ExpectedHatChange, "maxce": MaxCE, "bed": ExpectedEntropy,
              "maxent": MaxHatEntropy, "roundrobin": RoundRobin, "random": Random}
WORLDS = ("toy", "sim")
UNITS = {"si": ExistencePrior(),  # parameters in metres and radians
         "cm-deg": ExistencePrior(prismatic_unit=100.0, rotational_unit=180.0 / np.pi)}



@dataclass(frozen=True)
class ExistenceConfig:
    """The world pushed, its noise, how many pushes, and the strategies compared."""

    world: str = setting("toy", choices=WORLDS,
                         help="toy: Sec. 6.1.5's two objects, observed directly; sim: a "
                              "pybullet room pushed by a simulated effector")
    noise: float = setting(0.0, type=probability,
                           help="toy world: probability of a misread type, and the "
                                "parameters' relative noise")
    sensor_noise: float = setting(0.0, type=number(float, 0.0),
                                  help="sim world: standard deviation (m) of the trajectory's "
                                       "positions")
    actions: int = setting(20, type=positive_int, help="pushes per run")
    units: str = setting("si", choices=tuple(UNITS),
                         help="units the belief measures joint parameters in (differential "
                              "entropies, and so H-hat, depend on them)")
    strategies: tuple[str, ...] = setting(tuple(STRATEGIES),
                                          type=name_list(tuple(STRATEGIES), "strategies"),
                                          help="strategies; the first is compared with the "
                                               "others")


@dataclass
class ToyWorld:
    """Sec. 6.1.5's world: true types and parameters; pushes observed directly."""

    kinds: tuple[int, ...] = (STATIC, PRISMATIC)
    parameters: tuple[tuple[float, float, float] | None, ...] = (None, (-0.2, 0.2, 1.0))
    noise: float = 0.0

    def __len__(self) -> int:
        return len(self.kinds)

    def movable(self) -> np.ndarray:
        return np.array([k != STATIC for k in self.kinds])

    def push(self, i: int, rng: np.random.Generator) -> Observation:
        kind = self.kinds[i]
        if self.noise and rng.random() < self.noise:
            kind = int(rng.choice([k for k in range(len(TYPES)) if k != kind]))
        if kind == STATIC:
            return Observation(STATIC)
        true = self.parameters[i] or (-0.2, 0.2, 1.0)  # a misread static object: a guess
        x = np.asarray(true, dtype=float)
        return Observation(kind, x + self.noise * np.maximum(np.abs(x), 0.1)
                           * rng.standard_normal(len(PARAMETERS)))


def make_world(config: ExistenceConfig, seed: np.random.SeedSequence):
    if config.world == "toy":
        return ToyWorld(noise=config.noise)
    from .existence_sim import SimulatedRoom

    return SimulatedRoom(seed, config.sensor_noise)


def run(config: ExistenceConfig, index: int, seed: np.random.SeedSequence) -> list[dict]:
    world_seed, push_seed, choice_seed = seed.spawn(3)
    world = make_world(config, world_seed)
    rows = []
    try:
        for name in config.strategies:
            rows += push_objects(world, name, config.actions, np.random.default_rng(push_seed),
                                 np.random.default_rng(choice_seed), units=config.units)
    finally:
        close = getattr(world, "close", None)
        if close:
            close()
    return rows


def push_objects(world, name: str, actions: int, push_rng: np.random.Generator,
                 choice_rng: np.random.Generator, keep: list | None = None,
                 units: str = "si") -> list[dict]:
    """``actions`` pushes chosen by strategy ``name``; a row per push (0: before any)."""
    if hasattr(world, "reset"):
        world.reset()
    belief = JointExistenceBelief(len(world), UNITS[units])
    strategy = STRATEGIES[name]()
    movable = world.movable()
    candidates = np.arange(len(world))[:, None]
    rows = [_measure(name, 0, belief, movable, 0)]
    on_movable = 0
    for t in range(1, actions + 1):
        i = int(strategy.query(belief, candidates, choice_rng))
        belief.update([i], world.push(i, push_rng))
        on_movable += int(movable[i])
        rows.append(_measure(name, t, belief, movable, on_movable))
    if keep is not None:
        keep.append(belief)
    return rows


def _measure(name: str, t: int, belief: JointExistenceBelief, movable, on_movable) -> dict:
    return {"strategy": name, "query": t, "hat_entropy": float(belief.hat_entropies().sum()),
            "independent_entropy": float(sum(o.independent_entropy() for o in belief.objects)),
            "on_movable": on_movable / t if t else 0.0}


def plot_belief(belief: JointExistenceBelief, path, names: list[str] | None = None) -> None:
    """Fig. 6.2: per object, p(O), p(J) with its nil value, the entropies of the parts, and
    the expected change of H-hat of one more push."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = len(belief)
    names = names or [f"object {i}" for i in range(n)]
    x = np.arange(n)
    p_type = belief.hypothesis_posterior()
    movable = np.array([o.p_movable() for o in belief.objects])
    fig, axes = plt.subplots(1, 5, figsize=(17, 3.4))
    axes[0].bar(x - 0.2, movable, 0.4, label="movable")
    axes[0].bar(x + 0.2, 1 - movable, 0.4, label="static")
    axes[0].set_title("p(O)")
    for k, label in enumerate(("nil", "prismatic", "rotational")):
        axes[1].bar(x + (k - 1) * 0.27, p_type[:, k], 0.27, label=label)
    axes[1].set_title("p(J), nil = static")
    from ..information import bernoulli_entropy, entropy

    h_o = bernoulli_entropy(movable)
    h_j = np.array([entropy(o.p_joint_given_movable()) for o in belief.objects])
    axes[2].bar(x - 0.2, h_o, 0.4, label="H[O]")
    axes[2].bar(x + 0.2, h_j, 0.4, label="H[J | movable]")
    axes[2].set_title("discrete entropies (nats)")
    h_theta = np.array([o.parameter_entropy() for o in belief.objects])
    axes[3].bar(x - 0.2, h_theta[:, 0], 0.4, label="H[theta_p]")
    axes[3].bar(x + 0.2, h_theta[:, 1], 0.4, label="H[theta_r]")
    axes[3].set_title("differential entropies (nats)")
    axes[4].bar(x, ExpectedHatChange().utilities(belief, x[:, None], None))
    axes[4].set_title("expected reduction of H-hat")
    for ax in axes:
        ax.set_xticks(x, names, rotation=20, fontsize=8)
        ax.grid(alpha=0.3, axis="y")
    for ax in axes[:4]:
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


METRICS = [
    Metric("hat_entropy", "H-hat summed over objects (nats, Eq. 6.4-6.7)"),
    Metric("independent_entropy", "entropy of Eq. 6.3 summed over objects (nats)"),
    Metric("on_movable", "share of pushes on movable objects", *RATE)]
BELIEF_PUSHES = 10  # Fig. 6.2: the belief after this many pushes by round robin


@dataclass(frozen=True)
class ExistenceExperiment(Configured):
    """Every strategy in each run's world; run 0 also draws Fig. 6.2, its belief after
    :data:`BELIEF_PUSHES` pushes by round robin (5 per object in the toy)."""

    config: ExistenceConfig

    @property
    def name(self) -> str:
        return f"joints-existence-{self.config.world}"

    def run(self, index: int, seed: np.random.SeedSequence) -> RunOutput:
        rows = run(self.config, index, seed)
        if index:
            return RunOutput(rows)
        return RunOutput(rows, {"belief.png": self._belief_picture(seed)})

    def _belief_picture(self, seed: np.random.SeedSequence) -> bytes:
        world_seed, push_seed, choice_seed = _fresh(seed).spawn(3)
        world = make_world(self.config, world_seed)
        beliefs: list = []
        try:
            push_objects(world, "roundrobin", BELIEF_PUSHES, np.random.default_rng(push_seed),
                         np.random.default_rng(choice_seed), beliefs, self.config.units)
            names = ([o.name for o in world.objects] if hasattr(world, "objects")
                     else ["static", "prismatic"])
        finally:
            if hasattr(world, "close"):
                world.close()
        picture = io.BytesIO()
        plot_belief(beliefs[0], picture, names)
        return picture.getvalue()

    def finish(self, results: Results, out: Path) -> Summary:
        rows = results.rows
        write_csv(rows, out / "results.csv")
        plot_curves(rows, METRICS, out / "existence.png",
                    f"joint existence, {self.config.world} world", xlabel="number of pushes")
        shutil.copyfile(results.files(0)["belief.png"], out / "belief.png")
        summary = {"config": to_dict(self.config), "runs": results.runs,
                   **strategy_summary(rows, METRICS)}
        pushes = plural(self.config.actions, "push", "pushes")
        lines = ([f"wrote {out}/results.csv, existence.png, belief.png and summary.json; "
                  f"{results.describe()}"]
                 + [f"  {name:10s} H-hat {st['hat_entropy']['final']:.2f} after {pushes} "
                    f"(mean over pushes {st['hat_entropy']['mean_over_queries']:.2f}), "
                    f"{st['on_movable']['final']:.0%} of pushes on movable objects"
                    for name, st in summary["strategies"].items()]
                 + comparison_lines(summary["comparisons"], summary["compared_with"]))
        return Summary(summary, lines)


def _fresh(seed: np.random.SeedSequence) -> np.random.SeedSequence:
    """``seed`` as it was made, whatever it has spawned since (the same children again)."""
    return np.random.SeedSequence(seed.entropy, spawn_key=seed.spawn_key,
                                  pool_size=seed.pool_size)
