"""Where an object fits: the freest point of a rectangle."""

import numpy as np
import pytest


def test_the_freest_point_keeps_away_from_what_stands_there():
    from worlds.placement import freest_point
    # an empty rectangle: its centre; one obstacle at the left: the right edge
    assert np.allclose(freest_point((0, 0), (0.1, 0.1), (0.02, 0.02), [], []), [0, 0])
    right = freest_point((0, 0), (0.1, 0.1), (0.02, 0.02), [[-0.08, 0.0]], [[0.03, 0.03]])
    assert right[0] == pytest.approx(0.1)
    # two obstacles in opposite corners: a free corner, not the centre between them
    corner = freest_point((0, 0), (0.1, 0.1), (0.02, 0.02), [[-0.1, -0.1], [0.1, 0.1]],
                          [[0.03, 0.03]] * 2)
    assert abs(corner[0]) == pytest.approx(0.1) and corner[0] == -corner[1]
