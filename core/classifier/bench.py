"""``automate bench classifier``: latency per sentence (cold, cached, batch of 10) and added memory.

A benchmark, not a test: it reports medians over repeats. "Cold" is the first call of a fresh
scorer in a fresh process, load included; "uncached" scores sentences the scorer has not seen;
"cached" repeats sentences it has.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time

SENTENCES = [
    "The camera identifies a ring and its target peg.",
    "If the ring is close to the first arm, the first arm reaches it; otherwise, the second arm reaches it.",
    "Then, the gripper grasps the ring.",
    "A board holds four coloured pegs and four grey pegs.",
    "The gripper lifts the tissue until the maximum height is reached.",
    "A flap of fat tissue covers a region of interest.",
    "Once the peg is reached, the gripper places the ring on it.",
    "The procedure is repeated until all rings are on their pegs.",
    "Then, the arm opens the gripper and moves to the home position.",
    "The flap is attached to the surrounding anatomy at some points.",
]


def rss_mb() -> float:
    """Resident memory of this process from /proc/self/status (Linux), in MB."""
    with open("/proc/self/status", encoding="ascii") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return float("nan")


def run_bench(repeats: int = 20) -> dict[str, float]:
    from core.classifier import TransformerScorer
    from core.classifier.encoder import quiet

    base = rss_mb()  # before torch and transformers are imported: they count as added too
    quiet()
    scorer = TransformerScorer()
    t0 = time.perf_counter()
    scorer.score([SENTENCES[0]])
    cold = time.perf_counter() - t0
    loaded = rss_mb()
    singles, batches, cached = [], [], []
    for r in range(repeats):
        fresh = [f"{s} ({r})" for s in SENTENCES]  # unseen text: no cache hit
        t0 = time.perf_counter()
        scorer.score([fresh[0]])
        singles.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        scorer.score(fresh[1:] + [f"{SENTENCES[0]} [{r}]"])
        batches.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        scorer.score([fresh[0]])
        cached.append(time.perf_counter() - t0)
    return {
        "cold_first_call_s": round(cold, 3),
        "uncached_single_ms": round(1000 * statistics.median(singles), 2),
        "uncached_batch10_ms": round(1000 * statistics.median(batches), 2),
        "uncached_batch10_per_sentence_ms": round(100 * statistics.median(batches), 2),
        "cached_single_ms": round(1000 * statistics.median(cached), 4),
        "rss_before_mb": round(base, 1),
        "rss_added_mb": round(loaded - base, 1),
        "rss_after_mb": round(rss_mb(), 1),
        "repeats": repeats,
    }


def register(kinds: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = kinds.add_parser("classifier", help="classifier latency (cold, cached) and added memory")
    p.add_argument("--repeats", type=int, default=20, help="repeats per measurement; medians are reported")
    p.add_argument("--format", choices=("text", "json"), default="text")
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    from core.classifier import WeightsError
    from core.commands._common import error

    try:
        res = run_bench(max(1, args.repeats))
    except WeightsError as exc:
        error(str(exc))
        return 2
    if args.format == "json":
        sys.stdout.write(json.dumps(res, indent=2) + "\n")
    else:
        for k, v in res.items():
            sys.stdout.write(f"{k:36} {v}\n")
    return 0
