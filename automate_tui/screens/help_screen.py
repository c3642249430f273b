"""Every rule of the catalogue (its own explanation and example) and every key binding."""

from __future__ import annotations

from typing import Any

from rich.text import Text
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import VerticalScroll
from textual.screen import ModalScreen
from textual.widgets import Static


def rules_text(catalogue: dict[str, Any]) -> Text:
    t = Text()
    for rule_id, rule in catalogue.items():
        sev = getattr(rule, "severity", "")
        t.append(f"{rule_id}", style="bold")
        t.append(f"  ({sev})\n", style="dim")
        for label, attr in (
            ("", "explanation"),
            ("example:  ", "example"),
            ("fixed:    ", "fixed_example"),
        ):
            value = getattr(rule, attr, None)
            if value:
                t.append(f"    {label}", style="dim")
                t.append(f"{value}\n", style="italic" if label else "")
        t.append("\n")
    return t


def bindings_text(bindings: list[tuple[str, str]]) -> Text:
    t = Text()
    for key, description in bindings:
        t.append(f"  {key:<14}", style="bold #6cb6ff")
        t.append(f"{description}\n")
    return t


class HelpScreen(ModalScreen[None]):
    BINDINGS = [Binding("escape,q,f1", "close", "Close")]

    def __init__(self, catalogue: dict[str, Any] | None, bindings: list[tuple[str, str]], error: str = "") -> None:
        super().__init__()
        self.catalogue = catalogue
        self.key_bindings = bindings
        self.error = error

    def compose(self) -> ComposeResult:
        with VerticalScroll(classes="dialog help"):
            yield Static(Text("Keys", style="bold underline"))
            yield Static(bindings_text(self.key_bindings), id="help-keys")
            yield Static(Text("Language rules", style="bold underline"))
            if self.catalogue:
                yield Static(rules_text(self.catalogue), id="help-rules")
            else:
                yield Static(self.error or "The rule catalogue is not available.", id="help-rules")
            yield Static(Text("escape closes this screen", style="dim"))

    def action_close(self) -> None:
        self.dismiss(None)
