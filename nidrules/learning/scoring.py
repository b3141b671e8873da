"""The score of a rule set (Pasula, Zettlemoyer & Kaelbling 2007, Sec. 5.1).

    S(R) = sum_{r in R and the default rule} LL(r) - alpha * sum_{r in R} PEN(r),

PEN(r) the number of literals in r's references, context and outcomes, and LL(r) the log
likelihood of the examples r covers (alone: an example two rules cover goes to the default
rule) under the ``criterion`` of :mod:`nidrules.outcome_learning`. :class:`Scorer` scores the
search's candidates incrementally; :func:`score_rules` and :func:`log_likelihood` score a
written rule set by its own semantics.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from ..data import Transition
from ..outcome_learning import CRITERIA, CoveredExample, OutcomeTable, table_loglik
from ..rules import DEFAULT_P_MIN, RuleSet
from .problem import LearningExamples
from .skeleton import Skeleton

DEFAULT_ALPHA = 0.5
DEFAULT_P_MIN_DEFAULT = 1e-11  # libPRADA's p_min of the default rule
DEFAULT_NOISE_FLOOR = 0.01  # every learned rule keeps this much noise, so that held-out
#                             surprises get a probability above zero
DEFAULT_CRITERION = "loo"


@dataclass
class State:
    """A rule set with its coverage and the score of each part."""

    rules: list[Skeleton]
    masks: np.ndarray  # rules x examples
    parts: list[float]  # each rule's score
    count: np.ndarray  # rules covering each example
    score: float


class Scorer:
    """Scores rule sets; a candidate that changes some rules re-scores only the rules whose
    examples it moves."""

    def __init__(self, problem: LearningExamples) -> None:
        self.p = problem
        self.n = len(problem.examples)

    def mask(self, sk: Skeleton) -> np.ndarray:
        m = np.zeros(self.n, dtype=bool)
        m[self.p.coverage(sk)] = True
        return m

    def part(self, sk: Skeleton, assigned: np.ndarray) -> float:
        lo = self.p.outcomes(sk, assigned)
        if not lo.outcomes:  # a rule that predicts nothing but noise only carves examples out
            return -math.inf
        return lo.loglik - self.p.alpha * (sk.size() + lo.literals)

    def default_part(self, count: np.ndarray) -> float:
        default = count != 1
        same = int((default & self.p.unchanged).sum())
        return self.p.default_loglik(same, int(default.sum()) - same)

    def state(self, rules: list[Skeleton]) -> State:
        masks = np.array([self.mask(sk) for sk in rules], dtype=bool).reshape(len(rules), self.n)
        count = masks.sum(axis=0)
        unique = count == 1
        parts = [self.part(sk, m & unique) for sk, m in zip(rules, masks, strict=True)]
        self.p.scored += 1
        return State(list(rules), masks, parts, count,
                      sum(parts) + self.default_part(count))

    def change(self, st: State, removed: Sequence[int], added: Sequence[Skeleton]
               ) -> tuple[float, Callable[[], State]]:
        """The score of ``st`` without the rules at ``removed`` and with ``added``, and a
        function that builds that state."""
        self.p.scored += 1
        new_masks = [self.mask(sk) for sk in added]
        count = st.count.copy()
        moved = np.zeros(self.n, dtype=bool)
        for k in removed:
            count -= st.masks[k]
            moved |= st.masks[k]
        for m in new_masks:
            count += m
            moved |= m
        unique = count == 1
        keep = [k for k in range(len(st.rules)) if k not in set(removed)]
        touched = st.masks[keep][:, moved].any(axis=1) if keep else np.zeros(0, dtype=bool)
        parts = [self.part(st.rules[k], st.masks[k] & unique) if t else st.parts[k]
                 for k, t in zip(keep, touched, strict=True)]
        added_parts = [self.part(sk, m & unique) for sk, m in zip(added, new_masks, strict=True)]
        score = sum(parts) + sum(added_parts) + self.default_part(count)

        def build() -> State:
            rules = [st.rules[k] for k in keep] + list(added)
            masks = np.array([st.masks[k] for k in keep] + new_masks, dtype=bool).reshape(
                len(rules), self.n)
            return State(rules, masks, parts + added_parts, count, score)

        return score, build



def log_likelihood(rules: RuleSet, transitions: Sequence[Transition],
                   p_min: float = DEFAULT_P_MIN,
                   p_min_default: float = DEFAULT_P_MIN_DEFAULT) -> float:
    """sum log P(s' | s, a) of the transitions under the rule set (-inf if one is impossible)."""
    total = 0.0
    for t in transitions:
        p = rules.likelihood(t.state, t.action, t.next_state, p_min, p_min_default)
        total += math.log(p) if p > 0 else -math.inf
    return total


def score_rules(rules: RuleSet, transitions: Sequence[Transition],
                alpha: float = DEFAULT_ALPHA, p_min: float = DEFAULT_P_MIN,
                p_min_default: float = DEFAULT_P_MIN_DEFAULT,
                criterion: str = DEFAULT_CRITERION,
                noise_floor: float = DEFAULT_NOISE_FLOOR) -> dict:
    """``{"n", "loglik", "penalty", "score"}`` of a rule set on transitions, as the learner
    scores it (PEN: literals of references, contexts and outcomes; the default rule costs
    nothing). With ``criterion="likelihood"`` the log likelihood is the rule set's own
    P(s' | s, a); with ``"loo"`` each rule's examples are scored leave-one-out, its outcome
    probabilities refitted (with ``noise_floor``) to the others."""
    if criterion not in CRITERIA:
        raise ValueError(f"unknown criterion {criterion!r}; expected one of "
                         f"{', '.join(CRITERIA)}")
    penalty = alpha * sum(r.size() for r in rules.rules)
    if criterion == "likelihood":
        loglik = log_likelihood(rules, transitions, p_min, p_min_default)
    else:
        loglik = _loo_of_rule_set(rules, transitions, p_min, p_min_default, noise_floor)
    return {"n": len(transitions), "loglik": loglik, "penalty": penalty,
            "score": loglik - penalty}


def _loo_of_rule_set(rules: RuleSet, transitions: Sequence[Transition], p_min: float,
                     p_min_default: float, noise_floor: float) -> float:
    """The leave-one-out log likelihood of a rule set's structure: examples grouped by the
    rule that covers them, by the rule's own semantics (RuleSet.covering), each group's
    outcome probabilities refitted without the example."""
    groups: dict[int, list[CoveredExample]] = {}
    index = {id(r): k for k, r in enumerate(rules.rules)}
    for t in transitions:
        cov = rules.covering(t.state, t.action)
        k = -1 if cov.rule.is_default else index[id(cov.rule)]
        groups.setdefault(k, []).append(CoveredExample(t.state, t.next_state, cov.substitution))
    total = 0.0
    for k, examples in groups.items():
        if k < 0:
            same = sum(e.state == e.next_state for e in examples)
            table = OutcomeTable((frozenset(), None), (frozenset(), frozenset()),
                                 (same, len(examples) - same))
            total += table_loglik(table, [frozenset()], p_min_default, noise_floor, "loo")
            continue
        rule = rules.rules[k]
        outcomes = [frozenset(o.changes) for o in rule.outcomes]
        total += table_loglik(OutcomeTable.from_examples(examples), outcomes, p_min, noise_floor,
                              "loo")
    return total


