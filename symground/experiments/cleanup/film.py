"""Stage 3 of one condition in pictures: a strip of stills, one per step, and a film of the
hand moving within each primitive (run 0 of the cleanup keeps both)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from worlds import Camera, Scene
from worlds.hand import ManipulationWorld
from worlds.render import captioned, gif, snapshot, strip_png
from worlds.sampler import color_name

from ...cleanup.stages import outcome_caption

EPISODE_CAMERA = Camera(width=240, height=180, distance=1.0, pitch=-50.0)


@dataclass
class EpisodeFilm:
    """Stage 3 of one condition in pictures (an :class:`EpisodeObserver`): a still after
    each step for the strip, and for the GIF the hand's motion within each primitive,
    filmed every ``every`` physics steps (0.2 simulated seconds) and shown at twice the
    speed, each frame captioned with its primitive, each step's end held for a second."""

    every: int = 48
    shown: float = 0.1  # seconds each filmed frame is shown
    held: float = 1.0  # seconds each step's end is shown
    stills: list = field(default_factory=list)
    frames: list = field(default_factory=list)
    seconds: list = field(default_factory=list)

    def _frame(self, world: ManipulationWorld, caption: str, seconds: float) -> np.ndarray:
        image = snapshot(world, EPISODE_CAMERA)
        self.frames.append(captioned(image, caption))
        self.seconds.append(seconds)
        return image

    def started(self, world: ManipulationWorld, tidy: int) -> None:
        caption = f"start\n{tidy} tidy"
        self.stills.append((self._frame(world, caption, self.held), caption))

    def acting(self, world: ManipulationWorld, step: int, action) -> None:
        caption = f"{step}. {action}\n..."
        world.watch(lambda w: self._frame(w, caption, self.shown), self.every)

    def finished(self, world: ManipulationWorld, row: dict) -> None:
        world.watch(None)
        caption = outcome_caption(row)
        self.stills.append((self._frame(world, caption, self.held), caption))


def film_files(film: EpisodeFilm, slug: str, name: str, start_from: str,
               start: Scene) -> dict[str, bytes]:
    """The strip (``SLUG/episode.png``) and the film (``SLUG/episode.gif``) of one
    condition's episode, titled with the condition and the start scene's objects."""
    images, captions = zip(*film.stills, strict=True)
    legend = ", ".join(f"{o.name} {color_name(o.color)} {o.kind}"
                       for o in start.objects if not o.static)
    strip = strip_png(list(images), list(captions),
                      title=f"{name}: PRADA from the perceived {start_from} ({legend})")
    return {f"{slug}/episode.png": strip, f"{slug}/episode.gif": gif(film.frames, film.seconds)}
