"""``nidrules score``: the log likelihood, penalty and score of a rule set on transitions."""

from __future__ import annotations

import argparse
import json

from cliargs import existing_file, read_text

from .. import libprada
from .common import add_learner_options, dataset, load_rules


def add_score(sub) -> None:
    p = sub.add_parser("score", help="log likelihood, penalty and score of rules on data")
    p.add_argument("rules", metavar="RULES", type=existing_file, help="a rule file")
    p.add_argument("data", metavar="DATA", type=existing_file, help="transitions")
    add_learner_options(p)
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(run=cmd_score)


def cmd_score(args: argparse.Namespace) -> int:
    from ..learning import score_rules

    data = dataset(args)
    if args.source == "libprada":
        rules = libprada.read_rules(read_text(args.rules), args.rules, data.signature)
    else:
        rules = load_rules(args.rules)
    result = score_rules(rules, data.transitions(), args.alpha, args.pmin, args.pmin_default,
                         args.criterion)
    if args.json:
        print(json.dumps(result))
    else:
        print(" ".join(f"{k}={v:.6g}" if isinstance(v, float) else f"{k}={v}"
                       for k, v in result.items()))
    return 0
