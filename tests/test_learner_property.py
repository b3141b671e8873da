"""Property: the learner's score of its result is the score of the rule file it writes, for
data from random rule sets, under both criteria. Catches a learner whose own coverage (the
references resolved in order, contexts, outcomes) disagrees with the rules' semantics, and one
that reports the score of probabilities other than the rounded ones it writes."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from nidrules import format_rules, parse_rules, sample_trajectory
from nidrules.learning import CRITERIA, learn_rules, score_rules
from tests.test_nidrules_roundtrip import rule_sets, states


@pytest.mark.parametrize("criterion", CRITERIA)
@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(rule_sets(), st.data())
def test_learned_score_is_the_written_rules_score(criterion, rs, data):
    start = data.draw(states(["a", "b", "c"]))
    traj = sample_trajectory(rs, start, 20, np.random.default_rng(data.draw(st.integers(0, 99))))
    transitions = list(traj.transitions())
    result = learn_rules(transitions, rs.signature, max_steps=20, criterion=criterion)
    written = parse_rules(format_rules(result.rules))
    assert score_rules(written, transitions, criterion=criterion)["score"] == pytest.approx(
        result.score, abs=1e-6)
