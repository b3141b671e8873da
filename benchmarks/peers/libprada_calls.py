"""Calling libPRADA 1.2 through the harness: our problems written in libPRADA's formats
(:mod:`nidrules.libprada`), one process per call, and its answers read back in our names."""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path

from nidrules import Action, FileError, RuleSet, State, libprada
from nidrules.data import Dataset, Trajectory, Transition
from nidrules.libprada.common import numbering
from nidrules.signature import Signature

from . import Call, run

DO_NOTHING = "doNothing"  # the action of the rule libPRADA's plan demo appends
_ACTION = re.compile(r"([A-Za-z_][\w-]*)\(([^()]*)\)")


def write_problem(folder: Path, rules: RuleSet, state: State, goals: list) -> dict[str, str]:
    """symbols.dat, rules.dat, state.dat and reward.dat in ``folder``; returns libPRADA's
    number of each object."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "symbols.dat").write_text(libprada.write_symbols(rules.signature))
    (folder / "rules.dat").write_text(libprada.write_rules(rules))
    (folder / "state.dat").write_text(libprada.write_state(state))
    (folder / "reward.dat").write_text(libprada.write_reward(goals, state.objects))
    return numbering(state.objects)


def plan(harness: Path, folder: Path, planner: str, seed: int, timeout: float,
         **settings) -> Call:
    """One planning call on the problem in ``folder`` (see :func:`write_problem`); settings
    are the harness's options (``horizon=4``, ``samples=500``, ...), libPRADA's demo's by
    default."""
    command = [str(harness), "plan", "--symbols", "symbols.dat", "--rules", "rules.dat",
               "--state", "state.dat", "--reward", "reward.dat", "--planner", planner,
               "--seed", str(seed)]
    for key, value in settings.items():
        command += [f"--{key.replace('_', '-')}", str(value)]
    return run(command, timeout, cwd=folder)


def read_plan(text: str, numbers: dict[str, str]) -> list[Action | None]:
    """The harness's plan (``grab(63) puton(64)``) in our object names; ``None`` for
    libPRADA's doNothing. Raises ValueError for an action or an object it cannot place."""
    names = {number: name for name, number in numbers.items()}
    if not text.strip():
        return []
    out: list[Action | None] = []
    for word in text.split():
        m = _ACTION.fullmatch(word)
        if m is None:
            raise ValueError(f"not an action of libPRADA's plan: {word!r}")
        if m.group(1) == DO_NOTHING:
            out.append(None)
            continue
        args = [a for a in m.group(2).split(",") if a]
        unknown = [a for a in args if a not in names]
        if unknown:
            raise ValueError(f"libPRADA's plan names objects {', '.join(unknown)} that the "
                             f"problem does not number")
        out.append(Action(m.group(1), tuple(names[a] for a in args)))
    return out


def write_learning_data(folder: Path, signature: Signature,
                        transitions: Sequence[Transition]) -> None:
    """symbols.dat and data.dat (libPRADA's SAS_SAS form, one transition per entry)."""
    folder.mkdir(parents=True, exist_ok=True)
    data = Dataset(tuple(Trajectory((t.state, t.next_state), (t.action,)) for t in transitions),
                   signature)
    (folder / "symbols.dat").write_text(libprada.write_symbols(signature))
    (folder / "data.dat").write_text(libprada.write_data(data))


def learn(harness: Path, folder: Path, signature: Signature, transitions: Sequence[Transition],
          timeout: float, **settings) -> tuple[Call, RuleSet | None]:
    """libPRADA's learner on ``transitions`` with its demo's settings (or ``settings``: the
    harness's options); the learned rules read back in our names, or None when the call
    failed."""
    write_learning_data(folder, signature, transitions)
    command = [str(harness), "learn", "--symbols", "symbols.dat", "--data", "data.dat",
               "--form", "sas_sas", "--out", "learned.dat"]
    for key, value in settings.items():
        command += [f"--{key.replace('_', '-')}", str(value)]
    call = run(command, timeout, cwd=folder)
    if not call.ok:
        return call, None
    text = (folder / "learned.dat").read_text()
    objects = (folder / "data.dat").read_text().splitlines()[0]  # the numbering's comment
    if objects.startswith("#"):
        text = objects + "\n" + text
    # the symbols as written for libPRADA: a count over several literals brings a conjunction
    # symbol of its own (height_body), which learned rules may use
    written = libprada.read_symbols((folder / "symbols.dat").read_text(),
                                    str(folder / "symbols.dat"))
    try:
        return call, libprada.read_rules(text, str(folder / "learned.dat"), written)
    except FileError as e:  # a result of the benchmark, not its end
        first = str(e).splitlines()[0] if str(e) else "unreadable"
        return Call("failed", call.seconds, call.returncode, call.lines, call.stdout,
                    f"its learned rules do not read: {first}"), None
