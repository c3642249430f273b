"""``automate bench planning``: the template program against the expert program on a scenario suite.

Both programs plan every scenario of the suite (K runs each, median); a run counts as solved when
Clingo finds a plan, and as validated when the plain-Python validator replays it to the goal. The
time of a run is Clingo's own solve time (``statistics["summary"]["times"]["solve"]`` summed over
the horizon) plus the wall time spent inside ``Control.ground`` (Clingo reports no grounding time
of its own). The text is analysed and compiled once, before timing: models warm.

It writes ``runs.csv`` (one row per scenario and program), ``summary.json``, and PNG plots of time
and of the template/expert ratio against plan length (peg) or grid size N (tissue).
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import statistics
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from core.commands._common import add_format, console, error, print_json

DEFAULT_TEXT = {"peg": "texts/peg_transfer_robot.txt", "tissue": "texts/tissue_retraction_robot.txt"}
DEFAULT_SUITE = {"peg": "scenarios/peg", "tissue": "scenarios/tissue-sizes"}
PROGRAMS = ("templates", "expert")


def register(kinds: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = kinds.add_parser(
        "planning",
        help="template program against the expert program on the scenario suites",
        description="Plan every scenario of a suite with both programs; success, validated plans, times, fits, ratio.",
    )
    p.add_argument("--task", required=True, choices=("peg", "tissue"))
    p.add_argument(
        "--scenarios",
        metavar="DIR",
        default=None,
        help="suite directory (default scenarios/peg or scenarios/tissue-sizes)",
    )
    p.add_argument(
        "--text", metavar="FILE", default=None, help="procedure text (default the task's robot text in texts/)"
    )
    p.add_argument(
        "--repeat",
        type=int,
        default=3,
        metavar="K",
        help="runs per scenario and program; the median counts (default 3)",
    )
    p.add_argument("--timeout", type=float, default=60.0, metavar="S", help="time limit per run (default 60 s)")
    p.add_argument("--limit", type=int, default=None, metavar="N", help="only the first N scenarios")
    p.add_argument(
        "--out",
        metavar="DIR",
        default=None,
        help="where to write runs.csv, summary.json and the plots (default bench-out/planning-TASK)",
    )
    add_format(p)
    p.set_defaults(func=run)


@dataclass
class Row:
    scenario: str
    program: str
    status: str
    validated: bool
    plan_len: int
    horizon: int
    ground_s: float
    solve_s: float
    time_s: float
    wall_s: float
    size: int  # rings (peg) or N (tissue)
    reason: str = ""


def fit(xs: list[float], ys: list[float]) -> dict[str, Any]:
    """Least-squares linear and quadratic fits of y on x; the better one by AIC."""
    import numpy as np

    out: dict[str, Any] = {}
    x = np.asarray(xs, dtype=float)
    y = np.asarray(ys, dtype=float)
    n = len(x)
    if n < 4 or len(set(xs)) < 3:
        return {"better_fit": "linear", "linear": None, "quadratic": None}
    ss_tot = float(((y - y.mean()) ** 2).sum()) or 1e-30
    for name, deg in (("linear", 1), ("quadratic", 2)):
        coef = np.polyfit(x, y, deg)
        sse = float(((np.polyval(coef, x) - y) ** 2).sum())
        k = deg + 1
        out[name] = {
            "coef": [float(c) for c in coef],
            "r2": 1 - sse / ss_tot,
            "aic": n * math.log(max(sse, 1e-30) / n) + 2 * k,
        }
    out["better_fit"] = "quadratic" if out["quadratic"]["aic"] < out["linear"]["aic"] - 2 else "linear"
    return out


def _median(v: list[float]) -> float:
    return float(statistics.median(v)) if v else float("nan")


def _finite(x: Any) -> Any:
    """NaN (no data, e.g. a trend over a single N) becomes null, so the summary is valid JSON."""
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, dict):
        return {k: _finite(v) for k, v in x.items()}
    if isinstance(x, list):
        return [_finite(v) for v in x]
    return x


def run(args: argparse.Namespace) -> int:
    from core.planning import ScenarioError, compile_templates, load_scenario, plan, validate_plan

    if args.repeat < 1:
        error("--repeat must be at least 1")
        return 2
    suite = Path(args.scenarios or DEFAULT_SUITE[args.task])
    if not suite.is_dir():
        error(f"{suite}: no such scenario directory (generate one with automate scenarios)")
        return 2
    files = sorted(suite.glob("*.json"))[: args.limit]
    if not files:
        error(f"{suite}: no scenario files (*.json)")
        return 2
    scns = []
    for f in files:
        try:
            scns.append(load_scenario(f, task=args.task))
        except ScenarioError as exc:
            error(str(exc))
            return 2
    from core.pipeline import analyze
    from core.textio import InputError, read_text

    text_path = args.text or DEFAULT_TEXT[args.task]
    try:
        loaded = read_text(text_path)
    except InputError as exc:
        error(str(exc))
        return 2
    t0 = time.perf_counter()
    doc = analyze(loaded.text)
    analysis_s = time.perf_counter() - t0
    compiled = compile_templates(doc, args.task)
    if compiled.problems:
        error(f"{text_path}: " + "; ".join(p.message for p in compiled.problems))
        return 1
    out_dir = Path(args.out or f"bench-out/planning-{args.task}")
    out_dir.mkdir(parents=True, exist_ok=True)

    rows: list[Row] = []
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    progress = Progress(
        TextColumn("planning {task.fields[label]}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        console=console().__class__(stderr=True),
        transient=True,
        disable=not sys.stderr.isatty(),
    )
    with progress:
        bar = progress.add_task("bench", total=len(scns) * len(PROGRAMS), label="")
        for scn in scns:
            size = _size(scn)
            for prog in PROGRAMS:
                progress.update(bar, label=f"{scn.name} {prog}")
                runs = []
                for _ in range(args.repeat):
                    t = time.perf_counter()
                    res = plan(compiled, args.task, scn, program=prog, timeout=args.timeout)
                    runs.append((res, time.perf_counter() - t))
                res = runs[-1][0]
                v = validate_plan(scn, res.plan) if res.status == "found" else None
                times = [r.stats["ground_s"] + r.stats["solve_s"] for r, _ in runs]
                rows.append(
                    Row(
                        scn.name,
                        prog,
                        res.status,
                        bool(v and v.ok),
                        len(res.plan),
                        int(res.stats.get("horizon", 0)),
                        _median([r.stats["ground_s"] for r, _ in runs]),
                        _median([r.stats["solve_s"] for r, _ in runs]),
                        _median(times),
                        _median([w for _, w in runs]),
                        size,
                        (v.reason if v and not v.ok else res.explanation or ""),
                    )
                )
                progress.advance(bar)
    summary = summarise(rows, args.task, len(scns))
    summary["text_to_plan"] = _text_to_plan(loaded.text, args.task, scns, args.repeat, args.timeout)
    summary["analysis_s"] = round(analysis_s, 3)
    summary["repeat"] = args.repeat
    summary["text"] = text_path
    summary["suite"] = str(suite)
    _write(rows, summary, out_dir, args.task)
    if args.format == "json":
        print_json(summary)
    else:
        _print_summary(summary, out_dir)
    ok = all(summary["programs"][p]["validated"] == len(scns) for p in PROGRAMS)
    return 0 if ok else 1


def _size(scn: Any) -> int:
    """The size axis of a scenario: rings (peg) or grid size N (tissue)."""
    from core.planning.scenario import PegScenario

    return len(scn.rings) if isinstance(scn, PegScenario) else int(scn.n)


def _text_to_plan(text: str, task: str, scns: list[Any], repeat: int, timeout: float) -> dict[str, Any]:
    """What ``automate plan`` costs once the models are loaded, on the largest scenarios of the
    suite (peg: most rings; tissue: largest N): a fresh analysis of the text (new Analyzer, so no
    cached sentences; spaCy already loaded), compiling and planning. Median of ``repeat`` runs a
    scenario; the summary gives the median and the worst of those medians."""
    from core.pipeline import Analyzer
    from core.planning import compile_templates, plan

    top = max(_size(s) for s in scns)
    per: list[float] = []
    for scn in (s for s in scns if _size(s) == top):
        runs = []
        for _ in range(repeat):
            t = time.perf_counter()
            plan(compile_templates(Analyzer().analyze(text), task), task, scn, timeout=timeout)
            runs.append(time.perf_counter() - t)
        per.append(_median(runs))
    return {
        "size": top,
        "scenarios": len(per),
        "median_s": round(_median(per), 4),
        "max_s": round(max(per), 4),
    }


def summarise(rows: list[Row], task: str, n: int) -> dict[str, Any]:
    from scipy.stats import spearmanr

    by = {p: [r for r in rows if r.program == p] for p in PROGRAMS}
    tpl = {r.scenario: r for r in by["templates"]}
    exp = {r.scenario: r for r in by["expert"]}
    xkey = "plan_len" if task == "peg" else "size"
    programs: dict[str, Any] = {}
    for p in PROGRAMS:
        good = [r for r in by[p] if r.status == "found"]
        xs = [float(getattr(r, xkey)) for r in good]
        f = fit(xs, [r.time_s for r in good])
        programs[p] = {
            "solved": sum(r.status == "found" for r in by[p]),
            "validated": sum(r.validated for r in by[p]),
            "median_s": round(_median([r.time_s for r in by[p]]), 6),
            "better_fit": f["better_fit"],
            "timeouts": sum(r.status == "timeout" for r in by[p]),
            "median_ground_s": round(_median([r.ground_s for r in by[p]]), 6),
            "median_solve_s": round(_median([r.solve_s for r in by[p]]), 6),
            "median_plan_len": _median([float(r.plan_len) for r in good]),
            "fit": {k: v for k, v in f.items() if k != "better_fit"},
        }
    pairs = [(tpl[s], exp[s]) for s in tpl if s in exp and tpl[s].status == "found" and exp[s].status == "found"]
    ratios = [t.time_s / e.time_s for t, e in pairs if e.time_s > 0]
    xs = [float(getattr(t, xkey)) for t, e in pairs if e.time_s > 0]
    trend = float("nan")
    if len(set(xs)) > 1 and len(ratios) > 2:
        trend = float(spearmanr(ratios, xs).statistic)
    out: dict[str, Any] = {
        "task": task,
        "scenarios": n,
        "programs": programs,
        "ratio_median": round(_median(ratios), 4),
        "ratio_trend": round(trend, 4),
        "ratio_against": "template plan length" if task == "peg" else "grid size N",
    }
    if task == "tissue":
        lens = [float(t.plan_len) for t, e in pairs if e.time_s > 0]
        out["ratio_trend_plan_len"] = (
            round(float(spearmanr(ratios, lens).statistic), 4) if len(set(lens)) > 1 and len(ratios) > 2 else None
        )
    groups: dict[int, list[float]] = {}
    for (t, _e), r in zip([(t, e) for t, e in pairs if e.time_s > 0], ratios):
        groups.setdefault(int(getattr(t, xkey)), []).append(r)
    out["ratio_by_" + ("plan_len" if task == "peg" else "n")] = {
        str(k): round(_median(v), 4) for k, v in sorted(groups.items())
    }
    if task == "peg":
        rg: dict[int, list[float]] = {}
        for t, e in pairs:
            if e.time_s > 0:
                rg.setdefault(t.size, []).append(t.time_s / e.time_s)
        out["ratio_by_rings"] = {str(k): round(_median(v), 4) for k, v in sorted(rg.items())}
    return _finite(out)


def _write(rows: list[Row], summary: dict[str, Any], out: Path, task: str) -> None:
    with (out / "runs.csv").open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(
            [
                "scenario",
                "program",
                "status",
                "validated",
                "plan_len",
                "horizon",
                "ground_s",
                "solve_s",
                "time_s",
                "wall_s",
                "rings" if task == "peg" else "n",
                "reason",
            ]
        )
        for r in rows:
            w.writerow(
                [
                    r.scenario,
                    r.program,
                    r.status,
                    int(r.validated),
                    r.plan_len,
                    r.horizon,
                    f"{r.ground_s:.6f}",
                    f"{r.solve_s:.6f}",
                    f"{r.time_s:.6f}",
                    f"{r.wall_s:.6f}",
                    r.size,
                    r.reason,
                ]
            )
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n", encoding="utf-8")
    _plots(rows, summary, out, task)


def _plots(rows: list[Row], summary: dict[str, Any], out: Path, task: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    xkey = "plan_len" if task == "peg" else "size"
    xlabel = "plan length (steps)" if task == "peg" else "grid size N"
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for p, colour in (("templates", "tab:blue"), ("expert", "tab:red")):
        good = [r for r in rows if r.program == p and r.status == "found"]
        xs = [getattr(r, xkey) for r in good]
        ax.scatter(xs, [r.time_s for r in good], s=12, alpha=0.6, color=colour, label=p)
        f = summary["programs"][p]["fit"]
        best = summary["programs"][p]["better_fit"]
        if xs and f.get(best):
            grid = np.linspace(min(xs), max(xs), 100)
            ax.plot(
                grid,
                np.polyval(f[best]["coef"], grid),
                color=colour,
                lw=1.5,
                label=f"{p}: {best} fit (R² {f[best]['r2']:.2f})",
            )
    ax.set_xlabel(xlabel)
    ax.set_ylabel("planning time (s): ground + solve")
    ax.set_title(f"{task}: planning time, median of runs")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "time.png", dpi=120)
    plt.close(fig)

    tpl = {r.scenario: r for r in rows if r.program == "templates" and r.status == "found"}
    exp = {r.scenario: r for r in rows if r.program == "expert" and r.status == "found"}
    xs, ys = [], []
    for s, t in tpl.items():
        if s in exp and exp[s].time_s > 0:
            xs.append(getattr(t, xkey))
            ys.append(t.time_s / exp[s].time_s)
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.scatter(xs, ys, s=12, alpha=0.6, color="tab:purple")
    ax.axhline(1.0, color="grey", lw=1, ls="--")
    ax.set_yscale("log")
    ax.set_xlabel(xlabel + (" (template plan)" if task == "peg" else ""))
    ax.set_ylabel("time ratio template / expert")
    med, trend = summary["ratio_median"], summary["ratio_trend"]
    title = f"{task}: ratio median {med:.3g}" if med is not None else f"{task}: no ratio"
    if trend is not None:
        title += f", Spearman {trend:.2f}"
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(out / "ratio.png", dpi=120)
    plt.close(fig)


def _print_summary(s: dict[str, Any], out: Path) -> None:
    from rich.table import Table

    t = Table(title=f"planning bench: {s['task']}, {s['scenarios']} scenarios, median of {s.get('repeat', 1)}")
    for col in (
        "program",
        "solved",
        "validated",
        "timeouts",
        "median s",
        "ground s",
        "solve s",
        "better fit",
        "R² lin",
        "R² quad",
    ):
        t.add_column(col, justify="right" if col != "program" else "left")
    for p, v in s["programs"].items():
        f = v["fit"]
        t.add_row(
            p,
            str(v["solved"]),
            str(v["validated"]),
            str(v["timeouts"]),
            f"{v['median_s']:.4f}",
            f"{v['median_ground_s']:.4f}",
            f"{v['median_solve_s']:.4f}",
            v["better_fit"],
            f"{f['linear']['r2']:.3f}" if f.get("linear") else "-",
            f"{f['quadratic']['r2']:.3f}" if f.get("quadratic") else "-",
        )
    con = console()
    con.print(t)
    con.print(
        f"ratio template/expert: median {s['ratio_median']}, Spearman vs {s['ratio_against']}: {s['ratio_trend']}"
    )
    key = next(k for k in s if k.startswith("ratio_by_") and k != "ratio_by_rings")
    con.print(f"{key}: {s[key]}")
    if "ratio_by_rings" in s:
        con.print(f"ratio_by_rings: {s['ratio_by_rings']}")
    e2e = s.get("text_to_plan")
    if e2e:
        what = "rings" if s["task"] == "peg" else "N"
        con.print(
            f"text to plan (analysis + compile + plan, warm models), {e2e['scenarios']} scenarios with "
            f"{what} = {e2e['size']}: median {e2e['median_s']} s, worst {e2e['max_s']} s"
        )
    con.print(f"wrote {out}/runs.csv, summary.json, time.png, ratio.png")
