"""The symbolic side of the cleanup world: the robot's vocabulary, its actions and its goal.

Symbols: the kinds ``ball``, ``box``, ``tray`` and the palette colours (given: what a vision
system reports), ``inhand`` (given: the hand knows what it holds), ``on`` between movable
objects (given, from the oracle: the rules may use it, the task does not need it) and
``inside(X, T)`` for trays T (learned in stage 1, or the oracle's); ``inhandNil()`` is
derived. Actions: ``grab(X)`` runs closeHandAround(X), ``puton(Y)`` runs openHandOver(Y).
The goal rewards every ball inside the blue tray and every box inside the red one.
"""

from __future__ import annotations

from collections.abc import Collection
from functools import lru_cache

from nidrules import Action, Atom, Literal, Rule, Signature, parse_document
from prada import SumReward
from worlds import ObjectSpec, Scene
from worlds.cleanup import correct_tray
from worlds.hand import ManipulationWorld, PrimitiveResult
from worlds.sampler import COLOR_NAMES

KINDS = ("ball", "box", "tray")
DISCOUNT = 0.95  # of the task's reward per step, as the planner's default

VOCABULARY = f"""
predicates: {", ".join(f"{p}/1" for p in KINDS + COLOR_NAMES)}, inhand/1, on/2, inside/2
actions: grab/1, puton/1
derived inhandNil() <- forall X: not inhand(X)
"""


@lru_cache(maxsize=1)
def signature() -> Signature:
    return parse_document(VOCABULARY, "<cleanup vocabulary>").signature


def ground_actions(objects: tuple[ObjectSpec, ...]) -> list[Action]:
    """Every action over a scene's objects, as the planner grounds them: grab(X) and
    puton(Y) for every object (grabbing a tray fails, and so teaches that it fails)."""
    return signature().ground_actions(o.name for o in objects)


def colour_literals(rule: Rule, colours: Collection[str] = COLOR_NAMES) -> int:
    """How many literals of a rule's context and references test one of ``colours`` (all by
    default). The task is colour-free but for which tray is which; a rule that tests a colour
    movable objects carry (``Perception.object_colours``) has learned a coincidence of its
    data, or a reference that becomes ambiguous when a ball of the tray's colour appears."""
    items = list(rule.context) + [i for r in rule.references for i in r.restriction]
    return sum(isinstance(i, Literal) and i.atom.predicate in colours for i in items)


def execute(world: ManipulationWorld, action: Action) -> PrimitiveResult:
    """Run the motor primitive of a symbolic action in the physical world."""
    if action.name == "grab":
        return world.close_hand_around(action.args[0])
    if action.name == "puton":
        return world.open_hand_over(action.args[0])
    raise ValueError(f"the cleanup world has no action {action}; expected grab/1 or puton/1")


def goal_literals(scene: Scene) -> tuple[Literal, ...]:
    """inside(X, its tray) for every ball and box of the scene."""
    return tuple(Literal(Atom("inside", (o.name, correct_tray(o))))
                 for o in scene.objects if correct_tray(o) is not None)


def goal_reward(scene: Scene, discount: float = DISCOUNT) -> SumReward:
    """The robot's reward: one per goal literal that holds in its (perceived) state."""
    return SumReward(goal_literals(scene), discount)
