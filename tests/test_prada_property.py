"""Property: on a known state the factored frontier predicts the exact successor marginals,
for random rule sets (the noise outcome taken as no change).

The rule sets are drawn so that most of their rules cover a ground action of the drawn
state: a random rule's context literals are given the signs they have in the state under a
drawn binding of the rule's variables, and the state is made to satisfy its deictic
restriction uniquely. (Drawn without that, only the default rule applies in most examples,
and the property says little about the frontier's rule columns.)
"""

import contextlib

import numpy as np
from hypothesis import event, given, settings
from hypothesis import strategies as st

from nidrules import Atom, InvalidRule, Literal, Rule, RuleSet, State
from prada import Frontier, GroundModel
from tests.strategies import SIG, probabilities, states
from tests.strategies import rules as random_rules

OBJECTS = ["a", "b", "c", "d"]


def _variables(rule: Rule) -> list[str]:
    names = set(rule.action.args) | {ref.variable for ref in rule.references}
    for item in rule.context:
        names |= set(item.variables())
    for ref in rule.references:
        for item in ref.restriction:
            names |= set(item.variables())
    return sorted(names)


def _ground(atom: Atom, binding: dict[str, str]) -> Atom:
    return Atom(atom.predicate, tuple(binding.get(a, a) for a in atom.args))


@st.composite
def covered_problems(draw) -> tuple[RuleSet, State]:
    """A state and a rule set of which most rules cover some ground action in it."""
    state = draw(states(OBJECTS))
    drawn = [r for r in draw(st.lists(random_rules(), min_size=1, max_size=5)) if r is not None]
    atoms = set(state.atoms)
    chosen = []  # (rule, binding) of the rules made to cover
    for rule in drawn:
        names = _variables(rule)
        if len(names) > len(OBJECTS) or not draw(st.integers(0, 3)):
            chosen.append((rule, None))  # a quarter stay as drawn
            continue
        binding = dict(zip(names, draw(st.permutations(OBJECTS)), strict=False))
        for ref in rule.references:  # the restriction holds for exactly this object
            for item in ref.restriction:
                if isinstance(item, Literal):
                    g = _ground(item.atom, binding)
                    at = item.atom.args.index(ref.variable)
                    atoms -= {a for a in atoms if a.predicate == g.predicate
                              and a.args[:at] + a.args[at + 1:] == g.args[:at] + g.args[at + 1:]}
                    atoms.add(g)
        chosen.append((rule, binding))
    state = State(atoms, state.functions, state.objects)
    truth = SIG.view(state).atoms
    rules, keys = [], set()
    for rule, binding in chosen:
        if binding is not None:
            context = tuple(Literal(item.atom, _ground(item.atom, binding) in truth)
                            for item in rule.context if isinstance(item, Literal))
            with contextlib.suppress(InvalidRule):  # then the rule stays as drawn
                rule = Rule(rule.action, context, rule.outcomes, rule.noise, rule.references)
        key = (rule.action, rule.references, frozenset(rule.context))
        if key not in keys:
            keys.add(key)
            rules.append(rule)
    no_change, noise = draw(probabilities(1))
    return RuleSet(tuple(rules), Rule.default(no_change, noise), SIG), state


@settings(max_examples=120, deadline=None)
@given(covered_problems())
def test_frontier_exact_on_known_states(problem):
    """Catches a frontier that mixes up rule columns, keeps a rule whose coverage is not
    unique, drops the noise mass or applies an outcome's deletions wrongly."""
    rs, state = problem
    model = GroundModel(rs, state.sorted_objects(), state.functions)
    frontier = Frontier(model)
    P = model.marginals(state)[None, :]
    u = frontier.coverage(model.complete(P))
    covered = 0
    for action in model.actions:
        got = frontier.step(P, u, np.array([model.action_index[action]]))[0]
        dist = rs.successors(state, action)
        covered += dist.rule is not rs.default
        want = dist.noise * model.marginals(state)
        for successor, p in dist.outcomes:
            want = want + p * model.marginals(successor)
        assert np.allclose(got, want, atol=1e-9), action
    event("some rule covers an action" if covered else "only the default rule applies")
