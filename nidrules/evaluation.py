"""How well the learner recovers known rule sets (issue 6's evaluation).

For a ground-truth domain (``robot``, ``slippery``, ``exploding``: rule files in
``nidrules/examples``), N training transitions come from random actions in episodes of 20
steps from the domain's start state. On held-out transitions the learned rules are measured by

* the log likelihood per transition, log P(s' | s, a) with the learner's p_min, and
* the exact total-variation distance between the learned and the true successor distributions
  at each held-out (s, a), 1/2 (sum_s' |P_learned(s') - P_true(s')| + |noise_l - noise_t|),
  both computed by enumerating outcomes, with the noise outcome counted as one more outcome,
plus the number of rules and literals and the learning time.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from .data import Transition
from .examples import example_path
from .learner import DEFAULT_ALPHA, DEFAULT_P_MIN_DEFAULT, learn_rules
from .parser import load
from .rules import DEFAULT_P_MIN, RuleSet
from .simulate import sample_trajectory

DOMAINS = {"robot": ("robot.nid", "robot_state.nid"),
           "slippery": ("slippery.nid", "slippery_state.nid"),
           "exploding": ("exploding.nid", "exploding_state.nid")}
EPISODE = 20


def domain(name: str):
    if name not in DOMAINS:
        raise ValueError(f"unknown domain {name!r}; expected one of {', '.join(DOMAINS)}")
    rules_file, state_file = DOMAINS[name]
    rules = load(example_path(rules_file)).rules
    return rules, load(example_path(state_file), rules.signature).states[0]


def sample_transitions(rules: RuleSet, start, n: int, rng: np.random.Generator
                       ) -> list[Transition]:
    out: list[Transition] = []
    while len(out) < n:
        traj = sample_trajectory(rules, start, min(EPISODE, n - len(out)), rng)
        out.extend(traj.transitions())
    return out


def successor_distance(truth: RuleSet, learned: RuleSet, t: Transition) -> float:
    a = truth.successors(t.state, t.action)
    b = learned.successors(t.state, t.action)
    pa, pb = dict(a.outcomes), dict(b.outcomes)
    explicit = sum(abs(pa.get(s, 0.0) - pb.get(s, 0.0)) for s in set(pa) | set(pb))
    return 0.5 * (explicit + abs(a.noise - b.noise))


def mean_loglik(rules: RuleSet, transitions: Sequence[Transition], p_min: float,
                p_min_default: float) -> float:
    total = 0.0
    for t in transitions:
        p = rules.likelihood(t.state, t.action, t.next_state, p_min, p_min_default)
        total += math.log(p) if p > 0 else -math.inf
    return total / len(transitions)


def evaluate(name: str, size: int, seed: int, test: int = 500, alpha: float = DEFAULT_ALPHA,
             p_min: float = DEFAULT_P_MIN, p_min_default: float = DEFAULT_P_MIN_DEFAULT
             ) -> dict:
    """Learn from ``size`` transitions of a domain and measure on ``test`` held-out ones."""
    truth, start = domain(name)
    train_seed, learn_seed = np.random.SeedSequence([seed, size]).spawn(2)
    train = sample_transitions(truth, start, size, np.random.default_rng(train_seed))
    # the same held-out transitions for every training size
    held_out = sample_transitions(truth, start, test,
                                  np.random.default_rng(np.random.SeedSequence([seed, 0])))
    result = learn_rules(train, truth.signature, alpha, p_min, p_min_default,
                         seed=int(learn_seed.generate_state(1)[0]))
    learned = result.rules
    return {
        "domain": name, "n": size, "seed": seed,
        "loglik_learned": mean_loglik(learned, held_out, p_min, p_min_default),
        "loglik_true": mean_loglik(truth, held_out, p_min, p_min_default),
        "distance": float(np.mean([successor_distance(truth, learned, t) for t in held_out])),
        "rules": len(learned), "literals": sum(r.size() for r in learned.rules),
        "true_rules": len(truth), "seconds": result.seconds,
    }


def plot(rows: Sequence[dict], path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = sorted({r["domain"] for r in rows})
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for name in names:
        sel = sorted((r for r in rows if r["domain"] == name), key=lambda r: r["n"])
        n = [r["n"] for r in sel]
        line, = axes[0].plot(n, [r["loglik_learned"] for r in sel], "o-", label=name)
        axes[0].plot(n, [r["loglik_true"] for r in sel], "--", color=line.get_color(),
                     label=f"{name} (true rules)")
        axes[1].plot(n, [r["distance"] for r in sel], "o-", label=name)
    axes[0].set_ylabel("held-out log likelihood per transition")
    axes[1].set_ylabel("total-variation distance to the true successors")
    for ax in axes:
        ax.set_xscale("log")
        ax.set_xlabel("training transitions")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
