"""Is a sentence setup, procedural or descriptive? An explainable combination behind one interface.

Without a classifier a transparent rule decides: a sentence is procedural iff it lies outside the
setup paragraph and has a main action that is not a pure state verb ("A flap of fat tissue covers
a region of interest" is descriptive).

With a :class:`ProceduralScorer` (the SPKS-trained ``core.classifier.TransformerScorer``) the
decision is, in this order:

1. a sentence of the setup paragraph is ``setup``;
2. a sentence whose only verbs describe a state (``state_only``: "A flap of tissue covers a region
   of interest", "4 rings are placed on a base") is ``descriptive``, whatever the score: the model
   was trained on surgical prose, where such sentences are rare, and the rule is sure of them;
3. a confident model decides: score ≥ ``THRESHOLD + MARGIN`` is ``procedural``, score ≤
   ``THRESHOLD - MARGIN`` is ``descriptive``;
4. near ``THRESHOLD`` the model is unsure and the rule breaks the tie: ``procedural`` iff the
   sentence has a main action that is not a state verb.

The raw score is kept in ``Sentence.score`` so that a reader (or the editor) can see why.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

from core.types import SentenceKind

THRESHOLD = 0.5
MARGIN = 0.15  # |score - THRESHOLD| below this: the model is unsure and the rule decides


class ProceduralScorer(Protocol):
    def score(self, texts: Sequence[str]) -> list[float]: ...  # P(procedural) per text


def decide_kind(in_setup: bool, has_action: bool, state_only: bool, score: float | None = None) -> SentenceKind:
    """``has_action``: a main action that is not a state verb; ``state_only``: only state verbs."""
    if in_setup:
        return "setup"
    if state_only:
        return "descriptive"
    rule: SentenceKind = "procedural" if has_action else "descriptive"
    if score is None or abs(score - THRESHOLD) < MARGIN:
        return rule
    return "procedural" if score >= THRESHOLD else "descriptive"
