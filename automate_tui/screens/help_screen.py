"""Every rule of the catalogue (its own explanation and example) and every key binding."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from rich.text import Text
from textual import work
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import VerticalScroll
from textual.screen import ModalScreen
from textual.widgets import Static

from automate_tui.messages import CatalogueReady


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
    width = max((len(key) for key, _ in bindings), default=0) + 2  # the longest key still has a gap
    for key, description in bindings:
        t.append(f"  {key:<{width}}", style="bold #6cb6ff")
        t.append(f"{description}\n")
    return t


class HelpScreen(ModalScreen[None]):
    """Keys at once; the rules as soon as the catalogue is imported (in a thread: importing the
    checker imports spaCy, which must never block the UI while the models load)."""

    BINDINGS = [Binding("escape,q,f1", "close", "Close")]

    def __init__(self, load_catalogue: Callable[[], dict[str, Any]], bindings: list[tuple[str, str]]) -> None:
        super().__init__()
        self.load_catalogue = load_catalogue
        self.key_bindings = bindings
        self.catalogue: dict[str, Any] | None = None

    def compose(self) -> ComposeResult:
        with VerticalScroll(classes="dialog help"):
            yield Static(Text("Keys", style="bold underline"))
            yield Static(bindings_text(self.key_bindings), id="help-keys")
            yield Static(Text("Language rules", style="bold underline"))
            yield Static(Text("loading the rule catalogue …", style="dim"), id="help-rules")
            yield Static(Text("escape closes this screen", style="dim"))

    def on_mount(self) -> None:
        self.fetch()

    @work(thread=True, exit_on_error=False)
    def fetch(self) -> None:
        try:
            catalogue = self.load_catalogue()
        except Exception as exc:
            self.post_message(
                CatalogueReady(None, f"The rule catalogue is not available ({type(exc).__name__}: {exc}).")
            )
            return
        self.post_message(CatalogueReady(catalogue))

    def on_catalogue_ready(self, message: CatalogueReady) -> None:
        self.catalogue = message.catalogue
        rules = self.query_one("#help-rules", Static)
        rules.update(rules_text(message.catalogue) if message.catalogue else message.error)

    def action_close(self) -> None:
        self.dismiss(None)
