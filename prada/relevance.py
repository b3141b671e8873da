"""Which ground actions can matter to a reward within the horizon: a backward search (goal
regression) over the grounded network, which focuses PRADA's proposal.

PRADA's proposal draws actions in proportion to the probability that a state-changing rule
applies. With many objects nearly every action applies and almost none matters: at 60
objects of the robot domain about 50 grab actions apply, one of them starts the plan for
``on(c1, c2)``, and a sequence of two chosen actions has a chance of about 1/3000. Regression
says which actions can lead to the reward within the remaining steps:

* depth 0 needs the literals the reward looks at, with the value it wants (``on(c1, c2)``
  true; either value of the atoms of a maximised function);
* a ground rule *serves* a needed primitive literal when one of its outcomes makes it so
  (the noise outcome, which the network takes as no change, serves nothing);
* the literals of a serving rule's context (its references' restrictions included) are
  needed at the next depth;
* a derived literal is needed through the literals it is defined from: a conjunction's body
  with its signs (negated for a false head), a closure's base with the same value, the inputs
  of a function (a count, an aggregate, a difference, a comparison) with either value.

An action's depth is the smallest depth of its serving ground rules (``inf`` if none). The
uniqueness conditions of deictic references (no other candidate may hold) are not
regressed: relevance is a proposal's focus, not a pruning, so a missed action only loses
focus (PRADA still draws half of its samples from the unfocused proposal).
"""

from __future__ import annotations

import numpy as np
from scipy import sparse

from . import derived
from .frontier import Frontier
from .ground import GroundModel
from .rewards import Reward


def _node(column: int | np.ndarray, value: bool | np.ndarray) -> int | np.ndarray:
    """Index of the literal node (column, value): two nodes per column of the network."""
    return 2 * np.asarray(column) + np.asarray(value, dtype=np.int64)


class _Graph:
    """Edges from a needed literal node to the nodes it needs. Many-to-many definitions (a
    closure, an aggregate) go through one hub node each, so that they cost heads + inputs
    edges rather than their product."""

    def __init__(self, n_nodes: int) -> None:
        self.n_nodes = n_nodes
        self.sources: list[np.ndarray] = []
        self.targets: list[np.ndarray] = []

    def pairs(self, heads: np.ndarray, inputs: np.ndarray) -> None:
        self.sources.append(np.asarray(heads, dtype=np.int64))
        self.targets.append(np.asarray(inputs, dtype=np.int64))

    def hub(self, heads: np.ndarray, inputs: np.ndarray) -> None:
        """Any of ``heads`` needs all of ``inputs``."""
        node = self.n_nodes
        self.n_nodes += 1
        self.pairs(heads, np.full(len(heads), node))
        self.pairs(np.full(len(inputs), node), inputs)

    def matrix(self) -> sparse.csr_matrix:
        """(needs, needed) adjacency, so that ``matrix @ needed`` marks what is needed."""
        s = np.concatenate(self.sources) if self.sources else np.zeros(0, dtype=np.int64)
        t = np.concatenate(self.targets) if self.targets else np.zeros(0, dtype=np.int64)
        return sparse.csr_matrix((np.ones(len(s)), (t, s)), (self.n_nodes, self.n_nodes))


def _definitions(model: GroundModel) -> _Graph:
    """What each derived literal of the model is defined from (see the module's rules)."""
    graph = _Graph(2 * model.n_atoms)
    for ev in model._derived:
        hub = None
        if isinstance(ev, derived.Closure):  # grows with its base: the same value
            hub = ev.slots.reshape(-1), ev.base.reshape(-1), True
        elif isinstance(ev, derived.Aggregate):
            hub = np.array([ev.slot]), ev.members, False
        elif isinstance(ev, derived.Compare):
            hub = np.array([ev.slot]), np.array([ev.source]), False
        if hub is not None:
            heads, inputs, monotone = hub
            for value in (False, True):
                wanted = (value,) if monotone else (False, True)
                graph.hub(_node(heads, value),
                          np.concatenate([_node(inputs, w) for w in wanted]))
            continue
        slots = np.atleast_1d(ev.slot if isinstance(ev, derived.RewardFunction) else ev.slots)
        k, a, j = np.nonzero(np.broadcast_to(ev.valid[..., None], ev.idx.shape))
        head, body, sign = slots[k], ev.idx[k, a, j], ev.sign[k, a, j]
        if isinstance(ev, derived.Difference):
            k, a, v = np.nonzero(np.broadcast_to(ev.valid[..., None], ev.values.shape))
            head, body = np.append(head, slots[k]), np.append(body, ev.values[k, a, v])
        for value in (False, True):
            if isinstance(ev, derived.Conjunction | derived.RewardFunction):
                graph.pairs(_node(head, value), _node(body, sign == value))
            else:  # a function of its inputs: either value may raise or lower it
                for w in (False, True):
                    graph.pairs(_node(head, value), _node(body, w))
    return graph


class Relevance:
    """The regression of one grounded model: :meth:`depths` per reward and start belief."""

    def __init__(self, model: GroundModel, frontier: Frontier) -> None:
        self.model, self.frontier = model, frontier
        graph = _definitions(model)
        self.definitions = graph.matrix()
        self.n_nodes = graph.n_nodes
        rules, nodes = [], []
        for a, g in enumerate(model.ground_rules):  # Frontier's stacking of ground rules
            r = frontier.starts[a] + g.rule
            for value, made in ((True, g.set_true > 0), (False, g.touched - g.set_true > 0)):
                rules.append(r[made])
                nodes.append(_node(g.atom[made], value))
        self.serving_rule = np.concatenate(rules).astype(np.int64)
        self.served_node = np.concatenate(nodes).astype(np.int64)
        pr, pc = np.nonzero(frontier.pos != model.TRUE)
        nr, nc = np.nonzero(frontier.neg != model.FALSE)
        needs = np.concatenate([_node(frontier.pos[pr, pc], True),
                                _node(frontier.neg[nr, nc], False)])
        needing = np.concatenate([pr, nr])
        self.requires = sparse.csc_matrix((np.ones(len(needs)), (needs, needing)),
                                          (self.n_nodes, len(frontier.pos)))

    def held(self, ext: np.ndarray) -> np.ndarray:
        """(nodes,) the literals that hold (with probability at least 1/2) in a completed
        belief row; hub nodes never do."""
        held = np.zeros(self.n_nodes, dtype=bool)
        held[0:2 * self.model.n_atoms:2] = ext < 0.5
        held[1:2 * self.model.n_atoms:2] = ext >= 0.5
        return held

    def _closed(self, needed: np.ndarray, held: np.ndarray) -> np.ndarray:
        """The needed literals that do not hold yet, with what the derived ones among them
        are defined from."""
        needed = needed & ~held
        while True:
            more = (needed | (self.definitions @ needed.astype(float) > 0)) & ~held
            if (more == needed).all():
                return needed
            needed = more

    def depths(self, reward: Reward, horizon: int, ext: np.ndarray) -> np.ndarray:
        """(A,) each ground action's regression depth below ``horizon`` from the completed
        start belief ``ext`` (``inf``: it cannot matter; 0 for every action when the reward
        can look at any atom).

        Literals that hold in the start need no rule. Of the rules that serve a needed
        literal, only the ones with the fewest context literals not holding yet are followed
        (the cheapest way to it, as relaxed-plan heuristics choose), so that, e.g., grabbing
        c1 from where it lies is followed and grabbing it from every other object is not."""
        targets = reward.targets(self.model)
        A = self.frontier.n_actions
        if targets is None:
            return np.zeros(A)
        held = self.held(ext)
        missing = np.asarray(self.requires.T @ (~held).astype(float)).reshape(-1)
        needed = np.zeros(self.n_nodes, dtype=bool)
        for column, value in targets:
            for v in (False, True) if value is None else (value,):
                needed[_node(column, v)] = True
        rule_depth = np.full(len(missing), np.inf)
        r, v = self.serving_rule, self.served_node
        nothing = np.zeros(self.n_nodes, dtype=bool)
        served, again = nothing.copy(), nothing.copy()
        protecting = np.zeros(self.n_nodes)  # how many chosen rules' contexts need each node
        for depth in range(horizon):  # ``again``: threatened literals, needed though held
            needed = self._closed(needed, held | served) | (again & ~served)
            candidate = needed[v] & np.isinf(rule_depth[r])
            if not candidate.any():
                break
            cheapest = np.full(self.n_nodes, np.inf)
            np.minimum.at(cheapest, v[candidate], missing[r[candidate]])
            chosen = np.zeros(len(missing))
            chosen[r[candidate & (missing[r] == cheapest[v])]] = 1.0
            rule_depth[chosen > 0] = depth
            served |= needed
            context = self.requires @ chosen > 0
            contexts = self._contexts(chosen > 0)
            protecting += np.asarray(contexts.sum(axis=1)).reshape(-1)
            needed, again = context, self._threatened(chosen > 0, contexts, protecting)
        action_depth = np.full(A, np.inf)
        np.minimum.at(action_depth, self.frontier.action_of_rule, rule_depth)
        return action_depth

    def _contexts(self, chosen: np.ndarray) -> sparse.csc_matrix:
        """(nodes, chosen rules) the literals each chosen rule's context needs, a derived
        literal's definition included (``inhandNil()`` needs ``not inhand(x)`` for every x),
        whether they hold or not."""
        C = self.requires[:, np.flatnonzero(chosen)] > 0
        while True:
            more = (C + (self.definitions @ C)) > 0
            if more.nnz == C.nnz:
                return more.tocsc()
            C = more

    def _threatened(self, chosen: np.ndarray, contexts: sparse.csc_matrix,
                    protecting: np.ndarray) -> np.ndarray:
        """Literals that a chosen rule's outcome undoes although another chosen rule's context
        needs them (grabbing c3 off c2 fills the hand that grabbing c1 needs empty): they are
        needed again, so that putting c3 down is followed too. A rule's own context, which
        its outcome consumes, is no threat, whether the rule names the literal or a derived
        literal of its context is defined from it (grabbing c3 alone empties no hand for
        itself): the literal must be needed by a chosen rule other than the one undoing it.

        ``contexts`` is :meth:`_contexts` of ``chosen``; ``protecting`` counts, per node,
        the chosen rules so far (at this depth and the ones before) whose contexts need it."""
        column = np.full(len(chosen), -1)
        column[np.flatnonzero(chosen)] = np.arange(contexts.shape[1])
        mine = chosen[self.serving_rule]
        rules, undone = self.serving_rule[mine], self.served_node[mine] ^ 1
        own = np.asarray(contexts[undone, column[rules]]).reshape(-1)
        threatened = np.zeros(self.n_nodes, dtype=bool)
        threatened[undone[protecting[undone] > own]] = True
        return threatened
