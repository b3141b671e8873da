"""Planning problems that several PRADA tests share: pushing blocks until they are done
(libPRADA's plan values by hand), the shipped tower domain, and a corridor with a button at
its end (the explorers' tests)."""

from nidrules import Atom, State
from nidrules.examples import example_path

PUSH = """predicates: done/1
actions: push/1
rule push(X) not done(X) -> 0.5: done(X)
                            0.5: no change
"""

TOWER = example_path("tower.nid").read_text()

# A corridor p0 - p1 - ... - p4 with a button at its end: moving on takes the one applicable
# move of 20 ground moves, so random actions rarely reach the button.
CORRIDOR = """
predicates: at/1, next/2, button/1, lit/1
actions: move/2, press/1
rule move(X, Y)
    at(X), next(X, Y)
  -> 1.0: at(Y), not at(X)
rule press(X)
    at(X), button(X)
  -> 1.0: lit(X)
"""
PLACES = [f"p{i}" for i in range(5)]


def at(place: str) -> State:
    """The corridor with the agent at ``place``."""
    atoms = {Atom("at", (place,)), Atom("button", ("p4",))}
    atoms |= {Atom("next", (a, b)) for a, b in zip(PLACES, PLACES[1:], strict=False)}
    return State(frozenset(atoms))
