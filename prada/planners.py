"""Planners over NID rule sets: PRADA and A-PRADA (Lang & Toussaint 2010) and the sampled-model
baselines UCT and SST. All are called as ``planner.plan(start, reward, rng)`` and return a
:class:`Plan` whose first action is the one to take.

A plan's value is libPRADA's: the expected discounted reward of the states from the start on,
``sum_{t=0}^{H} gamma^t E[R(s_t)]`` (the start state's reward included, undiscounted). A plan
is taken only when its value beats doing nothing (the start's reward kept for the horizon) by
more than ``threshold`` (libPRADA's demos use 0.05); otherwise the planner returns no action
and says why, as libPRADA does.

PRADA samples action sequences of length ``horizon`` from the grounded network: at each step an
action is drawn in proportion to the probability that a state-changing rule applies to it, the
factored frontier predicts the next marginals, and the sequence's value is its expected
discounted reward. With many objects nearly every action applies and few matter, so by default
half of the samples (``focus``) draw only among the actions that a regression from the reward
says can still matter within the remaining steps (:mod:`prada.relevance`); the other half use
the paper's proposal, and ``focus=0`` is the paper's PRADA. After the last action the belief is
assumed to persist up to the horizon, so that plans of different lengths compare fairly. The
best sequence is kept; when replanning the previous best plan, shifted by one, is evaluated
among the samples. A-PRADA then tries to shorten the best plan by dropping actions while that
improves its value. UCT and SST consider only actions that a rule other than the default rule
covers (libPRADA's rule), and their sampled model, like PRADA's network, takes the noise
outcome as no change.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace

import numpy as np

from nidrules import Action, RuleSet, State
from nidrules.rules import keep_state

from .frontier import Frontier
from .ground import GroundModel, static_atoms
from .plans import DEFAULT_THRESHOLD, Plan, Planner, Start, decide, do_nothing_value
from .relevance import Relevance
from .rewards import Reward

DEFAULT_FOCUS = 0.5  # the share of PRADA's samples drawn from the focused proposal
DEFAULT_REACH = 32  # the longest horizon PRADA doubles to when nothing earns within its own one


def _normalised(weights: np.ndarray, fallback: np.ndarray) -> np.ndarray:
    """Rows of ``weights`` scaled to sum to 1; ``fallback``'s rows where a row has none."""
    totals = weights.sum(axis=1, keepdims=True)
    return np.where(totals > 1e-12, weights / np.maximum(totals, 1e-300), fallback)


def in_time(depths: np.ndarray, steps_left: int) -> np.ndarray:
    """The actions whose regression depth fits in the ``steps_left`` steps from now on, this
    one included: an action at depth d needs d more actions after it (depth 0 makes the
    reward itself), so d < steps_left; at the horizon's last step only depth 0 is drawn."""
    return depths < steps_left


def _objects_and_functions(start: Start, rules: RuleSet):
    if isinstance(start, State):
        return start.sorted_objects(), dict(start.functions)
    objects = sorted({a for atom in start for a in atom.args})
    return objects, {}


@dataclass
class PRADA(Planner):
    """PRADA with ``samples`` sampled sequences of length ``horizon``; ``adaptive`` for A-PRADA.
    A ``focus`` share of the samples draws only actions that can still matter to the reward
    (:mod:`prada.relevance`), the rest from the paper's proposal."""

    rules: RuleSet
    horizon: int = 4
    samples: int = 500
    adaptive: bool = False
    threshold: float = DEFAULT_THRESHOLD
    noise_softener: float = 0.0
    focus: float = DEFAULT_FOCUS
    condition: bool = True
    reach: int | None = None
    _models: dict = field(default_factory=dict, repr=False)
    _relevance: dict = field(default_factory=dict, repr=False)

    @property
    def name(self) -> str:
        return "aprada" if self.adaptive else "prada"

    def grounded(self, start: Start, reward: Reward) -> tuple[GroundModel, Frontier]:
        """The grounded model of the start's objects (cached), with what ``reward`` needs."""
        objects, functions = _objects_and_functions(start, self.rules)
        needs = frozenset(lit.atom.predicate for lit in reward.literals())
        static = static_atoms(self.rules, start)
        key = (tuple(objects), tuple(sorted(functions.items())), needs, static)
        if key not in self._models:
            model = GroundModel(self.rules, objects, functions, static)
            reward.prepare(model)
            self._models[key] = (model, Frontier(model, self.noise_softener))
        return self._models[key]

    def evaluate(self, model: GroundModel, frontier: Frontier, P0: np.ndarray,
                 sequences: np.ndarray, lengths: np.ndarray, reward: Reward,
                 horizon: int | None = None) -> np.ndarray:
        """Value of action-index sequences (N, H) of given lengths (libPRADA's convention)
        over ``horizon`` steps (default: the planner's); ``P0`` is one start belief (n,) or
        one per sequence (N, n)."""
        P = np.broadcast_to(P0, (len(sequences), P0.shape[-1])).copy()
        ext = model.complete(P)
        values = reward.expected(model, ext)
        for t in range(self.horizon if horizon is None else horizon):
            active = t < lengths
            if active.any():
                u = frontier.coverage(ext[active])
                P = P.copy()
                P[active] = frontier.step(P[active], u, sequences[active, t])
                ext = model.complete(P)
            values += reward.discount**(t + 1) * reward.expected(model, ext)
        return values

    def value(self, start: Start, reward: Reward, actions: list[Action]) -> float:
        """The value of a fixed plan (at most ``horizon`` actions) from ``start``."""
        model, frontier = self.grounded(start, reward)
        missing = [a for a in actions if a not in model.action_index]
        if missing or len(actions) > self.horizon:
            raise ValueError(f"a plan of at most {self.horizon} of the problem's ground actions "
                             f"was expected; got {', '.join(map(str, actions))}")
        seq = np.zeros((1, self.horizon), dtype=np.int64)
        seq[0, :len(actions)] = [model.action_index[a] for a in actions]
        return float(self.evaluate(model, frontier, model.marginals(start), seq,
                                   np.array([len(actions)]), reward)[0])

    def plan(self, start, reward, rng, previous=None):
        """The sampled plan (:meth:`sample_plan`); when none of length ``horizon`` earns more
        than doing nothing, the horizon is doubled, up to ``reach``, so that a goal beyond
        the horizon is planned for instead of the robot waiting."""
        plan = self.sample_plan(start, reward, rng, previous)
        horizon = self.horizon
        while plan.waits and horizon < (self.reach or 0):
            horizon = min(2 * horizon, self.reach)
            plan = replace(self, horizon=horizon).sample_plan(start, reward, rng, previous)
        return plan

    def sample_plan(self, start, reward, rng, previous=None) -> Plan:
        """The best of ``samples`` sampled sequences of length ``horizon`` (the paper's
        PRADA, with the focused proposal and the conditioned ranking)."""
        t0 = time.perf_counter()
        model, frontier = self.grounded(start, reward)
        N, H, A = self.samples, self.horizon, frontier.n_actions
        # The samples that took the same actions so far share one belief: the frontier runs
        # on the distinct ones (``beliefs``), ``belief[i]`` is sample i's.
        P0 = model.marginals(start)
        beliefs = P0[None, :]
        belief = np.zeros(N, dtype=np.int64)
        ext = model.complete(beliefs)
        start_reward = float(reward.expected(model, ext)[0])
        baseline = do_nothing_value(start_reward, reward.discount, H)
        if not model.actions:
            return decide([], 0.0, baseline, self.threshold, t0, "ground action")
        if not frontier.applicability(frontier.coverage(ext)).any():  # a dead end
            return decide([], 0.0, baseline, self.threshold, t0, "rule but the default rule")
        sequences = np.zeros((N, H), dtype=np.int64)
        forced = self._forced(model, previous)
        values = np.full(N, start_reward)
        depths = (self.relevance(model, frontier).depths(reward, H, ext[0]) if self.focus
                  else None)
        focused = (np.arange(N) < round(self.focus * N))[:, None]
        for t in range(H):
            u = frontier.coverage(ext)
            w = frontier.applicability(u)
            probs = _normalised(w, np.full_like(w, 1.0 / A))
            if depths is not None:  # actions that can still reach the reward in H - t steps
                mask = in_time(depths, H - t)
                probs = np.where(focused, _normalised(w * mask, probs)[belief], probs[belief])
            else:
                probs = probs[belief]
            cum = np.cumsum(probs, axis=1)
            draws = (rng.random((N, 1)) * cum[:, -1:] > cum).sum(axis=1)
            actions = np.minimum(draws, A - 1)
            if forced is not None and t < len(forced):
                actions[0] = forced[t]
            sequences[:, t] = actions
            pairs, belief = np.unique(belief * A + actions, return_inverse=True)
            parent = pairs // A
            beliefs = frontier.step(beliefs[parent], u[parent], pairs % A)
            ext = model.complete(beliefs)
            values += reward.discount**(t + 1) * reward.expected(model, ext)[belief]
        seq, length, value = self._select(model, frontier, start, reward, sequences, values,
                                          start_reward, baseline)
        plan = [model.actions[a] for a in seq[:length]]
        return decide(plan, value, baseline, self.threshold, t0, "sampled plan")

    def _select(self, model: GroundModel, frontier: Frontier, start: Start, reward: Reward,
                sequences: np.ndarray, values: np.ndarray, start_reward: float,
                baseline: float) -> tuple[np.ndarray, int, float]:
        """The best sampled sequence, its length and value (A-PRADA's shortened one).

        From a known start, the best candidates are valued again with the first action's
        outcomes apart (:meth:`conditioned`); when one of them earns more than doing nothing
        so valued, the best so valued is taken (and A-PRADA shortens it by that value).
        Otherwise no sequence reaches the reward within the horizon once the first outcome
        is known, and the frontier's value, whose mixing of outcomes rewards partial
        progress, ranks them as in the paper. The value returned is the frontier's
        (libPRADA's) either way, so that plans compare with libPRADA's and :meth:`value`."""
        H = sequences.shape[1]
        P0 = model.marginals(start)

        def frontier_value(seqs: np.ndarray, lengths: np.ndarray) -> np.ndarray:
            return self.evaluate(model, frontier, P0, seqs, lengths, reward)

        score = frontier_value
        if isinstance(start, State) and self.condition:
            top = _candidates(sequences, values)
            kept = self.conditioned(model, frontier, start, sequences[top], np.full(len(top), H),
                                    reward, start_reward)
            if kept.max() > baseline + self.threshold + 1e-12:
                values, sequences = kept, sequences[top]

                def score(seqs: np.ndarray, lengths: np.ndarray) -> np.ndarray:
                    return self.conditioned(model, frontier, start, seqs, lengths, reward,
                                            start_reward)
        best = int(np.argmax(values))
        seq, length, value = sequences[best].copy(), H, float(values[best])
        if self.adaptive:
            seq, length, value = self._shorten(score, seq, length, value)
        if score is not frontier_value:  # the plan's value stays libPRADA's
            value = float(frontier_value(seq[None, :], np.array([length]))[0])
        return seq, length, value

    def conditioned(self, model: GroundModel, frontier: Frontier, start: State,
                    sequences: np.ndarray, lengths: np.ndarray, reward: Reward,
                    start_reward: float) -> np.ndarray:
        """Values of sequences (N, H) of lengths >= 1 from a known ``start``, with the first
        action's outcomes kept apart: R(s_0) + gamma sum_o P(o) V(rest | s_1^o), each
        branch's rest valued by the factored frontier from its exact successor s_1^o.

        The frontier keeps only marginals, so after an action with several outcomes it
        mixes them: after grab(a) (succeeding with 0.67) the hand is 0.67 full and 0.33
        empty, grab(c) still applies with 0.33, and puton(b) then combines a's 0.67 in hand
        with the 0.33 of c off b, although the two never hold together; such a sequence is
        valued above the plan that clears b first, and the better the proposal samples, the
        likelier it picks it. Conditioning on the first step removes this mixing there, as
        the closed loop does when it observes the outcome and replans; libPRADA's value is
        that of :meth:`evaluate`. The noise outcome is a branch of its own (the start, or
        the start with the ``noise_softener``'s spread) as the network takes it."""
        H = sequences.shape[1]
        P0 = model.marginals(start)
        cols = np.flatnonzero(model.changeable) if self.noise_softener > 0 else []
        rows, weight, owner = [], [], []
        for a in np.unique(sequences[:, 0]):
            dist = self.rules.successors(start, model.actions[a])
            branches = [(model.marginals(s), p) for s, p in dist.outcomes]
            if dist.rule.is_default:
                branches = [(P0, 1.0)]  # the network: the default rule changes nothing
            elif dist.noise > 0:
                noisy = P0.copy()
                if len(cols):
                    noisy[cols] += self.noise_softener / len(cols) * (1.0 - 2.0 * P0[cols])
                branches.append((noisy, dist.noise))
            mine = np.flatnonzero(sequences[:, 0] == a)
            for P, p in branches:
                rows.append(np.repeat(P[None, :], len(mine), axis=0))
                weight.append(np.full(len(mine), p))
                owner.append(mine)
        owner_ = np.concatenate(owner)
        rest = np.zeros_like(sequences)
        rest[:, :H - 1] = sequences[:, 1:]
        tails = self.evaluate(model, frontier, np.vstack(rows), rest[owner_],
                              np.asarray(lengths)[owner_] - 1, reward, self.horizon - 1)
        values = np.zeros(len(sequences))
        np.add.at(values, owner_, np.concatenate(weight) * tails)
        return start_reward + reward.discount * values

    def relevance(self, model: GroundModel, frontier: Frontier) -> Relevance:
        """The regression of a grounded model (cached with it)."""
        if id(model) not in self._relevance:
            self._relevance[id(model)] = Relevance(model, frontier)
        return self._relevance[id(model)]

    def _forced(self, model: GroundModel, previous: Plan | None) -> np.ndarray | None:
        """The previous plan shifted by one, as action indices (if it still applies)."""
        if previous is None or len(previous.actions) < 2:
            return None
        shifted = previous.actions[1:]
        if any(a not in model.action_index for a in shifted):
            return None
        return np.array([model.action_index[a] for a in shifted])

    def _shorten(self, score, seq, length, value):
        """A-PRADA: drop actions from the best plan while its value (by ``score``, the
        plan's own valuation) improves."""
        improved = True
        while improved and length > 1:
            improved = False
            candidates = np.array([np.append(np.delete(seq, k), seq[-1])
                                   for k in range(length)])
            values = score(candidates, np.full(length, length - 1))
            k = int(np.argmax(values))
            if values[k] > value + 1e-12:
                seq, length, value = candidates[k], length - 1, float(values[k])
                improved = True
        return seq, length, value


CANDIDATE_FIRSTS = 6  # first actions whose best sampled sequences are valued conditioned
CANDIDATES_EACH = 2  # the sequences kept per first action


def _candidates(sequences: np.ndarray, values: np.ndarray, firsts: int = CANDIDATE_FIRSTS,
                each: int = CANDIDATES_EACH) -> np.ndarray:
    """Indices of the distinct sampled sequences worth a conditioned value: the ``each``
    best (by frontier value) of each of the ``firsts`` first actions whose best is best.
    Only the first action is taken, so the candidates differ in it first."""
    _, distinct = np.unique(sequences, axis=0, return_index=True)
    distinct = distinct[np.argsort(-values[distinct], kind="stable")]  # best first
    first = sequences[distinct, 0]
    kinds, best_at = np.unique(first, return_index=True)
    chosen = kinds[np.argsort(best_at)][:firsts]
    by_first = np.argsort(first, kind="stable")  # stable: best first within a first action
    f = first[by_first]
    group_start = np.maximum.accumulate(np.where(np.r_[True, f[1:] != f[:-1]],
                                                 np.arange(len(f)), 0))
    rank = np.empty(len(f), dtype=np.int64)
    rank[by_first] = np.arange(len(f)) - group_start
    return distinct[np.isin(first, chosen) & (rank < each)]


def _concrete_actions(rules: RuleSet, start: Start, planner: str) -> list[Action]:
    """The ground actions of a concrete start state (sampled-model planners need one)."""
    if not isinstance(start, State):
        raise TypeError(f"{planner.upper()} plans from concrete states, not from atom "
                        "probabilities; use PRADA for those")
    return rules.ground_actions(start)


def _sampled_model_start(planner: UCT | SST, start: Start, reward: Reward):
    """What UCT and SST start from: the clock, the signature, the ground actions of the
    (concrete) start state, and the value of doing nothing for the horizon."""
    t0 = time.perf_counter()
    sig = planner.rules.signature
    actions = _concrete_actions(planner.rules, start, planner.name)
    baseline = do_nothing_value(reward(start, sig), reward.discount, planner.horizon)
    return t0, sig, actions, baseline


def _sampled_model_plan(planner: UCT | SST, plan: list[Action], value: float, baseline: float,
                        t0: float) -> Plan:
    """UCT's and SST's decision: act only on a rule-covered action beating doing nothing."""
    return decide(plan, value, baseline, planner.threshold, t0, "rule-covered action")


def _covered(rules: RuleSet, state: State, actions: list[Action]) -> list[int]:
    """The actions that a rule other than the default rule covers in ``state``: the others
    do nothing that a rule predicts (libPRADA's UCT and SST leave them out)."""
    return [k for k, a in enumerate(actions) if not rules.covering(state, a).rule.is_default]


@dataclass
class UCT(Planner):
    """Upper confidence bounds applied to trees, with the rule set as a sampled model. A
    node's value is its state's reward plus the discounted value of what follows."""

    rules: RuleSet
    horizon: int = 4
    episodes: int = 2000
    c: float = 1.0
    threshold: float = DEFAULT_THRESHOLD
    name = "uct"

    def plan(self, start, reward, rng, previous=None):
        t0, sig, actions, baseline = _sampled_model_start(self, start, reward)
        tree: dict = {}  # (depth, state) -> [visits, counts, values, covered actions]

        def node(d, s):
            n = tree.get((d, s))
            if n is None:
                n = tree[(d, s)] = [0, [0] * len(actions), [0.0] * len(actions),
                                    _covered(self.rules, s, actions)]
            return n

        if not node(0, start)[3]:
            return _sampled_model_plan(self, [], baseline, baseline, t0)
        for _ in range(self.episodes):
            states, path = [start], []
            for d in range(self.horizon):
                n = node(d, states[-1])
                if not n[3]:
                    break  # no rule predicts anything here: the state stays
                untried = [k for k in n[3] if n[1][k] == 0]
                if untried:
                    a = untried[int(rng.integers(len(untried)))]
                else:
                    logn = math.log(n[0])
                    scores = {k: n[2][k] + self.c * math.sqrt(logn / n[1][k]) for k in n[3]}
                    best = max(scores.values())
                    a = rng.choice([k for k, v in scores.items() if v >= best - 1e-12])
                path.append((n, int(a)))
                states.append(self.rules.sample(states[-1], actions[int(a)], rng, keep_state))
            rewards = [reward(x, sig) for x in states]
            G = do_nothing_value(rewards[-1], reward.discount, self.horizon - len(path))
            for d in range(len(path) - 1, -1, -1):
                G = rewards[d] + reward.discount * G
                n, a = path[d]
                n[0] += 1
                n[1][a] += 1
                n[2][a] += (G - n[2][a]) / n[1][a]
        root = tree[(0, start)]
        a = max(root[3], key=lambda k: (root[1][k], root[2][k]))
        value = root[2][a]
        plan, s = [actions[a]], start
        for d in range(1, self.horizon):
            s = self.rules.sample(s, plan[-1], np.random.default_rng(0), keep_state)
            n = tree.get((d, s))
            if n is None or not n[0] or not n[3]:
                break
            plan.append(actions[max(n[3], key=lambda k: (n[1][k], n[2][k]))])
        return _sampled_model_plan(self, plan, value, baseline, t0)


@dataclass
class SST(Planner):
    """Sparse sampling trees (Kearns et al.): ``branching`` successor samples per action;
    a state's value is its reward plus the discounted value of its best action."""

    rules: RuleSet
    horizon: int = 2
    branching: int = 3
    threshold: float = DEFAULT_THRESHOLD
    name = "sst"

    def plan(self, start, reward, rng, previous=None):
        t0, sig, actions, baseline = _sampled_model_start(self, start, reward)

        def value(s: State, d: int) -> tuple[float, int]:
            r = reward(s, sig)
            covered = _covered(self.rules, s, actions) if d else []
            if not covered:
                return do_nothing_value(r, reward.discount, d), -1
            best, best_a = -math.inf, -1
            for k in covered:
                q = sum(value(self.rules.sample(s, actions[k], rng, keep_state), d - 1)[0]
                        for _ in range(self.branching)) / self.branching
                if q > best + 1e-12 or (abs(q - best) <= 1e-12 and rng.random() < 0.5):
                    best, best_a = q, k
            return r + reward.discount * best, best_a

        v, a = value(start, self.horizon)
        return _sampled_model_plan(self, [actions[a]] if a >= 0 else [], v, baseline, t0)


def make_planner(name: str, rules: RuleSet, horizon: int | None = None,
                 samples: int | None = None, threshold: float = DEFAULT_THRESHOLD,
                 noise_softener: float = 0.0, focus: float = DEFAULT_FOCUS,
                 reach: int | None = DEFAULT_REACH) -> Planner:
    """A planner by name with the libPRADA demo's settings unless given: PRADA horizon 4 and
    500 samples; UCT horizon 4, 2000 episodes, c = 1; SST horizon 2, branching 3. The noise
    softener and the focus are PRADA's (see :mod:`prada.frontier`, :class:`PRADA`)."""
    if name in ("prada", "aprada"):
        return PRADA(rules, horizon or 4, samples or 500, adaptive=name == "aprada",
                     threshold=threshold, noise_softener=noise_softener, focus=focus,
                     reach=reach)
    if name == "uct":
        return UCT(rules, horizon or 4, samples or 2000, threshold=threshold)
    if name == "sst":
        return SST(rules, horizon or 2, samples or 3, threshold=threshold)
    raise ValueError(f"unknown planner {name!r}; expected prada, aprada, uct or sst")


__all__ = ["PRADA", "SST", "UCT", "Plan", "Planner", "do_nothing_value", "make_planner"]
