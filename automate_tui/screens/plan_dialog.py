"""Choose a task and a scenario (one of the standard suites, or a file) and start the planner."""

from __future__ import annotations

from pathlib import Path

from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.screen import ModalScreen
from textual.widgets import Button, Input, Label, RadioButton, RadioSet, Select, Static

from automate_tui.core_bridge import TASKS, ScenarioChoice, list_scenarios
from automate_tui.messages import PlanRequest


class PlanDialog(ModalScreen[PlanRequest | None]):
    BINDINGS = [Binding("escape", "cancel", "Cancel")]

    def __init__(self, task: str = "peg", scenario: str = "", title: str = "Plan", action: str = "Plan") -> None:
        super().__init__()
        self.chosen_task = task if task in TASKS else "peg"
        self.scenario = scenario
        self.title_text = title
        self.action_label = action
        self.choices: list[ScenarioChoice] = []

    def compose(self) -> ComposeResult:
        with Vertical(classes="dialog"):
            yield Static(self.title_text, classes="question")
            yield Label("Task")
            with RadioSet(id="task"):
                for t in TASKS:
                    yield RadioButton(t, value=(t == self.chosen_task), id=f"task-{t}")
            yield Label("Scenario from the standard suites")
            yield Select[str]([], id="suite", prompt="(choose a scenario)", allow_blank=True)
            yield Label("… or a scenario file")
            yield Input(value=self.scenario, placeholder="path/to/scenario.json", id="path")
            yield Static("", id="dialog-error")
            with Horizontal(classes="buttons"):
                yield Button(self.action_label, variant="primary", id="go")
                yield Button("Cancel", id="cancel")

    def on_mount(self) -> None:
        self._fill(self.chosen_task)

    def _fill(self, task: str) -> None:
        self.chosen_task = task
        self.choices = list_scenarios(task)
        select = self.query_one("#suite", Select)
        select.set_options([(c.name, c.path) for c in self.choices])
        if self.scenario in [c.path for c in self.choices]:
            select.value = self.scenario
        if not self.choices:
            self.query_one("#dialog-error", Static).update(f"no {task} scenarios under scenarios/: give a file")

    def on_radio_set_changed(self, event: RadioSet.Changed) -> None:
        event.stop()
        label = str(event.pressed.label)
        if label in TASKS:
            self.query_one("#dialog-error", Static).update("")
            self._fill(label)

    def on_select_changed(self, event: Select.Changed) -> None:
        event.stop()
        if isinstance(event.value, str):
            self.query_one("#path", Input).value = event.value

    def on_input_submitted(self, event: Input.Submitted) -> None:
        event.stop()
        self._go()

    def on_button_pressed(self, event: Button.Pressed) -> None:
        event.stop()
        if event.button.id == "go":
            self._go()
        else:
            self.dismiss(None)

    def _go(self) -> None:
        path = self.query_one("#path", Input).value.strip()
        if not path:
            self.query_one("#dialog-error", Static).update("choose a scenario or type a file path")
            return
        p = Path(path).expanduser()
        if not p.is_file():
            self.query_one("#dialog-error", Static).update(f"{p}: no such file")
            return
        self.dismiss(PlanRequest(self.chosen_task, str(p)))

    def action_cancel(self) -> None:
        self.dismiss(None)
