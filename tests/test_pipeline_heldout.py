"""A held-out set: sentences written to vary what the constraints allow, not to match our texts.

Active and passive, robot and surgeon as agent, imperatives, WordNet synonyms (attain, seize,
raise, grab, detect), use-verbs (utilize), phrasal verbs (pick up, hand over, go back), pronouns,
typos ("teh", a double space, "Then" without a comma), unknown and ambiguous arms, and the
grammar violations the checker flags (-ing, modal, past), which stay actions with their facts.
"""

import pytest

from core import ltl
from core.pipeline import Analyzer

pytestmark = pytest.mark.model

H1 = "The robot has three arms. The first and second arms are equipped with grippers. A camera is mounted on the third arm.\n\nA ring lies on a grey peg.\n\nGrasp the ring with the first arm. The camera arm detects the blue ring. The first arm attains the ring and seizes it. Then the first arm raises it. The ring is lifted by the second arm. The surgeon utilizes the second arm to pick up the ring. If the ring is not held, the first gripper opens. The second gripper closes; otherwise, the first gripper releases the ring. The surgeon moves the second arm to the home position. Once the ring is on the peg, the second arm goes back to the home position. The fourth arm grasps the ring. The other arm grasps the ring. The surgeon grabs teh ring with the second gripper. Then, the needle is grasped by the first arm and it is moved to the peg. The ring is  placed on the peg by the second arm. The camera is identifying the ring. The first arm should grasp the ring. The first arm grasped the ring. The surgeon extracts the ring from the peg with help of the first arm. If the ring is close to the first arm or the ring is on a peg, the first arm reaches it.\n"

H2 = "The setup has three arms: the first arm holds a needle driver, the second arm carries a needle driver and the third arm has a camera mounted on it.\n\nFirst, the camera locates the needle. Then, the first and second arms open the needle drivers. If the needle is close to the first arm, the first arm grasps it; otherwise, the second arm reaches the needle. Once the needle is held, the surgeon uses the second arm to pull the thread until the knot is tight. The camera selects the next needle and the procedure repeats until all needles are placed. The needle is passed to the second arm. The first needle driver hands the needle over to the second needle driver. The procedure is repeated.\n"

EXPECTED = {
    "H1": [
        ("setup", []),
        ("setup", []),
        ("setup", []),
        ("descriptive", []),
        ("procedural", [("grasp", "first_arm", "ring", (), "grasp(first_arm, ring)")]),
        ("procedural", [("identify", "third_arm", "ring", (), "identify(third_arm, ring)")]),
        (
            "procedural",
            [
                ("reach", "first_arm", "ring", (), "reach(first_arm, ring)"),
                ("grasp", "first_arm", "ring", (), "grasp(first_arm, ring)"),
            ],
        ),
        ("procedural", [("lift", "first_arm", "ring", ("next",), "○ lift(first_arm, ring)")]),
        ("procedural", [("lift", "second_arm", "ring", (), "lift(second_arm, ring)")]),
        ("procedural", [("grasp", "second_arm", "ring", (), "grasp(second_arm, ring)")]),
        ("procedural", [("open", "first_arm", None, ("implies", "not"), "open(first_arm) ← ¬held(ring)")]),
        (
            "procedural",
            [
                ("close", "second_arm", None, (), "close(second_arm)"),
                ("release", "first_arm", "ring", ("implies",), "release(first_arm, ring) ← held(ring)"),
            ],
        ),
        ("procedural", [("move", "second_arm", "home", (), "move(second_arm, home)")]),
        ("procedural", [("move", "second_arm", "home", ("next",), "○ move(second_arm, home)")]),
        ("procedural", [("grasp", None, "ring", (), "grasp(Agent, ring)")]),
        ("procedural", [("grasp", None, "ring", (), "grasp(Agent, ring)")]),
        ("procedural", [("grasp", "second_arm", "ring", (), "grasp(second_arm, ring)")]),
        (
            "procedural",
            [
                ("grasp", "first_arm", "needle", ("next",), "○ grasp(first_arm, needle)"),
                ("move", None, "needle", ("next",), "○ move(Agent, needle)"),
            ],
        ),
        ("procedural", [("place", "second_arm", "ring", (), "place(second_arm, ring)")]),
        ("procedural", [("identify", "third_arm", "ring", (), "identify(third_arm, ring)")]),
        ("procedural", [("grasp", "first_arm", "ring", (), "grasp(first_arm, ring)")]),
        ("procedural", [("grasp", "first_arm", "ring", (), "grasp(first_arm, ring)")]),
        ("procedural", [("extract", "first_arm", "ring", (), "extract(first_arm, ring)")]),
        (
            "procedural",
            [
                (
                    "reach",
                    "first_arm",
                    "ring",
                    ("implies", "or"),
                    "reach(first_arm, ring) ← close_to(ring, first_arm) ∨ on(ring, peg)",
                )
            ],
        ),
    ],
    "H2": [
        ("setup", []),
        ("procedural", [("identify", "third_arm", "needle", (), "identify(third_arm, needle)")]),
        ("procedural", [("open", None, "needle_driver", ("next",), "○ open(Agent, needle_driver)")]),
        (
            "procedural",
            [
                (
                    "grasp",
                    "first_arm",
                    "needle",
                    ("implies",),
                    "grasp(first_arm, needle) ← close_to(needle, first_arm)",
                ),
                (
                    "reach",
                    "second_arm",
                    "needle",
                    ("implies", "not"),
                    "reach(second_arm, needle) ← ¬close_to(needle, first_arm)",
                ),
            ],
        ),
        (
            "procedural",
            [("pull", "second_arm", "thread", ("next", "until"), "○ (pull(second_arm, thread) U tight(knot))")],
        ),
        (
            "procedural",
            [
                ("select", "third_arm", "needle", (), "select(third_arm, needle)"),
                ("repeat", None, "procedure", ("until",), "repeat(procedure) U placed(needle)"),
            ],
        ),
        ("procedural", [("transfer", None, "needle", (), "transfer(Agent, needle)")]),
        ("procedural", [("transfer", "first_arm", "needle", (), "transfer(first_arm, needle)")]),
        ("procedural", [("repeat", None, "procedure", ("until",), "repeat(procedure) U goal")]),
    ],
}


@pytest.fixture(scope="module")
def analyzer() -> Analyzer:
    return Analyzer()


@pytest.mark.parametrize("name", ["H1", "H2"])
def test_held_out_sentences(analyzer: Analyzer, name: str) -> None:
    doc = analyzer.analyze(globals()[name])
    got = [
        (s.kind, [(a.action, a.agent, a.object, tuple(a.operators), ltl.unicode(a.template)) for a in s.actions])
        for s in doc.sentences
    ]
    for i, (g, w) in enumerate(zip(got, EXPECTED[name])):
        assert g == w, f"sentence {i}: {doc.sentences[i].text}"
    assert len(got) == len(EXPECTED[name])


def test_held_out_setup_with_colon_and_has_mounted_on_it(analyzer: Analyzer) -> None:
    doc = analyzer.analyze(H2)
    assert {a.id: a.instruments for a in doc.setup.arms} == {
        "first_arm": ("needle driver",),
        "second_arm": ("needle driver",),
        "third_arm": ("camera",),
    }


def test_grammar_violations_stay_actions_with_their_facts(analyzer: Analyzer) -> None:
    doc = analyzer.analyze(H1)
    by_text = {s.text: s for s in doc.sentences}
    ing = by_text["The camera is identifying the ring."].actions[0]
    assert (ing.form, ing.verb_span.text) == ("ing", "identifying")
    assert by_text["The first arm should grasp the ring."].actions[0].modal == "should"
    assert by_text["The first arm grasped the ring."].actions[0].tense == "past"
    assert by_text["Grasp the ring with the first arm."].actions[0].tense == "imperative"
    passive = by_text["The ring is lifted by the second arm."].actions[0]
    assert passive.passive and passive.roles["ARG0"].text == "by the second arm"


def test_unknown_and_ambiguous_agents_keep_their_span(analyzer: Analyzer) -> None:
    doc = analyzer.analyze(H1)
    by_text = {s.text: s for s in doc.sentences}
    fourth = by_text["The fourth arm grasps the ring."].actions[0]
    assert fourth.agent is None and fourth.extra["unknown_agent"] is True
    assert fourth.agent_span is not None and fourth.agent_span.text == "The fourth arm"
    other = by_text["The other arm grasps the ring."].actions[0]
    assert other.agent is None and "unknown_agent" not in other.extra


def test_synonyms_keep_written_lemma_and_canonical_action(analyzer: Analyzer) -> None:
    doc = analyzer.analyze(H1)
    verbs = {(a.verb, a.action) for s in doc.sentences for a in s.actions}
    assert {
        ("attain", "reach"),
        ("seize", "grasp"),
        ("raise", "lift"),
        ("pick up", "grasp"),
        ("detect", "identify"),
    } <= verbs


def test_spans_are_exact_offsets_into_the_text(analyzer: Analyzer) -> None:
    for text in (H1, H2):
        doc = analyzer.analyze(text)
        for s in doc.sentences:
            assert text[s.start : s.end] == s.text
            for a in s.actions:
                assert text[a.verb_span.start : a.verb_span.end] == a.verb_span.text
                for span in a.roles.values():
                    assert text[span.start : span.end] == span.text
