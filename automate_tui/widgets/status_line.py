"""One line under the editor: the diagnostic under the cursor, its message and the suggested fix."""

from __future__ import annotations

from rich.text import Text
from textual.widgets import Static

from automate_tui.widgets.diagnostics_panel import fix_label
from core.types import Diagnostic

COLOURS = {"error": "#ff6b6b", "warning": "#f0c05a", "info": "#6cb6ff"}


class StatusLine(Static):
    def show(self, diagnostics: list[Diagnostic], where: str = "") -> None:
        """The most severe diagnostic under the cursor, or ``where`` (the sentence) if none."""
        if not diagnostics:
            self.update(Text(where, style="dim"))
            return
        d = diagnostics[0]
        text = Text(no_wrap=True, overflow="ellipsis")
        text.append(f" {d.severity} ", style=f"bold reverse {COLOURS.get(d.severity, '')}")
        text.append(f" {d.rule}", style="bold")
        if d.suggestion is not None:
            text.append("  ctrl+f → ", style="dim")
            text.append(fix_label(d.suggestion), style="bold green")
        text.append(f"  {d.message}")
        if len(diagnostics) > 1:
            text.append(f"  (+{len(diagnostics) - 1} more here)", style="dim")
        self.update(text)
