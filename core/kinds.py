"""Is a sentence setup, procedural or descriptive? An explainable combination behind one interface.

Without a classifier a transparent rule decides: a sentence is procedural iff it lies outside the
setup paragraph and has a main action that is not a pure state verb ("A flap of fat tissue covers
a region of interest" is descriptive).

With a :class:`ProceduralScorer` (the SPKS-trained ``core.classifier.TransformerScorer``) the
score is evidence against the rule's verdict, and it must be strong to overturn it:

1. a sentence of the setup paragraph is ``setup``;
2. a sentence whose only verbs describe a state (``state_only``: "A flap of tissue covers a region
   of interest", "4 rings are placed on a base"), or whose main verb is a copula ("The wound edges
   are close together", to which the model gives 0.99), is ``descriptive``, whatever the score; so
   is a remark (``remark``: "Note: the lift is slow", "Caution: ..."), which its author labelled as
   one for the reader (the checker says so when it holds an action), and so is a sentence under a
   label of a description ("Scene:", "Task description:"; ``core.document.described``), which the
   pipeline passes as a remark too;
3. a sentence with a main action is ``procedural`` unless the model is sure it is not
   (score < ``VETO`` = 0.05): advice or an outcome phrased with an action verb;
4. a sentence without a main action is ``descriptive`` unless the model is sure it is procedural
   (score > ``1 - VETO``): a step the parser did not see as one; a heading (``heading``: no final
   period, "Tissue retraction", to which the model gives 0.99) never is one;
5. ``THRESHOLD`` (0.5) decides for the model alone (``automate classify --lines`` or ``--raw``);
   ``automate classify`` on a document and ``automate extract --classifier`` use these rules.

Why the rule weighs this much: the model was trained on surgical textbook prose, and on the
constrained robot-task texts it is out of domain. The shipped four-member model gives 0.998
to the scene sentence "A curved needle lies on the tissue surface." and 0.99 to "A flap of fat
tissue covers a region of interest.", only 0.70 to the step "If the ring is close to the first
arm, the first arm reaches it; otherwise, the second arm reaches it." and 0.40 to the step "The
camera identifies a ring and its target peg.", while the rule gets all four right; a tie-breaker
at 0.5 ± 0.15 got such sentences wrong (earlier models gave the if/otherwise step 0.28 to 0.35,
and 0.09 to the camera step). In log-odds terms the rule is a prior
of ±logit(0.95) ≈ ±2.9 added to the model's logit, decided at 0.
The raw score is kept in ``Sentence.score`` so that a reader (or the editor) can see it.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

from core.types import SentenceKind

THRESHOLD = 0.5
VETO = 0.05  # the model overturns the rule only when it is this sure (score < VETO or > 1 - VETO)


class ProceduralScorer(Protocol):
    def score(self, texts: Sequence[str]) -> list[float]: ...  # P(procedural) per text


def decide_kind(
    in_setup: bool,
    has_action: bool,
    state_only: bool,
    score: float | None = None,
    remark: bool = False,
    heading: bool = False,
) -> SentenceKind:
    """``has_action``: a main action that is not a state verb; ``state_only``: only state verbs, or a
    copula; ``remark``: the sentence opens with a remark's label ("Note:"); ``heading``: it does not
    end like a sentence."""
    if in_setup:
        return "setup"
    if state_only or remark:
        return "descriptive"
    if has_action:
        return "descriptive" if score is not None and score < VETO else "procedural"
    return "procedural" if score is not None and score > 1.0 - VETO and not heading else "descriptive"
