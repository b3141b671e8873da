"""``python -m symground explore-rules``."""

import csv
import json
import subprocess
import sys

from symground.cli import main
from symground.experiments import exploration
from tests.figures import saved_figures


def test_explore_rules_measures_both_explorations_on_the_same_held_out_transitions(
        tmp_path, monkeypatch):
    """``symground explore-rules``: per exploration and budget a row of learned-rule quality
    on the run's held-out random transitions. Catches: rex rows that come from random
    actions (no direct decision), held-out transitions drawn per exploration (the true rules'
    held-out likelihood would differ between them), budgets that are not prefixes of one
    exploration stream (the random rows' shares and explore time would differ per size),
    and REX's options not reaching the explorer (``--rex-surprise-level``,
    ``--rex-relearn-every``)."""
    made = []

    def recording(name, signature, learn, settings):
        made.append((name, settings))
        return make(name, signature, learn, settings)

    make = exploration.make_explorer
    monkeypatch.setattr(exploration, "make_explorer", recording)
    out = tmp_path / "er"
    assert main(["explore-rules", "--domains", "robot", "--random-sizes", "10,30",
                 "--rex-sizes", "10,30", "--heldout", "40", "--rex-relearn-every", "10",
                 "--rex-surprise-level", "0.3", "--runs", "1", "--out", str(out), "--json",
                 "--jobs", "1"]) == 0
    settings = dict(made)["rex"]
    assert (settings.surprise_level, settings.relearn_every) == (0.3, 10)
    with open(out / "results.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert sorted((r["strategy"], r["query"]) for r in rows) == [
        ("random", "10"), ("random", "30"), ("rex", "10"), ("rex", "30")]
    assert len({r["loglik_true"] for r in rows}) == 1
    rex = [r for r in rows if r["strategy"] == "rex"]
    assert all(float(r["share_direct"]) > 0 for r in rex)
    assert len({r["explore_seconds"] for r in rex}) == 1  # one stream, measured at two sizes
    assert (out / "exploration.png").exists()


def test_rex_is_compared_with_the_largest_random_size_run(tmp_path):
    """``--random-sizes 50,100`` runs no N=1000. Catches the comparison with random's N=1000
    all the same ("reaches random's N=1000 loglik at N=None (missed)"): it is with random's
    N=100, the largest run, names the N at which rex reaches it or says that it does not, and
    says that the target (random's N=1000) cannot be judged instead of calling it missed."""
    done = subprocess.run(
        [sys.executable, "-m", "symground", "explore-rules", "--domains", "robot",
         "--random-sizes", "10,30", "--rex-sizes", "10,30", "--heldout", "40", "--runs", "1",
         "--jobs", "1", "--out", "er"], capture_output=True, text=True, cwd=tmp_path,
        timeout=120)
    assert done.returncode == 0, done.stderr
    assert "None" not in done.stdout
    summary = json.loads((tmp_path / "er" / "summary.json").read_text())
    lines = [line for line in done.stdout.splitlines() if "rex reaches" in line
             or "rex does not reach" in line]
    assert len(lines) == 2, done.stdout
    for metric, line in zip(("loglik", "distance"), lines, strict=True):
        target = summary["domains"]["robot"]["target"][metric]
        assert target["random_n"] == 30 and target["met"] is None
        assert f"random's N=30 {metric}" in line and "N=1000" in line
        assert "cannot be judged" in line and "missed" not in line
        rex = summary["domains"]["robot"]["rex"]
        means = {n: rex[str(n)][metric]["mean"] for n in (10, 30)}
        goal = summary["domains"]["robot"]["random"]["30"][metric]["mean"]
        better = [n for n, m in means.items() if (m >= goal if metric == "loglik" else m <= goal)]
        if better:
            assert target["rex_first_n"] == min(better) and f"at N={min(better)}" in line
        else:
            assert target["rex_first_n"] is None and "does not reach" in line


def test_the_plot_s_title_and_tick_labels_fit_without_overlapping(tmp_path, monkeypatch):
    """Catches the title cut off at the figure's edges (one domain's figure is narrower than
    the title), and the log axis's labels of 5x10^1, 6x10^1, ... 10^2 written over each
    other: every text of the saved figure lies within it, and no two tick labels of an axis
    overlap."""
    saved = saved_figures(monkeypatch)
    monkeypatch.chdir(tmp_path)
    assert main(["explore-rules", "--domains", "robot", "--random-sizes", "50,100",
                 "--rex-sizes", "50", "--heldout", "20", "--runs", "1", "--jobs", "1",
                 "--out", "er"]) == 0
    fig, = saved
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    fig.set_dpi(110)  # the figure drawn again as saved (the command closed it)
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    renderer = canvas.get_renderer()
    box = fig.bbox
    title = fig.get_suptitle() and fig._suptitle.get_window_extent(renderer)
    assert title and box.x0 <= title.x0 and title.x1 <= box.x1 and title.y1 <= box.y1
    for ax in fig.axes:
        for label in (ax.xaxis.label, ax.yaxis.label, ax.title):
            extent = label.get_window_extent(renderer)
            assert box.x0 <= extent.x0 and extent.x1 <= box.x1, label.get_text()
        for axis in (ax.xaxis, ax.yaxis):
            low, high = sorted(axis.get_view_interval())
            shown = [t.label1 for t in axis.get_major_ticks() + axis.get_minor_ticks()
                     if low <= t.get_loc() <= high and t.label1.get_visible()
                     and t.label1.get_text()]  # the labels drawn
            extents = [t.get_window_extent(renderer) for t in shown]
            for i, a in enumerate(extents):
                for b in extents[i + 1:]:
                    assert not a.overlaps(b), [t.get_text() for t in shown]
