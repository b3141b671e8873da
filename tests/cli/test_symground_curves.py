"""``python -m symground curves``, and ``python -m symground cleanup-curves`` over several
cleanup folders."""

import csv
import json
import subprocess
import sys

import matplotlib.figure
import numpy as np
import pytest

from symground.cli import main
from symground.results import mean_interval
from tests.figures import saved_figures
from tests.symground.experiments.cleanup.test_curves import _cleanup_folder


def test_curves_run_and_command(tmp_path, capsys):
    out = tmp_path / "c"
    argv = ["curves", "--symbol", "upright", "--runs", "2", "--queries", "4", "--test", "200",
            "--candidates", "80", "--references", "20", "--out", str(out), "--json"]
    assert main(argv) == 0
    summary = json.loads(capsys.readouterr().out)
    assert set(summary["strategies"]) == {"local", "global", "random"}
    rows = (out / "curves.csv").read_text().splitlines()
    assert len(rows) == 1 + 2 * 3 * 5
    assert (out / "curves.png").exists()
    assert main(argv) == 0  # resumes from the saved runs and samples


# two runs of oracle and passive, each with random's 100 primitives and rex's 60 or 80
RESULTS = {60: [(0, "oracle", "random", 14.0, -0.5), (1, "oracle", "random", 12.0, -0.7),
                (0, "passive", "random", 9.0, -0.9), (1, "passive", "random", 7.0, -1.1),
                (0, "oracle", "rex", 13.0, -0.4), (1, "oracle", "rex", 11.0, -0.6),
                (0, "passive", "rex", 8.0, -1.0), (1, "passive", "rex", 5.0, -1.2)],
           80: [(0, "oracle", "random", 14.0, -0.5), (1, "oracle", "random", 12.0, -0.7),
                (0, "passive", "random", 9.0, -0.9), (1, "passive", "random", 7.0, -1.1),
                (0, "oracle", "rex", 15.0, -0.3), (1, "oracle", "rex", 14.0, -0.35),
                (0, "passive", "rex", 10.0, -0.8), (1, "passive", "rex", 6.0, -0.9)]}


def _folders(tmp_path) -> list[str]:
    """Two cleanup folders, ``r60`` and ``r80`` (rex's budget), in ``tmp_path``."""
    for budget, results in RESULTS.items():
        _cleanup_folder(tmp_path / f"r{budget}", 0, results, rex_explore=budget)
    return ["r60", "r80"]


def _curves(tmp_path, *argv: str) -> subprocess.CompletedProcess:
    """``python -m symground cleanup-curves ARGV`` as a person runs it, in ``tmp_path``."""
    return subprocess.run([sys.executable, "-m", "symground", "cleanup-curves", *argv],
                          capture_output=True, text=True, cwd=tmp_path, timeout=120)


def test_cleanup_curves_print_and_write_what_they_drew(tmp_path):
    """Catches a command that prints only ``wrote curves.png`` (no table of what it drew) and
    writes no CSV beside the PNG, a table that counts random's 100 primitives, which both
    folders hold, twice (4 runs and a narrower interval), and a mean or interval other than
    the runs' (Student t, 95%)."""
    done = _curves(tmp_path, *_folders(tmp_path), "--out", "curves.png")
    assert done.returncode == 0, done.stderr
    assert "warning" not in done.stderr  # the folders agree in --runs and --grounding
    assert "wrote curves.png and curves.csv" in done.stdout
    with open(tmp_path / "curves.csv") as fh:
        table = {(r["series"], int(r["primitives"])): r for r in csv.DictReader(fh)}
    assert sorted(table) == [("oracle random", 100), ("oracle rex", 60), ("oracle rex", 80),
                             ("passive random", 100), ("passive rex", 60), ("passive rex", 80)]
    for (series, budget), row in table.items():
        grounding, exploration = series.split()
        mine = [r for b, results in RESULTS.items() for r in results
                if r[1:3] == (grounding, exploration) and (exploration == "random" or b == budget)]
        mine = list(dict.fromkeys(mine))  # random's runs: once although both folders hold them
        expected = mean_interval([r[3] for r in mine], bounds=(0.0, 3 * sum(
            0.95 ** t for t in range(10))))
        assert int(row["runs"]) == expected["n"] == 2
        assert [float(row[k]) for k in ("return", "return_low", "return_high")] == \
            pytest.approx([expected[k] for k in ("mean", "low", "high")])
        assert float(row["heldout_loglik"]) == pytest.approx(np.mean([r[4] for r in mine]))
    lines = done.stdout.splitlines()
    header = next(i for i, line in enumerate(lines) if "series" in line)
    assert "primitives" in lines[header] and "runs" in lines[header] and \
        "return" in lines[header]
    oracle_rex_60 = table[("oracle rex", 60)]
    printed = f"{float(oracle_rex_60['return']):.2f} [{float(oracle_rex_60['return_low']):.2f}"
    assert any(line.split()[:4] == ["oracle", "rex", "60", "2"] and printed in line
               for line in lines[header + 1:])


def _set_summary(folder, runs=None, grounding=None) -> None:
    """Another ``--runs`` or ``--grounding`` in a cleanup folder's summary."""
    path = folder / "summary.json"
    summary = json.loads(path.read_text())
    if runs is not None:
        summary["runs"] = runs
    if grounding is not None:
        summary["config"]["symbol"]["grounding"] = list(grounding)
    path.write_text(json.dumps(summary))


def test_folders_of_other_runs_or_groundings_are_merged_with_a_warning(tmp_path):
    """Catches folders of another ``--runs`` or other groundings merged in silence (a budget's
    point then stands on fewer runs, or a grounding lacks the points of the folders without
    it): a warning on standard error names each value and its folders, and the curves are
    still drawn (merging gives each point the runs its folders hold, which the table says)."""
    names = _folders(tmp_path)
    _cleanup_folder(tmp_path / "r40", 0, [(0, "oracle", "rex", 12.0, -0.6)], rex_explore=40)
    _set_summary(tmp_path / "r40", runs=1, grounding=["oracle"])
    done = _curves(tmp_path, *names, "r40", "--out", "curves.png")
    assert done.returncode == 0, done.stderr
    warnings = [line for line in done.stderr.splitlines() if line.startswith("warning:")]
    assert len(warnings) == 2, done.stderr
    runs, grounding = sorted(warnings, key=lambda w: "--grounding" in w)
    assert "--runs" in runs and "2 in r60, r80" in runs and "1 in r40" in runs
    assert "oracle,passive in r60, r80" in grounding and "oracle in r40" in grounding
    assert (tmp_path / "curves.png").is_file() and (tmp_path / "curves.csv").is_file()


def _series(ax) -> dict[str, dict]:
    """A panel's series by their label: the colour, marker and y extent of their error bars."""
    out = {}
    for c in ax.containers:
        if c.get_label() and not c.get_label().startswith("_"):
            bars = [y for seg in c.lines[2][0].get_segments() for _, y in seg] if \
                c.has_yerr else []
            out[c.get_label()] = {"colour": c.lines[0].get_color(),
                                  "marker": c.lines[0].get_marker(), "bars": bars}
    for line in ax.lines:
        if not line.get_label().startswith("_") and line.get_label() not in out:
            out[line.get_label()] = {"colour": line.get_color(), "marker": line.get_marker(),
                                     "bars": []}
    return out


def _drawn(tmp_path, monkeypatch) -> tuple[list[dict], set[str]]:
    """The panels of ``cleanup-curves r60 r80`` (return, log likelihood), each its series by
    label (see :func:`_series`), and the legends' texts."""
    saved = saved_figures(monkeypatch)
    monkeypatch.chdir(tmp_path)
    assert main(["cleanup-curves", *_folders(tmp_path), "--out", "curves.png"]) == 0
    fig, = saved
    legends = [*fig.legends, *(ax.get_legend() for ax in fig.axes if ax.get_legend())]
    named = {t.get_text() for legend in legends for t in legend.get_texts()}
    return [_series(ax) for ax in fig.axes if ax.lines or ax.containers], named


SERIES = {"oracle random", "oracle rex", "passive random", "passive rex"}


def test_each_series_has_its_own_colour_named_in_the_legend(tmp_path, monkeypatch):
    """Catches every grounding drawn in its exploration's colour (oracle's and passive's
    random curves alike), colours that differ between the panels, and a legend that does not
    name every series."""
    panels, named = _drawn(tmp_path, monkeypatch)
    assert named >= SERIES
    assert len(panels) == 2 and all(set(p) == SERIES for p in panels)
    colours = [{n: matplotlib.colors.to_hex(s["colour"]) for n, s in p.items()} for p in panels]
    assert colours[0] == colours[1] and len(set(colours[0].values())) == len(SERIES)


def test_a_series_at_one_budget_is_a_marker_with_its_interval(tmp_path, monkeypatch):
    """Catches a series measured at one budget (random's 100 primitives) drawn as a
    zero-width band without a marker, instead of a marker with its 95% interval's error
    bar."""
    panels, _ = _drawn(tmp_path, monkeypatch)
    returns = [r[3] for r in RESULTS[60] if r[1:3] == ("oracle", "random")]
    interval = mean_interval(returns, bounds=(0.0, 3 * sum(0.95 ** t for t in range(10))))
    single = panels[0]["oracle random"]
    assert single["marker"] not in (None, "", "None", " ")
    assert single["bars"], "no error bar"
    assert min(single["bars"]) == pytest.approx(interval["low"])
    assert max(single["bars"]) == pytest.approx(interval["high"])


def test_a_runs_table_that_is_not_the_cleanups_is_named_with_its_line(tmp_path):
    """Catches a runs.csv edited by hand or cut short ending in a KeyError, ValueError or
    UnicodeDecodeError traceback instead of the file, the line and what was expected."""
    folders = _folders(tmp_path)
    table = tmp_path / "r60" / "runs.csv"
    good = table.read_text()
    lines = good.splitlines()
    header = lines[0].split(",")
    broken = lines[:2] + [",".join("x" if h == "return_state" else v
                                   for h, v in zip(header, lines[2].split(","), strict=True))]
    cases = (("\n".join(broken) + "\n", "r60/runs.csv:3:1: error: expected a run number"),
             (good.replace("heldout_loglik", "loglik"), "no column 'heldout_loglik'"),
             (None, "r60/runs.csv"))
    for text, words in cases:
        if text is None:
            table.write_bytes(b"\x89PNG\r\n\x1a\n" + bytes(range(256)))
        else:
            table.write_text(text)
        done = _curves(tmp_path, *folders, "--out", "curves.png")
        assert done.returncode == 1 and words in done.stderr, done.stderr
        assert "Traceback" not in done.stderr
