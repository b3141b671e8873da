"""Derived symbols in the grounded network: marginals and expectations under the frontier's
independence, exact on known states."""

import numpy as np
import pytest

from nidrules import Atom, parse_document
from prada import GroundModel
from tests.prada_problems import TOWER


def test_derived_marginals_under_independence(robot, robot_state, model):
    m, _ = model
    P = m.marginals(robot_state)
    on_ab = m.index[Atom("on", ("a", "b"))]
    P[on_ab] = 0.3  # a on b with probability 0.3
    ext = m.complete(P[None, :])[0]
    assert ext[m.index[Atom("clear", ("b",))]] == pytest.approx(0.7)
    P[m.index[Atom("inhand", ("c",))]] = 0.4
    P[m.index[Atom("inhand", ("d",))]] = 0.5
    ext = m.complete(P[None, :])[0]
    assert ext[m.index[Atom("inhandNil", ())]] == pytest.approx(0.6 * 0.5)


def test_transitive_closure_matches_the_dense_noisy_or_of_paths():
    """The closure multiplies only over the on(x, z) > 0 pairs; this compares it with the
    dense fixed point written out here, on random sparse and dense beliefs. Catches a
    sparse product that drops a path, counts one twice or mixes up rows of the batch."""
    from prada.derived import Closure

    def dense(B: np.ndarray) -> np.ndarray:
        A = B.copy()
        for _ in range(B.shape[1]):
            paths = (1.0 - B[:, :, :, None] * A[:, None, :, :]).prod(axis=2)
            A_new = 1.0 - (1.0 - B) * paths
            if np.allclose(A_new, A):
                break
            A = A_new
        idx = np.arange(B.shape[1])
        A[:, idx, idx] = 0.0
        return A

    rng = np.random.default_rng(0)
    for n, density in [(1, 0.5), (4, 0.0), (5, 0.2), (7, 0.6)]:
        base = np.arange(n * n).reshape(n, n)
        ext = np.zeros((6, 2 * n * n))
        mask = rng.random((6, n * n)) < density
        ext[:, :n * n] = np.where(mask, np.where(rng.random((6, n * n)) < 0.5, 1.0,
                                                 rng.random((6, n * n))), 0.0)
        Closure(base + n * n, base).fill(ext)
        want = dense(ext[:, :n * n].reshape(6, n, n))
        assert np.allclose(ext[:, n * n:].reshape(6, n, n), want, atol=1e-12)


def test_an_existential_over_pairs_in_the_network():
    """share(X, Y) <- exists Z: on(X, Z), on(Y, Z): a and b both on t share it; a head that
    names one object twice never holds (it has no assignment at all). Catches a noisy-or that
    pads the missing assignments with anything but 1 - 0, and heads with repeated objects
    written as anything but 0."""
    doc = parse_document("predicates: on/2\nactions: wait/0\n"
                         "derived share(X, Y) <- exists Z: on(X, Z), on(Y, Z)\n"
                         "rule wait()\n    share(X, Y)\n  -> 1: no change\n"
                         "objects: a, b, t\nstate: on(a, t), on(b, t)\n")
    rules, state = doc.rules, doc.states[0]
    m = GroundModel(rules, state.sorted_objects())
    P = m.marginals(state)[None, :]
    P[0, m.index[Atom("on", ("b", "t"))]] = 0.5
    ext = m.complete(P)[0]
    assert ext[m.index[Atom("share", ("a", "b"))]] == pytest.approx(0.5)
    assert ext[m.index[Atom("share", ("a", "a"))]] == 0.0
    assert ext[m.index[Atom("share", ("a", "t"))]] == 0.0


def test_expectations_of_derived_functions_are_exact_on_known_states(tower):
    """On a state known for sure the network's expectations are the state's values; catches
    a grounding of counts, sums, averages, maxima, differences or reward functions that
    differs from their meaning in nidrules."""
    doc = parse_document(TOWER.split("\nrule")[0] + """
functions: size/1
derived mean() <- avg size
derived tallest() <- max height
derived rise(X) <- size(Y) - size(X): on(X, Y)
derived bonus() <- reward 3: on(X, Y), block(Y)
derived stacked() <- count X, Y: on(X, Y), block(Y)
objects: a, b, c, t
state: block(a), block(b), block(c), table(t), on(a, b), on(b, t), on(c, t),
       size(a) = 1, size(b) = 3
""")
    state, sig = doc.states[0], doc.signature
    from nidrules import RuleSet

    rules = RuleSet((), signature=sig)
    model = GroundModel(rules, state.sorted_objects(), state.functions)
    names = {"sum_height", "mean", "tallest", "rise", "bonus", "stacked"}
    model.require_derived(names)
    ext = model.complete(model.marginals(state)[None, :])[0]
    truth = sig.view(state).functions
    for (name, args), value in truth.items():
        if name in names:
            assert ext[model.index[Atom(name, args)]] == pytest.approx(value), (name, args)
