"""The checker on sentences written the way other authors write: catch rate and false alarms.

Each invalid sentence breaks one constraint and must get a diagnostic with that rule id; each valid
sentence (procedural or descriptive, either perspective, passive, synonyms, pronouns, fragments
of punctuation) must get no error. The targets are the issue's: at least 90 % caught with the
right id, at most one valid sentence in twelve given an error.
"""

from __future__ import annotations

import pytest

from core.check import check

pytestmark = pytest.mark.model

SETUP = (
    "The robot has three arms. The first arm and the second arm are equipped with grippers, "
    "and a camera is mounted on the third arm.\n\nA board holds four pegs.\n\n"
)
LEAD = "The camera identifies a ring. "
ARMS_ONLY = SETUP.split("\n\n")[0] + "\n\n"  # no scene paragraph: nothing for a pronoun to refer to

# (sentence, the rule it breaks), each after LEAD
INVALID = [
    ("The first arm grasped the ring.", "tense"),
    ("The camera located the needle.", "tense"),
    ("The gripper has released the tissue.", "tense"),
    ("The second arm will transfer the ring to the first arm.", "tense"),
    ("Then, the surgeon lifted the tissue with the gripper.", "tense"),
    ("The ring was placed on the peg by the second arm.", "tense"),
    ("If the ring is on a peg, the gripper extracted it.", "tense"),
    ("The surgeon has grasped the ring with the first arm.", "tense"),
    ("Once the peg is reached, the gripper will place the ring on it.", "tense"),
    ("The camera had selected a grasping point.", "tense"),
    ("The first arm moved to the home position.", "tense"),
    ("The grippers opened.", "tense"),
    ("The first arm reaches the ring and grasped it.", "tense"),
    ("The gripper won't release the tissue.", "tense"),
    ("The ring has to be grasped by the gripper.", "modal"),
    ("The surgeon needs to grasp the ring.", "modal"),
    ("The arms were opening their grippers.", "verb-form"),
    ("The camera should identify the ring.", "modal"),
    ("The first arm must reach the ring.", "modal"),
    ("If the ring is close to the second arm, the second arm can grasp it.", "modal"),
    ("The surgeon could lift the tissue with the gripper.", "modal"),
    ("The gripper may release the tissue.", "modal"),
    ("The second arm might transfer the ring to the first arm.", "modal"),
    ("The gripper would place the ring on the peg.", "modal"),
    # requirements English: "shall" is an obligation, a modal (it had been called the future tense)
    ("The camera shall identify a ring and its target peg.", "modal"),
    ("Then, the surgeon should open the gripper.", "modal"),
    ("The camera is identifying a ring.", "verb-form"),
    ("The gripper is lifting the tissue until the region of interest is visible.", "verb-form"),
    ("The surgeon keeps pulling the thread until the knot is tight.", "verb-form"),
    ("Then, the first arm is grasping the ring.", "verb-form"),
    ("The second arm is moving the ring toward the peg.", "verb-form"),
    ("Grasping the ring with the first arm.", "verb-form"),
    ("When the ring is close to the first arm, the first arm reaches it.", "condition-connector"),
    ("Whenever the ring is on a peg, the gripper extracts it.", "condition-connector"),
    ("Unless the ring is on a peg, the gripper places it on the peg.", "condition-connector"),
    ("Provided that the point is close to the first arm, the first arm reaches it.", "condition-connector"),
    ("The first arm reaches the ring when it is close.", "condition-connector"),
    ("Assuming the ring is on a peg, the gripper extracts it.", "condition-connector"),
    ("In the event that the ring falls, the gripper grasps it.", "condition-connector"),
    ("The gripper grasps the ring when the ring is close to it.", "condition-connector"),
    ("After the ring is grasped, the gripper lifts it.", "sequence-connector"),
    ("Afterwards, the arm moves to the home position.", "sequence-connector"),
    ("Next, the camera selects another point.", "sequence-connector"),
    ("Subsequently, the gripper places the ring on the peg.", "sequence-connector"),
    ("As soon as the peg is reached, the gripper places the ring on it.", "sequence-connector"),
    ("Before the gripper grasps the ring, the camera identifies it.", "sequence-connector"),
    ("The gripper releases the tissue after the region of interest is visible.", "sequence-connector"),
    ("Finally, the first arm opens the gripper.", "sequence-connector"),
    ("Later, the second arm reaches the target peg.", "sequence-connector"),
    ("After that, the gripper lifts the ring.", "sequence-connector"),
    ("After this, the gripper lifts the ring.", "sequence-connector"),
    ("Second, the gripper lifts the ring.", "sequence-connector"),
    ("Secondly, the gripper lifts the ring.", "sequence-connector"),
    ("Lastly, the first arm opens the gripper.", "sequence-connector"),
    ("Eventually, the first arm opens the gripper.", "sequence-connector"),
    ("The gripper lifts the tissue while the region of interest is not visible.", "loop-connector"),
    ("While the knot is loose, the surgeon pulls the thread.", "loop-connector"),
    ("The gripper keeps lifting the tissue.", "loop-connector"),
    ("The surgeon pulls the thread again and again.", "loop-connector"),
    ("The gripper lifts the tissue as long as the force is low.", "loop-connector"),
    ("The procedure is repeated over and over.", "loop-connector"),
    ("The camera continues to search for rings.", "loop-connector"),
    ("The gripper lifts the tissue till the region of interest is visible.", "loop-connector"),
    ("The first arm reaches the ring. Otherwise, the second arm reaches it.", "otherwise-without-condition"),
    ("The gripper lifts the tissue. Otherwise, the gripper releases the tissue.", "otherwise-without-condition"),
    ("The fourth arm grasps the ring.", "unknown-agent"),
    ("The scalpel cuts the tissue.", "unknown-agent"),
    ("The surgeon cuts the thread with the scissors.", "unknown-agent"),
    ("The surgeon uses the fifth arm to reach the peg.", "unknown-agent"),
    ("Then, the ring on the peg.", "no-action"),
    ("If the ring is close to the first arm, the first arm.", "no-action"),
]
# (sentence, rule): each as the first sentence of the procedure
FIRST = [
    ("It grasps the ring.", "unresolved-pronoun"),
    ("The camera identifies it.", "unresolved-pronoun"),
    ("The first arm reaches them.", "unresolved-pronoun"),
]
VALID = [
    "The camera identifies a ring and its target peg.",
    "If the ring is close to the first arm, the first arm reaches it; otherwise, the second arm reaches it.",
    "Then, the gripper grasps the ring.",
    "In case the point is close to the second arm, the surgeon uses the second arm to reach it.",
    "Once the peg is reached, the ring is placed on the peg by the gripper.",
    "The gripper lifts the tissue until the maximum force is reached.",
    "The procedure is repeated until all rings are on their pegs.",
    "The surgeon repeats the procedure until the region of interest is visible.",
    "Then, the first arm opens the gripper and moves to the home position.",
    "The camera arm attains the board.",
    "The second arm transfers the ring to the first arm.",
    "The ring is grasped with the gripper.",
    "Grasp the ring with the first arm.",
    "Then, lift the tissue until the region of interest is visible.",
    "The surgeon extracts the ring from the peg using the gripper.",
    "If the ring is not on a peg, the gripper places it on the target peg.",
    "First, the camera selects a grasping point far from the attachment points.",
    "The first arm picks up the ring.",
    "Then, the gripper releases the tissue and the camera selects another point.",
    "A flap of tissue covers the region of interest.",
    "The board holds four rings of different colours.",
    "The tissue is attached to the anatomy at several points.",
    "If the region of interest is still hidden, the gripper moves the tissue toward the centre.",
    "Once the ring is held by the second arm, the first arm opens its gripper.",
    "The surgeon reaches the target peg with the arm that holds the ring.",
    "If the ring is far from the first arm, the second arm reaches it.",
    "Then, the surgeon moves the arm to the home position.",
    "The gripper seizes the ring.",
    "In case the knot is loose, the surgeon pulls the thread with the first arm.",
    "The first arm grasps the ring and lifts it off the peg.",
    "Then, the gripper places the ring next to the peg.",
    "Each ring has the colour of one peg.",
    "The rings lie on the board.",
    "Then, the second arm hands the ring over to the first arm.",
    "If the ring is close to the first arm and the first arm is free, the first arm grasps it.",
    "If the ring is visible or the peg is visible, the camera locates it.",
    "Once the tissue is lifted, the camera checks the region of interest.",
    "The gripper pulls the tissue up until the force limit is reached.",
    "If the ring is close to the first arm, the surgeon grasps it with the first arm. Otherwise, the surgeon uses the second arm to grasp it.",
    "The first and second arms open their grippers.",
    "Then, the first arm reaches the ring, and the second arm reaches the peg.",
    "The surgeon selects the next point via the camera.",
    "The camera identifies the next ring.",
    "Then, the ring is released by the gripper.",
    "Reach the ring with the second arm; then grasp it.",
    "If the needle is close, the first arm grasps it.",
    "The surgeon lifts the tissue with the second gripper.",
    "The first arm retracts the tissue until the region of interest is exposed.",
    "Then, the camera focuses on the region of interest.",
    "The second arm brings the ring to the target peg.",
    "Once the ring is on the target peg, the gripper opens.",
    "The ring is then transferred to the second arm.",
    "The camera arm tracks the ring.",
    "If the peg is occupied, the gripper places the ring on a grey peg.",
    "The surgeon uses the camera to locate the needle.",
    "The gripper holds the ring above the peg.",
    "Then, the first arm releases the ring and returns to the home position.",
    "The procedure repeats.",
    "If the ring slips, the gripper grasps it again.",
    "The region of interest becomes visible.",
    "The first and second arms cut the thread.",
    "Four rings have been placed on the grey pegs.",
    "The flap was attached to the anatomy before the procedure.",
    "Then, the arms put the rings on the pegs.",
    "The second arm grasps the ring, and the third one looks at it.",
    "The ring is handed to the second.",
    "Then, the first arm lifts the ring a second time.",
]
VALID += [
    "The flap is attached to the anatomy at points that are far from the region of interest.",
    "The board, which holds eight pegs, lies in front of the robot.",
    "Four rings lie on the board next to the pegs.",
    "The camera then identifies the target peg.",
    "The gripper, which is mounted on the first arm, grasps the ring.",
    "If the ring is close to the first arm, it is grasped by the first arm.",
    "The first arm, equipped with a gripper, reaches the ring.",
    "Then, the ring is lifted until it is above the peg.",
    "Once it is grasped, the ring is lifted.",
    "If it is not visible, the camera moves to another view.",
    "The surgeon, using the second arm, transfers the ring to the target peg.",
    "With the first arm, the surgeon grasps the tissue.",
    "Then the gripper grasps the ring",
    "if the ring is close to the first arm the first arm reaches it otherwise the second arm reaches it.",
    "The first arm reaches the ring, then the second arm grasps it.",
    "The gripper grasps teh ring.",
    "Open the gripper and move to the home position.",
    "The gripper opens once the ring is on the peg.",
    "The procedure is repeated for each ring.",
    "Repeat until every ring is on its peg.",
    "The second arm gets the ring from the first arm.",
    "The camera looks for a ring that is not on its peg.",
    "The ring that is closest to the first arm is grasped first.",
    "The surgeon employs the first arm to grasp the needle.",
    "Each arm can reach four pegs.",
    "The first arm reaches the pegs on the left side of the board.",
]


@pytest.fixture(scope="module")
def analyzer():  # type: ignore[no-untyped-def]
    from core.pipeline import Analyzer

    return Analyzer()


def diagnostics(analyzer, text: str, start: int) -> list[tuple[str, str, str]]:  # type: ignore[no-untyped-def]
    doc = check(analyzer.analyze(text), analyzer)
    return [(d.rule, d.severity, text[d.start : d.end]) for d in doc.all_diagnostics if d.start >= start]


def test_violations_are_caught_with_the_right_rule(analyzer) -> None:  # type: ignore[no-untyped-def]
    missed = []
    cases = [(SETUP + LEAD, s, r) for s, r in INVALID] + [(ARMS_ONLY, s, r) for s, r in FIRST]
    for prefix, sentence, rule in cases:
        found = diagnostics(analyzer, prefix + sentence, len(prefix))
        if not any(d[0] == rule for d in found):
            missed.append((sentence, rule, found))
    rate = 1 - len(missed) / len(cases)
    assert rate >= 0.90, missed
    assert len(missed) <= 2, missed  # today: 1 ("as long as" is a condition only, in the profile)


def test_valid_sentences_get_no_error(analyzer) -> None:  # type: ignore[no-untyped-def]
    flagged = []
    for sentence in VALID:
        found = diagnostics(analyzer, SETUP + LEAD + sentence, len(SETUP + LEAD))
        errors = [d for d in found if d[1] == "error"]
        if errors:
            flagged.append((sentence, errors))
    assert len(flagged) / len(VALID) <= 1 / 12, flagged
    assert len(flagged) <= 2, flagged
