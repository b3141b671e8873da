"""The greedy search (Pasula et al. 2007, Sec. 5.3): from the default rule alone, move to the
best rule set one operator application away (:mod:`nidrules.learning.operators`) while the
score improves.

The search is deterministic: it makes no random choice (candidates are tried in a fixed
order, ties go to the first), so the same transitions give the same rules.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

from tqdm import tqdm

from ..data import Transition
from ..rules import DEFAULT_P_MIN, RuleSet
from ..signature import Signature
from .concepts import CONCEPT_MODES, DEFAULT_ROUNDS, learn_with_concepts
from .operators import OPERATORS, Moves, Operator, candidates
from .problem import LearningExamples
from .scoring import (
    DEFAULT_ALPHA,
    DEFAULT_CRITERION,
    DEFAULT_NOISE_FLOOR,
    DEFAULT_P_MIN_DEFAULT,
    State,
)
from .skeleton import Skeleton
from .vocabulary import Vocabulary
from .written_rules import DEFAULT_NO_CHANGE_COUNT, finished

WRITTEN = "rules as written"  # the log's last entry: the score of the rules returned


@dataclass
class LogEntry:
    step: int
    operator: str
    score: float
    rules: int
    seconds: float


@dataclass
class LearnResult:
    rules: RuleSet
    score: float
    log: list[LogEntry] = field(default_factory=list)
    candidates_scored: int = 0
    seconds: float = 0.0  # wall-clock time
    cpu_seconds: float = 0.0  # this process's processor time (what other load does not add)


def greedy(moves: Moves, st: State, max_steps: int, operators: tuple[Operator, ...],
           log: Callable[[str, State], None], bar: tqdm) -> State:
    """The state where no operator improves the score by more than 1e-9 (or after
    ``max_steps`` moves)."""
    for _ in range(max_steps):
        best = None
        for op, removed, added in candidates(moves, st, operators):
            score, build = moves.scorer.change(st, removed, added)
            if best is None or score > best[0]:
                best = (score, op, build)
        if best is None or best[0] <= st.score + 1e-9:
            break
        st = best[2]()
        log(best[1], st)
        bar.update(1)
        bar.set_postfix(score=f"{st.score:.2f}", rules=len(st.rules))
    return st


def learn_rules(transitions: Sequence[Transition], signature: Signature,
                alpha: float = DEFAULT_ALPHA, p_min: float = DEFAULT_P_MIN,
                p_min_default: float = DEFAULT_P_MIN_DEFAULT,
                max_steps: int = 200, noise_floor: float = DEFAULT_NOISE_FLOOR,
                criterion: str = DEFAULT_CRITERION, incremental: bool = True,
                progress: bool = False, on_step: Callable[[LogEntry], None] | None = None,
                libprada: bool = False,
                no_change_count: float = DEFAULT_NO_CHANGE_COUNT,
                operators: tuple[Operator, ...] = OPERATORS,
                start: RuleSet | None = None, concepts: str = "given",
                rounds: int = DEFAULT_ROUNDS) -> LearnResult:
    """Greedy search for the rule set of highest score (:mod:`nidrules.learning`).

    ``criterion`` is ``"loo"`` (leave-one-out likelihood) or ``"likelihood"`` (Pasula et
    al.'s); ``noise_floor`` is the least noise probability of every rule (0 for Pasula's
    plain ML); ``incremental=False`` recomputes every reference resolution and outcome set
    instead of sharing them between candidates (the benchmark's baseline: the same search,
    the same rules); ``libprada`` keeps to rules libPRADA reads (their references fold into
    the context, where a positive literal binds them); ``no_change_count``: the rules of the
    result that have no "no change" outcome get one, as if seen that many times
    (:func:`nidrules.outcome_learning.with_no_change`; 0: none); ``operators``: the search operators
    tried (:data:`nidrules.learning.operators.OPERATORS`); ``start``: rules to start from
    instead of the default rule alone (their outcomes are learned afresh), e.g. those learned
    from earlier data. ``on_step`` sees every log entry as it is made: the starting score,
    each move, and last the score of the rules returned (their probabilities rounded).
    ``concepts``: ``"given"`` learns over the signature's predicates; ``"invent"`` adds
    concepts made from the predicates the rules use, in at most ``rounds`` rounds
    (:mod:`nidrules.learning.concepts`; the result's time and candidates count every round,
    its log is the kept round's). The search is deterministic.
    """
    if concepts not in CONCEPT_MODES:
        raise ValueError(f"unknown concepts {concepts!r}; expected one of "
                         f"{', '.join(CONCEPT_MODES)}")
    if concepts == "given":
        return _search(transitions, signature, alpha, p_min, p_min_default, max_steps,
                       noise_floor, criterion, incremental, progress, on_step, libprada,
                       no_change_count, operators, start)
    began, cpu_began = time.perf_counter(), time.process_time()
    results = learn_with_concepts(
        transitions, signature,
        lambda sig, begin: _search(transitions, sig, alpha, p_min, p_min_default, max_steps,
                                   noise_floor, criterion, incremental, progress, None,
                                   libprada, no_change_count, operators, begin or start),
        lambda sig: Moves.of(LearningExamples(transitions, sig, alpha, p_min, p_min_default,
                                     noise_floor, criterion, incremental),
                             Vocabulary(sig, libprada)),
        rounds)
    best = results[-1]
    for entry in best.log if on_step else ():
        on_step(entry)
    return replace(best, candidates_scored=sum(r.candidates_scored for r in results),
                   seconds=time.perf_counter() - began,
                   cpu_seconds=time.process_time() - cpu_began)


def _search(transitions: Sequence[Transition], signature: Signature, alpha: float,
            p_min: float, p_min_default: float, max_steps: int, noise_floor: float,
            criterion: str, incremental: bool, progress: bool,
            on_step: Callable[[LogEntry], None] | None, libprada: bool,
            no_change_count: float, operators: tuple[Operator, ...],
            start: RuleSet | None) -> LearnResult:
    """One greedy search over the signature's predicates (:func:`learn_rules`)."""
    began, cpu_began = time.perf_counter(), time.process_time()
    problem = LearningExamples(transitions, signature, alpha, p_min, p_min_default, noise_floor,
                      criterion, incremental)
    moves = Moves.of(problem, Vocabulary(signature, libprada))
    log: list[LogEntry] = []

    def record(operator: str, score: float, rules: int) -> None:
        log.append(LogEntry(len(log), operator, score, rules, time.perf_counter() - began))
        if on_step:
            on_step(log[-1])

    st = moves.scorer.state([Skeleton(r.action, r.references, r.context)
                             for r in (start.rules if start else ())])
    record("start rules" if start else "default rule", st.score, len(st.rules))
    with tqdm(total=max_steps, disable=not progress, desc="learning rules", unit="step") as bar:
        st = greedy(moves, st, max_steps, operators,
                    lambda op, s: record(op, s.score, len(s.rules)), bar)
    ruleset, score = finished(problem, st, no_change_count)
    record(WRITTEN, score, len(ruleset))
    return LearnResult(ruleset, score, log, problem.scored, time.perf_counter() - began,
                       time.process_time() - cpu_began)
