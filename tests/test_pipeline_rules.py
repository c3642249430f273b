"""The linguistic rules on hand-built parses: deterministic, no model needed.

Each parse is written out token by token (word, head, dependency, POS, tag, lemma), the way the
small English model parses these sentences, so a rule can be tested without the model's noise.
"""

from __future__ import annotations

import pytest
from spacy.lang.en import English
from spacy.tokens import Doc

from core import ltl
from core.pipeline import Analyzer

VOCAB = English().vocab

Tok = tuple[str, int, str, str, str, str]


def mk(toks: list[Tok]) -> Doc:
    words = [t[0] for t in toks]
    spaces = [i + 1 < len(toks) and toks[i + 1][3] != "PUNCT" for i in range(len(toks))]
    return Doc(
        VOCAB,
        words=words,
        spaces=spaces,
        heads=[t[1] for t in toks],
        deps=[t[2] for t in toks],
        pos=[t[3] for t in toks],
        tags=[t[4] for t in toks],
        lemmas=[t[5] for t in toks],
    )


def the(i: int) -> Tok:
    return ("the", i, "det", "DET", "DT", "the")


SETUP_1 = mk(
    [
        ("The", 1, "det", "DET", "DT", "the"),
        ("robot", 2, "nsubj", "NOUN", "NN", "robot"),
        ("has", 2, "ROOT", "VERB", "VBZ", "have"),
        ("three", 4, "nummod", "NUM", "CD", "three"),
        ("arms", 2, "dobj", "NOUN", "NNS", "arm"),
        (".", 2, "punct", "PUNCT", ".", "."),
    ]
)
# The first and second arms are equipped with grippers.
SETUP_2 = mk(
    [
        ("The", 4, "det", "DET", "DT", "the"),
        ("first", 4, "amod", "ADJ", "JJ", "first"),
        ("and", 1, "cc", "CCONJ", "CC", "and"),
        ("second", 1, "conj", "ADJ", "JJ", "second"),
        ("arms", 6, "nsubjpass", "NOUN", "NNS", "arm"),
        ("are", 6, "auxpass", "AUX", "VBP", "be"),
        ("equipped", 6, "ROOT", "VERB", "VBN", "equip"),
        ("with", 6, "prep", "ADP", "IN", "with"),
        ("grippers", 7, "pobj", "NOUN", "NNS", "gripper"),
        (",", 6, "punct", "PUNCT", ",", ","),
        ("and", 6, "cc", "CCONJ", "CC", "and"),
        ("the", 13, "det", "DET", "DT", "the"),
        ("third", 13, "amod", "ADJ", "JJ", "third"),
        ("arm", 14, "nsubj", "NOUN", "NN", "arm"),
        ("holds", 6, "conj", "VERB", "VBZ", "hold"),
        ("a", 16, "det", "DET", "DT", "a"),
        ("camera", 14, "dobj", "NOUN", "NN", "camera"),
        (".", 14, "punct", "PUNCT", ".", "."),
    ]
)
# Then, the arm that holds the ring reaches the peg.
RELATIVE = mk(
    [
        ("Then", 8, "advmod", "ADV", "RB", "then"),
        (",", 8, "punct", "PUNCT", ",", ","),
        the(3),
        ("arm", 8, "nsubj", "NOUN", "NN", "arm"),
        ("that", 5, "nsubj", "PRON", "WDT", "that"),
        ("holds", 3, "relcl", "VERB", "VBZ", "hold"),
        the(7),
        ("ring", 5, "dobj", "NOUN", "NN", "ring"),
        ("reaches", 8, "ROOT", "VERB", "VBZ", "reach"),
        the(10),
        ("peg", 8, "dobj", "NOUN", "NN", "peg"),
        (".", 8, "punct", "PUNCT", ".", "."),
    ]
)
# The surgeon uses the first arm to reach it.
USE = mk(
    [
        ("The", 1, "det", "DET", "DT", "the"),
        ("surgeon", 2, "nsubj", "NOUN", "NN", "surgeon"),
        ("uses", 2, "ROOT", "VERB", "VBZ", "use"),
        the(5),
        ("first", 5, "amod", "ADJ", "JJ", "first"),
        ("arm", 2, "dobj", "NOUN", "NN", "arm"),
        ("to", 7, "aux", "PART", "TO", "to"),
        ("reach", 2, "xcomp", "VERB", "VB", "reach"),
        ("it", 7, "dobj", "PRON", "PRP", "it"),
        (".", 2, "punct", "PUNCT", ".", "."),
    ]
)
# If the ring is close to the first arm, the first arm grasps it; otherwise, the second arm attains it.
IF_OTHERWISE = mk(
    [
        ("If", 3, "mark", "SCONJ", "IN", "if"),
        the(2),
        ("ring", 3, "nsubj", "NOUN", "NN", "ring"),
        ("is", 13, "advcl", "AUX", "VBZ", "be"),
        ("close", 3, "acomp", "ADJ", "JJ", "close"),
        ("to", 4, "prep", "ADP", "IN", "to"),
        the(8),
        ("first", 8, "amod", "ADJ", "JJ", "first"),
        ("arm", 5, "pobj", "NOUN", "NN", "arm"),
        (",", 13, "punct", "PUNCT", ",", ","),
        the(12),
        ("first", 12, "amod", "ADJ", "JJ", "first"),
        ("arm", 13, "nsubj", "NOUN", "NN", "arm"),
        ("grasps", 21, "ccomp", "VERB", "VBZ", "grasp"),
        ("it", 13, "dobj", "PRON", "PRP", "it"),
        (";", 21, "punct", "PUNCT", ":", ";"),
        ("otherwise", 21, "advmod", "ADV", "RB", "otherwise"),
        (",", 21, "punct", "PUNCT", ",", ","),
        the(20),
        ("second", 20, "amod", "ADJ", "JJ", "second"),
        ("arm", 21, "nsubj", "NOUN", "NN", "arm"),
        ("attains", 21, "ROOT", "VERB", "VBZ", "attain"),
        ("it", 21, "dobj", "PRON", "PRP", "it"),
        (".", 21, "punct", "PUNCT", ".", "."),
    ]
)
# The camera selects a ring to grasp.
PURPOSE = mk(
    [
        ("The", 1, "det", "DET", "DT", "the"),
        ("camera", 2, "nsubj", "NOUN", "NN", "camera"),
        ("selects", 2, "ROOT", "VERB", "VBZ", "select"),
        ("a", 4, "det", "DET", "DT", "a"),
        ("ring", 2, "dobj", "NOUN", "NN", "ring"),
        ("to", 6, "aux", "PART", "TO", "to"),
        ("grasp", 4, "relcl", "VERB", "VB", "grasp"),
        (".", 2, "punct", "PUNCT", ".", "."),
    ]
)
# The camera is identifying a grasping point.
ING = mk(
    [
        ("The", 1, "det", "DET", "DT", "the"),
        ("camera", 3, "nsubj", "NOUN", "NN", "camera"),
        ("is", 3, "aux", "AUX", "VBZ", "be"),
        ("identifying", 3, "ROOT", "VERB", "VBG", "identify"),
        ("a", 6, "det", "DET", "DT", "a"),
        ("grasping", 6, "amod", "VERB", "VBG", "grasp"),
        ("point", 3, "dobj", "NOUN", "NN", "point"),
        (".", 3, "punct", "PUNCT", ".", "."),
    ]
)
# The second gripper should lift the tissue until the region of interest is visible.
MODAL_UNTIL = mk(
    [
        ("The", 2, "det", "DET", "DT", "the"),
        ("second", 2, "amod", "ADJ", "JJ", "second"),
        ("gripper", 4, "nsubj", "NOUN", "NN", "gripper"),
        ("should", 4, "aux", "AUX", "MD", "should"),
        ("lift", 4, "ROOT", "VERB", "VB", "lift"),
        the(6),
        ("tissue", 4, "dobj", "NOUN", "NN", "tissue"),
        ("until", 12, "mark", "SCONJ", "IN", "until"),
        the(9),
        ("region", 12, "nsubj", "NOUN", "NN", "region"),
        ("of", 9, "prep", "ADP", "IN", "of"),
        ("interest", 10, "pobj", "NOUN", "NN", "interest"),
        ("is", 4, "advcl", "AUX", "VBZ", "be"),
        ("visible", 12, "acomp", "ADJ", "JJ", "visible"),
        (".", 4, "punct", "PUNCT", ".", "."),
    ]
)
# A flap of fat tissue covers a region of interest.
SCENE = mk(
    [
        ("A", 1, "det", "DET", "DT", "a"),
        ("flap", 5, "nsubj", "NOUN", "NN", "flap"),
        ("of", 1, "prep", "ADP", "IN", "of"),
        ("fat", 4, "amod", "ADJ", "JJ", "fat"),
        ("tissue", 2, "pobj", "NOUN", "NN", "tissue"),
        ("covers", 5, "ROOT", "VERB", "VBZ", "cover"),
        ("a", 7, "det", "DET", "DT", "a"),
        ("region", 5, "dobj", "NOUN", "NN", "region"),
        ("of", 7, "prep", "ADP", "IN", "of"),
        ("interest", 8, "pobj", "NOUN", "NN", "interest"),
        (".", 5, "punct", "PUNCT", ".", "."),
    ]
)
# Four rings are placed on a board.
PASSIVE_SCENE = mk(
    [
        ("Four", 1, "nummod", "NUM", "CD", "four"),
        ("rings", 3, "nsubjpass", "NOUN", "NNS", "ring"),
        ("are", 3, "auxpass", "AUX", "VBP", "be"),
        ("placed", 3, "ROOT", "VERB", "VBN", "place"),
        ("on", 3, "prep", "ADP", "IN", "on"),
        ("a", 6, "det", "DET", "DT", "a"),
        ("board", 4, "pobj", "NOUN", "NN", "board"),
        (".", 3, "punct", "PUNCT", ".", "."),
    ]
)
# Then, the ring is grasped by the second arm.
PASSIVE = mk(
    [
        ("Then", 5, "advmod", "ADV", "RB", "then"),
        (",", 5, "punct", "PUNCT", ",", ","),
        the(3),
        ("ring", 5, "nsubjpass", "NOUN", "NN", "ring"),
        ("is", 5, "auxpass", "AUX", "VBZ", "be"),
        ("grasped", 5, "ROOT", "VERB", "VBN", "grasp"),
        ("by", 5, "agent", "ADP", "IN", "by"),
        the(9),
        ("second", 9, "amod", "ADJ", "JJ", "second"),
        ("arm", 6, "pobj", "NOUN", "NN", "arm"),
        (".", 5, "punct", "PUNCT", ".", "."),
    ]
)


def document(*sentences: Doc, scene: tuple[Doc, ...] = ()) -> tuple[Analyzer, str]:
    an = Analyzer()
    for d in (SETUP_1, SETUP_2, *scene, *sentences):
        an.prime(d)
    paras = [f"{SETUP_1.text} {SETUP_2.text}"]
    if scene:
        paras.append(" ".join(d.text for d in scene))
    paras.append(" ".join(d.text for d in sentences))
    return an, "\n\n".join(paras)


def actions(an: Analyzer, text: str) -> list[list[tuple[str, str | None, str | None, str]]]:
    doc = an.analyze(text)
    return [
        [(a.action, a.agent, a.object, ltl.unicode(a.template)) for a in s.actions]
        for s in doc.sentences
        if s.kind != "setup"
    ]


def test_setup_links_coordinated_ordinals_and_a_second_clause() -> None:
    an, text = document(PASSIVE)
    doc = an.analyze(text)
    assert {a.id: a.instruments for a in doc.setup.arms} == {
        "first_arm": ("gripper",),
        "second_arm": ("gripper",),
        "third_arm": ("camera",),
    }
    assert [s.kind for s in doc.sentences] == ["setup", "setup", "procedural"]


def test_relative_clause_verb_is_not_an_action_and_its_arm_is_ambiguous() -> None:
    an, text = document(RELATIVE)
    doc = an.analyze(text)
    (act,) = doc.sentences[-1].actions
    assert (act.action, act.agent, act.object) == ("reach", None, "peg")
    assert ltl.unicode(act.template) == "○ reach(Agent, peg)"
    assert act.agent_span is not None and act.agent_span.text == "the arm"


def test_use_verb_points_at_the_real_action_and_its_object_is_the_agent() -> None:
    an, text = document(PASSIVE, USE)
    got = actions(an, text)
    assert got[1] == [("reach", "first_arm", "ring", "reach(first_arm, ring)")]
    doc = an.analyze(text)
    act = doc.sentences[-1].actions[0]
    assert act.verb == "reach" and act.roles["ARG0"].text == "The surgeon"
    assert act.roles["ARGM-MNR"].text == "the first arm"


def test_if_otherwise_across_a_semicolon_with_pronouns_and_a_synonym() -> None:
    an, text = document(PASSIVE, IF_OTHERWISE)
    got = actions(an, text)[1]
    assert got == [
        ("grasp", "first_arm", "ring", "grasp(first_arm, ring) ← close_to(ring, first_arm)"),
        ("reach", "second_arm", "ring", "reach(second_arm, ring) ← ¬close_to(ring, first_arm)"),
    ]
    doc = an.analyze(text)
    attain = doc.sentences[-1].actions[1]
    assert (attain.verb, attain.action) == ("attain", "reach")
    assert attain.roles["ARGM-DIS"].text == "otherwise"
    assert doc.sentences[-1].actions[0].roles["ARGM-ADV"].text == "If the ring is close to the first arm"
    assert attain.object_span is not None and attain.object_span.text == "it"


def test_infinitive_of_purpose_is_not_an_action() -> None:
    an, text = document(PURPOSE)
    assert actions(an, text) == [[("select", "third_arm", "ring", "select(third_arm, ring)")]]


def test_ing_main_verb_is_kept_with_its_form_and_the_grasping_point_is_a_noun() -> None:
    an, text = document(ING)
    doc = an.analyze(text)
    (act,) = doc.sentences[-1].actions
    assert (act.action, act.agent, act.object, act.form) == ("identify", "third_arm", "point", "ing")
    assert act.verb_span.text == "identifying"


def test_modal_is_recorded_and_until_gives_u() -> None:
    an, text = document(MODAL_UNTIL)
    doc = an.analyze(text)
    (act,) = doc.sentences[-1].actions
    assert act.modal == "should"
    assert act.agent == "second_arm"
    assert ltl.unicode(act.template) == "lift(second_arm, tissue) U visible(roi)"
    assert act.operators == ["until"]
    assert act.roles["ARGM-TMP"].text == "until the region of interest is visible"


@pytest.mark.parametrize("scene", [SCENE, PASSIVE_SCENE])
def test_scene_sentences_are_descriptive_without_actions(scene: Doc) -> None:
    an, text = document(PASSIVE, scene=(scene,))
    doc = an.analyze(text)
    kinds = [(s.kind, len(s.actions)) for s in doc.sentences]
    assert kinds == [("setup", 0), ("setup", 0), ("descriptive", 0), ("procedural", 1)]


def test_passive_by_agent_is_arg0_and_the_subject_is_arg1() -> None:
    an, text = document(PASSIVE)
    (act,) = an.analyze(text).sentences[-1].actions
    assert act.passive
    assert act.roles["ARG0"].text == "by the second arm" and act.roles["ARG1"].text == "the ring"
    assert ltl.unicode(act.template) == "○ grasp(second_arm, ring)"


def test_no_setup_paragraph_still_gives_a_result() -> None:
    an = Analyzer()
    an.prime(PASSIVE)
    doc = an.analyze(PASSIVE.text)
    assert doc.setup.arms == () and doc.setup.paragraph is None
    assert doc.sentences[0].kind == "procedural"
    assert doc.sentences[0].actions[0].agent == "second_arm"


def test_one_sentence_edit_reuses_the_other_sentences_from_the_cache() -> None:
    an, text = document(PASSIVE, USE)
    an.analyze(text)
    before = an.cache_info()
    an.prime(PURPOSE)
    an.analyze(text.replace(USE.text, PURPOSE.text))
    after = an.cache_info()
    assert after["misses"] - before["misses"] == 1  # only the edited sentence is analysed again


class FixedScorer:
    """A stand-in classifier: P(procedural) by sentence text."""

    def __init__(self, scores: dict[str, float]) -> None:
        self.scores = scores
        self.calls = 0

    def score(self, texts: list[str]) -> list[float]:  # type: ignore[override]
        self.calls += 1
        return [self.scores.get(t, 0.9) for t in texts]


def test_a_plugged_scorer_is_one_signal_and_state_sentences_stay_descriptive() -> None:
    an, text = document(PASSIVE, USE, scene=(SCENE,))
    scorer = FixedScorer({SCENE.text: 0.99, USE.text: 0.02})
    an.set_scorer(scorer)
    doc = an.analyze(text)
    by_text = {s.text: s for s in doc.sentences}
    assert by_text[SCENE.text].kind == "descriptive" and by_text[SCENE.text].score == 0.99
    assert by_text[USE.text].kind == "descriptive" and by_text[USE.text].actions == ()
    assert by_text[PASSIVE.text].kind == "procedural" and by_text[PASSIVE.text].score == 0.9
    assert all(s.score is None for s in doc.sentences if s.kind == "setup")
    an.analyze(text)
    assert scorer.calls == 1  # scores are cached by sentence text
    an.set_scorer(None)
    assert {s.text: s.kind for s in an.analyze(text).sentences}[USE.text] == "procedural"
