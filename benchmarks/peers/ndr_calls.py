"""Calling tomsilver/ndr as a learner peer: our transitions in ndr's representation, one
process in ndr's virtual environment per learning run (``ndr_runner.py``), and ndr's learned
rules back as a NID rule set the toolkit can plan with (:func:`learn_rules_with_ndr`,
:func:`rules_from_ndr`).

What ndr can represent of our domains: a state is a set of positive ground atoms, and its
rules' preconditions are conjunctions of literals (positive ones, and the negated literals
its ``SplitOnLits`` operator adds). So a state is given to ndr as its primitive atoms plus
the derived predicates' atoms (``clear``, ``above``, a threshold on a count such as
``full``), computed by our semantics; negation and function values (counts, sums) have no
place in it. Effects are the primitive atoms that changed. Predicate and action names given
to ndr are the signature's, so its rules name the signature's symbols.

ndr's rules as NID rules (:func:`rules_from_ndr`): each ndr rule ``NDR(action(?x0..),
preconditions, effect_probs, effects)`` becomes a rule of the same action whose arguments
are the action literal's variables (``?x0`` is ``X0``), whose context is the preconditions
(negated ones too) and whose outcomes are the effects (``Anti`` a deletion), the noise
outcome's probability the rule's ``noise``. A precondition variable that is no action
argument is a deictic reference by being in the context only, as the importer
(:mod:`nidrules.ppddl.importer`) reads a pddlgym operator's parameters beyond its action
literal. Where the two semantics differ:

* **Which rule.** ndr takes the first rule of its list whose preconditions hold
  (``NDRSet.find_rule``); NID the unique rule that applies, the default rule where several
  do. Each rule is therefore made to exclude the rules before it where the language can say
  so: an earlier rule whose context tests the action's arguments only (no deictic variable)
  is excluded by splitting the later rule into the cases of the earlier context's first
  failing literal (``not a``; ``a, not b``; ...), cases that contradict the later rule
  dropped (a rule the earlier one shadows entirely disappears); an earlier rule already
  excluded by a literal the later one negates needs no split. An earlier rule with a deictic
  variable cannot be excluded (``not exists Y: p(X, Y)`` is no NID literal, and derived
  predicates would stop FF-Replan's grounding, :mod:`benchmarks.ippc.grounding`): where both
  apply, NID gives the default rule and ndr the earlier rule. ndr's learning keeps its rules
  disjoint on the training transitions, so this touches states unlike those seen.
* **Which objects.** ndr binds the variables by the first substitution pddlgym's search
  finds (any one: existential); NID's context must hold for exactly one assignment of its
  deictic variables, else the default rule covers. A negated precondition whose variable
  no positive one binds is existential in ndr (some object for which the atom is false)
  and, again, "exactly one such object" in NID. FF-Replan's grounding with references binds
  them like any variable, so planning reads them existentially, as ndr does.
* **Default rule.** ndr has one default rule per action ("no change" or noise, fitted to
  the transitions that no rule covers); NID one for all actions. Its probabilities are the
  pooled fit: each action's "no change" probability weighted by the number of training
  transitions its default rule covered (the maximum likelihood of one shared default rule);
  "no change" with probability 1 (ndr's untrained default) when no transition fell to one.
* **Outcomes.** ndr matches an outcome only to the exact set of changes, so it never makes
  an atom true that already is; NID's outcome may (it matches any state its changes lead
  to). An outcome holding both an atom and its ``Anti`` (ndr's contradiction check compares
  a predicate to a literal, so it lets them through) matches as if neither were there
  (ndr's own matching), so both are dropped. An outcome holding ndr's noise outcome is
  noise, whatever else it holds (ndr scores it so). Outcomes of probability 0 are dropped,
  and the probabilities (SLSQP's, summing to 1 within its tolerance) are normalised.
"""

from __future__ import annotations

import itertools
import json
import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path

from nidrules.data import Transition
from nidrules.logic import Action, Atom, Literal, State
from nidrules.ppddl.names import nid_variable
from nidrules.rules import InvalidRule, Outcome, Rule, RuleSet, signature_problems
from nidrules.signature import Signature

from . import Call, run

RUNNER = Path(__file__).with_name("ndr_runner.py")
PROBABILITY_SLACK = 1e-3  # ndr's probabilities may miss 1 by SLSQP's tolerance, not by more
MAX_CASES = 256  # the most rules one ndr rule is split into when excluding earlier rules


def state_atoms(signature: Signature, state: State) -> list[list]:
    """The atoms ndr sees: primitive and derived predicates' (no functions), sorted."""
    view = signature.view(state)
    return sorted([a.predicate, list(a.args)] for a in view.atoms)


def effects(t: Transition) -> list[list]:
    """The primitive atoms that the transition made true (positive) or false."""
    added = t.next_state.atoms - t.state.atoms
    removed = t.state.atoms - t.next_state.atoms
    return sorted([[a.predicate, list(a.args), True] for a in added]
                  + [[a.predicate, list(a.args), False] for a in removed])


def encode(signature: Signature, transitions: Sequence[Transition]) -> list[list]:
    """Transitions as the runner reads them: ``[state atoms, action, effects]``."""
    return [[state_atoms(signature, t.state), [t.action.name, list(t.action.args)], effects(t)]
            for t in transitions]


def _run_runner(python: Path, source: Path, folder: Path, problem: dict, timeout: float,
                seed: int) -> Call:
    """Write ``problem`` into ``folder`` and run ``ndr_runner.py`` on it in ndr's venv."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "problem.json"
    path.write_text(json.dumps(problem))
    # ndr's search walks Python sets of literals, whose order follows the string hash: the
    # hash seed is fixed so that the same data give the same rules
    env = dict(os.environ, PYTHONPATH=str(source), PYTHONHASHSEED=str(seed))
    return run([str(python), str(RUNNER), str(path)], timeout, cwd=folder, env=env)


def learn_and_score(python: Path, source: Path, folder: Path, signature: Signature,
                    train: Sequence[Transition], test: Sequence[Transition], timeout: float,
                    seed: int = 0, p_min: float = 1e-10, p_min_default: float = 1e-11) -> Call:
    """ndr learns from ``train`` and scores ``test``; its line is ``call.lines_of('ndr')``,
    the held-out log likelihoods (``None``: probability 0) are in :func:`logliks`."""
    problem = {"train": encode(signature, train), "test": encode(signature, test),
               "seed": seed, "p_min": p_min, "p_min_default": p_min_default,
               "out": str(folder / "logliks.json")}
    return _run_runner(python, source, folder, problem, timeout, seed)


def logliks(folder: Path) -> list[float | None]:
    """The held-out log likelihoods a successful :func:`learn_and_score` left in ``folder``."""
    return json.loads((folder / "logliks.json").read_text())


def learn_rules_with_ndr(python: Path, source: Path, folder: Path, signature: Signature,
                         transitions: Sequence[Transition], timeout: float, seed: int = 0,
                         max_node_expansions: int = 1000) -> tuple[RuleSet | None, Call]:
    """ndr learns from ``transitions`` (``run_main_search`` with its defaults); its rules come
    back as a rule set over ``signature`` (:func:`rules_from_ndr`), with the call (its line
    is ``call.lines_of('ndr')``: ``seconds`` of search, ``rules``). The rule set is ``None``
    when the call did not succeed (``call.reason()`` says why): a crash or a timeout is a
    result, as for every peer call."""
    if max_node_expansions < 1:
        raise ValueError(f"max_node_expansions must be positive, got {max_node_expansions}")
    out = folder / "rules.json"
    problem = {"train": encode(signature, transitions), "test": [], "seed": seed,
               "max_node_expansions": max_node_expansions, "rules_out": str(out)}
    call = _run_runner(python, source, folder, problem, timeout, seed)
    if not call.ok:
        return None, call
    return rules_from_ndr(json.loads(out.read_text()), signature), call


# ---- ndr's rules as NID rules ------------------------------------------------------------

def _nid_names(action: Sequence[str], variables: Sequence[str], others: Sequence[str],
               where: str) -> dict[str, str]:
    """NID variables for a rule's ndr variables: the rule's action variables positionally as
    the action's (``variables``, ``?x0`` is ``X0``), every other one by its own name (a
    fresh one where that name is taken)."""
    if len(action) != len(variables) or len(set(action)) != len(action):
        raise ValueError(f"{where}: the rule's action variables {list(action)} are not "
                         f"{len(variables)} distinct variables")
    names = {v: _variable(a, where) for v, a in zip(action, variables, strict=True)}
    taken = set(names.values())
    for v in others:
        if v in names:
            continue
        name = _variable(v, where)
        k = 0
        while name in taken:
            name, k = f"V{k}", k + 1
        names[v] = name
        taken.add(name)
    return names


def _variable(name: object, where: str) -> str:
    if not isinstance(name, str) or not name.startswith("?") or len(name) < 2:
        raise ValueError(f"{where}: {name!r} is no ndr variable (expected '?x0' and the like)")
    return nid_variable(name[1:])


def _literal(item: object, names: Mapping[str, str], where: str) -> Literal:
    """``[predicate, [variables], positive]`` as a NID literal over the renamed variables."""
    if (not isinstance(item, list | tuple) or len(item) != 3 or not isinstance(item[0], str)
            or not isinstance(item[1], list | tuple) or not isinstance(item[2], bool)):
        raise ValueError(f"{where}: {item!r} is not [predicate, [variables], positive]")
    unknown = [a for a in item[1] if a not in names]
    if unknown:
        raise ValueError(f"{where}: {item!r} uses {unknown[0]!r}, which is no variable of the "
                         "rule's action or preconditions")
    return Literal(Atom(item[0], tuple(names[a] for a in item[1])), item[2])


def _changes(literals: list[Literal]) -> tuple[Literal, ...]:
    """An outcome's changes without the atoms it both adds and deletes (ndr matches such an
    outcome as if neither were there), additions first."""
    both = {c.atom for c in literals if c.positive} & {c.atom for c in literals if not c.positive}
    kept = dict.fromkeys(c for c in literals if c.atom not in both)
    return tuple(sorted(kept, key=lambda c: (not c.positive, c)))


def _outcomes(items: object, names: Mapping[str, str], where: str
              ) -> tuple[list[Outcome], float]:
    """ndr's outcomes as NID outcomes and the noise probability, normalised."""
    if not isinstance(items, list) or not items:
        raise ValueError(f"{where}: expected a non-empty list of outcomes, got {items!r}")
    outcomes, noise = [], 0.0
    for k, item in enumerate(items):
        here = f"{where}[{k}]"
        if not isinstance(item, Mapping) or not {"probability", "noise", "effects"} <= set(item):
            raise ValueError(f"{here}: {item!r} is not an outcome (probability, noise, effects)")
        p = item["probability"]
        if not isinstance(p, int | float) or not math.isfinite(p) or not -1e-9 <= p <= 1 + 1e-9:
            raise ValueError(f"{here}: probability {p!r} is not in [0, 1]")
        if item["noise"]:
            noise += p
            continue
        changes = _changes([_literal(e, names, f"{here}.effects[{j}]")
                            for j, e in enumerate(item["effects"])])
        if p > 0:
            outcomes.append(Outcome(p, changes))
    total = noise + sum(o.probability for o in outcomes)
    if abs(total - 1.0) > PROBABILITY_SLACK:
        raise ValueError(f"{where}: the probabilities sum to {total:.6g}, not 1")
    return [Outcome(o.probability / total, o.changes) for o in outcomes], noise / total


def _rule(action: str, variables: Sequence[str], entry: object, where: str) -> Rule:
    """One ndr rule as a NID rule of ``action`` with the action's ``variables``."""
    if not isinstance(entry, Mapping) or not {"action", "preconditions", "outcomes"} <= set(entry):
        raise ValueError(f"{where}: {entry!r} is not a rule (action, preconditions, outcomes)")
    pre = entry["preconditions"]
    if not isinstance(pre, list):
        raise ValueError(f"{where}.preconditions: expected a list, got {pre!r}")
    mentioned = [a for item in pre if isinstance(item, list | tuple) and len(item) == 3
                 and isinstance(item[1], list | tuple) for a in item[1]]
    names = _nid_names(entry["action"], variables, list(dict.fromkeys(mentioned)), where)
    context = tuple(dict.fromkeys(_literal(item, names, f"{where}.preconditions[{j}]")
                                  for j, item in enumerate(pre)))
    outcomes, noise = _outcomes(entry["outcomes"], names, f"{where}.outcomes")
    head = Action(action, tuple(names[a] for a in entry["action"]))
    return Rule(head, context, tuple(outcomes), noise)


def _default_rule(actions: Mapping[str, Mapping]) -> Rule:
    """One default rule for all actions: ndr's per-action defaults pooled, each weighted by
    the training transitions it covered; "no change" for sure when none did."""
    weight = no_change = 0.0
    for name, entry in actions.items():
        where = f"actions.{name}.default"
        default = entry.get("default")
        if not isinstance(default, Mapping) or not isinstance(default.get("transitions"), int):
            raise ValueError(f"{where}: expected outcomes and the number of transitions it "
                             f"covered, got {default!r}")
        outcomes, _ = _outcomes(default.get("outcomes"), {}, f"{where}.outcomes")
        if any(o.changes for o in outcomes):
            raise ValueError(f"{where}: a default rule's outcomes are 'no change' and noise")
        n = default["transitions"]
        weight += n
        no_change += n * sum(o.probability for o in outcomes)
    share = no_change / weight if weight else 1.0
    return Rule.default(min(1.0, max(0.0, share)))


def _over_arguments(literal: Literal, arguments: set[str]) -> bool:
    return all(v in arguments for v in literal.variables())


def _excluded(context: tuple, earlier: tuple, arguments: set[str]) -> bool:
    """Whether ``context`` rules out ``earlier`` by a literal of the action's arguments."""
    return any(_over_arguments(lit, arguments) and lit.negate() in context for lit in earlier)


def _cases(rule: Rule, earlier: Rule) -> list[Rule] | None:
    """``rule`` split so that ``earlier`` (a context over the action's arguments only) does
    not apply: one rule per first failing literal of ``earlier``'s context; None when the
    exclusion cannot be written (``earlier`` has a deictic variable)."""
    arguments = set(rule.action.args)
    if _excluded(rule.context, earlier.context, arguments):
        return [rule]
    if not all(_over_arguments(lit, arguments) for lit in earlier.context):
        return None
    out = []
    for k, lit in enumerate(earlier.context):
        added = (*earlier.context[:k], lit.negate())
        if any(a.negate() in rule.context for a in added):
            continue  # contradicts the rule's own context
        context = tuple(dict.fromkeys(rule.context + added))
        out.append(Rule(rule.action, context, rule.outcomes, rule.noise))
    return out


def first_applicable(rules: Sequence[Rule]) -> tuple[list[Rule], int]:
    """ndr's rules of one action (in its order) made to exclude the rules before them where
    NID can say so (see the module's docstring); also the number of pairs of rules left
    overlapping (an earlier rule with a deictic variable, or more than :data:`MAX_CASES`
    cases)."""
    out: list[Rule] = []
    overlapping = 0
    for i, rule in enumerate(rules):
        pieces = [rule]
        for earlier in rules[:i]:
            if earlier.action.args != rule.action.args:
                raise ValueError(f"rules of {rule.action.name} with different action variables: "
                                 f"{earlier.action} and {rule.action}")
            split = [_cases(p, earlier) for p in pieces]
            if any(s is None for s in split) or sum(map(len, split)) > MAX_CASES:
                overlapping += 1
                continue
            pieces = list(itertools.chain.from_iterable(split))
        out += pieces
    return out, overlapping


def rules_from_ndr(data: object, signature: Signature) -> RuleSet:
    """ndr's learned rules (the runner's ``rules_out`` JSON) as a rule set over
    ``signature``, ndr's order of each action's rules kept (see the module's docstring for
    the mapping and where the semantics differ). A malformed entry, or a symbol the
    signature does not declare with that arity, is a ValueError naming the entry."""
    if not isinstance(data, Mapping) or not isinstance(data.get("actions"), Mapping):
        raise ValueError("ndr's rules: expected {'actions': {name: rules}}")
    actions: Mapping[str, Mapping] = data["actions"]
    rules: list[Rule] = []
    for name, entry in actions.items():
        where = f"actions.{name}"
        if not isinstance(entry, Mapping) or not isinstance(entry.get("rules"), list):
            raise ValueError(f"{where}: expected the action's variables, rules and default")
        variables = entry.get("variables")
        if not isinstance(variables, list) or entry.get("arity") != len(variables):
            raise ValueError(f"{where}: variables {variables!r} do not match the arity "
                             f"{entry.get('arity')!r}")
        own = []
        for k, item in enumerate(entry["rules"]):
            try:
                rule = _rule(name, variables, item, f"{where}.rules[{k}]")
            except InvalidRule as e:
                raise ValueError(f"{where}.rules[{k}]: {e}") from None
            problems = signature_problems(rule, signature)
            if problems:
                raise ValueError(f"{where}.rules[{k}]: "
                                 + "; ".join(p.message for p in problems))
            own.append(rule)
        rules += first_applicable(own)[0]
    return RuleSet(tuple(rules), _default_rule(actions), signature)
