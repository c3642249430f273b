"""Driving the editor as a user would, on the real core: type, see the diagnostic, fix, save, quit."""

from __future__ import annotations

import shutil
from collections.abc import Callable
from pathlib import Path

import pytest
from textual.pilot import Pilot

from automate_tui.app import AutomateEditApp
from automate_tui.file_buffer import FileBuffer
from automate_tui.messages import AnalysisReady, WorkerFailed
from automate_tui.screens.confirm_screen import ConfirmScreen
from automate_tui.screens.help_screen import HelpScreen
from automate_tui.widgets.diagnostics_panel import DiagnosticsPanel
from automate_tui.widgets.status_line import StatusLine
from automate_tui.widgets.templates_panel import TemplatesPanel

pytestmark = pytest.mark.model

TEXTS = Path(__file__).resolve().parent.parent / "texts"
SIZE = (160, 45)
BAD = " The camera should identify a ring."


def make_app(path: Path) -> AutomateEditApp:
    return AutomateEditApp(FileBuffer.open(path), load_classifier=False, cursor_blink=False)


async def settle(app: AutomateEditApp, pilot: Pilot[int], timeout_s: float = 60.0) -> None:
    """Wait until the analysis of the text as it is now has been rendered."""
    waited = 0.0
    while waited < timeout_s:
        await pilot.pause(0.05)
        waited += 0.05
        if app.applied_version == app.version and app.status.state == "up to date":
            await pilot.pause()
            return
    raise AssertionError(f"analysis never caught up: state {app.status.state!r}")


async def until(pilot: Pilot[int], predicate: Callable[[], bool], timeout_s: float = 20.0) -> None:
    waited = 0.0
    while not predicate():
        assert waited < timeout_s, "timed out"
        await pilot.pause(0.05)
        waited += 0.05
    await pilot.pause()


def copy_text(tmp_path: Path, name: str = "peg_transfer_robot.txt") -> Path:
    dst = tmp_path / name
    shutil.copy(TEXTS / name, dst)
    return dst


def end_of_text(app: AutomateEditApp) -> tuple[int, int]:
    doc = app.editor.document
    last = doc.line_count - 1
    while last > 0 and not doc.get_line(last).strip():
        last -= 1
    return last, len(doc.get_line(last))


async def test_typed_modal_is_marked_listed_and_fixed(tmp_path: Path) -> None:
    path = copy_text(tmp_path)
    app = make_app(path)
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        before = {(d.rule, d.start) for d in app.query_one(DiagnosticsPanel).diagnostics}
        app.editor.move_cursor(end_of_text(app))
        await pilot.press(*BAD)
        await settle(app, pilot)

        # The diagnostic is in the panel, as line:col severity rule message.
        panel = app.query_one(DiagnosticsPanel)
        new = [d for d in panel.diagnostics if (d.rule, d.start) not in before]
        modal = next(d for d in new if d.rule == "modal")
        assert modal.severity == "error"
        assert "should" in app.editor.text[modal.start : modal.end]
        row = panel.get_row_at(panel.diagnostics.index(modal))
        assert row[0] == f"{modal.line}:{modal.column}" and row[2] == "modal"

        # Its span is marked in the text and its line carries a marker.
        row_index, col = app.editor.offset_to_location(modal.start)
        marks = app.editor._highlights[row_index]
        assert any(name == "diag.error" for _, _, name in marks)
        assert app.editor.line_severity[row_index] == "error"

        # With the cursor on it, the status line says what is wrong and what to write.
        app.editor.move_cursor((row_index, col + 1))
        await pilot.pause()
        status = app.query_one(StatusLine).plain
        assert "modal" in status and modal.suggestion is not None

        # The fix key applies the suggestion; the diagnostic goes away after the re-analysis.
        await pilot.press("ctrl+f")
        await settle(app, pilot)
        assert "should" not in app.editor.text.split("\n")[row_index][col - 1 :]
        assert not [d for d in app.query_one(DiagnosticsPanel).diagnostics if d.rule == "modal"]
        assert app.status.modified


async def test_choosing_a_diagnostic_moves_the_cursor(tmp_path: Path) -> None:
    path = tmp_path / "p.txt"
    path.write_text(
        (TEXTS / "peg_transfer_robot.txt").read_text(encoding="utf-8").rstrip() + " The first arm grasped the ring.\n",
        encoding="utf-8",
    )
    app = make_app(path)
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        panel = app.query_one(DiagnosticsPanel)
        tense = next(d for d in panel.diagnostics if d.rule == "tense")
        panel.focus()
        panel.move_cursor(row=panel.diagnostics.index(tense))
        await pilot.press("enter")
        await pilot.pause()
        assert app.focused is app.editor
        assert app.editor.cursor_offset == tense.start
        assert app.status.errors >= 1


async def test_cursor_moves_update_actions_and_templates(tmp_path: Path) -> None:
    path = copy_text(tmp_path)
    app = make_app(path)
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        doc = app.result
        assert doc is not None
        with_templates = [s for s in doc.sentences if s.templates]
        assert len(with_templates) >= 2
        shown = []
        for s in with_templates[:2]:
            app.editor.move_cursor(app.editor.offset_to_location(s.start + 1))
            await pilot.pause()
            panel = app.query_one(TemplatesPanel)
            assert panel.current_sentence == s.index
            shown.append(panel.highlighted)
            actions = app.query_one("#actions")
            assert f"sentence {s.index + 1}" in str(actions.border_title)
        assert shown[0] != shown[1]


async def test_save_keeps_crlf_and_bom(tmp_path: Path) -> None:
    path = tmp_path / "crlf.txt"
    original = (TEXTS / "peg_transfer_robot.txt").read_text(encoding="utf-8")
    path.write_bytes(b"\xef\xbb\xbf" + original.replace("\n", "\r\n").encode("utf-8"))
    app = make_app(path)
    async with app.run_test(size=SIZE) as pilot:
        app.editor.move_cursor(end_of_text(app))
        await pilot.press(*" Then, the camera identifies a ring.")
        assert app.status.modified
        await pilot.press("ctrl+s")
        await pilot.pause()
        assert not app.status.modified
    data = path.read_bytes()
    assert data.startswith(b"\xef\xbb\xbf")
    text = data[3:].decode("utf-8")
    assert "Then, the camera identifies a ring." in text
    assert text.count("\r\n") == text.count("\n") == original.count("\n")


async def edit_and_quit(app: AutomateEditApp, pilot: Pilot[int]) -> None:
    """Type a change, then ^q: the dialog that asks about it is open."""
    await pilot.press(*"Edited. ")
    await pilot.press("ctrl+q")
    await pilot.pause()
    assert isinstance(app.screen, ConfirmScreen)


async def test_quit_with_unsaved_changes_asks(tmp_path: Path) -> None:
    path = copy_text(tmp_path)
    before = path.read_text(encoding="utf-8")
    app = make_app(path)
    async with app.run_test(size=SIZE) as pilot:
        await edit_and_quit(app, pilot)
        await pilot.press("escape")  # cancel: back to the text, nothing lost
        await pilot.pause()
        assert not isinstance(app.screen, ConfirmScreen)
        assert app.editor.text.startswith("Edited. ")
        await pilot.press("ctrl+q")
        await pilot.pause()
        await pilot.click("#answer-save")
        await pilot.pause()
    assert app.return_value == 0
    assert path.read_text(encoding="utf-8") == "Edited. " + before


async def test_the_arrow_keys_move_between_the_quit_dialog_s_buttons(tmp_path: Path) -> None:
    # Right did nothing: "Right, Enter" saved the text on "Save and quit"
    path = copy_text(tmp_path)
    before = path.read_text(encoding="utf-8")
    app = make_app(path)
    async with app.run_test(size=SIZE) as pilot:
        await edit_and_quit(app, pilot)
        await pilot.press("right", "right", "left")
        assert app.screen.focused is not None and app.screen.focused.id == "answer-discard"
        await pilot.press("enter")
        await pilot.pause()
    assert app.return_value == 0
    assert path.read_text(encoding="utf-8") == before


async def test_new_file_is_created_on_first_save(tmp_path: Path) -> None:
    path = tmp_path / "new.txt"
    app = make_app(path)
    async with app.run_test(size=SIZE) as pilot:
        await pilot.press(*"The robot has two arms.")
        await pilot.press("ctrl+s")
        await pilot.pause()
    assert path.read_text(encoding="utf-8") == "The robot has two arms."


async def test_change_on_disk_is_detected_and_reloaded(tmp_path: Path) -> None:
    path = copy_text(tmp_path)
    app = make_app(path)
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        path.write_text("The robot has one arm.\n", encoding="utf-8")
        app.check_disk()
        await until(pilot, lambda: isinstance(app.screen, ConfirmScreen))
        await pilot.click("#answer-reload")
        await until(pilot, lambda: not isinstance(app.screen, ConfirmScreen))
        assert app.editor.text == "The robot has one arm.\n"
        assert not app.status.modified


async def test_help_lists_every_rule_of_the_catalogue(tmp_path: Path) -> None:
    from core.check import CATALOGUE

    app = make_app(copy_text(tmp_path))
    async with app.run_test(size=SIZE) as pilot:
        await pilot.press("f1")
        await pilot.pause()
        assert isinstance(app.screen, HelpScreen)
        help_screen = app.screen
        await until(pilot, lambda: help_screen.catalogue is not None)
        rules = str(app.screen.query_one("#help-rules").render())
        keys = str(app.screen.query_one("#help-keys").render())
        for rule_id, rule in CATALOGUE.items():
            assert rule_id in rules and rule.example in rules
        assert "ctrl+f" in keys and "f5" in keys
        # the longest key keeps a gap before its description (it ran into it)
        assert "ctrl+home / ctrl+end  start / end of the text" in keys


async def test_save_asks_before_overwriting_a_file_changed_on_disk(tmp_path: Path) -> None:
    path = copy_text(tmp_path)
    app = AutomateEditApp(FileBuffer.open(path), load_classifier=False, cursor_blink=False, watch_interval_s=3600)
    async with app.run_test(size=SIZE) as pilot:
        await pilot.press(*"Mine. ")
        path.write_text("Theirs.\n", encoding="utf-8")
        await pilot.press("ctrl+s")
        await until(pilot, lambda: isinstance(app.screen, ConfirmScreen))
        await pilot.press("escape")  # cancel: their file stays
        await until(pilot, lambda: not isinstance(app.screen, ConfirmScreen))
        assert path.read_text(encoding="utf-8") == "Theirs.\n"
        await pilot.press("ctrl+s")
        await until(pilot, lambda: isinstance(app.screen, ConfirmScreen))
        await pilot.click("#answer-overwrite")
        await until(pilot, lambda: not isinstance(app.screen, ConfirmScreen))
    assert path.read_text(encoding="utf-8").startswith("Mine. The robot")


async def test_a_result_that_arrives_while_the_editor_closes_is_dropped(tmp_path: Path) -> None:
    # Textual removes the widgets before its message loop stops, so an analysis that finishes
    # just as the user quits is handled with the panels gone. That must not crash the exit.
    app = make_app(copy_text(tmp_path))
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        result = app.result
        assert result is not None
    app.on_analysis_ready(AnalysisReady(result, app.version + 1, 0.0))
    app.on_worker_failed(WorkerFailed("plan", "RuntimeError: late"))
    assert app.applied_version == app.version  # the late result was not applied


async def test_ctrl_end_and_ctrl_home_go_to_the_ends_of_the_text(tmp_path: Path) -> None:
    path = copy_text(tmp_path)
    app = make_app(path)
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        app.editor.focus()
        app.editor.move_cursor((2, 3))
        await pilot.press("ctrl+end")
        assert app.editor.cursor_location == app.editor.document.end
        await pilot.press("ctrl+shift+home")
        assert app.editor.selected_text == app.editor.text
        await pilot.press("ctrl+home")
        assert app.editor.cursor_location == (0, 0)
        assert app.editor.selected_text == ""
