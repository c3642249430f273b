"""``automate scenarios --task peg|tissue --count K --seed S --out DIR``: a seeded scenario suite.

Peg: ``--count 100 --seed 0`` is the standard suite (19/30/22/29 scenarios with 1/2/3/4 rings,
84 with a ring to extract, 80 needing a transfer). Tissue: ``--n 5`` (one grid size) or
``--sizes 5-15`` (``--count`` contexts for each N).
"""

from __future__ import annotations

import argparse

from core.commands._common import add_format, error, print_json


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    parser = sub.add_parser(
        "scenarios",
        help="generate a seeded suite of planning scenarios",
        description="Write a seeded suite of planning scenarios, one JSON file each.",
    )
    parser.add_argument("--task", required=True, choices=("peg", "tissue"))
    parser.add_argument("--count", type=int, default=100, help="scenarios (tissue: per grid size); default 100")
    parser.add_argument("--seed", type=int, default=0, help="default 0")
    parser.add_argument("--n", type=int, default=None, help="tissue: grid size N (default 5)")
    parser.add_argument("--sizes", default=None, metavar="A-B", help="tissue: every grid size from A to B, e.g. 5-15")
    parser.add_argument("--out", required=True, metavar="DIR", help="output directory")
    add_format(parser)
    parser.set_defaults(func=run)


def _sizes(args: argparse.Namespace) -> tuple[int, ...] | None:
    if args.sizes is None:
        return (args.n if args.n is not None else 5,)
    try:
        lo, _, hi = args.sizes.partition("-")
        a, b = int(lo), int(hi or lo)
    except ValueError:
        return None
    if not 2 <= a <= b <= 40:
        return None
    return tuple(range(a, b + 1))


def run(args: argparse.Namespace) -> int:
    from core.planning.generate import peg_suite, tissue_suite, write_suite

    if not 1 <= args.count <= 10_000:
        error("--count must be between 1 and 10000")
        return 2
    if args.task == "peg":
        if args.n is not None or args.sizes is not None:
            error("--n and --sizes are for --task tissue")
            return 2
        suite = peg_suite(args.count, args.seed)
    else:
        if args.n is not None and args.sizes is not None:
            error("give --n or --sizes, not both")
            return 2
        if args.n is not None and not 2 <= args.n <= 40:
            error("--n must be between 2 and 40")
            return 2
        sizes = _sizes(args)
        if sizes is None:
            error(f"--sizes {args.sizes!r}: expected A-B with 2 <= A <= B <= 40, e.g. 5-15")
            return 2
        suite = tissue_suite(args.count, args.seed, sizes)
    try:
        paths = write_suite(suite, args.out)
    except OSError as exc:
        error(f"{args.out}: cannot write ({exc.strerror or exc})")
        return 2
    if args.format == "json":
        print_json({"task": args.task, "out": args.out, "scenarios": [str(p) for p in paths]})
    else:
        print(f"wrote {len(paths)} {args.task} scenarios to {args.out}")
    return 0
