"""The feasibility sampler against two baselines on the same object sets.

Samplers, each with the same acceptance test (thesis Sec. 4.3):

* ``proposal``: ours (stacks, lying objects, objects in trays, touching pairs);
* ``resting``: the simple sampler a competent person would write first: every object standing
  on the table at a uniform x-y and yaw, nothing else; run in our world and in pybullet's
  defaults (multibody bodies, 50 solver iterations), which is where such a sampler starts;
* ``naive``: the thesis's naive sampler: uniform poses in a box up to 0.3 m above the table.

Each sampler runs for a time budget on each of the same object sets (five objects; every
other set also has a tray), in one process. Reported: feasible scenes/s, *useful* scenes/s
(a scene with at least one positive ``on`` or ``inside`` grounding: what active grounding
needs), acceptance rate and physics steps per accepted scene. Where a baseline produced
nothing, its rate is bounded by 1 / budget and only the bound on the ratio is printed.

Then, in the same run: the pool rate with two worker processes (target >= 1000 feasible
five-object scenes/s), the agreement of our world's test (rigid bodies in maximal coordinates,
10 solver iterations) with the full test in pybullet's defaults (the false-accept rate), what
settling several scenes at once in one world would save (the cost of a physics step per scene
when k five-object scenes stand far apart in one world), and the memory after many object sets.

    python -m benchmarks.bench_worlds [--sets 6] [--seconds 2] [--count 4000] [--agreement 100]
        [--seed 0] [--quick] [--out DIR]
"""

from __future__ import annotations

import resource
import sys
from dataclasses import dataclass

import numpy as np

from cliargs import positive_float, positive_int
from worlds import (
    AcceptanceTest,
    ObjectParams,
    PoolRequest,
    SamplingStats,
    Scene,
    Table,
    TabletopWorld,
    oracle,
    random_objects,
    sample_pool,
    settle,
)

from .harness import BenchmarkParser, BenchmarkRun, Stopwatch

PYBULLET_DEFAULTS = {"maximal_coordinates": False, "solver_iterations": 50}


@dataclass
class Run:
    """What one sampler produced on all object sets."""

    name: str
    stats: SamplingStats
    useful: int = 0

    @property
    def rate(self) -> float:
        return self.stats.accepted / self.stats.seconds

    @property
    def useful_rate(self) -> float:
        return self.useful / self.stats.seconds

    def to_dict(self) -> dict:
        st = self.stats
        return {"name": self.name, "per_second": self.rate, "useful_per_second": self.useful_rate,
                "accepted": st.accepted, "useful": self.useful, "proposals": st.proposals,
                "physics_steps": st.physics_steps, "seconds": st.seconds}


def useful(scene: Scene) -> bool:
    """Whether some pair of objects is positive for ``on`` or ``inside``."""
    n = len(scene.objects)
    return any(oracle.on(scene, i, j) or oracle.inside(scene, i, j)
               for i in range(n) for j in range(n))


def object_sets(n: int, seed: int) -> list[tuple]:
    rng = np.random.default_rng(seed)
    return [random_objects(5, rng, ObjectParams(trays=k % 2)) for k in range(n)]


def budget_run(name: str, method: str, sets, seconds: float, seed: int,
               world_options: dict | None = None) -> Run:
    """Propose and test for ``seconds`` on each object set, in this process."""
    request = PoolRequest(count=1, n_objects=5, method=method)
    test, table = AcceptanceTest(), Table()
    run = Run(name, SamplingStats())
    rng = np.random.default_rng(seed)
    with TabletopWorld(**(world_options or {})) as world:
        for objects in sets:
            with Stopwatch() as watch:
                while watch.seconds < seconds:
                    run.stats.proposals += 1
                    poses = request.propose(objects, rng)
                    if poses is None:
                        run.stats.rejected_placement += 1
                        continue
                    scene = settle(world, Scene(objects, tuple(poses), table), test, run.stats)
                    if scene is not None:
                        run.stats.accepted += 1
                        run.useful += useful(scene)
            run.stats.seconds += watch.seconds
    return run


def agreement(sets, per_set: int, seed: int) -> dict:
    """Our world's verdicts against the full test in pybullet's defaults, on the same
    proposals (half ours, half resting): the false-accept rate the speed costs."""
    rng = np.random.default_rng(seed)
    cases = []
    for objects in sets:
        for k in range(per_set):
            method = "proposal" if k % 2 else "resting"
            poses = PoolRequest(count=1, n_objects=5, method=method).propose(objects, rng)
            if poses is not None:
                cases.append(Scene(objects, tuple(poses), Table()))

    def verdicts(**options) -> tuple[np.ndarray, float]:
        with Stopwatch() as watch, TabletopWorld(**options) as world:
            out = [settle(world, s, AcceptanceTest(), SamplingStats()) is not None
                   for s in cases]
        return np.array(out), watch.seconds

    full, full_seconds = verdicts(**PYBULLET_DEFAULTS)
    print(f"\nthe acceptance test against the full test (pybullet's defaults: multibody bodies,"
          f" 50 solver iterations) on {len(cases)} proposals, {full.sum()} accepted by it "
          f"in {full_seconds:.2f} s:")
    figures = {"proposals": len(cases), "full_accepted": int(full.sum()),
               "full_seconds": full_seconds}
    for key, label, options in [
            ("multibody", "multibody, 10 iterations (the former world)",
             {"maximal_coordinates": False}),
            ("rigid", "rigid bodies, 10 iterations (our world)", {})]:
        mine, seconds = verdicts(**options)
        print(f"  {label:45s} accepted {mine.sum():4d}, false accepts {(mine & ~full).sum()}, "
              f"false rejects {(~mine & full).sum()}, {seconds:.2f} s "
              f"({full_seconds / seconds:.1f}x faster)")
        figures[key] = {"accepted": int(mine.sum()), "false_accepts": int((mine & ~full).sum()),
                        "false_rejects": int((~mine & full).sum()), "seconds": seconds,
                        "speed_up": full_seconds / seconds}
    return figures


def batched_step_cost(counts=(1, 4, 16), steps: int = 600) -> list[tuple[int, float]]:
    """Microseconds of physics per scene and step when ``k`` scenes (a table, three balls
    and two boxes resting on it, rigid bodies, 10 solver iterations as in our world) share
    one pybullet world, 3 m apart."""
    import pybullet as pb

    out = []
    rng = np.random.default_rng(0)
    for k in counts:
        client = pb.connect(pb.DIRECT)
        pb.setGravity(0, 0, -9.81, physicsClientId=client)
        pb.setPhysicsEngineParameter(numSolverIterations=10, physicsClientId=client)
        table = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[0.4, 0.3, 0.02],
                                        physicsClientId=client)
        shapes = [pb.createCollisionShape(pb.GEOM_SPHERE, radius=0.03, physicsClientId=client),
                  pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[0.03] * 3,
                                          physicsClientId=client)]
        for g in range(k):
            pb.createMultiBody(0, table, basePosition=[3.0 * g, 0, -0.02],
                               physicsClientId=client)
            for j in range(5):
                xy = [3.0 * g + rng.uniform(-0.3, 0.3), rng.uniform(-0.2, 0.2)]
                pb.createMultiBody(0.2, shapes[j % 2], basePosition=[*xy, 0.0305],
                                   useMaximalCoordinates=True, physicsClientId=client)
        with Stopwatch() as watch:
            for _ in range(steps):
                pb.stepSimulation(physicsClientId=client)
        out.append((k, watch.seconds / steps / k * 1e6))
        pb.disconnect(client)
    return out


def memory_growth(blocks: int = 40, per_block: int = 50) -> tuple[float, float]:
    """Peak resident memory (MB) after a warm-up block and after ``blocks`` more, each block a
    new object set (the world rebuilds) and ``per_block`` proposals settled."""
    rng = np.random.default_rng(0)
    request, test = PoolRequest(count=1, n_objects=5), AcceptanceTest()
    peaks = []
    with TabletopWorld() as world:
        for b in range(blocks + 1):
            objects = random_objects(5, rng)
            for _ in range(per_block):
                poses = request.propose(objects, rng)
                if poses is not None:
                    settle(world, Scene(objects, tuple(poses), Table()), test, SamplingStats())
            if b == 0:
                peaks.append(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)
    peaks.append(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)
    return peaks[0], peaks[1]


def ratio(ours: float, theirs: float, produced: int, seconds: float, what: str) -> str:
    if produced:
        return f"{ours / theirs:.2f}x"
    return (f"> {ours * seconds:.0f}x (it produced no {what} in {seconds:.0f} s: its rate is "
            f"below {1 / seconds:.3f}/s; a bound, not a ratio)")


def main(argv=None) -> int:
    parser = BenchmarkParser("bench_worlds", __doc__, seed=True)
    parser.add_argument("--sets", type=positive_int, default=6, help="object sets (default 6)")
    parser.add_argument("--seconds", type=positive_float, default=2.0,
                        help="time budget per sampler and object set (default 2)")
    parser.add_argument("--count", type=positive_int, default=4000,
                        help="scenes of the two-process pool (default 4000)")
    parser.add_argument("--agreement", type=positive_int, default=100,
                        help="proposals per object set in the agreement check (default 100)")
    parser.quick(sets="2", seconds="0.5", count="200", agreement="10")
    return parser.run(argv, run_benchmark)


def run_benchmark(run: BenchmarkRun) -> None:
    """What the benchmark measures, on the run of the options ``main`` parsed."""
    args = run.args
    sets = object_sets(args.sets, args.seed)
    horizon = AcceptanceTest().settle_steps
    print(f"{args.sets} object sets of five objects (every other one with a tray), "
          f"{args.seconds:g} s per sampler and set, one process; settle horizon {horizon} "
          "steps")
    samplers = [budget_run("proposal (ours)", "proposal", sets, args.seconds, args.seed),
                budget_run("resting, our world", "resting", sets, args.seconds, args.seed),
                budget_run("resting, pybullet defaults", "resting", sets, args.seconds,
                           args.seed, PYBULLET_DEFAULTS),
                budget_run("naive (thesis), our world", "naive", sets, args.seconds, args.seed)]
    print(f"{'sampler':28s} {'scenes/s':>9s} {'useful/s':>9s} {'accept':>7s} "
          f"{'steps/acc':>9s} {'proposals':>9s}")
    for sampler in samplers:
        st = sampler.stats
        steps = st.physics_steps / st.accepted if st.accepted else float("nan")
        print(f"{sampler.name:28s} {sampler.rate:9.1f} {sampler.useful_rate:9.1f} "
              f"{st.accepted / max(st.proposals, 1):7.3f} {steps:9.1f} {st.proposals:9d}")
    ours = samplers[0]
    for other in samplers[1:]:
        print(f"ours / {other.name}: feasible "
              f"{ratio(ours.rate, other.rate, other.stats.accepted, other.stats.seconds, 'feasible scene')}"  # noqa: E501
              f", useful "
              f"{ratio(ours.useful_rate, other.useful_rate, other.useful, other.stats.seconds, 'useful scene')}")  # noqa: E501
    steps = ours.stats.physics_steps / ours.stats.accepted
    print(f"physics steps per accepted scene (ours): {steps:.1f} = {steps / horizon:.2f} x the "
          "horizon (target <= 2)")

    with Stopwatch() as watch:
        sample_pool(PoolRequest(count=args.count, n_objects=5, seed=args.seed, block=100),
                    jobs=2)
    wall = watch.seconds
    print(f"\npool of {args.count} five-object scenes with 2 processes: "
          f"{args.count / wall:.0f} feasible scenes/s in wall-clock time, worker start-up "
          "included (target >= 1000)")
    agreed = agreement(sets, args.agreement, args.seed + 1)
    physics = batched_step_cost()
    costs = ", ".join(f"{k} scene{'s' if k > 1 else ''} {us:.1f} us" for k, us in physics)
    print(f"\nphysics per scene and step with k scenes in one world: {costs} (settling "
          "scenes together saves only what this falls)")
    before, after = memory_growth()
    print(f"\npeak memory after 50 proposals {before:.0f} MB, after 2000 more in 40 object "
          f"sets {after:.0f} MB (growth {after - before:.1f} MB)")
    run.finish({"samplers": [sampler.to_dict() for sampler in samplers],
                "physics_steps_per_accepted": steps, "settle_horizon": horizon,
                "pool_per_second": args.count / wall, "agreement": agreed,
                "physics_us_per_scene_step": {str(k): us for k, us in physics},
                "peak_memory_mb": {"before": before, "after": after}})


if __name__ == "__main__":
    sys.exit(main())
