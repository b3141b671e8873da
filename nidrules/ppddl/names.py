"""PDDL's names as NID's, shared by the importer and pddlgym's environments (no ``pddl``
package needed)."""

from __future__ import annotations

from typing import Any


def nid_name(name: Any) -> str:
    """A PDDL name as a NID name: PDDL's ``-`` is ``_`` (names are lower case already)."""
    return str(name).replace("-", "_")


def nid_variable(name: Any) -> str:
    """``?from`` (``pddl`` drops the ``?``) as the NID variable ``From``."""
    text = nid_name(name)
    return text[:1].upper() + text[1:]
