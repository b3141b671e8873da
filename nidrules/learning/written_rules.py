"""The rules as written: the search's skeletons with their outcomes, probabilities rounded.

Beyond the paper, the rules of the result predict more than the search scored: every change
set of a rule's examples that no outcome covers becomes an outcome (leave-one-out finds one
seen once worth nothing, but it is likelier than noise when it comes back;
:func:`nidrules.outcome_learning.with_seen_once`), and a rule with no "no change" outcome gets one,
as if seen ``no_change_count`` times (:func:`nidrules.outcome_learning.with_no_change`), so that a
held-out failure of an action whose rule was never seen failing is not a noise event. The
score of the result is that of the rules as written (rounded probabilities included).
"""

from __future__ import annotations

from ..outcome_learning import (
    LearnedOutcomes,
    OutcomeTable,
    rounded,
    table_loglik,
    with_no_change,
    with_seen_once,
)
from ..rules import Outcome, Rule, RuleSet
from .problem import LearningExamples
from .scoring import State
from .skeleton import Skeleton

DEFAULT_NO_CHANGE_COUNT = 0.5  # the pseudo-count of "no change" in rules never seen failing


def written_rule(sk: Skeleton, lo: LearnedOutcomes, noise_floor: float
                 ) -> tuple[Rule, LearnedOutcomes]:
    """The rule with the learned outcomes, probabilities rounded for printing (outcomes that
    round to zero left out), and the outcomes as kept."""
    probs, noise = rounded([p for p, _ in lo.outcomes], noise_floor)
    kept = [(p, o) for p, (_, o) in zip(probs, lo.outcomes, strict=True) if p > 0]
    rule = Rule(sk.action, sk.context,
                tuple(Outcome(p, tuple(sorted(o, key=str))) for p, o in kept), noise,
                sk.references)
    return rule, LearnedOutcomes(tuple(kept), noise, lo.loglik, sum(len(o) for _, o in kept))


def finished(problem: LearningExamples, st: State, no_change_count: float) -> tuple[RuleSet, float]:
    """The rule set with "no change" outcomes added (:func:`with_no_change`) and rounded
    probabilities, and its score (under the criterion; for ``"likelihood"`` with the
    rounded probabilities)."""
    unique = st.count == 1
    rules, score = [], 0.0
    for sk, m in zip(st.rules, st.masks, strict=True):
        table = problem.table(sk, m & unique)
        lo = problem.outcomes(sk, m & unique)
        lo = with_seen_once(lo, table, problem.p_min, problem.noise_floor)
        lo = with_no_change(lo, table.size, no_change_count)
        rule, kept = written_rule(sk, lo, problem.noise_floor)
        rules.append(rule)
        outcomes = [o for _, o in kept.outcomes]
        probabilities = ([p for p, _ in kept.outcomes], kept.noise)
        score += table_loglik(table, outcomes, problem.p_min, problem.noise_floor,
                              problem.criterion, probabilities) \
            - problem.alpha * (sk.size() + kept.literals)
    default = st.count != 1
    same = int((default & problem.unchanged).sum())
    changed = int(default.sum()) - same
    p0 = problem.default_no_change(same, changed)
    (q,), noise = rounded([p0], problem.noise_floor)
    table = OutcomeTable((frozenset(), None), (frozenset(), frozenset()), (same, changed))
    score += table_loglik(table, [frozenset()], problem.p_min_default, problem.noise_floor,
                          problem.criterion, ([q], noise))
    return RuleSet(tuple(rules), Rule.default(q, noise), problem.signature), score

