"""Hypothesis strategies of the rule language's values: rules, rule sets and states over one
signature (and the literals, comparisons and probabilities they are made of), for the property
tests of the printer, libPRADA's files, the learner and the frontier."""

from hypothesis import strategies as st

from nidrules import (
    Action,
    Atom,
    Comparison,
    Conjunction,
    Count,
    Declaration,
    DeicticReference,
    InvalidRule,
    Literal,
    Outcome,
    Rule,
    RuleSet,
    Signature,
    State,
    TransitiveClosure,
)

PREDICATES = {"on": 2, "red": 1, "inhand": 1, "big": 1, "nil": 0}
VARIABLES = ["X", "Y", "Z", "W"]
OBJECTS = ["a", "b", "c", "t", "12", "7"]


def signature() -> Signature:
    decls = {n: Declaration(n, k) for n, k in PREDICATES.items()}
    decls["size"] = Declaration("size", 1, "function")
    decls["grab"] = Declaration("grab", 1, "action")
    decls["put"] = Declaration("put", 2, "action")
    decls["hold"] = Declaration("hold", 2, "predicate", ("object", "object"))
    derived = (
        Conjunction(Atom("clear", ("X",)), "forall", ("Y",), (Literal(Atom("on", ("Y", "X")),
                                                                       False),)),
        TransitiveClosure(Atom("above", ("X", "Y")), "on"),
        Count(Atom("height", ("X",)), ("Y",), (Literal(Atom("above", ("X", "Y"))),)),
    )
    return Signature(decls, derived)


SIG = signature()
ALL_PREDICATES = dict(PREDICATES, clear=1, above=2, hold=2)


@st.composite
def literals(draw, variables):
    name = draw(st.sampled_from(sorted(ALL_PREDICATES)))
    args = tuple(draw(st.sampled_from(variables)) for _ in range(ALL_PREDICATES[name]))
    return Literal(Atom(name, args), draw(st.booleans()))


@st.composite
def comparisons(draw, variables):
    fn = draw(st.sampled_from(["size", "height"]))
    value = draw(st.one_of(st.integers(-5, 5).map(float),
                           st.floats(-10, 10, allow_nan=False).map(lambda x: round(x, 3))))
    return Comparison(Atom(fn, (draw(st.sampled_from(variables)),)),
                      draw(st.sampled_from(["=", "!=", "<", "<=", ">", ">="])), value)


@st.composite
def probabilities(draw, n):
    """n + 1 probabilities (the last one is noise) in twentieths that sum to 1."""
    cuts = sorted(draw(st.lists(st.integers(0, 20), min_size=n, max_size=n)))
    parts = [b - a for a, b in zip([0] + cuts, cuts + [20], strict=True)]
    return [p / 20 for p in parts]


@st.composite
def rules(draw):
    action = draw(st.sampled_from([("grab", 1), ("put", 2)]))
    args = tuple(VARIABLES[: action[1]])
    refs = []
    bound = list(args)
    for v in VARIABLES[action[1]: action[1] + draw(st.integers(0, 1))]:
        restriction = (Literal(Atom("on", (bound[0], v))),)
        refs.append(DeicticReference(v, restriction))
        bound.append(v)
    context_vars = bound + [VARIABLES[-1]]
    context = draw(st.lists(st.one_of(literals(context_vars), comparisons(context_vars)),
                            max_size=3, unique=True))
    all_vars = sorted(set(bound) | {v for c in context for v in c.variables()})
    n = draw(st.integers(1, 3))
    probs = draw(probabilities(n))
    outcomes = []
    for p in probs[:-1]:
        changes = draw(st.lists(literals(all_vars), max_size=3, unique_by=lambda lit: lit.atom))
        changes = [c for c in changes if c.atom.predicate in PREDICATES]
        outcomes.append(Outcome(p, tuple(changes)))
    try:
        return Rule(Action(action[0], args), tuple(context), tuple(outcomes), probs[-1],
                    tuple(refs))
    except InvalidRule:
        return None


@st.composite
def rule_sets(draw):
    candidates = [r for r in draw(st.lists(rules(), max_size=5)) if r is not None]
    unique, keys = [], set()
    for r in candidates:
        key = (r.action, r.references, frozenset(r.context))
        if key not in keys:
            keys.add(key)
            unique.append(r)
    probs = draw(probabilities(1))
    default = Rule.default(probs[0], probs[1])
    return RuleSet(tuple(unique), default, SIG)


@st.composite
def states(draw, objects=None):
    objects = objects or draw(st.lists(st.sampled_from(OBJECTS), min_size=1, max_size=5,
                                       unique=True))
    atoms = []
    for name, k in PREDICATES.items():
        for _ in range(draw(st.integers(0, 3))):
            atoms.append(Atom(name, tuple(draw(st.sampled_from(objects)) for _ in range(k))))
    functions = {Atom("size", (o,)): float(draw(st.integers(0, 3)))
                 for o in draw(st.lists(st.sampled_from(objects), unique=True))}
    return State(atoms, functions, objects)
