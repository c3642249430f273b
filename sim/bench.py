"""``automate bench simulation``: the standard scenario suites run through the simulation, both programs.

For each scenario and program the text is planned and executed in MuJoCo (no recording, no
images), and the physics decides success. It reports success rates, for tissue the ROI exposure
(mean ± std over all runs, as the original reports it), re-plans, and the real-time factor of the
simulation (simulated seconds per wall second, planner time left out). One CSV row per run.
"""

from __future__ import annotations

import argparse
import csv
import json
import statistics
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
TEXTS = {"peg": ROOT / "texts" / "peg_transfer_robot.txt", "tissue": ROOT / "texts" / "tissue_retraction_robot.txt"}
ORIGINAL = {
    ("peg", "templates"): "100 %",
    ("peg", "expert"): "100 %",
    ("tissue", "templates"): "94 %, exposure 97.5 ± 6.9 %",
    ("tissue", "expert"): "98 %, exposure 92.3 ± 9.5 %",
}
FIELDS = [
    "task",
    "program",
    "scenario",
    "success",
    "steps",
    "replans",
    "sim_time_s",
    "wall_s",
    "plan_s",
    "cpu_s",
    "plan_cpu_s",
    "exposure",
    "reason",
]


def register(kinds: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = kinds.add_parser(
        "simulation",
        help="the scenario suites run through the simulation with both programs",
        description="Run the standard scenario suite of a task through planning and MuJoCo for both programs; "
        "report success rates, ROI exposure (tissue) and the real-time factor, and write a CSV.",
    )
    p.add_argument("--task", choices=("peg", "tissue"), required=True)
    p.add_argument(
        "--scenarios", default=None, help="directory of scenario JSON files (default: scenarios/<suite> or generated)"
    )
    p.add_argument("--out", default="bench_out", help="directory for the CSV (default: bench_out)")
    p.add_argument("--programs", default="templates,expert", help="comma-separated programs (default: both)")
    p.add_argument("--text", default=None, help="procedure text for the template program (default: the shipped one)")
    p.add_argument("--limit", type=int, default=None, help="only the first N scenarios")
    p.add_argument("--timeout", type=float, default=30.0, help="planner timeout per call, seconds")
    p.add_argument("--format", choices=("text", "json"), default="text")
    p.set_defaults(func=run)


def _scenarios(task: str, directory: str | None) -> list[tuple[str, Any]]:
    from core.planning import ScenarioError, load_scenario

    if directory is None:
        for cand in (ROOT / "scenarios" / task, ROOT / "scenarios" / f"{task}-n5", ROOT / "scenarios" / f"{task}_n5"):
            if cand.is_dir() and any(cand.glob("*.json")):
                directory = str(cand)
                break
    if directory is None:
        from core.planning.generate import peg_suite, tissue_suite

        suite = peg_suite(100, 0) if task == "peg" else tissue_suite(100, 0, (5,))
        return [(str(s.get("name", f"{task}-{k:03d}")), s) for k, s in enumerate(suite)]
    d = Path(directory)
    if not d.is_dir():
        raise ValueError(f"{d}: no such directory of scenarios")
    out: list[tuple[str, Any]] = []
    for f in sorted(d.glob("*.json")):
        try:
            scn = load_scenario(f)
        except ScenarioError as exc:
            raise ValueError(str(exc)) from None
        if getattr(scn, "task", task) == task or f.name.startswith(task):
            out.append((f.stem, f))
    if not out:
        raise ValueError(f"{d}: no {task} scenarios (*.json) in it")
    return out


def run(args: argparse.Namespace) -> int:
    from core.commands._common import console, error

    try:
        suite = _scenarios(args.task, args.scenarios)
    except ValueError as exc:
        error(str(exc))
        return 2
    if args.limit is not None:
        suite = suite[: args.limit]
    programs = [p.strip() for p in args.programs.split(",") if p.strip()]
    bad = [p for p in programs if p not in ("templates", "expert")]
    if bad:
        error(f"unknown program {bad[0]!r} (templates, expert)")
        return 2
    doc = None
    if "templates" in programs:
        from core.pipeline import analyze
        from core.textio import InputError, read_text

        try:
            doc = analyze(read_text(args.text or TEXTS[args.task]).text)
        except InputError as exc:
            error(str(exc))
            return 2

    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

    from sim import simulate

    rows: list[dict[str, Any]] = []
    quiet = args.format == "json" or not sys.stderr.isatty()
    with Progress(
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeRemainingColumn(),
        console=console(),
        transient=True,
        disable=quiet,
    ) as bar:
        job = bar.add_task("simulation", total=len(suite) * len(programs))
        for program in programs:
            for name, scn in suite:
                bar.update(job, description=f"{program} {name}")
                r = simulate(
                    doc if program == "templates" else None, args.task, scn, program=program, timeout=args.timeout
                )
                rows.append(
                    {
                        "task": args.task,
                        "program": program,
                        "scenario": name,
                        "success": r.success,
                        "steps": r.steps,
                        "replans": r.replans,
                        "sim_time_s": round(r.sim_time_s, 3),
                        "wall_s": round(r.wall_s, 3),
                        "plan_s": round(r.plan_s, 3),
                        "cpu_s": round(r.cpu_s, 3),
                        "plan_cpu_s": round(r.plan_cpu_s, 3),
                        "exposure": None if r.exposure is None else round(r.exposure, 4),
                        "reason": "" if r.success else (r.reason or ""),
                    }
                )
                bar.advance(job)
    out_dir = Path(args.out)
    out_dir.mkdir(parents=True, exist_ok=True)
    csv_path = out_dir / f"simulation_{args.task}.csv"
    with csv_path.open("w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=FIELDS)
        w.writeheader()
        w.writerows(rows)
    summary = summarise(rows, args.task, programs)
    summary["csv"] = str(csv_path)
    if args.format == "json":
        sys.stdout.write(json.dumps(summary, indent=2) + "\n")
    else:
        _print(summary)
    return 0


def summarise(rows: list[dict[str, Any]], task: str, programs: list[str]) -> dict[str, Any]:
    out: dict[str, Any] = {"task": task, "programs": {}}
    for program in programs:
        mine = [r for r in rows if r["program"] == program]
        if not mine:
            continue
        ok = [r for r in mine if r["success"]]
        sim_t = sum(r["sim_time_s"] for r in mine)
        sim_wall = sum(r["wall_s"] - r["plan_s"] for r in mine)
        sim_cpu = sum(r["cpu_s"] - r["plan_cpu_s"] for r in mine)
        entry: dict[str, Any] = {
            "runs": len(mine),
            "success": len(ok),
            "success_rate": len(ok) / len(mine),
            "replanned": sum(1 for r in mine if r["replans"] > 0),
            "median_wall_s": statistics.median(r["wall_s"] for r in mine),
            "median_sim_time_s": statistics.median(r["sim_time_s"] for r in mine),
            "real_time_factor": sim_t / sim_wall if sim_wall > 0 else None,
            "cpu_real_time_factor": sim_t / sim_cpu if sim_cpu > 0 else None,
            "original": ORIGINAL.get((task, program)),
            "failures": [f"{r['scenario']}: {r['reason']}" for r in mine if not r["success"]][:10],
        }
        exp = [r["exposure"] for r in mine if r["exposure"] is not None]
        if exp:
            entry["exposure_mean"] = statistics.fmean(exp)
            entry["exposure_std"] = statistics.pstdev(exp) if len(exp) > 1 else 0.0
            won = [r["exposure"] for r in ok if r["exposure"] is not None]
            if won:
                entry["exposure_success_mean"] = statistics.fmean(won)
                entry["exposure_success_std"] = statistics.pstdev(won) if len(won) > 1 else 0.0
        out["programs"][program] = entry
    return out


def _print(summary: dict[str, Any]) -> None:
    from core.commands._common import console

    c = console()
    c.print(f"[bold]simulation bench: {summary['task']}[/bold]  (CSV: {summary['csv']})")
    for program, e in summary["programs"].items():
        line = f"{program:9s} success {e['success']}/{e['runs']} ({e['success_rate']:.0%})"
        if "exposure_mean" in e:
            line += f", exposure {e['exposure_mean']:.1%} ± {e['exposure_std']:.1%}"
            if "exposure_success_mean" in e:
                line += f" (successful runs {e['exposure_success_mean']:.1%} ± {e['exposure_success_std']:.1%})"
        line += f", re-planned {e['replanned']}, median wall {e['median_wall_s']:.2f} s"
        if e["real_time_factor"]:
            line += f", {e['real_time_factor']:.1f}x real time (wall; {e['cpu_real_time_factor']:.1f}x per CPU second)"
        c.print(line)
        c.print(f"          original: {e['original']}")
        for f in e["failures"]:
            c.print(f"          [red]failed[/red] {f}")
