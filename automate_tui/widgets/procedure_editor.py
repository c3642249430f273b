"""The text area, with diagnostics marked in the text and a severity marker in the gutter."""

from __future__ import annotations

from collections import defaultdict

from rich.segment import Segment
from rich.style import Style
from textual.binding import Binding
from textual.strip import Strip
from textual.widgets import TextArea
from textual.widgets.text_area import TextAreaTheme

from automate_tui.offsets import LineIndex, map_span, shift_map
from core.types import Diagnostic

SEVERITY_RANK = {"error": 0, "warning": 1, "info": 2}
MARKERS = {"error": "●", "warning": "▲", "info": "•"}
SEVERITY_STYLE = {
    "error": Style(color="#ff6b6b", underline=True, bold=True),
    "warning": Style(color="#f0c05a", underline=True),
    "info": Style(color="#6cb6ff", underline=True),
}
MARKER_STYLE = {
    "error": Style(color="#ff6b6b", bold=True),
    "warning": Style(color="#f0c05a", bold=True),
    "info": Style(color="#6cb6ff"),
}
FOCUS_STYLE = Style(bgcolor="#3b3f73")
THEME = TextAreaTheme(
    name="automate",
    syntax_styles={
        **{f"diag.{sev}": style for sev, style in SEVERITY_STYLE.items()},
        "focus": FOCUS_STYLE,
    },
)


def _utf8_columns(line: str) -> list[int]:
    """Byte offset of each character column (TextArea highlights are in UTF-8 bytes)."""
    out = [0]
    for ch in line:
        out.append(out[-1] + len(ch.encode("utf-8")))
    return out


class ProcedureEditor(TextArea):
    """A plain-text TextArea that draws the diagnostics it is given.

    Diagnostics arrive with offsets into the analysed text. While the user keeps typing, they
    are carried along the edit (spans before or after it keep their words; spans the edit
    touched disappear) until the next analysis replaces them.
    """

    # TextArea has no keys for the start and end of the document, which every editor has.
    BINDINGS = [
        Binding("ctrl+home", "cursor_document_start", "Document start", show=False),
        Binding("ctrl+end", "cursor_document_end", "Document end", show=False),
        Binding("ctrl+shift+home", "cursor_document_start(True)", "Select to start", show=False),
        Binding("ctrl+shift+end", "cursor_document_end(True)", "Select to end", show=False),
    ]

    def __init__(self, text: str = "", **kwargs: object) -> None:
        super().__init__(text, soft_wrap=True, show_line_numbers=True, tab_behavior="focus", **kwargs)  # type: ignore[arg-type]
        self._diag_source = ""
        self._diagnostics: tuple[Diagnostic, ...] = ()
        self._focus_span: tuple[int, int] | None = None
        self._focus_source = ""
        self.line_severity: dict[int, str] = {}
        self.register_theme(THEME)
        self.theme = "automate"

    # -- what the app sets ------------------------------------------------------------
    def set_diagnostics(self, diagnostics: tuple[Diagnostic, ...] | list[Diagnostic], source_text: str) -> None:
        self._diagnostics = tuple(diagnostics)
        self._diag_source = source_text
        self._build_highlight_map()
        self.refresh()

    def set_focus_span(self, span: tuple[int, int] | None, source_text: str = "") -> None:
        """Highlight a stretch of text (a plan step's sentence); None clears it."""
        self._focus_span = span
        self._focus_source = source_text
        self._build_highlight_map()
        self.refresh()

    def live_diagnostics(self) -> list[tuple[Diagnostic, int, int]]:
        """The diagnostics with their spans mapped onto the text as it is now."""
        text = self.text
        if text == self._diag_source:
            return [(d, d.start, d.end) for d in self._diagnostics]
        shift = shift_map(self._diag_source, text)
        out = []
        for d in self._diagnostics:
            mapped = map_span(d.start, d.end, shift)
            if mapped is not None:
                out.append((d, mapped[0], mapped[1]))
        return out

    def diagnostics_at(self, offset: int) -> list[Diagnostic]:
        """Diagnostics whose span holds ``offset`` (the cursor), most severe first."""
        hits = [d for d, s, e in self.live_diagnostics() if s <= offset < e or (s == e == offset)]
        if not hits:
            hits = [d for d, s, e in self.live_diagnostics() if e == offset and e > s]
        return sorted(hits, key=lambda d: SEVERITY_RANK.get(d.severity, 9))

    @property
    def cursor_offset(self) -> int:
        return LineIndex(self.text).offset(self.cursor_location)

    def offset_to_location(self, offset: int) -> tuple[int, int]:
        return LineIndex(self.text).location(offset)

    def action_cursor_document_start(self, select: bool = False) -> None:
        self.move_cursor((0, 0), select=select)

    def action_cursor_document_end(self, select: bool = False) -> None:
        self.move_cursor(self.document.end, select=select)

    # -- drawing ----------------------------------------------------------------------
    def _build_highlight_map(self) -> None:
        self._line_cache.clear()
        highlights = self._highlights
        highlights.clear()
        if not hasattr(self, "_diagnostics"):
            return
        text = self.text
        index = LineIndex(text)
        lines = text.split("\n")
        columns: dict[int, list[int]] = {}

        def byte_col(row: int, col: int) -> int:
            if row not in columns:
                columns[row] = _utf8_columns(lines[row])
            cols = columns[row]
            return cols[min(col, len(cols) - 1)]

        def add(start: int, end: int, name: str) -> None:
            (r0, c0), (r1, c1) = index.location(start), index.location(end)
            for row in range(r0, r1 + 1):
                a = c0 if row == r0 else 0
                b = c1 if row == r1 else len(lines[row])
                if b > a:
                    highlights[row].append((byte_col(row, a), byte_col(row, b), name))

        severities: dict[int, str] = defaultdict(str)
        if self._focus_span is not None:
            span = self._focus_span
            if self._focus_source and self._focus_source != text:
                span = map_span(span[0], span[1], shift_map(self._focus_source, text))  # type: ignore[assignment]
            if span is not None:
                add(span[0], span[1], "focus")
        # Less severe first so that the most severe style is applied last and wins.
        live = sorted(self.live_diagnostics(), key=lambda t: -SEVERITY_RANK.get(t[0].severity, 9))
        for d, start, end in live:
            if end <= start:
                end = min(start + 1, len(text))
            add(start, end, f"diag.{d.severity}")
            row = index.location(start)[0]
            old = severities.get(row)
            if not old or SEVERITY_RANK[d.severity] < SEVERITY_RANK.get(old, 9):
                severities[row] = d.severity
        self.line_severity = dict(severities)

    def _render_line(self, y: int) -> Strip:
        strip = super()._render_line(y)
        if not self.show_line_numbers or not self.line_severity:
            return strip
        try:
            line_index, section = self.wrapped_document._offset_to_line_info[y + self.scroll_offset.y]
        except (IndexError, TypeError):
            return strip
        severity = self.line_severity.get(line_index)
        if section != 0 or not severity:
            return strip
        width = self.gutter_width
        theme = self._theme
        on_cursor_line = self.highlight_cursor_line and self.selection.end[0] == line_index
        gutter_style = (
            (theme.cursor_line_gutter_style if on_cursor_line else theme.gutter_style) if theme else None
        ) or Style()
        number = f"{line_index + self.line_number_start:>{width - 2}}"
        gutter = Strip(
            [
                Segment(number, gutter_style),
                Segment(MARKERS[severity], gutter_style + MARKER_STYLE[severity]),
                Segment(" ", gutter_style),
            ],
            cell_length=width,
        )
        return Strip.join([gutter, strip.crop(width, strip.cell_length)])
