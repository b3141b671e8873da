"""pddlgym's domains and environments for the toolkit: its PDDL files as NID rules with their
training and test problems, and a Gym-API environment whose observations are literal sets as
a :class:`nidrules.rollout.Environment`.

:func:`pddlgym_domain` reads the copies shipped in ``nidrules/examples/pddlgym`` (the five
domains GLIB explores, with pddlgym's training and test problems; pddlgym itself is not
needed). :class:`LiteralEnvironment` drives an environment with pddlgym's interface
directly: ``reset()`` gives ``(observation, info)``, ``step(literal)`` the observation, the
reward, whether the episode is done (and, in Gym >= 0.26, whether it was cut short) and
info; an observation has ``literals`` and ``objects`` (typed entities: ``name`` and
``var_type``) and ``goal``; the action space lists the ground action literals of an
observation (``all_ground_literals``). Its literals become atoms (names as the importer
writes them: ``-`` is ``_``), every object also holds its type's predicates (as the imported
rules' contexts ask), and its action literals become NID actions.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cliargs import ConfigError

from ..goals import Goal
from ..logic import Action, Atom, Literal, State
from ..rules import RuleSet
from .names import nid_name
from .problems import PpddlProblem, read_definitions

DATA = Path(__file__).parents[1] / "examples" / "pddlgym"
GLIB_DOMAINS = ("glibblocks", "tireworld", "explodingblocks", "glibdoors", "easygripper")


@dataclass(frozen=True)
class PddlgymDomain:
    """A pddlgym domain as NID rules, with its training problems (the starts of exploration)
    and test problems (the goals success is measured on); ``types`` gives each PDDL type's
    unary predicates (its own and its ancestors')."""

    name: str
    rules: RuleSet
    train: tuple[PpddlProblem, ...]
    test: tuple[PpddlProblem, ...]
    types: dict[str, tuple[str, ...]] = field(default_factory=dict)
    action_types: dict[str, tuple[str | None, ...]] = field(default_factory=dict)

    def actions(self, state: State) -> list[Action]:
        """The ground actions whose arguments are of the declared types (pddlgym's action
        space: ``pickup`` of a block, not of the robot), distinct as NID's, in the order of
        :meth:`RuleSet.ground_actions`."""
        objects = state.sorted_objects()
        of_type = {t: [o for o in objects if Atom(t, (o,)) in state.atoms]
                   for types in self.action_types.values() for t in types if t is not None}
        out = []
        for d in self.rules.signature.primitive("action"):
            types = self.action_types.get(d.name, (None,) * d.arity)
            pools = [objects if t is None else of_type[t] for t in types]
            out += [Action(d.name, args) for args in itertools.product(*pools)
                    if len(set(args)) == len(args)]
        return out


def shipped_domains() -> list[str]:
    """The pddlgym domains shipped with problems (``pddlgym:NAME``)."""
    return sorted(p.name for p in (DATA / "problems").iterdir()
                  if p.is_dir() and not p.name.endswith("_test"))


def pddlgym_domain(name: str) -> PddlgymDomain:
    """A shipped pddlgym domain by name (:func:`shipped_domains`), its problems in file order."""
    if name not in shipped_domains():
        raise ConfigError(f"no pddlgym domain {name!r} shipped with problems; expected one of "
                          f"{', '.join(shipped_domains())}")
    train = sorted((DATA / "problems" / name).glob("*.pddl"))
    test = sorted((DATA / "problems" / f"{name}_test").glob("*.pddl"))
    domains, problems = read_definitions([DATA / "domains" / f"{name}.pddl", *train, *test])
    imported = [p.imported() for p in problems]
    symbols = domains[0].symbols
    types = {t: tuple(symbols.ancestors(t)) for t in symbols.parents}
    return PddlgymDomain(name, domains[0].rules, tuple(imported[:len(train)]),
                         tuple(imported[len(train):]), types, symbols.action_types())


def atom_of(literal: Any) -> Atom:
    """A pddlgym literal (``predicate.name``, ``variables`` with ``name``) as an atom."""
    return Atom(nid_name(literal.predicate.name), tuple(nid_name(getattr(v, "name", v))
                                                     for v in literal.variables))


@dataclass
class LiteralEnvironment:
    """A Gym-API environment with literal observations (pddlgym's), as the rollout loop's
    environment: ``reset(k)`` starts problem k (None: the environment's own choice), the
    actions are the ground action literals without a repeated object (no NID action repeats
    one), each observed state holds the literals and the objects' type atoms."""

    env: Any
    types: dict[str, tuple[str, ...]]
    observation: Any = None
    reward: float = 0.0
    done: bool = False
    _literals: dict[Action, Any] = field(default_factory=dict, repr=False)

    def reset(self, start: int | None = None) -> None:
        if start is not None:
            self.env.fix_problem_index(start)
        self.observation, _ = self.env.reset()
        self.reward, self.done = 0.0, False

    def actions(self) -> list[Action]:
        self._literals = {}
        for literal in self.env.action_space.all_ground_literals(self.observation):
            atom = atom_of(literal)
            if len(set(atom.args)) == len(atom.args):
                self._literals[Action(atom.predicate, atom.args)] = literal
        return sorted(self._literals)

    def step(self, action: Action) -> State:
        if action not in self._literals:
            self.actions()
        if action not in self._literals:
            raise ValueError(f"{action} is no action of the environment's current state")
        returned = self.env.step(self._literals[action])
        self.observation, self.reward = returned[0], float(returned[1])
        self.done = bool(returned[2]) or (len(returned) == 5 and bool(returned[3]))
        return self.observe()

    def observe(self) -> State:
        return state_of(self.observation, self.types)

    def goal(self) -> Goal:
        """The current problem's goal (a conjunction of literals)."""
        return goal_of(self.observation.goal)


def state_of(observation: Any, types: dict[str, tuple[str, ...]]) -> State:
    """A pddlgym observation as a state: its literals, and each object's type atoms."""
    objects = {nid_name(o.name): nid_name(getattr(o, "var_type", "")) for o in observation.objects}
    atoms = {atom_of(lit) for lit in observation.literals}
    atoms |= {Atom(p, (o,)) for o, t in objects.items() for p in types.get(t, ())}
    return State(atoms, objects=objects)


def goal_of(goal: Any) -> Goal:
    """pddlgym's goal (a literal or a conjunction of literals, negated ones ``Anti``) as a goal."""
    literals: Iterable[Any] = getattr(goal, "literals", None) or [goal]
    items: Sequence[Literal] = [Literal(atom_of(lit), not getattr(lit, "is_negative", False))
                                for lit in literals]
    return Goal(tuple(items))
