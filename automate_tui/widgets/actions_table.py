"""The actions of the sentence under the cursor (or of the whole document) with roles and operators."""

from __future__ import annotations

from rich.text import Text
from textual.widgets import DataTable

from core.types import Action, DocumentResult, Sentence


def _roles(action: Action) -> str:
    return "; ".join(f"{k}={v.text}" for k, v in action.roles.items())


class ActionsTable(DataTable[Text | str]):
    def __init__(self, **kwargs: object) -> None:
        super().__init__(cursor_type="row", **kwargs)  # type: ignore[arg-type]
        self.whole_document = False

    def on_mount(self) -> None:
        for name, width in (("#", 3), ("action", 9), ("agent", 10), ("object", 9), ("operators", 12), ("roles", None)):
            self.add_column(name, key=name, width=width)
        self.border_title = "Actions"

    def show(self, doc: DocumentResult | None, sentence: Sentence | None) -> None:
        self.clear()
        if doc is None:
            return
        sentences = list(doc.sentences) if self.whole_document or sentence is None else [sentence]
        for s in sentences:
            for a in s.actions:
                agent = a.agent or Text("?", style="italic")
                self.add_row(
                    str(s.index + 1),
                    a.action if a.action == a.verb else f"{a.action} ({a.verb})",
                    agent,
                    a.object or "-",
                    ", ".join(a.operators) or "-",
                    _roles(a),
                )
        if self.whole_document or sentence is None:
            self.border_title = "Actions (whole document)"
        else:
            self.border_title = f"Actions (sentence {sentence.index + 1}, {sentence.kind})"
