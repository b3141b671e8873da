"""The thesis's experiments. Each is a frozen configuration and an experiment object that the
runner (:mod:`runner`) runs: ``run(index, seed)`` makes one seeded run, ``finish(results,
out)`` writes its tables and plots and returns the :class:`runner.Summary`; the command line
only builds the configuration and prints the summary (:mod:`runner.command`)."""
