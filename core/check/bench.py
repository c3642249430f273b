"""``automate bench check``: how fast the checker answers, cold, warm and after a one-character edit.

The figures the editor depends on: a full cold check of a 200-sentence document (a fresh process,
model loading included), a warm one (model loaded, empty caches), and the re-analysis after a
one-character edit in that document through :class:`~core.session.AnalysisSession` (p50 / p95
after warm-up). The document is built from the shipped texts, with the objects varied so that no
two sentences are the same text (a repeated sentence would be a cache hit).
"""

from __future__ import annotations

import argparse
import json
import random
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

TEXTS = Path(__file__).resolve().parent.parent.parent / "texts"
_COLOURS = ["red", "green", "blue", "yellow", "grey", "white", "black", "orange", "purple", "pink", "brown", "small"]


def document(sentences: int = 200, texts_dir: Path = TEXTS) -> str:
    """A procedure of ``sentences`` sentences: one shipped setup, then varied shipped steps."""
    from core.document import segment

    # the texts whose setup docks grippers, so that every agent of the steps is declared
    texts = [p for p in sorted(texts_dir.glob("*.txt")) if "gripper" in p.read_text(encoding="utf-8").split("\n\n")[0]]
    if not texts:
        raise FileNotFoundError(f"no procedure texts with grippers in {texts_dir}")
    setup = texts[0].read_text(encoding="utf-8").split("\n\n")[0]
    steps: list[str] = []
    for path in texts:
        text = path.read_text(encoding="utf-8")
        paras, sents = segment(text)
        steps.extend(s.text for s in sents if s.paragraph >= 2)
    body: list[str] = []
    k = 0
    while len(body) < sentences - 2:
        colour = _COLOURS[(k // len(steps)) % len(_COLOURS)]
        s = steps[k % len(steps)]
        if k >= len(steps):
            s = s.replace("the ring", f"the {colour} ring").replace("the tissue", f"the {colour} tissue")
            s = s.replace("the needle", f"the {colour} needle").replace("the point", f"the {colour} point")
            if s == steps[k % len(steps)]:
                s = s.rstrip(".") + f" near the {colour} marker {k}."
        body.append(s)
        k += 1
    paragraphs = [setup, "A board holds four coloured pegs and four grey pegs."]
    for i in range(0, len(body), 8):
        paragraphs.append(" ".join(body[i : i + 8]))
    return "\n\n".join(paragraphs) + "\n"


def _percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(q * (len(ordered) - 1))))]


def _cold(path: Path, runs: int) -> list[float]:
    """Wall time of ``automate check FILE`` in a fresh process: start-up, imports, model, check."""
    out = []
    for _ in range(runs):
        t = time.perf_counter()
        proc = subprocess.run(
            [sys.executable, "-m", "core.cli", "check", str(path), "--format", "json"], capture_output=True, text=True
        )
        out.append(time.perf_counter() - t)
        if proc.returncode not in (0, 1):
            raise RuntimeError(f"automate check failed: {proc.stderr.strip()}")
    return out


def measure(sentences: int = 200, edits: int = 200, cold_runs: int = 3, seed: int = 0) -> dict[str, Any]:
    import tempfile

    from core.check import check
    from core.document import segment
    from core.pipeline import Analyzer
    from core.session import AnalysisSession

    text = document(sentences)
    n_sent = len(segment(text)[1])
    result: dict[str, Any] = {"sentences": n_sent, "characters": len(text)}
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "doc.txt"
        path.write_text(text, encoding="utf-8")
        cold = _cold(path, cold_runs) if cold_runs else []
    result["cold_s"] = {"median": statistics.median(cold), "runs": cold} if cold else None

    warm = []
    for _ in range(3):
        an = Analyzer()  # empty caches; the model is loaded once per process
        an.analyze("The robot has one arm.")
        t = time.perf_counter()
        check(an.analyze(text), an)
        warm.append(time.perf_counter() - t)
    result["warm_full_s"] = {"median": statistics.median(warm), "runs": warm}

    an = Analyzer()
    session = AnalysisSession(an)
    session.update(text)
    cached = []
    for _ in range(5):
        t = time.perf_counter()
        check(an.analyze(text), an)
        cached.append(time.perf_counter() - t)
    result["cached_full_ms"] = {"median": 1000 * statistics.median(cached)}

    rng = random.Random(seed)
    current = text
    times: list[float] = []
    for i in range(edits + 20):
        # one character typed into (or deleted from) a random word of the procedure
        at = rng.randrange(len(text) // 10, len(current) - 1)
        while not current[at].isalpha():
            at = rng.randrange(len(text) // 10, len(current) - 1)
        current = (
            current[:at] + rng.choice("aeiourstn") + current[at:] if i % 2 == 0 else current[:at] + current[at + 1 :]
        )
        t = time.perf_counter()
        session.update(current)
        elapsed = time.perf_counter() - t
        if i >= 20:  # warm-up
            times.append(elapsed)
    ms = [1000 * x for x in times]
    result["edit_ms"] = {
        "edits": len(ms),
        "p50": _percentile(ms, 0.50),
        "p95": _percentile(ms, 0.95),
        "max": max(ms),
        "mean": statistics.fmean(ms),
    }
    return result


def _run(args: argparse.Namespace) -> int:
    res = measure(args.sentences, args.edits, args.cold_runs, args.seed)
    if args.format == "json":
        sys.stdout.write(json.dumps(res, indent=2) + "\n")
        return 0
    e = res["edit_ms"]
    print(f"document: {res['sentences']} sentences, {res['characters']} characters")
    if res["cold_s"]:
        runs = ", ".join(f"{r:.2f}" for r in res["cold_s"]["runs"])
        print(
            f"full check, cold (`automate check FILE`, new process): median {res['cold_s']['median']:.2f} s  [{runs}]"
        )
    print(f"full check, warm (model loaded, empty caches):       median {res['warm_full_s']['median']:.3f} s")
    print(f"full check, cached (same text again):                median {res['cached_full_ms']['median']:.1f} ms")
    print(
        f"one-character edit, re-analysis ({e['edits']} edits after 20 warm-up): "
        f"p50 {e['p50']:.1f} ms, p95 {e['p95']:.1f} ms, max {e['max']:.1f} ms"
    )
    return 0


def register(kinds: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = kinds.add_parser("check", help="checker: cold and warm full check, one-character edit re-analysis")
    p.add_argument("--sentences", type=int, default=200, help="sentences in the document (default 200)")
    p.add_argument("--edits", type=int, default=200, help="measured one-character edits (default 200)")
    p.add_argument("--cold-runs", type=int, default=3, help="fresh processes for the cold figure (0: skip)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--format", choices=("text", "json"), default="text")
    p.set_defaults(func=_run)


if __name__ == "__main__":  # python -m core.check.bench [options]
    parser = argparse.ArgumentParser(prog="python -m core.check.bench")
    sub = parser.add_subparsers(dest="bench", required=True)
    register(sub)
    ns = parser.parse_args(["check", *sys.argv[1:]])
    sys.exit(ns.func(ns))
