"""``automate classify``: P(procedural) for each sentence of the given files, from the trained classifier."""

from __future__ import annotations

import argparse
import re
import sys
from typing import Any

from core.commands._common import add_format, error, print_json, read_files

_FALLBACK_END = re.compile(r"(?<=[.!?])\s+")


def sentences_of(text: str) -> list[str]:
    """The pipeline's rule-based segmenter; a plain end-of-sentence split if it is not available."""
    try:
        from core.document import segment
    except ImportError:  # pragma: no cover - only before the pipeline lands
        return [s.strip() for p in re.split(r"\n\s*\n", text) for s in _FALLBACK_END.split(p) if s.strip()]
    return [s.text for s in segment(text)[1]]


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser(
        "classify",
        help="score sentences as procedural or not with the trained classifier",
        description="Print P(procedural) for every sentence of each FILE (all-MiniLM-L6-v2 + adapters trained on SPKS).",
    )
    p.add_argument("files", nargs="+", metavar="FILE")
    p.add_argument("--lines", action="store_true", help="each non-empty line is one sentence (no segmentation)")
    p.add_argument(
        "--threshold", type=float, default=0.5, help="score at or above which a sentence is procedural (default 0.5)"
    )
    p.add_argument("--weights", metavar="DIR", help="weights directory (default: the shipped core/classifier/weights)")
    add_format(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from core.classifier import TransformerScorer, WeightsError

    status = 0
    items: list[tuple[str, str]] = []  # (file, sentence)
    for loaded in read_files(args.files):
        if isinstance(loaded, Exception):
            error(str(loaded))
            status = 1
            continue
        if args.lines:
            sents = [line.strip() for line in loaded.text.split("\n") if line.strip()]
        else:
            sents = sentences_of(loaded.text)
        items.extend((loaded.path, s) for s in sents)
    if not items:
        if status == 0 and args.format == "json":
            print_json({"sentences": []})
        return status
    scorer = TransformerScorer(args.weights)
    try:
        scores = scorer.score([s for _, s in items])
    except WeightsError as exc:
        error(str(exc))
        return 2
    rows: list[dict[str, Any]] = [
        {"text": s, "procedural": sc >= args.threshold, "score": round(sc, 4), "file": f}
        for (f, s), sc in zip(items, scores)
    ]
    if args.format == "json":
        print_json({"sentences": rows})
    else:
        many = len(args.files) > 1
        out = sys.stdout
        for r in rows:
            tag = "procedural " if r["procedural"] else "descriptive"
            prefix = f"{r['file']}: " if many else ""
            out.write(f"{prefix}{r['score']:.3f}  {tag}  {r['text']}\n")
    return status
