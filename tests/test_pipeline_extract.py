"""``automate extract``: the JSON contract, the text layout, and one clear line for each bad input."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from core.cli import main

TEXTS = Path(__file__).resolve().parent.parent / "texts"


def run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "core.cli", *args], capture_output=True, text=True, timeout=300)


def test_unreadable_files_get_one_line_each_and_a_non_zero_exit(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / "latin.txt").write_bytes(b"caf\xe9 au lait")
    (tmp_path / "bin.txt").write_bytes(b"\x00\x01\x02")
    (tmp_path / "big.txt").write_text("The first arm grasps the ring. " * 180_000)
    status = main(
        [
            "extract",
            str(tmp_path / "latin.txt"),
            str(tmp_path / "bin.txt"),
            str(tmp_path / "big.txt"),
            str(tmp_path),
            str(tmp_path / "none.txt"),
        ]
    )
    out, err = capsys.readouterr()
    lines = err.strip().splitlines()
    assert status == 1
    assert len(lines) == 5 and all(line.startswith("automate: error: ") for line in lines)
    assert "Traceback" not in err and out == ""
    assert "UTF-8" in lines[0] and "binary" in lines[1] and "too large" in lines[2] and "directory" in lines[3]
    assert "no such file" in lines[4]


@pytest.mark.model
def test_json_has_the_contract_keys_and_other_files_still_processed(tmp_path: Path) -> None:
    (tmp_path / "empty.txt").write_text("")
    (tmp_path / "nosetup.txt").write_text("First, the camera locates the needle. Then, the first arm grasps it.\n")
    proc = run(
        "extract",
        "--format",
        "json",
        str(TEXTS / "peg_transfer_robot.txt"),
        str(tmp_path / "missing.txt"),
        str(tmp_path / "empty.txt"),
        str(tmp_path / "nosetup.txt"),
    )
    assert proc.returncode == 1  # the missing file
    data = json.loads(proc.stdout)
    assert list(data) == ["documents"] and len(data["documents"]) == 3
    doc = data["documents"][0]
    assert doc["setup"]["arms"][0] == {
        "id": "first_arm",
        "ordinal": 1,
        "instruments": ["gripper"],
        "aliases": doc["setup"]["arms"][0]["aliases"],
        "names": [],  # what the setup calls it besides "the first arm" ("PSM1"): nothing here
    }
    s5 = doc["sentences"][5]
    assert set(s5) >= {"index", "start", "end", "paragraph", "text", "kind", "actions", "templates", "diagnostics"}
    a = s5["actions"][0]
    assert set(a) >= {"verb", "action", "agent", "object", "roles", "operators", "template"}
    assert (a["action"], a["agent"], a["object"], a["operators"]) == ("reach", "first_arm", "ring", ["implies"])
    assert a["template"] == "reach(first_arm, ring) ← close_to(ring, first_arm)"
    assert a["template_lifted"] == "reach(Agent, ring) ← close_to(ring, Agent)"
    assert a["roles"]["ARG0"] == {
        "text": "the first arm",
        "start": a["roles"]["ARG0"]["start"],
        "end": a["roles"]["ARG0"]["end"],
    }
    assert s5["templates"] == [x["template"] for x in s5["actions"]]
    empty, nosetup = data["documents"][1], data["documents"][2]
    assert empty["sentences"] == []
    assert nosetup["setup"]["arms"] == [] and nosetup["sentences"][1]["actions"][0]["object"] == "needle"
    assert "missing.txt: no such file" in proc.stderr and "Traceback" not in proc.stderr


@pytest.mark.model
def test_text_output_shows_setup_sentences_and_templates() -> None:
    proc = run("extract", str(TEXTS / "tissue_retraction_robot.txt"))
    assert proc.returncode == 0, proc.stderr
    out = proc.stdout
    assert "first_arm" in out and "camera" in out
    assert "lift(Agent, tissue) U (reached(max_height) ∨ reached(max_force) ∨ visible(roi))" in out
    assert "descriptive" in out and "procedural" in out


def test_text_output_names_every_arm_of_a_team_and_every_joined_object(tmp_path: Path) -> None:
    src = tmp_path / "joined.txt"
    src.write_text(
        "The robot has three arms. The first and second arms are equipped with grippers. A camera is mounted on the"
        " third arm.\n\nThe camera identifies a ring and its target peg. The first and the second arm grasp the ring."
        " The first arm grasps the ring or the needle.\n",
        encoding="utf-8",
    )
    proc = run("extract", str(src))
    assert proc.returncode == 0, proc.stderr
    for line in (
        "identify  agent=third_arm  object=ring+peg",
        "grasp  agent=first_arm+second_arm  object=ring",
        "grasp  agent=first_arm  object=ring|needle",
    ):
        assert line in proc.stdout


def test_a_step_per_line_without_periods_keeps_every_step(tmp_path: Path) -> None:
    src = tmp_path / "lines.txt"
    src.write_text(
        "Setup\nThe robot has three arms. The first and second arms are equipped with grippers. A camera is mounted"
        " on the third arm.\n\nProcedure:\nThe camera identifies a ring\nThen the first arm grasps the ring\n"
        "The first arm lifts the ring\n",
        encoding="utf-8",
    )
    proc = run("extract", str(src), "--format", "json")
    assert proc.returncode == 0, proc.stderr
    sentences = json.loads(proc.stdout)["documents"][0]["sentences"]
    actions = [(a["action"], a["agent"]) for s in sentences for a in s["actions"]]
    assert actions == [("identify", "third_arm"), ("grasp", "first_arm"), ("lift", "first_arm")]
