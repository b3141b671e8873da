"""Features of objects and object pairs in scenes (thesis Sec. 5.6.1), vectorised over pools.

Per object (9 numbers): the centre position (x, y, z), the main axis (the object's z-axis in
the world, its sign chosen so that it points up) and the size (the world-frame extents of its
bounding box). Per ordered pair (X, Y) (8 numbers): the position difference X - Y, the distance
between the centres, the size difference X - Y and the sine of the angle between the main axes.
A unary sample is the object's features. A binary sample is one of :data:`FEATURE_SETS`:

* ``objects-pairs``: the features of X, of Y and of the pair (26 numbers);
* ``pairs``: the pair's alone (8), the relation's features as Sec. 5.6.1 names them;
* ``mirrored-pairs``: the pair's with the horizontal position difference in absolute value
  (8): a relation on a table has no preferred horizontal side, so an object 5 cm left of a
  tray's centre and one 5 cm right of it are the same sample, and a classifier need not learn
  each side from its own examples.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from worlds import Scene

OBJECT_FEATURES = 9
PAIR_FEATURES = 8
FEATURE_SETS = ("objects-pairs", "pairs", "mirrored-pairs")


def object_features(scene: Scene) -> np.ndarray:
    """(n, 9) features of every object of a scene."""
    positions = scene.positions()
    axes = Rotation.from_quat(scene.orientations()).as_matrix()[:, :, 2]
    axes = axes * np.where(axes[:, 2:3] < 0, -1.0, 1.0)
    sizes = np.array([2 * o.world_half_extents(p.orientation)
                      for o, p in zip(scene.objects, scene.poses, strict=True)])
    return np.hstack([positions, axes, sizes])


def pair_features(objects: np.ndarray, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """(m, 8) features of the ordered pairs (i[k], j[k]) from per-object features."""
    a, b = objects[i], objects[j]
    delta = a[:, :3] - b[:, :3]
    distance = np.linalg.norm(delta, axis=1, keepdims=True)
    cos = np.clip(np.abs(np.sum(a[:, 3:6] * b[:, 3:6], axis=1, keepdims=True)), 0.0, 1.0)
    return np.hstack([delta, distance, a[:, 6:9] - b[:, 6:9], np.sqrt(1.0 - cos**2)])


@dataclass(frozen=True)
class Samples:
    """Feature vectors of groundings: ``X[k]`` describes ``groundings[k]`` of
    ``scenes[scene[k]]``."""

    X: np.ndarray
    scene: np.ndarray
    groundings: list[tuple[str, ...]]

    def __len__(self) -> int:
        return len(self.X)


def binary_width(features: str) -> int:
    """The length of a binary sample of a feature set."""
    return 2 * OBJECT_FEATURES + PAIR_FEATURES if features == "objects-pairs" else PAIR_FEATURES


def binary_samples(objects: np.ndarray, i: np.ndarray, j: np.ndarray,
                   features: str = "objects-pairs") -> np.ndarray:
    """The binary samples of the ordered pairs (i[k], j[k]) in a feature set."""
    if features not in FEATURE_SETS:
        raise ValueError(f"unknown feature set {features!r}; expected one of "
                         f"{', '.join(FEATURE_SETS)}")
    pairs = pair_features(objects, i, j)
    if features == "objects-pairs":
        return np.hstack([objects[i], objects[j], pairs])
    if features == "mirrored-pairs":
        pairs[:, :2] = np.abs(pairs[:, :2])
    return pairs


def scene_samples(scene: Scene, arity: int, second_kind: str | None = None,
                  features: str = "objects-pairs") -> tuple[np.ndarray, list[tuple[str, ...]]]:
    """The samples of one scene: every object (arity 1) or every ordered pair of distinct
    objects (arity 2, in the feature set ``features``; with ``second_kind``, only pairs whose
    second object is of that kind, e.g. ``tray`` for ``inside``). Trays, fixtures, are never a
    first argument."""
    feats = object_features(scene)
    names = [o.name for o in scene.objects]
    kinds = [o.kind for o in scene.objects]
    if arity == 1:
        keep = [k for k in range(len(names)) if kinds[k] != "tray"]
        return feats[keep], [(names[k],) for k in keep]
    pairs = [(a, b) for a in range(len(names)) for b in range(len(names)) if a != b
             and (second_kind is None or kinds[b] == second_kind) and kinds[a] != "tray"]
    if not pairs:
        return np.zeros((0, binary_width(features))), []
    i, j = np.array([p[0] for p in pairs]), np.array([p[1] for p in pairs])
    return binary_samples(feats, i, j, features), [(names[a], names[b]) for a, b in pairs]


def pool_samples(scenes: Sequence[Scene], arity: int, second_kind: str | None = None,
                 features: str = "objects-pairs") -> Samples:
    """All samples of a pool of scenes, stacked."""
    blocks, index, groundings = [], [], []
    for k, scene in enumerate(scenes):
        X, g = scene_samples(scene, arity, second_kind, features)
        blocks.append(X)
        index.extend([k] * len(g))
        groundings.extend(g)
    width = OBJECT_FEATURES if arity == 1 else binary_width(features)
    X = np.vstack(blocks) if blocks else np.zeros((0, width))
    return Samples(X, np.array(index, dtype=int), groundings)
