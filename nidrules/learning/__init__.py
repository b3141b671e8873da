"""Learning NID rule sets from transitions (Pasula, Zettlemoyer & Kaelbling 2007, Sec. 5).

The learner maximises the score of :mod:`~nidrules.learning.scoring` (the log likelihood of
the examples minus ``alpha`` per literal) by the greedy search of
:mod:`~nidrules.learning.search` over the operators of
:mod:`~nidrules.learning.operators` (ExplainExamples in :mod:`~nidrules.learning.explain`);
each rule's outcomes are learned by :mod:`nidrules.outcome_learning` and written by
:mod:`~nidrules.learning.written_rules`. The rules have explicit deictic references
``{V: restriction}`` that resolve in order, each to exactly one object; the context then tests
the action's arguments and the references. Every example is explained by the unique rule
covering it or by the default rule.

The log likelihood is Pasula et al.'s maximum likelihood (``"likelihood"``) or, by default,
the leave-one-out likelihood (``"loo"``, beyond the paper: it measures what held-out data
measure, so that a rule fitted to a handful of examples, or an outcome explaining one noisy
change, does not pay).

Work is shared across candidates (:mod:`~nidrules.learning.problem`): the resolution of a
reference list over an action's examples, the truth of each literal over them, and the
outcomes learned for each distinct table of example patterns are computed once.

With ``concepts="invent"`` the learner also invents derived predicates
(:mod:`~nidrules.learning.concepts`) and writes them as ``derived`` declarations.
"""

from ..logic import is_variable
from ..outcome_learning import CRITERIA
from .concepts import CONCEPT_MODES
from .scoring import (
    DEFAULT_ALPHA,
    DEFAULT_CRITERION,
    DEFAULT_NOISE_FLOOR,
    DEFAULT_P_MIN_DEFAULT,
    log_likelihood,
    score_rules,
)
from .search import LearnResult, LogEntry, learn_rules
from .written_rules import DEFAULT_NO_CHANGE_COUNT

__all__ = ["CONCEPT_MODES", "CRITERIA", "DEFAULT_ALPHA", "DEFAULT_CRITERION", "DEFAULT_NOISE_FLOOR",
           "DEFAULT_NO_CHANGE_COUNT", "DEFAULT_P_MIN_DEFAULT", "LearnResult", "LogEntry",
           "is_variable", "learn_rules", "log_likelihood", "score_rules"]
