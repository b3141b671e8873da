"""PRADA at scale (issue 15): seconds per call (horizon 4, 500 samples, the median of five
calls after a first that grounds) against the number of objects, with the fitted growth
exponent, in two domains:

* ``robot``: the repository's robot-manipulation domain (`nidrules/examples/robot.nid`), goal
  on(c1, c2) (the start states of `bench_prada`);
* ``tower``: a libPRADA-style domain with a transitive closure, a count and a sum, rewarding
  the maximisation of sum_height() ("build a high tower", libPRADA's maximize-function reward),
  from all blocks on the table.

Side by side with libPRADA 1.2 (C++) as issue 15 quotes it, measured on this machine with the
same robot-domain files, horizon 4, 500 samples (median seconds per call): 10 objects 0.196 s,
20 objects 2.54 s, 30 objects 7.31 s (target here: at least 3x faster, <= 2.4 s at 30). On its
own demo domain libPRADA took 0.158, 1.82 and 5.78 s; those files are not in this repository,
so the tower rows quote them for scale only (a similar domain, not the same files). Also in
the same run, the same planner without constant static atoms (every ground rule built, as
before): the ratio, and whether both choose the same action.

    python -m benchmarks.bench_prada_scale [--sizes 6,10,15,20,30,40,50] [--calls 5]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from nidrules import load, parse_document, parse_goal_text
from nidrules.examples import example_path
from prada import PRADA, Frontier, GroundModel
from prada.rewards import reward_for

from .bench_prada import make_reward, start_state

LIBPRADA_ROBOT = {10: 0.196, 20: 2.54, 30: 7.31}  # issue 15, libPRADA 1.2 on this machine
# issue 15, libPRADA 1.2 on its own demo domain (files not in this repository): for scale only
LIBPRADA_DEMO = {10: 0.158, 20: 1.82, 30: 5.78}
TOWER = example_path("tower.nid").read_text()


def robot_problem(n: int):
    rules = load(example_path("robot.nid")).rules
    state = start_state(n, np.random.default_rng(0))
    return rules, state, make_reward("tower2", state, rules)


def tower_problem(n: int):
    blocks = [f"b{i + 1}" for i in range(n - 1)]
    facts = ", ".join(["table(t)"] + [f"block({b}), on({b}, t)" for b in blocks])
    doc = parse_document(TOWER + f"objects: t, {', '.join(blocks)}\nstate: {facts}\n")
    goal = parse_goal_text("maximize: sum_height()", doc.rules.signature)
    return doc.rules, doc.states[0], reward_for(goal, 0.95)


class UnprunedPRADA(PRADA):
    """PRADA grounding every rule over every assignment (no constant static atoms)."""

    def grounded(self, start, reward):
        key = "unpruned"
        if key not in self._models:
            objects = start.sorted_objects()
            model = GroundModel(self.rules, objects, dict(start.functions))
            reward.prepare(model)
            self._models[key] = (model, Frontier(model, self.noise_softener))
        return self._models[key]


def seconds_per_call(planner, state, reward, calls: int) -> tuple[float, str]:
    planner.plan(state, reward, np.random.default_rng(0))  # grounds
    times, action = [], None
    for s in range(calls):
        start = time.perf_counter()
        plan = planner.plan(state, reward, np.random.default_rng(s + 1))
        times.append(time.perf_counter() - start)
        action = action or str(plan.action)
    return float(np.median(times)), action


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="6,10,15,20,30,40,50")
    parser.add_argument("--calls", type=int, default=5)
    parser.add_argument("--unpruned-up-to", type=int, default=30,
                        help="largest size at which the unpruned planner is timed too")
    args = parser.parse_args(argv)
    sizes = [int(s) for s in args.sizes.split(",")]
    for name, problem in (("robot", robot_problem), ("tower", tower_problem)):
        quoted = LIBPRADA_ROBOT if name == "robot" else LIBPRADA_DEMO
        print(f"{name} domain: objects, seconds per call, first action, "
              + ("libPRADA 1.2 on the same files (quoted) and its ratio" if name == "robot"
                 else "libPRADA 1.2 on its demo domain (quoted, other files: for scale)")
              + ", unpruned seconds, same action")
        ns, ts = [], []
        for n in sizes:
            rules, state, reward = problem(n)
            t, action = seconds_per_call(PRADA(rules, 4, 500), state, reward, args.calls)
            ns.append(n)
            ts.append(t)
            line = f"  {n:3d}  {t:8.3f} s  {action:14s}"
            if n in quoted:
                line += f"  libPRADA {quoted[n]:6.3f} s: {quoted[n] / t:5.1f}x"
            if n <= args.unpruned_up_to:
                u, u_action = seconds_per_call(UnprunedPRADA(rules, 4, 500), state, reward,
                                               max(1, args.calls // 2))
                line += f"  unpruned {u:7.3f} s ({u / t:5.1f}x the time), same action: " \
                        f"{u_action == action}"
            print(line, flush=True)
        slope = np.polyfit(np.log(ns), np.log(ts), 1)[0]
        print(f"  growth: seconds ~ objects^{slope:.2f} (least squares on log-log)")


if __name__ == "__main__":
    main()
