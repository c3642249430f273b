"""``automate check FILE...``: the language-constraint checker as a linter (and a pre-commit hook).

Exit status: 0 when no file has an error, 1 when one has, 2 for a usage or read error.
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from core.commands._common import add_format, console, error, print_json, read_files
from core.textio import InputError
from core.types import Diagnostic, DocumentResult

_STYLE = {"error": "bold red", "warning": "bold yellow", "info": "bold cyan"}
_CONTEXT = 100  # characters of a long line shown on either side of a diagnostic


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    parser = sub.add_parser(
        "check",
        help="check procedure texts against the domain language constraints",
        description=(
            "Check procedure texts against the language constraints of the domain profile. "
            "Exit status: 0 when no file has an error, 1 when one has, 2 for a usage or read error."
        ),
    )
    parser.add_argument("files", nargs="*", metavar="FILE", help="procedure text files (UTF-8)")
    add_format(parser)
    parser.add_argument("--rules", action="store_true", help="list the rule catalogue and exit")
    parser.set_defaults(func=run)


def _spacy_without_torch() -> None:
    """Import spaCy without letting thinc import torch (seconds of a cold start; the checker never
    uses it). Only when neither is loaded yet; torch stays importable afterwards."""
    if "spacy" in sys.modules or "torch" in sys.modules:
        return
    sys.modules["torch"] = None  # type: ignore[assignment]  # makes `import torch` fail in thinc.compat
    try:
        import spacy  # noqa: F401
    finally:
        if sys.modules.get("torch", 0) is None:
            del sys.modules["torch"]


def run(args: argparse.Namespace) -> int:
    if args.rules:
        return _print_rules(args.format)
    if not args.files:
        error("check: give at least one FILE (or --rules)")
        return 2
    status = 0
    results: list[DocumentResult] = []
    loaded = []
    unchecked = 0
    for item in read_files(args.files):
        if isinstance(item, InputError):
            error(str(item))
            status, unchecked = 2, unchecked + 1
        elif not item.text.strip():
            error(f"{item.path}: is empty; there is nothing to check")
            status, unchecked = 2, unchecked + 1
        else:
            loaded.append(item)
    if loaded:
        try:
            _spacy_without_torch()
            from core.check import check
            from core.pipeline import Analyzer

            analyzer = Analyzer()
            for item in loaded:
                results.append(check(analyzer.analyze(item.text, path=item.path), analyzer))
        except (OSError, ImportError) as exc:  # the spaCy model or a dependency is missing
            error(f"cannot load the language pipeline: {exc}")
            return 2
    if args.format == "json":
        print_json({"documents": [_doc_json(d) for d in results]})
    else:
        _print_text(results, unchecked)
    if status == 0 and any(d.severity == "error" for r in results for d in r.all_diagnostics):
        status = 1
    return status


def _doc_json(doc: DocumentResult) -> dict[str, Any]:
    return {"path": doc.path, "diagnostics": [d.to_json() for d in doc.all_diagnostics]}


def _excerpt(doc: DocumentResult, d: Diagnostic) -> tuple[str, int, int]:
    """The sentence of ``d`` on one line (cut around the span when long) and the caret columns."""
    sentence = doc.sentence_at(d.start)
    lo_abs, hi_abs = (sentence.start, sentence.end) if sentence is not None else (d.start, d.end)
    text = doc.text[lo_abs:hi_abs].replace("\n", " ").replace("\t", " ")
    lo, hi = d.start - lo_abs, min(d.end, hi_abs) - lo_abs
    cut_lo = max(0, lo - _CONTEXT)
    cut_hi = min(len(text), min(max(hi, lo + 1), lo + 2 * _CONTEXT) + _CONTEXT)  # a long span is cut too
    prefix = "…" if cut_lo > 0 else ""
    suffix = "…" if cut_hi < len(text) else ""
    shown = prefix + text[cut_lo:cut_hi] + suffix
    caret_lo = lo - cut_lo + len(prefix)
    caret_hi = min(hi, cut_hi) - cut_lo + len(prefix)
    return shown, caret_lo, max(caret_hi, caret_lo + 1)


def _print_text(results: list[DocumentResult], unchecked: int = 0) -> None:
    from rich.text import Text

    out = console()
    counts = {"error": 0, "warning": 0, "info": 0}
    for doc in results:
        for d in doc.all_diagnostics:
            counts[d.severity] += 1
            head = Text(f"{doc.path}:{d.line}:{d.column}: ", style="bold")
            head.append(f"{d.severity}[{d.rule}]", style=_STYLE[d.severity])
            head.append(f": {d.message}")
            out.print(head, soft_wrap=True)
            shown, lo, hi = _excerpt(doc, d)
            out.print(Text("    " + shown), soft_wrap=True)
            carets = Text("    " + " " * lo)
            carets.append("^" + "~" * (hi - lo - 1), style=_STYLE[d.severity])
            if d.suggestion is not None:
                carets.append(f"  suggestion: {d.suggestion}", style="green")
            out.print(carets, soft_wrap=True)
    files = len(results)
    summary = ", ".join(f"{n} {k}{'s' if n != 1 else ''}" for k, n in counts.items() if n)
    line = f"{summary or 'no problems'} in {files} file{'s' if files != 1 else ''}"
    if unchecked:  # "no problems in 0 files" alone reads as if the unreadable file passed
        line += f"; {unchecked} file{'s' if unchecked != 1 else ''} not checked"
    out.print(Text(line, style="dim"))


def _print_rules(fmt: str) -> int:
    from core.check import CATALOGUE

    if fmt == "json":
        print_json(
            {
                "rules": [
                    {
                        "id": r.id,
                        "severity": r.severity,
                        "message": r.message,
                        "explanation": r.explanation,
                        "example": r.example,
                        "fixed_example": r.fixed_example,
                        "rewrite": r.rewrite,
                    }
                    for r in CATALOGUE.values()
                ]
            }
        )
        return 0
    from rich.text import Text

    out = console()
    for r in CATALOGUE.values():
        head = Text(f"{r.id}", style="bold")
        head.append(f" ({r.severity})", style=_STYLE[r.severity])
        out.print(head, soft_wrap=True)
        out.print(Text(f"    {r.explanation}"))
        out.print(Text(f"    breaks it: {r.example}", style="red"))
        out.print(Text(f"    fixed:     {r.fixed_example}", style="green"))
    return 0
