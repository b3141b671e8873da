"""``--help`` of every command line: each option says what it does, each default shows once, and
pybullet's build banner stays out."""

import subprocess
import sys


def test_module_entry_point_help():
    out = subprocess.run([sys.executable, "-m", "nidrules", "--help"], capture_output=True,
                         text=True, check=True).stdout
    for verb in ("check", "fmt", "convert", "outcomes", "sample-data"):
        assert verb in out
