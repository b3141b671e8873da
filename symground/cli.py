"""``python -m symground <verb>``: the exploration experiments."""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cliargs import (
    ConfigError,
    FileError,
    Parser,
    available_cores,
    existing_file,
    horizon,
    int_list,
    jobs,
    number,
    output_folder,
    planner_samples,
    plural,
    png_file,
    positive_float,
    positive_int,
    probability,
    random_seed,
    read_text,
    run_command,
    symbol_name,
)
from nidrules.cli import domain_list
from nidrules.outcome_learning import CRITERIA
from prada.exploration import EXPLORATIONS
from runner import Results, RunSettings, fresh_folder, run_experiment

from .cleanup.perception import COLOURS
from .experiments import cleanup, curves, existence, exploration, joints, maxce
from .results import RATE, Metric, compare, plot_curves, summarize, write_csv
from .strategies import MIX_SCALES

surprise_level = number(float, 0.0, 1.0, low_open=True)

open_unit = number(float, 0.0, 1.0, low_open=True, high_open=True)


def choices(allowed: Sequence[str], what: str):
    """An argparse type: a comma-separated list of names from ``allowed``."""
    def parse(text: str) -> list[str]:
        names = [s.strip() for s in text.split(",") if s.strip()]
        unknown = [s for s in names if s not in allowed]
        if unknown or not names:
            raise argparse.ArgumentTypeError(
                f"unknown {what} {', '.join(unknown) or '(none given)'}; expected a "
                f"comma-separated list of {', '.join(allowed)}")
        return names

    parse.__name__ = f"a list of {what}"
    return parse


def emit_summary(out: Path, summary: dict, as_json: bool, lines: list[str]) -> None:
    """Write ``summary.json``; print it (``--json``) or the human-readable ``lines``."""
    (out / "summary.json").write_text(json.dumps(summary, indent=2))
    print(json.dumps(summary, indent=2) if as_json else "\n".join(lines))


def add_runner_options(p: Parser, runs: int, jobs_default: int = 1, out: str | None = None,
                       runs_flag: str = "--runs", runs_group=None) -> None:
    """The runner's options (runs, seed, workers, backend, output folder), with the checks
    that relate them."""
    (runs_group or p).add_argument(runs_flag, dest="runs", type=positive_int, default=runs,
                                   help="independent runs")
    p.add_argument("--seed", type=random_seed, default=0, help="master seed of all runs")
    p.add_argument("--jobs", type=jobs, default=jobs_default,
                   help="worker processes (at most the machine's cores)")
    p.add_argument("--backend", choices=("loky", "dask", "ray"), default="loky",
                   help="joblib backend; dask or ray for clusters")
    p.add_argument("--scheduler", default=None,
                   help="with --backend dask: the scheduler's address (tcp://host:8786) or "
                        "'local' (the default: a local cluster)")
    p.add_argument("--out", required=out is None, default=out, type=output_folder,
                   help="output folder (an interrupted experiment resumes there)")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(resumable=True)
    p.add_check(lambda a: f"--scheduler is for --backend dask, not --backend {a.backend}"
                if a.scheduler is not None and a.backend != "dask" else None)


@dataclass(frozen=True)
class _FunctionExperiment:
    name: str
    function: object
    config: dict

    def identity(self) -> dict:
        return self.config

    def run(self, index, seed):
        return self.function(self.config, index, seed)


def _run(args: argparse.Namespace, name: str, function, config: dict) -> Results:
    settings = RunSettings(args.runs, args.seed, args.jobs, args.backend, args.scheduler,
                           progress=sys.stderr.isatty())
    return run_experiment(_FunctionExperiment(name, function, config), Path(args.out), settings)


def timing(results: Results, args: argparse.Namespace) -> dict:
    """The summary's record of the cost: seconds spent computing the runs (over every
    invocation; ``None`` if an older invocation did not record it), how many runs this
    invocation found finished, and this invocation's own seconds (data, runs, plots)."""
    seconds = None if results.seconds is None else round(results.seconds, 2)
    return {"seconds": seconds, "reused_runs": results.reused,
            "command_seconds": round(time.perf_counter() - args.started, 2)}


def comparison_lines(comparisons: dict, first: str) -> list[str]:
    """One line per rival and metric: the paired difference to the first-named strategy."""
    lines = []
    for other, by_metric in comparisons.items():
        for metric, c in by_metric.items():
            d = c["final_difference"]
            if d["mean"] is None:
                continue
            lines.append(f"  {first} - {other}, {metric}: final {d['mean']:+.3f} "
                         f"(se {d['se']:.3f}; {c['final']}), area "
                         f"{c['area_difference']['mean']:+.3f} "
                         f"(se {c['area_difference']['se']:.3f}; {c['area']})")
    return lines


CHECKPOINTS = (5, 10, 15, 30)  # steps at which summaries also compare strategies
DEFAULT_CLEANUP_RUNS = 4  # the README's main job: under a minute on two cores
FULL_RUNS = 1000  # curves --full: the thesis's runs


def _summary(rows: list[dict], metrics: list[Metric], confidence: float = 0.95) -> dict:
    first = rows[0]["strategy"] if rows else ""
    return {"strategies": summarize(rows, metrics, confidence), "compared_with": first,
            "comparisons": compare(rows, metrics, first, at=CHECKPOINTS)}


def cmd_criteria(args: argparse.Namespace) -> int:
    """Fig. 3.1-3.2: the criteria over a binary belief; no runs."""
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    info = maxce.criteria_values(args.criteria_prior)
    maxce.plot_criteria(info, out / "criteria.png")
    keys = ("posterior", "cross_entropy", "neg_entropy", "change_of_entropy")
    with open(out / "criteria.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(keys)
        w.writerows(zip(*(info[k] for k in keys), strict=True))
    print(f"wrote {out}/criteria.png and criteria.csv (prior {args.criteria_prior:g})")
    return 0


def cmd_maxce(args: argparse.Namespace) -> int:
    if args.task == "criteria":
        return cmd_criteria(args)
    config = maxce.default_config(args.task, args.queries, args.strategies,
                                  alpha=args.alpha, pool=args.pool, noise=args.noise,
                                  length_scale=args.length_scale, mix_scale=args.mix_scale,
                                  prior=args.prior, prior_weight=args.prior_weight,
                                  references=args.references)
    if config["pool"] < args.queries:
        flag = (f"--pool {args.pool}" if args.pool
                else f"the {args.task} task's pool of {config['pool']}")
        raise ConfigError(f"{flag} is smaller than --queries {args.queries}: each query takes "
                         "a new point of the pool")
    out = Path(args.out)
    results = _run(args, f"maxce-{args.task}", maxce.run, config)
    rows = results.rows
    write_csv(rows, out / "results.csv")
    metrics = maxce.metrics_for(args.task)
    plot_curves(rows, metrics, out / f"{args.task}.png", f"Ch. 3, {args.task}")
    summary = {"task": args.task, "config": config, "runs": args.runs,
               **timing(results, args), **_summary(rows, metrics)}
    if args.task == "illustrative":
        info = maxce.illustrative_utilities(config)
        maxce.plot_illustrative(info, config, out / "illustrative_criteria.png")
        with open(out / "illustrative_criteria.csv", "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["x", "expected_neg_entropy", "expected_cross_entropy"])
            w.writerows(zip(info["x"], info["expected_neg_entropy"],
                            info["expected_cross_entropy"], strict=True))
        summary["illustrative"] = {"posterior": info["posterior"].tolist(),
                                   "bed_query": info["bed_query"],
                                   "maxce_query": info["maxce_query"]}
    emit_summary(out, summary, args.json,
                 [f"wrote {out}/results.csv, summary.json and plots; {results.describe()}"]
                 + [f"  {name:7s} " + "  ".join(f"{m}={v['final']:.3f}" for m, v in st.items())
                    for name, st in summary["strategies"].items()]
                 + comparison_lines(summary["comparisons"], summary["compared_with"]))
    return 0


CURVE_METRICS = [Metric("rate", "classification rate", *RATE),
                 Metric("balanced_rate", "class-balanced rate", *RATE)]


def cmd_curves(args: argparse.Namespace) -> int:
    if args.full:
        args.runs = FULL_RUNS
    runs = args.runs
    out = Path(args.out)
    config = {"symbol": args.symbol, "strategies": args.strategies, "queries": args.queries,
              "test": args.test, "candidates": args.candidates,
              "references": args.references, "seed": args.seed}
    if args.refine:
        config["refine"] = args.refine
    data = out / f"samples_{args.symbol}_{args.seed}_{args.candidates}_{args.test}.npz"
    with fresh_folder(out):  # a refused data set leaves no folder behind
        out.mkdir(parents=True, exist_ok=True)
        curves.build_data(config, data, jobs=args.jobs)
        positives = curves.positives(data)
        if not positives:
            raise ConfigError(f"--candidates {args.candidates}: the candidate samples hold no "
                             f"positive example of {args.symbol}, which every run starts "
                             "from; give more candidates")
    config["data"] = str(data.resolve())
    results = _run(args, f"curves-{args.symbol}", curves.run, config)
    rows = results.rows
    write_csv(rows, out / "curves.csv")
    plot_curves(rows, CURVE_METRICS, out / "curves.png", f"learning {args.symbol}", band="std")
    summary = {"symbol": args.symbol, "runs": runs, "config": config,
               **timing(results, args),
               **_summary(rows, CURVE_METRICS)}
    emit_summary(out, summary, args.json,
                 [f"wrote {out}/curves.csv, curves.png and summary.json; {results.describe()}"]
                 + [f"  {name:7s} final rate {st['rate']['final']:.3f}, mean over queries "
                    f"{st['rate']['mean_over_queries']:.3f}"
                    for name, st in summary["strategies"].items()]
                 + comparison_lines(summary["comparisons"], summary["compared_with"]))
    return 0


def read_signal(path: str) -> list[float]:
    """One column of numbers; a header line is allowed; every problem is a
    :class:`FileError` at its line and column (exit 1, as every file's contents)."""
    values = []
    lines = read_text(path).splitlines()
    for n, line in enumerate(lines, start=1):
        cells = [c.strip() for c in line.split(",") if c.strip()]
        if not cells:
            continue
        column = len(line) - len(line.lstrip()) + 1
        if len(cells) != 1:
            raise FileError.at(path, n, column, f"expected one column, found {len(cells)}", line)
        try:
            value = float(cells[0])
        except ValueError:
            if values or n > 1:
                raise FileError.at(path, n, column, f"{cells[0]!r} is not a number",
                                line) from None
            continue  # a header
        if not math.isfinite(value):
            raise FileError.at(path, n, column, f"{cells[0]!r} is not a finite number", line)
        values.append(value)
    if len(values) < 2:
        raise FileError.at(path, 0, 0, f"a signal needs at least 2 numbers, found {len(values)}")
    return values


def cmd_changepoints(args: argparse.Namespace) -> int:
    import numpy as np

    from .joints.changepoints import changepoint_probabilities, most_likely_segmentation

    values = np.array(read_signal(args.signal))
    cp = changepoint_probabilities(values, args.likelihood, args.prior_p, args.truncate)
    result = {"cp_prob": cp.tolist()}
    if args.segments:
        p = 0.01 if args.prior_p is None else args.prior_p
        result["segments"] = [list(s) for s in most_likely_segmentation(values, p)]
    if args.plot:
        plot_signal(values, cp, result.get("segments"), args.plot)
    if args.json:
        print(json.dumps(result))
        return 0
    print("# i\tP(a change between point i and point i + 1), points numbered from 0")
    for t, p in enumerate(cp):
        print(f"{t}\t{p:.6g}")
    if args.segments:
        print("# most likely segments (first point, point after the last): "
              + ", ".join(f"[{a}, {b})" for a, b in result["segments"]))
    return 0


def plot_signal(values, cp, segments, path: str) -> None:
    """The signal with the change-point probabilities under it (and segment borders)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 4.5), sharex=True)
    top.plot(values, lw=1)
    top.set_ylabel("signal")
    bottom.bar([t + 0.5 for t in range(len(cp))], cp, width=1.0)
    bottom.set_ylabel("P(change)")
    bottom.set_xlabel("point")
    bottom.set_ylim(0, 1)
    for a, _ in (segments or [])[1:]:
        for ax in (top, bottom):
            ax.axvline(a - 0.5, color="C3", lw=0.8, ls="--")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# bounded by what the rows say is possible: the joints, and N log N nats (N values per D^j)
JOINT_METRICS = [Metric("correct", "correctly classified dependencies", 0.0, "joints"),
                 Metric("entropy", "sum of the entropies of all D^j (nats)", 0.0, "max_entropy")]


def cmd_joints(args: argparse.Namespace) -> int:
    config = {"strategies": args.strategies, "cpd": args.cpd, "actions": args.actions,
              "candidates": args.candidates, "alpha": args.alpha, "signal": args.signal,
              "protocol": args.protocol}
    out = Path(args.out)
    results = _run(args, "joints-dependency", joints.run, config)
    rows = results.rows
    write_csv(rows, out / "results.csv")
    plot_curves(rows, JOINT_METRICS, out / "dependency.png", "joint dependency exploration",
                confidence=0.99, xlabel="number of actions")
    summary = {"config": config, "envs": args.runs,
               **timing(results, args),
               **_summary(rows, JOINT_METRICS, confidence=0.99)}
    # the dependency graph MaxCE (with change points if run) believes in after environment 0
    import numpy as np

    from .joints import draw_graph

    keep = (args.strategies[0], "off" if args.cpd == "off" else "on")
    seed0 = np.random.SeedSequence(args.seed).spawn(args.runs)[0]
    _, (belief, names) = joints.run(config, 0, seed0, keep=keep)
    draw_graph(belief.graph(threshold=0.05), out / "graph.png",
               {k: f"{k}: {n}" for k, n in enumerate(names)})
    emit_summary(out, summary, args.json,
                 [f"wrote {out}/results.csv, dependency.png, graph.png and summary.json; "
                  f"{results.describe()}"]
                 + [f"  {name:12s} correct {st['correct']['final']:.2f}, entropy "
                    f"{st['entropy']['final']:.2f} after {plural(args.actions, 'action')}"
                    for name, st in summary["strategies"].items()]
                 + comparison_lines(summary["comparisons"], summary["compared_with"]))
    return 0


EXISTENCE_METRICS = [
    Metric("hat_entropy", "H-hat summed over objects (nats, Eq. 6.4-6.7)"),
    Metric("independent_entropy", "entropy of Eq. 6.3 summed over objects (nats)"),
    Metric("on_movable", "share of pushes on movable objects", *RATE)]


def cmd_existence(args: argparse.Namespace) -> int:
    config = {"world": args.world, "noise": args.noise, "sensor_noise": args.sensor_noise,
              "actions": args.actions, "strategies": args.strategies, "units": args.units}
    out = Path(args.out)
    results = _run(args, f"joints-existence-{args.world}", existence.run, config)
    rows = results.rows
    write_csv(rows, out / "results.csv")
    plot_curves(rows, EXISTENCE_METRICS, out / "existence.png",
                f"joint existence, {args.world} world", xlabel="number of pushes")
    summary = {"config": config, "runs": args.runs,
               **timing(results, args),
               **_summary(rows, EXISTENCE_METRICS)}
    # Fig. 6.2: the belief of run 0 after 10 pushes by round robin (5 per object in the toy)
    beliefs: list = []
    world = existence.make_world(config, np.random.SeedSequence(args.seed).spawn(args.runs)[0]
                                 .spawn(3)[0])
    try:
        existence.explore(world, "roundrobin", 10, np.random.default_rng(args.seed),
                          np.random.default_rng(args.seed), beliefs, args.units)
        names = ([o.name for o in world.objects] if hasattr(world, "objects")
                 else ["static", "prismatic"])
    finally:
        if hasattr(world, "close"):
            world.close()
    existence.plot_belief(beliefs[0], out / "belief.png", names)
    emit_summary(out, summary, args.json,
                 [f"wrote {out}/results.csv, existence.png, belief.png and summary.json; "
                  f"{results.describe()}"]
                 + [f"  {name:10s} H-hat {st['hat_entropy']['final']:.2f} after "
                    f"{plural(args.actions, 'push', 'pushes')} (mean over pushes "
                    f"{st['hat_entropy']['mean_over_queries']:.2f}), "
                    f"{st['on_movable']['final']:.0%} of pushes on movable objects"
                    for name, st in summary["strategies"].items()]
                 + comparison_lines(summary["comparisons"], summary["compared_with"]))
    return 0


def cmd_cleanup(args: argparse.Namespace) -> int:
    budgets = [("--explore", args.explore)]
    if args.rex_explore is not None and "rex" in args.exploration:
        budgets.append(("--rex-explore", args.rex_explore))
    for flag, budget in budgets:
        episodes = -(-budget // args.episode)
        if args.scenes is not None and args.scenes > episodes:
            raise ConfigError(f"--scenes {args.scenes} is more than the "
                             f"{plural(episodes, 'episode')} of stage 2 "
                             f"({flag} {budget} / --episode {args.episode}): each "
                             "episode starts from one scene")
    taught = {}
    if args.taught is not None:  # the person's symbol itself: runs resume only with it
        from .grounding.teach import taught_symbol

        symbol = taught_symbol(Path(args.taught), "inside")
        taught = {"taught": {"session": str(Path(args.taught).resolve()),
                             "answers": symbol.n_examples, "symbol": symbol.to_dict()}}
    config = dict(cleanup.DEFAULTS, **taught, groundings=args.grounding,
                  questions=args.questions,
                  explore=args.explore, episode=args.episode, scenes=args.scenes,
                  start_in_tray=args.start_in_tray, start_held=args.start_held,
                  steps=args.steps,
                  objects=args.objects, starts=args.start, pool=args.pool, test=args.test,
                  heldout=args.heldout, samples=args.samples, horizon=args.horizon,
                  criterion=args.criterion, alpha=args.alpha, colours=args.colours,
                  explorations=args.exploration, rex_explore=args.rex_explore, zeta=args.zeta,
                  relearn_every=args.relearn_every, rex_horizon=args.rex_horizon,
                  rex_samples=args.rex_samples, surprise_level=args.surprise_level,
                  rex_alpha=args.rex_alpha)
    out = Path(args.out)
    results = _run(args, "cleanup", cleanup.run, config)
    rows = results.rows
    written = cleanup.write_results(rows, config, out)
    summary = {"config": config, "runs": args.runs, "seed": args.seed,
               **timing(results, args),
               "conditions": cleanup.summarize(rows, config),
               "comparisons": cleanup.comparisons(rows, config),
               "exploration_comparisons": cleanup.exploration_differences(rows, config)}
    # every output the folder holds: the tables and plots, the summary, the runner's record
    # and each run's files
    written += ["summary.json", "experiment.json", "runs/"]
    emit_summary(out, summary, args.json, cleanup.report(summary, written, out, results.describe()))
    return 0


def cmd_explore_rules(args: argparse.Namespace) -> int:
    config = dict(exploration.DEFAULTS, domains=args.domains, explorations=args.exploration,
                  sizes={"random": args.random_sizes, "rex": args.rex_sizes},
                  heldout=args.heldout, zeta=args.zeta, relearn_every=args.relearn_every,
                  horizon=args.rex_horizon, samples=args.rex_samples,
                  surprise_level=args.surprise_level)
    out = Path(args.out)
    results = _run(args, "explore-rules", exploration.run, config)
    rows = results.rows
    write_csv(rows, out / "results.csv")
    exploration.plot(rows, out / "exploration.png")
    summary = {"config": config, "runs": args.runs, "seed": args.seed,
               **timing(results, args), "domains": exploration.summarize(rows, config)}
    lines = [f"wrote {out}/results.csv, exploration.png and summary.json; {results.describe()}"]
    for name, entry in summary["domains"].items():
        for strategy in config["explorations"]:
            cells = ", ".join(f"N={n}: {c['loglik']['mean']:.3f}"
                              for n, c in entry[strategy].items())
            lines.append(f"  {name:12s} {strategy:6s} held-out log likelihood {cells}")
        for metric, t in entry.get("target", {}).items():
            lines.append(f"  {name:12s} rex reaches random's N={exploration.TARGET_RANDOM} "
                         f"{metric} at N={t['rex_first_n']} "
                         f"({'met' if t['met'] else 'missed'})")
    emit_summary(out, summary, args.json, lines)
    return 0


def cmd_teach(args: argparse.Namespace) -> int:
    from .grounding.teach import TeachingSession  # renders with pybullet: imported when needed

    session = TeachingSession.open(
        Path(args.session or f"teach-{args.symbol}"), args.symbol, args.arity, args.pool,
        args.objects, args.seed)
    if not args.web:
        return session.run(args.strategy, args.queries, input_fn=input, output=sys.stdout)
    from .web import Sitting, serve

    sitting = Sitting(session, args.strategy, args.queries)
    try:
        serve(sitting, args.host, args.port, not args.no_browser, sys.stdout)
    finally:
        sitting.close()
        print(f"{plural(len(session.answered), 'answer')} saved in {session.answers_path}; "
              f"the symbol in {session.symbol_path}", flush=True)
    return 0


def add_cleanup(sub) -> None:
    p = sub.add_parser("cleanup", help="the tabletop cleanup end to end: learn inside, "
                       "learn rules from perceived exploration, plan with PRADA (Sec. 5.6.4)")
    d = cleanup.DEFAULTS
    p.add_argument("--grounding", type=choices(cleanup.GROUNDINGS, "groundings"),
                   default=",".join(d["groundings"]),
                   help="groundings of inside to compare: active (the global criterion, Eq. "
                        "5.4), active-local (the thesis's local criterion, Eq. 5.5), passive "
                        "(random questions), oracle, active-built and passive-built (the robot "
                        "builds each question's scene first), taught (the symbol a person "
                        "taught, --taught)")
    p.add_argument("--taught", metavar="DIR", default=None,
                   help="with --grounding taught: the session folder of 'python -m symground "
                        "teach --symbol inside' whose symbol the robot perceives with")
    p.add_argument("--questions", type=int_list, default=",".join(map(str, d["questions"])),
                   help="question budgets Q")
    p.add_argument("--explore", type=positive_int, default=d["explore"],
                   help="exploration primitives of stage 2")
    p.add_argument("--exploration", type=choices(EXPLORATIONS, "explorations"),
                   default=",".join(d["explorations"]),
                   help="explorations of stage 2 to compare, each for every grounding on the "
                        "same seeds: random (random primitives), rex (relational E3: direct "
                        "and planned exploration of unknown rule contexts, else the least "
                        "known action; prada.exploration)")
    p.add_argument("--rex-explore", type=positive_int, default=d["rex_explore"],
                   help="rex's primitives of stage 2 (default: --explore), to compare rex "
                        "with fewer primitives against random ones")
    p.add_argument("--episode", type=positive_int, default=d["episode"],
                   help="primitives per exploration episode, each from a fresh scene")
    p.add_argument("--scenes", type=positive_int, default=d["scenes"],
                   help="distinct start scenes of stage 2, taken in turn (default: one per "
                        "episode, explore / episode)")
    p.add_argument("--start-in-tray", type=probability, default=d["start_in_tray"],
                   help="stage 2's start scenes: probability that an object starts in a tray")
    p.add_argument("--start-held", type=probability, default=d["start_held"],
                   help="stage 2's start scenes: probability that one object starts in the "
                        "hand")
    p.add_argument("--steps", type=positive_int, default=d["steps"],
                   help="planned primitives of stage 3")
    p.add_argument("--objects", type=number(int, 1, cleanup.MAX_OBJECTS),
                   default=d["objects"], help="balls and boxes on the table")
    p.add_argument("--start", type=choices(cleanup.STARTS, "starts"),
                   default=",".join(d["starts"]),
                   help="what PRADA plans from: state (thresholded), probabilities, or both")
    p.add_argument("--pool", type=positive_int, default=d["pool"],
                   help="scenes of the question pool")
    p.add_argument("--test", type=positive_int, default=d["test"],
                   help="held-out scenes measuring the symbol")
    p.add_argument("--heldout", type=positive_int, default=d["heldout"],
                   help="further random primitives measuring the learned rules")
    p.add_argument("--samples", type=planner_samples, default=d["samples"],
                   help="PRADA's action sequences per step")
    p.add_argument("--horizon", type=horizon, default=d["horizon"],
                   help="PRADA's horizon")
    p.add_argument("--colours", choices=COLOURS, default=d["colours"],
                   help="whose colours the robot's symbolic state carries: all objects', or "
                        "the trays' only (the task is colour-free)")
    p.add_argument("--alpha", type=positive_float, default=d["alpha"],
                   help="the rule learner's penalty per literal in stage 2 (libPRADA's "
                        "default is 0.5; see learn_model)")
    p.add_argument("--rex-alpha", dest="rex_alpha", type=positive_float, default=d["rex_alpha"],
                   help="rex: the penalty per literal of the rules it relearns while it "
                        "explores (stage 2's rules, learned from the whole exploration, use "
                        "--alpha)")
    p.add_argument("--criterion", choices=CRITERIA, default=d["criterion"],
                   help="the rule learner's score of stage 2: Pasula's likelihood, or the "
                        "leave-one-out likelihood (nidrules.learning)")
    add_rex_options(p, {"zeta": d["zeta"], "relearn_every": d["relearn_every"],
                        "horizon": d["rex_horizon"], "samples": d["rex_samples"],
                        "surprise_level": d["surprise_level"]})
    add_runner_options(p, runs=DEFAULT_CLEANUP_RUNS, jobs_default=min(2, available_cores()),
                       out="cleanup-output")
    p.add_check(lambda a: "--grounding taught needs --taught DIR, a teaching session of inside"
                if "taught" in a.grounding and a.taught is None else None)
    p.add_check(lambda a: "--taught is for --grounding taught"
                if a.taught is not None and "taught" not in a.grounding else None)
    p.set_defaults(run=cmd_cleanup)


def add_explore_rules(sub) -> None:
    p = sub.add_parser("explore-rules", help="exploration for the rules on symbolic domains: "
                       "learned-rule quality against exploration actions, rex against random")
    d = exploration.DEFAULTS
    p.add_argument("--domains", type=domain_list, default=",".join(d["domains"]),
                   help="built-in domains of nidrules.evaluation, or rule files")
    p.add_argument("--exploration", type=choices(EXPLORATIONS, "explorations"),
                   default=",".join(d["explorations"]), help="explorations to compare")
    p.add_argument("--random-sizes", type=int_list,
                   default=",".join(map(str, d["sizes"]["random"])),
                   help="numbers of random actions the rules are learned from")
    p.add_argument("--rex-sizes", type=int_list,
                   default=",".join(map(str, d["sizes"]["rex"])),
                   help="numbers of rex actions the rules are learned from")
    p.add_argument("--heldout", type=positive_int, default=d["heldout"],
                   help="held-out transitions of random actions")
    add_rex_options(p, d)
    add_runner_options(p, runs=3, out="explore-rules-output")
    p.set_defaults(run=cmd_explore_rules)


def cleanup_folder(text: str) -> str:
    """An output folder of ``symground cleanup``: one holding its runs.csv and summary.json."""
    missing = [n for n in ("runs.csv", "summary.json") if not (Path(text) / n).is_file()]
    if missing:
        raise argparse.ArgumentTypeError(f"{text!r} is not a folder written by symground "
                                         f"cleanup: it holds no {' or '.join(missing)}")
    return text


def cmd_cleanup_curves(args: argparse.Namespace) -> int:
    exploration.plot_cleanup_curves([Path(f) for f in args.folders], args.out)
    print(f"wrote {args.out}")
    return 0


def add_cleanup_curves(sub) -> None:
    p = sub.add_parser("cleanup-curves", help="the cleanup's return and held-out log "
                       "likelihood against stage 2's primitives, from several cleanup folders")
    p.add_argument("folders", nargs="+", type=cleanup_folder,
                   help="output folders of symground cleanup, one budget (--explore) each")
    p.add_argument("--out", required=True, type=png_file, help="the PNG to write")
    p.set_defaults(run=cmd_cleanup_curves)


def add_rex_options(p: Parser, d: dict) -> None:
    """REX's options (prada.exploration.RexSettings)."""
    p.add_argument("--zeta", type=positive_float, default=d["zeta"],
                   help="rex: a state-action pair is known when its count reaches this")
    p.add_argument("--relearn-every", type=positive_int, default=d["relearn_every"],
                   help="rex: relearn the rules every K exploration actions")
    p.add_argument("--rex-horizon", dest="rex_horizon", type=horizon, default=d["horizon"],
                   help="rex: PRADA's horizon of planned exploration")
    p.add_argument("--rex-samples", dest="rex_samples", type=planner_samples,
                   default=d["samples"], help="rex: PRADA's samples of planned exploration")
    p.add_argument("--surprise-level", type=surprise_level, default=d["surprise_level"],
                   help="rex: the significance level of the test that an action's "
                        "experiences no learned rule covers changed the state more often "
                        "than noise explains (1: every change counts)")


def add_maxce(sub) -> None:
    p = sub.add_parser("maxce", help="MaxCE and its rivals over GP hypotheses (thesis Ch. 3)")
    p.add_argument("--task", choices=(*maxce.TASKS, "criteria"), default="regression",
                   help="the task; 'criteria' draws Fig. 3.1-3.2 (no runs)")
    p.add_argument("--queries", type=positive_int, default=20,
                   help="queries per run (thesis: 50)")
    p.add_argument("--strategies", type=choices(maxce.ALL_STRATEGIES, "strategies"),
                   default=",".join(maxce.ALL_STRATEGIES),
                   help="strategies; the first is compared with the others")
    p.add_argument("--alpha", type=probability, default=None,
                   help="mixture weight of MaxCE (default 0.5; 0.3 for the real task)")
    p.add_argument("--pool", type=positive_int, default=None,
                   help="candidate pool size (default: the task's)")
    p.add_argument("--noise", type=positive_float, default=None,
                   help="observation noise variance (default: the task's)")
    p.add_argument("--length-scale", type=positive_float, default=None,
                   help="length scale of the synthetic tasks' kernels (default 0.5)")
    p.add_argument("--mix-scale", choices=MIX_SCALES, default="raw",
                   help="how mix puts MaxCE and US on one scale: raw (the thesis's plain "
                        "sum), rank or standardise (over the candidates)")
    p.add_argument("--prior", choices=maxce.PRIORS, default="uniform",
                   help="hypothesis prior: uniform, or misleading (--prior-weight on one "
                        "wrong hypothesis; synthetic tasks)")
    p.add_argument("--prior-weight", type=open_unit, default=0.9,
                   help="the wrong hypothesis's prior probability with --prior misleading")
    p.add_argument("--references", type=positive_int, default=50,
                   help="pool points at which si (x_SI) measures the predictive entropy")
    p.add_argument("--criteria-prior", type=open_unit, default=0.25,
                   help="the prior belief of Fig. 3.1 (with --task criteria)")
    add_runner_options(p, runs=6)
    p.set_defaults(run=cmd_maxce)


def add_curves(sub) -> None:
    p = sub.add_parser("curves", help="symbol learning curves, active against passive (Ch. 5)")
    p.add_argument("--symbol", required=True, choices=curves.SYMBOLS,
                   help="a symbol the oracle knows (use 'teach' for new symbols)")
    p.add_argument("--strategies", type=choices(curves.STRATEGIES, "strategies"),
                   default=",".join(curves.STRATEGIES),
                   help="strategies; the first is compared with the others")
    p.add_argument("--queries", type=positive_int, default=30, help="queries per run")
    p.add_argument("--test", type=positive_int, default=5000, help="test samples")
    p.add_argument("--candidates", type=positive_int, default=500, help="candidate pool size")
    p.add_argument("--references", type=positive_int, default=100,
                   help="reference points of the global criterion")
    p.add_argument("--refine", type=number(int, 0), default=0,
                   help="global criterion: score its best K candidates again by refitting")
    runs = p.add_mutually_exclusive_group()
    runs.add_argument("--full", action="store_true", help=f"the thesis's {FULL_RUNS} runs")
    add_runner_options(p, runs=8, runs_group=runs)
    p.add_check(lambda a: f"--candidates {a.candidates} is too few for --queries {a.queries}: "
                "each query asks a new candidate, after the first example"
                if a.candidates <= a.queries else None)
    p.set_defaults(run=cmd_curves)


def add_changepoints(sub) -> None:
    p = sub.add_parser("changepoints", help="change-point probabilities of a signal (CSV)")
    p.add_argument("signal", metavar="SIGNAL.csv", type=existing_file,
                   help="one column of numbers (a header line is allowed)")
    p.add_argument("--likelihood", choices=("normal-gamma", "bayescd"), default="normal-gamma",
                   help="segment likelihood")
    p.add_argument("--prior-p", type=open_unit, default=None,
                   help="change-point prior (geometric for normal-gamma, default 0.01; "
                        "constant for bayescd, default 0.5 / n; p * n must stay below 1)")
    p.add_argument("--truncate", type=number(float, high=0.0), default=-40.0,
                   help="log cut-off of the bayescd recursion (as bayescd)")
    p.add_argument("--segments", action="store_true",
                   help="also print the most likely segmentation (normal-gamma)")
    p.add_argument("--plot", metavar="PNG", type=png_file,
                   help="draw the signal and its change-point probabilities")
    p.add_argument("--json", action="store_true",
                   help="print JSON: cp_prob[i] = P(change between points i and i + 1)")
    p.add_check(lambda a: "--segments needs --likelihood normal-gamma"
                if a.segments and a.likelihood != "normal-gamma" else None)
    p.set_defaults(run=cmd_changepoints)


def add_joints(sub) -> None:
    p = sub.add_parser("joints", help="joint exploration experiments (Ch. 6)")
    jsub = p.add_subparsers(dest="experiment", required=True, metavar="EXPERIMENT")
    q = jsub.add_parser("dependency", help="uncover joint dependency structures (Fig. 6.9)")
    q.add_argument("--actions", type=positive_int, default=30, help="actions per environment")
    q.add_argument("--strategies", type=choices(tuple(joints.STRATEGIES), "strategies"),
                   default=",".join(joints.STRATEGIES),
                   help="strategies; the first is compared with the others")
    q.add_argument("--cpd", choices=("on", "off", "both"), default="both",
                   help="segment borders from change points, an exponential distance, or both")
    q.add_argument("--candidates", type=positive_int, default=200,
                   help="random configurations per action (each with every joint)")
    q.add_argument("--alpha", type=positive_float, default=joints.DEFAULTS["alpha"],
                   help="Dirichlet concentration of the locking-state predictive (the "
                        "authors' implementation: 0.1)")
    q.add_argument("--signal", choices=("friction", "torque"), default=joints.DEFAULTS["signal"],
                   help="what change points are found in: the virtual friction of Eq. 6.19, "
                        "or the raw torque")
    q.add_argument("--protocol", choices=joints.PROTOCOLS, default=joints.DEFAULTS["protocol"],
                   help="thesis: every joint observed at the start, then the actions; "
                        "warmup: the first actions observe each joint at a random configuration")
    add_runner_options(q, runs=4, runs_flag="--envs")
    q.set_defaults(run=cmd_joints)
    add_existence(jsub)


def add_existence(jsub) -> None:
    q = jsub.add_parser("existence", help="explore whether and how objects are jointed "
                        "(Sec. 6.1, Fig. 6.2-6.4)")
    q.add_argument("--world", choices=existence.WORLDS, default="toy",
                   help="toy: Sec. 6.1.5's two objects, observed directly; sim: a pybullet "
                        "room pushed by a simulated effector")
    q.add_argument("--noise", type=probability, default=0.0,
                   help="toy world: probability of a misread type, and the parameters' "
                        "relative noise")
    q.add_argument("--sensor-noise", type=number(float, 0.0), default=0.0,
                   help="sim world: standard deviation (m) of the trajectory's positions")
    q.add_argument("--actions", type=positive_int, default=20, help="pushes per run")
    q.add_argument("--units", choices=tuple(existence.UNITS), default="si",
                   help="units the belief measures joint parameters in (differential "
                        "entropies, and so H-hat, depend on them)")
    q.add_argument("--strategies", type=choices(tuple(existence.STRATEGIES), "strategies"),
                   default=",".join(existence.STRATEGIES),
                   help="strategies; the first is compared with the others")
    add_runner_options(q, runs=20)
    q.set_defaults(run=cmd_existence)


def add_teach(sub) -> None:
    p = sub.add_parser("teach", help="teach a symbol yourself: answer yes/no about scenes, "
                       "in the terminal or (--web) in a browser")
    p.add_argument("--symbol", required=True, type=symbol_name,
                   help="the predicate's name, e.g. on")
    p.add_argument("--arity", type=int, choices=(1, 2), default=None,
                   help="1 or 2 (known symbols know theirs; others default to 2)")
    p.add_argument("--session", default=None, type=output_folder,
                   help="folder of the session (default: teach-SYMBOL); rerun to resume")
    p.add_argument("--pool", default=None, type=existing_file,
                   help="scene pool (default: 200 scenes sampled once)")
    p.add_argument("--objects", type=positive_int, default=None,
                   help="objects per sampled scene (default 2)")
    p.add_argument("--strategy", choices=("local", "global", "random"), default="local",
                   help="how questions are chosen")
    p.add_argument("--queries", type=positive_int, default=10,
                   help="questions in this sitting")
    p.add_argument("--seed", type=random_seed, default=None,
                   help="seed of a new session (default 0)")
    web = p.add_argument_group("teaching in a browser")
    web.add_argument("--web", action="store_true",
                     help="serve a page that asks the questions (its address, with a token, "
                          "is printed first); stop with Ctrl-C")
    web.add_argument("--host", default="127.0.0.1",
                     help="with --web: the address to listen on (0.0.0.0: every network)")
    web.add_argument("--port", type=number(int, 0, 65535), default=8765,
                     help="with --web: the port (0: any free port)")
    web.add_argument("--no-browser", action="store_true",
                     help="with --web: do not open the page in a browser")
    p.add_check(lambda a: None if a.web else next(
        (f"{flag} is for --web" for flag, given in (
            ("--host", a.host != "127.0.0.1"), ("--port", a.port != 8765),
            ("--no-browser", a.no_browser)) if given), None))
    p.set_defaults(run=cmd_teach)


VERBS = (add_cleanup, add_cleanup_curves, add_explore_rules, add_maxce, add_curves,
         add_changepoints, add_joints, add_teach)


def build_parser() -> argparse.ArgumentParser:
    parser = Parser(prog="python -m symground",
                    description="Information-driven exploration experiments.")
    sub = parser.add_subparsers(dest="verb", required=True, metavar="VERB")
    for add in VERBS:
        add(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    parser.set_defaults(started=time.perf_counter())
    return run_command(parser, argv)
