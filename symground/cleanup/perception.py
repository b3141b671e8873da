"""Perceiving a physical scene through grounded symbols: the robot's symbolic state.

Given symbols (kinds, colours, ``inhand``, ``on`` between movable objects) come from the scene
and the hand; ``inside(X, T)`` comes from a learned :class:`~symground.grounding.GroundedSymbol`
(a probability per object and tray) or, for the oracle grounding, from the geometric oracle.
A percept holds both the thresholded state (atoms whose probability exceeds the threshold)
and the probability of every atom, so a planner can start from either.
"""

from __future__ import annotations

from dataclasses import dataclass

from nidrules import Atom, State
from worlds import Scene, oracle
from worlds.sampler import COLOR_NAMES, color_name

from ..grounding import SECOND_KIND, GroundedSymbol, scene_samples


@dataclass(frozen=True)
class Percept:
    """A symbolic state with the probability of each atom that may hold (given atoms: 1)."""

    state: State
    probabilities: dict[Atom, float]


COLOURS = ("all", "trays")  # whose colours the symbolic state carries


@dataclass
class Perception:
    """How the robot sees: the learned ``inside`` (``None``: the oracle's), a threshold, and
    whose colours its symbolic state carries (``all`` objects', or only the ``trays'``)."""

    inside: GroundedSymbol | None = None
    threshold: float = 0.5
    colours: str = "trays"  # the cleanup's choice (README: the task is colour-free)

    @classmethod
    def oracle(cls, colours: str = "trays") -> Perception:
        """Seeing ``inside`` as the geometric oracle does (no learned symbol)."""
        return cls(None, colours=colours)

    @property
    def is_oracle(self) -> bool:
        return self.inside is None

    def __post_init__(self) -> None:
        if self.colours not in COLOURS:
            raise ValueError(f"unknown colours {self.colours!r}; expected one of "
                             f"{', '.join(COLOURS)}")

    @property
    def object_colours(self) -> frozenset[str]:
        """The colour predicates that movable objects carry in the states this perceives."""
        return frozenset(COLOR_NAMES) if self.colours == "all" else frozenset()

    def __call__(self, scene: Scene, held: str | None) -> Percept:
        probabilities = dict.fromkeys(given_atoms(scene, held, self.colours), 1.0)
        probabilities.update(self.inside_probabilities(scene))
        atoms = frozenset(a for a, p in probabilities.items() if p > self.threshold)
        objects = [o.name for o in scene.objects]
        return Percept(State(atoms, objects=objects), probabilities)

    def inside_probabilities(self, scene: Scene) -> dict[Atom, float]:
        """P(inside(X, T)) for every object X and tray T (the symbol's, or the oracle's 0/1)."""
        if not self.is_oracle:
            return {Atom("inside", g): p for g, p in self.inside.probabilities(scene).items()}
        truth = oracle.label(None, scene, "inside")
        return {Atom("inside", g): float(truth[g])
                for g in scene_samples(scene, 2, SECOND_KIND["inside"])[1]}


def given_atoms(scene: Scene, held: str | None, colours: str = "all") -> list[Atom]:
    """Kinds, colours (every object's, or with ``colours="trays"`` the fixtures' only), what
    the hand holds, and ``on`` between movable objects (oracle)."""
    atoms = []
    for o in scene.objects:
        atoms.append(Atom(o.kind, (o.name,)))
        colour = color_name(o.color)
        if colour != "grey" and (colours == "all" or o.static):
            atoms.append(Atom(colour, (o.name,)))
    if held is not None:
        atoms.append(Atom("inhand", (held,)))
    movable = [i for i, o in enumerate(scene.objects) if not o.static]
    atoms += [Atom("on", (scene.objects[i].name, scene.objects[j].name))
              for i in movable for j in movable if oracle.on(scene, i, j)]
    return atoms
