"""``python -m worlds sample``, ``label`` and ``render``."""

import json

from worlds.cli import main


def test_cli_sample_label_render(tmp_path, capsys):
    pool, stats = tmp_path / "pool.jsonl", tmp_path / "stats.json"
    assert main(["sample", "--objects", "3", "--count", "6", "--seed", "2", "--out", str(pool),
                 "--stats-json", str(stats), "--jobs", "2"]) == 0
    data = json.loads(stats.read_text())
    for key in ("proposals", "accepted", "rejected_penetration", "rejected_motion",
                "physics_steps", "seconds", "positive_rates"):
        assert key in data
    assert len(pool.read_text().splitlines()) == 6
    capsys.readouterr()
    assert main(["label", str(pool), "--predicate", "upright", "--json"]) == 0
    labels = json.loads(capsys.readouterr().out)
    assert len(labels) == 6 and all(r["groundings"] == 3 for r in labels)
    png = tmp_path / "s.png"
    assert main(["render", str(pool), "--index", "5", "--out", str(png)]) == 0
    assert png.read_bytes()[:4] == b"\x89PNG"
    assert main(["render", str(pool), "--index", "6", "--out", str(png)]) == 2
    assert "out of range" in capsys.readouterr().err
    bad = tmp_path / "bad.jsonl"
    bad.write_text(pool.read_text().splitlines()[0] + "\n{oops\n")
    assert main(["label", str(bad), "--predicate", "on"]) == 1  # a file with an error
    err = capsys.readouterr().err  # the toolkit's one prefix order: FILE:LINE:COL: error:
    assert err.startswith(f"{bad}:2:2: error: not JSON")
