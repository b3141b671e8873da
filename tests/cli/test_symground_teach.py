"""``python -m symground teach`` in the terminal (answers saved, a session resumed), and the
flags of ``--web``."""

import contextlib
import json
import socket
import subprocess
import sys

from symground.cli import main
from symground.grounding import GroundedSymbol


def test_web_flags_need_web_and_a_busy_port_is_refused(tmp_path, pool, capsys):
    """Catches --port or --no-browser silently ignored without --web (the terminal teacher
    would start), and a port in use answered with a traceback."""
    base = ["teach", "--symbol", "on", "--session", str(tmp_path / "s"), "--pool", pool]
    for flags in (["--port", "9000"], ["--no-browser"], ["--host", "0.0.0.0"]):
        assert main(base + flags) == 2
        assert f"{flags[0]} is for --web" in capsys.readouterr().err
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen()
        port = busy.getsockname()[1]
        assert main(base + ["--web", "--no-browser", "--port", str(port)]) == 2
    err = capsys.readouterr().err
    assert f"--port {port}: in use on 127.0.0.1" in err and "Traceback" not in err


def test_a_host_it_cannot_listen_on_is_named_before_the_session_is_touched(tmp_path, capsys):
    """Catches a bad --host blamed on the port ("choose another --port"), and a refusal that
    comes after the session was opened (it printed "11 answers saved" first)."""
    session = tmp_path / "s"
    for host, words in (("999.1.1.1", "no such address or host name"),
                        ("192.0.2.1", "not an address of this machine")):
        assert main(["teach", "--symbol", "on", "--session", str(session), "--web",
                     "--no-browser", "--host", host, "--port", "0"]) == 2
        out, err = capsys.readouterr()
        assert f"--host {host}: {words}" in err and "--port" not in err, err
        assert out == "" and not session.exists()


def test_a_kept_token_is_checked(tmp_path, capsys, monkeypatch):
    """Catches a token taken as given however short or strange (a guessable or unquotable
    page address), from the option or the environment."""
    base = ["teach", "--symbol", "on", "--session", str(tmp_path / "s"), "--web",
            "--no-browser", "--port", "0"]
    assert main(base + ["--token", "short"]) == 2
    assert "--token: expected 16 to 256 letters" in capsys.readouterr().err
    monkeypatch.setenv("SYMGROUND_TOKEN", "has spaces in it, sixteen+")
    assert main(base) == 2
    assert "$SYMGROUND_TOKEN: expected 16 to 256" in capsys.readouterr().err
    assert not (tmp_path / "s").exists()


def test_help_names_the_default_strategy_and_the_objects_inside_uses(capsys):
    """Catches help that says "default 2" objects where an inside session samples the
    cleanup's 3, and a default strategy other than the global criterion, which the
    measurements favour at every budget."""
    from worlds.cleanup import CleanupParams

    with contextlib.suppress(SystemExit):  # argparse's exit, or main's status after it
        main(["teach", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert f"default: {CleanupParams().objects} for inside" in text
    assert "(default: global)" in text


def test_teach_session_saves_answers_and_resumes(tmp_path):
    session = tmp_path / "s"
    cmd = [sys.executable, "-m", "symground", "teach", "--symbol", "on", "--session",
           str(session), "--queries", "2", "--objects", "2"]
    first = subprocess.run(cmd, input="y\nn\n", capture_output=True, text=True, timeout=120)
    assert first.returncode == 0, first.stderr
    assert "Is on(" in first.stdout and "question_" in first.stdout
    second = subprocess.run(cmd, input="s\ny\n", capture_output=True, text=True, timeout=120)
    assert second.returncode == 0
    answers = [json.loads(l) for l in (session / "answers.jsonl").read_text().splitlines()]
    assert [a["answer"] for a in answers] == [True, False, None, True]  # None: skipped
    assert len({(a["scene"], tuple(a["grounding"])) for a in answers}) == 4  # never asked twice
    symbol = GroundedSymbol.load(session / "symbol.json")
    assert symbol.n_examples == 3
    wrong = subprocess.run([*cmd[:5], "close", *cmd[6:]], input="", capture_output=True,
                           text=True, timeout=60)
    assert wrong.returncode == 2 and "teaching 'on'" in wrong.stderr
