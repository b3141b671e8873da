"""PRADA, A-PRADA, UCT and SST on the desktop robot-manipulation domain.

Problems with 6, 10 and 14 objects (cubes and balls; the first cubes in random stacks of two)
and three goals: a tower of two cubes, a tower of three, and clearing the table of balls
(every ball onto a cube; a sum reward); every seed draws a start state and the world's
outcomes. Reports success rate, mean steps to the goal and planning time per action
per planner at the libPRADA demo's settings (PRADA/A-PRADA horizon 4, 500 samples; UCT horizon
4, 2000 episodes, c = 1; SST horizon 2, branching 3; gamma = 0.95), and times one PRADA call
with 500 samples and horizon 4 on the 10-object problem (target: under 0.5 s).

    python -m benchmarks.bench_prada [--seeds 20] [--slow-seeds N] [--sizes 6,10,14]
        [--planners prada,aprada,uct,sst] [--max-steps 20] [--jobs 2] [--quick] [--out DIR]

``--out DIR`` keeps every episode in the record (``figures.episodes``).
"""

from __future__ import annotations

import sys

import numpy as np
from joblib import Parallel, delayed

from cliargs import int_list, jobs, name_list, positive_int
from nidrules import Atom, Literal, State, load, parse_goal_text
from nidrules.examples import example_path
from prada import GoalReward, Reward, RuleSetWorld, SumReward, make_planner, run_episode

from .harness import BenchmarkParser, BenchmarkRun, time_calls

GOALS = {"tower2": "on(c1, c2)", "tower3": "on(c1, c2), on(c2, c3)", "clear": None}
PLANNERS = ("prada", "aprada", "uct", "sst")


def make_reward(goal: str, state: State, rules) -> Reward:
    """A tower goal, or "clear": every ball off the table and out of the hand, rewarded per
    literal (a sum over objects)."""
    if GOALS[goal] is not None:
        return GoalReward(parse_goal_text(GOALS[goal], rules.signature), 0.95)
    balls = [a.args[0] for a in state.atoms if a.predicate == "ball"]
    items = [Literal(Atom(p, args), False) for b in sorted(balls)
             for p, args in (("on", (b, "t")), ("inhand", (b,)))]
    return SumReward(tuple(items), 0.95)


def start_state(n_objects: int, rng: np.random.Generator) -> State:
    """A table t, cubes c1.. and balls b1.. (two thirds cubes); some cubes on other cubes."""
    n_cubes = max(3, (2 * (n_objects - 1)) // 3)
    cubes = [f"c{i + 1}" for i in range(n_cubes)]
    balls = [f"b{i + 1}" for i in range(n_objects - 1 - n_cubes)]
    atoms = [Atom("table", ("t",))] + [Atom("cube", (c,)) for c in cubes]
    atoms += [Atom("ball", (b,)) for b in balls]
    order = list(rng.permutation(cubes))
    below: dict[str, str] = {}
    while len(order) >= 2 and rng.random() < 0.5:
        top, bottom = order.pop(), order.pop()
        below[top] = bottom
        atoms.append(Atom("on", (top, bottom)))
    for obj in cubes + balls:
        if obj not in below:
            atoms.append(Atom("on", (obj, "t")))
    return State(atoms, {Atom("size", (o,)): 1.0 for o in cubes + balls},
                 ["t", *cubes, *balls])


def episode(rules, planner_name: str, n: int, goal: str, seed: int, max_steps: int) -> dict:
    rng = np.random.default_rng([seed, n])
    state = start_state(n, rng)
    reward = make_reward(goal, state, rules)
    planner = make_planner(planner_name, rules)
    world = RuleSetWorld(rules, state, np.random.default_rng([seed, n, 1]))
    e = run_episode(planner, world, reward, rules.signature, max_steps,
                    np.random.default_rng([seed, n, 2]))
    return {"planner": planner_name, "objects": n, "goal": goal, "seed": seed,
            "success": e.success, "steps": e.steps,
            "seconds_per_plan": float(np.mean(e.plan_seconds)) if e.plan_seconds else 0.0}


def main(argv=None) -> int:
    parser = BenchmarkParser("bench_prada", __doc__)
    parser.add_argument("--seeds", type=positive_int, default=20, help="seeds per problem")
    parser.add_argument("--slow-seeds", type=positive_int, default=None,
                        help="seeds for UCT and SST (default: --seeds); they plan slowly")
    parser.add_argument("--sizes", type=int_list, default="6,10,14", help="objects")
    parser.add_argument("--planners", type=name_list(PLANNERS, "planners"),
                        default=",".join(PLANNERS))
    parser.add_argument("--max-steps", type=positive_int, default=20)
    parser.add_argument("--jobs", type=jobs, default=2, help="worker processes")
    parser.quick(seeds="2", slow_seeds="1", sizes="6", max_steps="10")
    return parser.run(argv, run_benchmark)


def run_benchmark(run: BenchmarkRun) -> None:
    """What the benchmark measures, on the run of the options ``main`` parsed."""
    args = run.args
    rules = load(example_path("robot.nid")).rules
    sizes, planners = args.sizes, args.planners

    state = start_state(10, np.random.default_rng(0))
    reward = GoalReward(parse_goal_text(GOALS["tower3"], rules.signature), 0.95)
    prada = make_planner("prada", rules)
    prada.plan(state, reward, np.random.default_rng(0))  # grounding, cached afterwards
    seeds = iter(range(5))  # each timed call with its own seed
    call = time_calls(lambda: prada.plan(state, reward, np.random.default_rng(next(seeds))), 5)
    print(f"one PRADA call, 500 samples, horizon 4, 10 objects: {call.median:.3f} s "
          f"(target < 0.5 s)")

    slow = args.slow_seeds if args.slow_seeds is not None else args.seeds
    problems = [(p, n, g, s) for p in planners for n in sizes for g in GOALS
                for s in range(slow if p in ("uct", "sst") else args.seeds)]
    rows = Parallel(n_jobs=args.jobs)(delayed(episode)(rules, p, n, g, s, args.max_steps)
                                      for p, n, g, s in problems)
    print(f"{'planner':8s} {'objects':>7s} {'goal':>7s} {'success':>8s} {'steps':>6s} "
          f"{'s/plan':>7s} {'seeds':>6s}")
    table = []
    for p in planners:
        for n in sizes:
            for g in GOALS:
                sel = [r for r in rows if (r["planner"], r["objects"], r["goal"]) == (p, n, g)]
                ok = [r for r in sel if r["success"]]
                steps = np.mean([r["steps"] for r in ok]) if ok else float("nan")
                seconds = np.mean([r["seconds_per_plan"] for r in sel])
                print(f"{p:8s} {n:7d} {g:>7s} {len(ok) / len(sel):8.2f} {steps:6.1f} "
                      f"{seconds:7.3f} {len(sel):6d}")
                table.append({"planner": p, "objects": n, "goal": g,
                              "success": len(ok) / len(sel), "steps": steps,
                              "seconds_per_plan": seconds, "seeds": len(sel)})
    run.finish({"prada_call": call.to_dict(), "table": table, "episodes": rows})


if __name__ == "__main__":
    sys.exit(main())
