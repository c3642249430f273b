"""Is a sentence setup, procedural or descriptive? An explainable combination behind one interface.

The setup paragraph is ``setup``. Until a trained classifier is plugged in, a transparent rule
decides: a sentence is procedural iff it lies outside the setup paragraph and has a main action
that is not a pure state verb ("A flap of fat tissue covers a region of interest" is
descriptive). With a :class:`ProceduralScorer`, the score is one more signal: a sentence with an
action and a score ≥ threshold is procedural, state-only sentences stay descriptive whatever
the score, and a sentence with an action but a very low score is descriptive.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

from core.types import SentenceKind

THRESHOLD = 0.5
VETO = 0.1  # below this the classifier overrules a rule-found action


class ProceduralScorer(Protocol):
    def score(self, texts: Sequence[str]) -> list[float]: ...  # P(procedural) per text


def decide_kind(in_setup: bool, has_action: bool, state_only: bool, score: float | None = None) -> SentenceKind:
    """``has_action``: a main action that is not a state verb; ``state_only``: only state verbs."""
    if in_setup:
        return "setup"
    if not has_action or state_only:
        return "descriptive"
    if score is None:
        return "procedural"
    return "procedural" if score >= VETO else "descriptive"
