"""The command lines' shared conventions, below all four packages (``nidrules``, ``prada``,
``worlds`` and ``symground`` import it; it imports none of them):

* :mod:`cliargs.errors`: the errors a person can act on, :class:`ConfigError` (a value that
  cannot be used) and :class:`FileError` (a file's contents, with every :class:`Diagnostic`
  at ``FILE:LINE:COL`` and a caret);
* :mod:`cliargs.values`: argparse value types that refuse bad values with the flag's name,
  ``--jobs`` beyond the machine's cores capped with a note;
* :mod:`cliargs.files`: file names checked before any work (too long, in ``/proc``, a folder
  where a file was expected), :func:`read_text`, which reads a text file or says why it is
  none, and :func:`write_atomic`;
* :mod:`cliargs.command`: parsers that take no abbreviated flags, show every default once and
  check options that relate (``Parser.add_check``) before any work, and the one handler,
  :func:`run_command`, with the exit statuses of the README's contract;
* :mod:`cliargs.settings`: configurations as frozen dataclasses whose fields declare their
  options, with their JSON and the identity of a run.
"""

from .command import BUG, INTERRUPTED, TERMINATED, HelpFormatter, Parser, plural, run_command
from .errors import ConfigError, Diagnostic, FileError, SourceText, Terminated
from .files import (
    existing_file,
    is_file,
    output_file,
    output_file_with,
    output_folder,
    png_file,
    read_text,
    write_atomic,
    write_output,
)
from .values import (
    MAX_HORIZON,
    MAX_SAMPLES,
    available_cores,
    discount,
    horizon,
    int_list,
    jobs,
    name_list,
    non_negative_float,
    non_negative_int,
    number,
    planner_samples,
    positive_float,
    positive_int,
    probability,
    random_seed,
    symbol_name,
)

__all__ = [
    "BUG", "INTERRUPTED", "MAX_HORIZON", "MAX_SAMPLES", "TERMINATED", "ConfigError",
    "Diagnostic", "FileError", "HelpFormatter", "Parser", "SourceText", "Terminated",
    "available_cores", "discount", "existing_file", "horizon", "int_list", "is_file", "jobs",
    "name_list", "non_negative_float", "non_negative_int", "number", "output_file",
    "output_file_with", "output_folder", "planner_samples", "plural", "png_file", "positive_float",
    "positive_int", "probability", "random_seed", "read_text", "run_command", "symbol_name",
    "write_atomic", "write_output",
]
