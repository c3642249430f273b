"""Character offsets (what the core reports) to and from TextArea locations (row, column)."""

from __future__ import annotations

from bisect import bisect_right


class LineIndex:
    """Start offset of every line of a ``"\\n"`` text, for O(log n) conversions."""

    def __init__(self, text: str) -> None:
        self.text = text
        starts = [0]
        pos = text.find("\n")
        while pos != -1:
            starts.append(pos + 1)
            pos = text.find("\n", pos + 1)
        self.starts = starts

    def location(self, offset: int) -> tuple[int, int]:
        offset = max(0, min(offset, len(self.text)))
        row = bisect_right(self.starts, offset) - 1
        return row, offset - self.starts[row]

    def offset(self, location: tuple[int, int]) -> int:
        row, col = location
        row = max(0, min(row, len(self.starts) - 1))
        end = self.starts[row + 1] - 1 if row + 1 < len(self.starts) else len(self.text)
        return min(self.starts[row] + max(0, col), end)


def shift_map(old: str, new: str) -> tuple[int, int, int]:
    """The one changed region between two texts: ``(prefix, old_end, new_end)``.

    An offset ``o`` in ``old`` maps to ``o`` if ``o <= prefix``, to ``o + (new_end - old_end)``
    if ``o >= old_end``, and falls inside the edit otherwise. Used to keep diagnostics on
    their words while the next analysis is on its way.
    """
    n = min(len(old), len(new))
    prefix = 0
    while prefix < n and old[prefix] == new[prefix]:
        prefix += 1
    suffix = 0
    while suffix < n - prefix and old[len(old) - 1 - suffix] == new[len(new) - 1 - suffix]:
        suffix += 1
    return prefix, len(old) - suffix, len(new) - suffix


def map_span(start: int, end: int, shift: tuple[int, int, int]) -> tuple[int, int] | None:
    """Map ``[start, end)`` through :func:`shift_map`; None when the edit touched the span."""
    prefix, old_end, new_end = shift
    delta = new_end - old_end
    if end <= prefix:
        return start, end
    if start >= old_end:
        return start + delta, end + delta
    return None
