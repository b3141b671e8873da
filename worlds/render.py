"""Pictures of scenes: pybullet's CPU renderer from a documented camera, saved as PNG."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pybullet as pb

from .scene import Scene
from .world import TabletopWorld


@dataclass(frozen=True)
class Camera:
    """A camera looking at ``target`` from ``distance`` m, turned ``yaw`` degrees about the
    vertical and tilted ``pitch`` degrees (negative: looking down), with a vertical field of
    view of ``fov`` degrees. The default shows an 0.8 m table from the front left."""

    target: tuple[float, float, float] = (0.0, 0.0, 0.0)
    distance: float = 1.1
    yaw: float = 35.0
    pitch: float = -40.0
    fov: float = 50.0
    width: int = 480
    height: int = 360

    def matrices(self):
        view = pb.computeViewMatrixFromYawPitchRoll(self.target, self.distance, self.yaw,
                                                    self.pitch, 0.0, 2)
        projection = pb.computeProjectionMatrixFOV(self.fov, self.width / self.height,
                                                   0.01, 10.0)
        return view, projection


def render(scene: Scene, camera: Camera = Camera(), world: TabletopWorld | None = None
           ) -> np.ndarray:
    """An RGB image (height, width, 3) of the scene."""
    if world is None:
        with TabletopWorld() as own:
            return render(scene, camera, own)
    world.build(scene)
    view, projection = camera.matrices()
    return world.camera_image(camera.width, camera.height, view, projection)


def save_png(image: np.ndarray, path: str | Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import image as mpimg

    path = Path(path)
    mpimg.imsave(path, image)
    return path
