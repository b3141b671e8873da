"""``python -m worlds <verb>``: sample feasible scene pools, label them, render them."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

from .oracle import PREDICATES, Tolerances, label, positive_rates
from .render import Camera, render, save_png
from .sampler import (
    ObjectParams,
    PoolRequest,
    ProposalParams,
    SamplingError,
    sample_pool,
)
from .scene import Table, read_pool, write_pool
from .world import TabletopWorld

STACKS = {"p_stack": 0.9, "p_lying": 0.15}


class UsageError(Exception):
    pass


def _read(path: str):
    try:
        return read_pool(path)
    except OSError as e:
        raise UsageError(f"{path}: cannot read: {e.strerror}") from None
    except ValueError as e:
        raise UsageError(str(e)) from None


def cmd_sample(args: argparse.Namespace) -> int:
    if args.count < 1 or args.objects < 0 or args.jobs < 1:
        raise UsageError("--count and --jobs must be at least 1 and --objects at least 0")
    proposal = replace(ProposalParams(), **STACKS) if args.stacks else ProposalParams()
    objects = ObjectParams(trays=args.trays, box_weight=2.0 if args.stacks else 1.0)
    request = PoolRequest(count=args.count, n_objects=args.objects, seed=args.seed,
                          table=Table(args.table[0], args.table[1]), objects=objects,
                          proposal=proposal, naive=args.naive,
                          max_proposals=args.max_proposals)
    result = sample_pool(request, jobs=args.jobs, progress=sys.stderr.isatty())
    write_pool(result.scenes, args.out)
    stats = result.stats.to_dict()
    stats["scenes_per_second"] = result.stats.accepted / max(result.stats.seconds, 1e-9)
    stats["request"] = {"count": args.count, "objects": args.objects, "trays": args.trays,
                        "seed": args.seed, "naive": args.naive, "stacks": args.stacks}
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
    scenes = _read(args.pool)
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
    scenes = _read(args.scene)
    if not 0 <= args.index < len(scenes):
        raise UsageError(f"--index {args.index} is out of range: {args.scene} holds "
                         f"{len(scenes)} scene{'s' if len(scenes) != 1 else ''}")
    camera = Camera(width=args.width, height=args.height)
    path = save_png(render(scenes[args.index], camera), args.out)
    print(path)
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m worlds",
                                     description="Physically feasible tabletop scenes.")
    sub = parser.add_subparsers(dest="verb", required=True, metavar="VERB")
    p = sub.add_parser("sample", help="sample a pool of feasible scenes (JSON lines)")
    p.add_argument("--objects", type=int, required=True, help="objects per scene (no trays)")
    p.add_argument("--count", type=int, required=True, help="scenes to sample")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", required=True, help="pool file (JSON lines)")
    p.add_argument("--jobs", type=int, default=1, help="worker processes")
    p.add_argument("--naive", action="store_true",
                   help="the naive baseline: uniform poses in a box above the table")
    p.add_argument("--trays", type=int, default=0, help="trays per scene")
    p.add_argument("--stacks", action="store_true",
                   help="favour stacks: more boxes, stacking probability 0.9")
    p.add_argument("--table", type=float, nargs=2, default=(0.8, 0.8), metavar=("W", "D"),
                   help="table width and depth in metres")
    p.add_argument("--max-proposals", type=int, default=500,
                   help="proposals per scene before giving up")
    p.add_argument("--stats-json", help="write the sampling statistics to this file")
    p.set_defaults(run=cmd_sample)

    p = sub.add_parser("label", help="the oracle's truth values for every grounding")
    p.add_argument("pool")
    p.add_argument("--predicate", required=True, choices=PREDICATES)
    p.add_argument("--json", action="store_true")
    p.set_defaults(run=cmd_label)

    p = sub.add_parser("render", help="render a scene to PNG")
    p.add_argument("scene", metavar="SCENE_OR_POOL")
    p.add_argument("--index", type=int, default=0, help="which scene of a pool")
    p.add_argument("--out", required=True)
    p.add_argument("--width", type=int, default=480)
    p.add_argument("--height", type=int, default=360)
    p.set_defaults(run=cmd_render)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.run(args)
    except (UsageError, SamplingError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
