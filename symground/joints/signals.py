"""Signals in files: one column of numbers read with every problem at its line and column,
and a signal drawn with its change-point probabilities."""

from __future__ import annotations

import math

from cliargs import FileError, read_text


def read_signal(path: str) -> list[float]:
    """One column of numbers; a header line is allowed; every problem is a
    :class:`FileError` at its line and column (exit 1, as every file's contents)."""
    values = []
    lines = read_text(path).splitlines()
    for n, line in enumerate(lines, start=1):
        cells = [c.strip() for c in line.split(",") if c.strip()]
        if not cells:
            continue
        column = len(line) - len(line.lstrip()) + 1
        if len(cells) != 1:
            raise FileError.at(path, n, column, f"expected one column, found {len(cells)}", line)
        try:
            value = float(cells[0])
        except ValueError:
            if values or n > 1:
                raise FileError.at(path, n, column, f"{cells[0]!r} is not a number",
                                line) from None
            continue  # a header
        if not math.isfinite(value):
            raise FileError.at(path, n, column, f"{cells[0]!r} is not a finite number", line)
        values.append(value)
    if len(values) < 2:
        raise FileError.at(path, 0, 0, f"a signal needs at least 2 numbers, found {len(values)}")
    return values


def plot_signal(values, cp, segments, path: str) -> None:
    """The signal with the change-point probabilities under it (and segment borders)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 4.5), sharex=True)
    top.plot(values, lw=1)
    top.set_ylabel("signal")
    bottom.bar([t + 0.5 for t in range(len(cp))], cp, width=1.0)
    bottom.set_ylabel("P(change)")
    bottom.set_xlabel("point")
    bottom.set_ylim(0, 1)
    for a, _ in (segments or [])[1:]:
        for ax in (top, bottom):
            ax.axvline(a - 0.5, color="C3", lw=0.8, ls="--")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
