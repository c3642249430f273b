"""The LTL templates in Unicode, the current sentence's highlighted; choosing one goes to its sentence."""

from __future__ import annotations

from rich.text import Text
from textual.widgets import DataTable

from automate_tui.messages import TemplateChosen
from automate_tui.widgets.fit import fit_column
from core import ltl
from core.types import DocumentResult

CURRENT = "bold reverse"


class TemplatesPanel(DataTable[Text | str]):
    def __init__(self, **kwargs: object) -> None:
        super().__init__(cursor_type="row", show_cursor=False, **kwargs)  # type: ignore[arg-type]
        self._rows: list[tuple[int, str]] = []
        self.current_sentence: int | None = None

    def on_mount(self) -> None:
        self.add_column("#", key="sentence", width=3)
        self.add_column("template", key="template")
        self.border_title = "LTL templates"

    def show(self, doc: DocumentResult | None, current: int | None) -> None:
        self._rows = [(i, ltl.unicode(t)) for i, t in doc.templates] if doc is not None else []
        self.current_sentence = current
        fit_column(self, "template", (text for _i, text in self._rows))
        self.clear()
        first_current = None
        for row, (i, text) in enumerate(self._rows):
            style = CURRENT if i == current else ""
            if i == current and first_current is None:
                first_current = row
            self.add_row(Text(str(i + 1), style=style), Text(text, style=style), key=str(row))
        if first_current is not None:
            self.move_cursor(row=first_current, scroll=True)
        self.border_title = f"LTL templates ({len(self._rows)})"

    @property
    def highlighted(self) -> list[str]:
        """The templates of the current sentence, as shown."""
        return [t for i, t in self._rows if i == self.current_sentence]

    def on_focus(self) -> None:
        self.show_cursor = True

    def on_blur(self) -> None:
        self.show_cursor = False

    def on_data_table_row_selected(self, event: DataTable.RowSelected) -> None:
        event.stop()
        if event.row_key.value is not None:
            self.post_message(TemplateChosen(self._rows[int(event.row_key.value)][0]))
