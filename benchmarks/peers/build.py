"""Building the peers into ``$PEERS_DIR`` (see :mod:`benchmarks.peers`), from their
repositories (:data:`SOURCES`): a clone, a bare git directory or a plain source folder, given
with ``--libprada-source`` / ``--ndr-source``, else ``$MBRRL2_SOURCE`` / ``$NDR_SOURCE``, else
``$PEERS_DIR/sources/mbrrl2`` and ``$PEERS_DIR/sources/ndr``, where (from the checkout)::

    git clone https://github.com/shoefer/mbrrl2 "${PEERS_DIR:-../peers}/sources/mbrrl2"
    git clone https://github.com/tomsilver/ndr "${PEERS_DIR:-../peers}/sources/ndr"

puts them. A folder that is missing, or lacks a file the build needs, is refused before any
work (:func:`source_of`, a :class:`cliargs.ConfigError` that names the folder, the missing
file and where to get the sources).

libPRADA 1.2 (shoefer/mbrrl2): the sources are extracted into ``src/mbrrl2``, patched
(:data:`LIBPRADA_PATCHES`, each an exact replacement that must match once), the library is
built with ``make -C src/relational RULELEARNER2=0`` (no boost) under :data:`CXXFLAGS`, and
the harness (``libprada_harness.cpp`` beside this file) is compiled against it into
``bin/libprada_harness``; libPRADA's two demos (planning and learning) are built too, as a
check that the patched sources compile as their authors used them.

ndr (tomsilver/ndr): the sources are extracted into ``src/ndr/ndr`` (the package ``ndr``),
and a virtual environment ``ndr-venv`` gets pddlgym and termcolor from the registry.

``manifest.json`` records each peer's source commit, flags, patches and build time.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tarfile
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from cliargs import ConfigError

from . import CHECKOUT, peers_dir

CXXFLAGS = "-O3 -fno-delete-null-pointer-checks -fno-strict-aliasing -std=gnu++98 -fpermissive"
NDR_REQUIREMENTS = ["pddlgym==0.0.6", "termcolor"]  # pddlgym as the project's test extra pins it
HARNESS = Path(__file__).with_name("libprada_harness.cpp")


class BuildError(RuntimeError):
    """A build step failed; the message says which and where its log is."""


@dataclass(frozen=True)
class PeerSource:
    """Where a peer's sources come from and what the build needs in them."""

    name: str  # as messages name the peer
    url: str  # what to clone
    variable: str  # the environment variable naming a source
    folder: str  # the default source: this folder under $PEERS_DIR/sources
    needs: tuple[str, ...]  # files the build reads, relative to the repository's root

    def default(self) -> Path:
        """``$PEERS_DIR/sources/FOLDER``, where the clone command of :meth:`clone` puts it."""
        return peers_dir() / "sources" / self.folder

    def clone(self) -> str:
        """The command that fetches the sources into the default folder."""
        return f"git clone {self.url} {self.default()}"


@dataclass(frozen=True)
class Patch:
    path: str
    old: str
    new: str
    why: str


LIBPRADA_PATCHES = (
    Patch("src/relational/learn.h", "#include <relational/reason.h>",
          "#include <map>\n#include <relational/reason.h>",
          "learn.h uses std::map without including <map>; today's compilers do not bring it in"),
    Patch("src/relational/plan.h", "    const SymbolicState& s;\n    arr values;",
          "    SymbolicState s;  // a copy: the reference outlived its state\n"
          "    arr values;",
          "UCT's tree nodes (StateActionValues) kept a reference to the state they were made "
          "for, a local of the episode that created them; later lookups compared against freed "
          "states, so UCT crashed or never found its nodes"),
    Patch("test/relational_plan/main.cpp",
          "relational::readSymbolsAndTypes(symbols, types, symbolsFile_name);",
          "relational::readSymbolsAndTypes(symbols, types, (const char*) symbolsFile_name);",
          "the plan demo passes MT::String file names where const char* is taken"),
    Patch("test/relational_plan/main.cpp", "ifstream in_state(stateFile_name);",
          "ifstream in_state((const char*) stateFile_name);",
          "the same, for the state file"),
    Patch("test/relational_plan/main.cpp", "relational::RuleSet::read(rulesFile_name, rules);",
          "relational::RuleSet::read((const char*) rulesFile_name, rules);",
          "the same, for the rules file"),
)
DEMOS = ("test/relational_plan", "test/relational_learn")
SOURCES = {
    "libprada": PeerSource("libPRADA 1.2", "https://github.com/shoefer/mbrrl2", "MBRRL2_SOURCE",
                           "mbrrl2", ("src/relational/Makefile",
                                      *dict.fromkeys(p.path for p in LIBPRADA_PATCHES))),
    "ndr": PeerSource("ndr", "https://github.com/tomsilver/ndr", "NDR_SOURCE", "ndr",
                      ("learn.py", "ndrs.py")),
}


def source_of(peer: str, given: str | None = None) -> Path:
    """The sources to build ``peer`` from: ``given`` (its ``--PEER-source``), else its
    environment variable, else its default folder; refused (:class:`ConfigError`) unless
    they hold every file the build needs, so that a wrong folder stops before any work."""
    spec = SOURCES[peer]
    if given:
        path, origin = Path(given).expanduser(), f"--{peer}-source"
    elif os.environ.get(spec.variable):
        path, origin = Path(os.environ[spec.variable]).expanduser(), f"${spec.variable}"
    else:
        path, origin = spec.default(), "the default folder"
    where = (f"get them with `{spec.clone()}` (or give a clone, a bare git directory or a "
             f"source folder with --{peer}-source DIR or ${spec.variable})")
    try:
        exists, is_dir = path.exists(), path.is_dir()
    except OSError as e:  # a name too long, a loop of links
        raise ConfigError(f"{path} ({origin}): {e.strerror or e}; {where}") from None
    if not exists:
        raise ConfigError(f"no {spec.name} sources: {path} ({origin}) does not exist; {where}")
    if not is_dir:
        raise ConfigError(f"{path} ({origin}) is a file, expected the folder of {spec.name}'s "
                          f"sources; {where}")
    missing = [f for f in spec.needs if not _has_file(path, f)]
    if missing:
        raise ConfigError(f"{path} ({origin}) is not {spec.name}'s sources: it has no "
                          f"{', '.join(missing)} (expected a clone of {spec.url}); {where}")
    return path


def _has_file(source: Path, name: str) -> bool:
    """Whether the snapshot holds ``name``: at its HEAD for a bare git directory, else in the
    folder."""
    if _is_git_dir(source):
        done = subprocess.run(["git", f"--git-dir={source}", "cat-file", "-e", f"HEAD:{name}"],
                              capture_output=True)
        return done.returncode == 0
    return (source / name).is_file()


def _is_git_dir(path: Path) -> bool:
    return (path / "HEAD").is_file() and (path / "objects").is_dir()


def _clone_commit(folder: Path) -> str:
    """The commit a clone's work tree is at (``+changes`` when a tracked file differs), or
    'folder' for a folder that is no clone."""
    if not (folder / ".git").exists():
        return "folder"
    try:
        head = subprocess.run(["git", "-C", str(folder), "rev-parse", "HEAD"],
                              capture_output=True, text=True)
        status = subprocess.run(["git", "-C", str(folder), "status", "--porcelain",
                                 "--untracked-files=no"], capture_output=True, text=True)
    except OSError:  # no git
        return "folder"
    if head.returncode != 0:
        return "folder"
    return head.stdout.strip() + ("+changes" if status.stdout.strip() else "")


def extract(source: Path, into: Path) -> str:
    """Put the snapshot's files into ``into`` (emptied first); return its commit (a clone's
    with ``+changes`` when it differs from it) or 'folder'."""
    if into.exists():
        shutil.rmtree(into)
    into.mkdir(parents=True)
    if _is_git_dir(source):
        commit = _run(["git", f"--git-dir={source}", "rev-parse", "HEAD"], None).strip()
        with tempfile.TemporaryDirectory() as tmp:
            archive = Path(tmp) / "src.tar"
            _run(["git", f"--git-dir={source}", "archive", "-o", str(archive), "HEAD"], None)
            with tarfile.open(archive) as tar:
                tar.extractall(into, filter="data")
        return commit
    if not source.is_dir():
        raise BuildError(f"{source} is neither a git directory nor a source folder")
    shutil.copytree(source, into, dirs_exist_ok=True, ignore=shutil.ignore_patterns(".git"))
    return _clone_commit(source)


def apply_patches(root: Path, patches=LIBPRADA_PATCHES) -> list[str]:
    """Apply each patch to the extracted sources; each must match exactly once."""
    applied = []
    for p in patches:
        path = root / p.path
        if not path.is_file():
            raise BuildError(f"patch for {p.path}: the sources have no {path} ({p.why}); is "
                             f"this the libPRADA 1.2 of {SOURCES['libprada'].url}?")
        text = path.read_text(errors="surrogateescape")
        n = text.count(p.old)
        if n != 1:
            raise BuildError(f"patch for {p.path} expected its text once and found it {n} "
                             f"times ({p.why}); is this the libPRADA 1.2 of "
                             f"{SOURCES['libprada'].url}?")
        path.write_text(text.replace(p.old, p.new), errors="surrogateescape")
        applied.append(f"{p.path}: {p.why}")
    return applied


def _run(command: list[str], log: Path | None, cwd: Path | None = None,
         env: dict | None = None) -> str:
    result = subprocess.run(command, cwd=cwd, env=env, capture_output=True, text=True,
                            errors="replace")
    if log is not None:
        with log.open("a") as f:
            f.write(f"$ {' '.join(command)}\n{result.stdout}{result.stderr}\n")
    if result.returncode != 0:
        where = f"; log: {log}" if log is not None else f": {result.stderr.strip()[-400:]}"
        raise BuildError(f"`{' '.join(command)}` failed with exit {result.returncode}{where}")
    return result.stdout


def build_libprada(peers: Path, source: Path, jobs: int = 2, demos: bool = True,
                   say=print) -> dict:
    """Extract, patch and build libPRADA and the harness; return the manifest entry."""
    root = peers / "src" / "mbrrl2"
    log = peers / "libprada-build.log"
    log.unlink(missing_ok=True)
    t0 = time.time()
    say(f"libPRADA: extracting {source} into {root}")
    commit = extract(source, root)
    try:
        patches = apply_patches(root)
    except BuildError as e:  # sources of another libPRADA: the user's to change
        raise ConfigError(f"{source}: {e}") from None
    env = dict(os.environ, CXXFLAGS=CXXFLAGS)
    say(f"libPRADA: building the library (a few minutes; log: {log})")
    _run(["make", "-C", "src/relational", "RULELEARNER2=0", f"-j{jobs}"], log, root, env)
    library = root / "lib" / "mbrrl2.so"
    if not library.is_file():
        raise BuildError(f"the build made no {library}; log: {log}")
    if demos:
        for demo in DEMOS:
            say(f"libPRADA: building its demo {demo}")
            _run(["make", "-C", demo, "RULELEARNER2=0"], log, root, env)
    harness = peers / "bin" / "libprada_harness"
    harness.parent.mkdir(parents=True, exist_ok=True)
    say(f"libPRADA: compiling the harness into {harness}")
    _run(["g++", *CXXFLAGS.split(), "-I", str(root / "src"), "-o", str(harness), str(HARNESS),
          "-L", str(library.parent), "-l:mbrrl2.so", f"-Wl,-rpath,{library.parent}", "-lrt"],
         log, root)
    return {"source": str(source), "commit": commit, "cxxflags": CXXFLAGS,
            "make": "make -C src/relational RULELEARNER2=0", "patches": patches,
            "harness": str(harness), "seconds": round(time.time() - t0, 1),
            "built": time.strftime("%Y-%m-%d %H:%M:%S")}


def build_ndr(peers: Path, source: Path, say=print) -> dict:
    """Extract ndr and make its virtual environment; return the manifest entry."""
    t0 = time.time()
    folder = peers / "src" / "ndr"
    say(f"ndr: extracting {source} into {folder / 'ndr'}")
    commit = extract(source, folder / "ndr")
    venv = peers / "ndr-venv"
    log = peers / "ndr-build.log"
    log.unlink(missing_ok=True)
    if venv.exists():
        shutil.rmtree(venv)
    say(f"ndr: making {venv} with {' '.join(NDR_REQUIREMENTS)} (log: {log})")
    _run([sys.executable, "-m", "venv", str(venv)], log)
    python = venv / "bin" / "python"
    _run([str(python), "-m", "pip", "install", "--quiet", *NDR_REQUIREMENTS], log)
    env = dict(os.environ, PYTHONPATH=str(folder))
    _run([str(python), "-c", "import ndr.learn, ndr.ndrs"], log, folder, env)
    return {"source": str(source), "commit": commit, "requirements": NDR_REQUIREMENTS,
            "python": str(python), "seconds": round(time.time() - t0, 1),
            "built": time.strftime("%Y-%m-%d %H:%M:%S")}


def manifest_path(peers: Path) -> Path:
    return peers / "manifest.json"


def read_manifest(peers: Path) -> dict:
    path = manifest_path(peers)
    return json.loads(path.read_text()) if path.is_file() else {}


def write_manifest(peers: Path, entries: dict) -> None:
    manifest = read_manifest(peers)
    manifest.update(entries)
    manifest_path(peers).write_text(json.dumps(manifest, indent=2) + "\n")


def check_outside(peers: Path) -> None:
    """The peers are GPL and other people's code: they never go into the checkout (a
    :class:`ConfigError`: ``$PEERS_DIR`` is the user's to change)."""
    peers = peers.resolve()
    if peers == CHECKOUT or CHECKOUT in peers.parents:
        raise ConfigError(f"PEERS_DIR {peers} is inside the checkout {CHECKOUT}; choose a "
                         f"folder outside it")
