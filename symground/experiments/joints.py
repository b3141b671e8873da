"""Exploring joint dependency structures (thesis Sec. 6.4.2-6.4.3, Fig. 6.9).

Each run draws an environment of three random pieces of furniture with random lock placements
(six joints), records every joint's force profile once (a sweep through its range) and derives
segment-border probabilities by change-point detection in the virtual friction of Eq. 6.19
(``signal="friction"``) or in the raw torque (``"torque"``). Then every strategy, with change
points or with the exponential distance instead, explores:

* ``maxce``: the expected cross entropy of the queried joint's dependency, the other joints
  counted in (Eq. 6.8);
* ``entropy``: the expected entropy of the queried joint's dependency alone, as the thesis's
  expected-entropy strategy (Sec. 6.4.2);
* ``infogain``: the expected entropy of the whole belief (the information gain of the action);
* ``random``.

The thesis's protocol (``protocol="thesis"``, the default) observes every joint's locking
state at the start configuration, then takes ``actions`` chosen actions; ``"warmup"`` instead
spends the first actions (one per joint) observing each joint once at a random
configuration. An action chooses a configuration of all joints and a joint among random
candidates, drives the furniture there with the PD controller (as far as the locks allow)
and observes that joint's locking state. The Dirichlet concentration of the locking-state
predictive is ``alpha`` (the authors' implementation: 0.1). Recorded per action: the number of
joints whose true dependency has probability at least 0.5, and the sum of the entropies of
all D^j.
"""

from __future__ import annotations

import io
import math
import shutil
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cliargs import name_list, plural, positive_float, positive_int
from cliargs.settings import setting, to_dict
from runner import Configured, Results, RunOutput, Summary
from worlds.furniture import TIME_STEP, FurnitureWorld, random_environment

from ..joints import JointDependencyBelief, draw_graph, segment_borders
from ..results import Metric, comparison_lines, plot_curves, strategy_summary, write_csv
from ..strategies import ExpectedEntropy, MaxCE, Random

STRATEGIES = {"maxce": MaxCE, "entropy": lambda: ExpectedEntropy(whole_belief=False),
              "infogain": ExpectedEntropy, "random": Random}
PROTOCOLS = ("thesis", "warmup")



@dataclass(frozen=True)
class DependencyConfig:
    """The strategies compared, with change points or not, and each environment's actions."""

    actions: int = setting(30, type=positive_int, help="actions per environment")
    strategies: tuple[str, ...] = setting(tuple(STRATEGIES),
                                          type=name_list(tuple(STRATEGIES), "strategies"),
                                          help="strategies; the first is compared with the "
                                               "others")
    cpd: str = setting("both", choices=("on", "off", "both"),
                       help="segment borders from change points, an exponential distance, "
                            "or both")
    candidates: int = setting(200, type=positive_int,
                              help="random configurations per action (each with every joint)")
    alpha: float = setting(0.1, type=positive_float,
                           help="Dirichlet concentration of the locking-state predictive (the "
                                "authors' implementation: 0.1)")
    signal: str = setting("friction", choices=("friction", "torque"),
                          help="what change points are found in: the virtual friction of Eq. "
                               "6.19, or the raw torque")
    protocol: str = setting("thesis", choices=PROTOCOLS,
                            help="thesis: every joint observed at the start, then the actions; "
                                 "warmup: the first actions observe each joint at a random "
                                 "configuration")


def candidates(world_ranges: np.ndarray, n: int, rng: np.random.Generator) -> np.ndarray:
    """``n`` random configurations, each paired with every joint: rows (q_1..q_N, j)."""
    N = len(world_ranges)
    q = rng.uniform(world_ranges[:, 0], world_ranges[:, 1], size=(n, N))
    rows = np.repeat(q, N, axis=0)
    joints = np.tile(np.arange(N), n)[:, None]
    return np.hstack([rows, joints])


def record_borders(world: FurnitureWorld, likelihood: str = "normal-gamma",
                   signal: str = "friction") -> np.ndarray:
    """Every joint's segment-border probabilities from one sweep through its range."""
    ranges = world.ranges()
    out = []
    for j in range(world.n_joints):
        trace = world.sweep(j)
        out.append(segment_borders(trace.positions, trace.torques, *ranges[j],
                                   likelihood=likelihood, signal=signal,
                                   inertia=world.specs[j].inertia, dt=TIME_STEP))
    return np.array(out)


def _variants(config: DependencyConfig) -> list[tuple[str, str]]:
    cpd = ("on", "off") if config.cpd == "both" else (config.cpd,)
    return [(s, c) for s in config.strategies for c in cpd]


def explore_dependencies(world: FurnitureWorld, borders, name: str, cpd: str,
                         config: DependencyConfig,
                         rng: np.random.Generator, rows: list[dict]) -> JointDependencyBelief:
    """One exploration sequence from the closed configuration; appends a row per action."""
    start = np.zeros(world.n_joints)
    world.reset(start)
    masters = world.masters()
    belief = JointDependencyBelief(world.positions(), world.ranges(),
                                   borders if cpd == "on" else None,
                                   alpha=(config.alpha, config.alpha))
    strategy = STRATEGIES[name]()
    label = f"{name}{'+cpd' if cpd == 'on' else ''}"
    if config.protocol == "thesis":  # every joint observed at the start, before the actions
        for j in range(world.n_joints):
            belief.update(np.append(start, j), int(world.locked(j, start)))
        warmup = np.zeros(0, dtype=int)
    else:
        warmup = rng.permutation(world.n_joints)
    rows.append(_measure(label, 0, belief, masters))
    for action in range(1, config.actions + 1):
        cand = candidates(world.ranges(), config.candidates, rng)
        if action <= len(warmup):  # every joint once, at a random configuration
            rows_j = np.flatnonzero(cand[:, -1] == warmup[action - 1])
            pick = cand[rows_j[int(rng.integers(len(rows_j)))]]
        else:
            pick = cand[strategy.query(belief, cand, rng)]
        j = int(pick[-1])
        world.move_to(pick[:-1])
        q = world.configuration()
        belief.update(np.append(q, j), int(world.locked(j, q)))
        rows.append(_measure(label, action, belief, masters))
    return belief


def run(config: DependencyConfig, index: int, seed: np.random.SeedSequence,
        keep: tuple[str, str] | None = None):
    """All variants in one random environment; with ``keep`` = (strategy, cpd), also return
    that variant's final belief and the world's pieces (for the dependency graph)."""
    variants = _variants(config)
    env_seed, sensor_seed, *variant_seeds = seed.spawn(2 + len(variants))
    pieces = random_environment(np.random.default_rng(env_seed))
    rows: list[dict] = []
    kept = None
    with FurnitureWorld(pieces, rng=np.random.default_rng(sensor_seed)) as world:
        borders = (record_borders(world, signal=config.signal)
                   if config.cpd != "off" else None)
        for (name, cpd), vseed in zip(variants, variant_seeds, strict=True):
            belief = explore_dependencies(world, borders, name, cpd, config,
                                          np.random.default_rng(vseed), rows)
            if keep == (name, cpd):
                kept = (belief, [f"{p.kind}:{s.name}" for p in pieces for s in p.joints()])
    return (rows, kept) if keep is not None else rows


def _measure(label: str, action: int, belief: JointDependencyBelief, masters) -> dict:
    # each D^j is one of N values (a master among the other N - 1 joints, or none): the
    # rows say what is possible, so that intervals are clipped to it
    return {"strategy": label, "query": action, "correct": belief.correct(masters),
            "entropy": float(belief.entropies().sum()), "joints": belief.N,
            "max_entropy": belief.N * math.log(belief.N)}


# bounded by what the rows say is possible: the joints, and N log N nats (N values per D^j)
METRICS = [Metric("correct", "correctly classified dependencies", 0.0, "joints"),
           Metric("entropy", "sum of the entropies of all D^j (nats)", 0.0, "max_entropy")]


@dataclass(frozen=True)
class DependencyExperiment(Configured):
    """Every variant in each run's environment; run 0 also draws the dependency graph that
    the first strategy (with change points if they run) believes in at its end."""

    config: DependencyConfig
    name: str = "joints-dependency"

    def run(self, index: int, seed: np.random.SeedSequence) -> RunOutput:
        if index:
            return RunOutput(run(self.config, index, seed))
        keep = (self.config.strategies[0], "off" if self.config.cpd == "off" else "on")
        rows, (belief, names) = run(self.config, index, seed, keep=keep)
        picture = io.BytesIO()
        draw_graph(belief.graph(threshold=0.05), picture,
                   {k: f"{k}: {n}" for k, n in enumerate(names)})
        return RunOutput(rows, {"graph.png": picture.getvalue()})

    def finish(self, results: Results, out: Path) -> Summary:
        rows = results.rows
        write_csv(rows, out / "results.csv")
        plot_curves(rows, METRICS, out / "dependency.png", "joint dependency exploration",
                    confidence=0.99, xlabel="number of actions")
        shutil.copyfile(results.files(0)["graph.png"], out / "graph.png")
        summary = {"config": to_dict(self.config), "envs": results.runs,
                   **strategy_summary(rows, METRICS, confidence=0.99)}
        actions = plural(self.config.actions, "action")
        lines = ([f"wrote {out}/results.csv, dependency.png, graph.png and summary.json; "
                  f"{results.describe()}"]
                 + [f"  {name:12s} correct {st['correct']['final']:.2f}, entropy "
                    f"{st['entropy']['final']:.2f} after {actions}"
                    for name, st in summary["strategies"].items()]
                 + comparison_lines(summary["comparisons"], summary["compared_with"]))
        return Summary(summary, lines)
