"""One line under the editor: the diagnostic under the cursor, its message and the suggested fix."""

from __future__ import annotations

from rich.text import Text
from textual.widget import Widget

from automate_tui.widgets.diagnostics_panel import fix_label
from core.types import Diagnostic

COLOURS = {"error": "#ff6b6b", "warning": "#f0c05a", "info": "#6cb6ff"}


class StatusLine(Widget):
    """Repainted (never re-laid-out) as the cursor moves, and only when what it says changes."""

    def __init__(self, **kwargs: object) -> None:
        super().__init__(**kwargs)  # type: ignore[arg-type]
        self._key: tuple[object, ...] = ()
        self._text = Text()

    def render(self) -> Text:
        return self._text

    @property
    def plain(self) -> str:
        return self._text.plain

    def show(self, diagnostics: list[Diagnostic], where: str = "") -> None:
        """The most severe diagnostic under the cursor, or ``where`` (the sentence) if none."""
        key = (tuple(diagnostics), where)
        if key == self._key:
            return
        self._key = key
        self._text = self._line(diagnostics, where)
        self.refresh()

    @staticmethod
    def _line(diagnostics: list[Diagnostic], where: str) -> Text:
        if not diagnostics:
            return Text(where, style="dim", no_wrap=True, overflow="ellipsis")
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
        return text
