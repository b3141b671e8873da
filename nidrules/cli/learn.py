"""``nidrules learn``: a rule set from transitions (Pasula et al. 2007)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from cliargs import existing_file, output_file, write_atomic, write_output

from ..printer import format_rules
from .common import add_learner_options, dataset


def add_learn(sub) -> None:
    from ..learning import CONCEPT_MODES

    p = sub.add_parser("learn", help="learn a rule set from transitions (Pasula et al. 2007)")
    p.add_argument("data", metavar="DATA", type=existing_file, help="transitions")
    p.add_argument("-o", "--output", required=True, metavar="RULES", type=output_file,
                   help="where to write the rules")
    add_learner_options(p)
    p.add_argument("--log", metavar="FILE", type=output_file,
                   help="JSON log of the score after every step")
    p.add_argument("--libprada", action="store_true",
                   help="learn only rules libPRADA reads (every reference folds into the "
                        "context, where a positive literal binds it)")
    p.add_argument("--concepts", choices=CONCEPT_MODES, default="given",
                   help="given: learn over the declared predicates; invent: also invent "
                        "concepts (derived predicates, written as derived declarations)")
    p.set_defaults(run=cmd_learn)


def cmd_learn(args: argparse.Namespace) -> int:
    from ..learning import learn_rules

    data = dataset(args)
    log_rows = []

    def on_step(entry):  # the log ends with the score of the rules written (rounded)
        log_rows.append(vars(entry))
        if args.log:  # written as it goes, so an interrupted search keeps its log
            write_atomic(Path(args.log), json.dumps(log_rows, indent=1))

    result = learn_rules(data.transitions(), data.signature, alpha=args.alpha, p_min=args.pmin,
                         p_min_default=args.pmin_default, criterion=args.criterion,
                         progress=sys.stderr.isatty(), on_step=on_step, libprada=args.libprada,
                         concepts=args.concepts)
    write_output(args.output, format_rules(result.rules))
    print(f"learned {len(result.rules)} rules from {len(data)} transitions in "
          f"{result.seconds:.1f} s: score {result.score:.3f} ({result.candidates_scored} rule "
          f"sets scored); wrote {args.output}", file=sys.stderr)
    return 0
