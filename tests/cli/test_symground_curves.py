"""``python -m symground curves``."""

import json

from symground.cli import main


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
