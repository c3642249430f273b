"""Diagnostics stay on their words while the user types ahead of the next analysis."""

from __future__ import annotations

import random

import pytest

from automate_tui.offsets import LineIndex, map_span, shift_map


def test_line_index_round_trips() -> None:
    text = "ab\n\ncdé\nf"
    idx = LineIndex(text)
    for offset in range(len(text) + 1):
        assert idx.offset(idx.location(offset)) == offset
    assert idx.location(3) == (1, 0) and idx.location(len(text)) == (3, 1)
    assert idx.offset((0, 99)) == 2  # clamped to the end of the line


@pytest.mark.parametrize(
    ("old", "new", "span", "expected"),
    [
        ("The arm should grasp.", "The first arm should grasp.", (8, 14), (14, 20)),  # insert before
        ("The arm should grasp.", "The arm should grasp it.", (8, 14), (8, 14)),  # insert after
        ("The arm should grasp.", "The arm shall grasp.", (8, 14), None),  # edit inside
        ("When x. Then y.", "When x. Then y. More.", (0, 4), (0, 4)),
    ],
)
def test_map_span_follows_the_edit(old: str, new: str, span: tuple[int, int], expected: object) -> None:
    assert map_span(*span, shift_map(old, new)) == expected
    if expected is not None:
        s, e = expected  # type: ignore[misc]
        assert new[s:e] == old[span[0] : span[1]]


def test_shift_map_matches_a_plain_scan() -> None:
    rng = random.Random(7)
    for _ in range(300):
        old = "".join(rng.choice("ab \n") for _ in range(rng.randint(0, 30)))
        i, j = sorted(rng.randint(0, len(old)) for _ in range(2))
        new = old[:i] + "".join(rng.choice("abc") for _ in range(rng.randint(0, 4))) + old[j:]
        prefix, old_end, new_end = shift_map(old, new)
        assert old[:prefix] == new[:prefix]
        assert old[old_end:] == new[new_end:]
        assert prefix <= old_end and prefix <= new_end
        assert old_end - prefix <= j - i or new == old
