"""Factored-frontier inference in the grounded network, for whole batches of beliefs.

A belief is a row of primitive-atom marginals P_t(v). One time step with ground action a:

* q_r = P(context of r) = prod of the marginals of r's literals, for every ground rule r of a
  (one ground rule per assignment of a rule's deictic variables);
* w_r = q_r prod_{levels l of r} prod_{candidates x of l, x != r's} (1 - P(x)): the probability
  that r's assignment is its rule's only resolution. The levels are the rule's deictic
  references in order (each must resolve to exactly one object given the objects before it:
  a candidate is another object satisfying the reference's restriction) and then its
  context's free variables (exactly one assignment satisfying the context); exact on known
  states, as the rules' semantics. c_k = sum_{r of rule k} w_r is the probability that rule k
  applies;
* u_r = w_r prod_{k' != k(r)} (1 - c_k'): the probability that r is the unique covering rule;
  the default rule covers the rest, 1 - sum_r u_r, and changes nothing;
* P_{t+1}(v) = P_t(v) + sum_r u_r (E_r[v] - P_t(v)), where E_r[v] = P(r's outcomes set v)
  + P(they leave v) P_t(v): libPRADA's update (``inferState``), exact on known states.
* The noise outcome changes nothing, unless a ``noise_softener`` s > 0 spreads it as libPRADA
  does: with probability s * p_noise / n (n: the primitive atoms of predicates some outcome
  changes), each such atom is set true, and with the same probability set false.

The proposal of PRADA samples actions in proportion to the probability that a state-changing
rule applies, sum of u_r over r that change the state.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import sparse

from .ground import GroundModel

Q_MAX = 1.0 - 1e-12


@dataclass
class Frontier:
    """A grounded model's rules stacked into one table for vectorised inference."""

    model: GroundModel
    noise_softener: float = 0.0

    def __post_init__(self) -> None:
        groups = self.model.ground_rules
        L = max(g.pos.shape[1] for g in groups) if groups else 1
        self.pos = np.vstack([_widen(g.pos, L, self.model.TRUE) for g in groups])
        self.neg = np.vstack([_widen(g.neg, L, self.model.FALSE) for g in groups])
        sizes = np.array([g.n_rules for g in groups])
        self.starts = np.concatenate([[0], np.cumsum(sizes)[:-1]])
        self.sizes = sizes
        self.action_of_rule = np.repeat(np.arange(len(groups)), sizes)
        self.changing = np.concatenate([g.changing for g in groups])
        self.n_actions = len(groups)
        # ground rules of one rule of one action are consecutive: they form a group
        lifted = np.concatenate([g.lifted for g in groups]) if groups else np.zeros(0, int)
        boundary = np.ones(len(lifted), dtype=bool)
        boundary[1:] = (np.diff(lifted) != 0) | (np.diff(self.action_of_rule) != 0)
        self.group_starts = np.flatnonzero(boundary)
        self.group_of_rule = np.cumsum(boundary) - 1
        action_of_group = self.action_of_rule[self.group_starts]
        first = np.ones(len(action_of_group), dtype=bool)
        first[1:] = np.diff(action_of_group) != 0
        self.action_group_starts = np.flatnonzero(first)
        self.actions_with_rules = action_of_group[self.action_group_starts]
        self._stack_levels(groups)

    def _stack_levels(self, groups) -> None:
        """One table of every action's resolution candidates; a ground rule's levels and own
        candidates as indices into it (the last level and candidate: an empty dummy)."""
        Lc = max((g.cand_pos.shape[1] for g in groups), default=1)
        self.cand_pos = np.vstack([_widen(g.cand_pos, Lc, self.model.TRUE) for g in groups] +
                                  [np.full((0, Lc), self.model.TRUE, dtype=np.int64)])
        self.cand_neg = np.vstack([_widen(g.cand_neg, Lc, self.model.FALSE) for g in groups] +
                                  [np.full((0, Lc), self.model.FALSE, dtype=np.int64)])
        C, starts, levels, own = 0, [], [], []
        n_levels = sum(len(g.level_starts) for g in groups)
        V = max((g.rule_level.shape[1] for g in groups), default=1)
        for g in groups:
            lv = _widen(g.rule_level, V, -1)
            cd = _widen(g.rule_candidate, V, -1)
            levels.append(np.where(lv >= 0, lv + len(starts), n_levels))
            own.append(np.where(cd >= 0, cd + C, len(self.cand_pos)))
            starts.extend(g.level_starts + C)
            C += len(g.cand_pos)
        level_starts = np.array(starts, dtype=np.int64)
        self.rule_level = np.vstack(levels) if levels else np.zeros((0, V), dtype=np.int64)
        # the same literals are candidates of many levels (inhand(x) of every puton(Y)):
        # each distinct row is computed once, and a sparse count matrix sums them per level
        rows, inverse = np.unique(np.hstack([self.cand_pos, self.cand_neg]), axis=0,
                                  return_inverse=True)
        inverse = inverse.reshape(-1)
        self.cand_pos, self.cand_neg = rows[:, :Lc], rows[:, Lc:]
        level_of = np.repeat(np.arange(len(level_starts)),
                             np.diff(np.append(level_starts, C)))
        self.level_sum = sparse.csr_matrix(
            (np.ones(C), (inverse, level_of)), shape=(len(rows) + 1, len(level_starts) + 1))
        own_all = np.vstack(own) if own else np.zeros((0, V), dtype=np.int64)
        self.rule_candidate = np.where(own_all < C, np.append(inverse, len(rows))[own_all],
                                       len(rows))

    def context(self, ext: np.ndarray) -> np.ndarray:
        """(N, R) probability that each ground rule's context holds."""
        return ext[:, self.pos].prod(-1) * (1.0 - ext[:, self.neg]).prod(-1)

    def coverage(self, ext: np.ndarray) -> np.ndarray:
        """(N, R) probability that each ground rule is the only one of its action to apply,
        from completed marginals ``ext``."""
        return self.unique(self.context(ext), ext)

    def unique(self, q: np.ndarray, ext: np.ndarray) -> np.ndarray:
        """(N, R) probability that each ground rule applies alone: its context holds (``q``),
        no other candidate of any of its resolution levels holds (so that its references and
        its context resolve uniquely), and no other rule of its action applies."""
        if not q.shape[1]:
            return q
        p = ext[:, self.cand_pos].prod(-1) * (1.0 - ext[:, self.cand_neg]).prod(-1)
        off = np.zeros((q.shape[0], p.shape[1] + 1))  # the last column: the dummy candidate
        off[:, :-1] = np.log1p(-np.minimum(p, Q_MAX))
        level_off = np.asarray(self.level_sum.T @ off.T).T  # the last level: the dummy's 0
        others = (level_off[:, self.rule_level] - off[:, self.rule_candidate]).sum(-1)
        w = q * np.exp(others)
        log_rule_off = np.log1p(-np.minimum(np.add.reduceat(w, self.group_starts, axis=1),
                                            Q_MAX))
        total = np.zeros((q.shape[0], self.n_actions))
        total[:, self.actions_with_rules] = np.add.reduceat(log_rule_off,
                                                            self.action_group_starts, axis=1)
        return w * np.exp(total[:, self.action_of_rule] - log_rule_off[:, self.group_of_rule])

    def applicability(self, u: np.ndarray) -> np.ndarray:
        """(N, A) probability that a state-changing rule of each action applies."""
        weights = np.zeros((u.shape[0], self.n_actions))
        if u.shape[1]:
            changing = np.where(self.changing, u, 0.0)
            nonempty = self.sizes > 0
            weights[:, nonempty] = np.add.reduceat(changing, self.starts[nonempty], axis=1)
        return weights

    def step(self, P: np.ndarray, u: np.ndarray, actions: np.ndarray) -> np.ndarray:
        """Marginals after each row's action (``u``: the rows' unique-coverage table)."""
        out = P.copy()
        for a in np.unique(actions):
            rows = np.flatnonzero(actions == a)
            g = self.model.ground_rules[a]
            if not g.n_rules or not len(g.atom):
                continue
            ua = u[np.ix_(rows, self.starts[a] + g.rule)]  # (m, K)
            Pv = P[np.ix_(rows, g.atom)]
            delta = ua * (g.set_true - g.touched * Pv)
            np.add.at(out, (rows[:, None], g.atom[None, :]), delta)
            if self.noise_softener > 0 and self.model.changeable.any():
                self._spread_noise(out, P, rows, u[:, self.starts[a]:self.starts[a] + g.n_rules]
                                   [rows], g.noise)
        return np.clip(out, 0.0, 1.0)

    def _spread_noise(self, out, P, rows, u_rules, noise) -> None:
        """Each changeable atom set true and set false with probability s p_noise / n."""
        cols = np.flatnonzero(self.model.changeable)
        c = (u_rules * noise).sum(axis=1) * self.noise_softener / len(cols)
        out[np.ix_(rows, cols)] += c[:, None] * (1.0 - 2.0 * P[np.ix_(rows, cols)])


def _widen(a: np.ndarray, width: int, fill: int) -> np.ndarray:
    """A 2-d index array padded on the right with ``fill`` to ``width`` columns."""
    return np.pad(a, ((0, 0), (0, width - a.shape[1])), constant_values=fill)
