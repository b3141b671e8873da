"""The thesis's experiments, each a function of (config, run index, seed) for the runner."""
