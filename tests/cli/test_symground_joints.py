"""``python -m symground joints dependency`` and ``joints existence``."""

import json

from symground.cli import main


def test_existence_command(tmp_path, capsys):
    out = tmp_path / "ex"
    assert main(["joints", "existence", "--world", "sim", "--runs", "1", "--actions", "3",
                 "--strategies", "change,random", "--out", str(out), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert set(summary["strategies"]) == {"change", "random"}
    for name in ("results.csv", "existence.png", "belief.png", "summary.json"):
        assert (out / name).exists()


def test_joints_command_small_run(tmp_path, capsys):
    out = tmp_path / "j"
    argv = ["joints", "dependency", "--envs", "2", "--actions", "8", "--candidates", "20",
            "--strategies", "maxce,random", "--cpd", "both", "--out", str(out), "--json"]
    assert main(argv) == 0
    summary = json.loads(capsys.readouterr().out)
    assert set(summary["strategies"]) == {"maxce+cpd", "maxce", "random+cpd", "random"}
    for f in ("results.csv", "dependency.png", "graph.png", "summary.json"):
        assert (out / f).exists()
    assert main(argv) == 0  # resumes
