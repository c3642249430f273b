"""``automate classify``: which sentences of the given files are procedural, with the model's score.

Two views, because a procedure document is more than a list of sentences:

- a **document** (the default) is analysed by the pipeline with the classifier plugged in, and each
  sentence gets the combined kind of ``core.kinds`` (``setup``, ``procedural`` or ``descriptive``):
  the setup paragraph is setup and state-only sentences are descriptive whatever the model says;
- ``--lines`` (each non-empty line one sentence) and ``--raw`` (a document's sentences, no
  pipeline) are the **model alone**: procedural iff the score reaches ``--threshold`` (0.5).

Either way ``score`` is the model's raw P(procedural) for every sentence, setup ones included.
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from core.commands._common import add_format, error, print_json, read_files


def sentences_of(text: str) -> list[str]:
    """The pipeline's rule-based segmenter (the sentences ``extract`` and the editor see)."""
    from core.document import segment

    return [s.text for s in segment(text)[1]]


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser(
        "classify",
        help="score sentences as procedural or not with the trained classifier",
        description=(
            "Print, for every sentence of each FILE, whether it is procedural and P(procedural) from the "
            "classifier (all-MiniLM-L6-v2 + adapters trained on SPKS). A document's sentences get the "
            "pipeline's combined kind (setup paragraph and state-only sentences are never procedural); "
            "--lines and --raw give the model's decision alone."
        ),
    )
    p.add_argument("files", nargs="+", metavar="FILE")
    p.add_argument("--lines", action="store_true", help="each non-empty line is one sentence (no segmentation)")
    p.add_argument("--raw", action="store_true", help="the model's decision alone on a document's sentences")
    p.add_argument(
        "--threshold",
        type=float,
        help="with --lines or --raw: score at or above which a sentence is procedural (default 0.5)",
    )
    p.add_argument("--weights", metavar="DIR", help="weights directory (default: the shipped core/classifier/weights)")
    add_format(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from core.classifier import TransformerScorer, WeightsError
    from core.kinds import THRESHOLD

    model_alone = args.lines or args.raw
    if args.threshold is not None and not model_alone:
        error("--threshold sets the model's own decision: use it with --lines or --raw")
        return 2
    threshold = THRESHOLD if args.threshold is None else args.threshold
    if not 0.0 <= threshold <= 1.0:
        error("--threshold must be between 0 and 1")
        return 2
    status = 0
    docs: list[tuple[str, str]] = []  # (file, text)
    for loaded in read_files(args.files):
        if isinstance(loaded, Exception):
            error(str(loaded))
            status = 1
        else:
            docs.append((loaded.path, loaded.text))
    scorer = TransformerScorer(args.weights)
    rows: list[dict[str, Any]] = []
    try:
        analyzer = None
        if not model_alone and any(text.strip() for _, text in docs):
            from core.pipeline import Analyzer

            scorer.load()  # missing or corrupt weights: one clear error before any analysis
            analyzer = Analyzer(scorer=scorer)
        for path, text in docs:
            try:
                rows.extend(_rows(path, text, scorer, args.lines, threshold, analyzer))
            except WeightsError:
                raise
            except Exception as exc:  # never a traceback for one bad file; the others are still classified
                error(f"{path}: classification failed ({type(exc).__name__}: {exc})")
                status = 1
    except WeightsError as exc:
        error(str(exc))
        return 2
    if args.format == "json":
        if rows or status == 0:
            print_json({"sentences": rows})
    else:
        many = len(args.files) > 1
        out = sys.stdout
        for r in rows:
            prefix = f"{r['file']}: " if many else ""
            out.write(f"{prefix}{r['score']:.3f}  {r['kind']:<11}  {r['text']}\n")
    return status


def _rows(path: str, text: str, scorer: Any, lines: bool, threshold: float, analyzer: Any) -> list[dict[str, Any]]:
    """One row per sentence: with ``analyzer``, the pipeline's combined kind; else the model alone at ``threshold``."""
    if analyzer is not None:
        _score_with_progress(scorer, sentences_of(text))  # the pipeline's own calls then hit the cache
        doc = analyzer.analyze(text, path=path)
        sents = [s.text for s in doc.sentences]
        kinds = [s.kind for s in doc.sentences]
        scores = scorer.score(sents) if sents else []
    else:
        sents = [ln.strip() for ln in text.split("\n") if ln.strip()] if lines else sentences_of(text)
        scores = _score_with_progress(scorer, sents)
        kinds = ["procedural" if sc >= threshold else "descriptive" for sc in scores]
    return [
        {"text": s, "procedural": kind == "procedural", "score": round(sc, 4), "kind": kind, "file": path}
        for s, sc, kind in zip(sents, scores, kinds)
    ]


PROGRESS_CHUNK = 64  # sentences scored per step of the progress bar


def _score_with_progress(scorer: Any, texts: list[str], stream: Any = None) -> list[float]:
    """``scorer.score(texts)``, with a progress bar on stderr (or ``stream``) when it is a terminal and
    more than one chunk is to be scored (about 2 s a chunk); piped or captured runs stay quiet."""
    if len(texts) <= PROGRESS_CHUNK:
        return scorer.score(texts) if texts else []
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    console = Console(file=stream) if stream is not None else Console(stderr=True)
    if not console.is_terminal:
        return scorer.score(texts)  # piped or captured: no bar, not even its closing newline
    out: list[float] = []
    with Progress(
        TextColumn("classifying"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        console=console,
        transient=True,
    ) as bar:
        task = bar.add_task("classifying", total=len(texts))
        for i in range(0, len(texts), PROGRESS_CHUNK):
            chunk = texts[i : i + PROGRESS_CHUNK]
            out.extend(scorer.score(chunk))
            bar.advance(task, len(chunk))
    return out
