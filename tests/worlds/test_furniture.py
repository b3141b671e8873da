"""Furniture with locks: a lock blocks motion until its master unlocks it, key windows keep away
from the range ends, random environments."""

import numpy as np
import pytest

from worlds.furniture import FurnitureWorld, random_environment


def test_locks_block_motion_until_the_master_unlocks(world):
    world.reset(np.zeros(4))
    assert world.locked(0) and not world.locked(2)  # the handle starts at its unlocking end
    world.move_to([np.radians(90), 0.0, 0.2, 0.0])
    q = world.configuration()
    assert q[0] < 0.01 and q[2] > 0.15  # the door did not move; the drawer did
    world.move_to([0.0, np.radians(70), q[2], np.radians(60)])  # key into its window
    assert not world.locked(0) and world.locked(2)  # the handle left its end
    world.move_to([np.radians(90), np.radians(70), 0.0, np.radians(60)])
    q = world.configuration()
    assert q[0] > np.radians(80) and q[2] > 0.15  # the door opens; the drawer stays out
    assert world.masters() == [1, None, 3, None]


def test_key_windows_keep_away_from_the_range_ends():
    from worlds.furniture import KEY_MARGIN, KEY_WINDOW, random_piece

    for seed in range(200):
        piece = random_piece("cupboard-lock", (0, 0, 0), np.random.default_rng(seed))
        lo, hi = piece.unlock
        assert hi - lo == pytest.approx(KEY_WINDOW)
        assert lo >= KEY_MARGIN - 1e-12 and hi <= np.radians(180) - KEY_MARGIN + 1e-12


def test_random_environments_have_six_joints():
    pieces = random_environment(np.random.default_rng(3))
    assert len(pieces) == 3
    with FurnitureWorld(pieces) as w:
        assert w.n_joints == 6 and len(w.positions()) == 6
