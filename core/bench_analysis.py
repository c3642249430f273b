"""``automate bench analysis``: how long the pipeline takes on a 200-sentence document.

Three figures, medians over repeats: *cold* (a fresh Analyzer with empty caches, the model already
loaded, so the figure is parsing plus analysis), *warm* (the same text again: every sentence is a
cache hit and only the document-level pass runs) and *one-sentence edit* (one sentence changed:
one parse plus the document-level pass), which the live editor needs well under 30 ms. Model
load time is reported once, separately.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

TEXTS = Path(__file__).resolve().parent.parent / "texts"


def build_document(n_sentences: int = 200) -> str:
    """A setup paragraph followed by the shipped texts' other sentences, cycled to ``n_sentences``."""
    from core.document import segment

    setup = "The robot has three arms. The first arm and the second arm are equipped with grippers, and the third arm holds a camera."
    body: list[str] = []
    for path in sorted(TEXTS.glob("*.txt")):
        text = path.read_text(encoding="utf-8")
        _paras, sents = segment(text)
        body += [s.text for s in sents if s.paragraph > 0]
    if not body:
        body = ["The first arm grasps the ring."]
    # Each pass over the texts varies the nouns ("the red ring", "the blue needle"), so that the
    # document holds mostly distinct sentences and the cold figure measures real parsing.
    colours = ["", "red ", "blue ", "green ", "yellow ", "grey ", "small ", "large ", "left ", "right "]
    nouns = ("ring", "needle", "tissue", "point", "peg", "flap", "thread")
    out: list[str] = []
    k = 0
    while len(out) < n_sentences - 2:
        sentence = body[k % len(body)]
        colour = colours[(k // len(body)) % len(colours)]
        for noun in nouns:
            sentence = sentence.replace(f"the {noun}", f"the {colour}{noun}")
        out.append(sentence)
        k += 1
    paras = [" ".join(out[i : i + 8]) for i in range(0, len(out), 8)]
    return "\n\n".join([setup, *paras]) + "\n"


def run(args: argparse.Namespace) -> int:
    from core import nlp
    from core.document import segment
    from core.pipeline import Analyzer

    t0 = time.perf_counter()
    nlp.load()
    load_s = time.perf_counter() - t0
    t0 = time.perf_counter()
    nlp.wordnet()
    wn_s = time.perf_counter() - t0
    text = build_document(args.sentences)
    sents = segment(text)[1]
    n = len(sents)
    unique = len({s.text for s in sents})
    cold: list[float] = []
    warm: list[float] = []
    edit: list[float] = []
    for r in range(args.repeats):
        an = Analyzer()
        t0 = time.perf_counter()
        an.analyze(text)
        cold.append(time.perf_counter() - t0)
        for _ in range(3):
            t0 = time.perf_counter()
            an.analyze(text)
            warm.append(time.perf_counter() - t0)
        for k in range(5):
            edited = text.replace("The camera identifies a ring", f"The camera identifies ring {r}-{k}", 1)
            t0 = time.perf_counter()
            an.analyze(edited)
            edit.append(time.perf_counter() - t0)
    med = {
        "sentences": n,
        "unique_sentences": unique,
        "model_load_s": round(load_s, 3),
        "wordnet_load_s": round(wn_s, 3),
        "cold_s": round(statistics.median(cold), 4),
        "warm_ms": round(statistics.median(warm) * 1000, 2),
        "one_sentence_edit_ms": round(statistics.median(edit) * 1000, 2),
        "repeats": args.repeats,
    }
    if args.format == "json":
        print(json.dumps(med, indent=2))
    else:
        print(f"analysis of a {n}-sentence document, {unique} distinct (medians over {args.repeats} repeats)")
        print(f"  model load (once)        {load_s:8.2f} s   WordNet load (once) {wn_s:.2f} s")
        print(f"  cold (empty caches)      {med['cold_s']:8.3f} s")
        print(f"  warm (same text)         {med['warm_ms']:8.2f} ms")
        print(f"  one-sentence edit        {med['one_sentence_edit_ms']:8.2f} ms")
    return 0


def register(kinds: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = kinds.add_parser("analysis", help="analysis time of a 200-sentence document, cold, warm and incremental")
    p.add_argument("--sentences", type=int, default=200, help="document length (default 200)")
    p.add_argument("--repeats", type=int, default=5, help="repeats for the medians (default 5)")
    p.add_argument("--format", choices=("text", "json"), default="text")
    p.set_defaults(func=run)
