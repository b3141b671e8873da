"""Grounded symbols and their belief (thesis Ch. 5): learning from labelled pairs, saving and
loading, the global criterion against refitting."""

import numpy as np
import pytest

from nidrules import Atom
from symground.experiments import curves
from symground.gp import GPClassification
from symground.grounding import GroundedSymbol, SymbolBelief, refit_expected_reference_entropy
from symground.information import bernoulli_entropy
from symground.strategies import GlobalEntropy, LocalEntropy
from worlds import PoolRequest, sample_pool


@pytest.fixture(scope="module")
def on_data():
    return curves.labelled_samples("on", 300, seed=5)


def test_symbol_learns_on_from_labelled_pairs(on_data):
    X, y = on_data
    assert 0.15 < y.mean() < 0.6
    symbol = GroundedSymbol.for_pool("on", X).fit(X[:200], y[:200])
    accuracy = np.mean((symbol.predict_proba(X[200:]) > 0.5) == (y[200:] == 1))
    assert accuracy > 0.85


def test_single_class_symbol_answers_sensibly(on_data):
    X, y = on_data
    symbol = GroundedSymbol.for_pool("on", X)
    positive = X[np.flatnonzero(y == 1)[0]]
    symbol.add(positive, True)
    p = symbol.predict_proba(X)
    assert np.all((p > 0) & (p < 1))
    assert p[np.flatnonzero(y == 1)[0]] > 0.55  # near the example: leaning yes
    assert np.isfinite(LocalEntropy().utilities(SymbolBelief(symbol), X, None)).all()


def test_state_and_save_load(tmp_path, on_data):
    X, y = on_data
    symbol = GroundedSymbol.for_pool("on", X).fit(X[:100], y[:100])
    scene = sample_pool(PoolRequest(count=1, n_objects=3, seed=1)).scenes[0]
    atoms, probs = symbol.state(scene)
    assert len(probs) == 6 and all(isinstance(a, Atom) for a in probs)
    assert atoms == {a for a, p in probs.items() if p > 0.5}
    symbol.save(tmp_path / "on.json")
    loaded = GroundedSymbol.load(tmp_path / "on.json")
    assert np.allclose(loaded.predict_proba(X), symbol.predict_proba(X))
    (tmp_path / "bad.json").write_text("{}")
    with pytest.raises(ValueError, match="not a saved symbol"):
        GroundedSymbol.load(tmp_path / "bad.json")


def test_global_criterion_rank_one_matches_refitting(on_data):
    X, y = on_data
    symbol = GroundedSymbol.for_pool("on", X).fit(X[:15], y[:15])
    belief = SymbolBelief(symbol)
    cand, ref = X[100:140], X[200:260]
    fast = belief.expected_reference_entropy(cand, ref)
    naive = refit_expected_reference_entropy(symbol, cand, ref)
    assert np.corrcoef(fast, naive)[0, 1] > 0.95
    gain_fast = belief.reference_entropy(ref) - fast
    gain_naive = belief.reference_entropy(ref) - naive
    assert np.argmax(gain_fast) in np.argsort(gain_naive)[-3:]
    util = GlobalEntropy(ref).utilities(belief, cand, np.random.default_rng(0))
    assert np.allclose(util, gain_fast)


def _cold_refit_gain(symbol, cand, ref):
    """The global criterion written out here, independently of the library's expectation:
    a fresh classifier (Newton from zero) for every candidate and label."""
    C, R = symbol.transform(cand), symbol.transform(ref)
    X, y = symbol.model.X, symbol.model.y
    now = bernoulli_entropy(symbol.model.predict_proba(R)).sum()
    p = symbol.model.predict_proba(C)
    after = np.array([[bernoulli_entropy(GPClassification(symbol.kernel).fit(
        np.vstack([X, c]), np.append(y, label)).predict_proba(R)).sum() for label in (0, 1)]
        for c in C])
    return now - ((1 - p) * after[:, 0] + p * after[:, 1])


def test_global_criterion_refined_scores_the_best_exactly(on_data):
    """Catches a refined variant that does not refit (it would equal the rank-one scores),
    label weights swapped, and a warm start that lands on a different mode than a cold one:
    the reference is computed in the test, not by the library's refit function."""
    X, y = on_data
    symbol = GroundedSymbol.for_pool("on", X).fit(X[:12], y[:12])
    belief = SymbolBelief(symbol)
    cand, ref = X[100:130], X[200:240]
    exact = _cold_refit_gain(symbol, cand, ref)
    warm = belief.reference_entropy(ref) - refit_expected_reference_entropy(symbol, cand, ref)
    assert np.abs(warm - exact).max() < 1e-8
    full = GlobalEntropy(ref, refine=len(cand)).utilities(belief, cand, None)
    assert np.abs(full - exact).max() < 1e-8
    rank_one = GlobalEntropy(ref).utilities(belief, cand, None)
    assert np.abs(rank_one - exact).max() > 1e-6  # the approximation is not the refit
    some = GlobalEntropy(ref, refine=5).utilities(belief, cand, None)
    refined = np.isclose(some, exact, rtol=0, atol=1e-8)
    assert refined.sum() >= 5
    # the five refitted are the rank-one's best five
    assert set(np.flatnonzero(refined)) >= set(np.argsort(rank_one)[-5:])
