"""Speed of REX's exploration decisions (target: at most 0.2 s per decision with 10
objects), with baselines measured in the same run.

Per domain (10 objects): rules learned from ``--experience`` random-action transitions, then
``--steps`` REX decisions in the world of the true rules (no relearning while timed: the
learner's own time is reported apart, and per decision it is that time over K). Each
decision's wall time is recorded by its kind (direct, planned, wander).

Baselines, in the same run on the same states:

* the count function as the module docstring of ``prada.exploration`` defines it (after
  Lang et al. 2012), recounted for every
  decision by covering every experience again, against REX's partition counter, which
  covers each experience once (when it comes, or when the rules are relearned);
* a PRADA call planning for an ordinary goal (one atom, false in the state, that some rule
  can make true) with the same horizon and samples: the cost of a planning step of stage 3,
  against which planned exploration is measured. Planned exploration only runs when every
  action of the state is known and some rule is not, which may not happen in the timed
  steps; so its branch is also timed on every step as if every rule were unknown (the
  counts, then PRADA with the exploration reward on all rules' contexts): the worst case of
  a decision.

    python -m benchmarks.bench_explore [--domains robot4-10,tableset-10] [--steps 40]
        [--experience 200] [--rex-zeta 2] [--seed 0] [--quick] [--out DIR]
"""

from __future__ import annotations

import sys

import numpy as np

from cliargs import ConfigError, positive_float, positive_int
from nidrules import Atom, Goal, Literal, learn_rules
from nidrules.evaluation import domain, domain_list, sample_transitions
from nidrules.rollout import Decision, RuleSetWorld, rollout
from nidrules.rules import flip_one_atom
from prada import PRADA, GoalReward
from prada.exploration import (
    DECISIONS,
    Rex,
    RexSettings,
    UnknownContextReward,
    argument_context,
    surprising,
)

from .harness import BenchmarkParser, BenchmarkRun, Stopwatch

TARGET = 0.2  # seconds per decision with 10 objects


def naive_counts(rules, experience, state, actions, surprise_level: float) -> np.ndarray:
    """c(s, a) for each action by the definition: every experience covered again and its
    argument context computed again, the surprise test (:func:`surprising`) done again."""
    sig = rules.signature
    covering = [rules.covering(t.state, t.action).rule for t in experience]
    contexts = [argument_context(sig, t.state, t.action) for t in experience]

    def count(a):
        rule, mine = rules.covering(state, a).rule, argument_context(sig, state, a)
        same = [r is rule and (not r.is_default or t.action.name == a.name)
                for r, t in zip(covering, experience, strict=True)]
        here = [s and x == mine for s, x in zip(same, contexts, strict=True)]
        changes = sum(s and t.next_state != t.state
                      for s, t in zip(same, experience, strict=True))
        surprised = rule.is_default and surprising(changes, sum(same), rules.default.noise,
                                                   surprise_level)
        return sum(same) if rule.is_default and not surprised else sum(here)
    return np.array([count(a) for a in actions], dtype=float)


def goal_for(rules, state, rng) -> GoalReward:
    """A one-atom goal, false in ``state``, of a predicate that some rule makes true."""
    made_true = sorted({c.atom.predicate for r in rules.rules for o in r.outcomes
                        for c in o.changes if c.positive})
    if not made_true:  # rules learned from too little experience: nothing to plan for
        raise ConfigError("the rules learned from the random transitions make no atom true, so "
                          "the PRADA baseline has no goal; give more --experience")
    objects = state.sorted_objects()
    for _ in range(1000):
        p = made_true[int(rng.integers(len(made_true)))]
        arity = rules.signature.symbol(p).arity
        atom = Atom(p, tuple(objects[i] for i in rng.permutation(len(objects))[:arity]))
        if atom not in state.atoms:
            return GoalReward(Goal((Literal(atom),)))
    raise ValueError("no goal atom found")


class TimedRex:
    """REX's decisions timed by kind (an explorer of :func:`nidrules.rollout.rollout`), and
    after each decision, on its state, the baselines: both count functions (which must
    agree), PRADA for a goal, and the planned branch with every rule unknown. The baselines
    draw from the rollout's generator between a decision and its outcome."""

    def __init__(self, rex: Rex) -> None:
        self.rex = rex
        self.times: dict[str, list[float]] = {k: [] for k in DECISIONS if k != "random"}
        self.count_fast: list[float] = []
        self.count_naive: list[float] = []
        self.prada_goal: list[float] = []
        self.branch: list[float] = []
        self.every_rule = UnknownContextReward(rex.rules, tuple(range(len(rex.rules))))
        self.prada = PRADA(rex.rules, rex.settings.horizon, rex.settings.samples)

    def choose(self, state, actions, rng) -> Decision:
        rex = self.rex
        with Stopwatch() as watch:
            decision = rex.choose(state, actions, rng)
        self.times[decision.kind].append(watch.seconds)
        with Stopwatch() as watch:
            fast = rex.counts.counts(state, actions)
        self.count_fast.append(watch.seconds)
        with Stopwatch() as watch:
            slow = naive_counts(rex.rules, rex.experience, state, actions,
                                rex.settings.surprise_level)
        self.count_naive.append(watch.seconds)
        if not np.array_equal(fast, slow):
            raise RuntimeError(f"the two count functions disagree in {state}: {fast} vs {slow}")
        reward = goal_for(rex.rules, state, rng)
        with Stopwatch() as watch:
            self.prada.plan(state, reward, rng)
        self.prada_goal.append(watch.seconds)
        with Stopwatch() as watch:
            rex.counts.counts(state, actions)
            rex.planner.plan(state, self.every_rule, rng)
        self.branch.append(watch.seconds)
        return decision

    def observe(self, transition) -> None:
        self.rex.observe(transition)


def bench(spec: str, steps: int, experience: int, seed: int, settings: RexSettings) -> dict:
    dom = domain(spec)
    rng = np.random.default_rng(seed)
    seen = sample_transitions(dom, experience, rng)
    with Stopwatch() as watch:
        rex = Rex(dom.rules.signature, lambda ts: learn_rules(ts, dom.rules.signature).rules,
                  settings, seen)
    learn_seconds = watch.seconds
    rex.learn = lambda ts: rex.rules  # no relearning while the decisions are timed
    timed = TimedRex(rex)
    world = RuleSetWorld(dom.rules, dom.starts[0], rng, flip_one_atom)
    for _ in rollout(world, timed, steps, rng):
        pass
    every = [x for v in timed.times.values() for x in v]
    planned, direct = timed.times["planned"], timed.times["direct"]
    return {"domain": spec, "objects": len(world.state.objects),
            "actions": len(world.actions()), "rules": len(rex.rules),
            "decisions": {k: len(v) for k, v in timed.times.items()},
            "mean": float(np.mean(every)), "max": float(np.max(every)),
            "planned_mean": float(np.mean(planned)) if planned else None,
            "direct_mean": float(np.mean(direct)) if direct else None,
            "counts": float(np.mean(timed.count_fast)),
            "naive_counts": float(np.mean(timed.count_naive)),
            "prada_goal": float(np.mean(timed.prada_goal)),
            "branch": float(np.mean(timed.branch)), "branch_max": float(np.max(timed.branch)),
            "learn_per_decision": learn_seconds / settings.relearn_every}


def main(argv=None) -> int:
    p = BenchmarkParser("bench_explore", __doc__, seed=True)
    p.add_argument("--domains", type=domain_list, default="robot4-10,tableset-10")
    p.add_argument("--steps", type=positive_int, default=40, help="timed decisions per domain")
    p.add_argument("--experience", type=positive_int, default=200,
                   help="random-action transitions the rules are learned from")
    p.add_argument("--rex-zeta", type=positive_float, default=RexSettings().zeta,
                   help="REX's known-ness threshold")
    p.quick(domains="robot4-10", steps="5", experience="100")
    return p.run(argv, run_benchmark)


def run_benchmark(run: BenchmarkRun) -> None:
    """What the benchmark measures, on the run of the options ``main`` parsed."""
    args = run.args
    for spec in args.domains:
        domain(spec)  # a rule file that cannot be used is refused before any work
    settings = RexSettings(zeta=args.rex_zeta)
    print(f"REX decisions (zeta {settings.zeta:g}, PRADA horizon {settings.horizon}, "
          f"{settings.samples} samples), {args.steps} per domain after {args.experience} "
          f"random transitions; target: mean <= {TARGET} s per decision")
    results = []
    for spec in args.domains:
        r = bench(spec, args.steps, args.experience, args.seed, settings)
        results.append(r)
        ok = "met" if r["mean"] <= TARGET else "missed"
        planned = (f"{r['planned_mean']:.3f} s" if r["planned_mean"] is not None else "none")
        worst = "met" if r["branch"] <= TARGET else "missed"
        print(f"  {r['domain']:12s} {r['objects']} objects, {r['actions']} actions, "
              f"{r['rules']} rules; decisions {r['decisions']}: mean {r['mean']:.3f} s "
              f"(max {r['max']:.3f} s; {ok}), planned {planned}; the planned branch with every "
              f"rule unknown {r['branch']:.3f} s (max {r['branch_max']:.3f} s; {worst}), "
              f"PRADA for a goal {r['prada_goal']:.3f} s (ratio "
              f"{r['branch'] / r['prada_goal']:.2f}); counts "
              f"{r['counts'] * 1e3:.2f} ms vs recounting {r['naive_counts'] * 1e3:.1f} ms "
              f"(x{r['naive_counts'] / r['counts']:.0f}); learning, per decision at K = "
              f"{RexSettings().relearn_every}: {r['learn_per_decision']:.3f} s")
    run.finish({"target_seconds": TARGET, "domains": results})


if __name__ == "__main__":
    sys.exit(main())
