"""Whole runs: plan → MuJoCo → sensing → recording, and how bad input ends (never a traceback)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from sim import simulate
from sim.recording import PATHS, read_recording

ONE_RING = {
    "task": "peg",
    "name": "peg-one-ring",
    "seed": 0,
    "pegs": [
        {"id": "red", "color": "red", "reach": ["second_arm"]},
        {"id": "green", "color": "green", "reach": ["first_arm", "second_arm"]},
        {"id": "blue", "color": "blue", "reach": ["first_arm"]},
        {"id": "yellow", "color": "yellow", "reach": ["second_arm"]},
        {"id": "grey_1", "color": "grey", "reach": ["first_arm"]},
        {"id": "grey_2", "color": "grey", "reach": ["first_arm", "second_arm"]},
        {"id": "grey_3", "color": "grey", "reach": ["second_arm"]},
        {"id": "grey_4", "color": "grey", "reach": ["first_arm"]},
    ],
    "rings": [{"color": "red", "at": "grey_1", "reach": ["first_arm"]}],
}


def test_a_recorded_peg_run_reads_back_with_the_plan_poses_and_outcome(tmp_path: Path) -> None:
    rrd = tmp_path / "run.rrd"
    seen: list[tuple[int, int, str]] = []
    r = simulate(None, "peg", ONE_RING, program="expert", rrd=rrd, progress=lambda d, t, s: seen.append((d, t, s)))
    assert r.success, r.reason
    assert r.steps >= 5 and r.replans == 0 and r.exposure is None
    assert r.sim_time_s > 1.0 and r.rrd == str(rrd)
    assert seen and seen[-1][0] == r.steps == seen[-1][1]
    # the ring really went through extraction (on grey_1 -> held -> red peg)
    actions = [s.action for s in r.trace]
    assert "extract" in actions and "transfer" in actions
    summary = read_recording(rrd)
    for body in ("ring_red", "first_arm", "second_arm"):
        assert "/" + PATHS.body(body) in summary.entities
    assert "/" + PATHS.body("board") in summary.static_entities
    assert summary.time_points > r.sim_time_s / 0.04 * 0.9  # 25 Hz poses on sim_time
    steps = summary.texts["/" + PATHS.plan]
    assert len(steps) == r.steps and steps[0].startswith("step 1: identify(third_arm, ring_red)")
    assert summary.texts["/" + PATHS.outcome] == ["success"]
    assert any(k.startswith("/" + PATHS.scalars) for k in summary.entities)


def test_rerun_cli_verifies_the_recording(tmp_path: Path) -> None:
    rrd = tmp_path / "run.rrd"
    assert simulate(None, "peg", ONE_RING, program="expert", rrd=rrd).success
    rerun = Path(sys.executable).parent / "rerun"
    proc = subprocess.run([str(rerun), "rrd", "verify", str(rrd)], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr[-500:]


def test_a_missing_scenario_ends_with_a_reason_in_result_and_recording(tmp_path: Path) -> None:
    rrd = tmp_path / "fail.rrd"
    r = simulate(None, "peg", str(tmp_path / "nope.json"), program="expert", rrd=rrd)
    assert not r.success and r.steps == 0
    assert "nope.json" in (r.reason or "")
    texts = read_recording(rrd).texts["/" + PATHS.outcome]
    assert texts and texts[0].startswith("failed:") and "nope.json" in texts[0]


def test_a_plan_impossible_in_the_physics_stops_with_a_reason() -> None:
    # The scenario claims the second arm reaches the ring, but it lies around a peg only the first arm reaches.
    bad = json.loads(json.dumps(ONE_RING))
    bad["rings"] = [{"color": "red", "at": "grey_1", "reach": ["second_arm"]}]
    r = simulate(None, "peg", bad, program="expert")
    assert not r.success
    assert "out of reach of second_arm" in (r.reason or "")
    assert r.steps >= 1  # it got as far as trying, in the physics


def test_unknown_task_is_a_reason_not_a_crash() -> None:
    r = simulate(None, "juggling", ONE_RING)
    assert not r.success and "unknown task" in (r.reason or "")


def _automate(*args: str) -> subprocess.CompletedProcess[str]:
    exe = Path(sys.executable).parent / "automate"
    return subprocess.run([str(exe), *args], capture_output=True, text=True, timeout=300)


def test_cli_json_output_has_the_contract_keys(tmp_path: Path) -> None:
    scn = tmp_path / "s.json"
    scn.write_text(json.dumps(ONE_RING))
    proc = _automate(
        "simulate",
        "texts/peg_transfer_robot.txt",
        "--task",
        "peg",
        "--scenario",
        str(scn),
        "--program",
        "expert",
        "--format",
        "json",
    )
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    assert {"success", "steps", "replans", "sim_time_s", "wall_s", "exposure", "rrd"} <= set(out)
    assert out["success"] is True and out["rrd"] is None and out["exposure"] is None


def test_cli_bad_input_is_one_line_and_no_traceback(tmp_path: Path) -> None:
    proc = _automate("simulate", str(tmp_path / "none.txt"), "--task", "peg", "--scenario", "x.json")
    assert proc.returncode == 2 and proc.stderr.startswith("automate: error:") and "Traceback" not in proc.stderr
    proc = _automate(
        "simulate",
        "texts/peg_transfer_robot.txt",
        "--task",
        "peg",
        "--scenario",
        str(tmp_path / "none.json"),
        "--program",
        "expert",
        "--format",
        "json",
    )
    assert proc.returncode == 1 and "Traceback" not in proc.stderr
    assert json.loads(proc.stdout)["success"] is False
    assert proc.stderr.strip().splitlines()[-1].startswith("automate: error:")


@pytest.mark.model
def test_template_program_tissue_run_from_the_shipped_text(tmp_path: Path) -> None:
    from core.pipeline import analyze
    from core.textio import read_text

    doc = analyze(read_text("texts/tissue_retraction_robot.txt").text)
    cells = [[i, j] for i in range(5) for j in range(5)]
    scn = {
        "task": "tissue",
        "name": "tissue-test",
        "n": 5,
        "aps": [[0.0467, 0.3355], [0.9836, 0.2618], [0.1819, 0.0069], [0.0325, 0.964], [0.6916, 0.926]],
        "roi": {"x": 0.431, "y": 0.7413, "r": 0.1598},
        "reach": {"first_arm": [c for c in cells if c[0] <= 2], "second_arm": [c for c in cells if c[0] >= 2]},
    }
    r = simulate(doc, "tissue", scn, program="templates", rrd=tmp_path / "t.rrd")
    assert r.success, r.reason
    summary = read_recording(tmp_path / "t.rrd")
    ltl_texts = summary.texts["/" + PATHS.ltl]
    assert any(t.startswith("lift(Agent, tissue) U") for t in ltl_texts), ltl_texts
    assert any("/" + PATHS.scalar("exposure") == e for e in summary.entities)
    assert "/" + PATHS.flap in summary.entities
    assert r.exposure is not None and r.exposure >= 0.7
    assert [s.action for s in r.trace][:3] == ["select", "reach", "grasp"]
    assert all(s.sentence is not None for s in r.trace)


def test_the_tissue_loop_really_happens_from_what_the_camera_sees() -> None:
    # Lifting the centre of a flap pinned all round does not expose this ROI: the run moves toward
    # the centre, lets go, re-plans with the point tried and retracts elsewhere.
    cells = [[i, j] for i in range(5) for j in range(5)]
    scn = {
        "task": "tissue",
        "name": "tissue-loop",
        "n": 5,
        "aps": [[0.0364, 0.783], [0.9596, 0.8394], [0.0205, 0.396], [0.0647, 0.0391]],
        "roi": {"x": 0.5946, "y": 0.5503, "r": 0.0821},
        "reach": {"first_arm": [c for c in cells if c[0] <= 2], "second_arm": [c for c in cells if c[0] >= 2]},
    }
    r = simulate(None, "tissue", scn, program="expert")
    assert r.success, r.reason
    assert r.replans >= 1 and r.exposure is not None and r.exposure >= 0.7
    actions = [s.action for s in r.trace]
    assert "release" in actions
    selected = [s.args[0] for s in r.trace if s.action == "select"]
    assert len(set(selected)) >= 2  # another point was chosen after the first one failed
    first_release = actions.index("release")
    assert r.trace[first_release].sensed["exposure"] < 0.9


@pytest.mark.model
def test_a_wait_and_a_locate_of_the_text_are_run_in_the_physics() -> None:
    # "The third arm waits." and "The camera locates the region of interest." had no plan: the
    # planners knew no wait, and no locate of the text (locate is identify); nor had the simulator
    from core.pipeline import analyze
    from core.textio import read_text

    peg_text = read_text("texts/peg_transfer_robot.txt").text.replace(
        "Then, the gripper grasps the ring.", "Then, the gripper grasps the ring. The third arm waits."
    )
    r = simulate(analyze(peg_text), "peg", ONE_RING, program="templates")
    assert r.success, r.reason
    assert [(s.action, s.agent) for s in r.trace if s.action == "wait"] == [("wait", "third_arm")]
    tissue_text = read_text("texts/tissue_retraction_robot.txt").text.replace(
        "The camera selects", "The camera locates the region of interest. The camera selects"
    )
    scn = sorted(Path("scenarios/tissue-n5").glob("*.json"))[0]
    r = simulate(analyze(tissue_text), "tissue", scn, program="templates")
    assert r.success, r.reason
    assert [s.action for s in r.trace][:2] == ["locate", "select"]


@pytest.mark.model
def test_a_ring_let_go_above_its_peg_falls_down_the_peg_in_the_physics() -> None:
    # the planner and the validator now read "moves it over the target peg and releases it" as the
    # simulation does: the ring is on the peg (the planner had dropped it on the board)
    from core.pipeline import analyze
    from core.textio import read_text

    text = read_text("texts/peg_transfer_robot.txt").text.replace(
        "Once the peg is reached, the gripper places the ring on it. Then, the arm opens the gripper and",
        "Then, the arm releases the ring and",
    )
    r = simulate(analyze(text), "peg", ONE_RING, program="templates")
    assert r.success, r.reason
    actions = [s.action for s in r.trace]
    assert "place" not in actions and actions[actions.index("open") - 1] == "reach"
