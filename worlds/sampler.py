"""A pool of physically feasible, steady tabletop scenes by rejection sampling (thesis
Sec. 4.3, 5.4).

The proposal builds configurations that can stand: objects rest on the table, on each
other's flat tops or inside trays, upright or lying, apart or touching; their bounding boxes
never overlap. The acceptance test is the thesis's: reject a proposal whose bodies
interpenetrate beyond a tolerance; otherwise simulate it for a settle horizon and accept it only
if no object moved or turned more than a threshold and all end (nearly) at rest. The naive
baseline proposes uniform poses in a box above the table and applies the same test.

Pools are deterministic for a seed whatever the number of worker processes: scene ``i`` is
proposed from its own seed, and every block of ``block`` consecutive scenes shares one object
set (drawn from the block's seed), so that a world is rebuilt once per block and otherwise
only has its poses reset.
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field, fields

import numpy as np
from joblib import Parallel, delayed
from tqdm import tqdm

from cliargs import ConfigError

from . import quaternions
from .scene import TRAY_WALL, ObjectSpec, Pose, Scene, Table
from .world import TabletopWorld

PALETTE = ((0.85, 0.2, 0.2, 1.0), (0.2, 0.45, 0.85, 1.0), (0.2, 0.7, 0.3, 1.0),
           (0.95, 0.8, 0.2, 1.0), (0.6, 0.3, 0.7, 1.0), (0.95, 0.5, 0.15, 1.0))
COLOR_NAMES = ("red", "blue", "green", "yellow", "purple", "orange")  # of the palette


def color_name(color: tuple[float, ...]) -> str:
    """The palette name of a colour, or ``grey`` for a colour outside the palette."""
    for rgba, name in zip(PALETTE, COLOR_NAMES, strict=True):
        if tuple(color) == rgba:
            return name
    return "grey"


METHODS = ("proposal", "resting", "naive")


class SamplingError(ConfigError):
    """A request the sampler could not meet within its bounded number of attempts."""


@dataclass(frozen=True)
class ObjectParams:
    """How object sets are drawn: kinds (relative weights), sizes (m) and density (kg/m^3)."""

    box_weight: float = 1.0
    ball_weight: float = 1.0
    cylinder_weight: float = 1.0
    cube_probability: float = 0.5  # a box is a cube with this probability
    box_edge: tuple[float, float] = (0.03, 0.08)
    ball_diameter: tuple[float, float] = (0.04, 0.08)
    cylinder_diameter: tuple[float, float] = (0.03, 0.07)
    cylinder_height: tuple[float, float] = (0.05, 0.12)
    density: float = 400.0
    trays: int = 0
    tray_size: tuple[float, float, float] = (0.18, 0.18, 0.05)
    tray_names: tuple[str, ...] = ()  # default: tray1, tray2, ...
    tray_colors: tuple[tuple[float, float, float, float], ...] = ()  # default: the palette's


def random_objects(n: int, rng: np.random.Generator, params: ObjectParams = ObjectParams()
                   ) -> tuple[ObjectSpec, ...]:
    """``n`` objects (o1, o2, ...) and ``params.trays`` trays (tray1, ... unless named)."""
    kinds = np.array(["box", "ball", "cylinder"])
    w = np.array([params.box_weight, params.ball_weight, params.cylinder_weight], dtype=float)
    out = []
    for i in range(n):
        kind = str(rng.choice(kinds, p=w / w.sum()))
        if kind == "box":
            if rng.random() < params.cube_probability:
                size = (rng.uniform(*params.box_edge),) * 3
            else:
                size = tuple(rng.uniform(*params.box_edge, size=3))
            volume = float(np.prod(size))
        elif kind == "ball":
            d = rng.uniform(*params.ball_diameter)
            size, volume = (d, d, d), np.pi * d**3 / 6
        else:
            d, h = rng.uniform(*params.cylinder_diameter), rng.uniform(*params.cylinder_height)
            size, volume = (d, d, h), np.pi * d * d / 4 * h
        color = PALETTE[int(rng.integers(len(PALETTE)))]
        out.append(ObjectSpec(f"o{i + 1}", kind, size, color,
                              max(0.02, params.density * volume)))
    for k in range(params.trays):
        name = params.tray_names[k] if k < len(params.tray_names) else f"tray{k + 1}"
        color = (params.tray_colors[k] if k < len(params.tray_colors)
                 else PALETTE[(k + 1) % len(PALETTE)])
        out.append(ObjectSpec(name, "tray", params.tray_size, color, 0.0))
    return tuple(out)


@dataclass(frozen=True)
class ProposalParams:
    """The proposal distribution. Each object in turn (trays first) is put, with these
    probabilities, inside a tray, on top of an object with a flat top, next to an object on
    the table, or anywhere free on the table."""

    p_in_tray: float = 0.5  # if there are trays
    p_stack: float = 0.3  # onto a box, or an upright cylinder, that carries nothing yet
    p_touching: float = 0.3  # beside an object on the table, gap uniform in [0, touch_gap]
    touch_gap: float = 0.01
    p_lying: float = 0.3  # a box or cylinder lies on a side (balls: any orientation)
    stack_offset: float = 0.8  # centre offset on a support: fraction of its top face's radius
    max_tower: int = 2  # objects in one stack, the bottom one included
    clearance: float = 0.0005  # gap between an object and what it rests on
    table_margin: float = 0.02  # distance from the table's edges
    placement_attempts: int = 30  # tries per object before the proposal gives up


@dataclass(frozen=True)
class AcceptanceTest:
    """The thesis's acceptance test, with named thresholds."""

    penetration_tolerance: float = 0.001  # m: deeper initial interpenetration rejects
    settle_steps: int = 60  # physics steps of the settle horizon (0.25 s at 240 Hz)
    check_every: int = 10  # steps between early checks of the displacement
    max_displacement: float = 0.002  # m
    max_rotation_deg: float = 2.0
    max_speed: float = 0.1  # m/s, at the end of the horizon
    max_angular_speed: float = 0.1  # rad/s, at the end of the horizon


@dataclass
class SamplingStats:
    """Counters of a sampling run (they add up across workers)."""

    proposals: int = 0
    accepted: int = 0
    rejected_placement: int = 0  # the proposal found no free place for some object
    rejected_penetration: int = 0
    rejected_motion: int = 0
    physics_steps: int = 0
    seconds: float = 0.0

    def add(self, other: SamplingStats) -> None:
        for f in fields(self):
            setattr(self, f.name, getattr(self, f.name) + getattr(other, f.name))

    def to_dict(self) -> dict:
        d = asdict(self)
        d["acceptance_rate"] = self.accepted / self.proposals if self.proposals else 0.0
        d["physics_steps_per_accepted"] = (self.physics_steps / self.accepted
                                           if self.accepted else None)
        return d


# ---- the proposal ----------------------------------------------------------------------------


@dataclass
class _Placed:
    index: int
    center: np.ndarray
    half: np.ndarray  # world bounding box half extents
    support: str  # "table", "raised" (on an object or in a tray) or "fixture" (a tray)
    top_radius: float  # of the flat top face; 0: nothing can stand on it
    carries: bool = False
    level: int = 1  # 1 on the table or in a tray, 2 on such an object, ...


def _orientation(spec: ObjectSpec, rng: np.random.Generator, p_lying: float) -> np.ndarray:
    """A quaternion: a random yaw, lying on a random side with probability ``p_lying``."""
    yaw = quaternions.about_axis("z", rng.uniform(0, 2 * np.pi))
    if spec.kind == "ball":
        return quaternions.uniform(rng)
    if spec.kind in ("box", "cylinder") and rng.random() < p_lying:
        tilt = quaternions.about_axis("x" if rng.random() < 0.5 else "y", np.pi / 2)
        return quaternions.multiply(yaw, tilt)
    if spec.kind == "tray":
        return quaternions.IDENTITY
    return yaw


def _top_radius(spec: ObjectSpec, rot: np.ndarray) -> float:
    """Radius of the largest disk on the object's flat top face (0 if it has none)."""
    if spec.kind == "cylinder":
        return spec.size[0] / 2 if abs(quaternions.matrix(rot)[2, 2]) > 0.99 else 0.0
    if spec.kind != "box":
        return 0.0
    up = int(np.argmax(np.abs(quaternions.matrix(rot)[2, :])))  # the local axis pointing up
    return float(min(h for k, h in enumerate(spec.local_half_extents()) if k != up))


def _overlaps(center, half, placed: list[_Placed], gap: float, host: _Placed | None) -> bool:
    """Whether a box overlaps a placed object's box (the tray it stands in excepted)."""
    for p in placed:
        if p is host and p.support == "fixture":
            continue
        if np.all(np.abs(center - p.center) < half + p.half + gap):
            return True
    return False


def propose(objects: tuple[ObjectSpec, ...], table: Table, rng: np.random.Generator,
            params: ProposalParams = ProposalParams()) -> list[Pose] | None:
    """Poses for ``objects`` that can stand, or ``None`` if some object found no place."""
    order = [i for i, o in enumerate(objects) if o.kind == "tray"]
    order += list(rng.permutation([i for i, o in enumerate(objects) if o.kind != "tray"]))
    placed: list[_Placed] = []
    poses: dict[int, Pose] = {}
    bound = np.array([table.width / 2 - params.table_margin,
                      table.depth / 2 - params.table_margin])
    for i in order:
        spec = objects[i]
        for _ in range(params.placement_attempts):
            rot = _orientation(spec, rng, params.p_lying)
            half = spec.world_half_extents(rot)
            center, host = _place(spec, half, placed, objects, bound, rng, params)
            if center is not None and not _overlaps(center, half, placed, params.clearance,
                                                    host):
                if host is not None and host.support != "fixture":
                    host.carries = True
                break
        else:
            return None
        if spec.kind == "tray":
            support = "fixture"
        else:
            support = "table" if center[2] - half[2] < params.clearance * 3 else "raised"
        level = host.level + 1 if host is not None and host.support != "fixture" else 1
        placed.append(_Placed(i, center, half, support, _top_radius(spec, rot), level=level))
        poses[i] = Pose(tuple(center), tuple(rot))
    return [poses[i] for i in range(len(objects))]


def _place(spec, half, placed, objects, bound, rng, params):
    """A centre for an object with world half extents ``half`` (or ``None``), and the object
    it would stand on (or ``None``)."""
    trays = [p for p in placed if p.support == "fixture"]
    if spec.kind != "tray" and trays and rng.random() < params.p_in_tray:
        tray = trays[int(rng.integers(len(trays)))]
        room = tray.half[:2] - TRAY_WALL - half[:2] - params.clearance
        if np.all(room > 0):
            xy = tray.center[:2] + rng.uniform(-room, room)
            base_top = tray.center[2] - tray.half[2] + TRAY_WALL
            return np.array([*xy, base_top + half[2] + params.clearance]), tray
    supports = [p for p in placed if p.top_radius > 0 and not p.carries
                and p.support != "fixture" and p.level < params.max_tower]
    if spec.kind != "tray" and supports and rng.random() < params.p_stack:
        sup = supports[int(rng.integers(len(supports)))]
        # the centre stays on a disk inside the support's top face
        angle, radius = rng.uniform(0, 2 * np.pi), np.sqrt(rng.random()) * sup.top_radius
        offset = params.stack_offset * radius * np.array([np.cos(angle), np.sin(angle)])
        z = sup.center[2] + sup.half[2] + half[2] + params.clearance
        return np.array([*(sup.center[:2] + offset), z]), sup
    on_table = [p for p in placed if p.support == "table"]
    if spec.kind != "tray" and on_table and rng.random() < params.p_touching:
        other = on_table[int(rng.integers(len(on_table)))]
        axis, sign = int(rng.integers(2)), rng.choice([-1.0, 1.0])
        xy = other.center[:2].copy()
        xy[axis] += sign * (other.half[axis] + half[axis]
                            + rng.uniform(params.clearance, params.touch_gap))
        xy[1 - axis] += rng.uniform(-other.half[1 - axis], other.half[1 - axis])
        if np.all(np.abs(xy) <= bound - half[:2]):
            return np.array([*xy, half[2] + params.clearance]), None
    room = bound - half[:2]
    if np.any(room <= 0):
        return None, None
    return np.array([*rng.uniform(-room, room), half[2] + params.clearance]), None


def propose_naive(objects: tuple[ObjectSpec, ...], table: Table, rng: np.random.Generator,
                  height: float = 0.3) -> list[Pose]:
    """The naive baseline: uniform positions in the box above the table, uniform rotations
    (trays stay flat on the table)."""
    poses = []
    for spec in objects:
        if spec.kind == "tray":
            rot = quaternions.IDENTITY
            z = spec.size[2] / 2
        else:
            rot = quaternions.uniform(rng)
            z = rng.uniform(0.0, height)
        xy = rng.uniform([-table.width / 2, -table.depth / 2], [table.width / 2,
                                                                table.depth / 2])
        poses.append(Pose((xy[0], xy[1], z), tuple(rot)))
    return poses


def propose_resting(objects: tuple[ObjectSpec, ...], table: Table, rng: np.random.Generator,
                    margin: float = 0.02) -> list[Pose]:
    """The simple resting baseline: every object standing on the table (its main axis up,
    a ball as it comes) at a uniform x-y and yaw, trays flat; nothing checks for overlaps,
    the acceptance test does."""
    poses = []
    for spec in objects:
        rot = quaternions.IDENTITY if spec.kind == "tray" else quaternions.about_axis(
            "z", rng.uniform(0, 2 * np.pi))
        half = spec.world_half_extents(rot)
        room = np.array([table.width / 2, table.depth / 2]) - margin - half[:2]
        xy = rng.uniform(-room, room)
        poses.append(Pose((xy[0], xy[1], half[2] + 0.0005), tuple(rot)))
    return poses


# ---- the acceptance test ----------------------------------------------------------------------


def _still(world: TabletopWorld, test: AcceptanceTest, movable: np.ndarray,
           stats: SamplingStats) -> tuple[np.ndarray, np.ndarray] | None:
    """Simulate one settle horizon; the final (positions, orientations) if no movable object
    moved or turned more than the thresholds and all end (nearly) at rest, else ``None``.
    Stops early at the first large motion."""
    p0, q0 = world.state()
    p0, q0 = p0[movable], q0[movable]
    # turned by more than the threshold <=> |<q0, q>| < cos(threshold / 2)
    min_dot = np.cos(np.radians(test.max_rotation_deg) / 2)
    done = 0
    while done < test.settle_steps:
        n = min(test.check_every, test.settle_steps - done)
        world.step(n)
        done += n
        stats.physics_steps += n
        p, q = world.state()
        moved_sq = np.sum((p[movable] - p0) ** 2, axis=1)
        dots = np.abs(np.sum(q[movable] * q0, axis=1))
        if np.any(moved_sq > test.max_displacement ** 2) or np.any(dots < min_dot):
            return None
    v, w = world.velocities()
    if np.any(np.sum(v[movable] ** 2, axis=1) > test.max_speed ** 2) or \
            np.any(np.sum(w[movable] ** 2, axis=1) > test.max_angular_speed ** 2):
        return None
    return p, q


def settle(world: TabletopWorld, scene: Scene, test: AcceptanceTest,
           stats: SamplingStats) -> Scene | None:
    """Run the acceptance test on ``scene``; the settled scene if it passes."""
    world.build(scene)
    if world.deepest_penetration() > test.penetration_tolerance:
        stats.rejected_penetration += 1
        return None
    final = _still(world, test, np.array([not o.static for o in scene.objects]), stats)
    if final is None:
        stats.rejected_motion += 1
        return None
    positions, orientations = final
    poses = tuple(Pose(tuple(p), tuple(q))
                  for p, q in zip(positions, orientations, strict=True))
    return Scene(scene.objects, poses, scene.table)


def wait_until_settled(world: TabletopWorld, test: AcceptanceTest = AcceptanceTest(),
                       max_steps: int = 2400) -> tuple[bool, int]:
    """Simulate the world's current scene until it passes the acceptance test's motion part
    (one settle horizon without motion above the thresholds), at most ``max_steps`` physics
    steps. Returns (settled, physics steps taken)."""
    stats = SamplingStats()
    movable = np.array([not o.static for o in world.objects or ()])
    while stats.physics_steps < max_steps:
        if _still(world, test, movable, stats) is not None:
            return True, stats.physics_steps
    return False, stats.physics_steps


# ---- pools ------------------------------------------------------------------------------------


@dataclass(frozen=True)
class PoolRequest:
    """What to sample: ``count`` scenes of ``n_objects`` objects (plus trays)."""

    count: int
    n_objects: int
    seed: int = 0
    table: Table = field(default_factory=Table)
    objects: ObjectParams = field(default_factory=ObjectParams)
    proposal: ProposalParams = field(default_factory=ProposalParams)
    test: AcceptanceTest = field(default_factory=AcceptanceTest)
    method: str = "proposal"  # or the baselines "resting" and "naive"
    naive_height: float = 0.3
    block: int = 50  # consecutive scenes sharing one object set
    max_proposals: int = 500  # per scene, before the request is declared impossible
    fixed_objects: tuple[ObjectSpec, ...] | None = None  # one object set for every scene

    def describe(self) -> str:
        trays = f" and {self.objects.trays} trays" if self.objects.trays else ""
        return (f"{self.count} scenes of {self.n_objects} objects{trays} on a "
                f"{self.table.width:g} x {self.table.depth:g} m table")

    def propose(self, objects: tuple[ObjectSpec, ...], rng: np.random.Generator
                ) -> list[Pose] | None:
        """One proposal for ``objects`` by the request's sampling method."""
        if self.method == "naive":
            return propose_naive(objects, self.table, rng, self.naive_height)
        if self.method == "resting":
            return propose_resting(objects, self.table, rng)
        return propose(objects, self.table, rng, self.proposal)


def _block_objects(request: PoolRequest, block: int) -> tuple[ObjectSpec, ...]:
    if request.fixed_objects is not None:
        return request.fixed_objects
    rng = np.random.default_rng(np.random.SeedSequence(request.seed, spawn_key=(0, block)))
    return random_objects(request.n_objects, rng, request.objects)


def _sample_blocks(request: PoolRequest, blocks: list[int]):
    """Scenes of consecutive blocks in one world, as (block, scenes, stats, failed index or
    None) per block; sampling stops at the first scene that cannot be sampled."""
    out = []
    with TabletopWorld() as world:
        for block in blocks:
            out.append(_sample_block(world, request, block))
            if out[-1][3] is not None:
                break
    return out


def _sample_block(world: TabletopWorld, request: PoolRequest, block: int):
    stats = SamplingStats()
    start = time.perf_counter()
    objects = _block_objects(request, block)
    first = block * request.block
    last = min(first + request.block, request.count)
    scenes: list[Scene] = []
    for index in range(first, last):
        rng = np.random.default_rng(np.random.SeedSequence(request.seed, spawn_key=(1, index)))
        scene = None
        for _ in range(request.max_proposals):
            stats.proposals += 1
            poses = request.propose(objects, rng)
            if poses is None:
                stats.rejected_placement += 1
                continue
            scene = settle(world, Scene(objects, tuple(poses), request.table), request.test,
                           stats)
            if scene is not None:
                stats.accepted += 1
                break
        if scene is None:
            stats.seconds = time.perf_counter() - start
            return block, scenes, stats, index
        scenes.append(scene)
    stats.seconds = time.perf_counter() - start
    return block, scenes, stats, None


@dataclass
class PoolResult:
    scenes: list[Scene]
    stats: SamplingStats


def sample_pool(request: PoolRequest, jobs: int = 1, progress: bool = False) -> PoolResult:
    """Sample ``request.count`` feasible scenes with ``jobs`` worker processes."""
    if request.method not in METHODS:
        raise SamplingError(f"unknown sampling method {request.method!r}; expected one of "
                            f"{', '.join(METHODS)}")
    if request.count < 1 or request.n_objects < 0:
        raise SamplingError(f"cannot sample {request.describe()}: need count >= 1 and "
                            "objects >= 0")
    start = time.perf_counter()
    n_blocks = -(-request.count // request.block)
    by_block: dict[int, list[Scene]] = {}
    stats = SamplingStats()
    failure = None
    bar = tqdm(total=request.count, unit="scene", desc="sampling", disable=not progress)
    # a few chunks of blocks per worker: one pybullet client per chunk, and progress
    chunks = [c.tolist() for c in np.array_split(np.arange(n_blocks),
                                                 min(n_blocks, 4 * jobs)) if len(c)]
    results = Parallel(n_jobs=jobs, return_as="generator_unordered")(
        delayed(_sample_blocks)(request, chunk) for chunk in chunks)
    for chunk in results:
        for block, scenes, block_stats, failed in chunk:
            by_block[block] = scenes
            stats.add(block_stats)
            bar.update(len(scenes))
            if failed is not None and failure is None:
                failure = failed
    bar.close()
    stats.seconds = time.perf_counter() - start
    scenes = [s for b in range(n_blocks) for s in by_block.get(b, [])]
    if failure is not None:
        raise SamplingError(
            f"could not sample {request.describe()}: scene {failure} found no feasible "
            f"configuration in {request.max_proposals} proposals. Got {len(scenes)} of "
            f"{request.count} scenes after {stats.proposals} proposals ({stats.accepted} "
            f"accepted; rejected: {stats.rejected_placement} without room, "
            f"{stats.rejected_penetration} interpenetrating, {stats.rejected_motion} moving). "
            "Use fewer or smaller objects, or a larger table.")
    return PoolResult(scenes, stats)
