"""A question with a few answers (unsaved changes, file changed on disk); dismisses with the answer."""

from __future__ import annotations

from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.screen import ModalScreen
from textual.widgets import Button, Static


class ConfirmScreen(ModalScreen[str]):
    # the arrow keys move along the row of buttons, as in any dialog (Tab and Shift+Tab too); with
    # Enter only, "Right, Enter" on "Save and quit" saved a text its author meant to drop
    BINDINGS = [
        Binding("escape", "cancel", "Cancel"),
        Binding("left", "previous_button", show=False),
        Binding("right", "next_button", show=False),
    ]

    def __init__(self, question: str, choices: list[tuple[str, str]], cancel: str = "cancel") -> None:
        """``choices``: (answer id, button label); the first is the default (focused)."""
        super().__init__()
        self.question = question
        self.choices = choices
        self.cancel_answer = cancel

    def compose(self) -> ComposeResult:
        with Vertical(classes="dialog"):
            yield Static(self.question, classes="question")
            with Horizontal(classes="buttons"):
                for i, (answer, label) in enumerate(self.choices):
                    yield Button(label, id=f"answer-{answer}", variant="primary" if i == 0 else "default")

    def on_mount(self) -> None:
        self.query(Button).first().focus()

    def on_button_pressed(self, event: Button.Pressed) -> None:
        event.stop()
        assert event.button.id is not None
        self.dismiss(event.button.id.removeprefix("answer-"))

    def action_next_button(self) -> None:
        self.focus_next(Button)

    def action_previous_button(self) -> None:
        self.focus_previous(Button)

    def action_cancel(self) -> None:
        self.dismiss(self.cancel_answer)
