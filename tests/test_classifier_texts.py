"""On the shipped robot-task texts and eight more (tests/data/robot_texts), the classifier-backed kinds say what a reader would.

Every text has a setup paragraph, a scene paragraph and then the procedure: setup sentences
come out ``setup``, scene sentences ``descriptive`` and every procedure sentence ``procedural``,
with the model's raw score kept on each non-setup sentence.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from core.classifier import TransformerScorer
from core.kinds import decide_kind

TEXTS = sorted((Path(__file__).resolve().parents[1] / "texts").glob("*.txt"))


@pytest.fixture(scope="module")
def analyzer():  # type: ignore[no-untyped-def]
    from core.pipeline import Analyzer

    return Analyzer(scorer=TransformerScorer())


# Written after the shipped texts, in styles they do not use (passive, imperative, the surgeon as the
# agent, numbered steps, two procedure paragraphs, other tasks); none was tuned on.
MORE = sorted((Path(__file__).resolve().parent / "data" / "robot_texts").glob("*.txt"))


@pytest.mark.model
@pytest.mark.parametrize("path", TEXTS + MORE, ids=[p.stem for p in TEXTS + MORE])
def test_setup_and_scene_are_not_procedural_and_actions_are(path: Path, analyzer) -> None:  # type: ignore[no-untyped-def]
    doc = analyzer.analyze(path.read_text(encoding="utf-8"), path=str(path))
    paragraphs = sorted({s.paragraph for s in doc.sentences})
    assert len(paragraphs) >= 3, "setup, scene, procedure"
    setup, scene = paragraphs[:2]
    wrong = []
    for s in doc.sentences:
        want = {setup: "setup", scene: "descriptive"}.get(s.paragraph, "procedural")
        if s.kind != want:
            wrong.append(f"{s.kind} (score {s.score}), want {want}: {s.text}")
        if s.paragraph != setup:
            assert s.score is not None and 0.0 <= s.score <= 1.0, "the raw model score is kept"
    assert not wrong, "\n".join(wrong)


def test_combination_rules() -> None:
    # The setup paragraph wins over everything.
    assert decide_kind(True, True, False, 0.99) == "setup"
    # Only state verbs: descriptive even when the model is sure it is procedural.
    assert decide_kind(False, False, True, 0.999) == "descriptive"
    # A rule-found action stands unless the model is sure it is not a step.
    assert decide_kind(False, True, False, 0.2) == "procedural"
    assert decide_kind(False, True, False, 0.01) == "descriptive"
    # No action: descriptive unless the model is sure it is a step.
    assert decide_kind(False, False, False, 0.8) == "descriptive"
    assert decide_kind(False, False, False, 0.99) == "procedural"
    # No model: the rule alone.
    assert decide_kind(False, True, False, None) == "procedural"
    assert decide_kind(False, False, False, None) == "descriptive"


class _Sure:
    """A scorer certain that every sentence is a step (the real model gives scene sentences up to 0.99)."""

    def score(self, texts: list[str]) -> list[float]:
        return [0.99] * len(texts)


@pytest.mark.model
def test_a_copular_scene_sentence_stays_descriptive_however_sure_the_model_is() -> None:
    from core.pipeline import Analyzer

    text = (
        "The robot has two arms. The first arm holds a gripper.\n\n"
        "The wound edges are close together. Two pegs are empty. The ring is red.\n\n"
        "The first arm grasps the ring.\n"
    )
    doc = Analyzer(scorer=_Sure()).analyze(text)
    assert [s.kind for s in doc.sentences] == ["setup", "setup"] + ["descriptive"] * 3 + ["procedural"]
    assert all(s.score == 0.99 for s in doc.sentences if s.kind != "setup")


@pytest.mark.model
def test_a_heading_and_a_remark_stay_descriptive_however_sure_the_model_is() -> None:
    # the shipped model gives the title "Tissue retraction" 0.99, which made it a step in the editor
    # and in `automate classify`
    from core.pipeline import Analyzer

    text = (
        "Tissue retraction\n\nThe robot has two arms. The first arm holds a gripper.\n\n"
        "Procedure:\nNote: the first arm waits.\nThe first arm grasps the ring\n"
    )
    doc = Analyzer(scorer=_Sure()).analyze(text)
    assert [s.kind for s in doc.sentences] == [
        "descriptive",
        "setup",
        "setup",
        "descriptive",
        "descriptive",
        "procedural",
    ]
    assert decide_kind(False, False, False, 0.99, heading=True) == "descriptive"
    assert decide_kind(False, True, False, 0.99, heading=True) == "procedural"  # a step per line, no period
