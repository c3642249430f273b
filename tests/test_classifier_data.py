"""The SPKS split and the metrics every reported figure rests on.

The data set is read from ``<repo>/../shared/data/spks`` (or ``$AUTOMATE_SPKS``); it is never copied
into the repository, so these tests skip when it is absent.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from core.classifier.data import DataError, default_location, is_test, load_spks
from core.classifier.train import fold, metrics

REPO = Path(__file__).resolve().parents[1]
SPKS = default_location(REPO)
needs_spks = pytest.mark.skipif(
    not (SPKS / "SPKS.txt").is_file(), reason=f"SPKS data not found at {SPKS} (set AUTOMATE_SPKS)"
)


@needs_spks
def test_split_has_the_readme_counts() -> None:
    split = load_spks(SPKS)
    assert len(split.test) == 420
    assert len(split.train) == 1757
    assert sum(e.label for e in split.test) == 301
    assert split.dropped_conflicting == 36
    texts = [e.text for e in split.train + split.test]
    assert len(set(texts)) == len(texts), "every sentence once"
    assert all(t == t.strip() and t for t in texts)
    assert all(is_test(e.text) for e in split.test)
    assert not any(is_test(e.text) for e in split.train)
    assert {fold(e.text) for e in split.train} == {1, 2, 3, 4}


def test_split_rules_on_a_made_up_file(tmp_path: Path) -> None:
    # A made-up file in the SPKS format: CRLF, leading spaces, a duplicate, a conflicting sentence.
    lines = [
        "label@sentence",
        "__label__1@  Cut the suture.",
        "__label__1@ Cut the suture.  ",
        "__label__2@  The liver is large.",
        "__label__1@  The port is placed.",
        "__label__2@  The port is placed.",
    ]
    (tmp_path / "SPKS.txt").write_bytes("\r\n".join(lines).encode("utf-8") + b"\r\n")
    split = load_spks(tmp_path)
    got = sorted((e.text, e.label) for e in split.train + split.test)
    assert got == [("Cut the suture.", 1), ("The liver is large.", 0)]
    assert split.dropped_conflicting == 1


def test_malformed_data_is_one_clear_error(tmp_path: Path) -> None:
    with pytest.raises(DataError, match="no SPKS.txt"):
        load_spks(tmp_path)
    (tmp_path / "SPKS.txt").write_text("label@sentence\nnot a label line\n", encoding="utf-8")
    with pytest.raises(DataError, match=":2: expected"):
        load_spks(tmp_path)


def test_metrics_match_hand_computed_figures() -> None:
    # 6 true procedural (5 found), 4 true non-procedural (2 found): tn=2 fp=2 fn=1 tp=5.
    y_true = [1, 1, 1, 1, 1, 1, 0, 0, 0, 0]
    y_pred = [1, 1, 1, 1, 1, 0, 0, 0, 1, 1]
    m = metrics(y_true, y_pred)
    assert m.confusion == ((2, 2), (1, 5))
    assert m.accuracy == pytest.approx(0.7)
    f1_proc = 2 * (5 / 7) * (5 / 6) / (5 / 7 + 5 / 6)
    f1_non = 2 * (2 / 3) * (2 / 4) / (2 / 3 + 2 / 4)
    assert m.macro_f1 == pytest.approx((f1_proc + f1_non) / 2)
    assert m.weighted_f1 == pytest.approx((6 * f1_proc + 4 * f1_non) / 10)


def test_confidence_intervals_bracket_the_figures_and_shrink_with_more_sentences() -> None:
    # 87% right on 420 sentences, and the same pattern repeated 4 times (1,680 sentences).
    y_true = [1] * 301 + [0] * 119
    y_pred = [1] * 270 + [0] * 31 + [0] * 96 + [1] * 23
    m = metrics(y_true, y_pred, ci=True)
    assert m.ci95 is not None
    for name in ("accuracy", "macro_f1", "weighted_f1"):
        lo, hi = m.ci95[name]
        assert lo < getattr(m, name) < hi
        assert 0.02 < hi - lo < 0.15  # a 420-sentence test split pins macro-F1 only to a few points
    assert metrics(y_true, y_pred, ci=True).ci95 == m.ci95  # seeded: the same intervals every time
    big = metrics(y_true * 4, y_pred * 4, ci=True).ci95
    assert big is not None
    assert big["macro_f1"][1] - big["macro_f1"][0] < 0.7 * (m.ci95["macro_f1"][1] - m.ci95["macro_f1"][0])
    assert "95% confidence intervals" in m.table() and "ci95" in m.to_json()
    assert metrics(y_true, y_pred).ci95 is None and "ci95" not in metrics(y_true, y_pred).to_json()
    assert metrics([1] * 20, [1] * 20, ci=True).ci95 is None  # one class only: nothing to resample
