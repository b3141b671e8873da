"""The IPPC benchmark's parts on domains small enough to know their answers: the optimum by
value iteration, FF-Replan's method, the random policy and the rounds of the protocol."""

import numpy as np
import pytest

from benchmarks.ippc.optimum import goal_probability, optimum, reachable_model
from benchmarks.ippc.protocol import PlannerSettings, RandomPolicy, play_rounds
from benchmarks.ippc.replanning import AllOutcomesReplanner, all_outcome_operators
from nidrules import Action, Atom, parse_document
from prada.rewards import GoalReward

# a coin that lands heads half of the time; a gamble that wins or breaks the machine
GAMES = """
predicates: heads/0, won/0, broken/0, ready/0
actions: toss/0, gamble/0

rule toss()
    not heads()
  -> 0.5: heads()
     0.5: no change

rule gamble()
    ready(), not broken()
  -> 0.3: won()
     0.3: broken()
     0.4: no change

objects: m
state: ready()
"""

# a key that must be fetched before the door opens: two steps, one outcome sometimes drops it
DOOR = """
predicates: haskey/0, open/0, dropped/0
actions: fetch/0, unlock/0

rule fetch()
    not haskey()
  -> 1: haskey()

rule unlock()
    haskey()
  -> 0.5: open()
     0.5: not haskey()

objects: d
state: dropped()
"""


def _problem(text: str, goal: str):
    doc = parse_document(text + f"goal: {goal}\n", "<test>")
    return doc.rules, doc.states[0], doc.goals[0]


def test_the_optimum_is_the_probability_of_reaching_the_goal_within_the_step_limit():
    """Catches backups that add the actions' values instead of taking the best, goal states
    that are not absorbing, a step limit off by one (1 - 0.5^k after k tosses), and a dead
    end (the broken machine) that still counts as able to win."""
    rules, start, goal = _problem(GAMES, "heads()")
    for steps in (1, 2, 5):
        best = optimum(rules, start, goal, steps, 100)
        assert best.success == pytest.approx(1 - 0.5**steps)
    rules, start, goal = _problem(GAMES, "won()")
    # gambling wins with 0.3 and breaks with 0.3 each try: 0.3 / 0.6 in the limit
    many = optimum(rules, start, goal, 200, 100)
    assert many.success == pytest.approx(0.5)
    one = optimum(rules, start, goal, 1, 100)
    assert one.success == pytest.approx(0.3)
    model = reachable_model(rules, start, goal, 100)
    values = goal_probability(model, 200)
    broken = [k for k, s in enumerate(model.states) if model.holds(s, Atom("broken", ()))]
    assert broken and all(values[k] == 0.0 for k in broken)


def test_the_optimum_says_when_the_states_do_not_fit():
    """Catches a bound on the reachable states that is not kept (value iteration running out
    of memory) or not said."""
    rules, start, goal = _problem(GAMES, "won()")
    best = optimum(rules, start, goal, 10, 2)
    assert best.success is None and "more than 2 reachable states" in best.reason


def test_the_all_outcomes_determinisation_plans_through_each_outcome_and_replans():
    """Catches operators made from the most likely outcome only (unlock would never drop the
    key, and the plan would hold after a drop), negative preconditions dropped (fetch
    applies with the key in hand), and a plan kept after the world left it."""
    rules, start, goal = _problem(DOOR, "open()")
    operators = all_outcome_operators(rules, start)
    assert sorted((op.action.name, len(op.add), len(op.delete)) for op in operators) == [
        ("fetch", 1, 0), ("unlock", 0, 1), ("unlock", 1, 0)]
    planner = AllOutcomesReplanner(rules, goal, start)
    reward = GoalReward(goal)
    rng = np.random.default_rng(0)
    assert planner.plan(start, reward, rng).action == Action("fetch", ())
    held = rules.successors(start, Action("fetch", ())).outcomes[0][0]
    assert planner.plan(held, reward, rng).action == Action("unlock", ())
    # the unlock dropped the key: the kept plan expected the door open, so it replans
    assert planner.plan(start, reward, rng).action == Action("fetch", ())
    assert planner.plan(held, reward, rng).action == Action("unlock", ())


def test_ff_replan_stops_in_a_dead_end_and_random_acts_only_where_a_rule_applies():
    """Catches a replanner that acts where no sequence of outcomes reaches the goal, and a
    random policy that draws actions covered by the default rule (not applicable)."""
    rules, start, goal = _problem(GAMES, "won()")
    broken = start.replace_atoms(start.atoms | {next(iter(
        rules.successors(start, Action("gamble", ())).outcomes[1][0].atoms - start.atoms))})
    assert AllOutcomesReplanner(rules, goal, start).plan(
        broken, GoalReward(goal), np.random.default_rng(0)).action is None
    policy = RandomPolicy(rules)
    heads = rules.successors(start, Action("toss", ())).outcomes[0][0]
    heads_broken = heads.replace_atoms(heads.atoms | broken.atoms)
    assert policy.plan(heads_broken, GoalReward(goal), np.random.default_rng(0)).action is None


def test_rounds_count_successes_with_the_wilson_interval_and_common_draws():
    """Catches rounds that do not start from the start (a success carried over), a success
    counted at the step limit without the goal, an interval other than Wilson's, and a seed
    that one planner's rounds use up (``SeedSequence.spawn`` moves on), so that the next
    planner meets other outcome draws."""
    rules, start, goal = _problem(DOOR, "open()")
    settings = PlannerSettings()
    seed = np.random.SeedSequence(7)
    ff = play_rounds("ff-replan", rules, start, goal, 2, 40, settings, seed)
    # within 2 steps only fetch then a lucky unlock reaches the door: half of the rounds
    assert 10 <= ff.successes <= 30 and ff.steps == 2.0
    again = play_rounds("ff-replan", rules, start, goal, 2, 40, settings, seed)
    assert again.successes == ff.successes  # the seed is not used up by the first call
    from scipy.stats import binomtest

    ci = binomtest(ff.successes, 40).proportion_ci(method="wilson")
    assert (ff.low, ff.high) == pytest.approx((ci.low, ci.high))
    long = play_rounds("ff-replan", rules, start, goal, 30, 20, settings, seed)
    assert long.successes == 20


def test_the_ground_model_agrees_with_the_rule_sets_own_semantics():
    """Catches a ground model (bit masks over the ground rules) that differs from
    ``RuleSet.successors`` anywhere in the reachable states: a static literal decided wrongly,
    an action counted applicable under the default rule, an outcome's changes mis-masked."""
    from nidrules.examples import example_path
    from nidrules.ppddl import read_problems

    problem = read_problems([example_path("exploding_blocks.pddl"),
                             example_path("exploding_blocks_p1.pddl")])[0]
    rules, start, goal = problem.rules, problem.state, problem.goal
    model = reachable_model(rules, start, goal, 5000)
    static = start.atoms - set(model.atoms)

    def state(mask: int):
        return start.replace_atoms(static | {a for k, a in enumerate(model.atoms)
                                             if mask >> k & 1})
    rng = np.random.default_rng(0)
    for k in rng.choice(len(model.states), size=min(60, len(model.states)), replace=False):
        s = state(model.states[k])
        rows = np.flatnonzero(model.row_state == k)
        mine = {model.row_action[r]: {state(model.states[j]).atoms: p for j, p in zip(
            model.transitions[r].indices, model.transitions[r].data, strict=True)}
            for r in rows}
        theirs = {}
        if not model.goal[k]:
            for a in rules.ground_actions(s):
                dist = rules.successors(s, a)
                if not dist.rule.is_default:
                    theirs[a] = {t.atoms: p for t, p in dist.outcomes}
        assert mine.keys() == theirs.keys()
        for a in mine:
            assert mine[a] == pytest.approx(theirs[a])


def test_a_search_beyond_its_time_counts_as_no_plan():
    """Catches a classical search without a clock (in a dead end of a large problem
    pyperplan's search went on for minutes), and a clock left running after the search."""
    import signal

    from nidrules.examples import example_path
    from nidrules.ppddl import read_problems

    problem = read_problems([example_path("exploding_blocks.pddl"),
                             example_path("exploding_blocks_p1.pddl")])[0]
    hurried = AllOutcomesReplanner(problem.rules, problem.goal, problem.state, seconds=1e-5)
    plan = hurried.plan(problem.state, GoalReward(problem.goal), np.random.default_rng(0))
    assert plan.action is None and signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)
    patient = AllOutcomesReplanner(problem.rules, problem.goal, problem.state)
    assert patient.plan(problem.state, GoalReward(problem.goal),
                        np.random.default_rng(0)).action is not None


def test_ff_replan_s_plans_do_not_depend_on_python_s_hash_seed():
    """Catches facts handed to pyperplan as atoms or strings: the order of a set of those
    changes with PYTHONHASHSEED, and with it the helpful actions and the plans (a round's
    success differed between processes), or no plan at all where preferring the helpful
    actions prunes the only one (no fallback to the full search)."""
    import os
    import subprocess
    import sys
    from pathlib import Path

    checkout = Path(__file__).resolve().parents[2]
    p07 = checkout / "benchmarks" / "data" / "ippc" / "2008" / "ex-blocksworld" / "p07.pddl"
    script = (
        "from nidrules.ppddl import read_problems\n"
        "from benchmarks.ippc.replanning import AllOutcomesReplanner\n"
        f"p = read_problems([{str(p07)!r}])[0]\n"
        "plan = AllOutcomesReplanner(p.rules, p.goal, p.state)._replan(p.state.atoms)\n"
        "print([str(op.action) for op in plan or []])\n")
    plans = set()
    for seed in ("1", "2", "3", "4", "5"):
        env = dict(os.environ, PYTHONHASHSEED=seed, PYTHONPATH=str(checkout))
        done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                              env=env, timeout=120)
        assert done.returncode == 0, done.stderr
        plans.add(done.stdout)
    assert len(plans) == 1 and "[]\n" not in plans, plans


def test_problems_that_share_a_name_keep_a_row_each(capsys):
    """Catches the table and plot keyed by the problem's name alone: pddlgym's five
    glibblocks test problems are all called ``blocks``, and one row stood for all five."""
    from benchmarks.ippc.report import problem_labels
    from benchmarks.ippc.suite import print_table

    records = [{"domain": "d", "problem": "blocks", "file": f"p/problem{k}.pddl",
                "planner": "random", "success": k / 10} for k in (2, 4)]
    records.append({"domain": "d", "problem": "other", "file": "p/x.pddl", "planner": "random",
                    "success": 1.0})
    assert problem_labels(records) == {("d", "p/problem2.pddl"): "blocks (problem2)",
                                       ("d", "p/problem4.pddl"): "blocks (problem4)",
                                       ("d", "p/x.pddl"): "other"}
    print_table(records)
    rows = capsys.readouterr().out.splitlines()[2:]
    assert [r.split()[-1] for r in rows] == ["0.20", "0.40", "1.00"]
