"""Speed of the rule learner (issue 12): learning time for 1000 and 3000 random-action
transitions of the evaluation domains (targets: at most 30 s and 3 minutes), and the same
search without shared work as the baseline, measured in the same run.

The baseline (``incremental=False``) runs the very same greedy search but resolves every
candidate's references and learns every candidate's outcomes afresh, as a direct
implementation of Pasula et al.'s search would; it is timed on its first ``--baseline-steps``
steps, next to the learner's time for the same steps, and both must return the same rules.

    python -m benchmarks.bench_learner [--domains robot4,tableset,robot4-20,tableset-20]
        [--sizes 1000,3000] [--baseline-steps 3] [--seed 0]
"""

from __future__ import annotations

import argparse

import numpy as np

from nidrules.cliargs import int_list, non_negative_int, random_seed
from nidrules.evaluation import domain, sample_transitions
from nidrules.learner import learn_rules

TARGETS = {1000: 30.0, 3000: 180.0}  # seconds, issue 12


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--domains", default="robot4,tableset,robot4-20,tableset-20",
                        help="comma-separated evaluation domains")
    parser.add_argument("--sizes", type=int_list, default="1000,3000",
                        help="training transitions")
    parser.add_argument("--baseline-steps", type=non_negative_int, default=3,
                        help="search steps the baseline is timed on (0: none)")
    parser.add_argument("--seed", type=random_seed, default=0, help="random seed of the data")
    args = parser.parse_args(argv)
    print(f"{'domain':12s} {'N':>5s} {'seconds':>8s} {'target':>7s} {'rules':>5s} "
          f"{'rule sets':>9s} {'per s':>7s}   first steps: learner / baseline")
    for name in args.domains.split(","):
        dom = domain(name)
        for n in args.sizes:
            data = sample_transitions(dom, n, np.random.default_rng([args.seed, 1]))
            full = learn_rules(data, dom.rules.signature)
            target = TARGETS.get(n)
            verdict = "" if target is None else (f"{target:5.0f} s " +
                                                 ("met" if full.seconds <= target else "MISSED"))
            line = (f"{name:12s} {n:5d} {full.seconds:8.1f} {verdict:>11s} {len(full.rules):5d} "
                    f"{full.candidates_scored:9d} {full.candidates_scored / full.seconds:7.0f}")
            if args.baseline_steps and n == min(args.sizes):
                k = args.baseline_steps
                fast = learn_rules(data, dom.rules.signature, max_steps=k)
                naive = learn_rules(data, dom.rules.signature, max_steps=k, incremental=False)
                line += (f"   {k} steps: {fast.seconds:.1f} s / {naive.seconds:.1f} s = "
                         f"{naive.seconds / fast.seconds:.1f}x, same rules: "
                         f"{fast.rules == naive.rules}")
            print(line, flush=True)


if __name__ == "__main__":
    main()
