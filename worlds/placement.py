"""Where an object fits: the point of a rectangle that keeps it farthest from what already
stands there (a hand releasing into a tray, a robot clearing a spot on the table)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from .scene import Scene


def footprint_gaps(points: np.ndarray, own_half: np.ndarray, centres: np.ndarray,
                   halves: np.ndarray) -> np.ndarray:
    """(points, obstacles) signed gaps between axis-aligned footprints: an object of half
    extents ``own_half`` centred at each point against each obstacle; negative where they
    overlap (minus the depth of the shallower overlap)."""
    d = np.abs(points[:, None, :] - centres[None, :, :]) - (own_half + halves)[None, :, :]
    outside = np.linalg.norm(np.maximum(d, 0.0), axis=-1)
    return outside + np.minimum(d.max(axis=-1), 0.0)


def freest_point(centre: Sequence[float], half: Sequence[float], own_half: Sequence[float],
                 centres: np.ndarray, halves: np.ndarray, prefer: Sequence[float] | None = None,
                 grid: int = 9) -> np.ndarray:
    """The point of a ``grid`` x ``grid`` lattice over the rectangle ``centre`` +- ``half``
    whose footprint of half extents ``own_half`` has the largest gap to every obstacle
    footprint (``centres``, ``halves``: (k, 2) each); among equals (no obstacles: every point)
    the one nearest ``prefer`` (default: the centre)."""
    centre, half = np.asarray(centre, dtype=float), np.maximum(np.asarray(half, float), 0.0)
    axes = [np.linspace(c - h, c + h, grid) for c, h in zip(centre, half, strict=True)]
    points = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 2)
    centres = np.asarray(centres, dtype=float).reshape(-1, 2)
    gap = np.full(len(points), np.inf)
    if len(centres):
        gap = footprint_gaps(points, np.asarray(own_half, dtype=float), centres,
                             np.asarray(halves, dtype=float).reshape(-1, 2)).min(axis=1)
    best = np.flatnonzero(gap >= gap.max() - 1e-9) if np.isfinite(gap.max()) else \
        np.arange(len(points))
    target = centre if prefer is None else np.asarray(prefer, dtype=float)
    return points[best[np.argmin(np.linalg.norm(points[best] - target, axis=1))]]


def footprints(scene: Scene, indices: Sequence[int]) -> tuple[np.ndarray, np.ndarray]:
    """(centres, half extents) of the x-y bounding boxes of some objects of a scene."""
    centres = [scene.poses[k].position[:2] for k in indices]
    halves = [scene.objects[k].world_half_extents(scene.poses[k].orientation)[:2]
              for k in indices]
    return np.reshape(centres, (-1, 2)), np.reshape(halves, (-1, 2))
