"""``nidrules sample-data``: transitions of random-action episodes from a rule set."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from cliargs import existing_file, output_file, positive_int, random_seed

from ..data import Dataset
from ..printer import format_data
from ..simulate import NOISE_MODELS, sample_trajectory
from .common import load_rules, load_state


def add_sample_data(sub) -> None:
    p = sub.add_parser("sample-data", help="random-action transitions from a rule set")
    p.add_argument("rules", metavar="RULES", type=existing_file, help="a rule file")
    p.add_argument("--state", required=True, metavar="STATE", type=existing_file,
                   help="the start state")
    p.add_argument("--steps", type=positive_int, required=True, metavar="N",
                   help="actions per episode")
    p.add_argument("--episodes", type=positive_int, default=1, metavar="K",
                   help="episodes, each from the start state")
    p.add_argument("--seed", type=random_seed, default=0, help="random seed")
    p.add_argument("--noise", choices=tuple(NOISE_MODELS), default="flip",
                   help="what a noise outcome does: flip one random atom that some rule "
                        "outcome changes, or keep the state")
    p.add_argument("-o", "--output", required=True, metavar="DATA", type=output_file,
                   help="where to write; '-' for stdout")
    p.set_defaults(run=cmd_sample_data)


def cmd_sample_data(args: argparse.Namespace) -> int:
    rules = load_rules(args.rules)
    state = load_state(args.state, rules.signature)
    rngs = [np.random.default_rng(s) for s in np.random.SeedSequence(args.seed).spawn(
        args.episodes)] if args.episodes > 1 else [np.random.default_rng(args.seed)]
    trajectories = tuple(sample_trajectory(rules, state, args.steps, rng, args.noise,
                                           progress=sys.stderr.isatty()) for rng in rngs)
    text = format_data(Dataset(trajectories, rules.signature))
    if args.output == "-":
        sys.stdout.write(text)
    else:
        Path(args.output).write_text(text)
        print(f"wrote {args.episodes * args.steps} transitions ({args.episodes} episode"
              f"{'s' if args.episodes != 1 else ''}) to {args.output}", file=sys.stderr)
    return 0
