"""``python -m nidrules <verb>``: check, format, convert and query rule files; sample data."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from cliargs import (
    ConfigError,
    Diagnostic,
    FileError,
    Parser,
    existing_file,
    int_list,
    jobs,
    non_negative_float,
    number,
    output_file,
    output_folder,
    positive_int,
    random_seed,
    run_command,
)

from . import libprada
from .data import Dataset
from .examples import example_path
from .logic import State
from .parser import Document, load, parse_action, parse_document, read_text
from .printer import (
    format_atom,
    format_data,
    format_document,
    format_goal,
    format_rule,
    format_rules,
    format_signature,
    format_state,
)
from .rules import RuleSet
from .signature import Signature
from .simulate import NOISE_MODELS, sample_trajectory

KINDS = ("rules", "state", "data", "symbols", "goal")
FORMATS = ("nid", "libprada", "ppddl")
unit_open_low = number(float, 0.0, 1.0, low_open=True)  # a p_min


def _nid_signature(path: str | None) -> Signature | None:
    return load(path).signature if path else None


def _symbols(path: str | None) -> Signature | None:
    """``--symbols``: libPRADA's symbols.dat or a file of ours, whichever the file is."""
    if path is None:
        return None
    text = read_text(path)
    if _detect_libprada_kind(text) == "symbols":
        return libprada.read_symbols(text, path)
    return parse_document(text, path).signature


def cmd_check(args: argparse.Namespace) -> int:
    signature = _nid_signature(args.domain)
    diagnostics: list[Diagnostic] = []
    for path in args.files:
        try:
            if not load(path, signature).items:
                diagnostics.append(Diagnostic(path, 0, 0, "the file is empty: no declarations, "
                                                          "rules, states, actions or goals"))
        except FileError as e:
            diagnostics.extend(e.diagnostics)
    if diagnostics:
        print(FileError(diagnostics).format(), file=sys.stderr)
        n = len(diagnostics)
        print(f"{n} error{'s' if n != 1 else ''}", file=sys.stderr)
        return 1
    if not args.quiet:
        print(f"ok: {len(args.files)} file{'s' if len(args.files) != 1 else ''}")
    return 0


def cmd_fmt(args: argparse.Namespace) -> int:
    if len(args.files) > 1 and not (args.check or args.write):
        raise ConfigError("several files: give --check or --write (standard output takes one)")
    signature = _nid_signature(args.domain)
    diagnostics: list[Diagnostic] = []
    untidy = []
    for path in args.files:
        text = read_text(path)
        try:
            canonical = format_document(parse_document(text, path, signature))
        except FileError as e:
            diagnostics.extend(e.diagnostics)
            continue
        if args.check or args.write:
            if text != canonical:
                untidy.append(path)
                if args.write:
                    Path(path).write_text(canonical, encoding="utf-8")
        else:
            sys.stdout.write(canonical)
    if diagnostics:
        raise FileError(diagnostics)
    for path in untidy:
        if args.write:
            print(f"reformatted {path}", file=sys.stderr)
        else:
            print(f"{path}: not in canonical form (run: python -m nidrules fmt --write "
                  f"{path})", file=sys.stderr)
    return 1 if untidy and args.check else 0


def _detect_libprada_kind(text: str) -> str:
    lines = [ln.split("#", 1)[0].strip() for ln in text.splitlines()]
    lines = [ln for ln in lines if ln]
    if any(ln.rstrip(":") == "ACTION" for ln in lines):
        return "rules"
    if lines and lines[0].split()[0] in ("0", "1", "2", "3", "4", "5"):
        return "goal"
    if lines and all(len(ln.split()) >= 4 and ln.split()[1].isdigit() for ln in lines):
        return "symbols"
    return "data" if len(lines) > 1 else "state"


def _read(args: argparse.Namespace) -> tuple[str, object, Signature]:
    """The input as (kind, value, signature), in either format; goals are a list."""
    if args.source == "nid":
        doc: Document = load(args.input, _symbols(args.symbols))
        kind = args.kind or doc.kind
        value = {"rules": doc.rules, "state": doc.states[0] if doc.states else None,
                 "data": doc.dataset() if doc.trajectories else None,
                 "symbols": doc.signature, "goal": doc.goals or None}[kind]
        if value is None:
            raise FileError([Diagnostic(args.input, 0, 0, f"the file holds no {kind}")])
        return kind, value, doc.signature
    text = read_text(args.input)
    signature = _symbols(args.symbols)
    kind = args.kind or _detect_libprada_kind(text)
    if kind == "symbols":
        sig = libprada.read_symbols(text, args.input)
        return kind, sig, sig
    reader = {"rules": libprada.read_rules, "state": libprada.read_state,
              "data": libprada.read_data, "goal": libprada.read_reward}[kind]
    value = reader(text, args.input, signature)
    sig = value.signature if isinstance(value, RuleSet | Dataset) else (signature or Signature())
    return kind, value, sig


def _goal_objects(args: argparse.Namespace, goals, signature: Signature) -> frozenset[str]:
    """The objects that number a goal for libPRADA: its state's (``--state``), else its own."""
    if args.state:
        return _load_state(args.state, signature).objects
    return frozenset().union(*(g.objects() for g in goals))


def _write(args: argparse.Namespace, kind: str, value, signature: Signature) -> str:
    if args.target == "nid":
        if kind == "rules":
            return format_rules(value)
        if kind == "state":
            return format_state(value, signature)
        if kind == "data":
            return format_data(value)
        if kind == "goal":
            return format_goal(value, signature)
        return format_signature(value) + "\n"
    if kind == "goal":
        return libprada.write_reward(value, _goal_objects(args, value, signature))
    writer: Callable = {"rules": libprada.write_rules, "state": libprada.write_state,
                        "data": libprada.write_data, "symbols": libprada.write_symbols}[kind]
    return writer(value)


def _convert_ppddl(args: argparse.Namespace) -> int:
    """``--to ppddl`` writes a folder (a domain, and a problem with ``--state``); ``--from
    ppddl`` reads a domain and optionally a problem into one NID file."""
    from .ppddl.files import export, import_files

    if args.target == "ppddl":
        if args.source != "nid":
            raise ConfigError("--to ppddl converts our files: give --from nid")
        if args.goal and not args.state:
            raise ConfigError("--goal needs --state: a PPDDL problem has both")
        _checked_output(output_folder, args.output)
        for path in export(args.input, args.output, args.state, args.goal):
            print(f"wrote {path}", file=sys.stderr)
        return 0
    if args.target != "nid":
        raise ConfigError("--from ppddl writes our language: give --to nid")
    text = import_files(args.input, args.problem)
    if args.output == "-":
        sys.stdout.write(text)
    else:
        _checked_output(output_file, args.output)
        Path(args.output).write_text(text, encoding="utf-8")
    return 0


def _checked_output(kind: Callable[[str], str], path: str) -> None:
    try:
        kind(path)
    except argparse.ArgumentTypeError as e:
        raise ConfigError(f"argument -o/--output: {e}") from None


def cmd_convert(args: argparse.Namespace) -> int:
    if args.problem and args.source != "ppddl":
        raise ConfigError("a second file (PROBLEM) is read only with --from ppddl")
    if args.goal and args.target != "ppddl":
        raise ConfigError("--goal is for --to ppddl (a PPDDL problem's goal)")
    if "ppddl" in (args.source, args.target):
        return _convert_ppddl(args)
    _checked_output(output_file, args.output)
    kind, value, signature = _read(args)
    try:
        text = _write(args, kind, value, signature)
        if args.target == "libprada" and args.source == "nid" and args.symbols_out:
            Path(args.symbols_out).write_text(libprada.write_symbols(signature))
    except ConfigError as e:  # the file says what the target format cannot
        raise FileError.at(args.input, 0, 0, str(e)) from None
    if args.output == "-":
        sys.stdout.write(text)
    else:
        Path(args.output).write_text(text)
    return 0


def cmd_outcomes(args: argparse.Namespace) -> int:
    rules = load(args.rules).rules
    if rules is None:
        raise FileError([Diagnostic(args.rules, 0, 0, "the file holds no rules")])
    state = _load_state(args.state, rules.signature)
    action = parse_action(args.action, rules.signature, objects=state.objects)
    dist = rules.successors(state, action)
    rows = []
    for successor, p in sorted(dist.outcomes, key=lambda sp: -sp[1]):
        rows.append({
            "probability": p,
            "added": sorted(format_atom(a) for a in successor.atoms - state.atoms),
            "deleted": sorted(format_atom(a) for a in state.atoms - successor.atoms),
        })
    result = {
        "action": format_atom(action),
        "rule": format_rule(dist.rule),
        "default": dist.rule.is_default,
        "substitution": dict(sorted(dist.substitution.items())),
        "outcomes": rows,
        "noise": dist.noise,
    }
    if args.json:
        print(json.dumps(result, indent=2))
        return 0
    print(f"{result['action']} is covered by"
          f"{' the default rule' if dist.rule.is_default else ''}:")
    print("\n".join("  " + line for line in result["rule"].splitlines()))
    if dist.substitution:
        print("with " + ", ".join(f"{k} = {v}" for k, v in result["substitution"].items()))
    print("successor states:")
    for row in rows:
        change = ", ".join(row["added"] + [f"not {a}" for a in row["deleted"]]) or "no change"
        print(f"  {row['probability']:.6g}: {change}")
    if dist.noise:
        print(f"  {dist.noise:.6g}: noise (any other state)")
    return 0


def _load_state(path: str, signature: Signature) -> State:
    doc = load(path, signature)
    if len(doc.states) != 1:
        raise FileError([Diagnostic(path, 0, 0, f"expected exactly one state, found "
                                                 f"{len(doc.states)}")])
    return doc.states[0]


def cmd_sample_data(args: argparse.Namespace) -> int:
    rules = load(args.rules).rules
    if rules is None:
        raise FileError([Diagnostic(args.rules, 0, 0, "the file holds no rules")])
    state = _load_state(args.state, rules.signature)
    rngs = [np.random.default_rng(s) for s in np.random.SeedSequence(args.seed).spawn(
        args.episodes)] if args.episodes > 1 else [np.random.default_rng(args.seed)]
    trajectories = tuple(sample_trajectory(rules, state, args.steps, rng, args.noise,
                                           progress=sys.stderr.isatty()) for rng in rngs)
    text = format_data(Dataset(trajectories, rules.signature))
    if args.output == "-":
        sys.stdout.write(text)
    else:
        Path(args.output).write_text(text)
        print(f"wrote {args.episodes * args.steps} transitions ({args.episodes} episode"
              f"{'s' if args.episodes != 1 else ''}) to {args.output}", file=sys.stderr)
    return 0


def cmd_demo(args: argparse.Namespace) -> int:
    """Check, format and sample the shipped robot-manipulation example."""
    rules_path, state_path = example_path("robot.nid"), example_path("robot_state.nid")
    rules = load(rules_path).rules
    state = _load_state(str(state_path), rules.signature)
    print(f"checked {rules_path.name}: {len(rules)} rules and a default rule over "
          f"{len(rules.signature.declarations)} symbols, "
          f"{len(rules.signature.derived)} derived")
    print(f"\n--- canonical form of {rules_path.name} ---")
    print(format_rules(rules), end="")
    print(f"\n--- the state in {state_path.name} ---")
    print(format_state(state), end="")
    rng = np.random.default_rng(args.seed)
    traj = sample_trajectory(rules, state, args.steps, rng)
    print(f"\n--- {args.steps} random actions (seed {args.seed}) ---")
    for i, action in enumerate(traj.actions):
        before, after = traj.states[i], traj.states[i + 1]
        rule = rules.covering(before, action).rule
        change = [format_atom(a) for a in sorted(after.atoms - before.atoms)]
        change += [f"not {format_atom(a)}" for a in sorted(before.atoms - after.atoms)]
        p = rules.likelihood(before, action, after)
        outcomes = rules.successors(before, action).outcomes
        explained = any(s.atoms == after.atoms for s, _ in outcomes)
        noise = "" if explained else "  (noise: no outcome of the rule leads here)"
        print(f"{i + 1:3d}. {format_atom(action):12s} "
              f"{'(default rule)' if rule.is_default else '':15s} "
              f"P = {p:.3g}: {', '.join(change) or 'no change'}{noise}")
    return 0


def cmd_lsp(args: argparse.Namespace) -> int:
    """Serve the language server protocol over standard input and output."""
    try:
        from .lsp.server import main as serve
    except ImportError as e:  # the optional extra is missing
        raise ConfigError(f"the language server needs pygls ({e.name} is missing): "
                         "pip install 'exploration-toolkit[lsp]'") from None
    return serve()


def _dataset(args: argparse.Namespace) -> Dataset:
    """Transitions from our data files or libPRADA's, with the symbols of ``--symbols``."""
    if args.source == "libprada":
        return libprada.read_data(read_text(args.data), args.data, _symbols(args.symbols))
    doc = load(args.data, _symbols(args.symbols))
    if not doc.trajectories:
        raise FileError([Diagnostic(args.data, 0, 0, "the file holds no transitions")])
    return doc.dataset()


def cmd_learn(args: argparse.Namespace) -> int:
    from .learning import learn_rules

    data = _dataset(args)
    log_rows = []

    def on_step(entry):  # the log ends with the score of the rules written (rounded)
        log_rows.append(vars(entry))
        if args.log:  # written as it goes, so an interrupted search keeps its log
            Path(args.log).write_text(json.dumps(log_rows, indent=1))

    result = learn_rules(data.transitions(), data.signature, alpha=args.alpha, p_min=args.pmin,
                         p_min_default=args.pmin_default, criterion=args.criterion,
                         progress=sys.stderr.isatty(), on_step=on_step, libprada=args.libprada,
                         concepts=args.concepts)
    Path(args.output).write_text(format_rules(result.rules))
    print(f"learned {len(result.rules)} rules from {len(data)} transitions in "
          f"{result.seconds:.1f} s: score {result.score:.3f} ({result.candidates_scored} rule "
          f"sets scored); wrote {args.output}", file=sys.stderr)
    return 0


def cmd_score(args: argparse.Namespace) -> int:
    from .learning import score_rules

    data = _dataset(args)
    if args.source == "libprada":
        rules = libprada.read_rules(read_text(args.rules), args.rules, data.signature)
    else:
        rules = load(args.rules).rules
        if rules is None:
            raise FileError([Diagnostic(args.rules, 0, 0, "the file holds no rules")])
    result = score_rules(rules, data.transitions(), args.alpha, args.pmin, args.pmin_default,
                         args.criterion)
    if args.json:
        print(json.dumps(result))
    else:
        print(" ".join(f"{k}={v:.6g}" if isinstance(v, float) else f"{k}={v}"
                       for k, v in result.items()))
    return 0


def domain_list(text: str) -> list[str]:
    """Comma-separated domains: built-in names, rule files or RULES:STATES pairs (files that
    exist; read before any work)."""
    from .evaluation import DOMAINS, PRIMITIVE

    specs = [d.strip() for d in text.split(",") if d.strip()]
    if not specs:
        raise argparse.ArgumentTypeError("expected comma-separated domains, got none")
    for spec in specs:
        if spec.removesuffix(PRIMITIVE) in DOMAINS:
            continue
        for path in spec.split(":", 1):
            if not Path(path).is_file():
                raise argparse.ArgumentTypeError(
                    f"{spec!r} is neither a built-in domain ({', '.join(DOMAINS)}, or one "
                    f"with {PRIMITIVE}) nor a rule file ({path}: no such file)")
    return specs


def concept_modes(text: str) -> list[str]:
    """Comma-separated concept modes of the learner (each one of ``CONCEPT_MODES``)."""
    from .learning import CONCEPT_MODES

    modes = list(dict.fromkeys(m.strip() for m in text.split(",") if m.strip()))
    wrong = [m for m in modes if m not in CONCEPT_MODES]
    if not modes or wrong:
        raise argparse.ArgumentTypeError(
            f"expected comma-separated {' or '.join(CONCEPT_MODES)}, got {text!r}")
    return modes


def seeds_at(text: str) -> dict[int, int]:
    """``N=K,...``: K seeds at size N (each at least 1)."""
    out: dict[int, int] = {}
    for part in (p.strip() for p in text.split(",") if p.strip()):
        size, _, count = part.partition("=")
        try:
            n, k = int(size), int(count)
        except ValueError:
            n = k = 0
        if n < 1 or k < 1:
            raise argparse.ArgumentTypeError(f"expected N=K (whole numbers of at least 1), "
                                             f"got {part!r}")
        out[n] = k
    return out


def _evaluate_run(spec: str, n: int, seed: int, concepts: str, args: argparse.Namespace,
                  out: Path, name: str) -> dict:
    """One learning run, kept in ``out/runs`` (reused when the options match) with its rules
    in ``out/rules``."""
    from .evaluation import evaluate

    options = {"test": args.test, "alpha": args.alpha, "pmin": args.pmin,
               "pmin_default": args.pmin_default, "criterion": args.criterion}
    stem = f"{name}-n{n}-s{seed}" + ("" if concepts == "given" else f"-{concepts}")
    kept = out / "runs" / f"{stem}.json"
    if kept.is_file():
        row = json.loads(kept.read_text())
        if row.get("options") == options:
            return row
    row = evaluate(spec, n, seed, args.test, args.alpha, args.pmin, args.pmin_default,
                   args.criterion, rules_out=out / "rules" / f"{stem}.nid", concepts=concepts)
    row["options"] = options
    kept.parent.mkdir(parents=True, exist_ok=True)
    kept.write_text(json.dumps(row, indent=1))
    return row


def cmd_evaluate(args: argparse.Namespace) -> int:
    import csv

    from joblib import Parallel, delayed

    from .evaluation import (
        concept_targets,
        domain,
        format_summary,
        plot,
        summarize,
        targets,
    )

    names = {spec: domain(spec).name for spec in args.domains}  # every file read first
    if len(set(names.values())) < len(names):
        raise ConfigError("--domains: two domains have the same name; rename a file")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    unknown = sorted(set(args.seeds_at) - set(args.sizes))
    if unknown:
        raise ConfigError(f"--seeds-at: {', '.join(map(str, unknown))} is not one of --sizes "
                         f"({', '.join(map(str, args.sizes))})")
    tasks = sorted(((s, n, k, c) for s in args.domains for c in args.concepts
                    for n in args.sizes
                    for k in range(args.seed, args.seed + args.seeds_at.get(n, args.seeds))),
                   key=lambda j: -j[1])  # the longest first
    rows = Parallel(n_jobs=args.jobs)(delayed(_evaluate_run)(s, n, k, c, args, out, names[s])
                                      for s, n, k, c in tasks)
    rows = sorted(rows, key=lambda r: (list(names.values()).index(r["domain"]),
                                       args.concepts.index(r["concepts"]), r["n"], r["seed"]))
    fields = [k for k in rows[0] if k != "options"]
    with open(out / "results.csv", "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=fields, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    summary = summarize(rows)
    met, concept_met = targets(summary), concept_targets(summary)
    with open(out / "summary.csv", "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(summary[0]))
        writer.writeheader()
        writer.writerows(summary)
    (out / "summary.json").write_text(json.dumps({"summary": summary, "targets": met,
                                                  "concept_targets": concept_met}, indent=1))
    plot(summary, out / "learner.png")
    print(format_summary(summary, met, concept_met))
    print(f"wrote {out}/results.csv, summary.csv, summary.json, learner.png, rules/, runs/")
    return 0


def _score_options(p: argparse.ArgumentParser) -> None:
    from .learning import CRITERIA, DEFAULT_ALPHA, DEFAULT_CRITERION, DEFAULT_P_MIN_DEFAULT
    from .rules import DEFAULT_P_MIN

    p.add_argument("--alpha", type=non_negative_float, default=DEFAULT_ALPHA,
                   help="penalty per literal")
    p.add_argument("--pmin", type=unit_open_low, default=DEFAULT_P_MIN,
                   help="the noise outcome's probability of a state")
    p.add_argument("--pmin-default", type=unit_open_low, default=DEFAULT_P_MIN_DEFAULT,
                   help="p_min of the default rule")
    p.add_argument("--criterion", choices=CRITERIA, default=DEFAULT_CRITERION,
                   help="the log likelihood of the score: leave-one-out (each rule's examples "
                        "predicted by its other examples) or Pasula et al.'s maximum "
                        "likelihood")


def _learner_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--from", dest="source", choices=("nid", "libprada"), default="nid",
                   help="format of the files")
    p.add_argument("--symbols", metavar="FILE", type=existing_file,
                   help="declarations: libPRADA's symbols.dat, or a file of ours")
    _score_options(p)


def build_parser() -> argparse.ArgumentParser:
    from .learning import CONCEPT_MODES

    parser = Parser(
        prog="python -m nidrules",
        description="Noisy indeterministic deictic (NID) rules: check, format, convert, query, "
                    "sample and learn.")
    sub = parser.add_subparsers(dest="verb", required=True, metavar="VERB")

    p = sub.add_parser("check", help="validate rule, state, data and goal files")
    p.add_argument("files", nargs="+", metavar="FILE", type=existing_file,
                   help="files to check")
    p.add_argument("--domain", metavar="FILE", type=existing_file,
                   help="a file whose declarations the others are checked against")
    p.add_argument("-q", "--quiet", action="store_true", help="print nothing when all is well")
    p.set_defaults(run=cmd_check)

    p = sub.add_parser("fmt", help="print a file in canonical form")
    p.add_argument("files", nargs="+", metavar="FILE", type=existing_file,
                   help="the file to format (several with --check or --write)")
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--check", action="store_true",
                      help="print nothing; exit 1 if a file is not canonical")
    mode.add_argument("--write", action="store_true",
                      help="rewrite the files that are not canonical in place (exit 0)")
    p.add_argument("--domain", metavar="FILE", type=existing_file,
                   help="declarations for the file")
    p.set_defaults(run=cmd_fmt)

    p = sub.add_parser("convert", help="convert between our language, libPRADA 1.2 files and "
                                       "PPDDL")
    p.add_argument("--from", dest="source", choices=FORMATS, required=True,
                   help="format of IN")
    p.add_argument("--to", dest="target", choices=FORMATS, required=True,
                   help="format of OUT")
    p.add_argument("input", metavar="IN", type=existing_file,
                   help="the file to convert (--from ppddl: the domain)")
    p.add_argument("problem", nargs="?", metavar="PROBLEM", type=existing_file,
                   help="--from ppddl: a problem of the domain (its objects, initial state "
                        "and goal are written after the rules)")
    p.add_argument("-o", "--output", required=True, metavar="OUT",
                   help="where to write; '-' for stdout; --to ppddl: a folder for "
                        "domain.pddl and problem.pddl")
    p.add_argument("--kind", choices=KINDS, help="what IN holds (detected when not given)")
    p.add_argument("--symbols", metavar="FILE", type=existing_file,
                   help="the symbols of IN: libPRADA's symbols.dat, or a file of ours")
    p.add_argument("--state", metavar="FILE", type=existing_file,
                   help="for a goal written for libPRADA: the state whose objects number it; "
                        "--to ppddl: the problem's initial state")
    p.add_argument("--goal", metavar="FILE", type=existing_file,
                   help="--to ppddl: a goal file for the problem (with --state)")
    p.add_argument("--symbols-out", metavar="FILE", type=output_file,
                   help="when writing libPRADA, also write the symbols to FILE")
    p.set_defaults(run=cmd_convert)

    p = sub.add_parser("outcomes", help="the covering rule and the exact successor distribution")
    p.add_argument("rules", metavar="RULES", type=existing_file, help="a rule file")
    p.add_argument("--state", required=True, metavar="STATE", type=existing_file,
                   help="a file with one state")
    p.add_argument("--action", required=True, help="a ground action such as 'grab(a)'")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(run=cmd_outcomes)

    p = sub.add_parser("sample-data", help="random-action transitions from a rule set")
    p.add_argument("rules", metavar="RULES", type=existing_file, help="a rule file")
    p.add_argument("--state", required=True, metavar="STATE", type=existing_file,
                   help="the start state")
    p.add_argument("--steps", type=positive_int, required=True, metavar="N",
                   help="actions per episode")
    p.add_argument("--episodes", type=positive_int, default=1, metavar="K",
                   help="episodes, each from the start state")
    p.add_argument("--seed", type=random_seed, default=0, help="random seed")
    p.add_argument("--noise", choices=tuple(NOISE_MODELS), default="flip",
                   help="what a noise outcome does: flip one random atom that some rule "
                        "outcome changes, or keep the state")
    p.add_argument("-o", "--output", required=True, metavar="DATA", type=output_file,
                   help="where to write; '-' for stdout")
    p.set_defaults(run=cmd_sample_data)

    p = sub.add_parser("learn", help="learn a rule set from transitions (Pasula et al. 2007)")
    p.add_argument("data", metavar="DATA", type=existing_file, help="transitions")
    p.add_argument("-o", "--output", required=True, metavar="RULES", type=output_file,
                   help="where to write the rules")
    _learner_options(p)
    p.add_argument("--log", metavar="FILE", type=output_file,
                   help="JSON log of the score after every step")
    p.add_argument("--libprada", action="store_true",
                   help="learn only rules libPRADA reads (every reference folds into the "
                        "context, where a positive literal binds it)")
    p.add_argument("--concepts", choices=CONCEPT_MODES, default="given",
                   help="given: learn over the declared predicates; invent: also invent "
                        "concepts (derived predicates, written as derived declarations)")
    p.set_defaults(run=cmd_learn)

    p = sub.add_parser("score", help="log likelihood, penalty and score of rules on data")
    p.add_argument("rules", metavar="RULES", type=existing_file, help="a rule file")
    p.add_argument("data", metavar="DATA", type=existing_file, help="transitions")
    _learner_options(p)
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(run=cmd_score)

    from .evaluation import EVALUATION

    p = sub.add_parser("evaluate", help="learn known domains from N transitions and compare "
                                        "with their true rules")
    p.add_argument("--domains", type=domain_list, default=",".join(EVALUATION),
                   help="comma-separated domains: built-in names, rule files holding start "
                        "states, or RULES:STATES")
    p.add_argument("--sizes", type=int_list, default="25,100,300,1000,3000",
                   help="training sizes N")
    p.add_argument("--seeds", type=positive_int, default=5,
                   help="seeds per size (--seed, --seed + 1, ...)")
    p.add_argument("--seeds-at", type=seeds_at, default={}, metavar="N=K,...",
                   help="fewer (or more) seeds at some sizes, e.g. 3000=2")
    p.add_argument("--seed", type=random_seed, default=0, help="the first seed")
    p.add_argument("--test", type=positive_int, default=1000, help="held-out transitions")
    p.add_argument("--concepts", type=concept_modes, default="given",
                   help="comma-separated: given (learn over the symbols the domain gives; "
                        "NAME-primitive domains give only primitive ones), invent (invent "
                        "concepts too)")
    p.add_argument("--jobs", type=jobs, default=2,
                   help="worker processes (at most the machine's cores)")
    p.add_argument("--out", required=True, type=output_folder,
                   help="output folder (finished runs in it are kept and reused)")
    _score_options(p)
    p.set_defaults(run=cmd_evaluate, resumable=True)

    p = sub.add_parser("lsp", help="a language server for .nid files (stdio; needs the lsp "
                                   "extra)")
    p.set_defaults(run=cmd_lsp)

    p = sub.add_parser("demo", help="check, format and sample the shipped example")
    p.add_argument("--seed", type=random_seed, default=0, help="random seed")
    p.add_argument("--steps", type=positive_int, default=10, help="random actions")
    p.set_defaults(run=cmd_demo)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    return run_command(build_parser(), argv)
