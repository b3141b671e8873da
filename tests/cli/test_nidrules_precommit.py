"""The pre-commit hooks of ``.pre-commit-hooks.yaml``, run by pre-commit in a temporary git
repository.

``pre-commit try-repo`` would build the hooks' own virtual environment by installing this
project with all its dependencies (pybullet among them, compiled from source), which takes
minutes. The test runs the equivalent: a ``repo: local`` configuration whose hooks are the
published ones (the same ids, entries and file patterns, read from the file) with
``language: system``, so they run in the interpreter under test; pre-commit itself selects
the files, runs the entries and judges the result.
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.skipif(shutil.which("git") is None, reason="needs git")

TIDY = "predicates: on/2\nactions: grab/1\n\nrule grab(X)\n    on(X, t)\n  -> 0.8: not on(X, t)\n     0.2: no change\n\ndefault\n  -> 1: no change\n"  # noqa: E501
MESSY = "predicates: on/2\nactions: grab/1\nrule grab(X) on(X, t) -> 0.8: not on(X, t)  0.2: no change\n"  # noqa: E501
BROKEN = "predicates: on/2\nrule grab(X)\n    on(X)\n  -> 1: no change\n"


def _hooks() -> list[dict]:
    return yaml.safe_load((ROOT / ".pre-commit-hooks.yaml").read_text())


def _run(repo: Path, *args: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, PRE_COMMIT_HOME=str(repo.parent / "cache"),
               PATH=os.pathsep.join([str(Path(sys.executable).parent), os.environ["PATH"]]))
    return subprocess.run(list(args), cwd=repo, env=env, capture_output=True, text=True)


@pytest.fixture
def repo(tmp_path):
    repo = tmp_path / "repo"
    repo.mkdir()
    hooks = [dict(h, language="system") for h in _hooks()]
    config = {"repos": [{"repo": "local", "hooks": hooks}]}
    (repo / ".pre-commit-config.yaml").write_text(yaml.safe_dump(config))
    (repo / "notes.txt").write_text("rule this is not a rule file\n")
    assert _run(repo, "git", "init", "-q").returncode == 0
    return repo


def test_the_published_hooks_are_check_and_fmt_on_nid_files():
    hooks = {h["id"]: h for h in _hooks()}
    assert set(hooks) == {"nidrules-check", "nidrules-fmt"}
    assert all(h["language"] == "python" and h["files"] == r"\.nid$" for h in hooks.values())


def test_check_reports_positions_and_fmt_rewrites_until_both_pass(repo):
    # would fail for a check hook that does not exit non-zero on errors, one that is run on
    # other files than .nid, or a fmt hook that only reports (or reformats wrongly)
    (repo / "tidy.nid").write_text(TIDY)
    (repo / "messy.nid").write_text(MESSY)
    (repo / "broken.nid").write_text(BROKEN)
    _run(repo, "git", "add", ".")
    first = _run(repo, "pre-commit", "run", "--all-files")
    assert first.returncode == 1
    assert "broken.nid:3:5: error: on takes 2 arguments, given 1" in first.stdout
    assert "notes.txt" not in first.stdout
    assert (repo / "messy.nid").read_text() == TIDY  # fmt rewrote it canonically
    assert (repo / "tidy.nid").read_text() == TIDY
    (repo / "broken.nid").unlink()
    _run(repo, "git", "add", "-A")
    second = _run(repo, "pre-commit", "run", "--all-files")
    assert second.returncode == 0, second.stdout + second.stderr
    assert second.stdout.count("Passed") == 2
