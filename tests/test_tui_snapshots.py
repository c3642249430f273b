"""What the screen shows: the main screen with diagnostics marked, the cursor on one, and the help."""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Any

import pytest
from textual.pilot import Pilot

from automate_tui.app import AutomateEditApp
from automate_tui.file_buffer import FileBuffer

pytestmark = pytest.mark.model

TEXTS = Path(__file__).resolve().parent.parent / "texts"
SIZE = (160, 45)
BROKEN = (
    "The robot has three arms. The first arm and the second arm are equipped with grippers, "
    "and a camera is mounted on the third arm.\n\n"
    "The camera should identify a ring. When the ring is close to the first arm, the first arm reaches it. "
    "Then, the gripper grasped the ring.\n"
)


async def settle(pilot: Pilot[Any]) -> None:
    app = pilot.app
    assert isinstance(app, AutomateEditApp)
    for _ in range(1200):
        await pilot.pause(0.05)
        if app.applied_version == app.version and app.status.state == "up to date":
            break
    await pilot.pause()


def open_app(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, text: str) -> AutomateEditApp:
    monkeypatch.chdir(tmp_path)
    Path("procedure.txt").write_text(text, encoding="utf-8")
    return AutomateEditApp(FileBuffer.open("procedure.txt"), load_classifier=False, cursor_blink=False)


def test_main_screen_with_diagnostics(snap_compare: Any, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    app = open_app(tmp_path, monkeypatch, BROKEN)
    assert snap_compare(app, terminal_size=SIZE, run_before=settle)


def test_cursor_on_a_diagnostic(snap_compare: Any, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    app = open_app(tmp_path, monkeypatch, BROKEN)

    async def to_first_error(pilot: Pilot[Any]) -> None:
        await settle(pilot)
        await pilot.press("f3")
        await settle(pilot)  # the templates panel highlights the sentence's template

    assert snap_compare(app, terminal_size=SIZE, run_before=to_first_error)


def test_shipped_text(snap_compare: Any, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    shutil.copy(TEXTS / "peg_transfer_robot.txt", tmp_path / "src.txt")
    app = open_app(tmp_path, monkeypatch, (tmp_path / "src.txt").read_text(encoding="utf-8"))
    assert snap_compare(app, terminal_size=SIZE, run_before=settle)
