"""AnalysisSession: incremental results equal a fresh full analysis, whatever the edits."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from core.check import check
from core.session import AnalysisSession

pytestmark = pytest.mark.model

ROOT = Path(__file__).parent.parent
BASE = (ROOT / "texts" / "peg_transfer_robot.txt").read_text(encoding="utf-8")
# Fragments that make edits interesting for the rules: tenses, connectors, pronouns, breaks.
FRAGMENTS = [
    "grasped",
    "will reach",
    "should ",
    "is lifting",
    "When",
    "unless",
    "Otherwise, ",
    "afterwards",
    "while",
    " it",
    "the fourth arm",
    ". ",
    "\n\n",
    "  ",
    "; ",
    "Then, the ring.",
]


@pytest.fixture(scope="module")
def fresh_analyzer():  # type: ignore[no-untyped-def]
    """A factory for analyzers with empty caches (the model itself is loaded once)."""
    from core.pipeline import Analyzer

    return Analyzer


edit = st.tuples(
    st.floats(0, 1),  # where, as a fraction of the text
    st.integers(0, 12),  # how many characters to delete
    st.one_of(st.sampled_from(FRAGMENTS), st.text(st.characters(codec="utf-8"), max_size=4)),
)


def apply(text: str, e: tuple[float, int, str]) -> str:
    where, delete, insert = e
    at = int(where * len(text))
    return text[:at] + insert + text[at + delete :]


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(edit, min_size=1, max_size=4))
def test_incremental_equals_fresh(fresh_analyzer, edits: list[tuple[float, int, str]]) -> None:  # type: ignore[no-untyped-def]
    session = AnalysisSession(fresh_analyzer())
    text = BASE
    session.update(text)
    for e in edits:
        text = apply(text, e)
        got = session.update(text)
        an = fresh_analyzer()
        want = check(an.analyze(text), an)
        assert got.all_diagnostics == want.all_diagnostics
        assert got == want


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.text(max_size=300))
def test_arbitrary_unicode_never_raises(fresh_analyzer, text: str) -> None:  # type: ignore[no-untyped-def]
    session = AnalysisSession(fresh_analyzer())
    doc = session.update(text)
    for d in doc.all_diagnostics:
        assert 0 <= d.start <= d.end <= len(text)
        assert d.line >= 1 and d.column >= 1


def test_an_edit_reparses_only_the_sentences_it_touched(fresh_analyzer) -> None:  # type: ignore[no-untyped-def]
    an = fresh_analyzer()
    session = AnalysisSession(an)
    first = session.update(BASE)
    misses = an.cache_info()["misses"]
    edited = BASE.replace("Then, the gripper grasps the ring.", "Then, the gripper grasped the ring.")
    doc = session.update(edited)
    assert an.cache_info()["misses"] - misses == 1
    assert len(session.changed) == 1
    (d,) = doc.all_diagnostics
    assert d.rule == "tense" and edited[d.start : d.end] == "grasped"
    # offsets after the edit moved by the length difference ("grasped" is one letter longer)
    later_before = first.sentences[-1]
    later_after = doc.sentences[-1]
    assert later_after.start == later_before.start + 1 and later_after.text == later_before.text


def test_dependents_are_rechecked_setup_and_otherwise(fresh_analyzer) -> None:  # type: ignore[no-untyped-def]
    session = AnalysisSession(fresh_analyzer())
    assert [d for d in session.update(BASE).all_diagnostics if d.severity == "error"] == []
    # the otherwise sentence stays as it is; only the sentence before it loses its condition
    setup = BASE.split("\n\n")[0] + "\n\n"
    with_if = (
        setup + "If the ring is close to the first arm, the first arm reaches it. Otherwise, the second arm reaches it."
    )
    without = setup + "The first arm reaches the ring. Otherwise, the second arm reaches it."
    assert session.update(with_if).all_diagnostics == []
    doc = session.update(without)
    assert [d.rule for d in doc.all_diagnostics] == ["otherwise-without-condition"]
    assert doc.sentences[-1].index not in session.changed
    # removing the arms from the first paragraph makes agents unresolvable: the setup rule fires
    no_setup = BASE.replace(
        "The robot has three arms. The first arm and the second arm are equipped with grippers, and a camera is mounted on the third arm.",
        "The robot stands by the table.",
    )
    doc = session.update(no_setup)
    assert [d.rule for d in doc.diagnostics] == ["setup"]
    assert session.update(BASE).diagnostics == ()


def test_unchanged_text_returns_the_same_result(fresh_analyzer) -> None:  # type: ignore[no-untyped-def]
    session = AnalysisSession(fresh_analyzer())
    a = session.update(BASE)
    assert session.update(BASE) is a and session.changed == ()


def test_undo_is_answered_from_memory_but_a_new_scorer_is_not(fresh_analyzer) -> None:  # type: ignore[no-untyped-def]
    an = fresh_analyzer()
    session = AnalysisSession(an)
    a = session.update(BASE)
    edited = BASE.replace("grasps the ring", "grasped the ring")
    session.update(edited)
    assert session.update(BASE) is a  # undo
    assert session.changed != ()  # the sentence came back

    class AllDescriptive:
        def score(self, texts):  # type: ignore[no-untyped-def]
            return [0.0 for _ in texts]

    an.set_scorer(AllDescriptive())
    try:
        b = session.update(BASE)
        assert b is not a and all(s.kind != "procedural" for s in b.sentences)
    finally:
        an.set_scorer(None)
