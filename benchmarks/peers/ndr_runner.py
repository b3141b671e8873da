"""Learn rules with tomsilver/ndr and score them on held-out transitions, in ndr's own
semantics; run by the benchmarks in ndr's virtual environment (``$PEERS_DIR/ndr-venv``, with
``$PEERS_DIR/src/ndr`` on the path), never imported by the project::

    python ndr_runner.py PROBLEM.json

PROBLEM.json holds ``train`` and ``test``: lists of transitions ``[state, action, effects]``,
a state a list of ``[predicate, [objects]]`` (what ndr may use in preconditions), an action
``[name, [objects]]``, effects a list of ``[predicate, [objects], positive]`` (the primitive
atoms that changed). Optional: ``seed`` (0), ``max_node_expansions`` (ndr's 1000),
``p_min`` and ``p_min_default`` (the probability of a state under the noise outcome, for the
held-out score: of the learned rules and of ndr's default rules; 1e-10 and 1e-11), ``out`` (a
file for the held-out transitions' log likelihoods, a JSON list, ``null`` for probability 0),
``rules_out`` (a file for the learned rules, see below).

The learned rules (``rules_out``) are a JSON object ``{"actions": {NAME: ACTION_RULES}}``, one
entry per action predicate seen in training, ACTION_RULES being::

    {"arity": n, "variables": ["?x0", ...],        # the action literal's variables
     "transitions": N,                              # training transitions of the action
     "rules": [RULE, ...],                          # the NDRSet's rules, in its order
     "default": {"outcomes": [OUTCOME, ...], "transitions": M}}   # the default rule, and
                                                    # how many training transitions it covers
    RULE    = {"action": ["?x0", ...], "preconditions": [LITERAL, ...],
               "outcomes": [OUTCOME, ...]}
    OUTCOME = {"probability": p, "noise": bool, "effects": [LITERAL, ...]}
    LITERAL = [predicate, [variables], positive]

A precondition literal is negative (``positive`` false) where ndr's ``SplitOnLits`` put
pddlgym's ``Not`` in it; an effect literal is negative for pddlgym's ``Anti`` (a deletion);
``noise`` marks the outcome holding ndr's ``NOISE_OUTCOME`` (its other literals, if any, are in
``effects``). Outcomes and their probabilities are ndr's, unnormalised, in ndr's order.

Learning runs ndr's ``run_main_search`` with its defaults (greedy search, all operators, all
transitions per action). The held-out score of a transition is ndr's
``get_transition_likelihood`` under the rule its ``NDRSet.find_rule`` selects (the first
rule whose preconditions hold for some substitution; else the default rule); an action never
seen in training gets ndr's untrained default rule. Prints one line:
``@peer<TAB>ndr<TAB>seconds=...<TAB>rules=...<TAB>loglik=...<TAB>zero=...<TAB>test=...``
(``loglik``: the mean log likelihood per held-out transition, ``-inf`` when ``zero`` of them
have probability 0).
"""

from __future__ import annotations

import json
import math
import os
import sys
import time


def _fail(message: str) -> None:
    print(f"ndr_runner: {message}", file=sys.stderr)
    sys.exit(2)


def _name(term) -> str:
    """A pddlgym term's name (a TypedEntity prints with its type: ``?x0:obj``)."""
    return str(getattr(term, "name", term))


def _literal(lit, negative: bool) -> list:
    """``[predicate, [terms], positive]`` of a pddlgym literal."""
    return [lit.predicate.name, [_name(v) for v in lit.variables], not negative]


def _outcomes(rule, noise) -> list[dict]:
    out = []
    for p, effects in zip(rule.effect_probs, rule.effects, strict=True):
        literals = [e for e in effects if e != noise]
        out.append({"probability": float(p), "noise": len(literals) != len(effects),
                    "effects": sorted(_literal(e, e.is_anti) for e in literals)})
    return out


def _action_rules(rule_set, transitions) -> dict:
    """One NDRSet as JSON (see the module's docstring)."""
    from ndr.ndrs import NOISE_OUTCOME

    variables = [_name(v) for v in rule_set.action.variables]
    rules = [{"action": [_name(v) for v in r.action.variables],
              "preconditions": [_literal(c, c.is_negative) for c in r.preconditions],
              "outcomes": _outcomes(r, NOISE_OUTCOME)} for r in rule_set.ndrs]
    covered = rule_set.partition_transitions(transitions)[-1]
    default = {"outcomes": _outcomes(rule_set.default_ndr, NOISE_OUTCOME),
               "transitions": len(covered)}
    return {"arity": len(variables), "variables": variables, "transitions": len(transitions),
            "rules": rules, "default": default}


def main(argv: list[str]) -> int:
    # this file's folder (the project's benchmarks) is first on the path: ndr's package must
    # not be shadowed by anything there
    here = os.path.dirname(os.path.abspath(__file__))
    sys.path[:] = [p for p in sys.path if os.path.abspath(p or ".") != here]
    if len(argv) != 1:
        _fail("usage: ndr_runner.py PROBLEM.json")
    try:
        with open(argv[0]) as f:
            problem = json.load(f)
        train, test = problem["train"], problem["test"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        _fail(f"cannot read the problem {argv[0]}: {e}")
    import numpy as np
    from ndr.learn import get_transition_likelihood, run_main_search
    from ndr.ndrs import NDRSet
    from pddlgym.structs import Anti, Predicate, Type

    obj = Type("obj")
    predicates: dict[tuple[str, int], Predicate] = {}

    def literal(name: str, args) -> object:
        key = (name, len(args))
        if key not in predicates:
            predicates[key] = Predicate(name, len(args), [obj] * len(args))
        return predicates[key](*args)

    def transition(item):
        try:
            state, (name, args), effects = item
            s = frozenset(literal(p, a) for p, a in state)
            a = literal(name, args)
            e = {literal(p, x) if positive else Anti(literal(p, x)) for p, x, positive in effects}
        except (TypeError, ValueError) as err:
            _fail(f"a transition is not [state, action, effects]: {item!r} ({err})")
        return s, a, e

    data: dict = {}
    for item in train:
        s, a, e = transition(item)
        data.setdefault(a.predicate, []).append((s, a, e))
    held_out = [transition(item) for item in test]
    rng = np.random.RandomState(int(problem.get("seed", 0)))
    t0 = time.perf_counter()
    rule_sets = run_main_search(data, max_node_expansions=int(problem.get("max_node_expansions",
                                                                          1000)), rng=rng)
    seconds = time.perf_counter() - t0
    p_min = float(problem.get("p_min", 1e-10))
    p_min_default = float(problem.get("p_min_default", 1e-11))
    total, zero, logliks = 0.0, 0, []
    for s, a, e in held_out:
        variables = [f"?x{i}" for i in range(a.predicate.arity)]
        rules = rule_sets.get(a.predicate) or NDRSet(a.predicate(*variables), [])
        rule = rules.find_rule((s, a, e))
        p = get_transition_likelihood((s, a, e), rule,
                                      p_min=p_min_default if rule is rules.default_ndr else p_min)
        if p > 0:
            total += math.log(p)
            logliks.append(math.log(p))
        else:
            zero += 1
            logliks.append(None)
    if problem.get("out"):
        with open(problem["out"], "w") as f:
            json.dump(logliks, f)
    if problem.get("rules_out"):
        with open(problem["rules_out"], "w") as f:
            json.dump({"actions": {p.name: _action_rules(rules, data[p])
                                   for p, rules in sorted(rule_sets.items(),
                                                          key=lambda kv: kv[0].name)}}, f)
    n_rules = sum(len(r.ndrs) for r in rule_sets.values())  # without the default rules
    loglik = -math.inf if zero else total / max(1, len(held_out))
    print(f"\n@peer\tndr\tseconds={seconds:.6f}\trules={n_rules}\tloglik={loglik!r}"
          f"\tzero={zero}\ttest={len(held_out)}\ttrain={len(train)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
