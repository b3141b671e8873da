"""Calling tomsilver/ndr as a learner peer: our transitions in ndr's representation, one
process in ndr's virtual environment per learning run (``ndr_runner.py``).

What ndr can represent of our domains: a state is a set of positive ground atoms, and its
rules' preconditions are conjunctions of positive literals. So a state is given to ndr as its
primitive atoms plus the derived predicates' atoms (``clear``, ``above``, a threshold on a
count such as ``full``), computed by our semantics; negation and function values (counts,
sums) have no place in it. Effects are the primitive atoms that changed.
"""

from __future__ import annotations

import json
import os
from collections.abc import Sequence
from pathlib import Path

from nidrules.data import Transition
from nidrules.logic import State
from nidrules.signature import Signature

from . import Call, run

RUNNER = Path(__file__).with_name("ndr_runner.py")


def state_atoms(signature: Signature, state: State) -> list[list]:
    """The atoms ndr sees: primitive and derived predicates' (no functions), sorted."""
    view = signature.view(state)
    return sorted([a.predicate, list(a.args)] for a in view.atoms)


def effects(t: Transition) -> list[list]:
    """The primitive atoms that the transition made true (positive) or false."""
    added = t.next_state.atoms - t.state.atoms
    removed = t.state.atoms - t.next_state.atoms
    return sorted([[a.predicate, list(a.args), True] for a in added]
                  + [[a.predicate, list(a.args), False] for a in removed])


def encode(signature: Signature, transitions: Sequence[Transition]) -> list[list]:
    return [[state_atoms(signature, t.state), [t.action.name, list(t.action.args)], effects(t)]
            for t in transitions]


def learn_and_score(python: Path, source: Path, folder: Path, signature: Signature,
                    train: Sequence[Transition], test: Sequence[Transition], timeout: float,
                    seed: int = 0, p_min: float = 1e-10, p_min_default: float = 1e-11) -> Call:
    """ndr learns from ``train`` and scores ``test``; its line is ``call.lines_of('ndr')``,
    the held-out log likelihoods (``None``: probability 0) are in :func:`logliks`."""
    folder.mkdir(parents=True, exist_ok=True)
    problem = folder / "problem.json"
    problem.write_text(json.dumps({"train": encode(signature, train),
                                   "test": encode(signature, test), "seed": seed,
                                   "p_min": p_min, "p_min_default": p_min_default,
                                   "out": str(folder / "logliks.json")}))
    # ndr's search walks Python sets of literals, whose order follows the string hash: the
    # hash seed is fixed so that the same data give the same rules
    env = dict(os.environ, PYTHONPATH=str(source), PYTHONHASHSEED=str(seed))
    return run([str(python), str(RUNNER), str(problem)], timeout, cwd=folder, env=env)


def logliks(folder: Path) -> list[float | None]:
    """The held-out log likelihoods a successful :func:`learn_and_score` left in ``folder``."""
    return json.loads((folder / "logliks.json").read_text())
