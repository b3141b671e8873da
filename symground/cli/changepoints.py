"""``python -m symground changepoints``: change-point probabilities of a signal (CSV)."""

from __future__ import annotations

import argparse
import json

import numpy as np

from cliargs import existing_file, number, png_file

from ..joints.changepoints import changepoint_probabilities, most_likely_segmentation
from ..joints.signals import plot_signal, read_signal

OPEN_UNIT = number(float, 0.0, 1.0, low_open=True, high_open=True)


def add_changepoints(sub) -> None:
    p = sub.add_parser("changepoints", help="change-point probabilities of a signal (CSV)")
    p.add_argument("signal", metavar="SIGNAL.csv", type=existing_file,
                   help="one column of numbers (a header line is allowed)")
    p.add_argument("--likelihood", choices=("normal-gamma", "bayescd"), default="normal-gamma",
                   help="segment likelihood")
    p.add_argument("--prior-p", type=OPEN_UNIT, default=None,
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


def cmd_changepoints(args: argparse.Namespace) -> int:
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
