"""``automate simulate FILE --task peg|tissue --scenario S.json``: plan the text, run it in MuJoCo, record it."""

from __future__ import annotations

import argparse
from typing import Any

from core.commands._common import add_format, console, error, print_json
from core.textio import InputError, read_text


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser(
        "simulate",
        help="run a plan in MuJoCo and record it to a Rerun .rrd file",
        description="Analyse a procedure text, plan the task with Clingo for a scenario, execute the plan in "
        "MuJoCo with sensing and re-planning, and optionally record the run to a Rerun .rrd file.",
    )
    p.add_argument("file", help="procedure text (UTF-8)")
    p.add_argument("--task", choices=("peg", "tissue"), required=True, help="benchmark task")
    p.add_argument("--scenario", required=True, help="scenario JSON file (see `automate scenarios`)")
    p.add_argument("--program", choices=("templates", "expert"), default="templates", help="planner program")
    p.add_argument("--rrd", default=None, help="write the run to this Rerun recording (.rrd)")
    p.add_argument("--images", action="store_true", help="also record camera images (slower)")
    p.add_argument("--timeout", type=float, default=30.0, help="planner timeout per call, seconds (default: 30)")
    add_format(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    try:
        loaded = read_text(args.file)
    except InputError as exc:
        error(str(exc))
        return 2
    if args.rrd is not None and not str(args.rrd).endswith(".rrd"):
        error(f"{args.rrd}: a Rerun recording should end in .rrd")
        return 2

    from sim import simulate

    doc = None
    if args.program == "templates":  # the expert program needs no text
        from core.pipeline import analyze

        doc = analyze(loaded.text, path=loaded.path) if _takes_path(analyze) else analyze(loaded.text)

    if args.format == "json":
        result = simulate(
            doc, args.task, args.scenario, program=args.program, rrd=args.rrd, images=args.images, timeout=args.timeout
        )
        print_json(result.to_json())
    else:
        result = _with_progress(doc, args)
        _print_text(result)
    if not result.success:
        error(result.reason or "the simulated run failed")
        return 1
    return 0


def _takes_path(fn: Any) -> bool:
    import inspect

    try:
        return "path" in inspect.signature(fn).parameters
    except (TypeError, ValueError):
        return False


def _with_progress(doc: Any, args: argparse.Namespace) -> Any:
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from sim import simulate

    with Progress(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        console=console(),
        transient=True,
    ) as bar:
        task_id = bar.add_task("planning", total=None)

        def progress(done: int, total: int, label: str) -> None:
            bar.update(task_id, completed=done, total=max(total, done), description=label)

        return simulate(
            doc,
            args.task,
            args.scenario,
            program=args.program,
            rrd=args.rrd,
            images=args.images,
            progress=progress,
            timeout=args.timeout,
        )


def _print_text(result: Any) -> None:
    out = console()
    status = "[green]success[/green]" if result.success else "[red]failed[/red]"
    out.print(f"{status}  {result.steps} steps, {result.replans} re-plans")
    rtf = f" ({result.real_time_factor:.1f}x real time)" if result.wall_s > 0 and result.sim_time_s > 0 else ""
    out.print(f"sim time {result.sim_time_s:.2f} s, wall {result.wall_s:.2f} s{rtf}")
    if result.exposure is not None:
        out.print(f"ROI exposure {result.exposure:.1%}")
    if result.rrd:
        out.print(f"recording: {result.rrd}")
