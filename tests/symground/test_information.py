"""Information measures: log weights normalised along an axis."""

import numpy as np
import pytest


def test_normalize_log_along_the_given_axis():
    """Rows of log weights normalised along axis 1 sum to one each, whatever their scale.
    Catches a shift by the largest weight of the whole array (a row far below it underflows
    to nothing)."""
    from symground.information import normalize_log

    w = np.array([[0.0, np.log(3.0)], [-2000.0, -2000.0 + np.log(3.0)]])
    assert normalize_log(w, axis=1) == pytest.approx(np.array([[0.25, 0.75], [0.25, 0.75]]))
