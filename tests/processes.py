"""What tests that start commands in subprocesses share."""


def as_from_a_terminal() -> None:
    """For a subprocess that a test stops with SIGINT as a person's Ctrl-C would: SIGINT's
    default action restored. A shell starts a background job (a test run started with ``&``,
    some CI runners) with SIGINT ignored, and its children inherit that: the Ctrl-C would be
    lost and the command would run on."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_DFL)
