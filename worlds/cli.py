"""``python -m worlds <verb>``: sample feasible scene pools, label them, render them."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

from cliargs import (
    ConfigError,
    Parser,
    existing_file,
    jobs,
    non_negative_int,
    number,
    output_file,
    png_file,
    positive_int,
    run_command,
)

from .oracle import PREDICATES, Tolerances, label, positive_rates
from .render import Camera, render, save_png
from .sampler import (
    METHODS,
    ObjectParams,
    PoolRequest,
    ProposalParams,
    sample_pool,
)
from .scene import Table, read_pool, write_pool
from .world import TabletopWorld

STACKS = {"p_stack": 0.9, "p_lying": 0.15}
pixels = number(int, 1, 4096)
metres = number(float, 0.05, 10.0)


def cmd_sample(args: argparse.Namespace) -> int:
    proposal = replace(ProposalParams(), **STACKS) if args.stacks else ProposalParams()
    objects = ObjectParams(trays=args.trays, box_weight=2.0 if args.stacks else 1.0)
    request = PoolRequest(count=args.count, n_objects=args.objects, seed=args.seed,
                          table=Table(args.table[0], args.table[1]), objects=objects,
                          proposal=proposal, method=args.method,
                          max_proposals=args.max_proposals)
    result = sample_pool(request, jobs=args.jobs, progress=sys.stderr.isatty())
    write_pool(result.scenes, args.out)
    stats = result.stats.to_dict()
    stats["scenes_per_second"] = result.stats.accepted / max(result.stats.seconds, 1e-9)
    stats["request"] = {"count": args.count, "objects": args.objects, "trays": args.trays,
                        "seed": args.seed, "method": args.method, "stacks": args.stacks}
    stats["positive_rates"] = positive_rates(result.scenes)
    if args.stats_json:
        Path(args.stats_json).write_text(json.dumps(stats, indent=2))
    print(f"wrote {len(result.scenes)} scenes to {args.out}: {stats['proposals']} proposals, "
          f"acceptance {stats['acceptance_rate']:.2f}, "
          f"{stats['scenes_per_second']:.0f} scenes/s", file=sys.stderr)
    for p, r in stats["positive_rates"].items():
        if r["groundings"]:
            print(f"  {p:8s} {r['positive_rate']:.3f} of {r['groundings']} groundings",
                  file=sys.stderr)
    return 0


def cmd_label(args: argparse.Namespace) -> int:
    scenes = read_pool(args.pool)
    tol = Tolerances()
    out = []
    with TabletopWorld() as world:
        for i, scene in enumerate(scenes):
            values = label(world, scene, args.predicate, tol)
            out.append({"scene": i, "groundings": len(values),
                        "true": [list(k) for k, v in values.items() if v]})
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        for row in out:
            true = ", ".join(f"{args.predicate}({', '.join(k)})" for k in row["true"])
            print(f"scene {row['scene']}: {true or 'none'}")
    return 0


def cmd_render(args: argparse.Namespace) -> int:
    scenes = read_pool(args.scene)
    if not 0 <= args.index < len(scenes):
        raise ConfigError(f"--index {args.index} is out of range: {args.scene} holds "
                         f"{len(scenes)} scene{'s' if len(scenes) != 1 else ''}")
    camera = Camera(width=args.width, height=args.height)
    path = save_png(render(scenes[args.index], camera), args.out)
    print(path)
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = Parser(prog="python -m worlds", description="Physically feasible tabletop scenes.")
    sub = parser.add_subparsers(dest="verb", required=True, metavar="VERB")
    p = sub.add_parser("sample", help="sample a pool of feasible scenes (JSON lines)")
    p.add_argument("--objects", type=positive_int, required=True,
                   help="objects per scene (no trays)")
    p.add_argument("--count", type=positive_int, required=True, help="scenes to sample")
    p.add_argument("--seed", type=non_negative_int, default=0, help="random seed")
    p.add_argument("--out", required=True, type=output_file, help="pool file (JSON lines)")
    p.add_argument("--jobs", type=jobs, default=1,
                   help="worker processes (at most the machine's cores)")
    p.add_argument("--method", choices=METHODS, default="proposal",
                   help="proposal: stacks, lying objects, trays; the baselines resting "
                        "(objects standing at random x-y and yaw) and naive (uniform poses in "
                        "a box above the table)")
    p.add_argument("--trays", type=non_negative_int, default=0, help="trays per scene")
    p.add_argument("--stacks", action="store_true",
                   help="favour stacks: more boxes, stacking probability 0.9")
    p.add_argument("--table", type=metres, nargs=2, default=(0.8, 0.8), metavar=("W", "D"),
                   help="table width and depth in metres")
    p.add_argument("--max-proposals", type=positive_int, default=500,
                   help="proposals per scene before giving up")
    p.add_argument("--stats-json", type=output_file,
                   help="write the sampling statistics to this file")
    p.set_defaults(run=cmd_sample)

    p = sub.add_parser("label", help="the oracle's truth values for every grounding")
    p.add_argument("pool", type=existing_file, help="a scene or a pool of scenes")
    p.add_argument("--predicate", required=True, choices=PREDICATES, help="the predicate")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(run=cmd_label)

    p = sub.add_parser("render", help="render a scene to PNG")
    p.add_argument("scene", metavar="SCENE_OR_POOL", type=existing_file,
                   help="a scene or a pool of scenes")
    p.add_argument("--index", type=non_negative_int, default=0, help="which scene of a pool")
    p.add_argument("--out", required=True, type=png_file, help="the PNG to write")
    p.add_argument("--width", type=pixels, default=480, help="image width in pixels")
    p.add_argument("--height", type=pixels, default=360, help="image height in pixels")
    p.set_defaults(run=cmd_render)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    # a scene file's contents exit 1 (FILE:LINE:COL: error: ...), an unusable value 2
    return run_command(build_parser(), argv)
