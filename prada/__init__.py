"""prada: planning with NID rules (Lang & Toussaint 2010).

Grounding a rule set into a dynamic Bayesian network, factored-frontier inference, PRADA and
A-PRADA, SST and UCT baselines, rewards and closed-loop execution. Imports only ``nidrules``.
Not implemented yet: see the project's open issues.
"""
