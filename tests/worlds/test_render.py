"""Pictures of scenes: renders, captions and strips, and a question's picture framed on its
objects."""

import numpy as np

from worlds import ObjectSpec, PoolRequest, Pose, Scene, TabletopWorld, render, sample_pool


def test_render_shows_the_scene(tmp_path):
    pool = sample_pool(PoolRequest(count=2, n_objects=4, seed=1)).scenes
    a, b = render(pool[0]), render(pool[1])
    assert a.shape == (360, 480, 3) and a.std() > 10
    assert np.abs(a.astype(int) - b.astype(int)).mean() > 0.5


def test_captions_are_cut_to_the_frame_and_strips_hold_tiles_of_any_height():
    """Catches a caption that loops for ever on a narrow frame (cutting "…" to "…"), and a
    strip sized by its first tile, which crops a taller (two-line) one."""
    import io

    from PIL import Image

    from worlds.render import captioned, strip_png

    narrow = captioned(np.zeros((10, 8, 3), np.uint8), "a long caption")
    assert narrow.shape[1] == 8
    one, two = np.zeros((20, 30, 3), np.uint8), np.zeros((20, 30, 3), np.uint8)
    sheet = Image.open(io.BytesIO(strip_png([one, two], ["one line", "two\nlines"],
                                            columns=2)))
    assert sheet.size[1] == captioned(two, "two\nlines").shape[0]


def test_a_questions_picture_is_framed_on_its_objects_outlined_and_named():
    """Catches a question's picture in the fixed wide view (the objects in question small at
    the table's edge), one without the outline of the objects in question, or an outline of
    the wrong objects."""
    from worlds.render import HIGHLIGHT, Camera, focus_camera, highlighted

    box = ObjectSpec("o1", "box", (0.05,) * 3, (0.85, 0.2, 0.2, 1.0))
    ball = ObjectSpec("o2", "ball", (0.05,) * 3, (0.2, 0.45, 0.85, 1.0))
    far = ObjectSpec("o3", "box", (0.05,) * 3, (0.2, 0.7, 0.3, 1.0))
    scene = Scene((box, ball, far), (Pose((0.3, 0.3, 0.025)), Pose((0.3, 0.22, 0.025)),
                                     Pose((-0.3, -0.3, 0.025))))
    camera = focus_camera(scene, ["o1", "o2"])
    assert np.allclose(camera.target[:2], (0.3, 0.26), atol=0.01)
    assert camera.distance < Camera().distance / 2
    with TabletopWorld() as world:
        wide = world_mask(world, scene, Camera())
        near = world_mask(world, scene, camera)
        picture = highlighted(scene, {"o1": "o1: red box", "o2": "o2: blue ball"}, world=world)
    assert (near == 0).sum() > 4 * (wide == 0).sum()  # framed: the box is far larger
    outline = np.all(picture == HIGHLIGHT, axis=-1)
    rows, cols = np.nonzero(outline)
    assert outline.sum() > 100
    # the outline lies around the two objects (not around o3, out of the picture here)
    objects = np.isin(near, (0, 1))
    grown = np.zeros_like(objects)
    r, c = np.nonzero(objects)
    grown[max(r.min() - 30, 0):r.max() + 4, max(c.min() - 4, 0):c.max() + 5] = True
    assert grown[rows, cols].mean() > 0.6 and not (near == 2).any()


def world_mask(world, scene, camera):
    world.build(scene)
    view, projection = camera.matrices()
    return world.camera_image_and_mask(camera.width, camera.height, view, projection)[1]
