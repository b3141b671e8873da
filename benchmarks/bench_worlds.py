"""Speed of the feasibility sampler against the naive baseline (issue 3).

On one object set and one acceptance test: feasible scenes per second, physics steps per
accepted scene and acceptance rate, for the proposal sampler and for the naive baseline
(uniform poses in a box above the table), measured in the same run. The naive baseline runs
for a time budget; when it accepts nothing its rate is bounded above by 1 / budget.
Targets: >= 50 x the naive feasible scenes/s; <= 2 x the settle horizon in physics steps per
accepted scene; >= 500 feasible five-object scenes/s with two worker processes.

    python -m benchmarks.bench_worlds [--objects 5] [--count 2000] [--naive-seconds 20]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from worlds import (
    AcceptanceTest,
    PoolRequest,
    SamplingStats,
    Scene,
    Table,
    TabletopWorld,
    propose,
    propose_naive,
    random_objects,
    sample_pool,
    settle,
)


def budget_run(objects, naive: bool, seconds: float, seed: int) -> SamplingStats:
    """Propose and test for ``seconds`` in this process."""
    rng = np.random.default_rng(seed)
    stats, table, test = SamplingStats(), Table(), AcceptanceTest()
    start = time.perf_counter()
    with TabletopWorld() as world:
        while time.perf_counter() - start < seconds:
            stats.proposals += 1
            poses = (propose_naive(objects, table, rng) if naive
                     else propose(objects, table, rng))
            if poses is None:
                stats.rejected_placement += 1
                continue
            if settle(world, Scene(objects, tuple(poses), table), test, stats) is not None:
                stats.accepted += 1
    stats.seconds = time.perf_counter() - start
    return stats


def memory_growth(blocks: int = 40, per_block: int = 50) -> tuple[float, float]:
    """Peak resident memory (MB) after a warm-up block and after ``blocks`` more, each block a
    new object set (the world rebuilds) and ``per_block`` settled scenes."""
    import resource

    rng = np.random.default_rng(0)
    test, table = AcceptanceTest(), Table()
    peaks = []
    with TabletopWorld() as world:
        for b in range(blocks + 1):
            objects = random_objects(5, rng)
            for _ in range(per_block):
                poses = propose(objects, table, rng)
                if poses is not None:
                    settle(world, Scene(objects, tuple(poses), table), test, SamplingStats())
            if b == 0:
                peaks.append(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)
    peaks.append(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)
    return peaks[0], peaks[1]


def row(name: str, st: SamplingStats) -> tuple[str, float]:
    rate = st.accepted / st.seconds
    steps = st.physics_steps / st.accepted if st.accepted else float("nan")
    print(f"{name:34s} {rate:10.2f} {st.accepted / max(st.proposals, 1):10.4f} "
          f"{steps:10.1f} {st.proposals:10d}")
    return name, rate


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--objects", type=int, default=5)
    parser.add_argument("--count", type=int, default=2000)
    parser.add_argument("--naive-seconds", type=float, default=20.0)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    objects = random_objects(args.objects, np.random.default_rng(args.seed))
    horizon = AcceptanceTest().settle_steps
    print(f"object set: {', '.join(f'{o.kind} {max(o.size):.3f} m' for o in objects)}; "
          f"settle horizon {horizon} steps")
    print(f"{'sampler':34s} {'scenes/s':>10s} {'accept':>10s} {'steps/acc':>10s} "
          f"{'proposals':>10s}")
    request = PoolRequest(count=args.count, n_objects=args.objects, seed=args.seed,
                          fixed_objects=objects, block=100)
    pool = sample_pool(request, jobs=2)
    _, two = row("proposal sampler, 2 processes", pool.stats)
    _, one = row("proposal sampler, 1 process", budget_run(objects, False, 3.0, args.seed))
    naive = budget_run(objects, True, args.naive_seconds, args.seed)
    _, naive_rate = row("naive baseline, 1 process", naive)
    steps = pool.stats.physics_steps / pool.stats.accepted
    print(f"physics steps per accepted scene: {steps:.1f} = {steps / horizon:.2f} x the "
          f"horizon (target <= 2)")
    print(f"feasible scenes/s with 2 processes: {two:.0f} (target >= 500)")
    before, after = memory_growth()
    print(f"peak memory after 50 scenes {before:.0f} MB, after 2000 more scenes in 40 object "
          f"sets {after:.0f} MB (growth {after - before:.1f} MB)")
    if naive.accepted:
        print(f"speed-up over naive (1 process each): {one / naive_rate:.0f}x (target >= 50)")
    else:
        print(f"naive accepted 0 of {naive.proposals} proposals in {naive.seconds:.0f} s: its "
              f"rate is below {1 / naive.seconds:.3f}/s, so the speed-up (1 process each) is "
              f"above {one * naive.seconds:.0f}x (target >= 50)")


if __name__ == "__main__":
    main()
