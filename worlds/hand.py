"""A simulated hand and the thesis's three motor primitives (Sec. 5.6.1, 5.6.4).

The hand is a floating palm moved by a fixed constraint towards waypoints at a limited speed:
it is simulated, never teleported, so what it carries swings into other objects and what it
touches is pushed. It grasps by attaching a fixed constraint to an object, only when its palm
touches that object, and releases by removing the constraint; objects then fall, roll and
settle by physics.

* ``close_hand_around(X)`` (closeHandAround): the hand moves above X (with an x-y error of
  ``grasp_error``), goes down until its palm touches anything, and closes. The grasp
  succeeds if the palm touches X, X's grip width (the narrower of its two most horizontal
  extents) is at most ``max_width``, and a random slip does not happen: slips happen with
  probability ``slip_probability``, and balls with ``ball_slip_extra`` more. So a grasp fails
  geometrically when something stands on X, when a tray wall is in the palm's way, or when
  X is too wide; the hand then lifts empty. Objects below the table top (fallen to the
  floor) and grasps while holding something fail without motion.
* ``open_hand_over(Y)`` (openHandOver): the hand carries what it holds above Y, lowers it to
  ``drop_height`` above Y's top (with an x-y error of ``release_error``), opens and lifts:
  a ball may roll off a box, a box may land tilted or beside a tray. Above a tray it aims
  where the object fits (:meth:`ManipulationWorld.release_point`: the point of the tray's
  inner footprint farthest from the objects already in it), so a second box lands beside
  the first, not on it; above anything else, at the centre of Y's top. An empty hand does
  not move.
* ``open_hand_at((x, y))`` (openHandAt): the same, above a point of the table.

Each primitive ends when the scene has settled (:func:`~worlds.sampler.wait_until_settled`,
the sampler's motion test) and reports what happened.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from . import quaternions
from ._pybullet import pb
from .placement import footprints, freest_point
from .sampler import AcceptanceTest, wait_until_settled
from .scene import TRAY_WALL, Pose, Scene, Table
from .world import TabletopWorld

HAND_COLOR = (0.25, 0.25, 0.28, 1.0)
WRIST_COLOR = (0.7, 0.7, 0.72, 1.0)
FLOOR_COLOR = (0.93, 0.93, 0.92, 1.0)
FLOOR_DEPTH = 0.7  # m below the table top: where fallen objects land


@dataclass(frozen=True)
class HandParams:
    """The hand and its primitives. Lengths in metres, speeds in m/s, forces in newtons."""

    palm: tuple[float, float, float] = (0.04, 0.04, 0.02)  # the palm box's extents (x, y, z);
    #   4 cm, not 6: a 6 cm palm over an object within 3 cm of a taller obstacle (a tray wall
    #   beside a box in the tray) touches the obstacle first, every time it tries (in 100
    #   cleanup runs with the oracle's symbol, 23 grasps failed so, most of them repeated)
    mass: float = 0.3  # kg of the palm (the constraint carries it)
    max_force: float = 40.0  # of the constraint that moves the hand (and presses)
    speed: float = 0.4  # travelling speed of the hand
    approach: float = 0.06  # the last metres of a descent are slow
    approach_speed: float = 0.15  # speed over those last ``approach`` metres
    travel_height: float = 0.25  # height of the palm above the table while travelling
    press: float = 0.004  # how far below X's top the palm aims when closing
    max_width: float = 0.09  # widest grip the hand can close around (the cleanup world's
    #                          objects are at most 6.5 cm: there only contact and slips count)
    slip_probability: float = 0.05  # probability that any grasp slips
    ball_slip_extra: float = 0.15  # additional probability that a ball slips
    grasp_error: float = 0.004  # x-y error (standard deviation) of the hand closing
    release_error: float = 0.01  # x-y error (standard deviation) of the hand opening
    drop_height: float = 0.015  # gap between the held object's bottom and what it is over
    tray_margin: float = 0.01  # a release point in a tray keeps the held object this far
    #                            from the walls, one release-error deviation (four objects of
    #                            up to 6.5 cm dropped into one tray: all inside in 12 of 12
    #                            trials at 0.5, 1, 1.5 and 2 cm; at 0.5 cm a box grazing the
    #                            wall may come to rest on it)
    settle: AcceptanceTest = field(default_factory=AcceptanceTest)
    max_settle_steps: int = 1440  # 6 s: a primitive waits at most this long for rest
    reachable_depth: float = 0.05  # objects whose centre is lower than this below the
    #                                table top (fallen off it) cannot be grasped


@dataclass(frozen=True)
class PrimitiveResult:
    """What a primitive did: whether it succeeded, why not, and the physics it took."""

    primitive: str
    target: str
    success: bool
    reason: str = ""
    physics_steps: int = 0
    settled: bool = True


class ManipulationWorld(TabletopWorld):
    """A tabletop world with a floor under the table and a simulated hand.

    ``rng`` draws the primitives' noise (grasp and release errors, slips).
    """

    def __init__(self, rng: np.random.Generator, params: HandParams = HandParams(),
                 gui: bool = False) -> None:
        super().__init__(gui=gui)
        self.rng = rng
        self.params = params
        self.hand = -1
        self.floor = -1
        self._motor = -1
        self._grip = -1
        self.held: int | None = None  # index of the held object
        self._pivot = np.array(self.rest_position())
        self._steps = 0
        self._watcher: Callable[[ManipulationWorld], None] | None = None
        self._watch_every = 1
        self._clock = 0

    # ---- building ------------------------------------------------------------------------

    def _reset(self, table: Table) -> None:
        super()._reset(table)
        c, p = self.client, self.params
        floor = [2.0, 2.0, 0.01]
        self.floor = self._create_body(
            0, pb.createCollisionShape(pb.GEOM_BOX, halfExtents=floor, physicsClientId=c),
            pb.createVisualShape(pb.GEOM_BOX, halfExtents=floor, rgbaColor=FLOOR_COLOR,
                                 physicsClientId=c),
            [0, 0, -FLOOR_DEPTH - floor[2]])
        half = [s / 2 for s in p.palm]
        # a multibody, not a rigid body: pybullet fixes only a multibody to the world frame
        self.hand = pb.createMultiBody(
            p.mass, pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half, physicsClientId=c),
            self._hand_visual(), basePosition=self.rest_position(), physicsClientId=c)
        self._motor = pb.createConstraint(self.hand, -1, -1, -1, pb.JOINT_FIXED, [0, 0, 0],
                                          [0, 0, 0], self.rest_position(), physicsClientId=c)
        self._pivot = np.array(self.rest_position())
        pb.changeConstraint(self._motor, self.rest_position(), maxForce=p.max_force,
                            physicsClientId=c)
        self._grip, self.held = -1, None

    def _hand_visual(self) -> int:
        """What a picture shows of the hand: the palm, a bar across it carrying two fingers
        that reach past the widest grip, and a wrist rising from it (only the palm collides:
        bar and fingers are drawn, not simulated)."""
        px, py, pz = (s / 2 for s in self.params.palm)
        reach = self.params.max_width / 2 * 0.8  # the fingers' x, beside most objects
        finger = [0.004, py * 0.8, 0.014]
        bar = [reach, 0.006, 0.004]
        wrist = [0.012, 0.012, 0.08]
        parts = [([px, py, pz], [0, 0, 0], HAND_COLOR),
                 (bar, [0, 0, pz - bar[2]], HAND_COLOR),
                 (finger, [-reach, 0, pz - finger[2]], HAND_COLOR),
                 (finger, [reach, 0, pz - finger[2]], HAND_COLOR),
                 (wrist, [0, 0, pz + wrist[2]], WRIST_COLOR)]
        return pb.createVisualShapeArray(
            [pb.GEOM_BOX] * len(parts), halfExtents=[h for h, _, _ in parts],
            visualFramePositions=[o for _, o, _ in parts],
            rgbaColors=[list(col) for _, _, col in parts], physicsClientId=self.client)

    def rest_position(self) -> list[float]:
        return [0.0, 0.0, self.params.travel_height]

    def build(self, scene: Scene, held: str | None = None) -> None:
        """Show ``scene`` with the hand at its rest position, empty or holding ``held`` (taken
        from where the scene has it to just under the palm, as if grasped and lifted)."""
        self._release()
        if held is not None:
            i = scene.index(held)
            if scene.objects[i].static:
                raise ValueError(f"the hand cannot hold {held}: fixtures cannot be grasped")
            poses = list(scene.poses)
            half_z = scene.objects[i].world_half_extents(poses[i].orientation)[2]
            x, y, z = self.rest_position()
            poses[i] = Pose((x, y, z - self.params.palm[2] / 2 - half_z - 0.001),
                            poses[i].orientation)
            scene = Scene(scene.objects, tuple(poses), scene.table)
        super().build(scene)
        c = self.client
        pb.resetBasePositionAndOrientation(self.hand, self.rest_position(), [0, 0, 0, 1],
                                           physicsClientId=c)
        pb.resetBaseVelocity(self.hand, [0, 0, 0], [0, 0, 0], physicsClientId=c)
        self._pivot = np.array(self.rest_position())
        pb.changeConstraint(self._motor, self.rest_position(), maxForce=self.params.max_force,
                            physicsClientId=c)
        if held is not None:
            self._attach(scene.index(held))

    def scene(self) -> Scene:
        """The objects where they are now."""
        return Scene(self.objects, tuple(self.poses()), self.table)

    def index(self, name: str) -> int:
        return self.scene_index[name]

    @property
    def scene_index(self) -> dict[str, int]:
        return {o.name: i for i, o in enumerate(self.objects or ())}

    @property
    def held_name(self) -> str | None:
        return None if self.held is None else self.objects[self.held].name

    def watch(self, callback: Callable[[ManipulationWorld], None] | None, every: int = 48
              ) -> None:
        """Call ``callback(world)`` every ``every`` physics steps from now on (48: five times a
        simulated second), e.g. to film the hand's motion; ``None`` stops watching."""
        if every < 1:
            raise ValueError(f"watch every >= 1 physics steps, got {every}")
        self._watcher, self._watch_every, self._clock = callback, every, 0

    def step(self, n: int = 1) -> None:
        for _ in range(n):
            super().step()
            if self._watcher is not None:
                self._clock += 1
                if self._clock % self._watch_every == 0:
                    self._watcher(self)

    # ---- the primitives ------------------------------------------------------------------

    def close_hand_around(self, name: str) -> PrimitiveResult:
        """closeHandAround(X); see the module docstring for when it succeeds."""
        i, p = self._object(name), self.params
        self._steps = 0
        if self.objects[i].static:
            return self._finish("closeHandAround", name, False, "fixtures cannot be grasped")
        if self.held is not None:
            return self._finish("closeHandAround", name, False, "the hand is not empty")
        centre = np.asarray(self._aabb(self.bodies[i])).mean(axis=0)
        if centre[2] < -p.reachable_depth:
            return self._finish("closeHandAround", name, False, "out of reach")
        xy = centre[:2] + self.rng.normal(0.0, p.grasp_error, 2)
        self._travel(xy)
        top = self._aabb(self.bodies[i])[1][2]
        touched = self._descend(top + p.palm[2] / 2 - p.press)
        success, reason = True, ""
        if self.bodies[i] not in touched:
            success, reason = False, "the palm did not reach it"
        elif grip_width(self.objects[i], self._orientation(i)) > p.max_width:
            success, reason = False, "too wide for the hand"
        else:
            slip = p.slip_probability + (p.ball_slip_extra if self.objects[i].kind == "ball" else 0)
            if self.rng.random() < slip:
                success, reason = False, "it slipped"
        if success:
            self._attach(i)
        self._lift()
        return self._finish("closeHandAround", name, success, reason)

    def open_hand_over(self, name: str) -> PrimitiveResult:
        """openHandOver(Y): release what the hand holds above Y."""
        j = self._object(name)
        self._steps = 0
        if self.held is None:
            return self._finish("openHandOver", name, False, "the hand is empty")
        if j == self.held:
            return self._finish("openHandOver", name, False, "it is in the hand")
        (lo, hi) = self._aabb(self.bodies[j])
        xy = (self.release_point(name) if self.objects[j].kind == "tray"
              else (np.asarray(lo[:2]) + np.asarray(hi[:2])) / 2)
        return self._release_above(xy, hi[2], "openHandOver", name)

    def release_point(self, tray: str) -> np.ndarray:
        """Where the held object fits in a tray: the point of the tray's inner footprint
        (less the object's own half extents and ``tray_margin``) whose footprint is farthest
        from those of the objects already over the tray. In an empty tray, the corner nearest
        the hand: a tray filled corner by corner holds four of the largest objects, one whose
        first object sits at its centre holds one."""
        j = self._object(tray)
        if self.objects[j].kind != "tray":
            raise ValueError(f"{tray} is a {self.objects[j].kind}, not a tray: only trays have "
                             "room to release into")
        if self.held is None:
            raise ValueError("the hand holds nothing to release")
        scene = self.scene()
        spec, pose = scene.objects[j], scene.poses[j]
        centre, outer = np.asarray(pose.position[:2]), np.asarray(spec.size[:2]) / 2
        lo, hi = self._aabb(self.bodies[self.held])
        own = (np.asarray(hi[:2]) - np.asarray(lo[:2])) / 2
        over = [k for k, o in enumerate(scene.objects) if not o.static and k != self.held
                and np.all(np.abs(np.asarray(scene.poses[k].position[:2]) - centre) <= outer)]
        room = outer - TRAY_WALL - own - self.params.tray_margin
        return freest_point(centre, room, own, *footprints(scene, over),
                            prefer=self._hand_position()[:2])

    def open_hand_at(self, position: tuple[float, float]) -> PrimitiveResult:
        """openHandAt(x, y): release what the hand holds above a point of the table."""
        self._steps = 0
        target = f"({position[0]:.3f}, {position[1]:.3f})"
        if self.held is None:
            return self._finish("openHandAt", target, False, "the hand is empty")
        return self._release_above(np.asarray(position, dtype=float), 0.0, "openHandAt",
                                   target)

    # ---- motion --------------------------------------------------------------------------

    def _release_above(self, xy: np.ndarray, surface: float, primitive: str, target: str
                       ) -> PrimitiveResult:
        p = self.params
        xy = xy + self.rng.normal(0.0, p.release_error, 2)
        self._travel(xy)
        hand_z = self._hand_position()[2]
        bottom = self._aabb(self.bodies[self.held])[0][2]
        self._descend(surface + p.drop_height + (hand_z - bottom))
        self._release()
        self._lift()
        return self._finish(primitive, target, True)

    def _travel(self, xy: np.ndarray) -> None:
        """Lift to the travel height, then move there above ``xy``."""
        self._lift()
        self._move(np.array([xy[0], xy[1], self.params.travel_height]), self.params.speed)

    def _lift(self) -> None:
        here = self._hand_position()
        self._move(np.array([here[0], here[1], self.params.travel_height]), self.params.speed)

    def _descend(self, z: float) -> set[int]:
        """Lower the hand towards palm height ``z``, stopping at the first touch; the bodies
        the palm (or what it holds) touches."""
        p = self.params
        here = self._hand_position()
        slow_from = z + p.approach
        if here[2] > slow_from:
            touched = self._move(np.array([here[0], here[1], slow_from]), p.speed,
                                 stop_on_touch=True)
            if touched:
                return touched
        return self._move(np.array([here[0], here[1], z]), p.approach_speed, stop_on_touch=True)

    def _move(self, goal: np.ndarray, speed: float, stop_on_touch: bool = False) -> set[int]:
        """Drive the constraint's pivot in a straight line at ``speed``, stepping physics."""
        c, p = self.client, self.params
        start = self._pivot
        n = max(1, math.ceil(np.linalg.norm(goal - start) / (speed * self.time_step)))
        touched: set[int] = set()
        for k in range(1, n + 1):
            self._pivot = start + (goal - start) * k / n
            pb.changeConstraint(self._motor, self._pivot.tolist(), maxForce=p.max_force,
                                physicsClientId=c)
            self.step()
            self._steps += 1
            if stop_on_touch:
                touched = self._touching()
                if touched:
                    self._pivot = np.asarray(self._hand_position(), dtype=float)
                    pb.changeConstraint(self._motor, self._pivot.tolist(),
                                        maxForce=p.max_force, physicsClientId=c)
                    break
        return touched

    def _touching(self) -> set[int]:
        c = self.client
        bodies = {pt[2] for pt in pb.getContactPoints(bodyA=self.hand, physicsClientId=c)}
        if self.held is not None:
            held = self.bodies[self.held]
            bodies |= {pt[2] for pt in pb.getContactPoints(bodyA=held, physicsClientId=c)}
            bodies -= {held, self.hand}
        return bodies

    # ---- grasping ------------------------------------------------------------------------

    def _attach(self, i: int) -> None:
        c = self.client
        hp, hq = pb.getBasePositionAndOrientation(self.hand, physicsClientId=c)
        op, oq = pb.getBasePositionAndOrientation(self.bodies[i], physicsClientId=c)
        inv_p, inv_q = pb.invertTransform(hp, hq)
        rel_p, rel_q = pb.multiplyTransforms(inv_p, inv_q, op, oq)
        self._grip = pb.createConstraint(self.hand, -1, self.bodies[i], -1, pb.JOINT_FIXED,
                                         [0, 0, 0], rel_p, [0, 0, 0], rel_q,
                                         physicsClientId=c)
        pb.changeConstraint(self._grip, maxForce=self.params.max_force * 10,
                            physicsClientId=c)
        pb.setCollisionFilterPair(self.hand, self.bodies[i], -1, -1, 0, physicsClientId=c)
        self.held = i

    def _release(self) -> None:
        if self._grip >= 0:
            pb.removeConstraint(self._grip, physicsClientId=self.client)
            pb.setCollisionFilterPair(self.hand, self.bodies[self.held], -1, -1, 1,
                                      physicsClientId=self.client)
        self._grip, self.held = -1, None

    # ---- reading -------------------------------------------------------------------------

    def _finish(self, primitive: str, target: str, success: bool, reason: str = ""
                ) -> PrimitiveResult:
        settled, steps = wait_until_settled(self, self.params.settle,
                                            self.params.max_settle_steps)
        return PrimitiveResult(primitive, target, success, reason, self._steps + steps,
                               settled)

    def _object(self, name: str) -> int:
        index = self.scene_index
        if name not in index:
            raise KeyError(f"no object {name!r} in the scene; objects: {', '.join(index)}")
        return index[name]

    def _hand_position(self) -> tuple[float, float, float]:
        return pb.getBasePositionAndOrientation(self.hand, physicsClientId=self.client)[0]

    def _aabb(self, body: int):
        return pb.getAABB(body, physicsClientId=self.client)

    def _orientation(self, i: int) -> tuple[float, ...]:
        return pb.getBasePositionAndOrientation(self.bodies[i], physicsClientId=self.client)[1]


def grip_width(spec, orientation) -> float:
    """The width a hand closing from above must span: the smaller extent along the object's
    two most horizontal axes (a ball's diameter)."""
    if spec.kind == "ball":
        return spec.size[0]
    R = quaternions.matrix(orientation)
    horizontal = np.argsort(np.abs(R[2, :]))[:2]  # local axes least aligned with world z
    return float(min(spec.size[k] for k in horizontal))
