"""Column widths that a DataTable does not have to measure later.

Textual 8.2's DataTable measures an auto-width column when its message queue is next idle, but
it does not drop the lines it rendered before that: on a busy machine the panel can keep showing
a column cut to its label's width ("message") until something else redraws it. Sizing the column
before the rows go in avoids the late measurement altogether.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from rich.cells import cell_len
from rich.text import Text


def fit_column(table: Any, key: str, cells: Iterable[str | Text]) -> None:
    """Give column ``key`` of ``table`` the width of its widest cell (or its label), fixed.

    Call it before ``clear()`` and ``add_row``: the new width then holds for every line drawn.
    """
    column = next(c for c in table.ordered_columns if c.key.value == key)
    widest = max((cell_len(c.plain if isinstance(c, Text) else c) for c in cells), default=0)
    column.width = max(cell_len(column.label.plain), widest)
    column.auto_width = False
