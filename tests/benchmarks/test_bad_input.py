"""Bad input to the benchmarks (benchmarks/bench_*.py): each is refused with a message that
names the value or the file and what was expected, with cliargs' exit statuses (2 a value,
1 a file's contents), never a traceback. Each case is refused before, or soon after, the
first measurement."""

import pytest

from benchmarks import (
    bench_explore,
    bench_grounding,
    bench_joints,
    bench_learner,
    bench_maxce,
    bench_prada_scale,
)


@pytest.fixture
def broken_rules(tmp_path):
    path = tmp_path / "broken.nid"
    path.write_text("garbage ((\n")
    return path


@pytest.mark.parametrize("bench, flags", [
    (bench_explore, ["--domains"]),
    (bench_learner, ["--domains"]),
    (bench_learner, ["--domains", "", "--peer-domains"]),
])
def test_a_rule_file_with_errors_is_its_diagnostics(bench, flags, broken_rules, capsys):
    """Catches the FileError traceback of a --domains rule file that exists but cannot be
    read as rules (the type only checks that the file exists)."""
    assert bench.main([*flags, str(broken_rules)]) == 1
    err = capsys.readouterr().err
    assert "Traceback" not in err and f"{broken_rules}:1:1: error:" in err


@pytest.mark.parametrize("bench, argv, message", [
    (bench_maxce, ["--subset", "1001"], "argument --subset: expected a whole number in [1, "
                                        "1000], got '1001'"),
    (bench_joints, ["--points", "7"], "argument --points: expected a whole number of at least "
                                      "8, got '7'"),
    (bench_grounding, ["--quick", "--candidates", "3"], "--steps 3 needs more than 3 "
                                                        "--candidates"),
    (bench_prada_scale, ["--domains", "tower", "--sizes", "1,6"],
     "--sizes 1: the tower domain needs at least 2 objects"),
])
def test_a_number_the_benchmark_cannot_use_is_refused(bench, argv, message, capsys):
    """Catches numbers the types let through and the benchmark then fails on: more
    classification candidates than there are (numpy's choice), a series shorter than its
    8 levels (an empty series), as many queries as candidates (an empty choice), a tower
    without a block (a problem text that does not parse)."""
    assert bench.main(argv) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and message in err


def test_quick_values_are_what_the_checks_see(capsys):
    """``--quick --candidates 20``: the quick run's 3 steps fit 20 candidates. Catches a
    check of the values before --quick sets its own (the default 30 steps), which refuses a
    run that is fine."""
    parser = bench_grounding.BenchmarkParser("bench_example", "An example.", seed=True)
    parser.add_argument("--steps", type=int, default=30)
    parser.add_argument("--candidates", type=int, default=1000)
    parser.add_check(lambda a: "too many" if a.steps >= a.candidates else None)
    parser.quick(steps="3")
    args = parser.parse_args(["--quick", "--candidates", "20"])
    assert (args.steps, args.candidates) == (3, 20)
    with pytest.raises(SystemExit):
        parser.parse_args(["--candidates", "20"])  # without --quick: 30 steps
    assert "too many" in capsys.readouterr().err


def test_summarize_of_other_files_says_where(tmp_path, capsys):
    """Catches a saved-calls file that is no JSON reported without its name and line, and a
    line of JSON that is no call (a KeyError traceback inside summarize)."""
    noise, short = tmp_path / "noise.jsonl", tmp_path / "short.jsonl"
    noise.write_text("not json\n")
    short.write_text('{"domain": "robot", "objects": 6}\n')
    assert bench_prada_scale.main(["--summarize", str(noise), str(short)]) == 1
    err = capsys.readouterr().err
    assert "Traceback" not in err and f"{noise}:1:1: error: not JSON" in err
    assert f"{short}:1: error: a saved call needs seed, who, planner, status" in err


def test_rules_learned_from_too_little_experience_ask_for_more(capsys):
    """One random transition: the learned rules make nothing true. Catches numpy's "high <=
    0" traceback where the PRADA baseline draws its goal."""
    assert bench_explore.main(["--quick", "--steps", "1", "--experience", "1"]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and "give more --experience" in err


def test_bench_maxce_runs(capsys):
    """Catches the benchmark's belief built with a dict where symground's make_belief takes
    a MaxceTask (an AttributeError on every run)."""
    assert bench_maxce.main(["--quick"]) == 0
    assert "maxce" in capsys.readouterr().out
