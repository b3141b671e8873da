"""``nidrules outcomes``: the rule that covers an action in a state, and the exact
distribution over successor states."""

from __future__ import annotations

import argparse
import json

from cliargs import existing_file

from ..parser import parse_action
from ..printer import format_atom, format_rule
from .common import load_rules, load_state


def add_outcomes(sub) -> None:
    p = sub.add_parser("outcomes", help="the covering rule and the exact successor distribution")
    p.add_argument("rules", metavar="RULES", type=existing_file, help="a rule file")
    p.add_argument("--state", required=True, metavar="STATE", type=existing_file,
                   help="a file with one state")
    p.add_argument("--action", required=True, help="a ground action such as 'grab(a)'")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(run=cmd_outcomes)


def cmd_outcomes(args: argparse.Namespace) -> int:
    rules = load_rules(args.rules)
    state = load_state(args.state, rules.signature)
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
