"""Planning, simulating and exporting from the editor, on the real planner and simulation."""

from __future__ import annotations

import json
import shutil
import threading
from pathlib import Path

import pytest
from textual.pilot import Pilot
from textual.widgets import Input

from automate_tui.app import AutomateEditApp
from automate_tui.core_bridge import CoreBridge
from automate_tui.file_buffer import FileBuffer
from automate_tui.screens.confirm_screen import ConfirmScreen
from automate_tui.screens.path_dialog import PathDialog
from automate_tui.screens.plan_dialog import PlanDialog
from automate_tui.widgets.plan_panel import PlanSteps

pytestmark = pytest.mark.model

TEXTS = Path(__file__).resolve().parent.parent / "texts"
SIZE = (160, 45)

ONE_RING = {
    "task": "peg",
    "name": "peg-one-ring",
    "seed": 0,
    "pegs": [{"id": c, "color": c, "reach": ["first_arm", "second_arm"]} for c in ("red", "green", "blue", "yellow")]
    + [{"id": f"grey_{i}", "color": "grey", "reach": ["first_arm"]} for i in range(1, 5)],
    "rings": [{"color": "red", "at": "grey_1", "reach": ["first_arm"]}],
}


def make_app(tmp_path: Path, bridge: CoreBridge | None = None) -> AutomateEditApp:
    path = tmp_path / "peg.txt"
    shutil.copy(TEXTS / "peg_transfer_robot.txt", path)
    return AutomateEditApp(FileBuffer.open(path), bridge=bridge, load_classifier=False, cursor_blink=False)


def write_scenario(tmp_path: Path, data: dict[str, object]) -> Path:
    p = tmp_path / "scenario.json"
    p.write_text(json.dumps(data), encoding="utf-8")
    return p


async def wait_for(pilot: Pilot[int], predicate: object, timeout_s: float = 120.0) -> None:
    waited = 0.0
    while waited < timeout_s:
        if predicate():  # type: ignore[operator]
            await pilot.pause()
            return
        await pilot.pause(0.1)
        waited += 0.1
    raise AssertionError("timed out")


async def choose_scenario(app: AutomateEditApp, pilot: Pilot[int], path: Path) -> None:
    assert isinstance(app.screen, PlanDialog)
    app.screen.query_one("#path", Input).value = str(path)
    await pilot.click("#go")
    await pilot.pause()


async def test_plan_shows_steps_linked_to_sentences(tmp_path: Path) -> None:
    scenario = write_scenario(tmp_path, ONE_RING)
    app = make_app(tmp_path)
    async with app.run_test(size=SIZE) as pilot:
        await pilot.press("f5")
        await pilot.pause()
        await choose_scenario(app, pilot, scenario)
        await wait_for(pilot, lambda: app.plan_result is not None)
        res = app.plan_result
        assert res.status == "found"
        steps = app.query_one(PlanSteps)
        assert steps.row_count == len(res.plan) > 0
        linked = next(i for i, s in enumerate(res.plan) if s.sentence is not None)
        steps.focus()
        steps.move_cursor(row=linked)
        await pilot.press("enter")
        await pilot.pause()
        sentence = app.result.sentences[res.plan[linked].sentence] if app.result else None
        assert sentence is not None
        row = app.editor.offset_to_location(sentence.start)[0]
        assert any(name == "focus" for _, _, name in app.editor._highlights[row])


async def test_invalid_scenario_is_a_notification_and_the_text_stays(tmp_path: Path) -> None:
    bad = write_scenario(tmp_path, {"task": "peg", "pegs": [], "rings": []})
    app = make_app(tmp_path)
    async with app.run_test(size=SIZE) as pilot:
        await pilot.press(*"Edited. ")
        text = app.editor.text
        await pilot.press("f5")
        await pilot.pause()
        await choose_scenario(app, pilot, bad)
        await wait_for(pilot, lambda: any(n.severity == "error" for n in app._notifications))
        assert app.editor.text == text
        assert "plan failed" in str(app.query_one("#plan-status").render())
        await pilot.press(*"More. ")
        assert app.editor.text.startswith("Edited. More. ")


class BrokenAnalysis(CoreBridge):
    """A core whose analysis raises, to check that the editor survives its workers."""

    def analyze_latest(self, text, path=None, cancelled=None):  # type: ignore[no-untyped-def]
        raise RuntimeError("solver exploded")


async def test_crash_in_analysis_worker_keeps_the_editor(tmp_path: Path) -> None:
    app = make_app(tmp_path, bridge=BrokenAnalysis(load_classifier=False))
    async with app.run_test(size=SIZE) as pilot:
        await wait_for(pilot, lambda: app.status.state == "error", timeout_s=10)
        await pilot.press(*"Still here. ")
        assert app.editor.text.startswith("Still here. ")
        assert any("solver exploded" in n.message for n in app._notifications)


@pytest.mark.slow
async def test_simulate_records_an_rrd_next_to_the_file(tmp_path: Path) -> None:
    scenario = write_scenario(tmp_path, ONE_RING)
    app = make_app(tmp_path)
    async with app.run_test(size=SIZE) as pilot:
        await pilot.press("f8")
        await pilot.pause()
        await choose_scenario(app, pilot, scenario)
        assert isinstance(app.screen, PathDialog)
        rrd = Path(app.screen.query_one(Input).value)
        assert rrd.parent == tmp_path and rrd.name.startswith("peg-peg-") and rrd.suffix == ".rrd"
        await pilot.click("#go")
        await wait_for(pilot, lambda: app.sim_result is not None, timeout_s=300)
        assert rrd.is_file() and rrd.stat().st_size > 0
        outcome = str(app.query_one("#sim-outcome").render())
        assert f"rerun {rrd}" in outcome
        assert ("success" in outcome) == bool(app.sim_result.success)


async def test_export_writes_templates_program_and_json(tmp_path: Path) -> None:
    app = make_app(tmp_path)
    async with app.run_test(size=SIZE) as pilot:
        await pilot.press("f9")
        await pilot.pause()
        assert isinstance(app.screen, PathDialog)
        base = tmp_path / "out"
        app.screen.query_one(Input).value = str(base)
        await pilot.click("#go")
        await wait_for(pilot, lambda: (tmp_path / "out.json").exists() and (tmp_path / "out.lp").exists())
    data = json.loads((tmp_path / "out.json").read_text(encoding="utf-8"))["documents"][0]
    assert data["setup"]["arms"] and data["sentences"]
    uni = (tmp_path / "out.ltl").read_text(encoding="utf-8")
    spot = (tmp_path / "out.spot").read_text(encoding="utf-8")
    assert "←" in uni and "->" in spot
    assert uni.count("\n") == spot.count("\n") > 0
    assert (tmp_path / "out.lp").read_text(encoding="utf-8").strip()


async def test_plan_from_the_standard_suite(tmp_path: Path) -> None:
    from textual.widgets import Select

    from automate_tui.core_bridge import list_scenarios

    suite = list_scenarios("peg")
    if not suite:
        pytest.skip("no standard peg suite under scenarios/")
    app = make_app(tmp_path)
    async with app.run_test(size=SIZE) as pilot:
        await pilot.press("f5")
        await pilot.pause()
        dialog = app.screen
        assert isinstance(dialog, PlanDialog)
        select = dialog.query_one("#suite", Select)
        select.value = suite[0].path
        await pilot.pause()
        assert dialog.query_one("#path", Input).value == suite[0].path
        await pilot.click("#go")
        await wait_for(pilot, lambda: app.plan_result is not None)
        assert app.plan_result.status == "found"
        assert Path(suite[0].path).stem in str(app.query_one("#plan-status").render())


async def test_the_plan_dialog_starts_on_the_task_of_the_text(tmp_path: Path) -> None:
    # on a tissue text, F5 opened on the peg task and its suite: a tissue scenario file then failed
    # with "this is a tissue scenario, not a peg one"
    path = tmp_path / "tissue.txt"
    shutil.copy(TEXTS / "tissue_retraction_robot.txt", path)
    app = AutomateEditApp(FileBuffer.open(path), load_classifier=False, cursor_blink=False)
    async with app.run_test(size=SIZE) as pilot:
        for key in ("f5", "f8"):
            await pilot.press(key)
            await pilot.pause()
            dialog = app.screen
            assert isinstance(dialog, PlanDialog) and dialog.chosen_task == "tissue", key
            await pilot.click("#cancel")
            await pilot.pause()


class SlowPlanner(CoreBridge):
    """The real planner, held until the test lets it go, so that a quit arrives while it runs (a
    fixed delay was not enough on a loaded machine: the plan could end before the key arrived)."""

    def __init__(self, **kw) -> None:  # type: ignore[no-untyped-def]
        super().__init__(**kw)
        self.go = threading.Event()

    def plan(self, doc, task, scenario, timeout=30.0):  # type: ignore[no-untyped-def]
        self.go.wait(timeout=120)
        return super().plan(doc, task, scenario, timeout)


async def test_quit_while_planning_asks(tmp_path: Path) -> None:
    scenario = write_scenario(tmp_path, ONE_RING)
    bridge = SlowPlanner(load_classifier=False)
    app = make_app(tmp_path, bridge=bridge)
    async with app.run_test(size=SIZE) as pilot:
        try:
            await pilot.press("f5")
            await pilot.pause()
            await choose_scenario(app, pilot, scenario)
            await wait_for(pilot, lambda: not isinstance(app.screen, PlanDialog))  # the dialog has closed
            await pilot.press("ctrl+q")
            await wait_for(pilot, lambda: isinstance(app.screen, ConfirmScreen))
            assert "plan still running" in app.screen.question  # type: ignore[attr-defined]
            await pilot.press("escape")
        finally:
            bridge.go.set()  # the plan goes on only now
        await wait_for(pilot, lambda: app.plan_result is not None)
        assert app.return_value is None
