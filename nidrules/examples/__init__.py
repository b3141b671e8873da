"""Example files shipped with the package: ``nidrules/examples/*.nid``.

* ``robot.nid``: the desktop robot-manipulation domain (cubes, balls, a table; grab, puton).
* ``robot_state.nid``: a state of that domain with five objects on the table.
* ``tower.nid``: blocks on a table rewarded by the summed heights of a tower (no objects).
* ``pickup.nid``: the rule of the thesis's Eq. 5.1, written almost verbatim.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path


def example_path(name: str) -> Path:
    """The path of a shipped example file, e.g. ``example_path("robot.nid")``."""
    path = Path(str(resources.files("nidrules.examples").joinpath(name)))
    if not path.is_file():
        available = sorted(p.name for p in path.parent.glob("*.nid"))
        raise FileNotFoundError(f"no example {name!r}; available: {', '.join(available)}")
    return path
