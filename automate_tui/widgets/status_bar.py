"""File name, modified marker, analysis state and the error / warning counts."""

from __future__ import annotations

from rich.text import Text
from textual.reactive import reactive
from textual.widgets import Static

STATE_STYLE = {
    "model loading": "bold #f0c05a",
    "parsing": "#6cb6ff",
    "up to date": "#7bd88f",
    "error": "bold #ff6b6b",
}


class StatusBar(Static):
    file_name: reactive[str] = reactive("")
    modified: reactive[bool] = reactive(False)
    state: reactive[str] = reactive("starting")
    errors: reactive[int] = reactive(0)
    warnings: reactive[int] = reactive(0)
    extra: reactive[str] = reactive("")

    def render(self) -> Text:
        t = Text(no_wrap=True, overflow="ellipsis")
        t.append(f" {self.file_name or '(new file)'}", style="bold")
        t.append(" [+]" if self.modified else "    ", style="bold #f0c05a")
        t.append("  │  ")
        t.append(self.state, style=STATE_STYLE.get(self.state, ""))
        t.append("  │  ")
        t.append(f"{self.errors} error{'s' if self.errors != 1 else ''}", style="#ff6b6b" if self.errors else "")
        t.append(", ")
        t.append(
            f"{self.warnings} warning{'s' if self.warnings != 1 else ''}", style="#f0c05a" if self.warnings else ""
        )
        if self.extra:
            t.append("  │  ")
            t.append(self.extra, style="dim")
        return t
