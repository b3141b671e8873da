"""Speed of the rule learner: learning time for 1000 and 3000 random-action
transitions of the evaluation domains (targets: at most 30 s and 3 minutes), the same search
without shared work as the baseline, and the peers' learners on the same data in the same
run, when built (``python -m benchmarks.peers build``).

The baseline (``incremental=False``) runs the very same greedy search but resolves every
candidate's references and learns every candidate's outcomes afresh, as a direct
implementation of Pasula et al.'s search would; it is timed on its first ``--baseline-steps``
steps, next to the learner's time for the same steps, and both must return the same rules.

Peers (``--peer-domains`` x ``--peer-sizes``, each call in its own process, killed after
``--peer-timeout`` seconds; after a timeout the peer skips the domain's larger sizes):

* libPRADA 1.2's learner (Pasula et al.'s, C++) with its learn demo's settings (penalty 0.5,
  p_min 1e-10 and 1e-11, seed 12345), on the transitions written in libPRADA's files; its
  rules are read back and scored by our semantics (which read libPRADA's rules as libPRADA
  does);
* ndr (tomsilver/ndr, Python) with its defaults, on what it can represent (states as positive
  atoms, derived predicates included, no functions; see ``benchmarks/peers/ndr_calls.py``),
  scored in its own semantics with the same p_min;
* ours with its defaults (penalty 0.5, the leave-one-out criterion).

Held-out: 1000 transitions drawn apart (seed 0 of the data). A learner that gives a held-out
transition probability 0 (a rule whose noise probability is 0) has log likelihood -inf;
beside the count of such transitions, the mean log likelihood over the held-out transitions
to which every learner of the row gives a positive probability (the common support).

    python -m benchmarks.bench_learner [--domains robot4,tableset,robot4-20,tableset-20]
        [--sizes 1000,3000] [--baseline-steps 3] [--seed 0]
        [--peer-domains robot4,tableset] [--peer-sizes 50,100,300] [--peer-timeout 600]
        [--quick] [--out DIR]
"""

from __future__ import annotations

import math
import sys
import tempfile
from pathlib import Path

import numpy as np

from cliargs import int_list, non_negative_int, positive_float
from nidrules.evaluation import domain, domain_list, sample_transitions
from nidrules.learning import learn_rules

from .harness import BenchmarkParser, BenchmarkRun
from .peers import libprada_calls, libprada_harness, ndr_calls, ndr_python, not_built

TARGETS = {1000: 30.0, 3000: 180.0}  # seconds
P_MIN, P_MIN_DEFAULT = 1e-10, 1e-11  # the learners' (ours, libPRADA's demo) p_min
HELD_OUT = 1000


def logliks(rules, transitions) -> list[float | None]:
    """log P(s' | s, a) per transition by our semantics (None for probability 0)."""
    out = []
    for t in transitions:
        p = rules.likelihood(t.state, t.action, t.next_state, P_MIN, P_MIN_DEFAULT)
        out.append(math.log(p) if p > 0 else None)
    return out


def score(values: list[float | None], support: list[int]) -> dict:
    """Zero-probability count, the mean over all (-inf with a zero) and over ``support``."""
    zero = sum(v is None for v in values)
    return {"zero": zero,
            "loglik": -math.inf if zero else float(np.mean(values)),
            "loglik_common": float(np.mean([values[i] for i in support])) if support else
            math.nan}


def speed_rows(args) -> list[dict]:
    """Our learner's time per domain and size, and on the smallest size the baseline's."""
    rows = []
    print(f"{'domain':12s} {'N':>5s} {'seconds':>8s} {'target':>7s} {'rules':>5s} "
          f"{'rule sets':>9s} {'per s':>7s}   first steps: learner / baseline")
    for name in args.domains:
        dom = domain(name)
        for n in args.sizes:
            data = sample_transitions(dom, n, np.random.default_rng([args.seed, 1]))
            full = learn_rules(data, dom.rules.signature)
            target = TARGETS.get(n)
            verdict = "" if target is None else (f"{target:5.0f} s " +
                                                 ("met" if full.seconds <= target else "MISSED"))
            line = (f"{name:12s} {n:5d} {full.seconds:8.1f} {verdict:>11s} {len(full.rules):5d} "
                    f"{full.candidates_scored:9d} {full.candidates_scored / full.seconds:7.0f}")
            row = {"domain": name, "n": n, "seconds": full.seconds, "target": target,
                   "rules": len(full.rules), "rule_sets": full.candidates_scored}
            if args.baseline_steps and n == min(args.sizes):
                k = args.baseline_steps
                fast = learn_rules(data, dom.rules.signature, max_steps=k)
                naive = learn_rules(data, dom.rules.signature, max_steps=k, incremental=False)
                line += (f"   {k} steps: {fast.seconds:.1f} s / {naive.seconds:.1f} s = "
                         f"{naive.seconds / fast.seconds:.1f}x, same rules: "
                         f"{fast.rules == naive.rules}")
                row["baseline"] = {"steps": k, "seconds": fast.seconds,
                                   "baseline_seconds": naive.seconds,
                                   "ratio": naive.seconds / fast.seconds,
                                   "same_rules": fast.rules == naive.rules}
            rows.append(row)
            print(line, flush=True)
    return rows


def peer_results(name: str, n: int, seed: int, harness, ndr, skip: set, timeout: float) -> list:
    """(learner, status, seconds, rules, held-out log likelihoods) of each learner."""
    dom = domain(name)
    train = sample_transitions(dom, n, np.random.default_rng([seed, 1]))
    test = sample_transitions(dom, HELD_OUT, np.random.default_rng([seed, 0]))
    sig = dom.rules.signature
    ours = learn_rules(train, sig)
    out = [("ours", "ok", ours.seconds, len(ours.rules), logliks(ours.rules, test))]
    out.append(("true rules", "ok", 0.0, len(dom.rules), logliks(dom.rules, test)))
    with tempfile.TemporaryDirectory(prefix="peers-learn-") as tmp:
        if harness is not None and ("libPRADA", name) not in skip:
            call, rules = libprada_calls.learn(harness, Path(tmp) / "libprada", sig, train,
                                               timeout)
            if rules is not None:
                line = call.lines_of("learn")
                seconds = line[0]["seconds"] if line else call.seconds
                out.append(("libPRADA", "ok", seconds, len(rules), logliks(rules, test)))
            else:
                out.append(("libPRADA", call.reason(), call.seconds, None, None))
                if call.status == "timeout":
                    skip.add(("libPRADA", name))
        if ndr is not None and ("ndr", name) not in skip:
            folder = Path(tmp) / "ndr"
            call = ndr_calls.learn_and_score(*ndr, folder, sig, train, test, timeout,
                                             p_min=P_MIN, p_min_default=P_MIN_DEFAULT)
            line = call.lines_of("ndr")
            if call.ok and line:
                out.append(("ndr", "ok", line[0]["seconds"], int(line[0]["rules"]),
                            ndr_calls.logliks(folder)))
            else:
                out.append(("ndr", call.reason() if not call.ok else "no result line",
                            call.seconds, None, None))
                if call.status == "timeout":
                    skip.add(("ndr", name))
    return out


def peer_rows(args, harness, ndr) -> list[dict]:
    print(f"\nthe peers' learners on the same data ({HELD_OUT} held-out transitions; "
          f"log likelihood per transition, p_min {P_MIN:g}, {P_MIN_DEFAULT:g} for default "
          f"rules):")
    print(f"{'domain':12s} {'N':>5s} {'learner':10s} {'seconds':>8s} {'rules':>5s} "
          f"{'held-out LL':>11s} {'p=0':>5s} {'LL on common support':>21s}")
    skip: set = set()
    rows = []
    for name in args.peer_domains:
        for n in args.peer_sizes:
            results = peer_results(name, n, args.seed, harness, ndr, skip, args.peer_timeout)
            scored = [r for r in results if r[4] is not None]
            support = [i for i in range(HELD_OUT) if all(r[4][i] is not None for r in scored)]
            for learner, status, seconds, n_rules, values in results:
                row = {"domain": name, "n": n, "learner": learner, "status": status,
                       "seconds": seconds, "rules": n_rules}
                line = f"{name:12s} {n:5d} {learner:10s} "
                if values is None:
                    line += f"{seconds:8.1f} {'':>5s} {status}"
                else:
                    row.update(score(values, support))
                    line += (f"{seconds:8.1f} {n_rules:5d} {row['loglik']:11.3f} "
                             f"{row['zero']:5d} {row['loglik_common']:11.3f} "
                             f"({len(support)} of {HELD_OUT})")
                rows.append(row)
                print(line, flush=True)
    return rows


def domains_or_none(text: str) -> list[str]:
    """Comma-separated domains (as ``nidrules.cli.domain_list`` reads them), or none."""
    return domain_list(text) if text.strip(", ") else []


def main(argv=None) -> int:
    parser = BenchmarkParser("bench_learner", __doc__, seed=True)
    parser.add_argument("--domains", default="robot4,tableset,robot4-20,tableset-20",
                        type=domains_or_none,
                        help="comma-separated evaluation domains (none: skip the speed rows)")
    parser.add_argument("--sizes", type=int_list, default="1000,3000",
                        help="training transitions")
    parser.add_argument("--baseline-steps", type=non_negative_int, default=3,
                        help="search steps the baseline is timed on (0: none)")
    parser.add_argument("--peer-domains", default="robot4,tableset",
                        type=domains_or_none,
                        help="domains the peers learn (none: no peers)")
    parser.add_argument("--peer-sizes", type=int_list, default="50,100,300",
                        help="training transitions for the peers' comparison")
    parser.add_argument("--peer-timeout", type=positive_float, default=600.0,
                        help="seconds before a peer's learning call is killed")
    parser.quick(domains="robot4", sizes="200", baseline_steps="1", peer_domains="robot4",
                 peer_sizes="50")
    return parser.run(argv, run_benchmark)


def run_benchmark(run: BenchmarkRun) -> None:
    """What the benchmark measures, on the run of the options ``main`` parsed."""
    args = run.args
    for name in args.domains + args.peer_domains:
        domain(name)  # an unknown domain is an error before any work
    figures = {"targets": TARGETS, "speed": speed_rows(args) if args.domains else []}
    if args.peer_domains:
        harness, ndr = libprada_harness(), ndr_python()
        if harness is None:
            print(not_built("libPRADA"))
        if ndr is None:
            print(not_built("ndr"))
        figures["peers"] = peer_rows(args, harness, ndr)
        figures["peers_built"] = {"libPRADA": harness is not None, "ndr": ndr is not None}
    run.finish(figures)


if __name__ == "__main__":
    sys.exit(main())
