"""GLIB, goal-literal babbling (Chitnis, Silver, Tenenbaum, Kaelbling & Lozano-Perez, "GLIB:
Efficient Exploration for Relational Model-Based Reinforcement Learning via Goal-Literal
Babbling", AAAI 2021), built here from the paper's description.

The explorer babbles a *goal*: a conjunction of literals with an action to take once they
hold, and one it never babbled before (novelty). It plans towards the literals with the rules
learned so far (PRADA on a goal reward, replanning every step for at most ``patience``
steps, or until a step changes nothing, the rules' prediction proven wrong), takes the goal's
action once they hold, and babbles again; when none of ``tries``
novel goals can be planned for (or already holds), it takes a random action. Two goal
languages, as the paper's:

* **GLIB-G1** (``glib-g1``): one ground literal and a ground action, both over the objects of
  the state (``on(a, b)``, then ``unstack(a)``);
* **GLIB-L2** (``glib-l2``): up to two literals over variables with a lifted action
  (``on(X, Z)``, then ``unstack(X)``), every literal sharing a variable with the action or
  the other literal; novelty is the lifted goal's, and a goal is planned for at a grounding
  drawn at random (the action among the state's ground actions of its name, a free variable
  among the objects).

The literals are positive atoms of the signature's primitive predicates other than the
actions'. The rules are relearned from all experience every ``relearn_every`` steps.
Departures from the paper: its planner is FF on the learned operators; here it is the
toolkit's PRADA, whose plans do not reach as far; and the paper's lifted goals are planned
for by any grounding, here by one drawn per try.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from nidrules import Action, Atom, Goal, Literal, RuleSet, Signature, State, Transition
from nidrules.rollout import Decision

from .exploration import Learner
from .planners import PRADA
from .rewards import GoalReward

GLIB_EXPLORATIONS = ("glib-g1", "glib-l2")
DEFAULT_TRIES = 20  # novel goals tried per babbling
DEFAULT_PATIENCE = 10  # steps towards a babbled goal before giving it up


@dataclass(frozen=True)
class BabbledGoal:
    """Literals to make true, then an action to take; ``key`` is what novelty compares (the
    ground goal's, or the lifted one's)."""

    literals: tuple[Literal, ...]
    action: Action
    key: tuple


@dataclass
class GoalBabbler:
    """GLIB's explorer (module docstring): ``lifted`` for GLIB-L (goals of up to
    ``max_literals`` literals), else GLIB-G (one ground literal)."""

    signature: Signature
    learn: Learner
    lifted: bool = False
    max_literals: int = 1
    relearn_every: int = 5
    horizon: int = 4
    samples: int = 100
    tries: int = DEFAULT_TRIES
    patience: int = DEFAULT_PATIENCE
    experience: list[Transition] = field(default_factory=list)
    babbled: set = field(default_factory=set)
    target: BabbledGoal | None = None
    _left: int = 0
    _since: int = 0

    def __post_init__(self) -> None:
        actions = {d.name for d in self.signature.primitive("action")}
        self.predicates = [d for d in self.signature.primitive("predicate")
                           if d.name not in actions]
        self._set_rules(RuleSet(signature=self.signature))

    @property
    def name(self) -> str:
        return f"glib-{'l' if self.lifted else 'g'}{self.max_literals}"

    def _set_rules(self, rules: RuleSet) -> None:
        self.rules = rules
        self.planner = PRADA(rules, self.horizon, self.samples, reach=2 * self.horizon)

    def observe(self, transition: Transition) -> None:
        if self.target is not None and transition.next_state == transition.state:
            self.target = None  # the rules' plan did nothing: babble anew
        self.experience.append(transition)
        self._since += 1
        if self._since >= self.relearn_every:
            self._since = 0
            self._set_rules(self.learn(self.experience))

    def choose(self, state: State | None, actions: Sequence[Action],
               rng: np.random.Generator) -> Decision:
        if state is None:
            raise ValueError("GLIB babbles goals over the state: it needs one (a perception)")
        if self.target is not None and not _mentions_only(self.target, state):
            self.target = None  # a new episode, of other objects
        if self.target is not None:
            decision = self._towards(self.target, state, actions, rng, "toward")
            if decision is not None:
                return decision
            self.target = None
        for _ in range(self.tries):
            goal = self._sample(state, actions, rng)
            if goal is None or goal.key in self.babbled:
                continue
            self.babbled.add(goal.key)
            self._left = self.patience
            decision = self._towards(goal, state, actions, rng, "babbled")
            if decision is not None:
                self.target = goal if decision.kind != "goal action" else None
                return decision
        return Decision(actions[int(rng.integers(len(actions)))], "random")

    def _towards(self, goal: BabbledGoal, state: State, actions: Sequence[Action],
                 rng: np.random.Generator, kind: str) -> Decision | None:
        """The goal's action if its literals hold, else the planned step towards them (None:
        no plan, patience used up, or the goal's action is not available)."""
        if Goal(goal.literals).holds(state, self.signature):
            self.target = None
            return Decision(goal.action, "goal action") if goal.action in actions else None
        if self._left <= 0:
            return None
        self._left -= 1
        plan = self.planner.plan(state, GoalReward(Goal(goal.literals)), rng)
        if plan.action is None or plan.action not in actions:
            return None
        return Decision(plan.action, kind)

    def _sample(self, state: State, actions: Sequence[Action], rng: np.random.Generator
                ) -> BabbledGoal | None:
        objects = state.sorted_objects()
        if not self.predicates or not actions:
            return None
        action = actions[int(rng.integers(len(actions)))]
        if not self.lifted:
            literal = self._literal(objects, rng)
            if literal is None:
                return None
            return BabbledGoal((literal,), action, ((literal,), action))
        return self._lifted(action, objects, rng)

    def _literal(self, objects: Sequence[str], rng: np.random.Generator) -> Literal | None:
        d = self.predicates[int(rng.integers(len(self.predicates)))]
        if d.arity > len(objects):
            return None
        args = tuple(str(o) for o in rng.choice(objects, size=d.arity, replace=False))
        return Literal(Atom(d.name, args))

    def _lifted(self, action: Action, objects: Sequence[str], rng: np.random.Generator
                ) -> BabbledGoal | None:
        """A lifted goal of 1..max_literals literals over the action's variables and one
        free variable, with the grounding of this try: the action's objects, and a free
        variable's drawn among the others."""
        variables = [f"X{k}" for k in range(len(action.args))]
        bound = dict(zip(variables, action.args, strict=True))
        others = [o for o in objects if o not in action.args]
        free = str(rng.choice(others)) if others else None
        pool = variables + (["Z"] if free is not None else [])
        n = int(rng.integers(1, self.max_literals + 1))
        literals: list[Literal] = []
        for _ in range(n):
            d = self.predicates[int(rng.integers(len(self.predicates)))]
            if d.arity > len(pool):
                return None
            args = tuple(str(v) for v in rng.choice(pool, size=d.arity, replace=False))
            literals.append(Literal(Atom(d.name, args)))
        used = {a for lit in literals for a in lit.atom.args}
        if variables and not used & set(variables):
            return None  # a goal that says nothing of the action's objects
        key = (tuple(sorted((lit.atom.predicate, lit.atom.args) for lit in literals)),
               action.name)
        binding = {**bound, "Z": free}
        ground = tuple(Literal(Atom(lit.atom.predicate, tuple(binding[a] for a in
                                                               lit.atom.args)))
                       for lit in literals)
        return BabbledGoal(ground, action, key)


def _mentions_only(goal: BabbledGoal, state: State) -> bool:
    """Whether the goal's literals and action name only objects of the state."""
    named = {a for lit in goal.literals for a in lit.atom.args} | set(goal.action.args)
    return named <= state.objects


def make_goal_babbler(name: str, signature: Signature, learn: Learner, relearn_every: int = 5
                      ) -> GoalBabbler:
    """``glib-g1`` or ``glib-l2`` (:data:`GLIB_EXPLORATIONS`)."""
    if name == "glib-g1":
        return GoalBabbler(signature, learn, lifted=False, max_literals=1,
                           relearn_every=relearn_every)
    if name == "glib-l2":
        return GoalBabbler(signature, learn, lifted=True, max_literals=2,
                           relearn_every=relearn_every)
    raise ValueError(f"unknown goal babbling {name!r}; expected one of "
                     f"{', '.join(GLIB_EXPLORATIONS)}")
