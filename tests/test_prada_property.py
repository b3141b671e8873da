"""Property: on a known state the factored frontier predicts the exact successor marginals,
for random rule sets (the noise outcome taken as no change)."""

import numpy as np
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from test_nidrules_roundtrip import rule_sets, states

from prada import Frontier, GroundModel
from prada.ground import GroundingError


@settings(max_examples=120, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(rule_sets(), st.data())
def test_frontier_exact_on_known_states(rs, data):
    state = data.draw(states(["a", "b", "c"]))
    try:
        model = GroundModel(rs, state.sorted_objects(), state.functions)
    except GroundingError:
        assume(False)
    frontier = Frontier(model)
    P = model.marginals(state)[None, :]
    u = frontier.unique(frontier.context(model.complete(P)))
    for action in model.actions:
        got = frontier.step(P, u, np.array([model.action_index[action]]))[0]
        dist = rs.successors(state, action)
        want = dist.noise * model.marginals(state)
        for successor, p in dist.outcomes:
            want = want + p * model.marginals(successor)
        assert np.allclose(got, want, atol=1e-9), action
