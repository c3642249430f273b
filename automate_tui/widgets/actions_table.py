"""The actions of the sentence under the cursor (or of the whole document) with roles and operators."""

from __future__ import annotations

from rich.text import Text
from textual.app import ComposeResult
from textual.containers import VerticalScroll
from textual.widgets import Static

from core.types import Action, DocumentResult, Sentence


def _roles(action: Action) -> Text:
    t = Text(overflow="fold")
    for i, (k, v) in enumerate(action.roles.items()):
        if i:
            t.append("  ")
        t.append(k, style="dim")
        t.append(f" {v.text}")
    return t


class ActionsTable(VerticalScroll):
    """One row per action (sentence, action, agent, object, operators) with its roles wrapped under it."""

    def __init__(self, **kwargs: object) -> None:
        super().__init__(**kwargs)  # type: ignore[arg-type]
        self.whole_document = False
        self.rows: list[tuple[str, ...]] = []

    def compose(self) -> ComposeResult:
        yield Static("", id="actions-body")

    def on_mount(self) -> None:
        self.border_title = "Actions"

    def show(self, doc: DocumentResult | None, sentence: Sentence | None) -> None:
        items: list[tuple[tuple[str, ...], Action]] = []
        if doc is not None:
            sentences = list(doc.sentences) if self.whole_document or sentence is None else [sentence]
            for s in sentences:
                for a in s.actions:
                    name = a.action if a.action == a.verb else f"{a.action} ({a.verb})"
                    ops = ", ".join(a.operators) or "-"
                    items.append(((str(s.index + 1), name, a.agent_label, a.object_label, ops), a))
        self.rows = [row for row, _ in items]
        body = self.query_one("#actions-body", Static)
        if items:
            header = ("#", "action", "agent", "object", "operators")
            widths = [max(len(r[i]) for r in [header, *self.rows]) for i in range(len(header))]
            out = Text(no_wrap=False)
            out.append("  ".join(h.ljust(w) for h, w in zip(header, widths)).rstrip() + "\n", style="bold")
            for row, a in items:
                for i, (cell, w) in enumerate(zip(row, widths)):
                    style = "italic #f0c05a" if i == 2 and a.agent_label == "?" else ("bold" if i == 1 else "")
                    out.append(cell.ljust(w) + ("  " if i < len(row) - 1 else ""), style=style)
                out.append("\n" + " " * (widths[0] + 2))
                out.append_text(_roles(a))
                out.append("\n")
            out.rstrip()
            body.update(out)
        elif sentence is not None and not self.whole_document:
            body.update(Text(f"no action in this {sentence.kind} sentence", style="dim"))
        else:
            body.update(Text("no action", style="dim"))
        if self.whole_document or sentence is None:
            self.border_title = f"Actions (whole document, {len(self.rows)})"
        else:
            self.border_title = f"Actions (sentence {sentence.index + 1}, {sentence.kind})"
