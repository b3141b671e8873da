"""``python -m symground teach`` in the terminal (answers saved, a session resumed), and the
flags of ``--web``."""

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
    assert f"--port {port}: cannot listen there" in err and "Traceback" not in err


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
