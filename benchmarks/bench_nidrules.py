"""Speed of the NID semantics on a 10-object robot-manipulation domain.

Likelihood evaluations P(s'|s,a) per second and successor samples per second, for fresh states
(derived predicates computed first) and for states seen before (their derived atoms cached, as
in the learner). The like-for-like comparison is fresh states against the reference
(``nidrules.reference``, a direct reading of the semantics that also derives everything per
call), measured in the same run on the same transitions; the cached rows are compared with
the fresh ones, i.e. they show what the cache buys, not a speed-up over the reference.
Target: at least 50,000 likelihood evaluations per second.

    python -m benchmarks.bench_nidrules [--transitions N] [--seed 0] [--quick] [--out DIR]
"""

from __future__ import annotations

import sys

import numpy as np

from cliargs import positive_int
from nidrules import (
    Action,
    Atom,
    Declaration,
    Literal,
    Outcome,
    Rule,
    RuleSet,
    Signature,
    State,
    load,
    parse_state,
    reference,
    sample_trajectory,
)
from nidrules.examples import example_path

from .harness import BenchmarkParser, BenchmarkRun, calls_per_second

TARGET = 50_000  # likelihood evaluations per second
TEN_OBJECTS = """
objects: t, c1, c2, c3, c4, c5, c6, b1, b2, b3
state: table(t), cube(c1), cube(c2), cube(c3), cube(c4), cube(c5), cube(c6),
       ball(b1), ball(b2), ball(b3),
       on(c1, c2), on(c2, c3), on(c3, t), on(c4, t), on(c5, c4), on(c6, t),
       on(b1, t), on(b2, c6), on(b3, t),
       size(c1) = 1, size(c2) = 2, size(c3) = 3, size(c4) = 1, size(c5) = 2, size(c6) = 1,
       size(b1) = 1, size(b2) = 2, size(b3) = 1
"""


def fresh(state: State) -> State:
    """An equal state without cached derived atoms."""
    return State(state.atoms, state.functions, state.objects)


def main(argv=None) -> int:
    parser = BenchmarkParser("bench_nidrules", __doc__, seed=True)
    parser.add_argument("--transitions", type=positive_int, default=2000,
                        help="sampled transitions, the same for every rate")
    parser.quick(transitions="200")
    return parser.run(argv, run_benchmark)


def run_benchmark(run: BenchmarkRun) -> None:
    """What the benchmark measures, on the run of the options ``main`` parsed."""
    args = run.args

    rules = load(example_path("robot.nid")).rules
    start = parse_state(TEN_OBJECTS, signature=rules.signature)
    rng = np.random.default_rng(args.seed)
    traj = sample_trajectory(rules, start, args.transitions, rng)
    transitions = list(traj.transitions())

    def fast(t):
        return rules.likelihood(t.state, t.action, t.next_state)

    def fast_cold(t):
        return rules.likelihood(fresh(t.state), t.action, t.next_state)

    def naive(t):
        return reference.likelihood(rules, t.state, t.action, t.next_state)

    sample_rng = np.random.default_rng(1)

    def sample(t):
        return rules.sample(t.state, t.action, sample_rng)

    def sample_cold(t):
        return rules.sample(fresh(t.state), t.action, sample_rng)

    reference_rate = calls_per_second(naive, transitions)  # the transitions of every rate
    fresh_rate = calls_per_second(fast_cold, transitions)
    cached_rate = calls_per_second(fast, transitions)
    sample_fresh = calls_per_second(sample_cold, transitions)
    sample_cached = calls_per_second(sample, transitions)
    print(f"10-object robot domain, {len(rules)} rules, {len(transitions)} transitions")
    print(f"{'measure':40s} {'per second':>12s}")
    for name, rate, note in [
            ("likelihood, the reference", reference_rate, ""),
            ("likelihood, fresh states", fresh_rate,
             f"{fresh_rate / reference_rate:.1f}x the reference (like for like)"),
            ("likelihood, states seen before", cached_rate,
             f"{cached_rate / fresh_rate:.1f}x fresh states (the cache)"),
            ("successor samples, fresh states", sample_fresh, ""),
            ("successor samples, states seen before", sample_cached,
             f"{sample_cached / sample_fresh:.1f}x fresh states")]:
        print(f"{name:40s} {rate:12,.0f}  {note}")
    # 200 rules of another action must not slow the likelihood down (rules are indexed by action)
    objects = sorted(start.objects)
    spin = tuple(Rule(Action("spin", ("X",)),
                      (Literal(Atom("on", ("X", objects[k % len(objects)]))),
                       Literal(Atom("cube", ("X",)), k % 2 == 0)), (Outcome(1.0),))
                 for k in range(200))
    signature = Signature(dict(rules.signature.declarations,
                               spin=Declaration("spin", 1, "action")), rules.signature.derived)
    crowded = RuleSet(rules.rules + spin, rules.default, signature)
    crowded_rate = calls_per_second(
        lambda t: crowded.likelihood(t.state, t.action, t.next_state), transitions)
    print(f"{'likelihood, +200 rules of another action':40s} {crowded_rate:12,.0f} "
          f"  {crowded_rate / cached_rate:.2f}x of the plain rule set")
    print(f"target: >= 50,000 likelihood evaluations/s: fresh states "
          f"{'met' if fresh_rate >= TARGET else 'NOT met'} ({fresh_rate:,.0f}/s), states seen "
          f"before {'met' if cached_rate >= TARGET else 'NOT met'} ({cached_rate:,.0f}/s)")
    run.finish({"rules": len(rules), "transitions": len(transitions), "target": TARGET,
                "per_second": {"likelihood_reference": reference_rate,
                               "likelihood_fresh": fresh_rate, "likelihood_cached": cached_rate,
                               "samples_fresh": sample_fresh, "samples_cached": sample_cached,
                               "likelihood_crowded": crowded_rate},
                "ratios": {"fresh_over_reference": fresh_rate / reference_rate,
                           "cached_over_fresh": cached_rate / fresh_rate,
                           "samples_cached_over_fresh": sample_cached / sample_fresh,
                           "crowded_over_cached": crowded_rate / cached_rate}})


if __name__ == "__main__":
    sys.exit(main())
