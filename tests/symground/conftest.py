"""Data of the GP tests: 25 points in the unit cube, a smooth target with noise, and a class
label."""

import numpy as np
import pytest


@pytest.fixture
def data():
    rng = np.random.default_rng(0)
    X = rng.random((25, 3))
    return X, np.sin(5 * X[:, 0]) + 0.1 * rng.standard_normal(25), (X[:, 0] + X[:, 1] > 1)
