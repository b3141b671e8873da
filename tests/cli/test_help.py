"""``--help`` of every command line: each option says what it does, each default shows once, and
pybullet's build banner stays out."""

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

CHECKOUT = Path(__file__).resolve().parents[2]


def test_module_entry_point_help():
    out = subprocess.run([sys.executable, "-m", "nidrules", "--help"], capture_output=True,
                         text=True, check=True).stdout
    for verb in ("check", "fmt", "convert", "outcomes", "sample-data"):
        assert verb in out


def test_help_shows_defaults_and_pybullet_stays_quiet(tmp_path):
    for package in ("worlds", "symground"):
        done = subprocess.run([sys.executable, "-m", package, "--help"], capture_output=True,
                              text=True, check=True, cwd=tmp_path)
        assert "pybullet build time" not in done.stderr + done.stdout
    done = subprocess.run([sys.executable, "-m", "symground", "cleanup", "--help"],
                          capture_output=True, text=True, check=True)
    assert "(default: 100)" in done.stdout  # --explore


def _parsers(parser, name):
    """Every (verb path, parser) below a parser."""
    import argparse

    yield name, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for verb, sub in action.choices.items():
                yield from _parsers(sub, f"{name} {verb}")


def test_every_option_has_a_help_text():
    # catches a new flag added without saying what it does (its default then shows too)
    from nidrules.cli import build_parser as nidrules_parser
    from prada.cli import build_parser as prada_parser
    from symground.cli import build_parser as symground_parser
    from worlds.cli import build_parser as worlds_parser

    missing = []
    for package, build in (("nidrules", nidrules_parser), ("prada", prada_parser),
                           ("worlds", worlds_parser), ("symground", symground_parser)):
        for name, parser in _parsers(build(), package):
            assert not parser.allow_abbrev, name
            missing += [f"{name} {a.option_strings or a.dest}" for a in parser._actions
                        if not a.help and a.dest not in ("help", "verb", "experiment")]
    assert missing == []


def test_help_shows_each_default_once():
    """Catches "(default ...) (default: None)" and "(default: {})" in --help."""
    import re

    from nidrules.cli import build_parser as nidrules_parser
    from prada.cli import build_parser as prada_parser
    from symground.cli import build_parser as symground_parser
    from worlds.cli import build_parser as worlds_parser

    bad = []
    for package, build in (("nidrules", nidrules_parser), ("prada", prada_parser),
                           ("worlds", worlds_parser), ("symground", symground_parser)):
        for name, parser in _parsers(build(), package):
            formatter = parser._get_formatter()
            for action in parser._actions:
                if not action.help:
                    continue
                text = formatter._expand_help(action)
                if (len(re.findall(r"\(default", text)) > 1 or "(default: None)" in text
                        or "(default: {})" in text or "(default: False)" in text):
                    bad.append(f"{name} {action.option_strings}: {text}")
    assert bad == []


def _option_help(help_text: str, flag: str) -> str:
    """The help of ``flag`` in ``--help``'s text, its lines joined (argparse wraps them)."""
    match = re.search(rf"^  {re.escape(flag)}\b.*?(?=^  -|\Z)", help_text, re.M | re.S)
    assert match, f"{flag} is not in the help:\n{help_text}"
    return " ".join(match.group(0).split())


@pytest.mark.parametrize("command, flag, default", [
    (["nidrules", "learn"], "--pmin-default", "1e-11"),
    (["tools.mutation", "run"], "--jobs", "2"),
    (["benchmarks.peers", "build"], "--jobs", "2"),
    (["symground", "cleanup"], "--alpha", "2.0"),
    (["symground", "teach"], "--strategy", "global"),
])
def test_help_as_a_user_runs_it_shows_the_default(tmp_path, command, flag, default):
    """``python -m ... --help`` from another folder than the checkout, in a narrow terminal.
    Catches a default left out of an option's help, and one written otherwise than the
    project's "(default: VALUE)" (the peers' build said "(default 2)")."""
    path = os.pathsep.join(p for p in (str(CHECKOUT), os.environ.get("PYTHONPATH")) if p)
    env = dict(os.environ, PYTHONPATH=path, COLUMNS="60")  # tools/ and benchmarks/ too
    done = subprocess.run([sys.executable, "-m", *command, "--help"], capture_output=True,
                          text=True, cwd=tmp_path, env=env)
    assert done.returncode == 0, done.stderr
    assert f"(default: {default})" in _option_help(done.stdout, flag)
