"""Exploration for learning NID rules: relational exploration, REX (Lang, Toussaint & Kersting,
"Exploration in relational domains for model-based reinforcement learning", JMLR 13, 2012),
E3-style, with PRADA as the planner of planned exploration.

**Count function** (after the paper's context-based count): the rules learned so far
partition the state-action pairs by the rule that covers them, and each rule's part further
by the pair's *argument context* x(s, a): the atoms of s (primitive and derived) that mention
an argument of the action or an object the covering rule's deictic references bind (pddlgym's
robot in ``pickup(X): {Y: robot(Y)}``, whose hand is full or empty), each argument replaced
by its position (a referred object by the action's arity plus its place among the
references) and every other object by a wildcard (``inside(*, Y)``: something is inside Y),
and the 0-ary ones. A pair covered by rule r is as well known as the experience of its rule
in its argument context,

    c(s, a) = sum_{(s_e, a_e) in E} [r(s_e, a_e) = r(s, a), x(s_e, a_e) = x(s, a)],

so that a rule learned from a few situations is tried in the others it claims to cover (a
grab rule learned without ``inhandNil()`` is tried with a full hand, a put rule learned from
putting on objects is tried on a tray) before REX relies on it. The pairs only the default
rule covers are counted by the action's name alone while the default rule's "nothing
happens" holds for that action, and by name and argument context once the default rule was
*surprised* by the action: its experiences of the action changed the state more often than
the default rule's noise explains (a one-sided binomial test at the surprise level, with the
learned default rule's noise probability; before any rule is learned that probability is 0,
so one change surprises). A surprise is a situation no rule explains yet, so the default
rule's pairs of that action are no longer alike; but a world that changes at random (noise
outcomes) changes some of them anyway, and counting each of their contexts apart sends REX
to try every context of actions that do nothing. Surprise is judged under the current
rules: relearned rules that explain the change make the action's default pairs alike again.
The learned default rule's noise is the change rate of all the experiences it covers, the
action's own included, so the test asks whether this action changes the state more often
than the default rule's experiences on average; an action that makes up most of them is
hardly ever surprised right after a relearning.

    c(s, a) = sum_{(s_e, a_e) in E} [r(s_e, a_e) = default, name(a_e) = name(a)]
                                                   (name(a) not surprised)
    c(s, a) = sum_{(s_e, a_e) in E} [r(s_e, a_e) = default, name(a_e) = name(a),
                                     x(s_e, a_e) = x(s, a)]  (name(a) surprised)

Two options change the count (:class:`RexSettings`). Without pooling (``pool_default``
off), the default rule's pairs are counted by name and argument context whether or not the
action surprised it: an action that does nothing except in a situation no experience has
met yet (glibdoors' ``pick(key)``, which works only where the key lies) is tried again in
each new context. A *linked* context (``linked_context``) also holds the atoms of the objects
that the context's atoms mention, each such object written :data:`LINKED` (``keyat(key, L)``
links the place L, and ``at(L)`` says the robot is there), so that what an argument touches
counts too. The cleanup keeps the defaults (pooled, unlinked; tuned on its seed 500);
GLIB's protocol counts unpooled and linked (``benchmarks.glib``; tuned on seeds 0-4).

(s, a) is *known* when c(s, a) >= zeta. The paper counts by the covering rule alone (its
equations were not at hand: the forms here are ours).

**REX** (:class:`Rex`), one decision per step; the rules are relearned from all experience
every ``relearn_every`` (K) steps, and the counts of steps between relearnings are added to
the current rules' partitions as they come:

1. *direct exploration*: if some action is unknown in the current state, take the least
   known (ties at random);
2. *planned exploration*: otherwise PRADA plans, with the learned rules, towards a state with
   an unknown context: the reward of a belief is the largest probability, over the ground
   rules of the learned rules whose experience (in all argument contexts) is below zeta,
   that the ground rule's context holds (:class:`UnknownContextReward`);
3. *balanced wandering* (E3's choice in a state it cannot plan from): if no plan earns more
   than doing nothing within the horizon, the least known action (ties at random), not a
   uniformly random one.

Departures from the paper: REX's exploitation branch (plan for the task's reward when the
known part of the model suffices) is left out: the loop only explores, as the rules it
gathers experience for serve any task, not one reward. The count splits a rule's part by
argument context and pools the default rule's pairs of an action that has not surprised it
(above). Planned exploration aims at the contexts of learned rules only; the pairs the
default rule covers have no rule context to plan towards, so they are explored only when
met. Contexts are rewarded by the probability that their literals hold (PRADA's factored
belief), not by the probability that the rule is the unique cover.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.stats import binom

from cliargs import horizon as horizon_value
from cliargs import number, planner_samples, positive_float, positive_int
from cliargs.settings import fixed, setting
from nidrules import Action, RuleSet, Signature, State, Transition
from nidrules.rollout import Decision, Explorer, RandomExplorer, explore_rule_set
from nidrules.simulate import NOISE_MODELS

from .ground import GroundModel
from .planners import PRADA
from .rewards import DEFAULT_DISCOUNT, Reward

EXPLORATIONS = ("random", "rex")
DECISIONS = ("random", "direct", "planned", "wander")  # how an action was chosen
DEFAULT_ZETA = 2.0  # known after this many experiences of the context
DEFAULT_RELEARN_EVERY = 5  # K
DEFAULT_SURPRISE_LEVEL = 0.05  # of the test that the default rule was surprised
DEFAULT_HORIZON = 4  # PRADA's, as libPRADA's demo
DEFAULT_SAMPLES = 100  # PRADA's sampled sequences per planned-exploration decision

Learner = Callable[[Sequence[Transition]], RuleSet]
# ("rule", index in the rule set, argument context), ("default", name, argument context),
# ("default", name)
Partition = tuple


LINKED = -1  # an object that an atom of the state links to an argument, in a linked context


@dataclass(frozen=True)
class AtomsByObject:
    """The true atoms of a completed state (primitive and derived), by the objects they
    mention, and its 0-ary atoms: what :func:`argument_context` looks up per action."""

    by_object: dict[str, tuple[tuple[str, tuple[str, ...]], ...]]
    nullary: tuple[tuple[str, tuple[()]], ...]

    @classmethod
    def of(cls, signature: Signature, state: State) -> AtomsByObject:
        by_object: dict[str, list] = {}
        nullary = []
        for predicate, group in signature.view(state).index.items():
            for args in group:
                if not args:
                    nullary.append((predicate, args))
                for o in set(args):
                    by_object.setdefault(o, []).append((predicate, args))
        return cls({o: tuple(a) for o, a in by_object.items()}, tuple(nullary))


def argument_context(signature: Signature, state: State, action: Action,
                     referred: Sequence[str] = (), linked: bool = False,
                     atoms: AtomsByObject | None = None) -> frozenset:
    """x(s, a): the true atoms of the completed state that mention one of the action's
    arguments or of the ``referred`` objects (the covering rule's deictic references), and
    the 0-ary ones, each argument replaced by its position in the action, the k-th referred
    object by ``len(args) + k``, other objects by ``None``. ``linked`` adds the atoms of the
    objects those atoms mention (the place where the key of ``pick(key)`` lies, and whether
    the robot is there), each such object written :data:`LINKED`. ``atoms``: the state's
    :class:`AtomsByObject`, when the caller has it."""
    atoms = atoms or AtomsByObject.of(signature, state)
    where = {a: i for i, a in enumerate(action.args)}
    for k, o in enumerate(referred):
        where.setdefault(o, len(action.args) + k)
    chosen = set(atoms.nullary)
    for o in where:
        chosen.update(atoms.by_object.get(o, ()))
    near: set[str] = set()
    if linked:
        near = {o for _, args in chosen for o in args if o not in where}
        for o in near:
            chosen.update(atoms.by_object.get(o, ()))
    return frozenset((predicate, tuple(where.get(a, LINKED if a in near else None)
                                       for a in args))
                     for predicate, args in chosen)


def surprising(changes: int, tries: int, noise: float, level: float) -> bool:
    """Whether ``changes`` state changes in ``tries`` are more than a noise probability
    ``noise`` explains: P(X >= changes) < ``level`` for X ~ Binomial(tries, noise), a one-sided
    test; at level 1 any change is surprising (exactly, where the p-value rounds to 1)."""
    if not changes:
        return False
    return level >= 1.0 or binom.sf(changes - 1, tries, noise) < level


class ContextCounts:
    """The count function of a rule set over experience (module docstring)."""

    def __init__(self, rules: RuleSet, experience: Sequence[Transition] = (),
                 surprise_level: float = DEFAULT_SURPRISE_LEVEL, pool: bool = True,
                 linked: bool = False) -> None:
        if not 0.0 < surprise_level <= 1.0:
            raise ValueError(f"surprise_level must be in (0, 1], got {surprise_level!r}")
        self.rules = rules
        self.surprise_level = surprise_level
        self.pool, self.linked = pool, linked
        self._atoms: tuple[State | None, AtomsByObject | None] = (None, None)
        self._index = {id(r): i for i, r in enumerate(rules.rules)}
        self.counter: Counter[Partition] = Counter()
        self.per_rule: Counter[int] = Counter()  # each rule's experience, all contexts
        self.default_tries: Counter[str] = Counter()  # default-covered experiences per action
        self.default_changes: Counter[str] = Counter()  # ... of them that changed the state
        self._surprised: set[str] = set()  # the actions that surprised the default rule
        for t in experience:
            self.add(t)

    def _finest(self, state: State, action: Action) -> Partition:
        """The covering rule (or the default rule and the action's name) and the argument
        context of a pair."""
        rule, substitution = self.rules.covering(state, action)
        referred = [substitution[v] for v in rule.variables()
                    if v not in rule.action.args and v in substitution]
        if self._atoms[0] is not state:  # one state's atoms serve all its actions
            self._atoms = (state, AtomsByObject.of(self.rules.signature, state))
        x = argument_context(self.rules.signature, state, action, referred, self.linked,
                             self._atoms[1])
        if rule.is_default:
            return ("default", action.name, x)
        return ("rule", self._index[id(rule)], x)

    def partition(self, state: State, action: Action) -> Partition:
        """The part a pair is counted in: its rule and argument context; for the default
        rule the action's name, and the argument context too once the default rule was
        surprised by that action (or always, without pooling)."""
        part = self._finest(state, action)
        if part[0] == "default" and self.pool and not self.surprised(action.name):
            return part[:2]
        return part

    def surprised(self, name: str) -> bool:
        """Whether the default rule's experiences of action ``name`` changed the state more
        often than the default rule's noise explains: the chance of so many changes or more
        in so many tries, were each a noise outcome of the default rule, is below the
        surprise level (a one-sided binomial test; at level 1 every change surprises)."""
        return name in self._surprised

    def _test_surprise(self, name: str) -> None:
        """Redo :meth:`surprised`'s test for ``name`` after its counts changed."""
        if surprising(self.default_changes[name], self.default_tries[name],
                      self.rules.default.noise, self.surprise_level):
            self._surprised.add(name)
        else:  # more tries that changed nothing can withdraw a surprise
            self._surprised.discard(name)

    def add(self, transition: Transition) -> None:
        part = self._finest(transition.state, transition.action)
        self.counter[part] += 1
        if part[0] == "rule":
            self.per_rule[part[1]] += 1
            return
        self.counter[part[:2]] += 1
        self.default_tries[part[1]] += 1
        if transition.next_state != transition.state:  # atoms or function values changed
            self.default_changes[part[1]] += 1
        self._test_surprise(part[1])

    def count(self, state: State, action: Action) -> int:
        return self.counter[self.partition(state, action)]

    def counts(self, state: State, actions: Sequence[Action]) -> np.ndarray:
        return np.array([self.count(state, a) for a in actions], dtype=float)

    def unknown_rules(self, zeta: float) -> list[int]:
        """Indices of the learned rules whose experience (all contexts) is below ``zeta``."""
        return [i for i in range(len(self.rules.rules)) if self.per_rule[i] < zeta]


@dataclass(frozen=True, eq=False)
class UnknownContextReward(Reward):
    """Planned exploration's reward: the largest probability that the context of a ground
    rule of an unknown rule (``unknown``: indices into the rule set) holds; on a concrete
    state, 1 if some unknown rule covers some ground action, else 0."""

    rules: RuleSet
    unknown: tuple[int, ...]
    discount: float = DEFAULT_DISCOUNT
    _tables: dict = field(default_factory=dict, repr=False)

    def symbols(self) -> set[str]:
        return set()  # the model grounds what the rules' contexts use

    def maximum(self) -> float:
        return 1.0

    def __call__(self, state: State, signature: Signature) -> float:
        wanted = set(self.unknown)
        index = {id(r): i for i, r in enumerate(self.rules.rules)}
        return float(any(index.get(id(self.rules.covering(state, a).rule)) in wanted
                         for a in self.rules.ground_actions(state)))

    def _table(self, model: GroundModel) -> tuple[np.ndarray, np.ndarray]:
        """(pos, neg) context columns of the unknown ground rules of every ground action."""
        key = id(model)
        if key not in self._tables:
            wanted = np.array(self.unknown, dtype=np.int64)
            width = max((g.pos.shape[1] for g in model.ground_rules), default=1)
            pos, neg = [], []
            for g in model.ground_rules:
                keep = np.isin(g.lifted, wanted)
                pad = width - g.pos.shape[1]
                pos.append(np.pad(g.pos[keep], ((0, 0), (0, pad)), constant_values=model.TRUE))
                neg.append(np.pad(g.neg[keep], ((0, 0), (0, pad)), constant_values=model.FALSE))
            empty = np.zeros((0, width), dtype=np.int64)
            self._tables[key] = (np.vstack(pos) if pos else empty,
                                 np.vstack(neg) if neg else empty)
        return self._tables[key]

    def expected(self, model: GroundModel, ext: np.ndarray) -> np.ndarray:
        pos, neg = self._table(model)
        if not len(pos):
            return np.zeros(len(ext))
        q = ext[:, pos].prod(axis=2) * (1.0 - ext[:, neg]).prod(axis=2)  # (N, R)
        return q.max(axis=1)


@dataclass(frozen=True)
class RexSettings:
    """REX's options: the known-ness threshold zeta, relearning every K steps, PRADA's
    horizon and samples for planned exploration, the exploration reward's discount, and the
    level of the test that the default rule was surprised (:meth:`ContextCounts.surprised`)."""

    zeta: float = setting(DEFAULT_ZETA, type=positive_float,
                          help="rex: a state-action pair is known when its count reaches this")
    relearn_every: int = setting(DEFAULT_RELEARN_EVERY, type=positive_int,
                                 help="rex: relearn the rules every K exploration actions")
    horizon: int = setting(DEFAULT_HORIZON, type=horizon_value,
                           help="rex: PRADA's horizon of planned exploration")
    samples: int = setting(DEFAULT_SAMPLES, type=planner_samples,
                           help="rex: PRADA's samples of planned exploration")
    discount: float = fixed(DEFAULT_DISCOUNT)
    surprise_level: float = setting(
        DEFAULT_SURPRISE_LEVEL, type=number(float, 0.0, 1.0, low_open=True),
        help="rex: the significance level of the test that an action's experiences no "
             "learned rule covers changed the state more often than noise explains (1: every "
             "change counts)")
    pool_default: bool = setting(
        True, help="rex: count the default rule's pairs of an action it was not surprised by "
                   "under the action's name alone (off: by argument context, "
                   "as a rule's pairs)")
    linked_context: bool = setting(
        False, help="rex: the argument context also holds the atoms of the objects its atoms "
                    "link to the action's arguments (where the key of pick(key) lies)")


class Rex:
    """REX (module docstring): direct, then planned exploration, then balanced wandering,
    with the rules relearned by ``learn`` from all experience every K steps."""

    def __init__(self, signature: Signature, learn: Learner,
                 settings: RexSettings = RexSettings(),
                 experience: Sequence[Transition] = ()) -> None:
        self.learn = learn
        self.settings = settings
        self.experience: list[Transition] = list(experience)
        self._since = 0
        self._set_rules(learn(self.experience) if self.experience
                        else RuleSet(signature=signature))

    def _set_rules(self, rules: RuleSet) -> None:
        self.rules = rules
        self.counts = ContextCounts(rules, self.experience, self.settings.surprise_level,
                                    self.settings.pool_default, self.settings.linked_context)
        self.planner = PRADA(rules, self.settings.horizon, self.settings.samples)

    def observe(self, transition: Transition) -> None:
        self.experience.append(transition)
        self._since += 1
        if self._since >= self.settings.relearn_every:
            self._since = 0
            self._set_rules(self.learn(self.experience))
        else:
            self.counts.add(transition)

    def choose(self, state: State | None, actions: Sequence[Action],
               rng: np.random.Generator) -> Decision:
        if state is None:
            raise ValueError("REX chooses from the state: it needs one (a perception)")
        counts = self.counts.counts(state, actions)
        unknown = np.flatnonzero(counts < self.settings.zeta)
        if len(unknown):
            k = _least(counts, unknown, rng)
            return Decision(actions[k], "direct", float(counts[k]))
        targets = tuple(self.counts.unknown_rules(self.settings.zeta))
        if targets:
            reward = UnknownContextReward(self.rules, targets, self.settings.discount)
            plan = self.planner.plan(state, reward, rng)
            if plan.action is not None and plan.action in actions:
                return Decision(plan.action, "planned", self.counts.count(state, plan.action))
        k = _least(counts, np.arange(len(actions)), rng)
        return Decision(actions[k], "wander", float(counts[k]))


def _least(counts: np.ndarray, among: np.ndarray, rng: np.random.Generator) -> int:
    """The index of a least counted action of ``among`` (ties at random)."""
    return int(rng.choice(among[counts[among] == counts[among].min()]))


def make_explorer(name: str, signature: Signature, learn: Learner,
                  settings: RexSettings = RexSettings()) -> Explorer:
    """An explorer by name (:data:`EXPLORATIONS`)."""
    if name == "random":
        return RandomExplorer()
    if name == "rex":
        return Rex(signature, learn, settings)
    raise ValueError(f"unknown exploration {name!r}; expected one of {', '.join(EXPLORATIONS)}")


def explore_rules_world(truth: RuleSet, starts: Sequence[State], steps: int,
                        explorer: Explorer, rng: np.random.Generator, episode: int = 20,
                        noise: str = "flip") -> tuple[list[Transition], list[Decision]]:
    """``steps`` exploration actions in a symbolic world whose dynamics are ``truth``: in
    episodes of ``episode`` steps, each from a start state drawn at random (the loop of
    :func:`nidrules.evaluation.sample_transitions`' random experience); the transitions and
    the decisions."""
    taken = explore_rule_set(truth, starts, steps, explorer, rng, episode, NOISE_MODELS[noise])
    return [t.transition for t in taken], [t.decision for t in taken]
