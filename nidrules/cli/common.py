"""What several verbs share: reading files of either format (ours or libPRADA's, the kind
detected), and the learner's option groups."""

from __future__ import annotations

import argparse

from cliargs import Diagnostic, FileError, existing_file, non_negative_float, number, read_text

from .. import libprada
from ..data import Dataset
from ..logic import State
from ..parser import load, parse_document
from ..rules import RuleSet
from ..signature import Signature

unit_open_low = number(float, 0.0, 1.0, low_open=True)  # a p_min


def nid_signature(path: str | None) -> Signature | None:
    """The declarations of a file of ours (``--domain``), if given."""
    return load(path).signature if path else None


def symbols(path: str | None) -> Signature | None:
    """``--symbols``: libPRADA's symbols.dat or a file of ours, whichever the file is."""
    if path is None:
        return None
    text = read_text(path)
    if detect_libprada_kind(text) == "symbols":
        return libprada.read_symbols(text, path)
    return parse_document(text, path).signature


def detect_libprada_kind(text: str) -> str:
    """What a libPRADA file holds: ``rules``, ``goal``, ``symbols``, ``data`` or ``state``."""
    lines = [ln.split("#", 1)[0].strip() for ln in text.splitlines()]
    lines = [ln for ln in lines if ln]
    if any(ln.rstrip(":") == "ACTION" for ln in lines):
        return "rules"
    if lines and lines[0].split()[0] in ("0", "1", "2", "3", "4", "5"):
        return "goal"
    if lines and all(len(ln.split()) >= 4 and ln.split()[1].isdigit() for ln in lines):
        return "symbols"
    return "data" if len(lines) > 1 else "state"


def load_rules(path: str) -> RuleSet:
    """The rule set of a file of ours; a file without rules is refused."""
    rules = load(path).rules
    if rules is None:
        raise FileError([Diagnostic(path, 0, 0, "the file holds no rules")])
    return rules


def load_state(path: str, signature: Signature) -> State:
    """The one state of a file of ours."""
    doc = load(path, signature)
    if len(doc.states) != 1:
        raise FileError([Diagnostic(path, 0, 0, f"expected exactly one state, found "
                                                 f"{len(doc.states)}")])
    return doc.states[0]


def dataset(args: argparse.Namespace) -> Dataset:
    """Transitions from our data files or libPRADA's, with the symbols of ``--symbols``."""
    if args.source == "libprada":
        return libprada.read_data(read_text(args.data), args.data, symbols(args.symbols))
    doc = load(args.data, symbols(args.symbols))
    if not doc.trajectories:
        raise FileError([Diagnostic(args.data, 0, 0, "the file holds no transitions")])
    return doc.dataset()


def add_score_options(p: argparse.ArgumentParser) -> None:
    """The options of the score S(R): the penalty, p_min of rules and of the default rule,
    and the likelihood's criterion."""
    from ..learning import CRITERIA, DEFAULT_ALPHA, DEFAULT_CRITERION, DEFAULT_P_MIN_DEFAULT
    from ..rules import DEFAULT_P_MIN

    p.add_argument("--alpha", type=non_negative_float, default=DEFAULT_ALPHA,
                   help="penalty per literal")
    p.add_argument("--pmin", type=unit_open_low, default=DEFAULT_P_MIN,
                   help="the noise outcome's probability of a state")
    p.add_argument("--pmin-default", type=unit_open_low, default=DEFAULT_P_MIN_DEFAULT,
                   help="p_min of the default rule")
    p.add_argument("--criterion", choices=CRITERIA, default=DEFAULT_CRITERION,
                   help="the log likelihood of the score: leave-one-out (each rule's examples "
                        "predicted by its other examples) or Pasula et al.'s maximum "
                        "likelihood")


def add_learner_options(p: argparse.ArgumentParser) -> None:
    """The data's format and symbols, and the score's options."""
    p.add_argument("--from", dest="source", choices=("nid", "libprada"), default="nid",
                   help="format of the files")
    p.add_argument("--symbols", metavar="FILE", type=existing_file,
                   help="declarations: libPRADA's symbols.dat, or a file of ours")
    add_score_options(p)
