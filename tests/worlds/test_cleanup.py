"""The cleanup world: its scenes and its oracle reward."""

from tests.manipulation import BALL, BOX, TRAY
from worlds import ObjectSpec, Pose, Scene
from worlds.cleanup import BLUE_TRAY, RED_TRAY, CleanupParams, cleanup_pool, cleanup_reward


def test_cleanup_scenes_and_reward():
    scenes = cleanup_pool(3, seed=1, params=CleanupParams(objects=4))
    for s in scenes:
        kinds = [o.kind for o in s.objects]
        assert kinds.count("tray") == 2 and len(kinds) == 6
        assert set(kinds) - {"tray"} <= {"ball", "box"}
        assert {BLUE_TRAY, RED_TRAY} <= {o.name for o in s.objects}
        assert cleanup_reward(s) == 0  # scattered on the table, none in a tray
    assert scenes[0].objects != scenes[1].objects  # a fresh object set per scene
    # one per object inside its own tray: a ball in the red tray earns nothing
    red = ObjectSpec(RED_TRAY, "tray", (0.2, 0.2, 0.05), mass=0.0)
    for ball_at, box_at, expected in (((-0.2, 0.0), (0.2, 0.0), 2),
                                      ((0.2, 0.0), (-0.2, 0.0), 0),
                                      ((-0.2, 0.0), (0.0, 0.3), 1)):
        s = Scene((BALL, BOX, TRAY, red),
                  (Pose((*ball_at, 0.036)), Pose((*box_at, 0.036)), Pose((-0.2, 0.0, 0.025)),
                   Pose((0.2, 0.0, 0.025))))
        assert cleanup_reward(s) == expected
