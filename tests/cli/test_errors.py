"""Every verb of every command line refuses bad values clearly: a non-zero exit, no Python
traceback, and a message that names the flag, the file or the file position. New verbs join the
table. Each row would catch a command that crashes on, or silently accepts, that value. Beside
the table, what every verb does with the files it is given and writes (byte-order marks, new
folders, libPRADA's symbols, refused experiments that leave nothing behind)."""

from pathlib import Path

import pytest

import runner
from nidrules.cli import main as nidrules_main
from nidrules.examples import example_path
from prada.cli import main as prada_main
from symground.cli import main as symground_main
from worlds.cli import main as worlds_main

ROBOT = str(example_path("robot.nid"))
STATE = str(example_path("robot_state.nid"))
SLIPPERY = str(example_path("slippery.nid"))
MAINS = {"nidrules": nidrules_main, "prada": prada_main, "worlds": worlds_main,
         "symground": symground_main}


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("inputs")
    assert nidrules_main(["sample-data", ROBOT, "--state", STATE, "--steps", "5",
                          "-o", str(d / "data.nid")]) == 0
    assert worlds_main(["sample", "--objects", "2", "--count", "2", "--out",
                        str(d / "pool.jsonl")]) == 0
    (d / "empty.csv").write_text("")
    (d / "nan.csv").write_text("1.0\nnan\n2.0\n")
    (d / "folder").mkdir()
    (d / "picture.png").write_bytes(b"\x89PNG\r\n\x1a\n" + bytes(range(256)))
    (d / "zeros.bin").write_bytes(b"\x00" * 64)
    (d / "latin1.nid").write_bytes(b"objects: a\nstate: caf\xe9(a)\n")
    (d / "bom.nid").write_bytes(b"\xef\xbb\xbf" + Path(STATE).read_bytes())
    (d / "bom_bad.nid").write_bytes(b"\xef\xbb\xbfobjects: a\nstate: on(a\n")
    (d / "bom.csv").write_bytes(b"\xef\xbb\xbf1.0\n2.0\n3.0\n")
    (d / "json.json").write_text('{\n  "table": {}\n}\n')
    (d / "list.json").write_text("[1, 2]\n")
    (d / "never.nid").write_text("goal: on(a, b),\n      not on(a, b)\n")
    assert nidrules_main(["convert", "--from", "nid", "--to", "libprada", ROBOT, "-o",
                          str(d / "rules.dat"), "--symbols-out", str(d / "symbols.dat")]) == 0
    return d


LONG = "x" * 300  # a file name longer than any file system takes


PLAN = ["--rules", ROBOT, "--state", STATE]
SAMPLE = ["sample-data", ROBOT, "--state", STATE, "-o", "{d}/out.nid"]
CASES = [
    # nidrules
    ("nidrules", ["check", "/no/such.nid"], "/no/such.nid: no such file"),
    ("nidrules", ["fmt", "/no/such.nid"], "no such file"),
    ("nidrules", ["fmt", ROBOT, STATE], "several files: give --check or --write"),
    ("nidrules", ["fmt", "--check", "--write", ROBOT], "not allowed with argument"),
    ("nidrules", ["convert", "--from", "nid", "--to", "libprada", "/no/such.nid", "-o", "x"],
     "no such file"),
    ("nidrules", ["convert", "--from", "nid", "--to", "libprada", ROBOT, "-o", "{d}/folder"],
     "is a folder"),
    ("nidrules", ["convert", "--from", "ppddl", "--to", "libprada", ROBOT, "-o", "x"],
     "--from ppddl writes our language: give --to nid"),
    ("nidrules", ["convert", "--from", "libprada", "--to", "ppddl", ROBOT, "-o", "{d}/p"],
     "give --from nid"),
    ("nidrules", ["convert", "--from", "nid", "--to", "ppddl", ROBOT, "-o", "{d}/data.nid"],
     "data.nid: is a file, expected a folder"),
    ("nidrules", ["convert", "--from", "nid", "--to", "ppddl", ROBOT, "--goal", STATE, "-o",
                  "{d}/p"], "--goal needs --state"),
    ("nidrules", ["convert", "--from", "nid", "--to", "libprada", ROBOT, STATE, "-o", "x"],
     "a second file (PROBLEM) is read only with --from ppddl"),
    ("nidrules", ["convert", "--from", "nid", "--to", "nid", ROBOT, "--goal", STATE, "-o", "x"],
     "--goal is for --to ppddl"),
    ("nidrules", ["convert", "--from", "pddl", "--to", "nid", ROBOT, "-o", "x"],
     "argument --from: invalid choice"),
    ("nidrules", SAMPLE + ["--steps", "0"], "argument --steps"),
    ("nidrules", SAMPLE + ["--steps", "-3"], "argument --steps"),
    ("nidrules", SAMPLE + ["--steps", "5", "--seed", "-1"], "argument --seed"),
    ("nidrules", SAMPLE + ["--steps", "5", "--episodes", "0"], "argument --episodes"),
    ("nidrules", ["learn", "{d}/data.nid", "-o", "{d}/l.nid", "--pmin", "2"], "argument --pmin"),
    ("nidrules", ["learn", "{d}/data.nid", "-o", "{d}/l.nid", "--pmin", "nan"],
     "argument --pmin"),
    ("nidrules", ["learn", "{d}/data.nid", "-o", "{d}/l.nid", "--alpha", "-1"],
     "argument --alpha"),
    ("nidrules", ["learn", "{d}/data.nid", "-o", "{d}/l.nid", "--pmin-d", "0.1"],
     "unrecognized arguments: --pmin-d"),  # no abbreviated flags
    ("nidrules", ["score", ROBOT, "{d}/data.nid", "--pmin-default", "0"],
     "argument --pmin-default"),
    ("nidrules", ["evaluate", "--jobs", "0", "--out", "{d}/ev"], "argument --jobs"),
    ("nidrules", ["evaluate", "--sizes", "10,-5", "--out", "{d}/ev"], "argument --sizes"),
    ("nidrules", ["evaluate", "--test", "-3", "--out", "{d}/ev"], "argument --test"),
    ("nidrules", ["evaluate", "--domains", "chess", "--out", "{d}/ev"],
     "argument --domains: 'chess' is neither a built-in domain"),
    ("nidrules", ["evaluate", "--domains", f"{ROBOT}:/no/s.nid", "--out", "{d}/ev"],
     "/no/s.nid: no such file"),
    ("nidrules", ["evaluate", "--domains", ",", "--out", "{d}/ev"], "argument --domains"),
    ("nidrules", ["evaluate", "--seeds", "0", "--out", "{d}/ev"], "argument --seeds"),
    ("nidrules", ["evaluate", "--seeds-at", "3000=0", "--out", "{d}/ev"],
     "argument --seeds-at: expected N=K (whole numbers of at least 1), got '3000=0'"),
    ("nidrules", ["evaluate", "--sizes", "25", "--seeds-at", "77=2", "--out", "{d}/ev"],
     "--seeds-at: 77 is not one of --sizes (25)"),
    ("nidrules", ["evaluate", "--criterion", "best", "--out", "{d}/ev"],
     "argument --criterion: invalid choice"),
    ("nidrules", ["learn", "{d}/data.nid", "-o", "{d}/l.nid", "--criterion", "ml"],
     "argument --criterion: invalid choice"),
    ("nidrules", ["score", ROBOT, "{d}/data.nid", "--criterion", ""], "argument --criterion"),
    ("nidrules", ["demo", "--steps", "-3"], "argument --steps"),
    ("nidrules", ["outcomes", ROBOT, "--state", STATE, "--action", "fly(a)"], "fly"),
    # prada
    ("prada", ["plan", *PLAN, "--goal", ""], "the goal is empty"),
    ("prada", ["plan", *PLAN, "--goal", "missing_goal.nid"], "missing_goal.nid: no such file"),
    ("prada", ["plan", *PLAN, "--goal", "on(c, a)", "--discount", "1.5"], "argument --discount"),
    ("prada", ["plan", *PLAN, "--goal", "on(c, a)", "--discount", "-1"], "argument --discount"),
    ("prada", ["plan", *PLAN, "--goal", "on(c, a)", "--horizon", "0"], "argument --horizon"),
    ("prada", ["plan", *PLAN, "--goal", "on(c, a)", "--seed", "-1"], "argument --seed"),
    ("prada", ["plan", "--rules", "/no/r.nid", "--state", STATE, "--goal", "on(c, a)"],
     "no such file"),
    ("prada", ["plan", *PLAN, "--goal", "on(c, zz)"], "zz"),
    ("prada", ["run", *PLAN, "--goal", "on(c, a)", "--episodes", "0"], "argument --episodes"),
    ("prada", ["run", *PLAN, "--goal", "on(c, a)", "--episodes", "-1"], "argument --episodes"),
    ("prada", ["run", *PLAN, "--goal", "on(c, a)", "--max-steps", "0"], "argument --max-steps"),
    ("prada", ["plan", *PLAN, "--goal", "on(c, a)", "--noise-softener", "1.5"],
     "argument --noise-softener"),
    ("prada", ["plan", *PLAN, "--goal", "on(c, a)", "--threshold", "-0.1"],
     "argument --threshold"),
    ("prada", ["plan", *PLAN, "--goal", "maximize: on(c, a)"], "on is declared as a predicate"),
    ("nidrules", ["outcomes", ROBOT, "--state", STATE, "--action", "grab(zz)"],
     "<action>:1:6: error: unknown object zz"),
    ("prada", ["run", *PLAN, "--goal", "on(c, a)", "--world-rules", SLIPPERY],
     "the world's rules do not know"),
    # worlds
    ("worlds", ["render", "{d}/pool.jsonl", "--out", "{d}/x.png", "--width", "-10"],
     "argument --width"),
    ("worlds", ["render", "{d}/pool.jsonl", "--out", "{d}/x.png", "--width", "0"],
     "argument --width"),
    ("worlds", ["render", "{d}/pool.jsonl", "--out", "{d}/folder"], "is a folder"),
    ("worlds", ["render", "{d}/pool.jsonl", "--out", "{d}/x.png", "--index", "7"],
     "out of range"),
    ("worlds", ["sample", "--objects", "1", "--count", "1", "--out", "{d}/p.jsonl", "--seed",
                "-1"], "argument --seed"),
    ("worlds", ["sample", "--objects", "1", "--count", "1", "--out", "{d}/p.jsonl", "--trays",
                "-1"], "argument --trays"),
    ("worlds", ["sample", "--objects", "1", "--count", "1", "--out", "{d}/p.jsonl", "--table",
                "0", "0"], "argument --table"),
    ("worlds", ["sample", "--objects", "1", "--count", "1", "--out", "{d}/p.jsonl",
                "--max-proposals", "0"], "argument --max-proposals"),
    ("worlds", ["sample", "--objects", "1", "--count", "0", "--out", "{d}/p.jsonl"],
     "argument --count"),
    ("worlds", ["sample", "--objects", "1", "--count", "1", "--out", "{d}/p.jsonl", "--stat",
                "x.json"], "unrecognized arguments: --stat"),
    ("worlds", ["label", "/no/pool.jsonl", "--predicate", "on"], "no such file"),
    # symground
    ("symground", ["maxce", "--pool", "0", "--out", "{d}/m"], "argument --pool"),
    ("symground", ["maxce", "--noise", "-1", "--out", "{d}/m"], "argument --noise"),
    ("symground", ["maxce", "--runs", "0", "--out", "{d}/m"], "argument --runs"),
    ("symground", ["maxce", "--alpha", "2", "--out", "{d}/m"], "argument --alpha"),
    ("symground", ["maxce", "--strategies", "maxce,best", "--out", "{d}/m"],
     "unknown strategies best"),
    ("symground", ["maxce", "--out", "{d}/pool.jsonl"], "is a file, expected a folder"),
    ("symground", ["curves", "--symbol", "left", "--out", "{d}/c"], "argument --symbol"),
    ("symground", ["curves", "--symbol", "on", "--queries", "0", "--out", "{d}/c"],
     "argument --queries"),
    ("symground", ["changepoints", "{d}/empty.csv"], "empty.csv: error: a signal needs at least 2"),
    ("symground", ["changepoints", "{d}/nan.csv"],
     "nan.csv:2:1: error: 'nan' is not a finite number"),
    ("symground", ["changepoints", "/no/signal.csv"], "no such file"),
    ("symground", ["changepoints", "{d}/nan.csv", "--prior-p", "1"], "argument --prior-p"),
    ("symground", ["joints", "dependency", "--envs", "0", "--out", "{d}/j"], "argument --envs"),
    ("symground", ["joints", "dependency", "--actions", "0", "--out", "{d}/j"],
     "argument --actions"),
    ("symground", ["joints", "existence", "--noise", "2", "--out", "{d}/e"], "argument --noise"),
    ("symground", ["joints", "existence", "--actions", "0", "--out", "{d}/e"],
     "argument --actions"),
    ("symground", ["joints", "existence", "--world", "mars", "--out", "{d}/e"],
     "argument --world"),
    ("symground", ["joints", "existence", "--strategies", "greedy", "--out", "{d}/e"],
     "unknown strategies greedy"),
    ("symground", ["teach", "--symbol", "on", "--pool", "/no/pool.jsonl", "--session",
                   "{d}/teach"], "no such file"),
    ("symground", ["teach", "--symbol", "on", "--queries", "0", "--session", "{d}/teach"],
     "argument --queries"),
    ("symground", ["cleanup", "--grounding", "psychic", "--out", "{d}/cl"],
     "unknown groundings psychic"),
    ("symground", ["cleanup", "--questions", "0", "--out", "{d}/cl"], "argument --questions"),
    ("symground", ["cleanup", "--questions", "five", "--out", "{d}/cl"],
     "argument --questions"),
    ("symground", ["cleanup", "--objects", "9", "--out", "{d}/cl"], "argument --objects"),
    ("symground", ["cleanup", "--explore", "0", "--out", "{d}/cl"], "argument --explore"),
    ("symground", ["cleanup", "--start", "dream", "--out", "{d}/cl"], "unknown starts dream"),
]


# (package, argv, exit status, message): the README's contract, 1 for a file's contents
# (FILE:LINE:COL), 2 for a value that cannot be used (the flag named)
STATUS_CASES = [
    # file names the system refuses: too long, in /proc, a folder given as a file
    ("nidrules", ["check", LONG + ".nid"], 2, "File name too long"),
    ("nidrules", ["fmt", "--check", LONG], 2, "File name too long"),
    ("nidrules", ["sample-data", ROBOT, "--state", STATE, "--steps", "2", "-o",
                  "{d}/" + LONG], 2, "argument -o/--output"),
    ("nidrules", ["sample-data", ROBOT, "--state", STATE, "--steps", "2", "-o",
                  "/proc/self/x.nid"], 2, "argument -o/--output: /proc/self/x.nid: cannot be"),
    ("nidrules", ["check", "{d}/folder"], 2, "folder: is a folder, expected a file"),
    ("prada", ["plan", "--rules", LONG, "--state", STATE, "--goal", "on(c, a)"], 2,
     "argument --rules"),
    ("prada", ["plan", *PLAN, "--goal", LONG], 1, "<goal>"),  # an inline goal, not a file
    ("worlds", ["label", LONG, "--predicate", "on"], 2, "File name too long"),
    ("worlds", ["label", "{d}/folder", "--predicate", "on"], 2, "is a folder, expected a file"),
    ("worlds", ["render", "{d}/pool.jsonl", "--out", "{d}/" + LONG + ".png"], 2,
     "argument --out"),
    ("worlds", ["sample", "--objects", "1", "--count", "1", "--out", "/proc/self/x.jsonl"], 2,
     "argument --out: /proc/self/x.jsonl: cannot be written"),
    ("worlds", ["sample", "--objects", "1", "--count", "1", "--out", "{d}/p.jsonl",
                "--stats-json", "/proc/self/s.json"], 2, "argument --stats-json"),
    ("worlds", ["sample", "--objects", "1", "--count", "1", "--out", "{d}/" + LONG], 2,
     "argument --out"),
    ("symground", ["changepoints", LONG], 2, "File name too long"),
    ("symground", ["changepoints", "{d}/folder"], 2, "is a folder, expected a file"),
    ("symground", ["changepoints", "{d}/nan.csv", "--plot", "/proc/self/p.png"], 2,
     "argument --plot"),
    ("symground", ["maxce", "--out", "{d}/" + LONG], 2, "argument --out"),
    ("symground", ["maxce", "--out", "/proc/self/m"], 2, "argument --out: /proc/self/m: cannot"),
    ("symground", ["cleanup", "--out", "/proc/m"], 2, "argument --out"),
    ("symground", ["teach", "--symbol", "on", "--pool", LONG], 2, "argument --pool"),
    # values the check let through
    ("worlds", ["sample", "--objects", "0", "--count", "1", "--out", "{d}/p.jsonl"], 2,
     "argument --objects: expected a whole number of at least 1"),
    ("worlds", ["render", "{d}/pool.jsonl", "--out", "{d}/r8.txt"], 2,
     "argument --out: expected a PNG file name ending in .png, got"),
    ("worlds", ["render", "{d}/pool.jsonl", "--out", "{d}/noext"], 2, "ending in .png"),
    ("symground", ["changepoints", "{d}/nan.csv", "--plot", "{d}/noext"], 2,
     "argument --plot: expected a PNG file name"),
    ("symground", ["curves", "--symbol", "on", "--full", "--runs", "3", "--out", "{d}/c"], 2,
     "argument --runs: not allowed with argument --full"),
    ("symground", ["maxce", "--scheduler", "tcp://127.0.0.1:1", "--out", "{d}/m"], 2,
     "--scheduler is for --backend dask, not --backend loky"),
    ("symground", ["cleanup", "--backend", "loky", "--scheduler", "local", "--out", "{d}/cl"],
     2, "--scheduler is for --backend dask"),
    ("symground", ["joints", "dependency", "--backend", "ray", "--scheduler", "local", "--out",
                   "{d}/j"], 2, "--scheduler is for --backend dask, not --backend ray"),
    ("symground", ["teach", "--symbol", "", "--session", "{d}/t"], 2, "argument --symbol"),
    ("symground", ["teach", "--symbol", "in side!", "--session", "{d}/t"], 2,
     "argument --symbol: expected a name of letters"),
    ("symground", ["teach", "--symbol", "../up", "--session", "{d}/t"], 2, "argument --symbol"),
    ("prada", ["plan", *PLAN, "--goal", "sum:"], 1, "the goal is empty"),
    ("prada", ["plan", *PLAN, "--goal", "any:  "], 1, "the goal is empty"),
    ("prada", ["plan", *PLAN, "--goal", "on(c, c)"], 1,
     "<goal>:1:1: error: on(c, c) names c twice"),
    ("prada", ["plan", *PLAN, "--goal", "on(a, b), not on(a, b)"], 1,
     "not on(a, b) contradicts on(a, b)"),
    ("prada", ["plan", *PLAN, "--goal", "on(a, b), ¬on(a, b)"], 1, "can never hold"),
    ("prada", ["run", *PLAN, "--goal", "{d}/never.nid"], 1,
     "never.nid:2:7: error: not on(a, b) contradicts on(a, b) (line 1)"),
    ("prada", ["plan", *PLAN, "--goal", "on(c, a)", "--horizon", "100000"], 2,
     "argument --horizon: expected a whole number in [1, 50]"),
    ("prada", ["run", *PLAN, "--goal", "on(c, a)", "--horizon", "51"], 2, "argument --horizon"),
    ("symground", ["cleanup", "--horizon", "100000", "--out", "{d}/cl"], 2,
     "argument --horizon"),
    ("prada", ["plan", *PLAN, "--goal", "on(c, a)", "--samples", "10000000"], 2,
     "argument --samples: expected a whole number in [1, 100000]"),
    ("symground", ["cleanup", "--samples", "10000000", "--out", "{d}/cl"], 2,
     "argument --samples"),
    ("symground", ["cleanup", "--exploration", "random,rex", "--rex-explore", "10", "--scenes",
                   "5", "--out", "{d}/cl"], 2,
     "--scenes 5 is more than the 2 episodes of stage 2 (--rex-explore 10 / --episode 5)"),
    ("symground", ["cleanup", "--exploration", "random,greedy", "--out", "{d}/cl"], 2,
     "unknown explorations greedy"),
    ("symground", ["curves", "--symbol", "on", "--candidates", "1", "--out", "{d}/c"], 2,
     "--candidates 1 is too few for --queries 30"),
    ("symground", ["curves", "--symbol", "on", "--candidates", "5", "--queries", "5", "--out",
                   "{d}/c"], 2, "--candidates 5 is too few for --queries 5"),
    ("symground", ["maxce", "--pool", "1", "--out", "{d}/m"], 2,
     "--pool 1 is smaller than --queries 20"),
    ("symground", ["maxce", "--queries", "500", "--out", "{d}/m"], 2,
     "the regression task's pool of 150 is smaller than --queries 500"),
    ("symground", ["changepoints", "{d}/nan.csv", "--segments", "--likelihood", "bayescd"], 2,
     "--segments needs --likelihood normal-gamma"),
    # files that are no text: named, exit 1
    ("nidrules", ["check", "{d}/picture.png"], 1, "picture.png: error: a PNG picture, not text"),
    ("nidrules", ["check", "{d}/zeros.bin"], 1, "zeros.bin: error: a binary file, not text"),
    ("nidrules", ["check", "{d}/latin1.nid"], 1,
     "latin1.nid:2:11: error: not UTF-8 text (byte 0xe9)"),
    ("nidrules", ["learn", "{d}/zeros.bin", "-o", "{d}/l.nid"], 1, "a binary file, not text"),
    ("prada", ["plan", "--rules", "{d}/picture.png", "--state", STATE, "--goal", "on(c, a)"],
     1, "picture.png: error: a PNG picture"),
    ("worlds", ["label", "{d}/picture.png", "--predicate", "on"], 1,
     "picture.png: error: a PNG picture, not text"),
    ("worlds", ["render", "{d}/zeros.bin", "--out", "{d}/x.png"], 1, "a binary file, not text"),
    ("worlds", ["label", "{d}/latin1.nid", "--predicate", "on"], 1, "latin1.nid:2:11"),
    ("symground", ["changepoints", "{d}/picture.png"], 1, "picture.png: error: a PNG picture"),
    ("symground", ["changepoints", "{d}/zeros.bin"], 1, "a binary file, not text"),
    ("symground", ["teach", "--symbol", "on", "--pool", "{d}/picture.png", "--session",
                   "{d}/tb"], 1, "picture.png: error: a PNG picture, not text"),
    # a byte-order mark is no content: positions count without it, and it is never shown
    ("nidrules", ["check", "{d}/bom_bad.nid"], 1, "bom_bad.nid:2:"),
    # file contents exit 1, whichever command reads them
    ("symground", ["changepoints", "{d}/nan.csv"], 1, "nan.csv:2:1: error:"),
    ("symground", ["changepoints", "{d}/empty.csv"], 1, "empty.csv: error:"),
    ("worlds", ["label", "{d}/json.json", "--predicate", "on"], 1,
     "json.json:1: error: not a scene"),
    ("worlds", ["label", "{d}/list.json", "--predicate", "on"], 1,
     "list.json:1: error: expected a scene (a JSON object), found list"),
    ("worlds", ["render", "{d}/data.nid", "--out", "{d}/x.png"], 1,
     "data.nid:1:1: error: not JSON"),
]


@pytest.mark.parametrize("package, argv, status, message", STATUS_CASES,
                         ids=[f"{p} {' '.join(a)[:60]}" for p, a, _, _ in STATUS_CASES])
def test_bad_input_gets_the_readme_status_and_a_clear_message(files, capsys, package, argv,
                                                                status, message):
    argv = [a.replace("{d}", str(files)) for a in argv]
    got = MAINS[package](argv)
    err = capsys.readouterr().err
    assert "Traceback" not in err and "\ufeff" not in err
    assert message in err
    assert got == status, err


@pytest.mark.parametrize("package, argv, message", CASES,
                         ids=[f"{p} {' '.join(a)[:60]}" for p, a, _ in CASES])
def test_bad_values_are_refused_clearly(files, capsys, package, argv, message):
    argv = [a.replace("{d}", str(files)) for a in argv]
    status = MAINS[package](argv)
    err = capsys.readouterr().err
    assert status != 0
    assert "Traceback" not in err
    assert message in err


def test_a_refused_teaching_session_leaves_nothing_behind(files, capsys):
    session = files / "teach-missing"
    assert symground_main(["teach", "--symbol", "on", "--pool", str(files / "nope.jsonl"),
                           "--session", str(session)]) == 2
    assert not session.exists()  # no session file pointing at the missing pool


def test_output_folders_are_created(files, capsys):
    deep = files / "new" / "deeper" / "data.nid"
    assert nidrules_main(["sample-data", ROBOT, "--state", STATE, "--steps", "3",
                          "-o", str(deep)]) == 0
    assert deep.exists()
    png = files / "pictures" / "scene.png"
    assert worlds_main(["render", str(files / "pool.jsonl"), "--out", str(png),
                        "--width", "64", "--height", "48"]) == 0
    assert png.read_bytes()[:4] == b"\x89PNG"


def test_an_unreachable_dask_scheduler_is_an_error_not_a_hang(files, capsys, monkeypatch):
    monkeypatch.setattr(runner, "SCHEDULER_TIMEOUT", 1)
    status = symground_main(["maxce", "--runs", "1", "--queries", "1", "--backend", "dask",
                             "--scheduler", "tcp://127.0.0.1:1", "--out", str(files / "dask")])
    err = capsys.readouterr().err
    assert status == 2 and "cannot reach the dask scheduler at tcp://127.0.0.1:1" in err


def test_ctrl_c_says_where_the_finished_runs_are(files, capsys, monkeypatch):
    import runner.command

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(runner.command, "run_experiment", interrupted)
    out = files / "interrupted"
    assert symground_main(["maxce", "--runs", "1", "--out", str(out)]) == 130
    err = capsys.readouterr().err
    assert f"interrupted; finished runs are kept in {out}, run the same command again" in err
    assert "Traceback" not in err


def test_a_byte_order_mark_is_no_content(files, capsys):
    assert nidrules_main(["check", str(files / "bom.nid")]) == 0
    capsys.readouterr()
    assert symground_main(["changepoints", str(files / "bom.csv"), "--json"]) == 0
    assert len(__import__("json").loads(capsys.readouterr().out)["cp_prob"]) == 2


def test_symbols_in_libpradas_form_serve_our_files_too(files, capsys):
    # --help says --symbols takes libPRADA's symbols.dat or a file of ours, whatever --from
    assert nidrules_main(["convert", "--from", "nid", "--to", "nid", STATE, "--symbols",
                          str(files / "symbols.dat"), "-o", str(files / "state_again.nid")]) == 0
    assert "on(a, b)" in (files / "state_again.nid").read_text()


def test_the_shipped_examples_are_in_canonical_form(capsys):
    examples = sorted(str(p) for p in example_path("robot.nid").parent.glob("*.nid"))
    assert len(examples) >= 16
    assert nidrules_main(["fmt", "--check", *examples]) == 0, capsys.readouterr().err


def test_more_jobs_than_cores_are_capped_with_a_note(files, capsys):
    from cliargs import available_cores

    out = files / "capped.jsonl"
    assert worlds_main(["sample", "--objects", "1", "--count", "1", "--jobs", "10000",
                        "--out", str(out)]) == 0
    err = capsys.readouterr().err
    assert f"note: --jobs 10000 is more than the {available_cores()} cores" in err
    assert out.exists()


@pytest.mark.parametrize("argv, folder", [
    (["curves", "--symbol", "on", "--candidates", "1", "--out", "{d}/refused-c"], "refused-c"),
    (["maxce", "--pool", "1", "--out", "{d}/refused-m"], "refused-m"),
    (["maxce", "--backend", "loky", "--scheduler", "local", "--out", "{d}/refused-s"],
     "refused-s"),
])
def test_a_refused_experiment_leaves_no_folder(files, capsys, argv, folder):
    assert symground_main([a.replace("{d}", str(files)) for a in argv]) == 2
    assert not (files / folder).exists()


def test_candidates_without_a_positive_example_are_refused_and_leave_nothing(files, capsys,
                                                                              monkeypatch):
    """Catches "a cannot be empty unless no samples are taken" from the runs, and a folder
    whose record then blocks the corrected command."""
    import numpy as np

    from symground.experiments import curves

    def no_positives(config, path, jobs=1):
        n = config.candidates
        np.savez(path, X_pool=np.zeros((n, 3)), y_pool=np.zeros(n), X_test=np.zeros((2, 3)),
                 y_test=np.zeros(2))
        return path

    monkeypatch.setattr(curves, "build_data", no_positives)
    out = files / "no-positives"
    assert symground_main(["curves", "--symbol", "on", "--candidates", "40", "--queries", "3",
                           "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "--candidates 40: the candidate samples hold no positive example of on" in err
    assert not out.exists()
