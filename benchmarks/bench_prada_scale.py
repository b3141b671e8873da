"""PRADA at scale: seconds per call and plan quality against the number of
objects, ours and libPRADA 1.2's (when built: ``python -m benchmarks.peers build``) on the
same problems in the same run, in two domains:

* ``robot``: the repository's robot-manipulation domain (`nidrules/examples/robot.nid`), goal
  on(c1, c2), from a random start state per seed (the start states of `bench_prada`);
* ``tower``: a libPRADA-style domain with a transitive closure, a count and a sum, rewarding
  the maximisation of sum_height() ("build a high tower", libPRADA's maximize-function
  reward), from all blocks on the table (the same start for every seed).

Every planner plans once per seed (horizon 4, 500 samples): ours (``prada``, ``aprada``; also
``prada-paper``, our PRADA with the paper's proposal alone (``focus=0``), and ``uct`` and
``sst`` with ``--planners``) after grounding the seed's problem, libPRADA's in one
process per call (``benchmarks/peers``: the problem written in libPRADA's files, its plan
demo's settings: noise softener 0.2, threshold 0.05, its doNothing rule appended), killed
after ``--timeout`` seconds; a crash or a timeout is a result. Setup (grounding; for
libPRADA also its network) is timed apart from the call.

Plan quality: every plan (an action sequence; none when the planner found nothing better
than doing nothing) is valued by one evaluator, our PRADA's (the expected discounted reward
over the horizon with the factored frontier, libPRADA's definition of a plan's value;
libPRADA's doNothing is a step without action); per seed, the best value any planner found;
per planner, in how many seeds it found that best value, and its mean value. libPRADA's own
value of its plan is printed beside ours of the same plan. UCT and SST return one action and
have times only.

At ``--large`` objects and more libPRADA plans only the first ``--peer-seeds-large`` seeds
with ``--peer-planners-large`` (a PRADA call took about 110 s at 60 objects on a quiet
machine, and A-PRADA plans up to three times when PRADA finds nothing). Also in the same run,
on the first seed: the same planner without constant static atoms (every ground rule built).

``--json FILE`` appends every call to FILE as it ends (JSON lines), so an interrupted run
keeps what it measured; ``--summarize FILE...`` prints the tables of saved calls (of one run
or of several, e.g. a size run apart) without measuring.

    python -m benchmarks.bench_prada_scale [--sizes 10,20,30,60] [--seeds 10]
        [--domains robot,tower] [--planners prada,aprada] [--peer-seeds-large 3]
        [--peer-planners-large prada] [--timeout 900] [--json FILE] [--summarize FILE...]
        [--quick] [--out DIR]
"""

from __future__ import annotations

import json
import statistics
import sys
import tempfile
from pathlib import Path

import numpy as np

from cliargs import (
    Diagnostic,
    FileError,
    existing_file,
    int_list,
    name_list,
    non_negative_int,
    output_file,
    positive_float,
    positive_int,
    read_text,
)
from nidrules import Action, load, parse_document, parse_goal_text
from nidrules.examples import example_path
from prada import PRADA, Frontier, GroundModel, make_planner
from prada.rewards import reward_for

from .bench_prada import GOALS, start_state
from .harness import (
    BenchmarkParser,
    BenchmarkRun,
    Stopwatch,
    append_json_line,
)
from .peers import libprada_calls, libprada_harness, not_built

TOWER = example_path("tower.nid").read_text()
PRADA_PLANNERS = ("prada", "aprada", "prada-paper")
ALL_PLANNERS = ("prada", "aprada", "prada-paper", "uct", "sst")
PEER_PLANNERS = ("prada", "aprada", "uct", "sst")  # libPRADA's; prada-paper is ours alone
TOLERANCE = 1e-6  # values within this (relative) of the best count as finding it


def robot_problem(n: int, seed: int):
    rules = load(example_path("robot.nid")).rules
    state = start_state(n, np.random.default_rng([seed, n]))
    goal = parse_goal_text(GOALS["tower2"], rules.signature)
    return rules, state, goal


def tower_problem(n: int, seed: int):
    blocks = [f"b{i + 1}" for i in range(n - 1)]
    facts = ", ".join(["table(t)"] + [f"block({b}), on({b}, t)" for b in blocks])
    doc = parse_document(TOWER + f"objects: t, {', '.join(blocks)}\nstate: {facts}\n")
    return doc.rules, doc.states[0], parse_goal_text("maximize: sum_height()", doc.rules.signature)


PROBLEMS = {"robot": robot_problem, "tower": tower_problem}


class UnprunedPRADA(PRADA):
    """PRADA grounding every rule over every assignment (no constant static atoms)."""

    def grounded(self, start, reward):
        key = "unpruned"
        if key not in self._models:
            objects = start.sorted_objects()
            model = GroundModel(self.rules, objects, dict(start.functions))
            reward.prepare(model)
            self._models[key] = (model, Frontier(model, self.noise_softener))
        return self._models[key]


def plan_value(evaluator: PRADA, state, reward, actions: list[Action | None]) -> float:
    """Our PRADA's value of a plan; ``None`` steps (libPRADA's doNothing) take no action, so
    the plan is valued as the actions that follow them, one step later each."""
    model, frontier = evaluator.grounded(state, reward)
    if None not in actions:
        return evaluator.value(state, reward, actions)
    P = model.marginals(state)[None, :]
    ext = model.complete(P)
    value = float(reward.expected(model, ext)[0])
    for t in range(evaluator.horizon):
        action = actions[t] if t < len(actions) else None
        if action is not None:
            P = frontier.step(P, frontier.coverage(ext), np.array([model.action_index[action]]))
            ext = model.complete(P)
        value += reward.discount**(t + 1) * float(reward.expected(model, ext)[0])
    return value


def ours(name: str, rules, state, reward, seed: int, unpruned: bool = False) -> dict:
    """One call of our planner after grounding (timed apart)."""
    if unpruned:
        planner = UnprunedPRADA(rules, 4, 500)
    elif name == "prada-paper":  # the paper's proposal alone, no focus
        planner = make_planner("prada", rules, focus=0.0)
    else:
        planner = make_planner(name, rules)
    with Stopwatch() as setup:
        if isinstance(planner, PRADA):
            planner.grounded(state, reward)
    with Stopwatch() as call:
        plan = planner.plan(state, reward, np.random.default_rng(seed))
    return {"status": "ok", "setup": setup.seconds, "seconds": call.seconds,
            "actions": list(plan.actions)}


def peer(name: str, harness, folder: Path, numbers, seed: int, timeout: float) -> dict:
    """One libPRADA call in its own process."""
    call = libprada_calls.plan(harness, folder, name, seed, timeout)
    setup, plans = call.lines_of("setup"), call.lines_of("plan")
    if not call.ok or len(setup) != 1 or len(plans) != 1:
        reason = call.reason() if not call.ok else "no result line"
        return {"status": reason, "setup": setup[0]["seconds"] if setup else None,
                "seconds": call.seconds}
    line = plans[0]
    return {"status": "ok", "setup": setup[0]["seconds"], "seconds": line["seconds"],
            "actions": libprada_calls.read_plan(str(line["plan"]), numbers),
            "own_value": line["value"]}


def measure(domain: str, sizes: list[int], seeds: int, planners: list[str], harness,
            large: int, peer_seeds_large: int, peer_planners_large: list[str], timeout: float,
            unpruned_up_to: int, say=print, keep=None) -> list[dict]:
    """Every planner on every size and seed; one row per call, each also given to ``keep``
    as it is made."""
    rows = []
    for n in sizes:
        for seed in range(seeds):
            rules, state, goal = PROBLEMS[domain](n, seed)
            reward = reward_for(goal, 0.95)
            evaluator = PRADA(rules, 4, 500)
            base = {"domain": domain, "objects": n, "seed": seed}
            results = [("ours", p, ours(p, rules, state, reward, seed)) for p in planners]
            if seed == 0 and n <= unpruned_up_to:
                results.append(("ours", "prada-unpruned",
                                ours("prada", rules, state, reward, seed, unpruned=True)))
            if harness is not None and (n < large or seed < peer_seeds_large):
                with tempfile.TemporaryDirectory(prefix="libprada-") as tmp:
                    numbers = libprada_calls.write_problem(Path(tmp), rules, state, [goal])
                    for p in planners:
                        if p in PEER_PLANNERS and (n < large or p in peer_planners_large):
                            results.append(("libPRADA", p, peer(p, harness, Path(tmp), numbers,
                                                                seed, timeout)))
            for who, p, r in results:
                row = dict(base, who=who, planner=p, **{k: v for k, v in r.items()
                                                        if k != "actions"})
                if "actions" in r:
                    row["plan"] = [None if a is None else str(a) for a in r["actions"]]
                    row["found"] = bool(r["actions"])
                    if p in PRADA_PLANNERS or p == "prada-unpruned":
                        row["value"] = plan_value(evaluator, state, reward, r["actions"])
                rows.append(row)
                if keep is not None:
                    keep(row)
                setup = "" if r.get("setup") is None else f"setup {r['setup']:.3f} s, "
                say(f"  {domain} {n:3d} objects, seed {seed}: {who:8s} {p:14s} {setup}"
                    f"{r['seconds']:8.3f} s  {row.get('status')}  "
                    f"{' '.join(str(a) for a in r.get('actions', []))}", flush=True)
    return rows


def summarize(rows: list[dict]) -> list[dict]:
    """Per domain, size, planner and side: median times, plans found, how often the best
    value of the seed, mean value, and the largest difference of libPRADA's own values."""
    best: dict = {}
    for r in rows:
        if "value" in r and r["planner"] in PRADA_PLANNERS:
            key = (r["domain"], r["objects"], r["seed"])
            best[key] = max(best.get(key, -np.inf), r["value"])
    groups: dict = {}
    for r in rows:
        groups.setdefault((r["domain"], r["objects"], r["planner"], r["who"]), []).append(r)
    out = []
    for (domain, n, planner, who), rs in groups.items():
        ok = [r for r in rs if r["status"] == "ok"]
        s = {"domain": domain, "objects": n, "planner": planner, "who": who, "calls": len(rs),
             "ok": len(ok), "failures": sorted({r["status"] for r in rs if r["status"] != "ok"})}
        if ok:
            s["seconds"] = statistics.median(r["seconds"] for r in ok)
            s["setup"] = statistics.median(r["setup"] for r in ok)
            s["found"] = sum(r["found"] for r in ok)
        valued = [r for r in ok if "value" in r]
        if valued and planner in PRADA_PLANNERS:
            s["best"] = sum(r["value"] >= best[(domain, n, r["seed"])]
                            - TOLERANCE * max(1.0, abs(best[(domain, n, r["seed"])]))
                            for r in valued)
            s["mean_value"] = float(np.mean([r["value"] for r in valued]))
        own = [abs(r["own_value"] - r["value"]) for r in valued
               if r.get("own_value") is not None and np.isfinite(r["own_value"])]
        if own:
            s["own_value_diff"] = max(own)
        out.append(s)
    return out


CALL_KEYS = ("domain", "objects", "seed", "who", "planner", "status")  # what summarize reads
OK_KEYS = ("seconds", "setup", "found")  # ... of a call that ended


def read_calls(paths: list[str]) -> list[dict]:
    """The calls that ``--json`` saved, in order; a line that is no JSON, or no call, is a
    :class:`FileError` at its line (every such line), so ``--summarize`` of another file says
    where and why instead of failing inside :func:`summarize`."""
    rows: list[dict] = []
    problems: list[Diagnostic] = []
    for path in paths:
        for number, line in enumerate(read_text(path).splitlines(), 1):
            if not line.strip():
                continue
            try:
                row = json.loads(line)
            except ValueError as e:
                problems.append(Diagnostic(path, number, getattr(e, "colno", 0),
                                           f"not JSON ({getattr(e, 'msg', e)}); expected the "
                                           "lines --json writes", line))
                continue
            keys = CALL_KEYS + (OK_KEYS if isinstance(row, dict) and row.get("status") == "ok"
                                else ())
            missing = [k for k in keys if not isinstance(row, dict) or k not in row]
            if missing:
                problems.append(Diagnostic(path, number, 0, f"a saved call needs "
                                           f"{', '.join(missing)}; expected the lines --json "
                                           "writes"))
                continue
            rows.append(row)
    if problems:
        raise FileError(problems)
    return rows


def format_summary(summary: list[dict]) -> str:
    """One table per domain: our planner's row, then libPRADA's with its time ratio."""
    lines = []
    ours_time = {(s["domain"], s["objects"], s["planner"]): s.get("seconds")
                 for s in summary if s["who"] == "ours"}
    for domain in dict.fromkeys(s["domain"] for s in summary):
        lines.append(f"{domain} domain: objects, planner, calls that ended, median setup and "
                     f"seconds per call (libPRADA: its time / ours), plans found, best plan "
                     f"value of the seed, mean plan value (largest |libPRADA's own value - "
                     f"ours of its plan|)")
        for s in summary:
            if s["domain"] != domain:
                continue
            line = f"  {s['objects']:3d}  {s['planner'] + ' (' + s['who'] + ')':26s}" \
                   f"{s['ok']:3d}/{s['calls']:<3d}"
            if "seconds" in s:
                line += f" {s['setup']:8.3f} s {s['seconds']:9.3f} s"
                mine = ours_time.get((domain, s["objects"], s["planner"]))
                line += f" {s['seconds'] / mine:6.1f}x" if s["who"] != "ours" and mine else \
                    " " * 7
                line += f"  found {s['found']:2d}/{s['ok']:<2d}"
            else:
                line += " " * 46
            if "best" in s:
                line += f"  best {s['best']:2d}/{s['ok']:<2d}  mean {s['mean_value']:9.4f}"
            if "own_value_diff" in s:
                line += f"  ({s['own_value_diff']:.1e})"
            if s["failures"]:
                line += f"  failed: {'; '.join(s['failures'])}"
            lines.append(line)
        growth = [(s["objects"], s["seconds"]) for s in summary if s["domain"] == domain
                  and s["who"] == "ours" and s["planner"] == "prada" and "seconds" in s]
        if len(growth) >= 2:
            ns, ts = zip(*growth, strict=True)
            slope = np.polyfit(np.log(ns), np.log(ts), 1)[0]
            lines.append(f"  growth of our PRADA: seconds ~ objects^{slope:.2f} "
                         f"(least squares on log-log)")
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = BenchmarkParser("bench_prada_scale", __doc__)
    parser.add_argument("--sizes", type=int_list, default="10,20,30,60")
    parser.add_argument("--seeds", type=positive_int, default=10, help="seeds per size")
    parser.add_argument("--domains", type=name_list(tuple(PROBLEMS), "domains"),
                        default="robot,tower",
                        help="robot, tower or both")
    parser.add_argument("--planners", type=name_list(ALL_PLANNERS, "planners"),
                        default="prada,aprada",
                        help=f"comma-separated, of {', '.join(ALL_PLANNERS)}")
    parser.add_argument("--large", type=positive_int, default=60,
                        help="from this many objects on libPRADA plans fewer seeds")
    parser.add_argument("--peer-seeds-large", type=non_negative_int, default=3,
                        help="seeds libPRADA plans at --large objects and more")
    parser.add_argument("--timeout", type=positive_float, default=900.0,
                        help="seconds before a libPRADA call is killed")
    parser.add_argument("--unpruned-up-to", type=non_negative_int, default=30,
                        help="largest size at which the unpruned planner is timed (seed 0)")
    parser.add_argument("--peer-planners-large", type=name_list(PEER_PLANNERS, "planners"),
                        default="prada",
                        help="the planners libPRADA runs at --large objects and more")
    parser.add_argument("--json", type=output_file, metavar="FILE",
                        help="append every call here (JSON lines)")
    parser.add_argument("--summarize", type=existing_file, nargs="+", metavar="FILE",
                        help="print the tables of calls saved with --json; measure nothing")
    parser.add_check(lambda args: (
        f"--sizes {min(args.sizes)}: the tower domain needs at least 2 objects (the table and "
        "a block)" if "tower" in args.domains and min(args.sizes) < 2 and not args.summarize
        else None))
    parser.quick(sizes="10", seeds="2")
    return parser.run(argv, run_benchmark)


def run_benchmark(run: BenchmarkRun) -> None:
    """What the benchmark measures, on the run of the options ``main`` parsed."""
    args = run.args
    if args.summarize:
        summary = summarize(read_calls(args.summarize))
        print(format_summary(summary))
        run.finish({"summary": summary})
        return
    harness = libprada_harness()
    if harness is None:
        print(not_built("libPRADA"))
    keep = None if args.json is None else (lambda row: append_json_line(args.json, row))
    rows = []
    for domain in args.domains:
        rows += measure(domain, args.sizes, args.seeds, args.planners, harness, args.large,
                        args.peer_seeds_large, args.peer_planners_large, args.timeout,
                        args.unpruned_up_to, keep=keep)
    summary = summarize(rows)
    print(format_summary(summary))
    run.finish({"libprada_built": harness is not None, "summary": summary, "calls": rows})


if __name__ == "__main__":
    sys.exit(main())
