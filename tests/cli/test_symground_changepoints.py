"""``python -m symground changepoints``."""

import json

import numpy as np

from symground.cli import main


def test_changepoints_command(tmp_path, capsys):
    rng = np.random.default_rng(0)
    x = np.concatenate([rng.normal(0, 1, 30), rng.normal(5, 1, 30)])
    path = tmp_path / "s.csv"
    path.write_text("force\n" + "\n".join(map(str, x)))
    assert main(["changepoints", str(path), "--json"]) == 0
    cp = json.loads(capsys.readouterr().out)["cp_prob"]
    assert len(cp) == 59 and int(np.argmax(cp)) == 29
    png = tmp_path / "plots" / "signal.png"
    assert main(["changepoints", str(path), "--segments", "--json", "--plot", str(png)]) == 0
    assert json.loads(capsys.readouterr().out)["segments"] == [[0, 30], [30, 60]]
    assert png.read_bytes()[:4] == b"\x89PNG"
    assert main(["changepoints", str(path), "--segments"]) == 0
    text = capsys.readouterr().out
    assert text.startswith("# i\tP(a change between point i and point i + 1)")
    assert "[0, 30), [30, 60)" in text
    assert main(["changepoints", str(path), "--likelihood", "bayescd", "--prior-p", "0.25"]) == 2
    assert "improper" in capsys.readouterr().err
    path.write_text("1\n2\nx\n")
    assert main(["changepoints", str(path)]) == 1  # a file's contents: exit 1, at line:col
    assert "s.csv:3:1: error: 'x' is not a number" in capsys.readouterr().err
