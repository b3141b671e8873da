"""Concept invention: derived predicates the learner makes from the ones its rules use
(after Pasula, Zettlemoyer & Kaelbling 2007, their section on learning concepts, from an
account of it, as the paper's text of it was not at hand: a concept language over the
primitive predicates, concepts proposed from the literals the rules use and kept when the
score improves).

The concept language is the rule language's own: from a predicate ``p`` the current rules use,

* negation with universal quantification (existential quantification is its negation, which
  a rule context already writes as ``not``): ``nothing_p(X) <- forall Y: not p(Y, X)``
  (nothing is p to X: ``clear``), ``p_nothing(X) <- forall Y: not p(X, Y)``, and zero-ary
  ``no_p() <- forall X: not p(X)`` (``inhandNil``);
* conjunction under an existential: ``p_a_q(X) <- exists Y: p(X, Y), q(Y)`` (X is p to some
  q) and ``a_q_p(X) <- exists Y: p(Y, X), q(Y)``, q a unary predicate;
* transitive closure: ``p_plus(X, Y) <- + p`` (``above``);
* counting with a comparison: ``n_p(X) <- count Y: p(X, Y)`` or
  ``n_p_not_q(X) <- count Y: p(X, Y), not q(Y)`` (over p or its closure: ``height``), and
  ``n_p_ge_k(X) <- n_p(X) >= k`` for every k from 2 to the largest count seen (``full``).

Names are made from the definition alone (deterministic, and valid symbols: ``fmt`` keeps
them); a name another symbol has gets a number (``_2``, ...). A proposal is kept only if it
tells apart what no other predicate of its arity does on the training states: it is neither
constant there nor true of exactly the (state, objects) where an earlier one is.

The search (:func:`learn_with_concepts`), as in the paper, proposes new concepts from the
literals the current rules use and keeps them when the score improves. Beyond the paper, to
stay fast and to keep the greedy search from being misled by a large vocabulary (with every
proposal at once it scored lower than without any on tableset): each round ranks the
proposals by what one move with each gains on the current rules, learns again with the few
best added, and keeps the concepts the new rules use if the score improved. The search
starts afresh from the default rule (continuing from the current rules was twice as fast but
predicted held-out data worse on tableset), and goes on from the current rules only where
starting afresh scores no higher (the greedy search misled by its first moves: one seed of
five on tableset at N = 1000), which cannot score lower than the rules without the
concepts. By default one round: closures, counts over them and their thresholds are
proposed together, and a second round's concepts of concepts cost a third search for little
gain. Definitions are not penalised (the score is the rules' own, as in Sec. 5). Names
compose, so a concept of a concept reads inside out (``a_a_plate_on_on(X)``: on X is
something a plate is on).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import Protocol

from ..data import Transition
from ..logic import Atom, Comparison, Literal
from ..rules import RuleSet
from ..signature import Conjunction, Count, Derivation, Signature, TransitiveClosure
from .operators import Moves
from .skeleton import Skeleton

DEFAULT_ROUNDS = 1  # each round is one more search from the default rule
DEFAULT_PER_ROUND = 4  # concepts tried per round, the best by their gain in one move


class Learned(Protocol):
    """What a round returns (a ``LearnResult``): rules and their score."""

    rules: RuleSet
    score: float

CONCEPT_MODES = ("given", "invent")  # learn with the signature's concepts, or invent more


def _used_predicates(rules: RuleSet) -> set[str]:
    """The predicates of the rules' contexts and references (and what derived ones need)."""
    names = {item.atom.predicate if isinstance(item, Literal) else item.function.predicate
             for r in rules.rules for item in (*r.context,
                                               *(i for ref in r.references
                                                 for i in ref.restriction))}
    return set(rules.signature.needed(names)) | names


class _Proposer:
    """Proposals over a signature, named uniquely against its symbols."""

    def __init__(self, signature: Signature) -> None:
        self.signature = signature
        self.taken = set(signature.declarations) | {d.name for d in signature.derived}
        self.definitions = {self._key(d) for d in signature.derived}
        self.out: list[Derivation] = []

    @staticmethod
    def _key(d: Derivation) -> tuple:
        """A derivation without its name (its head's predicate)."""
        fields = dict(vars(d))
        fields["head"] = fields["head"].args
        return type(d).__name__, tuple(sorted(fields.items(), key=lambda kv: kv[0]))

    def add(self, name: str, make: Callable[[str], Derivation]) -> str | None:
        """Add ``make(name)`` (a fresh name if taken) unless the signature already defines
        it; returns the name it goes by (an existing one for a known definition)."""
        d = make(name)
        key = self._key(d)
        for other in (*self.signature.derived, *self.out):
            if self._key(other) == key:
                return other.name
        fresh, k = name, 2
        while fresh in self.taken:
            fresh, k = f"{name}_{k}", k + 1
        self.taken.add(fresh)
        self.out.append(make(fresh))
        return fresh


def proposals(signature: Signature, used: set[str], max_counts: dict[str, int] | None = None
              ) -> list[Derivation]:
    """The concepts of the language over the predicates ``used`` (those of ``signature``),
    before the data decide which to keep (:func:`distinct`). ``max_counts``: the largest value
    of each proposed count function, for its thresholds (none given: thresholds 2 and 3)."""
    sig = signature
    kinds = {name: sig.symbol(name) for name in sorted(used)}
    unary = [n for n, d in kinds.items() if d and d.kind == "predicate" and d.arity == 1]
    binary = [n for n, d in kinds.items() if d and d.kind == "predicate" and d.arity == 2]
    prop = _Proposer(sig)
    x, y = "X", "Y"
    for q in unary:
        prop.add(f"no_{q}", lambda n, q=q: Conjunction(Atom(n, ()), "forall", (x,),
                                                      (Literal(Atom(q, (x,)), False),)))
    closures = []
    for p in binary:
        if not any(isinstance(d, TransitiveClosure) and d.name == p for d in sig.derived):
            closures.append(prop.add(f"{p}_plus",
                                     lambda n, p=p: TransitiveClosure(Atom(n, (x, y)), p)))
    for p in binary:
        prop.add(f"nothing_{p}", lambda n, p=p: Conjunction(
            Atom(n, (x,)), "forall", (y,), (Literal(Atom(p, (y, x)), False),)))
        prop.add(f"{p}_nothing", lambda n, p=p: Conjunction(
            Atom(n, (x,)), "forall", (y,), (Literal(Atom(p, (x, y)), False),)))
        for q in unary:
            prop.add(f"{p}_a_{q}", lambda n, p=p, q=q: Conjunction(
                Atom(n, (x,)), "exists", (y,), (Literal(Atom(p, (x, y))), Literal(Atom(q, (y,))))))
            prop.add(f"a_{q}_{p}", lambda n, p=p, q=q: Conjunction(
                Atom(n, (x,)), "exists", (y,), (Literal(Atom(p, (y, x))), Literal(Atom(q, (y,))))))
    for p in [*binary, *closures]:
        bodies = [(f"n_{p}", (Literal(Atom(p, (x, y))),))]
        bodies += [(f"n_{p}_not_{q}", (Literal(Atom(p, (x, y))), Literal(Atom(q, (y,)), False)))
                   for q in unary]
        for name, body in bodies:
            fn = prop.add(name, lambda n, body=body: Count(Atom(n, (x,)), (y,), body))
            top = (max_counts or {}).get(fn, 3)
            for k in range(2, top + 1):
                prop.add(f"{fn}_ge_{k}", lambda n, fn=fn, k=k: Conjunction(
                    Atom(n, (x,)), "exists", (), (Comparison(Atom(fn, (x,)), ">=", float(k)),)))
    return prop.out


def distinct(signature: Signature, candidates: Sequence[Derivation],
             transitions: Sequence[Transition]) -> list[Derivation]:
    """The candidates that are not constant on the transitions' states and not true where an
    existing predicate or an earlier candidate of the same arity is (each with the
    derivations it needs)."""
    trial = Signature(signature.declarations, (*signature.derived, *candidates))
    states = list({t.state: None for t in transitions})
    views = [trial.complete(s.atoms, s.functions, s.sorted_objects()) for s in states]
    candidate_names = {d.name for d in candidates}
    extensions: dict[tuple[int, frozenset], str] = {}  # the first predicate of each extension
    possible: dict[int, int] = {}  # (state, objects) tuples of each arity over the states
    for name in [*(d.name for d in signature.primitive("predicate")),
                 *(d.name for d in signature.derived), *(d.name for d in candidates)]:
        decl = trial.symbol(name)
        if decl.kind != "predicate":
            continue
        ext = frozenset((i, args) for i, v in enumerate(views) for args in v.index.get(name, ()))
        if decl.arity not in possible:
            possible[decl.arity] = sum(len(v.objects) ** decl.arity for v in views)
        key = (decl.arity, ext)
        if name in candidate_names and (not ext or len(ext) == possible[decl.arity]
                                        or key in extensions):
            continue
        extensions.setdefault(key, name)
    kept = set(extensions.values())
    needed = trial.needed(kept & candidate_names)
    return [d for d in candidates if d.name in needed]


def count_ranges(signature: Signature, candidates: Sequence[Derivation],
                 transitions: Sequence[Transition]) -> dict[str, int]:
    """The largest value of each count function among the candidates on the states."""
    counts = [d for d in candidates if isinstance(d, Count)]
    if not counts:
        return {}
    trial = Signature(signature.declarations, (*signature.derived, *counts))
    out = {d.name: 0 for d in counts}
    for s in {t.state: None for t in transitions}:
        view = trial.complete(s.atoms, s.functions, s.sorted_objects())
        for (name, _), value in view.functions.items():
            if name in out:
                out[name] = max(out[name], int(value))
    return out


def concept_gains(moves: Moves, rules: RuleSet, names: Sequence[str]) -> dict[str, float]:
    """Per concept, the most one move that uses it gains on the rules: AddLits or SplitOnLits
    with one of its literals over a rule's variables (the moves score as the search scores
    them; ``moves`` over a signature with the concepts)."""
    skeletons = [Skeleton(r.action, r.references, r.context) for r in rules.rules]
    st = moves.scorer.state(skeletons)
    gains = {}
    for name in names:
        arity = moves.problem.signature.symbol(name).arity
        best = -math.inf
        for k, sk in enumerate(skeletons):
            for args in itertools.permutations(sk.variables(), arity):
                lit = Literal(Atom(name, args))
                for first in (lit, lit.negate()):
                    added = replace(sk, context=sk.context + (first,))
                    for new in ([added], [added, replace(sk, context=sk.context
                                                          + (first.negate(),))]):
                        best = max(best, moves.scorer.change(st, [k], new)[0] - st.score)
        gains[name] = best
    return gains


def learn_with_concepts(transitions: Sequence[Transition], signature: Signature,
                        learn: Callable[[Signature, RuleSet | None], Learned],
                        moves: Callable[[Signature], Moves], rounds: int = DEFAULT_ROUNDS,
                        per_round: int = DEFAULT_PER_ROUND) -> list[Learned]:
    """The learner with concept invention: ``learn(signature, None)`` (a ``LearnResult``)
    first with the given signature; then each round, the proposals over the predicates its
    rules use are ranked by what one move with each gains (:func:`concept_gains`), the rules
    are learned again with the ``per_round`` best that gain added to the vocabulary (with
    what they are defined by; if that scores no higher, the search goes on from the current
    rules instead, ``learn(signature, rules)``), and the concepts the new rules use are kept
    if the score improves. Every round's result, the
    best last: its rules carry the given concepts and the invented ones they use."""
    best, best_sig = learn(signature, None), signature
    others: list[Learned] = []
    given = {d.name for d in signature.derived}
    for _ in range(rounds):
        used = _used_predicates(best.rules)
        raw = proposals(best_sig, used)
        new = distinct(best_sig, proposals(best_sig, used, count_ranges(best_sig, raw,
                                                                         transitions)),
                       transitions)
        if not new:
            break
        every = Signature(best_sig.declarations, (*best_sig.derived, *new), best_sig.origins)
        names = [d.name for d in new if every.symbol(d.name).kind == "predicate"]
        gains = concept_gains(moves(every), RuleSet(best.rules.rules, best.rules.default,
                                                    every), names)
        chosen = sorted((n for n in names if gains[n] > 1e-9), key=lambda n: -gains[n])
        needed = every.needed(chosen[:per_round])
        if not needed:
            break
        trial_sig = Signature(best_sig.declarations,
                              (*best_sig.derived, *(d for d in new if d.name in needed)),
                              best_sig.origins)
        trial = learn(trial_sig, None)
        if trial.score <= best.score + 1e-9:  # misled from the start: go on from the rules
            others.append(trial)
            trial = learn(trial_sig, RuleSet(best.rules.rules, best.rules.default, trial_sig))
        if trial.score <= best.score + 1e-9:
            others.append(trial)
            break
        needed = trial_sig.needed(_used_predicates(trial.rules))
        best_sig = Signature(signature.declarations,
                             tuple(d for d in trial_sig.derived
                                   if d.name in given or d.name in needed), signature.origins)
        trial.rules = RuleSet(trial.rules.rules, trial.rules.default, best_sig)
        others.append(best)
        best = trial
    return [*others, best]
