"""Planners over NID rule sets: PRADA and A-PRADA (Lang & Toussaint 2010) and the sampled-model
baselines UCT and SST. All are called as ``planner.plan(start, reward, rng)`` and return a
:class:`Plan` whose first action is the one to take.

PRADA samples action sequences of length ``horizon`` from the grounded network: at each step
an action is drawn in proportion to the probability that a state-changing rule applies to it,
the factored frontier predicts the next marginals, and the sequence's value is its expected
discounted reward. After the last action the belief is assumed to persist up to the horizon, so
that plans of different lengths compare fairly. The best sequence is kept; when replanning the
previous best plan, shifted by one, is evaluated among the samples. A-PRADA then tries to
shorten the best plan by dropping actions while that improves its value.
"""

from __future__ import annotations

import math
import time
from abc import ABC, abstractmethod
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from nidrules import Action, Atom, RuleSet, State

from .frontier import Frontier
from .ground import GroundModel
from .rewards import Reward

Start = State | Mapping[Atom, float]


@dataclass
class Plan:
    actions: list[Action]
    value: float
    seconds: float = 0.0

    @property
    def action(self) -> Action | None:
        return self.actions[0] if self.actions else None

class Planner(ABC):
    name = "planner"

    @abstractmethod
    def plan(self, start: Start, reward: Reward, rng: np.random.Generator,
             previous: Plan | None = None) -> Plan:
        """A plan from ``start`` (a state, or marginals of ground atoms)."""


def _objects_and_functions(start: Start, rules: RuleSet):
    if isinstance(start, State):
        return start.sorted_objects(), dict(start.functions)
    objects = sorted({a for atom in start for a in atom.args})
    return objects, {}


@dataclass
class PRADA(Planner):
    """PRADA with ``samples`` sampled sequences of length ``horizon``; ``adaptive`` for A-PRADA."""

    rules: RuleSet
    horizon: int = 4
    samples: int = 500
    adaptive: bool = False
    _models: dict = field(default_factory=dict, repr=False)

    @property
    def name(self) -> str:
        return "aprada" if self.adaptive else "prada"

    def grounded(self, start: Start, reward: Reward) -> tuple[GroundModel, Frontier]:
        """The grounded model of the start's objects (cached), with what ``reward`` needs."""
        objects, functions = _objects_and_functions(start, self.rules)
        needs = frozenset(lit.atom.predicate for lit in reward.literals())
        key = (tuple(objects), tuple(sorted(functions.items())), needs)
        if key not in self._models:
            model = GroundModel(self.rules, objects, functions)
            reward.prepare(model)
            self._models[key] = (model, Frontier(model))
        return self._models[key]

    def evaluate(self, model: GroundModel, frontier: Frontier, P0: np.ndarray,
                 sequences: np.ndarray, lengths: np.ndarray, reward: Reward) -> np.ndarray:
        """Expected discounted reward of action-index sequences (N, H) of given lengths."""
        N = len(sequences)
        P = np.repeat(P0[None, :], N, axis=0)
        values = np.zeros(N)
        for t in range(self.horizon):
            ext = model.complete(P)
            active = t < lengths
            if active.any():
                u = frontier.unique(frontier.context(ext[active]))
                P_next = P.copy()
                P_next[active] = frontier.step(P[active], u, sequences[active, t])
                P = P_next
                ext = model.complete(P)
            values += reward.discount**t * reward.expected(model, ext)
        return values

    def plan(self, start, reward, rng, previous=None):
        t0 = time.perf_counter()
        model, frontier = self.grounded(start, reward)
        P0 = model.marginals(start)
        N, H = self.samples, self.horizon
        if not model.actions:
            return Plan([], 0.0, time.perf_counter() - t0)
        sequences = np.zeros((N, H), dtype=np.int64)
        forced = self._forced(model, previous)
        P = np.repeat(P0[None, :], N, axis=0)
        values = np.zeros(N)
        for t in range(H):
            ext = model.complete(P)
            u = frontier.unique(frontier.context(ext))
            w = frontier.applicability(u)
            totals = w.sum(axis=1, keepdims=True)
            probs = np.where(totals > 1e-12, w / np.maximum(totals, 1e-300),
                             1.0 / frontier.n_actions)
            cum = np.cumsum(probs, axis=1)
            draws = (rng.random((N, 1)) * cum[:, -1:] > cum).sum(axis=1)
            actions = np.minimum(draws, frontier.n_actions - 1)
            if forced is not None and t < len(forced):
                actions[0] = forced[t]
            sequences[:, t] = actions
            P = frontier.step(P, u, actions)
            values += reward.discount**t * reward.expected(model, model.complete(P))
        best = int(np.argmax(values))
        seq, length, value = sequences[best].copy(), H, float(values[best])
        if self.adaptive:
            seq, length, value = self._shorten(model, frontier, P0, seq, length, value, reward)
        plan = [model.actions[a] for a in seq[:length]]
        return Plan(plan, value, time.perf_counter() - t0)

    def _forced(self, model: GroundModel, previous: Plan | None) -> np.ndarray | None:
        """The previous plan shifted by one, as action indices (if it still applies)."""
        if previous is None or len(previous.actions) < 2:
            return None
        shifted = previous.actions[1:]
        if any(a not in model.action_index for a in shifted):
            return None
        return np.array([model.action_index[a] for a in shifted])

    def _shorten(self, model, frontier, P0, seq, length, value, reward):
        """A-PRADA: drop actions from the best plan while the value improves."""
        improved = True
        while improved and length > 1:
            improved = False
            candidates = np.array([np.append(np.delete(seq, k), seq[-1])
                                   for k in range(length)])
            values = self.evaluate(model, frontier, P0, candidates,
                                   np.full(length, length - 1), reward)
            k = int(np.argmax(values))
            if values[k] > value + 1e-12:
                seq, length, value = candidates[k], length - 1, float(values[k])
                improved = True
        return seq, length, value


def _concrete_actions(rules: RuleSet, start: Start, planner: str) -> list[Action]:
    """The ground actions of a concrete start state (sampled-model planners need one)."""
    if not isinstance(start, State):
        raise TypeError(f"{planner.upper()} plans from concrete states, not from atom "
                        "probabilities; use PRADA for those")
    return rules.ground_actions(start)


@dataclass
class UCT(Planner):
    """Upper confidence bounds applied to trees, with the rule set as a sampled model."""

    rules: RuleSet
    horizon: int = 4
    episodes: int = 2000
    c: float = 1.0
    name = "uct"

    def plan(self, start, reward, rng, previous=None):
        t0 = time.perf_counter()
        sig, actions = self.rules.signature, _concrete_actions(self.rules, start, self.name)
        tree: dict = {}  # (depth, state) -> [visits, counts per action, values per action]

        def node(d, s):
            n = tree.get((d, s))
            if n is None:
                n = tree[(d, s)] = [0, [0] * len(actions), [0.0] * len(actions)]
            return n

        for _ in range(self.episodes):
            s, path = start, []
            for d in range(self.horizon):
                n = node(d, s)
                untried = [k for k, c in enumerate(n[1]) if c == 0]
                if untried:
                    a = untried[int(rng.integers(len(untried)))]
                else:
                    logn = math.log(n[0])
                    scores = [q + self.c * math.sqrt(logn / c) for q, c in zip(n[2], n[1],
                                                                                 strict=True)]
                    best = max(scores)
                    ties = [k for k, v in enumerate(scores) if v >= best - 1e-12]
                    a = ties[int(rng.integers(len(ties)))]
                s2 = self.rules.sample(s, actions[a], rng)
                path.append((n, a, reward(s2, sig)))
                s = s2
            G = 0.0
            for n, a, r in reversed(path):
                G = r + reward.discount * G
                n[0] += 1
                n[1][a] += 1
                n[2][a] += (G - n[2][a]) / n[1][a]
        plan, s = [], start
        for d in range(self.horizon):
            n = tree.get((d, s))
            if n is None or not n[0]:
                break
            a = max(range(len(actions)), key=lambda k: (n[1][k], n[2][k]))
            plan.append(actions[a])
            if d == 0:
                value = n[2][a]
            s = self.rules.sample(s, actions[a], np.random.default_rng(0))
        return Plan(plan, value if plan else 0.0, time.perf_counter() - t0)


@dataclass
class SST(Planner):
    """Sparse sampling trees (Kearns et al.): ``branching`` successor samples per action."""

    rules: RuleSet
    horizon: int = 2
    branching: int = 3
    name = "sst"

    def plan(self, start, reward, rng, previous=None):
        t0 = time.perf_counter()
        sig, actions = self.rules.signature, _concrete_actions(self.rules, start, self.name)

        def value(s: State, d: int) -> tuple[float, int]:
            if d == 0:
                return 0.0, -1
            best, best_a = -math.inf, -1
            for k, a in enumerate(actions):
                total = 0.0
                for _ in range(self.branching):
                    s2 = self.rules.sample(s, a, rng)
                    total += reward(s2, sig) + reward.discount * value(s2, d - 1)[0]
                q = total / self.branching
                if q > best + 1e-12 or (abs(q - best) <= 1e-12 and rng.random() < 0.5):
                    best, best_a = q, k
            return best, best_a

        v, a = value(start, self.horizon)
        return Plan([actions[a]] if a >= 0 else [], v, time.perf_counter() - t0)


def make_planner(name: str, rules: RuleSet, horizon: int | None = None,
                 samples: int | None = None) -> Planner:
    """A planner by name with the libPRADA demo's settings unless given: PRADA horizon 4 and
    500 samples; UCT horizon 4, 2000 episodes, c = 1; SST horizon 2, branching 3."""
    if name in ("prada", "aprada"):
        return PRADA(rules, horizon or 4, samples or 500, adaptive=name == "aprada")
    if name == "uct":
        return UCT(rules, horizon or 4, samples or 2000)
    if name == "sst":
        return SST(rules, horizon or 2, samples or 3)
    raise ValueError(f"unknown planner {name!r}; expected prada, aprada, uct or sst")


__all__ = ["PRADA", "SST", "UCT", "Plan", "Planner", "make_planner"]
