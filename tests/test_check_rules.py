"""The sentence-local rules (tense, modal, verb-form, connectors) on hand-built parses.

Each parse below is what the shipped spaCy model gives for the sentence, written out as
``word|tag|dep|head|lemma|pos`` so the tests are deterministic and need no model.
"""

from __future__ import annotations

from dataclasses import replace

import pytest
import spacy
from spacy.tokens import Doc

from core.check.base import CheckVocab, vocab_of
from core.check.grammar import main_verbs
from core.check.sentence import sentence_facts
from core.profile import load_profile

VOCAB = vocab_of(load_profile("surgical"))
_VOCAB = spacy.blank("en").vocab

PARSES = {
    "Make sure the ring is on the peg.": "Make|VB|ROOT|0|make|VERB sure|JJ|ccomp|0|sure|ADJ the|DT|det|3|the|DET ring|NN|nsubj|4|ring|NOUN is|VBZ|ccomp|1|be|AUX on|IN|prep|4|on|ADP the|DT|det|7|the|DET peg|NN|pobj|5|peg|NOUN .|.|punct|0|.|PUNCT",
    "Check whether the ring is on a peg.": "Check|VB|ROOT|0|check|VERB whether|IN|mark|4|whether|SCONJ the|DT|det|3|the|DET ring|NN|nsubj|4|ring|NOUN is|VBZ|ccomp|0|be|AUX on|IN|prep|4|on|ADP a|DT|det|7|a|DET peg|NN|pobj|5|peg|NOUN .|.|punct|0|.|PUNCT",
    "The camera checks the ring.": "The|DT|det|1|the|DET camera|NN|nsubj|2|camera|NOUN checks|VBZ|ROOT|2|check|VERB the|DT|det|4|the|DET ring|NN|dobj|2|ring|NOUN .|.|punct|2|.|PUNCT",
    "While the first arm lifts the ring, the second arm waits.": "While|IN|mark|4|while|SCONJ the|DT|det|3|the|DET first|JJ|amod|3|first|ADJ arm|NN|nsubj|4|arm|NOUN lifts|VBZ|advcl|11|lift|VERB the|DT|det|6|the|DET ring|NN|dobj|4|ring|NOUN ,|,|punct|11|,|PUNCT the|DT|det|11|the|DET second|JJ|amod|10|second|ADJ arm|NN|compound|11|arm|NOUN waits|NNS|ROOT|11|wait|NOUN .|.|punct|11|.|PUNCT",
    "The first arm lifts the ring while the second arm waits.": "The|DT|det|2|the|DET first|JJ|amod|2|first|ADJ arm|NN|nsubj|3|arm|NOUN lifts|VBZ|ROOT|3|lift|VERB the|DT|det|5|the|DET ring|NN|dobj|3|ring|NOUN while|IN|mark|10|while|SCONJ the|DT|det|10|the|DET second|JJ|amod|9|second|ADJ arm|NN|compound|10|arm|NOUN waits|NNS|advcl|3|wait|NOUN .|.|punct|3|.|PUNCT",
    "The gripper lifts the tissue as long as the region of interest stays hidden.": "The|DT|det|1|the|DET gripper|NN|nsubj|2|gripper|NOUN lifts|VBZ|ROOT|2|lift|VERB the|DT|det|4|the|DET tissue|NN|dobj|2|tissue|NOUN as|RB|advmod|6|as|ADV long|RB|advmod|2|long|ADV as|IN|mark|12|as|SCONJ the|DT|det|9|the|DET region|NN|nsubj|12|region|NOUN of|IN|prep|9|of|ADP interest|NN|pobj|10|interest|NOUN stays|VBZ|advcl|6|stay|VERB hidden|VBN|acomp|12|hide|VERB .|.|punct|2|.|PUNCT",
    "The gripper lifts the tissue while the region of interest is still hidden.": "The|DT|det|1|the|DET gripper|NN|nsubj|2|gripper|NOUN lifts|VBZ|ROOT|2|lift|VERB the|DT|det|4|the|DET tissue|NN|dobj|2|tissue|NOUN while|IN|mark|12|while|SCONJ the|DT|det|7|the|DET region|NN|nsubjpass|12|region|NOUN of|IN|prep|7|of|ADP interest|NN|pobj|8|interest|NOUN is|VBZ|auxpass|12|be|AUX still|RB|advmod|12|still|ADV hidden|VBN|advcl|2|hide|VERB .|.|punct|2|.|PUNCT",
    "The gripper lifts the tissue while the tissue is free.": "The|DT|det|1|the|DET gripper|NN|nsubj|2|gripper|NOUN lifts|VBZ|ROOT|2|lift|VERB the|DT|det|4|the|DET tissue|NN|dobj|2|tissue|NOUN while|IN|mark|8|while|SCONJ the|DT|det|7|the|DET tissue|NN|nsubj|8|tissue|NOUN is|VBZ|advcl|2|be|AUX free|JJ|acomp|8|free|ADJ .|.|punct|2|.|PUNCT",
    "The first arm is to grasp the ring.": "The|DT|det|2|the|DET first|JJ|amod|2|first|ADJ arm|NN|nsubj|3|arm|NOUN is|VBZ|ROOT|3|be|AUX to|TO|aux|5|to|PART grasp|VB|xcomp|3|grasp|VERB the|DT|det|7|the|DET ring|NN|dobj|5|ring|NOUN .|.|punct|3|.|PUNCT",
    "The ring is to be placed on the peg.": "The|DT|det|1|the|DET ring|NN|nsubj|2|ring|NOUN is|VBZ|ROOT|2|be|AUX to|TO|aux|5|to|PART be|VB|auxpass|5|be|AUX placed|VBN|xcomp|2|place|VERB on|IN|prep|5|on|ADP the|DT|det|8|the|DET peg|NN|pobj|6|peg|NOUN .|.|punct|2|.|PUNCT",
    "The first arm is required to reach the ring.": "The|DT|det|2|the|DET first|JJ|amod|2|first|ADJ arm|NN|nsubjpass|4|arm|NOUN is|VBZ|auxpass|4|be|AUX required|VBN|ROOT|4|require|VERB to|TO|aux|6|to|PART reach|VB|xcomp|4|reach|VERB the|DT|det|8|the|DET ring|NN|dobj|6|ring|NOUN .|.|punct|4|.|PUNCT",
    "The goal is to place the rings on the pegs.": "The|DT|det|1|the|DET goal|NN|nsubj|2|goal|NOUN is|VBZ|ROOT|2|be|AUX to|TO|aux|4|to|PART place|VB|xcomp|2|place|VERB the|DT|det|6|the|DET rings|NNS|dobj|4|ring|NOUN on|IN|prep|6|on|ADP the|DT|det|9|the|DET pegs|NNS|pobj|7|peg|NOUN .|.|punct|2|.|PUNCT",
    "The first arm grasped the ring.": "The|DT|det|2|the|DET first|JJ|amod|2|first|ADJ arm|NN|nsubj|3|arm|NOUN grasped|VBD|ROOT|3|grasp|VERB the|DT|det|5|the|DET ring|NN|dobj|3|ring|NOUN .|.|punct|3|.|PUNCT",
    "The first arm had reached the ring.": "The|DT|det|2|the|DET first|JJ|amod|2|first|ADJ arm|NN|nsubj|4|arm|NOUN had|VBD|aux|4|have|AUX reached|VBN|ROOT|4|reach|VERB the|DT|det|6|the|DET ring|NN|dobj|4|ring|NOUN .|.|punct|4|.|PUNCT",
    "The gripper will reach the peg.": "The|DT|det|1|the|DET gripper|NN|nsubj|3|gripper|NOUN will|MD|aux|3|will|AUX reach|VB|ROOT|3|reach|VERB the|DT|det|5|the|DET peg|NN|dobj|3|peg|NOUN .|.|punct|3|.|PUNCT",
    "The first and second arms will open the grippers.": "The|DT|det|4|the|DET first|JJ|amod|4|first|ADJ and|CC|cc|1|and|CCONJ second|JJ|conj|1|second|ADJ arms|NNS|nsubj|6|arm|NOUN will|MD|aux|6|will|AUX open|VB|ROOT|6|open|VERB the|DT|det|8|the|DET grippers|NNS|dobj|6|gripper|NOUN .|.|punct|6|.|PUNCT",
    "The ring was grasped by the gripper.": "The|DT|det|1|the|DET ring|NN|nsubjpass|3|ring|NOUN was|VBD|auxpass|3|be|AUX grasped|VBN|ROOT|3|grasp|VERB by|IN|agent|3|by|ADP the|DT|det|6|the|DET gripper|NN|pobj|4|gripper|NOUN .|.|punct|3|.|PUNCT",
    "The ring will be placed on the peg.": "The|DT|det|1|the|DET ring|NN|nsubjpass|4|ring|NOUN will|MD|aux|4|will|AUX be|VB|auxpass|4|be|AUX placed|VBN|ROOT|4|place|VERB on|IN|prep|4|on|ADP the|DT|det|7|the|DET peg|NN|pobj|5|peg|NOUN .|.|punct|4|.|PUNCT",
    "The camera should identify a ring.": "The|DT|det|1|the|DET camera|NN|nsubj|3|camera|NOUN should|MD|aux|3|should|AUX identify|VB|ROOT|3|identify|VERB a|DT|det|5|a|DET ring|NN|dobj|3|ring|NOUN .|.|punct|3|.|PUNCT",
    "The gripper must not release the tissue.": "The|DT|det|1|the|DET gripper|NN|nsubj|4|gripper|NOUN must|MD|aux|4|must|AUX not|RB|neg|4|not|PART release|VB|ROOT|4|release|VERB the|DT|det|6|the|DET tissue|NN|dobj|4|tissue|NOUN .|.|punct|4|.|PUNCT",
    "The camera is identifying a ring.": "The|DT|det|1|the|DET camera|NN|nsubj|3|camera|NOUN is|VBZ|aux|3|be|AUX identifying|VBG|ROOT|3|identify|VERB a|DT|det|5|a|DET ring|NN|dobj|3|ring|NOUN .|.|punct|3|.|PUNCT",
    "The surgeon keeps pulling the thread until the knot is tight.": "The|DT|det|1|the|DET surgeon|NN|nsubj|2|surgeon|NOUN keeps|VBZ|ROOT|2|keep|VERB pulling|VBG|xcomp|2|pull|VERB the|DT|det|5|the|DET thread|NN|dobj|3|thread|NOUN until|IN|mark|9|until|SCONJ the|DT|det|8|the|DET knot|NN|nsubj|9|knot|NOUN is|VBZ|advcl|2|be|AUX tight|JJ|acomp|9|tight|ADJ .|.|punct|2|.|PUNCT",
    "The gripper keeps lifting the tissue.": "The|DT|det|1|the|DET gripper|NN|nsubj|2|gripper|NOUN keeps|VBZ|ROOT|2|keep|VERB lifting|VBG|xcomp|2|lift|VERB the|DT|det|5|the|DET tissue|NN|dobj|3|tissue|NOUN .|.|punct|2|.|PUNCT",
    "When the needle is close, the first arm grasps it.": "When|WRB|advmod|3|when|SCONJ the|DT|det|2|the|DET needle|NN|nsubj|3|needle|NOUN is|VBZ|advcl|9|be|AUX close|JJ|acomp|3|close|ADJ ,|,|punct|9|,|PUNCT the|DT|det|8|the|DET first|JJ|amod|8|first|ADJ arm|NN|nsubj|9|arm|NOUN grasps|VBZ|ROOT|9|grasp|VERB it|PRP|dobj|9|it|PRON .|.|punct|9|.|PUNCT",
    "Unless the ring is close to the first arm, the second arm reaches it.": "Unless|IN|mark|3|unless|SCONJ the|DT|det|2|the|DET ring|NN|nsubj|3|ring|NOUN is|VBZ|advcl|13|be|AUX close|JJ|acomp|3|close|ADJ to|IN|prep|4|to|ADP the|DT|det|8|the|DET first|JJ|amod|8|first|ADJ arm|NN|pobj|5|arm|NOUN ,|,|punct|13|,|PUNCT the|DT|det|12|the|DET second|JJ|amod|12|second|ADJ arm|NN|nsubj|13|arm|NOUN reaches|VBZ|ROOT|13|reach|VERB it|PRP|dobj|13|it|PRON .|.|punct|13|.|PUNCT",
    "After the ring is grasped, the gripper extracts it.": "After|IN|mark|4|after|SCONJ the|DT|det|2|the|DET ring|NN|nsubjpass|4|ring|NOUN is|VBZ|auxpass|4|be|AUX grasped|VBN|advcl|8|grasp|VERB ,|,|punct|8|,|PUNCT the|DT|det|7|the|DET gripper|NN|nsubj|8|gripper|NOUN extracts|VBZ|ROOT|8|extract|VERB it|PRP|dobj|8|it|PRON .|.|punct|8|.|PUNCT",
    "Next, the gripper grasps the ring.": "Next|RB|advmod|4|next|ADV ,|,|punct|4|,|PUNCT the|DT|det|3|the|DET gripper|NN|nsubj|4|gripper|NOUN grasps|VBZ|ROOT|4|grasp|VERB the|DT|det|6|the|DET ring|NN|dobj|4|ring|NOUN .|.|punct|4|.|PUNCT",
    "The camera selects the next needle.": "The|DT|det|1|the|DET camera|NN|nsubj|2|camera|NOUN selects|VBZ|ROOT|2|select|VERB the|DT|det|5|the|DET next|JJ|amod|5|next|ADJ needle|NN|dobj|2|needle|NOUN .|.|punct|2|.|PUNCT",
    "The gripper moves the ring next to the peg.": "The|DT|det|1|the|DET gripper|NN|nsubj|2|gripper|NOUN moves|VBZ|ROOT|2|move|VERB the|DT|det|4|the|DET ring|NN|dobj|2|ring|NOUN next|RB|advmod|2|next|ADV to|IN|prep|5|to|ADP the|DT|det|8|the|DET peg|NN|pobj|6|peg|NOUN .|.|punct|2|.|PUNCT",
    "The gripper lifts the tissue while the region of interest is not visible.": "The|DT|det|1|the|DET gripper|NN|nsubj|2|gripper|NOUN lifts|VBZ|ROOT|2|lift|VERB the|DT|det|4|the|DET tissue|NN|dobj|2|tissue|NOUN while|IN|mark|10|while|SCONJ the|DT|det|7|the|DET region|NN|nsubj|10|region|NOUN of|IN|prep|7|of|ADP interest|NN|pobj|8|interest|NOUN is|VBZ|advcl|2|be|AUX not|RB|neg|10|not|PART visible|JJ|acomp|10|visible|ADJ .|.|punct|2|.|PUNCT",
    "The gripper pulls the thread again and again.": "The|DT|det|1|the|DET gripper|NN|nsubj|2|gripper|NOUN pulls|VBZ|ROOT|2|pull|VERB the|DT|det|4|the|DET thread|NN|dobj|2|thread|NOUN again|RB|advmod|2|again|ADV and|CC|cc|5|and|CCONJ again|RB|conj|5|again|ADV .|.|punct|2|.|PUNCT",
    "Before the gripper grasps the ring, the camera locates it.": "Before|IN|mark|3|before|SCONJ the|DT|det|2|the|DET gripper|NN|nsubj|3|gripper|NOUN grasps|VBZ|advcl|9|grasp|VERB the|DT|det|5|the|DET ring|NN|dobj|3|ring|NOUN ,|,|punct|9|,|PUNCT the|DT|det|8|the|DET camera|NN|nsubj|9|camera|NOUN locates|VBZ|ROOT|9|locate|VERB it|PRP|dobj|9|it|PRON .|.|punct|9|.|PUNCT",
    "The camera checks whether the ring is on the peg.": "The|DT|det|1|the|DET camera|NN|nsubj|2|camera|NOUN checks|VBZ|ROOT|2|check|VERB whether|IN|mark|6|whether|SCONJ the|DT|det|5|the|DET ring|NN|nsubj|6|ring|NOUN is|VBZ|advcl|2|be|AUX on|IN|prep|6|on|ADP the|DT|det|9|the|DET peg|NN|pobj|7|peg|NOUN .|.|punct|2|.|PUNCT",
    "Grasp the ring and lift it.": "Grasp|VB|ROOT|0|grasp|VERB the|DT|det|2|the|DET ring|NN|dobj|0|ring|NOUN and|CC|cc|0|and|CCONJ lift|VB|conj|0|lift|VERB it|PRP|dobj|4|it|PRON .|.|punct|0|.|PUNCT",
    "The gripper has to grasp the ring.": "The|DT|det|1|the|DET gripper|NN|nsubj|2|gripper|NOUN has|VBZ|ROOT|2|have|VERB to|TO|aux|4|to|PART grasp|VB|xcomp|2|grasp|VERB the|DT|det|6|the|DET ring|NN|dobj|4|ring|NOUN .|.|punct|2|.|PUNCT",
    "The gripper did not release the tissue.": "The|DT|det|1|the|DET gripper|NN|nsubj|4|gripper|NOUN did|VBD|aux|4|do|AUX not|RB|neg|4|not|PART release|VB|ROOT|4|release|VERB the|DT|det|6|the|DET tissue|NN|dobj|4|tissue|NOUN .|.|punct|4|.|PUNCT",
    "Then, the ring.": "Then|RB|advmod|3|then|ADV ,|,|punct|3|,|PUNCT the|DT|det|3|the|DET ring|NN|ROOT|3|ring|NOUN .|.|punct|3|.|PUNCT",
    "If the ring is close to the first arm, the first arm reaches it; otherwise, the second arm reaches it.": "If|IN|mark|3|if|SCONJ the|DT|det|2|the|DET ring|NN|nsubj|3|ring|NOUN is|VBZ|advcl|13|be|AUX close|JJ|acomp|3|close|ADJ to|IN|prep|4|to|ADP the|DT|det|8|the|DET first|JJ|amod|8|first|ADJ arm|NN|pobj|5|arm|NOUN ,|,|punct|13|,|PUNCT the|DT|det|12|the|DET first|JJ|amod|12|first|ADJ arm|NN|nsubj|13|arm|NOUN reaches|VBZ|ccomp|21|reach|VERB it|PRP|dobj|13|it|PRON ;|:|punct|21|;|PUNCT otherwise|RB|advmod|21|otherwise|ADV ,|,|punct|21|,|PUNCT the|DT|det|20|the|DET second|JJ|amod|20|second|ADJ arm|NN|nsubj|21|arm|NOUN reaches|VBZ|ROOT|21|reach|VERB it|PRP|dobj|21|it|PRON .|.|punct|21|.|PUNCT",
    "Otherwise, the second arm reaches it.": "Otherwise|RB|advmod|5|otherwise|ADV ,|,|punct|5|,|PUNCT the|DT|det|4|the|DET second|JJ|amod|4|second|ADJ arm|NN|nsubj|5|arm|NOUN reaches|VBZ|ROOT|5|reach|VERB it|PRP|dobj|5|it|PRON .|.|punct|5|.|PUNCT",
    "The fourth arm grasps the ring.": "The|DT|det|2|the|DET fourth|JJ|amod|2|fourth|ADJ arm|NN|nsubj|3|arm|NOUN grasps|VBZ|ROOT|3|grasp|VERB the|DT|det|5|the|DET ring|NN|dobj|3|ring|NOUN .|.|punct|3|.|PUNCT",
    "The surgeon grasps the ring with the scalpel.": "The|DT|det|1|the|DET surgeon|NN|nsubj|2|surgeon|NOUN grasps|VBZ|ROOT|2|grasp|VERB the|DT|det|4|the|DET ring|NN|dobj|2|ring|NOUN with|IN|prep|2|with|ADP the|DT|det|7|the|DET scalpel|NN|pobj|5|scalpel|NOUN .|.|punct|2|.|PUNCT",
    "The camera arm identifies the ring.": "The|DT|det|2|the|DET camera|NN|compound|2|camera|NOUN arm|NN|nsubj|3|arm|NOUN identifies|VBZ|ROOT|3|identify|VERB the|DT|det|5|the|DET ring|NN|dobj|3|ring|NOUN .|.|punct|3|.|PUNCT",
    "The ring lay on the board.": "The|DT|det|1|the|DET ring|NN|nsubj|2|ring|NOUN lay|VBD|ROOT|2|lie|VERB on|IN|prep|2|on|ADP the|DT|det|5|the|DET board|NN|pobj|3|board|NOUN .|.|punct|2|.|PUNCT",
    "You send whichever arm is nearer to the ring to reach it.": "You|PRP|nsubj|1|you|PRON send|VBP|ROOT|1|send|VERB whichever|WDT|det|3|whichever|DET arm|NN|nsubj|4|arm|NOUN is|VBZ|ccomp|1|be|AUX nearer|JJR|acomp|4|near|ADJ to|IN|prep|5|to|ADP the|DT|det|8|the|DET ring|NN|pobj|6|ring|NOUN to|TO|aux|10|to|PART reach|VB|xcomp|4|reach|VERB it|PRP|dobj|10|it|PRON .|.|punct|1|.|PUNCT",
}


def parse(sentence: str) -> Doc:
    """The hand-built parse of ``sentence`` from :data:`PARSES`, with exact whitespace."""
    rows = [t.split("|") for t in PARSES[sentence].split(" ")]
    words = [r[0] for r in rows]
    spaces, pos = [], 0
    for w in words:
        pos = sentence.index(w, pos) + len(w)
        spaces.append(pos < len(sentence) and sentence[pos] == " ")
    return Doc(
        _VOCAB,
        words=words,
        spaces=spaces,
        tags=[r[1] for r in rows],
        deps=[r[2] for r in rows],
        heads=[int(r[3]) for r in rows],
        lemmas=[r[4] for r in rows],
        pos=[r[5] for r in rows],
    )


def findings(sentence: str, vocab: CheckVocab = VOCAB) -> list[tuple[str, str, str | None]]:
    doc = parse(sentence)
    assert doc.text == sentence
    return [(f.rule, sentence[f.start : f.end], f.suggestion) for f in sentence_facts(doc, vocab).findings]


@pytest.mark.parametrize(
    ("sentence", "expected"),
    [
        ("The first arm grasped the ring.", ("tense", "grasped", "grasps")),
        ("The first arm had reached the ring.", ("tense", "had reached", "reaches")),
        ("The gripper will reach the peg.", ("tense", "will reach", "reaches")),
        ("The first and second arms will open the grippers.", ("tense", "will open", "open")),
        ("The ring was grasped by the gripper.", ("tense", "was grasped", "is grasped")),
        ("The ring will be placed on the peg.", ("tense", "will be placed", "is placed")),
        ("The gripper did not release the tissue.", ("tense", "did not release", "does not release")),
        ("The camera should identify a ring.", ("modal", "should identify", "identifies")),
        ("The gripper must not release the tissue.", ("modal", "must not release", "does not release")),
        ("The gripper has to grasp the ring.", ("modal", "has to grasp", "grasps")),
        # "is to", "is required to": obligations in other words (they were no finding at all)
        ("The first arm is to grasp the ring.", ("modal", "is to grasp", "grasps")),
        ("The ring is to be placed on the peg.", ("modal", "is to be placed", "is placed")),
        ("The first arm is required to reach the ring.", ("modal", "is required to reach", "reaches")),
        ("The camera is identifying a ring.", ("verb-form", "is identifying", "identifies")),
        ("The surgeon keeps pulling the thread until the knot is tight.", ("verb-form", "keeps pulling", "pulls")),
    ],
)
def test_verb_rules_name_the_verb_group_and_inflect_the_fix(sentence: str, expected: tuple[str, str, str]) -> None:
    assert expected in findings(sentence)


def test_what_a_goal_is_to_do_is_no_modal() -> None:
    # "is to" of a thing that does nothing says what the task is for, not an obligation
    assert findings("The goal is to place the rings on the pegs.") == []
    # an arm that is nearer to the ring "to reach it" has no duty either (it had been "is to reach")
    assert findings("You send whichever arm is nearer to the ring to reach it.") == []


def test_past_tense_message_reads_like_a_compiler() -> None:
    doc = parse("The first arm grasped the ring.")
    (f,) = sentence_facts(doc, VOCAB).findings
    assert f.message == '"grasped" is past tense; write "grasps"'


@pytest.mark.parametrize(
    "sentence",
    [
        "While the first arm lifts the ring, the second arm waits.",
        "The first arm lifts the ring while the second arm waits.",
    ],
)
def test_while_between_two_steps_says_so_and_offers_no_rewrite(sentence: str) -> None:
    # the rewrite was "Until the first arm does not lift the ring": a step is no state to wait for
    doc = parse(sentence)
    loops = [f for f in sentence_facts(doc, VOCAB).findings if f.rule == "loop-connector"]
    assert [(sentence[f.start : f.end].lower(), f.suggestion) for f in loops] == [("while", None)]
    assert "two steps done at once" in loops[0].message


def test_a_state_to_check_is_no_step() -> None:
    # "Make sure ...", "Check whether ..." passed the checker, and the planner knew no make(Agent)
    assert [(r, span) for r, span, _ in findings("Make sure the ring is on the peg.")] == [
        ("verification", "Make sure")
    ]
    assert [(r, span) for r, span, _ in findings("Check whether the ring is on a peg.")] == [("verification", "Check")]
    # whoever checks: "the camera checks whether ..." had passed, and the planner knew no
    # identify(third_arm) of no thing; checking a thing is still the camera's step
    assert [(r, span) for r, span, _ in findings("The camera checks whether the ring is on the peg.")] == [
        ("verification", "checks")
    ]
    assert findings("The camera checks the ring.") == []


def test_keep_ing_without_until_is_also_a_loop() -> None:
    got = findings("The gripper keeps lifting the tissue.")
    assert ("verb-form", "keeps lifting", "lifts") in got
    assert ("loop-connector", "keeps lifting", "lifts") in got


def test_keep_ing_with_until_is_only_a_verb_form() -> None:
    rules = [r for r, _, _ in findings("The surgeon keeps pulling the thread until the knot is tight.")]
    assert rules == ["verb-form"]


@pytest.mark.parametrize(
    ("sentence", "expected"),
    [
        ("When the needle is close, the first arm grasps it.", ("condition-connector", "When", "If")),
        ("After the ring is grasped, the gripper extracts it.", ("sequence-connector", "After", "Once")),
        ("Next, the gripper grasps the ring.", ("sequence-connector", "Next", "Then")),
        (
            "The gripper lifts the tissue while the region of interest is not visible.",
            (
                "loop-connector",
                "while the region of interest is not visible",
                "until the region of interest is visible",
            ),
        ),
        ("The gripper pulls the thread again and again.", ("loop-connector", "again and again", None)),
        # a state the profile has a word for the negation of says it ("does not stay hidden",
        # "is not still hidden" before); "free" has none that the rewrite may use
        (
            "The gripper lifts the tissue as long as the region of interest stays hidden.",
            (
                "loop-connector",
                "as long as the region of interest stays hidden",
                "until the region of interest is visible",
            ),
        ),
        (
            "The gripper lifts the tissue while the region of interest is still hidden.",
            (
                "loop-connector",
                "while the region of interest is still hidden",
                "until the region of interest is visible",
            ),
        ),
        (
            "The gripper lifts the tissue while the tissue is free.",
            ("loop-connector", "while the tissue is free", "until the tissue is not free"),
        ),
    ],
)
def test_connectors(sentence: str, expected: tuple[str, str, str | None]) -> None:
    assert expected in findings(sentence)


# The profile's rewrite data, as a profile may give it: "x not" negates the clause.
REWRITES = replace(VOCAB, rewrites={"unless": "if not", "before": None, "while": "until not", "when": "if"})


def test_unless_becomes_if_with_the_condition_negated() -> None:
    got = findings("Unless the ring is close to the first arm, the second arm reaches it.", REWRITES)
    assert got == [
        (
            "condition-connector",
            "Unless the ring is close to the first arm",
            "If the ring is not close to the first arm",
        )
    ]


def test_before_has_no_rewrite_when_the_profile_gives_none() -> None:
    got = findings("Before the gripper grasps the ring, the camera locates it.", REWRITES)
    assert got == [("sequence-connector", "Before", None)]


@pytest.mark.parametrize(
    "sentence",
    [
        "The camera selects the next needle.",
        "The gripper moves the ring next to the peg.",
        "The camera checks the ring.",
        "Grasp the ring and lift it.",
        "If the ring is close to the first arm, the first arm reaches it; otherwise, the second arm reaches it.",
        "The ring lay on the board.",
        "The fourth arm grasps the ring.",
    ],
)
def test_valid_or_non_action_sentences_get_no_local_error(sentence: str) -> None:
    assert findings(sentence) == []


def test_main_verbs_are_clause_heads_not_condition_verbs() -> None:
    doc = parse(
        "If the ring is close to the first arm, the first arm reaches it; otherwise, the second arm reaches it."
    )
    assert [t.text for t in main_verbs(doc)] == ["reaches", "reaches"]


def test_imperative_fix_stays_imperative() -> None:
    doc = parse("Grasp the ring and lift it.")
    assert sentence_facts(doc, VOCAB).findings == ()


def test_agent_mentions_are_found_in_subject_and_instrument_phrases() -> None:
    facts = sentence_facts(parse("The fourth arm grasps the ring."), VOCAB)
    assert [(m.text, m.head, m.modifiers) for m in facts.mentions] == [("fourth arm", "arm", ("fourth",))]
    facts = sentence_facts(parse("The surgeon grasps the ring with the scalpel."), VOCAB)
    assert [m.text for m in facts.mentions] == ["scalpel"]
    facts = sentence_facts(parse("The camera arm identifies the ring."), VOCAB)
    assert [m.text for m in facts.mentions] == ["camera arm"]


def test_otherwise_and_condition_positions() -> None:
    facts = sentence_facts(parse("Otherwise, the second arm reaches it."), VOCAB)
    assert facts.otherwise == ((0, 9),) and not facts.has_condition
    s = "If the ring is close to the first arm, the first arm reaches it; otherwise, the second arm reaches it."
    facts = sentence_facts(parse(s), VOCAB)
    assert facts.has_condition and facts.condition_before == (0,)


def test_a_fragment_with_a_connector_looks_procedural_but_has_no_main_verb() -> None:
    facts = sentence_facts(parse("Then, the ring."), VOCAB)
    assert facts.looks_procedural and not facts.has_main_verb


def test_every_forbidden_connector_has_a_rewrite_entry() -> None:
    forbidden = {p for conn in (VOCAB.condition, VOCAB.sequence, VOCAB.loop) for p in conn.forbidden}
    assert forbidden <= set(VOCAB.rewrites), sorted(forbidden - set(VOCAB.rewrites))
    assert VOCAB.rewrites["unless"] == "if not" and VOCAB.rewrites["before"] is None


def test_shipped_profile_rewrites_unless_and_before_safely() -> None:
    got = findings("Unless the ring is close to the first arm, the second arm reaches it.")
    assert got == [
        (
            "condition-connector",
            "Unless the ring is close to the first arm",
            "If the ring is not close to the first arm",
        )
    ]
    assert findings("Before the gripper grasps the ring, the camera locates it.") == [
        ("sequence-connector", "Before", None)
    ]


def test_known_typos_are_spelling_hints_with_the_fix() -> None:
    doc = spacy.blank("en")("Teh gripper grasps the ring untill it is held.")
    got = [(f.rule, doc.text[f.start : f.end], f.suggestion) for f in sentence_facts(doc, VOCAB).findings]
    assert got == [("spelling", "Teh", "The"), ("spelling", "untill", "until")]
