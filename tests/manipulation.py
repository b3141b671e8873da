"""The box, the ball and the blue tray that the tests of the hand and of the cleanup world
handle."""

from worlds import ObjectSpec
from worlds.cleanup import BLUE_TRAY

BOX = ObjectSpec("b", "box", (0.05, 0.05, 0.05), mass=0.1)
BALL = ObjectSpec("o", "ball", (0.05, 0.05, 0.05), mass=0.05)
TRAY = ObjectSpec(BLUE_TRAY, "tray", (0.2, 0.2, 0.05), mass=0.0)
