"""PPDDL 1.0 in and out: NID rule sets as probabilistic planning domains, and back.

:mod:`~nidrules.ppddl.writer` writes a rule set as a domain (and a state and goal as a
problem) whose probabilistic effects have the NID semantics exactly where PPDDL can say them,
and refuses the rest with the reason; :mod:`~nidrules.ppddl.parsing` reads PPDDL with the
``pddl`` package, extended by probabilistic effects, actions without parameters, goal rewards
and files of several definitions; :mod:`~nidrules.ppddl.importer` turns what it read into
rules, a state and a goal. Reading needs the ``ppddl`` extra.

For a benchmark, :func:`read_problems` reads the IPPC files as they are shipped::

    from nidrules.ppddl import read_problems

    # a domain file and its problems (IPPC-2006), or files of a domain and a problem each
    # (IPPC-2008), or one file of a domain and several problems
    for p in read_problems(["tireworld/domain.pddl", "tireworld/p01.pddl"]):
        p.domain, p.problem      # names as the files spell them: "tire", "tire_17_0_28460"
        p.path, p.domain_path    # the files of the problem and of its domain
        p.rules                  # the domain as a NID RuleSet (its signature: p.rules.signature)
        p.state, p.goal          # the start state (with its objects) and the goal
        p.goal_reward            # (:goal-reward N) as a float, None where there is none
        p.metric                 # "maximize (reward)" or None
        p.nid_text()             # all of it as one NID file

:class:`PpddlProblem` is frozen; the domain's rules are imported once and shared by its
problems. What cannot be read, or has no NID form, is a :class:`cliargs.FileError` at its
file, line and column.
"""

from .problems import PpddlProblem, read_problems

__all__ = ["PpddlProblem", "read_problems"]
