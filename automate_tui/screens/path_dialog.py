"""Ask for one path (where to save the recording, the exports, or the file itself)."""

from __future__ import annotations

from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.screen import ModalScreen
from textual.widgets import Button, Input, Label, RadioButton, RadioSet, Static

from automate_tui.core_bridge import TASKS


class PathDialog(ModalScreen[str | None]):
    """Dismisses with the path, or None. With ``task`` given, a task choice is shown too and
    the chosen one is in :attr:`chosen_task` when it dismisses."""

    BINDINGS = [Binding("escape", "cancel", "Cancel")]

    def __init__(self, question: str, value: str, action: str = "OK", task: str | None = None) -> None:
        super().__init__()
        self.question = question
        self.value = value
        self.action_label = action
        self.ask_task = task is not None
        self.chosen_task = task or TASKS[0]

    def compose(self) -> ComposeResult:
        with Vertical(classes="dialog"):
            yield Static(self.question, classes="question")
            if self.ask_task:
                yield Label("Task (for the ASP program)")
                with RadioSet(id="task"):
                    for t in TASKS:
                        yield RadioButton(t, value=(t == self.chosen_task), id=f"task-{t}")
            yield Input(value=self.value, id="path")
            with Horizontal(classes="buttons"):
                yield Button(self.action_label, variant="primary", id="go")
                yield Button("Cancel", id="cancel")

    def on_mount(self) -> None:
        self.query_one(Input).focus()

    def on_radio_set_changed(self, event: RadioSet.Changed) -> None:
        event.stop()
        self.chosen_task = str(event.pressed.label)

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
        value = self.query_one(Input).value.strip()
        self.dismiss(value or None)

    def action_cancel(self) -> None:
        self.dismiss(None)
