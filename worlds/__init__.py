"""worlds: pybullet tabletop scenes, the physics-feasibility rejection sampler, the geometric
oracle predicates, manipulation primitives and articulated furniture. Imports no other package
of the toolkit. Not implemented yet: see the project's open issues.
"""
