"""Two boxes, and a scene of placed objects, for the tests of the pybullet world and the oracle."""

from worlds import ObjectSpec, Scene

BOX = ObjectSpec("a", "box", (0.05, 0.05, 0.05), mass=0.2)
BOX2 = ObjectSpec("b", "box", (0.06, 0.06, 0.04), mass=0.2)


def scene(*placed):
    return Scene(tuple(o for o, _ in placed), tuple(p for _, p in placed))
