"""Scenes as plain values: a table, objects (boxes, balls, cylinders, trays) and their poses.

A scene serialises to JSON and rebuilds exactly (floats are written with full precision).
Sizes are the object's extents along its own x, y and z axes, in metres: a box's edges; a
ball's diameter three times; a cylinder's diameter, diameter and height (its axis is its
z-axis); a tray's outer width, depth and wall height. The z-axis is each object's main axis.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field

import numpy as np

from cliargs import FileError, read_text, write_atomic

from . import quaternions

KINDS = ("box", "ball", "cylinder", "tray")
TRAY_WALL = 0.01  # thickness of a tray's base and walls (m)


@dataclass(frozen=True)
class ObjectSpec:
    """What an object is: its kind, size (m), colour (RGBA in [0, 1]) and mass (kg)."""

    name: str
    kind: str
    size: tuple[float, float, float]
    color: tuple[float, float, float, float] = (0.6, 0.6, 0.6, 1.0)
    mass: float = 0.2

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"object {self.name}: unknown kind {self.kind!r}; "
                             f"expected one of {', '.join(KINDS)}")
        object.__setattr__(self, "size", tuple(float(s) for s in self.size))
        object.__setattr__(self, "color", tuple(float(c) for c in self.color))
        if len(self.size) != 3 or min(self.size) <= 0:
            raise ValueError(f"object {self.name}: size must be three positive extents, "
                             f"got {self.size}")

    @property
    def static(self) -> bool:
        """Trays are fixtures: they do not move."""
        return self.kind == "tray"

    def local_half_extents(self) -> np.ndarray:
        return np.asarray(self.size) / 2.0

    def world_half_extents(self, orientation) -> np.ndarray:
        """Half extents of the axis-aligned bounding box in the world frame."""
        if self.kind == "ball":
            return np.full(3, self.size[0] / 2.0)
        R = quaternions.matrix(orientation)
        if self.kind == "cylinder":
            r, h = self.size[0] / 2.0, self.size[2] / 2.0
            axis = np.abs(R[:, 2])
            return axis * h + r * np.sqrt(np.maximum(0.0, 1.0 - axis**2))
        return np.abs(R) @ self.local_half_extents()

    def to_dict(self) -> dict:
        return {"name": self.name, "kind": self.kind, "size": list(self.size),
                "color": list(self.color), "mass": self.mass}

    @classmethod
    def from_dict(cls, d: dict) -> ObjectSpec:
        return cls(d["name"], d["kind"], tuple(d["size"]), tuple(d.get("color", (0.6,) * 3
                                                                           + (1.0,))),
                   float(d.get("mass", 0.2)))


@dataclass(frozen=True)
class Table:
    """A table top of ``width`` x ``depth`` metres with its surface at z = 0."""

    width: float = 0.8
    depth: float = 0.8
    thickness: float = 0.04

    def to_dict(self) -> dict:
        return {"width": self.width, "depth": self.depth, "thickness": self.thickness}


@dataclass(frozen=True)
class Pose:
    """Position (m) and orientation (quaternion x, y, z, w) of an object's centre."""

    position: tuple[float, float, float]
    orientation: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)

    def __post_init__(self) -> None:
        object.__setattr__(self, "position", tuple(float(v) for v in self.position))
        object.__setattr__(self, "orientation", tuple(float(v) for v in self.orientation))

    def to_dict(self) -> dict:
        return {"position": list(self.position), "orientation": list(self.orientation)}

    @classmethod
    def from_dict(cls, d: dict) -> Pose:
        return cls(tuple(d["position"]), tuple(d["orientation"]))


@dataclass(frozen=True)
class Scene:
    """Objects with their poses on a table."""

    objects: tuple[ObjectSpec, ...]
    poses: tuple[Pose, ...]
    table: Table = field(default_factory=Table)

    def __post_init__(self) -> None:
        object.__setattr__(self, "objects", tuple(self.objects))
        object.__setattr__(self, "poses", tuple(self.poses))
        if len(self.objects) != len(self.poses):
            raise ValueError(f"{len(self.objects)} objects but {len(self.poses)} poses")
        names = [o.name for o in self.objects]
        if len(set(names)) != len(names):
            raise ValueError(f"object names must be unique, got {names}")

    def __len__(self) -> int:
        return len(self.objects)

    def index(self, name: str) -> int:
        for i, o in enumerate(self.objects):
            if o.name == name:
                return i
        raise KeyError(f"no object {name!r} in the scene; objects: "
                       f"{', '.join(o.name for o in self.objects)}")

    def positions(self) -> np.ndarray:
        return np.array([p.position for p in self.poses])

    def orientations(self) -> np.ndarray:
        return np.array([p.orientation for p in self.poses])

    def to_dict(self) -> dict:
        return {"table": self.table.to_dict(), "objects": [o.to_dict() for o in self.objects],
                "poses": [p.to_dict() for p in self.poses]}

    @classmethod
    def from_dict(cls, d: dict) -> Scene:
        try:
            return cls(tuple(ObjectSpec.from_dict(o) for o in d["objects"]),
                       tuple(Pose.from_dict(p) for p in d["poses"]),
                       Table(**d.get("table", {})))
        except (KeyError, TypeError) as e:
            raise ValueError(f"not a scene: missing or malformed field {e}") from None

    def to_json(self) -> str:
        return json.dumps(self.to_dict())

    @classmethod
    def from_json(cls, text: str) -> Scene:
        return cls.from_dict(json.loads(text))


def read_pool(path) -> list[Scene]:
    """Scenes from a JSON-lines file (one scene per line), or a single scene's JSON file; a
    file that holds no scenes is a :class:`SceneFileError` at its line and column."""
    text = read_text(path)
    stripped = text.strip()
    if not stripped:
        raise SceneFileError.at(path, 0, 0, "empty file, expected scenes (JSON lines)")
    if "\n" not in stripped:
        return [_parse(path, 1, stripped)]
    try:
        whole = json.loads(stripped)
    except json.JSONDecodeError:
        pass
    else:  # one scene written over several lines
        return [_scene(path, 1, whole)]
    return [_parse(path, n, line) for n, line in enumerate(text.splitlines(), start=1)
            if line.strip()]


class SceneFileError(FileError):
    """A scene or pool file that cannot be read, at its place: ``FILE:LINE:COL: error: ...``
    (the toolkit's one order of the prefix; exit status 1 on the command line)."""


def _parse(path, line: int, text: str) -> Scene:
    try:
        value = json.loads(text)
    except json.JSONDecodeError as e:
        raise SceneFileError.at(path, line, e.colno, f"not JSON: {e.msg}") from None
    return _scene(path, line, value)


def _scene(path, line: int, value) -> Scene:
    if not isinstance(value, dict):
        raise SceneFileError.at(path, line, 0, f"expected a scene (a JSON object), found "
                             f"{type(value).__name__}")
    try:
        return Scene.from_dict(value)
    except KeyError as e:
        raise SceneFileError.at(path, line, 0, f"not a scene: no {e.args[0]!r}") from None
    except (ValueError, TypeError, AttributeError, IndexError) as e:
        message = str(e) if str(e).startswith("not a scene") else f"not a scene: {e}"
        raise SceneFileError.at(path, line, 0, message) from None


def write_pool(scenes, path) -> None:
    from pathlib import Path

    write_atomic(Path(path), "".join(s.to_json() + "\n" for s in scenes))
