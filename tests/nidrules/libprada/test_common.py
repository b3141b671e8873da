"""What libPRADA's readers share: no text makes them fail with anything but a FileError."""

import contextlib

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from nidrules import FileError, libprada

LP_TOKENS = ["ACTION:", "CONTEXT:", "OUTCOMES:", "--", "<noise>", "<no-change>", "on(X Y)",
             "-on(1,2)", "grab(X)", "0.5", "size(1)=2", "\n", " ", "#", "default()", "x",
             "0", "1", "2", "3", "4", "5", "sum", "count", "integers", "<--", "Sum", "Num",
             "[60 61]", "function_difference", "primitive", "binary", "REWARD", "7", "s()"]


@settings(max_examples=300, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.sampled_from(LP_TOKENS), max_size=30))
def test_libprada_readers_only_raise_input_errors(tokens):
    text = " ".join(tokens)
    for read in (libprada.read_rules, libprada.read_state, libprada.read_data,
                 libprada.read_symbols, libprada.read_reward):
        with contextlib.suppress(FileError):
            read(text, "fuzz.dat")
