"""What every benchmark shares: its command line (:class:`BenchmarkParser`: ``--out`` for the
record, ``--quick``, ``--seed``), timing (:class:`Stopwatch`, :func:`time_calls`,
:func:`calls_per_second`) and the JSON record of a run (:class:`BenchmarkRun`: name,
arguments, figures, machine, commit, time)."""

from .options import BenchmarkParser
from .record import (
    BenchmarkRun,
    append_json_line,
    checkout_state,
    machine,
    plain,
)
from .timing import Stopwatch, Timing, calls_per_second, time_calls

__all__ = ["BenchmarkParser", "BenchmarkRun", "Stopwatch", "Timing", "append_json_line",
           "calls_per_second", "checkout_state", "machine", "plain",
           "time_calls"]
