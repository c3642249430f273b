"""Every diagnostic as ``line:col severity rule message``; choosing one moves the cursor there."""

from __future__ import annotations

from rich.text import Text
from textual.binding import Binding
from textual.widgets import DataTable

from automate_tui.messages import DiagnosticChosen
from automate_tui.widgets.fit import fit_column
from core.types import Diagnostic

SEVERITY_COLOUR = {"error": "#ff6b6b", "warning": "#f0c05a", "info": "#6cb6ff"}


def plural(n: int, word: str) -> str:
    return f"{n} {word}{'' if n == 1 else 's'}"


def fix_label(suggestion: str) -> str:
    """How a suggested replacement reads to a person: an empty one deletes the span."""
    return "delete it" if suggestion == "" else repr(suggestion)


class DiagnosticsPanel(DataTable[Text | str]):
    BINDINGS = [Binding("enter", "choose", "Go to", show=False)]

    def __init__(self, **kwargs: object) -> None:
        super().__init__(cursor_type="row", zebra_stripes=False, **kwargs)  # type: ignore[arg-type]
        self.diagnostics: list[Diagnostic] = []
        self._shown = False

    def on_mount(self) -> None:
        self.add_column("where", key="where", width=7)
        self.add_column("severity", key="severity", width=8)
        self.add_column("rule", key="rule", width=19)
        self.add_column("message", key="message")
        self.border_title = "Diagnostics"

    def show(self, diagnostics: list[Diagnostic]) -> None:
        if self._shown and list(diagnostics) == self.diagnostics:
            return
        self._shown = True
        keep = self.cursor_row
        self.diagnostics = list(diagnostics)
        fit_column(self, "message", (d.message for d in self.diagnostics))
        self.clear()
        for i, d in enumerate(self.diagnostics):
            colour = SEVERITY_COLOUR.get(d.severity, "")
            message = d.message
            self.add_row(
                f"{d.line}:{d.column}",
                Text(d.severity, style=f"bold {colour}"),
                d.rule,
                message,
                key=str(i),
            )
        if self.diagnostics:
            self.move_cursor(row=min(max(keep, 0), len(self.diagnostics) - 1), scroll=False)
        errors = sum(d.severity == "error" for d in diagnostics)
        warnings = sum(d.severity == "warning" for d in diagnostics)
        self.border_title = f"Diagnostics ({plural(errors, 'error')}, {plural(warnings, 'warning')})"

    @property
    def current(self) -> Diagnostic | None:
        if not self.diagnostics or not (0 <= self.cursor_row < len(self.diagnostics)):
            return None
        return self.diagnostics[self.cursor_row]

    def on_data_table_row_selected(self, event: DataTable.RowSelected) -> None:
        event.stop()
        if event.row_key.value is not None:
            self.post_message(DiagnosticChosen(self.diagnostics[int(event.row_key.value)]))

    def action_choose(self) -> None:
        if self.current is not None:
            self.post_message(DiagnosticChosen(self.current))
