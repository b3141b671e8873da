"""How well the learner recovers known rule sets.

A domain is a true rule set and the states episodes start from: a built-in name
(:data:`DOMAINS`, files in ``nidrules/examples``), a user's rule file (with its start
states, or ``RULES:STATES``), or ``pddlgym:NAME``, a pddlgym domain shipped with its
problems (:mod:`nidrules.ppddl.gym`: its training problems' initial states are the starts).
For a seed, the training transitions of every size N are the first N of one stream of
random-action episodes of 20 steps (each from a start state drawn at random), so that a
larger N sees everything a smaller one saw; the held-out transitions are drawn apart, the
same for every N. The learned rules are measured by

* the held-out log likelihood per transition, log P(s' | s, a) with the learner's p_min, next
  to the true rules' on the same transitions (their difference is the gap),
* the exact total-variation distance between the learned and the true successor distributions
  at each held-out (s, a), 1/2 (sum_s' |P_learned(s') - P_true(s')| + |noise_l - noise_t|),
  both computed by enumerating outcomes, with the noise outcome counted as one more outcome,

plus the number of rules and literals and the learning time (wall clock, and the
process's CPU time, which other load on the machine does not inflate). :func:`summarize`
gives the mean and standard deviation over seeds, :func:`targets` the learner's two targets
per domain (close to the true rules from a few hundred transitions on, never worse with
more), :func:`concept_targets` the target of invented concepts (about as good as the
concepts given).

Every built-in domain has a primitive-only variant, ``NAME-primitive``: the same true rules
and data, but the learner is given only the primitive predicates (every derived symbol
withheld). ``concepts`` is the learner's (:data:`nidrules.learning.CONCEPT_MODES`): ``given``
learns over the symbols it is given, ``invent`` invents more.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from cliargs import Diagnostic, FileError

from .data import Transition
from .examples import example_path
from .learning import (
    DEFAULT_ALPHA,
    DEFAULT_CRITERION,
    DEFAULT_P_MIN_DEFAULT,
    learn_rules,
    log_likelihood,
)
from .logic import State
from .parser import load
from .printer import format_rules
from .rollout import RandomExplorer, explore_rule_set
from .rules import DEFAULT_P_MIN, RuleSet
from .signature import Signature

DOMAINS = {"robot": ("robot.nid", "robot_state.nid"),
           "slippery": ("slippery.nid", "slippery_state.nid"),
           "exploding": ("exploding.nid", "exploding_state.nid"),
           "robot4": ("robot4.nid", "robot4_state.nid"),
           "robot4-10": ("robot4.nid", "robot4_10_state.nid"),
           "robot4-20": ("robot4.nid", "robot4_20_state.nid"),
           "tableset": ("tableset.nid", "tableset_state.nid"),
           "tableset-10": ("tableset.nid", "tableset_10_state.nid"),
           "tableset-20": ("tableset.nid", "tableset_20_state.nid")}
EVALUATION = ("robot4", "robot4-10", "robot4-20", "tableset", "tableset-10", "tableset-20")
PDDLGYM = "pddlgym:"  # the prefix of a pddlgym domain shipped with its problems
PRIMITIVE = "-primitive"  # the suffix of a domain whose derived symbols the learner is not given
CONCEPT_GAP = 0.03  # invented concepts within this of the concepts given ...
CONCEPT_N = 1000  # ... at this many training transitions
EPISODE = 20
GAP_TARGET = 0.02  # within this of the true rules' held-out log likelihood ...
GAP_FROM = 300  # ... from this many training transitions on


@dataclass(frozen=True)
class Domain:
    """True rules and the states that episodes start from."""

    name: str
    rules: RuleSet
    starts: tuple[State, ...]
    primitive: bool = False  # the learner is given the primitive symbols only

    @property
    def learning_signature(self) -> Signature:
        """What the learner is told: the rules' signature, or its primitive part."""
        sig = self.rules.signature
        return Signature(sig.declarations, (), sig.origins) if self.primitive else sig


def domain_list(text: str) -> list[str]:
    """An argparse type: comma-separated domains, each once: built-in names, rule files or
    RULES:STATES pairs (files that exist; read before any work)."""
    specs = [d.strip() for d in text.split(",") if d.strip()]
    if not specs:
        raise argparse.ArgumentTypeError("expected comma-separated domains, got none")
    twice = sorted({d for d in specs if specs.count(d) > 1})
    if twice:  # each would be run, and counted, twice
        raise argparse.ArgumentTypeError(f"{', '.join(twice)} given twice in {text!r}")
    for spec in specs:
        if spec.removesuffix(PRIMITIVE) in DOMAINS:
            continue
        if spec.startswith(PDDLGYM):
            _pddlgym_name(spec)
            continue
        for path in spec.split(":", 1):
            if not Path(path).is_file():
                raise argparse.ArgumentTypeError(
                    f"{spec!r} is neither a built-in domain ({', '.join(DOMAINS)}, or one "
                    f"with {PRIMITIVE}) nor a rule file ({path}: no such file)")
    return specs


def _pddlgym_name(spec: str) -> str:
    """The NAME of ``pddlgym:NAME``, checked against the shipped domains."""
    from .ppddl.gym import shipped_domains

    name = spec.removeprefix(PDDLGYM)
    if name not in shipped_domains():
        raise argparse.ArgumentTypeError(f"{spec!r}: no pddlgym domain {name!r} is shipped "
                                         f"with problems; expected pddlgym: and one of "
                                         f"{', '.join(shipped_domains())}")
    return name


def domain(spec: str) -> Domain:
    """A built-in domain by name (``NAME-primitive``: its primitive-only variant),
    ``pddlgym:NAME`` (its training problems' starts), or ``RULES`` (a rule file with start
    states) or ``RULES:STATES`` (start states in a second file)."""
    if spec.startswith(PDDLGYM):
        from .ppddl.gym import pddlgym_domain

        found = pddlgym_domain(spec.removeprefix(PDDLGYM))
        return Domain(spec, found.rules, tuple(p.state for p in found.train))
    base = spec.removesuffix(PRIMITIVE)
    if spec.endswith(PRIMITIVE) and base in DOMAINS:
        return replace(domain(base), name=spec, primitive=True)
    if spec in DOMAINS:
        rules_file, states_file = (str(example_path(f)) for f in DOMAINS[spec])
        name = spec
    else:
        rules_file, _, states_file = spec.partition(":")
        name = Path(rules_file).stem
    doc = load(rules_file)
    if doc.rules is None:
        raise FileError([Diagnostic(rules_file, 0, 0, "the file holds no rules")])
    starts = load(states_file, doc.rules.signature).states if states_file else doc.states
    if not starts:
        where = states_file or rules_file
        raise FileError([Diagnostic(where, 0, 0, "the file holds no state to start episodes "
                                     "from" + ("" if states_file else
                                               " (give RULES:STATES for a second file)"))])
    return Domain(name, doc.rules, tuple(starts))


def sample_transitions(dom: Domain, n: int, rng: np.random.Generator) -> list[Transition]:
    """``n`` transitions of random-action episodes of :data:`EPISODE` steps from random start
    states."""
    return [step.transition for step in explore_rule_set(dom.rules, dom.starts, n,
                                                         RandomExplorer(), rng, EPISODE)]


def successor_distance(truth: RuleSet, learned: RuleSet, t: Transition) -> float:
    a = truth.successors(t.state, t.action)
    b = learned.successors(t.state, t.action)
    pa, pb = dict(a.outcomes), dict(b.outcomes)
    explicit = sum(abs(pa.get(s, 0.0) - pb.get(s, 0.0)) for s in set(pa) | set(pb))
    return 0.5 * (explicit + abs(a.noise - b.noise))


def mean_loglik(rules: RuleSet, transitions: Sequence[Transition], p_min: float,
                p_min_default: float) -> float:
    """The log likelihood per transition (the learner's sum, :func:`log_likelihood`)."""
    return log_likelihood(rules, transitions, p_min, p_min_default) / len(transitions)


def evaluate(spec: str, size: int, seed: int, test: int = 1000, alpha: float = DEFAULT_ALPHA,
             p_min: float = DEFAULT_P_MIN, p_min_default: float = DEFAULT_P_MIN_DEFAULT,
             criterion: str = DEFAULT_CRITERION, rules_out: str | Path | None = None,
             concepts: str = "given") -> dict:
    """Learn from ``size`` transitions of a domain and measure on ``test`` held-out ones;
    ``rules_out``: where to write the learned rules; ``concepts``: the learner's."""
    dom = domain(spec)
    train = sample_transitions(dom, size, np.random.default_rng([seed, 1]))
    held_out = sample_transitions(dom, test, np.random.default_rng([seed, 0]))
    result = learn_rules(train, dom.learning_signature, alpha, p_min, p_min_default,
                         criterion=criterion, concepts=concepts)
    learned = result.rules
    if rules_out is not None:
        Path(rules_out).parent.mkdir(parents=True, exist_ok=True)
        Path(rules_out).write_text(format_rules(learned))
    ll = mean_loglik(learned, held_out, p_min, p_min_default)
    ll_true = mean_loglik(dom.rules, held_out, p_min, p_min_default)
    return {
        "domain": dom.name, "concepts": concepts, "n": size, "seed": seed,
        "loglik_learned": ll, "loglik_true": ll_true, "gap": ll - ll_true,
        "distance": float(np.mean([successor_distance(dom.rules, learned, t)
                                   for t in held_out])),
        "rules": len(learned), "literals": sum(r.size() for r in learned.rules),
        "true_rules": len(dom.rules), "seconds": result.seconds,
        "cpu_seconds": result.cpu_seconds,
    }


MEASURES = ("loglik_learned", "loglik_true", "gap", "distance", "rules", "seconds",
            "cpu_seconds")


def _series(row: dict) -> tuple[str, str]:
    """(domain, concepts) of a row (a row without ``concepts``, from a results file older
    than concept invention, learned with the concepts given)."""
    return row["domain"], row.get("concepts", "given")


def summarize(rows: Sequence[dict]) -> list[dict]:
    """Per domain, concepts and N: the number of seeds and the mean and standard deviation (over
    seeds, ``ddof=1``; 0 for one seed) of each measure."""
    out = []
    for name, concepts in dict.fromkeys(_series(r) for r in rows):
        mine = [r for r in rows if _series(r) == (name, concepts)]
        for n in sorted({r["n"] for r in mine}):
            sel = [r for r in mine if r["n"] == n]
            row: dict = {"domain": name, "concepts": concepts, "n": n, "seeds": len(sel)}
            for m in MEASURES:
                values = np.array([r.get(m, math.nan) for r in sel], dtype=float)
                row[m] = float(values.mean())
                row[f"{m}_sd"] = float(values.std(ddof=1)) if len(values) > 1 else 0.0
            out.append(row)
    return out


def targets(summary: Sequence[dict]) -> list[dict]:
    """Per domain, the learner's targets on the means over seeds: the gap to the true rules at
    most :data:`GAP_TARGET` from N = :data:`GAP_FROM` on, and the learned held-out log
    likelihood never lower at a larger N than at a smaller one."""
    out = []
    for name, concepts in dict.fromkeys(_series(r) for r in summary):
        sel = sorted((r for r in summary if _series(r) == (name, concepts)),
                     key=lambda r: r["n"])
        late = [r for r in sel if r["n"] >= GAP_FROM]
        worst = min((r["gap"] for r in late), default=math.nan)
        ll = [r["loglik_learned"] for r in sel]
        drops = [(sel[i]["n"], sel[j]["n"]) for i in range(len(sel))
                 for j in range(i + 1, len(sel)) if ll[j] < ll[i]]
        out.append({"domain": name, "concepts": concepts, "worst_gap": worst,
                    "gap_met": bool(late) and worst >= -GAP_TARGET,
                    "monotone": not drops, "drops": drops})
    return out


def concept_targets(summary: Sequence[dict]) -> list[dict]:
    """The target of invented concepts at N = :data:`CONCEPT_N`: for each series learned from a
    primitive-only variant (``NAME-primitive``), its mean gap minus that of ``NAME`` with the
    concepts given, met when at least -:data:`CONCEPT_GAP`."""
    given = {(r["domain"], r["n"]): r for r in summary if _series(r)[1] == "given"}
    out = []
    for r in summary:
        reference = given.get((r["domain"].removesuffix(PRIMITIVE), r["n"]))
        if r["n"] != CONCEPT_N or not r["domain"].endswith(PRIMITIVE) or reference is None:
            continue
        difference = r["gap"] - reference["gap"]
        out.append({"domain": r["domain"], "concepts": r["concepts"], "n": r["n"],
                    "gap": r["gap"], "given_gap": reference["gap"], "difference": difference,
                    "met": difference >= -CONCEPT_GAP})
    return out


def format_summary(summary: Sequence[dict], met: Sequence[dict],
                   concept_met: Sequence[dict] = ()) -> str:
    """The summary as a table (mean and standard deviation over seeds) and the targets."""
    lines = [f"{'domain':21s} {'concepts':8s} {'N':>5s} {'seeds':>5s}  "
             f"{'held-out ll (sd)':>17s} {'true':>7s} {'gap (sd)':>15s}  {'TV (sd)':>13s}  "
             f"{'rules (sd)':>11s}  {'seconds (sd)':>14s} {'cpu s':>6s}"]
    for r in summary:
        lines.append(
            f"{r['domain']:21s} {_series(r)[1]:8s} {r['n']:5d} {r['seeds']:5d}  "
            f"{r['loglik_learned']:8.3f} ({r['loglik_learned_sd']:.3f}) "
            f"{r['loglik_true']:7.3f} {r['gap']:+7.3f} ({r['gap_sd']:.3f})  "
            f"{r['distance']:.3f} ({r['distance_sd']:.3f})  {r['rules']:4.1f} "
            f"({r['rules_sd']:4.1f})  {r['seconds']:6.1f} ({r['seconds_sd']:5.1f}) "
            f"{r['cpu_seconds']:6.1f}")
    lines.append(f"targets (means over seeds): gap >= -{GAP_TARGET} from N = {GAP_FROM} on; "
                 f"held-out log likelihood never lower at a larger N")
    for t in met:
        drops = ", ".join(f"{a}->{b}" for a, b in t["drops"])
        gap = (f"worst gap from N = {GAP_FROM}: {t['worst_gap']:+.3f} "
               f"({'met' if t['gap_met'] else 'missed'})" if math.isfinite(t["worst_gap"])
               else f"no N >= {GAP_FROM}")
        lines.append(f"  {t['domain']:21s} {_series(t)[1]:8s} {gap}; monotone: "
                     f"{'yes' if t['monotone'] else 'no, lower at ' + drops}")
    if concept_met:
        lines.append(f"primitive-only against the concepts given at N = {CONCEPT_N}: gap "
                     f"difference >= -{CONCEPT_GAP}")
    for t in concept_met:
        lines.append(f"  {t['domain']:21s} {t['concepts']:8s} gap {t['gap']:+.3f} vs "
                     f"{t['given_gap']:+.3f} given: {t['difference']:+.3f} "
                     f"({'met' if t['met'] else 'missed'})")
    return "\n".join(lines)


def plot(summary: Sequence[dict], path) -> None:
    """Held-out log likelihood (mean and one standard deviation over seeds, the true rules
    dashed) and TV distance against N, one line per domain."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for series in dict.fromkeys(_series(r) for r in summary):
        sel = sorted((r for r in summary if _series(r) == series), key=lambda r: r["n"])
        name = series[0] if series[1] == "given" else "/".join(series)
        n = np.array([r["n"] for r in sel])
        for ax, key in ((axes[0], "loglik_learned"), (axes[1], "distance")):
            mean = np.array([r[key] for r in sel])
            sd = np.array([r[f"{key}_sd"] for r in sel])
            line, = ax.plot(n, mean, "o-", label=name)
            ax.fill_between(n, mean - sd, mean + sd, color=line.get_color(), alpha=0.15)
            if key == "loglik_learned":
                ax.plot(n, [r["loglik_true"] for r in sel], "--", color=line.get_color())
    axes[0].set_ylabel("held-out log likelihood per transition\n(dashed: true rules)")
    axes[1].set_ylabel("total-variation distance to the true successors")
    for ax in axes:
        ax.set_xscale("log")
        ax.set_xlabel("training transitions")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
