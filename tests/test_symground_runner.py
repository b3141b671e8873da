"""The experiment runner: seeding, resuming, refusing foreign directories, dask."""

import json

import numpy as np
import pytest

from symground.runner import Experiment, ExperimentError, RunOutput, run_experiment, run_path


def draw(config, index, seed):
    rng = np.random.default_rng(seed)
    return [{"strategy": "s", "query": q, "value": float(rng.random()) * config["scale"]}
            for q in range(3)]


def boom(config, index, seed):
    if index == config["fail_at"]:
        raise RuntimeError("interrupted")
    return draw(config, index, seed)


def with_files(config, index, seed):
    return RunOutput(draw(config, index, seed), {"model.txt": f"run {index}",
                                                 "pictures/frame.png": bytes([index, 255])})


def test_files_of_a_run_are_kept_beside_its_rows_and_survive_a_resume(tmp_path):
    experiment = Experiment("f", with_files, {"scale": 1.0}, runs=3)
    rows = run_experiment(experiment, tmp_path, jobs=1, progress=False).rows
    assert len(rows) == 9
    for i in range(3):
        folder = run_path(tmp_path, i).with_suffix("")
        assert (folder / "model.txt").read_text() == f"run {i}"
        assert (folder / "pictures" / "frame.png").read_bytes() == bytes([i, 255])
    (folder / "model.txt").write_text("kept")  # a resumed experiment recomputes nothing
    again = run_experiment(experiment, tmp_path, jobs=1, progress=False)
    assert again.rows == rows and (folder / "model.txt").read_text() == "kept"


def test_results_do_not_depend_on_the_number_of_workers(tmp_path):
    a = run_experiment(Experiment("e", draw, {"scale": 2.0}, runs=6, seed=3), tmp_path / "a",
                       jobs=1, progress=False).rows
    b = run_experiment(Experiment("e", draw, {"scale": 2.0}, runs=6, seed=3), tmp_path / "b",
                       jobs=2, progress=False).rows
    assert a == b
    assert {r["run"] for r in a} == set(range(6))
    c = run_experiment(Experiment("e", draw, {"scale": 2.0}, runs=6, seed=4), tmp_path / "c",
                       jobs=1, progress=False).rows
    assert a != c


def test_interrupted_experiment_resumes_without_recomputing(tmp_path):
    out = tmp_path / "out"
    config = {"scale": 1.0, "fail_at": 3}
    with pytest.raises(RuntimeError):
        run_experiment(Experiment("e", boom, config, runs=5), out, jobs=1, progress=False)
    marked = json.loads(run_path(out, 0).read_text())
    marked[0]["value"] = -1.0
    run_path(out, 0).write_text(json.dumps(marked))
    config_ok = dict(config, fail_at=-1)
    with pytest.raises(ExperimentError, match="different experiment"):
        run_experiment(Experiment("e", boom, config_ok, runs=5), out, jobs=1, progress=False)
    # the same experiment, now without the failure: resumes runs 3 and 4 only
    import symground.runner as runner_module

    calls = []

    def counting(config, index, seed):
        calls.append(index)
        return draw(config, index, seed)

    original = runner_module._run_one
    try:
        runner_module._run_one = lambda f, c, i, s: original(counting, c, i, s)
        resumed = run_experiment(Experiment("e", boom, config, runs=5), out, jobs=1,
                                 backend="sequential", progress=False)
    finally:
        runner_module._run_one = original
    assert sorted(calls) == [3, 4] and resumed.reused == 3
    rows = resumed.rows
    assert rows[0]["value"] == -1.0
    fresh = run_experiment(Experiment("e", draw, config, runs=5), tmp_path / "fresh", jobs=1,
                           progress=False).rows
    assert [r["value"] for r in rows[3:]] == [r["value"] for r in fresh[3:]]


def slow(config, index, seed):
    import time

    time.sleep(0.05)
    return draw(config, index, seed)


def test_a_rerun_says_it_reused_the_runs_and_keeps_the_first_invocations_cost(tmp_path):
    """Catches a rerun that reports its own second as what the runs cost, or that does not
    say it computed nothing."""
    experiment = Experiment("e", slow, {"scale": 1.0}, runs=4)
    first = run_experiment(experiment, tmp_path, jobs=1, backend="sequential", progress=False)
    assert first.reused == 0 and first.seconds >= 0.2
    assert first.describe() == f"4 runs in {first.seconds:.1f} s"
    again = run_experiment(experiment, tmp_path, jobs=1, progress=False)
    assert again.reused == 4 and again.rows == first.rows
    assert again.seconds == pytest.approx(first.seconds, abs=1e-3)
    assert again.describe() == (f"4 runs (all 4 reused from an earlier invocation; computing "
                                f"them took {first.seconds:.1f} s)")
    # runs of an invocation that did not record their cost are not said to have cost 0 s
    manifest = json.loads((tmp_path / "experiment.json").read_text())
    del manifest["compute_seconds"]
    (tmp_path / "experiment.json").write_text(json.dumps(manifest))
    unknown = run_experiment(experiment, tmp_path, jobs=1, progress=False)
    assert unknown.seconds is None and "took an unrecorded time" in unknown.describe()


def test_dask_local_cluster_gives_the_same_results(tmp_path):
    pytest.importorskip("dask.distributed")
    exp = Experiment("e", draw, {"scale": 1.5}, runs=4, seed=9)
    local = run_experiment(exp, tmp_path / "local", jobs=1, progress=False)
    dask = run_experiment(exp, tmp_path / "dask", jobs=2, backend="dask", scheduler="local",
                          progress=False)
    assert dask.rows == local.rows


def test_unknown_backend(tmp_path):
    with pytest.raises(ExperimentError, match="unknown backend"):
        run_experiment(Experiment("e", draw, {"scale": 1.0}, runs=1), tmp_path, backend="mpi",
                       progress=False)
