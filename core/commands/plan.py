"""``automate plan FILE --task peg|tissue --scenario S.json``: a Clingo plan from a procedure text.

``--program templates`` (default) compiles the text's templates over the task's domain knowledge;
``--program expert`` runs the hand-written baseline, which does not read a text: FILE may then be
omitted (if given, it is not read). Exit status: 0 plan found, 1 unsatisfiable (the explanation
says what blocks it), 2 bad input, 3 time limit reached.
"""

from __future__ import annotations

import argparse
from typing import Any

from core.commands._common import add_format, console, error, print_json

EXIT = {"found": 0, "unsatisfiable": 1, "timeout": 3}


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    parser = sub.add_parser(
        "plan",
        help="plan a task with Clingo from a procedure text and a scenario",
        description="Plan a task with Clingo: the procedure text's templates (or the expert encoding) on a scenario.",
        epilog="Exit status: 0 plan found, 1 unsatisfiable, 2 bad input, 3 time limit reached.",
    )
    parser.add_argument("file", nargs="?", metavar="FILE", help="procedure text (not needed with --program expert)")
    parser.add_argument("--task", required=True, choices=("peg", "tissue"), help="the benchmark task")
    parser.add_argument("--scenario", required=True, metavar="S.json", help="scenario file (JSON)")
    parser.add_argument("--program", choices=("templates", "expert"), default="templates", help="default: templates")
    parser.add_argument("--timeout", type=float, default=60.0, metavar="S", help="time limit in seconds (default 60)")
    add_format(parser)
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from core.planning import ScenarioError, load_scenario, plan

    if args.timeout <= 0:
        error("--timeout must be a positive number of seconds")
        return 2
    try:
        scn = load_scenario(args.scenario, task=args.task)
    except ScenarioError as exc:
        error(str(exc))
        return 2
    doc = None
    if args.program == "templates":
        if args.file is None:
            error("the template program needs a procedure text FILE (or use --program expert)")
            return 2
        from core.textio import InputError, read_text

        try:
            loaded = read_text(args.file)
        except InputError as exc:
            error(str(exc))
            return 2
        from core.pipeline import analyze

        try:
            doc = analyze(loaded.text)
        except Exception as exc:  # never a traceback
            error(f"{args.file}: analysis failed ({type(exc).__name__}: {exc})")
            return 2
    res = plan(doc, args.task, scn, program=args.program, timeout=args.timeout)
    if args.format == "json":
        print_json(res.to_json())
    else:
        _print_text(res, scn.name, doc)
    return EXIT[res.status]


def _print_text(res: Any, name: str, doc: Any) -> None:
    from rich.markup import escape

    con = console()
    st = res.stats
    head = {"found": "[green]plan found[/]", "unsatisfiable": "[red]no plan[/]", "timeout": "[yellow]time limit[/]"}
    steps = f"{len(res.plan)} steps, " if res.status == "found" else ""  # no plan has no steps to count
    con.print(
        f"[bold]{escape(name)}[/]: {head[res.status]} ({res.program} program, {steps}"
        f"ground {st.get('ground_s', 0):.3f} s, solve {st.get('solve_s', 0):.3f} s, horizon {st.get('horizon', 0)})"
    )
    for s in res.plan:
        where = ""
        if s.sentence is not None:
            where = f"  [dim]sentence {s.sentence + 1}"
            if doc is not None and 0 <= s.sentence < len(doc.sentences):
                text = doc.sentences[s.sentence].text.strip()
                where += f": {escape(text[:60] + ('...' if len(text) > 60 else ''))}"
            where += "[/]"
        con.print(f"  {s.step:>3}  {escape(str(s))}{where}")
    if res.explanation:
        con.print(f"  {escape(res.explanation)}")
