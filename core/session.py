"""Incremental analysis for the editor: re-analyse only what an edit touched.

An :class:`AnalysisSession` keeps, per sentence text, the parse, roles and local diagnostics (in
the Analyzer's and the Checker's caches). An edit changes the text of a few sentences; only those
are parsed and checked again. What depends on other sentences (co-reference, an otherwise
pointing back, the setup when the first paragraph changes, offsets, line and column) is
document-level and cheap, and it is recomputed on every update, so the result of ``update(text)``
is always the same as a fresh full analysis of ``text``.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from collections.abc import Iterable
from typing import Any

from core.check.document import Checker, checker_for
from core.types import DocumentResult

_RECENT = 8  # results kept for undo and redo


class AnalysisSession:
    """Analysis of one document as it is edited; thread-safe enough for one worker thread."""

    def __init__(self, analyzer: Any = None, path: str | None = None) -> None:
        if analyzer is None:
            from core.pipeline import default_analyzer

            analyzer = default_analyzer()
        self.analyzer = analyzer
        self.path = path
        self.checker: Checker = checker_for(analyzer)
        self._lock = threading.Lock()
        self._recent: OrderedDict[tuple[Any, ...], DocumentResult] = OrderedDict()
        self._problems: tuple[Any, ...] = ()
        self._result: DocumentResult | None = None
        self._changed: tuple[int, ...] = ()

    @property
    def result(self) -> DocumentResult | None:
        """The last result, None before the first update."""
        return self._result

    @property
    def changed(self) -> tuple[int, ...]:
        """Indices of the sentences whose text the last update had not seen before."""
        return self._changed

    def update(self, text: str, problems: Iterable[Any] | None = None) -> DocumentResult:
        """The whole document's result for ``text``, diagnostics included.

        ``problems`` are the planner's unknown conditions; ``None`` keeps the last ones given. A text
        seen in one of the last few updates (an undo) is answered from memory, as long as the
        analyzer's scorer is the same one.
        """
        with self._lock:
            probs = self._problems if problems is None else tuple(problems)
            key = (text, probs, id(getattr(self.analyzer, "scorer", None)))
            before = {s.text for s in self._result.sentences} if self._result is not None else set()
            hit = self._recent.get(key)
            if hit is not None:
                self._recent.move_to_end(key)
                self._changed = tuple(s.index for s in hit.sentences if s.text not in before)
                self._problems, self._result = probs, hit
                return hit
            doc = self.analyzer.analyze(text, path=self.path)
            result = self.checker.check(doc, probs)
            self._changed = tuple(s.index for s in result.sentences if s.text not in before)
            self._problems, self._result = probs, result
            self._recent[key] = result
            while len(self._recent) > _RECENT:
                self._recent.popitem(last=False)
            return result
