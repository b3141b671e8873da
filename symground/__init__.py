"""symground: information-driven exploration. The shared belief and strategy API (MaxCE and
its rivals), grounding relational symbols with Gaussian-process classifiers, joint dependency
exploration, the experiment runner and the cleanup pipeline. May import ``nidrules``,
``prada`` and ``worlds``. Not implemented yet: see the project's open issues.
"""
