"""``python -m prada <verb>``: plan with NID rules, and run closed-loop episodes."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from nidrules import Goal, InputError, RuleSet, State, libprada, load, parse_goal_text
from nidrules.diagnostics import Diagnostic
from nidrules.parser import read_text
from nidrules.printer import format_atom

from .execution import RuleSetWorld, run_episode
from .ground import GroundingError
from .planners import make_planner
from .rewards import DEFAULT_DISCOUNT, GoalReward, Reward, SumReward, read_libprada_reward

PLANNERS = ("prada", "aprada", "uct", "sst")


def _problem(args) -> tuple[RuleSet, State, Reward]:
    """Rules, state and goal, from our files or libPRADA's (``--from libprada``)."""
    if args.source == "libprada":
        symbols = (libprada.read_symbols(read_text(args.symbols), args.symbols)
                   if args.symbols else None)
        rules = libprada.read_rules(read_text(args.rules), args.rules, symbols)
        state = libprada.read_state(read_text(args.state), args.state, rules.signature)
        if Path(args.goal).is_file():
            reward = read_libprada_reward(read_text(args.goal), args.goal, rules.signature,
                                          args.discount)
        else:
            reward = GoalReward(parse_goal_text(args.goal, rules.signature), args.discount)
        return rules, state, reward
    doc = load(args.rules)
    if doc.rules is None:
        raise InputError([Diagnostic(args.rules, 0, 0, "the file holds no rules")])
    rules = doc.rules
    states = load(args.state, rules.signature).states
    if len(states) != 1:
        raise InputError([Diagnostic(args.state, 0, 0, f"expected one state, found "
                                                       f"{len(states)}")])
    if Path(args.goal).is_file():
        goals = load(args.goal, rules.signature).goals
        if len(goals) != 1:
            raise InputError([Diagnostic(args.goal, 0, 0, f"expected one goal, found "
                                                          f"{len(goals)}")])
        goal: Goal = goals[0]
    else:
        goal = parse_goal_text(args.goal, rules.signature)
    if goal.sum:
        return rules, states[0], SumReward(tuple(goal.items), args.discount)
    return rules, states[0], GoalReward(goal, args.discount)


def cmd_plan(args: argparse.Namespace) -> int:
    rules, state, reward = _problem(args)
    planner = make_planner(args.planner, rules, args.horizon, args.samples)
    plan = planner.plan(state, reward, np.random.default_rng(args.seed))
    result = {"action": format_atom(plan.action) if plan.action else None,
              "plan": [format_atom(a) for a in plan.actions], "value": plan.value,
              "seconds": plan.seconds}
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        print(f"action: {result['action']}")
        print(f"plan:   {', '.join(result['plan']) or '(none)'}")
        print(f"value:  {plan.value:.4f}   ({plan.seconds:.3f} s, {planner.name})")
    return 0


def cmd_run(args: argparse.Namespace) -> int:
    rules, state, reward = _problem(args)
    world_rules = load(args.world_rules).rules if args.world_rules else rules
    if world_rules is None:
        raise InputError([Diagnostic(args.world_rules, 0, 0, "the file holds no rules")])
    planner = make_planner(args.planner, rules, args.horizon, args.samples)
    seeds = np.random.SeedSequence(args.seed).spawn(args.episodes)
    episodes = []
    for seed in seeds:
        world_seed, plan_seed = seed.spawn(2)
        world = RuleSetWorld(world_rules, state, np.random.default_rng(world_seed))
        episodes.append(run_episode(planner, world, reward, rules.signature, args.max_steps,
                                    np.random.default_rng(plan_seed)))
    successes = [e for e in episodes if e.success]
    seconds = [s for e in episodes for s in e.plan_seconds]
    result = {
        "planner": planner.name, "episodes": len(episodes),
        "success_rate": len(successes) / len(episodes),
        "mean_steps_to_goal": (float(np.mean([e.steps for e in successes]))
                               if successes else None),
        "mean_discounted_reward": float(np.mean([e.discounted_reward for e in episodes])),
        "mean_seconds_per_plan": float(np.mean(seconds)) if seconds else 0.0,
    }
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        for k, v in result.items():
            print(f"{k}: {v}")
    return 0


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--rules", required=True, metavar="R")
    p.add_argument("--state", required=True, metavar="S")
    p.add_argument("--goal", required=True, metavar="G",
                   help="a goal file, or an inline conjunction such as 'on(a,b), on(b,c)'")
    p.add_argument("--planner", choices=PLANNERS, default="prada")
    p.add_argument("--horizon", type=int, default=None)
    p.add_argument("--samples", type=int, default=None,
                   help="PRADA samples, UCT episodes or SST branching")
    p.add_argument("--discount", type=float, default=DEFAULT_DISCOUNT)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", action="store_true")
    p.add_argument("--from", dest="source", choices=("nid", "libprada"), default="nid",
                   help="file format of rules, state and goal")
    p.add_argument("--symbols", help="libPRADA symbols file (with --from libprada)")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m prada",
                                     description="Planning with noisy indeterministic deictic "
                                                 "rules: PRADA, A-PRADA, UCT, SST.")
    sub = parser.add_subparsers(dest="verb", required=True, metavar="VERB")
    p = sub.add_parser("plan", help="plan from a state towards a goal")
    _common(p)
    p.set_defaults(run=cmd_plan)
    p = sub.add_parser("run", help="closed-loop episodes in a rule-set world")
    _common(p)
    p.add_argument("--world-rules", metavar="W", help="rules of the true world (default: R)")
    p.add_argument("--episodes", type=int, default=10)
    p.add_argument("--max-steps", type=int, default=20)
    p.set_defaults(run=cmd_run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        if args.horizon is not None and args.horizon < 1:
            raise ValueError(f"--horizon must be at least 1, got {args.horizon}")
        if args.samples is not None and args.samples < 1:
            raise ValueError(f"--samples must be at least 1, got {args.samples}")
        return args.run(args)
    except InputError as e:
        print(e.format(), file=sys.stderr)
        return 1
    except (GroundingError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
