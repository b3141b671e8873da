"""The cleanup's curves over several output folders: a run that two folders hold counts once."""

import csv
import json

import pytest

from cliargs.settings import replaced, to_dict
from symground.experiments.cleanup import CleanupConfig
from symground.experiments.cleanup.curves import cleanup_curve_rows


def _cleanup_folder(path, seed, results, explore=100, rex_explore=None, alpha=2.0,
                    rex_alpha=0.5):
    """A minimal ``symground cleanup`` output folder: summary.json and runs.csv, one row per
    (run, condition, exploration, return, held-out log likelihood)."""
    path.mkdir()
    config = to_dict(replaced(CleanupConfig(), {
        "experience.explore": explore, "experience.rex_explore": rex_explore,
        "experience.exploration": ("random", "rex"), "symbol.grounding": ("oracle", "passive"),
        "objects": 3, "steps": 10, "learner.alpha": alpha, "experience.rex_alpha": rex_alpha}))
    (path / "summary.json").write_text(json.dumps({"config": config, "runs": 2,
                                                   "seed": seed}))
    with open(path / "runs.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["run", "condition", "exploration", "return_state", "heldout_loglik"])
        for run, condition, kind, ret, loglik in results:
            w.writerow([run, condition if kind == "random" else f"{condition} {kind}", kind,
                        ret, loglik])
    return path


def test_cleanup_curves_count_a_run_two_folders_hold_once(tmp_path):
    """Random's 100 primitives beside rex's 60 and beside rex's 80 are the same runs: the
    curve at 100 holds each once (a mutant appending every folder's rows counts them twice
    and narrows the band), and so are rex's 60 beside random's 100 and beside random's 60
    (a mutant keying on ``--explore``). Another seed, setting or condition is other runs (a
    mutant leaving the seed, alpha or the condition out of the key merges them), and REX's
    own settings are other runs for rex only; the same run
    with a different return or log likelihood is an error naming both folders, not a silent
    mix (a mutant comparing the return only), while NaN log likelihoods compare equal."""
    nan = float("nan")
    a = _cleanup_folder(tmp_path / "r60", 0, [
        (0, "oracle", "random", 14.0, -0.5), (1, "oracle", "random", 12.0, nan),
        (0, "passive", "random", 14.0, -0.5), (0, "oracle", "rex", 13.0, -0.4)],
        rex_explore=60)
    b = _cleanup_folder(tmp_path / "r80", 0, [
        (0, "oracle", "random", 14.0, -0.5), (1, "oracle", "random", 12.0, nan),
        (0, "oracle", "rex", 15.0, -0.3)], rex_explore=80)
    c = _cleanup_folder(tmp_path / "e60", 0, [(0, "oracle", "rex", 13.0, -0.4)], explore=60)
    rows = cleanup_curve_rows([a, b, c])
    assert sorted((r["strategy"], r["query"], r["run"]) for r in rows) == [
        ("oracle random", 100, 0), ("oracle random", 100, 1), ("oracle rex", 60, 0),
        ("oracle rex", 80, 0), ("passive random", 100, 0)]
    d = _cleanup_folder(tmp_path / "seed1", 1, [(0, "oracle", "random", 14.0, -0.5)],
                        rex_explore=60)
    e = _cleanup_folder(tmp_path / "alpha1", 0, [(0, "oracle", "random", 12.0, -0.5)],
                        rex_explore=60, alpha=1.0)
    assert len(cleanup_curve_rows([a, d, e])) == len(
        cleanup_curve_rows([a])) + 2
    # rex's own penalty makes rex's runs other runs, not random's (a mutant keying random's
    # runs on REX's settings counts them twice; one ignoring them for rex merges rex's)
    g = _cleanup_folder(tmp_path / "rex1", 0, [(0, "oracle", "random", 14.0, -0.5),
                                               (0, "oracle", "rex", 12.5, -0.6)],
                        rex_explore=60, rex_alpha=1.0)
    assert sorted((r["strategy"], r["return_state"]) for r in
                  cleanup_curve_rows([a, g]) if r["run"] == 0) == [
        ("oracle random", 14.0), ("oracle rex", 12.5), ("oracle rex", 13.0),
        ("passive random", 14.0)]
    for name, (ret, loglik) in {"return": (13.5, -0.5), "loglik": (14.0, -0.6)}.items():
        f = _cleanup_folder(tmp_path / name, 0, [(0, "oracle", "random", ret, loglik)],
                            rex_explore=80)
        with pytest.raises(ValueError, match=f"r60.*{name}.*run 0 of 'oracle random'"):
            cleanup_curve_rows([a, f])


def test_folders_the_curves_cannot_read_are_refused_naming_them(tmp_path):
    """Catches a folder that planned from the probabilities only ending in a KeyError for
    'return_state', and a summary that is no JSON ending in a traceback."""
    from cliargs import ConfigError, FileError

    folder = _cleanup_folder(tmp_path / "probabilities", 0, [(0, "oracle", "random", 1, -1)])
    summary = json.loads((folder / "summary.json").read_text())
    summary["config"]["start"] = ["probabilities"]
    (folder / "summary.json").write_text(json.dumps(summary))
    with pytest.raises(ConfigError, match="planned from probabilities only.*--start state"):
        cleanup_curve_rows([folder])
    broken = _cleanup_folder(tmp_path / "broken", 0, [])
    (broken / "summary.json").write_text('{"config": ')
    with pytest.raises(FileError, match="summary.json:1:12: error: not JSON"):
        cleanup_curve_rows([broken])
