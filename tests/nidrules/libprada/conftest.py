"""The libPRADA signature that the tests of its rule, state and symbol files read with:
primitives, a function, actions, and derived predicates and functions."""

import pytest

from nidrules import libprada

SYMBOLS = """on 2 primitive binary
inhand 1 primitive binary
upright 1 primitive binary
table 1 primitive binary
size 1 primitive integers
grab 1 action binary
puton 1 action binary
clear 1 conjunction binary  <-- All Y  -on(Y X)
inhandNil 0 conjunction binary  <-- All X  -inhand(X)
above 2 transclosure binary <-- + on
height 1 count integers <-- Num Y  above(X Y)
"""


@pytest.fixture
def signature():
    """The signature of :data:`SYMBOLS`."""
    return libprada.read_symbols(SYMBOLS)
