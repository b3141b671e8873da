"""The quaternion helpers agree with scipy."""

import numpy as np


def test_quaternion_helpers_agree_with_scipy():
    """Catches a wrong component order (w first) or a product in the wrong order: the
    sampler's orientations would then be silently different rotations."""
    from scipy.spatial.transform import Rotation

    from worlds import quaternions

    rng = np.random.default_rng(3)
    for _ in range(20):
        a, b = quaternions.uniform(rng), quaternions.uniform(rng)
        assert np.isclose(np.linalg.norm(a), 1.0)
        np.testing.assert_allclose(quaternions.matrix(a), Rotation.from_quat(a).as_matrix(),
                                   atol=1e-12)
        product = (Rotation.from_quat(a) * Rotation.from_quat(b)).as_quat()
        mine = quaternions.multiply(a, b)
        np.testing.assert_allclose(mine * np.sign(mine[3]), product * np.sign(product[3]),
                                   atol=1e-12)
    for axis in "xyz":
        angle = rng.uniform(-np.pi, np.pi)
        np.testing.assert_allclose(quaternions.about_axis(axis, angle),
                                   Rotation.from_euler(axis, angle).as_quat(), atol=1e-12)
