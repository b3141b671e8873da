"""Speed of the rule learner (issue 6): 500 transitions of the 6-object robot domain.

Prints the learning time (target: within 60 s), the score and the candidate rule sets scored
per second, and compares the first steps against the naive variant that re-learns every rule's
outcomes for every candidate rule set, measured in the same run.

    python -m benchmarks.bench_learner [--transitions 500] [--naive-steps 8]
"""

from __future__ import annotations

import argparse

import numpy as np

from nidrules.evaluation import domain, sample_transitions
from nidrules.learner import learn_rules


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--transitions", type=int, default=500)
    parser.add_argument("--naive-steps", type=int, default=8)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    rules, start = domain("robot")
    data = sample_transitions(rules, start, args.transitions, np.random.default_rng(args.seed))
    full = learn_rules(data, rules.signature, seed=args.seed)
    print(f"{args.transitions} transitions, {len(start.objects)} objects: learned "
          f"{len(full.rules)} rules in {full.seconds:.1f} s (target <= 60 s), score "
          f"{full.score:.2f}, {full.candidates_scored} rule sets scored "
          f"({full.candidates_scored / full.seconds:.0f}/s)")
    fast = learn_rules(data, rules.signature, seed=args.seed, max_steps=args.naive_steps)
    naive = learn_rules(data, rules.signature, seed=args.seed, max_steps=args.naive_steps,
                        incremental=False)
    same = fast.rules == naive.rules
    print(f"first {args.naive_steps} steps: incremental {fast.seconds:.1f} s "
          f"({fast.candidates_scored / fast.seconds:.0f} rule sets/s), naive "
          f"{naive.seconds:.1f} s ({naive.candidates_scored / naive.seconds:.0f} rule sets/s): "
          f"{naive.seconds / fast.seconds:.1f}x; same rules: {same}")


if __name__ == "__main__":
    main()
