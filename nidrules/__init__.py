"""nidrules: the relational core of the toolkit.

Objects, predicates, ground atoms and closed-world states; derived predicates; noisy
indeterministic deictic (NID) rules with their exact semantics (Pasula, Zettlemoyer &
Kaelbling 2007; thesis Eq. 5.1); the rule language (lark) with its canonical printer;
libPRADA 1.2's file formats; and the rule learner (``learning``). Reading the language takes
two passes: ``syntax`` (text to positioned items) and ``checking`` (items to checked values);
``parser`` holds the entry points.
"""

from cliargs import Diagnostic, FileError

from .data import Dataset, Trajectory, Transition
from .goals import AvoidGoal, Goal, MaximizeGoal
from .learning import LearnResult, LogEntry, learn_rules, log_likelihood, score_rules
from .logic import Action, Atom, Comparison, Literal, State, is_variable
from .parser import (
    Document,
    load,
    parse_action,
    parse_data,
    parse_document,
    parse_goal,
    parse_goal_text,
    parse_rules,
    parse_state,
)
from .printer import format_data, format_document, format_goal, format_rules, format_state
from .rules import (
    Coverage,
    DeicticReference,
    InvalidRule,
    Outcome,
    Rule,
    RuleSet,
    SuccessorDistribution,
)
from .signature import (
    Aggregate,
    Conjunction,
    Count,
    Declaration,
    Difference,
    RewardFunction,
    Signature,
    TransitiveClosure,
)
from .simulate import sample_trajectory

__all__ = [
    "Action", "Aggregate", "Atom", "AvoidGoal", "Comparison", "Conjunction", "Count",
    "Coverage", "Dataset", "Declaration", "DeicticReference", "Diagnostic", "Difference",
    "Document", "Goal", "FileError", "InvalidRule", "LearnResult", "Literal", "LogEntry",
    "MaximizeGoal", "Outcome",
    "RewardFunction", "Rule", "RuleSet", "Signature", "State",
    "SuccessorDistribution", "Trajectory", "Transition", "TransitiveClosure", "format_data",
    "format_document", "format_goal", "format_rules", "format_state", "is_variable",
    "learn_rules", "load", "log_likelihood",
    "parse_action", "parse_data", "parse_document", "parse_goal", "parse_goal_text",
    "parse_rules", "parse_state", "sample_trajectory", "score_rules",
]
