"""GLIB's protocol (Chitnis et al., AAAI 2021, and its code's settings) on one domain, one
explorer, one seed: interaction steps in the domain's training problems, the rules learned
from every transition so far at checkpoints, and the success on its test problems of a
planner using them.

* Interaction: an episode starts in a training problem drawn at random and ends at its goal
  or after the domain's episode length (25; tireworld 8); the actions are the typed ground
  actions (pddlgym's action space); the world is the imported true rules (:mod:`nidrules.
  ppddl`; they agree with pddlgym's simulator, ``tests/nidrules/ppddl/test_gym.py``).
* Learning: at each checkpoint, each learner on all transitions so far (GLIB learns after
  every step; the checkpoints are evenly spaced here): the toolkit's (``nidrules.
  learn_rules``, scored by the likelihood here, :data:`GLIB_CRITERION`) and, when asked,
  ndr (tomsilver/ndr, LNDR, the peer of :mod:`benchmarks.peers`, on the same transitions;
  its rules converted by :func:`benchmarks.peers.ndr_calls.rules_from_ndr`). The explorers'
  own learner is the toolkit's.
* Test: each test problem once, with the test limit (25 steps; easygripper 100), acting by
  FF-Replan's method (:mod:`benchmarks.ippc.replanning`, GLIB's FF and FF-Replan) on the
  learned rules, whose deictic references join the preconditions; success is reaching the
  problem's goal in the true world.

Explorers: ``random`` (action babbling), ``rex`` (:mod:`prada.exploration`, with
:data:`GLIB_REX`'s count), ``glib-g1`` and
``glib-l2`` (:mod:`prada.goal_babbling`), and ``oracle``, which knows the true rules and
takes the action whose true successors the current learned rules predict worst (the largest
total-variation distance; GLIB's oracle looks two steps ahead, this one only at the state's
actions, random where every prediction is right).
"""

from __future__ import annotations

import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from nidrules import RuleSet, State, Transition, format_rules, learn_rules
from nidrules.evaluation import successor_distance
from nidrules.ppddl.gym import PddlgymDomain, pddlgym_domain
from nidrules.rollout import Decision, RandomExplorer, RuleSetWorld
from prada.exploration import Rex, RexSettings
from prada.goal_babbling import GLIB_EXPLORATIONS, make_goal_babbler

from ..ippc.replanning import AllOutcomesReplanner
from ..peers import ndr_python, not_built
from ..peers.ndr_calls import learn_rules_with_ndr

EXPLORERS = ("random", "rex", *GLIB_EXPLORATIONS, "oracle")
LEARNERS = ("toolkit", "ndr")
NDR_TIMEOUT = 900.0  # seconds for one ndr learning run
RELEARN_EVERY = 10  # the explorers' own relearning (REX's, GLIB's, the oracle's) ...
RELEARN_GROWTH = 0.1  # ... once the experience grew by this share since the last learning
# the toolkit's learner here scores rules by their likelihood, not its default leave-one-out
# likelihood, under which an outcome seen once is noise (one successful unstack in 100
# steps); tuned on seeds 0-4 (docs/RESULTS.md)
GLIB_CRITERION = "likelihood"
# REX's count here: the default rule's pairs by argument context (glibdoors' pick changes
# nothing until tried where its key lies), and the atoms of linked objects in the context
# (whether the robot is where the key lies); tuned on seeds 0-4 (docs/RESULTS.md)
GLIB_REX = RexSettings(relearn_every=RELEARN_EVERY, pool_default=False, linked_context=True)


@dataclass(frozen=True)
class Setting:
    """A domain's budget of interaction steps, its training episodes' length and its test
    problems' step limit (GLIB's code's settings)."""

    steps: int
    episode: int
    test_limit: int


SETTINGS = {"glibblocks": Setting(501, 25, 25), "tireworld": Setting(401, 8, 25),
            "explodingblocks": Setting(501, 25, 25), "glibdoors": Setting(2501, 25, 25),
            "easygripper": Setting(3001, 25, 100)}


def checkpoints(steps: int, points: int) -> list[int]:
    """``points`` evenly spaced numbers of transitions from 1 to ``steps``."""
    return sorted({int(round(x)) for x in np.linspace(1, steps, points)})


class OracleExplorer:
    """The action the learned rules predict worst, by the true rules (random among ties)."""

    def __init__(self, truth: RuleSet, learn, relearn_every: int = RELEARN_EVERY) -> None:
        self.truth, self.learn, self.relearn_every = truth, learn, relearn_every
        self.experience: list[Transition] = []
        self.rules = RuleSet(signature=truth.signature)

    def choose(self, state: State | None, actions, rng: np.random.Generator) -> Decision:
        gaps = np.array([successor_distance(self.truth, self.rules, Transition(state, a, state))
                         for a in actions])
        best = np.flatnonzero(gaps >= gaps.max() - 1e-12)
        k = int(rng.choice(best))
        return Decision(actions[k], "oracle" if gaps[k] > 1e-12 else "random", float(gaps[k]))

    def observe(self, transition: Transition) -> None:
        self.experience.append(transition)
        if len(self.experience) % self.relearn_every == 0:
            self.rules = self.learn(self.experience)


class GrowingLearner:
    """The explorers' learner: the rules learned again only once the experience grew by
    :data:`RELEARN_GROWTH` since the last learning (the last rules otherwise), so that an
    explorer relearning every 10 steps does not learn 300 times over 3,000 transitions."""

    def __init__(self, learn) -> None:
        self.learn, self.size, self.rules = learn, 0, None

    def __call__(self, transitions) -> RuleSet:
        if self.rules is None or len(transitions) >= self.size * (1 + RELEARN_GROWTH):
            self.size, self.rules = len(transitions), self.learn(transitions)
        return self.rules


def make_explorer(name: str, domain: PddlgymDomain, learn):
    sig = domain.rules.signature
    if name == "random":
        return RandomExplorer()
    if name == "rex":
        return Rex(sig, learn, GLIB_REX)
    if name == "oracle":
        return OracleExplorer(domain.rules, learn)
    return make_goal_babbler(name, sig, learn, RELEARN_EVERY)


class TypedWorld(RuleSetWorld):
    """The true rules as the world, acting with the domain's typed actions."""

    domain: PddlgymDomain | None = None

    def actions(self):
        return self.domain.actions(self.state)


def success_rate(rules: RuleSet, domain: PddlgymDomain, limit: int, rng: np.random.Generator,
                 search_seconds: float) -> float:
    """The share of the domain's test problems whose goal FF-Replan's method on ``rules``
    reaches in the true world within ``limit`` steps."""
    solved = 0
    for problem in domain.test:
        world = RuleSetWorld(domain.rules, problem.state, rng)
        try:
            policy = AllOutcomesReplanner(rules, problem.goal, problem.state, search_seconds,
                                          references=True)
        except ValueError:  # learned rules beyond the determinisation (none expected here)
            continue
        for _ in range(limit):
            if problem.goal.holds(world.state, rules.signature):
                break
            plan = policy.plan(world.state, None, rng)
            if plan.action is None:
                break
            world.step(plan.action)
        solved += problem.goal.holds(world.state, rules.signature)
    return solved / len(domain.test)


class NdrLearner:
    """ndr as a checkpoint learner: one run of the peer per call, in a fresh folder; the
    reason of a failed call (a crash, a timeout) is kept, and ``None`` returned."""

    def __init__(self, signature, seed: int, timeout: float = NDR_TIMEOUT) -> None:
        found = ndr_python()
        if found is None:
            raise RuntimeError(not_built("ndr"))
        self.python, self.source = found
        self.signature, self.seed, self.timeout = signature, seed, timeout
        self.failure: str | None = None

    def __call__(self, transitions: Sequence[Transition]) -> RuleSet | None:
        with tempfile.TemporaryDirectory(prefix="glib-ndr-") as folder:
            rules, call = learn_rules_with_ndr(self.python, self.source, Path(folder),
                                               self.signature, transitions, self.timeout,
                                               self.seed)
        self.failure = None if rules is not None else call.reason()
        return rules


def toolkit_learner(signature, criterion: str = GLIB_CRITERION
                    ) -> Callable[[Sequence[Transition]], RuleSet]:
    """The toolkit's learner with the score ``criterion`` (``nidrules.learn_rules``)."""
    return lambda transitions: learn_rules(transitions, signature, criterion=criterion).rules


def checkpoint_learners(names: Sequence[str], signature, seed: int,
                        criterion: str = GLIB_CRITERION
                        ) -> dict[str, Callable[[Sequence[Transition]], RuleSet | None]]:
    """The learners tested at every checkpoint, by name (:data:`LEARNERS`)."""
    learners: dict[str, Callable] = {}
    for name in names:
        if name == "toolkit":
            learners[name] = toolkit_learner(signature, criterion)
        elif name == "ndr":
            learners[name] = NdrLearner(signature, seed)
        else:
            raise ValueError(f"unknown learner {name!r}; expected one of {', '.join(LEARNERS)}")
    return learners


def run_curve(name: str, explorer_name: str, seed: int, points: int, search_seconds: float,
              steps: int | None = None, learners: Sequence[str] = ("toolkit",),
              criterion: str = GLIB_CRITERION) -> list[dict]:
    """One learning curve: a record per checkpoint and learner (domain, explorer, learner,
    seed, steps, success, rules, seconds, learn_seconds; a failed ndr run's record has
    success ``None`` and its ``failure``). ``criterion``: the toolkit learner's score, for
    the checkpoints and the explorers' own learning."""
    domain = pddlgym_domain(name)
    setting = SETTINGS[name]
    budget = steps or setting.steps
    sig = domain.rules.signature
    rng = np.random.default_rng([seed, EXPLORERS.index(explorer_name)])
    test_rng = np.random.default_rng([seed, 99])
    tested_by = checkpoint_learners(learners, sig, seed, criterion)
    explorer = make_explorer(explorer_name, domain,
                             GrowingLearner(toolkit_learner(sig, criterion)))
    world = TypedWorld(domain.rules, domain.train[0].state, rng)
    world.domain = domain
    wanted = set(checkpoints(budget, points))
    transitions: list[Transition] = []
    records, problem, length = [], None, 0
    # as GLIB's code: in a deterministic domain the same rules need not be tested again
    deterministic = all(len(r.outcomes) == 1 and r.noise == 0 for r in domain.rules.rules)
    tested: dict[str | None, float] = {}
    began = time.perf_counter()
    for step in range(1, budget + 1):
        if problem is None or length >= setting.episode or problem.goal.holds(world.state, sig):
            problem = domain.train[int(rng.integers(len(domain.train)))]
            world.reset(problem.state)
            length = 0
        state = world.state
        decision = explorer.choose(state, world.actions(), rng)
        transition = Transition(state, decision.action, world.step(decision.action))
        explorer.observe(transition)
        transitions.append(transition)
        length += 1
        if step not in wanted:
            continue
        for learner_name, learner in tested_by.items():
            learning_began = time.perf_counter()
            rules = learner(transitions)
            record = {"domain": name, "explorer": explorer_name, "learner": learner_name,
                      "seed": seed, "steps": step, "success": None, "rules": None,
                      "learn_seconds": time.perf_counter() - learning_began}
            if rules is None:
                record["failure"] = learner.failure
            else:
                key = format_rules(rules) if deterministic else None
                if key is None or key not in tested:
                    tested[key] = success_rate(rules, domain, setting.test_limit, test_rng,
                                               search_seconds)
                record.update(success=tested[key], rules=len(rules.rules))
            record["seconds"] = time.perf_counter() - began
            records.append(record)
    return records
