"""Character offsets (what the core reports) to and from TextArea locations (row, column)."""

from __future__ import annotations

from bisect import bisect_right
from collections.abc import Callable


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
    if old == new:
        return len(old), len(old), len(new)
    n = min(len(old), len(new))
    prefix = _common(lambda k: old[:k] == new[:k], n)
    limit = n - prefix
    suffix = _common(lambda k: old[len(old) - k :] == new[len(new) - k :], limit)
    return prefix, len(old) - suffix, len(new) - suffix


def _common(same: Callable[[int], bool], n: int) -> int:
    """The largest k <= n with same(k), for a monotone predicate; slice compares run in C."""
    lo, hi = 0, n
    while lo < hi:
        mid = (lo + hi + 1) // 2
        if same(mid):
            lo = mid
        else:
            hi = mid - 1
    return lo


def map_span(start: int, end: int, shift: tuple[int, int, int]) -> tuple[int, int] | None:
    """Map ``[start, end)`` through :func:`shift_map`; None when the edit touched the span."""
    prefix, old_end, new_end = shift
    delta = new_end - old_end
    if end <= prefix:
        return start, end
    if start >= old_end:
        return start + delta, end + delta
    return None
