"""The planning benchmark's arithmetic (fits, ratio, trend) and one small end-to-end run."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from core.planning.bench import Row, fit, summarise

ROOT = Path(__file__).resolve().parents[1]


def test_fit_tells_linear_from_quadratic() -> None:
    xs = [float(x) for x in range(5, 40)]
    assert fit(xs, [0.01 * x + 0.002 * ((x * 7919) % 5) for x in xs])["better_fit"] == "linear"
    assert fit(xs, [0.001 * x * x + 0.0001 * ((x * 7919) % 5) for x in xs])["better_fit"] == "quadratic"


def _row(name: str, program: str, length: int, t: float) -> Row:
    return Row(name, program, "found", True, length, length, t, 0.0, t, t, 1)


def test_summary_has_the_issue_keys_and_a_falling_ratio() -> None:
    rows = []
    for k, n in enumerate(range(5, 30, 2)):
        rows.append(_row(f"s{k}", "templates", n, 0.01 * n))
        rows.append(_row(f"s{k}", "expert", n, 0.001 * n * n))
    s = summarise(rows, "peg", 13)
    assert set(s) >= {"task", "scenarios", "programs", "ratio_median", "ratio_trend"}
    assert set(s["programs"]["templates"]) >= {"solved", "validated", "median_s", "better_fit"}
    assert s["programs"]["templates"]["better_fit"] == "linear"
    assert s["programs"]["expert"]["better_fit"] == "quadratic"
    assert s["ratio_trend"] == pytest.approx(-1.0)


@pytest.mark.model
def test_bench_planning_runs_and_writes_outputs(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from core.cli import main

    code = main(
        [
            "bench",
            "planning",
            "--task",
            "peg",
            "--limit",
            "3",
            "--repeat",
            "1",
            "--out",
            str(tmp_path),
            "--format",
            "json",
        ]
        + ["--text", str(ROOT / "texts" / "peg_transfer_surgeon.txt")]
    )
    out = json.loads(capsys.readouterr().out)
    assert code == 0
    assert out["scenarios"] == 3 and out["programs"]["expert"]["validated"] == 3
    # the end-to-end figure is taken on the suite's largest scenarios
    e2e = out["text_to_plan"]
    assert e2e["scenarios"] >= 1 and e2e["size"] >= 1 and 0 < e2e["median_s"] <= e2e["max_s"]
    assert {p.name for p in tmp_path.iterdir()} >= {"runs.csv", "summary.json", "time.png", "ratio.png"}


def test_single_size_summary_and_plots_have_no_trend(tmp_path: Path) -> None:
    from core.planning.bench import _plots

    rows = [_row("a", "templates", 5, 0.01), _row("a", "expert", 5, 0.02), _row("b", "templates", 5, 0.01)]
    rows += [_row("b", "expert", 5, 0.03)]
    s = summarise(rows, "tissue", 2)
    assert s["ratio_trend"] is None  # one grid size: no trend, and valid JSON (no NaN)
    json.dumps(s, allow_nan=False)
    _plots(rows, s, tmp_path, "tissue")
    assert (tmp_path / "ratio.png").exists()
