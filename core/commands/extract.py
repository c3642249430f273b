"""``automate extract FILE... [--format text|json]``: setup, actions and LTL templates of procedure texts.

JSON is exactly one object ``{"documents": [DOC, ...]}`` built by :func:`core.types.document_to_json`;
text is a rich layout for people. A file that cannot be read gets one ``automate: error:`` line,
the other files are still processed, and the exit status is 1.
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from core.commands._common import add_format, console, error, print_json, read_files
from core.textio import InputError
from core.types import DocumentResult, document_to_json


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    parser = sub.add_parser(
        "extract",
        help="extract setup, actions and LTL templates from procedure texts",
        description="Extract the robot setup, the actions with their roles and the LTL templates of procedure texts.",
    )
    parser.add_argument("files", nargs="+", metavar="FILE", help="procedure text files (UTF-8)")
    add_format(parser)
    parser.add_argument("--lifted", action="store_true", help="text output: show the lifted templates (Agent variable)")
    parser.add_argument(
        "--classifier",
        action="store_true",
        help="also weigh the SPKS-trained classifier in each sentence's kind and show its score (loads in a few seconds)",
    )
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from core.pipeline import Analyzer, default_analyzer

    status = 0
    docs: list[DocumentResult] = []
    analyzer: Analyzer | None = None
    for item in read_files(args.files):
        if isinstance(item, InputError):
            error(str(item))
            status = 1
            continue
        if analyzer is None:
            if args.classifier:
                from core.classifier import TransformerScorer, WeightsError

                scorer = TransformerScorer()
                try:
                    scorer.load()
                except WeightsError as exc:
                    error(str(exc))
                    return 2
                analyzer = Analyzer(scorer=scorer)
            else:
                analyzer = default_analyzer()
        try:
            doc = analyzer.analyze(item.text, path=item.path)
        except Exception as exc:  # never a traceback for one bad file
            error(f"{item.path}: analysis failed ({type(exc).__name__}: {exc})")
            status = 1
            continue
        if not item.text.strip():
            _warn(f"{item.path}: empty file, nothing to extract")
        elif not doc.setup.arms:
            _warn(f"{item.path}: no setup paragraph (the first paragraph should declare the arms); analysed anyway")
        docs.append(doc)
        if args.format == "text":
            _print_text(doc, lifted=args.lifted)
    if args.format == "json":
        print_json({"documents": [document_to_json(d) for d in docs]})
    return status


def _warn(message: str) -> None:
    print(f"automate: warning: {message}", file=sys.stderr)


def _print_text(doc: DocumentResult, lifted: bool = False) -> None:
    from rich.table import Table
    from rich.text import Text

    from core import ltl

    con: Any = console()
    con.rule(Text(doc.path or "<text>", style="bold"))
    table = Table(title="setup", title_justify="left", show_edge=False)
    table.add_column("arm", style="bold")
    table.add_column("instruments")
    table.add_column("aliases", style="dim")
    for arm in doc.setup.arms:
        table.add_row(arm.id, ", ".join(arm.instruments) or "-", ", ".join(arm.aliases))
    if not doc.setup.arms:
        table.add_row("(none)", "-", "no setup paragraph found")
    con.print(table)
    style = {"setup": "cyan", "procedural": "green", "descriptive": "yellow"}
    for s in doc.sentences:
        head = Text()
        head.append(f"[{s.index}] ", style="dim")
        head.append(f"{s.kind:<11}", style=style.get(s.kind, ""))
        if s.score is not None:
            head.append(f" {s.score:.2f}", style="dim")
        head.append(" " + s.text)
        con.print(head)
        for a in s.actions:
            line = Text("      ")
            verb = a.action if a.verb == a.action else f"{a.verb}→{a.action}"
            line.append(verb, style="bold")
            line.append(f"  agent={a.agent_label}  object={a.object_label}", style="dim")
            if a.operators:
                line.append(f"  [{', '.join(a.operators)}]", style="dim")
            con.print(line)
            f = ltl.lift(a.template, doc.setup.arm_ids) if lifted else a.template
            con.print(Text("        " + ltl.unicode(f), style="magenta"), soft_wrap=True)
