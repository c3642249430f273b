"""The actions of the sentence under the cursor (or of the whole document) with roles and operators."""

from __future__ import annotations

from rich.table import Table
from rich.text import Text
from textual.app import ComposeResult
from textual.containers import VerticalScroll
from textual.widgets import Static

from core.types import Action, DocumentResult, Sentence


def _roles(action: Action) -> Text:
    t = Text()
    for i, (k, v) in enumerate(action.roles.items()):
        if i:
            t.append("; ")
        t.append(k, style="dim")
        t.append(f" {v.text}")
    return t


class ActionsTable(VerticalScroll):
    """A wrapped table (roles can be long), scrollable when the document has many actions."""

    def __init__(self, **kwargs: object) -> None:
        super().__init__(**kwargs)  # type: ignore[arg-type]
        self.whole_document = False
        self.rows: list[tuple[str, ...]] = []

    def compose(self) -> ComposeResult:
        yield Static("", id="actions-body")

    def on_mount(self) -> None:
        self.border_title = "Actions"

    def show(self, doc: DocumentResult | None, sentence: Sentence | None) -> None:
        table = Table(box=None, expand=True, pad_edge=False, header_style="bold")
        table.add_column("#", width=3, no_wrap=True)
        table.add_column("action", no_wrap=True)
        table.add_column("agent", no_wrap=True)
        table.add_column("object", no_wrap=True)
        table.add_column("ops", no_wrap=True)
        table.add_column("roles", ratio=1, overflow="fold")
        self.rows = []
        if doc is not None:
            sentences = list(doc.sentences) if self.whole_document or sentence is None else [sentence]
            for s in sentences:
                for a in s.actions:
                    name = a.action if a.action == a.verb else f"{a.action} ({a.verb})"
                    ops = ", ".join(a.operators) or "-"
                    row = (str(s.index + 1), name, a.agent or "?", a.object or "-", ops)
                    self.rows.append(row)
                    agent = Text(row[2], style="italic #f0c05a") if a.agent is None else row[2]
                    table.add_row(row[0], row[1], agent, row[3], row[4], _roles(a))
        body = self.query_one("#actions-body", Static)
        if self.rows:
            body.update(table)
        elif sentence is not None and not self.whole_document:
            body.update(Text(f"no action in this {sentence.kind} sentence", style="dim"))
        else:
            body.update(Text("no action", style="dim"))
        if self.whole_document or sentence is None:
            self.border_title = f"Actions (whole document, {len(self.rows)})"
        else:
            self.border_title = f"Actions (sentence {sentence.index + 1}, {sentence.kind})"
