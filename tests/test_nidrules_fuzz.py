"""Fuzz: no input text makes the parsers fail other than with an FileError."""

import contextlib

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from nidrules import FileError, libprada, parse_document

TOKENS = ["rule", "default", "state", "action", "goal", "goal sum", "objects", "predicates",
          "functions", "actions", "derived", "trajectory", "forall", "exists", "count", "not",
          "sum", "avg", "max", "reward", "any", "maximize", "avoid", "[", "]", "reals",
          "integer_set",
          "no change", "noise", "on", "inhand", "X", "Y", "a", "b", "12", "0.5", "1", "-",
          "->", "<-", "+", ":", ",", "(", ")", "{", "}", "/", "=", "<", "\n", " ", "#", "¬"]
LP_TOKENS = ["ACTION:", "CONTEXT:", "OUTCOMES:", "--", "<noise>", "<no-change>", "on(X Y)",
             "-on(1,2)", "grab(X)", "0.5", "size(1)=2", "\n", " ", "#", "default()", "x",
             "0", "1", "2", "3", "4", "5", "sum", "count", "integers", "<--", "Sum", "Num",
             "[60 61]", "function_difference", "primitive", "binary", "REWARD", "7", "s()"]


@settings(max_examples=400, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.sampled_from(TOKENS), max_size=40))
def test_language_parser_only_raises_input_errors(tokens):
    try:
        parse_document(" ".join(tokens), "fuzz.nid")
    except FileError as e:
        assert e.diagnostics and all(d.path == "fuzz.nid" for d in e.diagnostics)


@settings(max_examples=300, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.sampled_from(LP_TOKENS), max_size=30))
def test_libprada_readers_only_raise_input_errors(tokens):
    text = " ".join(tokens)
    for read in (libprada.read_rules, libprada.read_state, libprada.read_data,
                 libprada.read_symbols, libprada.read_reward):
        with contextlib.suppress(FileError):
            read(text, "fuzz.dat")
