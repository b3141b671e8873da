"""The global criterion (Eq. 5.3-5.4) without refitting, against refitting.

Learning ``on`` from one positive example with the global criterion: at every step both the
rank-one computation and the refitting one (refit the classifier for every candidate and both
labels, Newton's method warm-started from the current mode as the library's own update does,
then evaluate the reference points) score the same 1000 candidates with 500 reference points;
the loop follows the fast choice. Reports the time per query of each, the speed-up
(target >= 50x) and how often both choose the same query (target >= 90% of steps), and the
time per query of the local criterion (Eq. 5.5) on 10,000 candidates. A refined variant
(``GlobalEntropy(refine=k)``: the k best by the rank-one update scored again by refitting) is
measured too.

    python -m benchmarks.bench_grounding [--steps 30] [--candidates 1000] [--references 500]
        [--local-candidates 10000] [--refine 10] [--seed 0] [--quick] [--out DIR]
"""

from __future__ import annotations

import sys

import numpy as np

from cliargs import ConfigError, positive_int
from symground.experiments.curves import labelled_samples
from symground.grounding import GroundedSymbol, SymbolBelief, refit_expected_reference_entropy
from symground.strategies import GlobalEntropy, LocalEntropy

from .harness import BenchmarkParser, BenchmarkRun, Stopwatch, time_calls


def sklearn_refit_seconds(symbol: GroundedSymbol, candidates: np.ndarray,
                          references: np.ndarray, per_query: int) -> float:
    """Seconds per query of the same refits with scikit-learn's GaussianProcessClassifier
    (cold, its only start): timed on the first 50 candidates, scaled to ``per_query``."""
    from sklearn.gaussian_process import GaussianProcessClassifier

    Xs, ys = symbol.model.X, symbol.model.y.astype(int)
    sub = symbol.transform(candidates[:50])
    Rs = symbol.transform(references)
    with Stopwatch() as watch:
        for c in sub:
            for label in (0, 1):
                gpc = GaussianProcessClassifier(symbol.kernel, optimizer=None)
                gpc.fit(np.vstack([Xs, c]), np.append(ys, label)).predict_proba(Rs)
    return watch.seconds / len(sub) * per_query


def main(argv=None) -> int:
    parser = BenchmarkParser("bench_grounding", __doc__, seed=True)
    parser.add_argument("--steps", type=positive_int, default=30,
                        help="queries (the curves' default)")
    parser.add_argument("--candidates", type=positive_int, default=1000)
    parser.add_argument("--references", type=positive_int, default=500)
    parser.add_argument("--local-candidates", type=positive_int, default=10_000)
    parser.add_argument("--refine", type=positive_int, default=10,
                        help="candidates the refined variant scores exactly")
    parser.add_check(lambda args: (
        f"--steps {args.steps} needs more than {args.steps} --candidates (each query takes a "
        f"new one, after the first positive example), got {args.candidates}"
        if args.steps >= args.candidates else None))
    parser.quick(steps="3", candidates="200", references="100", local_candidates="1000")
    return parser.run(argv, run_benchmark)


def run_benchmark(run: BenchmarkRun) -> None:
    """What the benchmark measures, on the run of the options ``main`` parsed."""
    args = run.args
    n = args.candidates + args.references + args.local_candidates
    X, y = labelled_samples("on", n, args.seed, jobs=2)
    C, yc = X[:args.candidates], y[:args.candidates]
    R = X[args.candidates:args.candidates + args.references]
    L = X[args.candidates + args.references:]
    symbol = GroundedSymbol.for_pool("on", X)
    belief = SymbolBelief(symbol)
    positives = np.flatnonzero(yc == 1)
    if not len(positives):  # the run starts from one positive example
        raise ConfigError(f"none of the {args.candidates} candidates (--seed {args.seed}) is "
                          "a positive example of on, which the run starts from; give more "
                          "--candidates")
    first = int(positives[0])
    belief.update(C[first], 1)
    available = np.ones(len(C), dtype=bool)
    available[first] = False
    fast_t, refit_t, refine_t, same, top5, same_refined = [], [], [], 0, 0, 0
    refined = GlobalEntropy(R, refine=args.refine)
    for _ in range(args.steps):
        idx = np.flatnonzero(available)
        with Stopwatch() as watch:
            now = belief.reference_entropy(R)
            fast = now - belief.expected_reference_entropy(C[idx], R)
        fast_t.append(watch.seconds)
        with Stopwatch() as watch:
            refit = now - refit_expected_reference_entropy(symbol, C[idx], R)
        refit_t.append(watch.seconds)
        same += int(np.argmax(fast) == np.argmax(refit))
        top5 += int(np.argmax(refit) in np.argsort(fast)[-5:])
        with Stopwatch() as watch:
            refined_pick = int(np.argmax(refined.utilities(belief, C[idx], None)))
        refine_t.append(watch.seconds)
        same_refined += int(refined_pick == np.argmax(refit))
        pick = idx[int(np.argmax(fast))]
        available[pick] = False
        belief.update(C[pick], yc[pick])
    f, rt = np.sum(fast_t), np.sum(refit_t)
    print(f"global criterion, {args.candidates} candidates x {args.references} reference "
          f"points, {args.steps} queries from one positive example:")
    print(f"  rank-one update: {f / args.steps * 1e3:9.1f} ms per query "
          f"(first {fast_t[0] * 1e3:.1f}, last {fast_t[-1] * 1e3:.1f})")
    print(f"  warm refits:     {rt / args.steps * 1e3:9.1f} ms per query "
          f"(first {refit_t[0] * 1e3:.1f}, last {refit_t[-1] * 1e3:.1f})")
    print(f"  speed-up {rt / f:.0f}x over the run, {refit_t[-1] / fast_t[-1]:.0f}x at the last "
          f"query (target >= 50); same query in {same}/{args.steps} steps (target >= 90%); "
          f"the refits' choice among the rank-one's top 5 in {top5}/{args.steps}")
    print(f"  rank-one with the best {args.refine} refitted: {np.mean(refine_t) * 1e3:.1f} ms "
          f"per query, {rt / np.sum(refine_t):.0f}x; same query in {same_refined}/{args.steps}")
    sk = sklearn_refit_seconds(symbol, C[np.flatnonzero(available)], R, args.candidates)
    print(f"  refits with scikit-learn's GaussianProcessClassifier (cold, its only start) at "
          "the last query: "
          f"{sk * 1e3:.0f} ms per query, {sk / fast_t[-1]:.0f}x the rank-one update")
    rng = np.random.default_rng(0)
    local = time_calls(lambda: LocalEntropy().query(belief, L, rng), 5).mean
    print(f"local criterion on {len(L)} candidates: {local * 1e3:.1f} ms per query "
          f"({symbol.n_examples} examples)")
    run.finish({"queries": args.steps, "rank_one_seconds": fast_t, "refit_seconds": refit_t,
                "refined_seconds": refine_t, "speed_up": rt / f,
                "speed_up_last": refit_t[-1] / fast_t[-1], "same_query": same, "top5": top5,
                "same_query_refined": same_refined, "refined_speed_up": rt / np.sum(refine_t),
                "sklearn_seconds_per_query": sk, "sklearn_over_rank_one": sk / fast_t[-1],
                "local_seconds_per_query": local, "examples": symbol.n_examples})


if __name__ == "__main__":
    sys.exit(main())
