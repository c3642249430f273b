"""The plan as steps linked to sentences, the planner's explanation, and the simulation's progress."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from rich.text import Text
from textual.app import ComposeResult
from textual.containers import Vertical
from textual.widgets import DataTable, LoadingIndicator, ProgressBar, Static

from automate_tui.messages import PlanRequest, PlanStepChosen
from automate_tui.widgets.fit import fit_column


class PlanSteps(DataTable[Text | str]):
    def __init__(self, **kwargs: object) -> None:
        super().__init__(cursor_type="row", **kwargs)  # type: ignore[arg-type]
        self.steps: list[Any] = []

    def on_mount(self) -> None:
        for name, width in (("t", 3), ("action", 9), ("agent", 11), ("args", None), ("sentence", 8)):
            self.add_column(name, key=name, width=width)

    def show(self, steps: list[Any]) -> None:
        self.steps = list(steps)
        fit_column(self, "args", (", ".join(map(str, s.args)) for s in self.steps))
        self.clear()
        for i, s in enumerate(self.steps):
            sentence = "-" if s.sentence is None else str(s.sentence + 1)
            self.add_row(str(s.step), s.action, s.agent or "-", ", ".join(map(str, s.args)), sentence, key=str(i))

    def _emit(self, row: int) -> None:
        if 0 <= row < len(self.steps):
            self.post_message(PlanStepChosen(self.steps[row].sentence))

    def on_data_table_row_highlighted(self, event: DataTable.RowHighlighted) -> None:
        event.stop()
        if self.has_focus:
            self._emit(event.cursor_row)

    def on_data_table_row_selected(self, event: DataTable.RowSelected) -> None:
        event.stop()
        self._emit(event.cursor_row)


class PlanPanel(Vertical):
    """Shows the last plan request, a busy state while it runs, then steps or the explanation."""

    def compose(self) -> ComposeResult:
        yield Static("No plan yet: press F5 (or ctrl+p → Plan) to choose a task and a scenario.", id="plan-status")
        yield LoadingIndicator(id="plan-busy")
        yield PlanSteps(id="plan-steps")
        yield Static("", id="plan-explanation")
        yield ProgressBar(total=None, show_eta=False, id="sim-progress")
        yield Static("", id="sim-outcome")

    def on_mount(self) -> None:
        self.border_title = "Plan"
        self.query_one("#plan-busy").display = False
        self.query_one("#sim-progress").display = False

    def status(self, text: str | Text) -> None:
        self.query_one("#plan-status", Static).update(text)

    def busy(self, on: bool) -> None:
        self.query_one("#plan-busy").display = on

    def planning(self, request: PlanRequest) -> None:
        self.busy(True)
        self.status(Text(f"planning {request.task} on {Path(request.scenario).stem} …", style="bold #6cb6ff"))
        self.query_one(PlanSteps).show([])
        self.query_one("#plan-explanation", Static).update("")

    def show_plan(self, request: PlanRequest, result: Any, elapsed_s: float) -> None:
        self.busy(False)
        steps = list(getattr(result, "plan", ()) or ())
        status = getattr(result, "status", "?")
        colour = {"found": "#7bd88f", "unsatisfiable": "#ff6b6b", "timeout": "#f0c05a"}.get(status, "")
        head = Text()
        head.append(f"{status}", style=f"bold {colour}")
        head.append(f"  {request.task} · {Path(request.scenario).stem} · {len(steps)} steps · {elapsed_s:.2f} s")
        self.status(head)
        self.query_one(PlanSteps).show(steps)
        explanation = Text()
        if getattr(result, "explanation", None):
            explanation.append(result.explanation, style="#f0c05a")
        for p in getattr(result, "problems", ()) or ():
            where = f"sentence {p.sentence + 1}: " if getattr(p, "sentence", None) is not None else ""
            explanation.append(f"\n• {where}{p.message}", style="#f0c05a")
        self.query_one("#plan-explanation", Static).update(explanation)

    def failed(self, message: str) -> None:
        self.busy(False)
        self.status(Text(message, style="bold #ff6b6b"))

    def sim_started(self, rrd: str | None) -> None:
        bar = self.query_one("#sim-progress", ProgressBar)
        bar.display = True
        bar.update(total=None, progress=0)
        self.query_one("#sim-outcome", Static).update(
            Text(f"simulating … recording to {rrd}" if rrd else "simulating …", style="#6cb6ff")
        )

    def sim_progress(self, done: int, total: int, label: str) -> None:
        bar = self.query_one("#sim-progress", ProgressBar)
        bar.update(total=max(total, 1), progress=done)
        self.query_one("#sim-outcome", Static).update(Text(f"simulating … {label}", style="#6cb6ff"))

    def sim_finished(self, result: Any, rrd: str | None) -> None:
        bar = self.query_one("#sim-progress", ProgressBar)
        total = bar.total if bar.total is not None else 1.0
        bar.update(total=total, progress=total)
        ok = bool(getattr(result, "success", False))
        t = Text()
        t.append("success" if ok else "failure", style="bold #7bd88f" if ok else "bold #ff6b6b")
        exposure = getattr(result, "exposure", None)
        if exposure is not None:
            t.append(f" · exposure {exposure:.0%}")
        t.append(f" · re-plans {getattr(result, 'replans', 0)} · steps {getattr(result, 'steps', '?')}")
        reason = getattr(result, "reason", None)
        if reason:
            t.append(f"\n{reason}", style="#f0c05a")
        if rrd:
            t.append(f"\nrecording: {rrd}\nopen it with:  ", style="")
            t.append(f"rerun {rrd}", style="bold")
        self.query_one("#sim-outcome", Static).update(t)

    def sim_failed(self, message: str) -> None:
        self.query_one("#sim-progress", ProgressBar).display = False
        self.query_one("#sim-outcome", Static).update(Text(message, style="bold #ff6b6b"))
