"""What tests that look at the figures a command draws share."""

import matplotlib.figure


def saved_figures(monkeypatch) -> list:
    """The figures saved from now on (``Figure.savefig`` recording its figure)."""
    saved, save = [], matplotlib.figure.Figure.savefig

    def recording(fig, *args, **kwargs):
        saved.append(fig)
        return save(fig, *args, **kwargs)

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", recording)
    return saved
