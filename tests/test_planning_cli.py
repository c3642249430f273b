"""``automate plan`` and ``automate scenarios``: output formats, exit statuses, one-line errors."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from core.cli import main

ROOT = Path(__file__).resolve().parents[1]
SCN = str(ROOT / "scenarios" / "peg" / "peg-003.json")


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    try:
        code = main(list(argv))
    except SystemExit as exc:  # argparse usage errors
        code = int(exc.code or 0)
    out, err = capsys.readouterr()
    return code, out, err


def test_expert_plan_json_without_a_text(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(capsys, "plan", "--task", "peg", "--scenario", SCN, "--program", "expert", "--format", "json")
    assert code == 0, err
    data = json.loads(out)
    assert data["status"] == "found"
    assert set(data["stats"]) >= {"ground_s", "solve_s", "horizon"}
    assert set(data["plan"][0]) == {"step", "action", "agent", "args", "sentence"}
    assert data["plan"][0]["sentence"] is None


def test_timeout_exit_status(capsys: pytest.CaptureFixture[str]) -> None:
    four = next(
        p for p in sorted((ROOT / "scenarios" / "peg").glob("*.json")) if len(json.loads(p.read_text())["rings"]) == 4
    )
    code, out, _ = run(
        capsys,
        "plan",
        "--task",
        "peg",
        "--scenario",
        str(four),
        "--program",
        "expert",
        "--timeout",
        "0.1",
        "--format",
        "json",
    )
    assert code == 3
    assert json.loads(out)["status"] == "timeout"


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--scenario", "/nonexistent.json", "--program", "expert"], "no such scenario file"),
        (["--scenario", SCN, "--program", "expert", "--timeout", "0"], "--timeout must be a positive"),
        (["--scenario", SCN], "needs a procedure text FILE"),
        (["/nonexistent.txt", "--scenario", SCN], "no such file"),
    ],
)
def test_bad_plan_input_is_one_line(capsys: pytest.CaptureFixture[str], argv: list[str], message: str) -> None:
    code, _, err = run(capsys, "plan", "--task", "peg", *argv)
    assert code == 2
    assert message in err
    assert err.startswith("automate: error:") and err.count("\n") == 1


def test_task_mismatch_and_invalid_scenario(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code, _, err = run(capsys, "plan", "--task", "tissue", "--scenario", SCN, "--program", "expert")
    assert code == 2 and "not a tissue one" in err
    bad = json.loads(Path(SCN).read_text())
    bad["rings"][0]["color"] = "purple"
    p = tmp_path / "bad.json"
    p.write_text(json.dumps(bad))
    code, _, err = run(capsys, "plan", "--task", "peg", "--scenario", str(p), "--program", "expert")
    assert code == 2 and "unknown colour 'purple'" in err and err.count("\n") == 1


def test_missing_task_is_a_usage_error(capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = run(capsys, "plan", "--scenario", SCN, "--program", "expert")
    assert code == 2 and "--task" in err


def test_scenarios_command_writes_a_suite(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code, out, _ = run(
        capsys, "scenarios", "--task", "peg", "--count", "10", "--seed", "3", "--out", str(tmp_path / "p")
    )
    assert code == 0 and "wrote 10 peg scenarios" in out
    assert len(list((tmp_path / "p").glob("*.json"))) == 10
    code, _, _ = run(
        capsys, "scenarios", "--task", "tissue", "--sizes", "5-6", "--count", "2", "--out", str(tmp_path / "t")
    )
    assert code == 0 and len(list((tmp_path / "t").glob("*.json"))) == 4
    code, _, err = run(capsys, "scenarios", "--task", "tissue", "--sizes", "9-5", "--out", str(tmp_path / "x"))
    assert code == 2 and "--sizes" in err


@pytest.mark.model
def test_template_plan_text_output(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(
        capsys, "plan", str(ROOT / "texts" / "peg_transfer_robot.txt"), "--task", "peg", "--scenario", SCN
    )
    assert code == 0, err
    assert "plan found" in out and "sentence" in out


@pytest.mark.model
def test_no_plan_says_why_in_the_domain_s_words(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    # a text with no hand-over, on a scenario whose ring must be handed over: "carries the ring to
    # the peg" is the holder's reach of the target peg, so that is what cannot be done (the reason
    # had been "first_arm could, but the text does not ask for it", from moving to the ring itself)
    text = tmp_path / "no_transfer.txt"
    text.write_text(
        "The robot has three arms: the first and second arms hold grippers and the third arm holds a camera.\n\n"
        "The camera identifies the ring. If the ring is close to the first arm, the first arm reaches it; "
        "otherwise, the second arm reaches it. The arm grasps the ring and extracts it from the peg. "
        "Then it carries the ring to the target peg and drops it there. The procedure is repeated.\n",
        encoding="utf-8",
    )
    code, out, err = run(
        capsys, "plan", str(text), "--task", "peg", "--scenario", str(ROOT / "scenarios" / "peg" / "peg-001.json")
    )
    assert code == 1, err
    flat = " ".join(out.split())
    assert "no plan (templates program, ground" in flat  # no "0 steps" for a plan that does not exist
    assert "sentence 5" in flat and "first_arm cannot reach peg green (only second_arm can)" in flat
    assert "could, but" not in flat
