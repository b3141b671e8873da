"""``python -m prada <verb>``: plan with NID rules, and run closed-loop episodes."""

from __future__ import annotations

import argparse
import json
from collections.abc import Sequence

import numpy as np

from cliargs import (
    Diagnostic,
    Parser,
    discount,
    existing_file,
    horizon,
    is_file,
    non_negative_float,
    non_negative_int,
    planner_samples,
    positive_int,
    probability,
    random_seed,
    run_command,
)
from nidrules import FileError, RuleSet, State, libprada, load, parse_goal_text
from nidrules.parser import read_text
from nidrules.printer import format_atom
from nidrules.rollout import RuleSetWorld

from .execution import run_episode
from .planners import DEFAULT_FOCUS, DEFAULT_REACH, DEFAULT_THRESHOLD, make_planner
from .rewards import DEFAULT_DISCOUNT, Reward, reward_for

PLANNERS = ("prada", "aprada", "uct", "sst")


def goal_argument(text: str) -> str:
    """``--goal``: a goal file, or an inline goal; refuses an empty goal and a file name that
    does not exist (it would otherwise be read as an inline goal)."""
    if not text.strip():
        raise argparse.ArgumentTypeError("the goal is empty; expected a goal file or literals "
                                         "such as 'on(a, b), not inhand(a)'")
    looks_like_file = "/" in text or text.endswith((".nid", ".dat", ".txt"))
    if looks_like_file or is_file(text):
        return existing_file(text)
    return text


def _problem(args) -> tuple[RuleSet, State, Reward]:
    """Rules, state and goal, from our files or libPRADA's (``--from libprada``). The state
    and goal files may repeat the rules' declarations; the goal names the state's objects."""
    if args.source == "libprada":
        symbols = (libprada.read_symbols(read_text(args.symbols), args.symbols)
                   if args.symbols else None)
        rules = libprada.read_rules(read_text(args.rules), args.rules, symbols)
        state = libprada.read_state(read_text(args.state), args.state, rules.signature)
        if is_file(args.goal):
            goals = libprada.read_reward(read_text(args.goal), args.goal, rules.signature)
            unknown = sorted(frozenset().union(*(g.objects() for g in goals)) - state.objects)
            if unknown:
                raise FileError([Diagnostic(args.goal, 0, 0, f"the reward names objects "
                                             f"{', '.join(unknown)}, which the state "
                                             f"({args.state}) does not have")])
        else:
            goals = [parse_goal_text(args.goal, rules.signature, objects=state.objects)]
        return rules, state, reward_for(goals, args.discount)
    doc = load(args.rules)
    if doc.rules is None:
        raise FileError([Diagnostic(args.rules, 0, 0, "the file holds no rules")])
    rules = doc.rules
    states = load(args.state, rules.signature).states
    if len(states) != 1:
        raise FileError([Diagnostic(args.state, 0, 0, f"expected one state, found "
                                                       f"{len(states)}")])
    if is_file(args.goal):
        goals = load(args.goal, rules.signature, states[0].objects).goals
        if not goals:
            raise FileError([Diagnostic(args.goal, 0, 0, "the file holds no goal")])
    else:
        goals = [parse_goal_text(args.goal, rules.signature, objects=states[0].objects)]
    return rules, states[0], reward_for(goals, args.discount)


def _planner(args, rules: RuleSet):
    return make_planner(args.planner, rules, args.horizon, args.samples, args.threshold,
                        args.noise_softener, args.focus, args.reach or None)


def cmd_plan(args: argparse.Namespace) -> int:
    rules, state, reward = _problem(args)
    planner = _planner(args, rules)
    plan = planner.plan(state, reward, np.random.default_rng(args.seed))
    result = {"action": format_atom(plan.action) if plan.action else None,
              "plan": [format_atom(a) for a in plan.actions], "value": plan.value,
              "do_nothing": plan.baseline, "seconds": plan.seconds}
    if plan.reason:
        result["reason"] = plan.reason
    if args.json:
        print(json.dumps(result, indent=2))
    elif plan.action is None:
        print(f"no action: {plan.reason}")
    else:
        print(f"action: {result['action']}")
        print(f"plan:   {', '.join(result['plan'])}")
        print(f"value:  {plan.value:.4f} (doing nothing: {plan.baseline:.4f})   "
              f"({plan.seconds:.3f} s, {planner.name})")
    return 0


def _world_rules(args, rules: RuleSet, reward: Reward) -> RuleSet:
    """The true world's rules (``--world-rules``, else the planner's); they must speak of
    every predicate the planner's rules and the goal use."""
    if not args.world_rules:
        return rules
    world = load(args.world_rules).rules
    if world is None:
        raise FileError([Diagnostic(args.world_rules, 0, 0, "the file holds no rules")])
    wanted = {d.name for d in rules.signature.primitive("predicate")}
    wanted |= {name for name in reward.symbols() if rules.signature.symbol(name) is not None}
    missing = sorted(n for n in wanted if world.signature.symbol(n) is None)
    if missing:
        raise FileError([Diagnostic(args.world_rules, 0, 0, (
            f"the world's rules do not know {', '.join(missing)}, which the planner's rules "
            f"({args.rules}) or the goal use; the planner and the world must share predicates"
        ))])
    return world


def cmd_run(args: argparse.Namespace) -> int:
    rules, state, reward = _problem(args)
    world_rules = _world_rules(args, rules, reward)
    planner = _planner(args, rules)
    seeds = np.random.SeedSequence(args.seed).spawn(args.episodes)
    episodes = []
    for seed in seeds:
        world_seed, plan_seed = seed.spawn(2)
        world = RuleSetWorld(world_rules, state, np.random.default_rng(world_seed))
        episodes.append(run_episode(planner, world, reward, rules.signature, args.max_steps,
                                    np.random.default_rng(plan_seed)))
    successes = [e for e in episodes if e.success]
    seconds = [s for e in episodes for s in e.plan_seconds]
    rewards = np.array([e.discounted_reward for e in episodes])
    steps = np.array([e.steps for e in successes], dtype=float)
    result = {
        "planner": planner.name, "episodes": len(episodes),
        "success_rate": len(successes) / len(episodes),
        "mean_steps_to_goal": float(steps.mean()) if successes else None,
        "sd_steps_to_goal": float(steps.std(ddof=1)) if len(steps) > 1 else None,
        "mean_discounted_reward": float(rewards.mean()),
        "sd_discounted_reward": float(rewards.std(ddof=1)) if len(rewards) > 1 else None,
        "mean_seconds_per_plan": float(np.mean(seconds)) if seconds else 0.0,
        "runs": [{"episode": k, "success": e.success, "steps": e.steps,
                  "discounted_reward": e.discounted_reward,
                  "actions": [format_atom(a) for a in e.actions], "stopped": e.stopped}
                 for k, e in enumerate(episodes)],
    }
    if args.json:
        print(json.dumps(result, indent=2))
        return 0
    for k, v in result.items():
        if k != "runs":
            print(f"{k}: {v}")
    for run in result["runs"]:
        print(f"  episode {run['episode']}: {'reached' if run['success'] else 'missed'} the "
              f"goal after {run['steps']} actions, discounted reward "
              f"{run['discounted_reward']:.3f}: {', '.join(run['actions']) or '(none)'}"
              + (f" (stopped: {run['stopped']})" if run["stopped"] else ""))
    return 0


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--rules", required=True, metavar="R", type=existing_file,
                   help="the planner's rules")
    p.add_argument("--state", required=True, metavar="S", type=existing_file,
                   help="the start state")
    p.add_argument("--goal", required=True, metavar="G", type=goal_argument,
                   help="a goal (or, with --from libprada, reward) file, or an inline goal "
                        "such as 'on(a,b), on(b,c)', 'sum: ...', 'any: ...' or "
                        "'maximize: f()'")
    p.add_argument("--planner", choices=PLANNERS, default="prada", help="the planner")
    p.add_argument("--horizon", type=horizon, default=None,
                   help="planning horizon (default: PRADA and UCT 4, SST 2)")
    p.add_argument("--samples", type=planner_samples, default=None,
                   help="PRADA samples, UCT episodes or SST branching (default 500, 2000, 3)")
    p.add_argument("--discount", type=discount, default=DEFAULT_DISCOUNT,
                   help="reward discount per step, in (0, 1]")
    p.add_argument("--threshold", type=non_negative_float, default=DEFAULT_THRESHOLD,
                   help="act only when a plan's value beats doing nothing by more than this "
                        "(libPRADA's demos: 0.05)")
    p.add_argument("--noise-softener", type=probability, default=0.0,
                   help="PRADA: spread each noise outcome over the changeable atoms with "
                        "this weight (0: noise changes nothing)")
    p.add_argument("--focus", type=probability, default=DEFAULT_FOCUS,
                   help="PRADA: the share of samples that draw only actions that can still "
                        "matter to the reward (0: the paper's proposal; default %(default)s)")
    p.add_argument("--reach", type=non_negative_int, default=DEFAULT_REACH,
                   help="PRADA: when no plan of the horizon's length earns more than doing "
                        "nothing, double the horizon up to this (0: never; the paper's PRADA)")
    p.add_argument("--seed", type=random_seed, default=0, help="random seed")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--from", dest="source", choices=("nid", "libprada"), default="nid",
                   help="file format of rules, state and goal")
    p.add_argument("--symbols", type=existing_file,
                   help="libPRADA symbols file (with --from libprada)")


def build_parser() -> argparse.ArgumentParser:
    parser = Parser(prog="python -m prada",
                    description="Planning with noisy indeterministic deictic rules: PRADA, "
                                "A-PRADA, UCT, SST.")
    sub = parser.add_subparsers(dest="verb", required=True, metavar="VERB")
    p = sub.add_parser("plan", help="plan from a state towards a goal")
    _common(p)
    p.set_defaults(run=cmd_plan)
    p = sub.add_parser("run", help="closed-loop episodes in a rule-set world")
    _common(p)
    p.add_argument("--world-rules", metavar="W", type=existing_file,
                   help="rules of the true world (default: R)")
    p.add_argument("--episodes", type=positive_int, default=10, help="episodes")
    p.add_argument("--max-steps", type=positive_int, default=20, help="actions per episode")
    p.set_defaults(run=cmd_run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    return run_command(build_parser(), argv)
