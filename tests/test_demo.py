"""The README's main job: every stage end to end on the small default."""

from symground.cli import main


def test_demo_runs_every_stage(tmp_path, capsys):
    assert main(["demo", "--out", str(tmp_path), "--json"]) == 0
    import json
    result = json.loads(capsys.readouterr().out)
    assert result["scenes"]["count"] == 50
    assert result["symbol"]["rate"] > 0.8
    assert result["rules"]["loglik"] > result["rules"]["loglik_true"] - 3
    assert result["planning"]["success_rate"] >= 0.6
    for name in ("scene.png", "on.json", "learned.nid"):
        assert (tmp_path / name).exists()
