"""The features of objects and of pairs."""

import numpy as np
import pytest

from symground.grounding import scene_samples
from worlds import ObjectSpec, Pose, Scene

A = ObjectSpec("a", "box", (0.05, 0.05, 0.05))
B = ObjectSpec("b", "cylinder", (0.04, 0.04, 0.1))


def test_features_of_objects_and_pairs():
    lying = (0.7071067811865476, 0.0, 0.0, 0.7071067811865476)  # 90 degrees about x
    scene = Scene((A, B), (Pose((0.1, 0.0, 0.025)), Pose((0.0, 0.0, 0.02), lying)))
    X1, g1 = scene_samples(scene, 1)
    assert g1 == [("a",), ("b",)]
    assert np.allclose(X1[0, :3], [0.1, 0, 0.025]) and np.allclose(X1[0, 3:6], [0, 0, 1])
    assert np.allclose(X1[1, 6:9], [0.04, 0.1, 0.04])  # world extents of the lying cylinder
    X2, g2 = scene_samples(scene, 2)
    assert g2 == [("a", "b"), ("b", "a")]
    pair = X2[0, 18:]
    assert np.allclose(pair[:3], [0.1, 0, 0.005]) and pair[3] == pytest.approx(np.hypot(0.1,
                                                                                        0.005))
    assert pair[7] == pytest.approx(1.0)  # the main axes are perpendicular
    assert np.allclose(X2[1, 18:21], -pair[:3])
