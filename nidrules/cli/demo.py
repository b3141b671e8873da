"""``nidrules demo``: check, format and sample the shipped robot-manipulation example."""

from __future__ import annotations

import argparse

import numpy as np

from cliargs import positive_int, random_seed

from ..examples import example_path
from ..parser import load
from ..printer import format_atom, format_rules, format_state
from ..simulate import sample_trajectory
from .common import load_state


def add_demo(sub) -> None:
    p = sub.add_parser("demo", help="check, format and sample the shipped example")
    p.add_argument("--seed", type=random_seed, default=0, help="random seed")
    p.add_argument("--steps", type=positive_int, default=10, help="random actions")
    p.set_defaults(run=cmd_demo)


def cmd_demo(args: argparse.Namespace) -> int:
    """Check, format and sample the shipped robot-manipulation example."""
    rules_path, state_path = example_path("robot.nid"), example_path("robot_state.nid")
    rules = load(rules_path).rules
    state = load_state(str(state_path), rules.signature)
    print(f"checked {rules_path.name}: {len(rules)} rules and a default rule over "
          f"{len(rules.signature.declarations)} symbols, "
          f"{len(rules.signature.derived)} derived")
    print(f"\n--- canonical form of {rules_path.name} ---")
    print(format_rules(rules), end="")
    print(f"\n--- the state in {state_path.name} ---")
    print(format_state(state), end="")
    rng = np.random.default_rng(args.seed)
    traj = sample_trajectory(rules, state, args.steps, rng)
    print(f"\n--- {args.steps} random actions (seed {args.seed}) ---")
    for i, action in enumerate(traj.actions):
        before, after = traj.states[i], traj.states[i + 1]
        rule = rules.covering(before, action).rule
        change = [format_atom(a) for a in sorted(after.atoms - before.atoms)]
        change += [f"not {format_atom(a)}" for a in sorted(before.atoms - after.atoms)]
        p = rules.likelihood(before, action, after)
        outcomes = rules.successors(before, action).outcomes
        explained = any(s.atoms == after.atoms for s, _ in outcomes)
        noise = "" if explained else "  (noise: no outcome of the rule leads here)"
        print(f"{i + 1:3d}. {format_atom(action):12s} "
              f"{'(default rule)' if rule.is_default else '':15s} "
              f"P = {p:.3g}: {', '.join(change) or 'no change'}{noise}")
    return 0
