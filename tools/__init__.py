"""Tools for working on the toolkit (not shipped with it): ``python -m tools.mutation``."""
