"""Pictures of scenes: pybullet's CPU renderer from a documented camera, saved as PNG; strips
and animated GIFs of episodes."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ._pybullet import pb

if TYPE_CHECKING:
    from PIL import ImageFont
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
    return snapshot(world, camera)


def snapshot(world: TabletopWorld, camera: Camera = Camera()) -> np.ndarray:
    """An RGB image of the world as it is (a hand and what it holds included)."""
    view, projection = camera.matrices()
    return world.camera_image(camera.width, camera.height, view, projection)


def save_png(image: np.ndarray, path: str | Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import image as mpimg

    path = Path(path)
    mpimg.imsave(path, image)
    return path


def _font(size: int) -> ImageFont.FreeTypeFont:
    from PIL import ImageFont

    return ImageFont.load_default(size=size)


def captioned(image: np.ndarray, caption: str, size: int = 13) -> np.ndarray:
    """The image with a white caption bar above it (a line per line of the caption, each cut
    to the image's width)."""
    from PIL import Image, ImageDraw

    h, w = image.shape[:2]
    lines = caption.split("\n")
    bar = len(lines) * (size + 4) + 4
    canvas = Image.new("RGB", (w, h + bar), "white")
    canvas.paste(Image.fromarray(np.asarray(image, dtype=np.uint8)), (0, bar))
    draw, font = ImageDraw.Draw(canvas), _font(size)
    for k, line in enumerate(lines):
        if draw.textlength(line, font=font) > w - 6:  # cut, ending in an ellipsis
            while len(line) > 1 and draw.textlength(line + "…", font=font) > w - 6:
                line = line[:-1]
            line = line + "…"
        draw.text((3, 3 + k * (size + 4)), line, fill="black", font=font)
    return np.asarray(canvas)


def strip_png(frames: list[np.ndarray], captions: list[str], columns: int = 5,
              title: str = "") -> bytes:
    """Frames side by side in rows of ``columns``, each with its caption, under a title, as
    PNG bytes."""
    import io

    from PIL import Image, ImageDraw

    tiles = [captioned(f, c) for f, c in zip(frames, captions, strict=True)]
    h, w = max(t.shape[0] for t in tiles), max(t.shape[1] for t in tiles)
    rows, gap, top = -(-len(tiles) // columns), 4, 26 if title else 0
    sheet = Image.new("RGB", (columns * (w + gap) - gap, top + rows * (h + gap) - gap), "white")
    for k, tile in enumerate(tiles):
        sheet.paste(Image.fromarray(tile), ((k % columns) * (w + gap), top + (k // columns)
                                            * (h + gap)))
    if title:
        ImageDraw.Draw(sheet).text((4, 4), title, fill="black", font=_font(15))
    buffer = io.BytesIO()
    sheet.save(buffer, format="PNG", optimize=True)
    return buffer.getvalue()


def gif(frames: list[np.ndarray], seconds: float | list[float] = 0.8) -> bytes:
    """An animated GIF of the frames, as bytes; ``seconds`` each frame is shown (one number,
    or one per frame)."""
    import io

    from PIL import Image

    images = [Image.fromarray(np.asarray(f, dtype=np.uint8)) for f in frames]
    durations = ([int(1000 * t) for t in seconds] if isinstance(seconds, list)
                 else int(1000 * seconds))
    buffer = io.BytesIO()
    images[0].save(buffer, format="GIF", save_all=True, append_images=images[1:],
                   duration=durations, loop=0, optimize=False)
    return buffer.getvalue()
