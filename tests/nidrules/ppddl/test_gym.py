"""pddlgym's own environments driven through :class:`LiteralEnvironment`, against the rules
the importer reads from the same files: the states, goals and every step agree."""

import warnings

import numpy as np
import pytest

from nidrules.evaluation import domain, domain_list
from nidrules.ppddl.gym import GLIB_DOMAINS, LiteralEnvironment, pddlgym_domain
from nidrules.rollout import RandomExplorer, rollouts

with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    pddlgym = pytest.importorskip("pddlgym")


def _env(name: str, test: bool):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return pddlgym.make(f"PDDLEnv{name.capitalize()}{'Test' if test else ''}-v0")


@pytest.mark.parametrize("name", GLIB_DOMAINS)
def test_pddlgym_s_states_and_goals_are_the_imported_problems(name):
    """Catches type atoms missing from an observed state (the rules' contexts ask for
    ``block(X)``), names spelled apart (``l-1-1`` against ``l_1_1``), and goals whose
    negated literals (glibdoors' ``not keyat``) lose their sign: each test problem's
    observed start and goal equal the imported problem's, and its typed ground actions
    pddlgym's action space (no ``pickup(robot)``)."""
    found = pddlgym_domain(name)
    env = LiteralEnvironment(_env(name, test=True), found.types)
    for k, problem in enumerate(found.test):
        env.reset(k)
        assert env.observe() == problem.state
        assert set(env.goal().items) == set(problem.goal.items)
        assert sorted(found.actions(problem.state)) == env.actions()  # the typed action space


@pytest.mark.parametrize("name", GLIB_DOMAINS)
def test_every_pddlgym_step_is_an_outcome_of_the_imported_rules(name):
    """An independent simulator as the check of the importer: 120 random actions in
    pddlgym's training problems, each observed successor one of the imported rules' outcomes
    (and the state unchanged where only the default rule covers the action). Catches an
    operator bound to the wrong action literal, an effect or a deictic reference lost, and
    a probabilistic branch dropped."""
    found = pddlgym_domain(name)
    env = LiteralEnvironment(_env(name, test=False), found.types)
    starts = list(range(len(found.train)))
    episodes = rollouts(env, RandomExplorer(), starts * 4, 30, np.random.default_rng(0), 120)
    steps = [s for e in episodes for s in e]
    assert len(steps) == 120
    changed = 0
    for s in steps:
        dist = found.rules.successors(s.state, s.action)
        outcomes = [state for state, _ in dist.outcomes]
        assert s.next_state in outcomes or (dist.rule.is_default and s.next_state == s.state)
        changed += s.next_state != s.state
    assert changed >= 5  # the walk does more than bump into inapplicable actions


def test_pddlgym_domains_are_evaluation_domains():
    """``pddlgym:NAME`` (explore-rules' --domain) is the imported rules with the training
    problems' starts; an unknown name is refused with the names there are."""
    found = domain("pddlgym:glibblocks")
    assert len(found.starts) == 5 and {r.action.name for r in found.rules.rules} == {
        "pickup", "putdown", "stack", "unstack"}
    with pytest.raises(Exception, match="no pddlgym domain 'blocks' is shipped .* easygripper"):
        domain_list("pddlgym:blocks")
