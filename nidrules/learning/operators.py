"""The search operators (Pasula et al. 2007, Sec. 5.3): each proposes the rule sets one
application away from the current one, as (operator, rules removed, rules added).

* ExplainExamples (:mod:`nidrules.learning.explain`): new rules for examples only noise
  explains;
* DropRules: a rule leaves the set;
* DropLits: a literal leaves a rule's context or one of its references' restrictions;
* DropRefs: a deictic reference leaves a rule, with every literal that mentions it;
* GeneralizeEquality: a comparison ``f = c`` of the context widens to ``f <= c`` or ``f >= c``;
* AddLits: a literal over the rule's variables that holds in some but not all of its
  examples joins its context;
* SplitOnLits: the rule becomes two, one with such a literal and one with its negation;
* AddRefs: a new reference restricted by one positive literal over the new variable and the
  rule's variables (unary ones such as ``{T: table(T)}`` included).

Left out: ChangeRanges (no range type here), RaiseConstants and SplitVariables (rules name no
constants). Every operator is a function of the :class:`Moves` (what they read) and the
current state; :data:`OPERATORS` lists them in the order the search tries them (ties go to
the first).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass, replace

from ..logic import Comparison, Literal
from ..rules import DeicticReference
from .explain import Candidate, Explainer
from .problem import LearningExamples
from .scoring import Scorer, State
from .skeleton import VARIABLES
from .vocabulary import Vocabulary


@dataclass
class Moves:
    """What the operators read: the problem, the scorer, the vocabulary and ExplainExamples
    with its caches."""

    problem: LearningExamples
    scorer: Scorer
    vocabulary: Vocabulary
    explainer: Explainer

    @classmethod
    def of(cls, problem: LearningExamples, vocabulary: Vocabulary) -> Moves:
        scorer = Scorer(problem)
        return cls(problem, scorer, vocabulary, Explainer(problem, scorer, vocabulary))

    def useful_literals(self, st: State, k: int) -> list[Literal]:
        """Literals over rule k's variables that hold in some but not all of its examples
        (each with its negation)."""
        sk = st.rules[k]
        res = self.problem.resolution(sk)
        mine = st.masks[k][res.examples]
        n = int(mine.sum())
        if n == 0:
            return []
        present = set(sk.literals())
        out = []
        for lit in self.vocabulary.literals_over(sk.variables(), positive_only=True):
            if lit in present or lit.negate() in present:
                continue
            holds = int(res.column(lit)[mine].sum())
            if 0 < holds < n:
                out += [lit, lit.negate()]
        return out


Operator = Callable[[Moves, State], Iterator[Candidate]]


def explain_examples(m: Moves, st: State) -> Iterator[Candidate]:
    yield from m.explainer.candidates(st)


def drop_rules(m: Moves, st: State) -> Iterator[Candidate]:
    for k in range(len(st.rules)):
        yield "DropRules", [k], []


def drop_lits(m: Moves, st: State) -> Iterator[Candidate]:
    for k, sk in enumerate(st.rules):
        for item in sk.literals():
            cand = sk.without(item)
            if cand is not None and m.vocabulary.allowed(cand):
                yield "DropLits", [k], [cand]


def drop_refs(m: Moves, st: State) -> Iterator[Candidate]:
    for k, sk in enumerate(st.rules):
        for ref in sk.references:
            cand = sk.without_reference(ref.variable)
            if m.vocabulary.allowed(cand):
                yield "DropRefs", [k], [cand]


def generalize_equality(m: Moves, st: State) -> Iterator[Candidate]:
    for k, sk in enumerate(st.rules):
        for j, item in enumerate(sk.context):
            if isinstance(item, Comparison) and item.operator == "=":
                for op in ("<=", ">="):
                    widened = Comparison(item.function, op, item.value)
                    context = sk.context[:j] + (widened,) + sk.context[j + 1:]
                    yield "GeneralizeEquality", [k], [replace(sk, context=context)]


def add_lits(m: Moves, st: State) -> Iterator[Candidate]:
    for k, sk in enumerate(st.rules):
        for lit in m.useful_literals(st, k):
            added = replace(sk, context=sk.context + (lit,))
            if m.vocabulary.allowed(added):
                yield "AddLits", [k], [added]


def split_on_lits(m: Moves, st: State) -> Iterator[Candidate]:
    for k, sk in enumerate(st.rules):
        for lit in m.useful_literals(st, k):
            added = replace(sk, context=sk.context + (lit,))
            if m.vocabulary.allowed(added):
                yield "SplitOnLits", [k], [added, replace(sk, context=sk.context
                                                          + (lit.negate(),))]


def add_refs(m: Moves, st: State) -> Iterator[Candidate]:
    for k, sk in enumerate(st.rules):
        var = next((v for v in VARIABLES if v not in sk.variables()), None)
        if var is None:
            continue
        for lit in m.vocabulary.literals_over([*sk.variables(), var], positive_only=True,
                                              mention=var):
            cand = replace(sk, references=sk.references + (DeicticReference(var, (lit,)),))
            if m.vocabulary.allowed(cand):
                yield "AddRefs", [k], [cand]


OPERATORS: tuple[Operator, ...] = (explain_examples, drop_rules, drop_lits, drop_refs,
                                   generalize_equality, add_lits, split_on_lits, add_refs)


def candidates(m: Moves, st: State, operators: tuple[Operator, ...] = OPERATORS
               ) -> Iterator[Candidate]:
    """Every rule set one operator application away from ``st``."""
    for op in operators:
        yield from op(m, st)


__all__ = ["OPERATORS", "Moves", "Operator", "candidates"]
