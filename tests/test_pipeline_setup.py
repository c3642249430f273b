"""Setup extraction over the many ways a first paragraph can dock instruments on ordinal arms."""

import pytest

from core import ltl
from core.pipeline import Analyzer

pytestmark = pytest.mark.model

G, C, N = ("gripper",), ("camera",), ("needle driver",)

F = ("forceps",)

CASES = [
    # arms numbered in brackets after their kind: the gripper had been every arm's, with a fourth
    # arm for the camera; or the second arm had the camera
    (
        "The robot has three arms: two gripper arms (the first and the second) and a camera arm (the third).",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has three arms: a camera arm (the first) and two gripper arms (the second and the third).",
        {"first_arm": C, "second_arm": G, "third_arm": G},
    ),
    (
        "The robot has three arms: two gripper arms (PSM1 and PSM2) and a camera arm (ECM).",
        {"first_arm": G, "second_arm": G, "third_arm": ("endoscope",)},
    ),
    (
        "The robot has two gripper arms (PSM1, PSM2) and a camera arm (ECM).",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    # "end in" docked nothing ("arms end" read as a noun), and every arm had an undocked-arm warning
    (
        "The robot has three arms. Its first two arms end in grippers, and the third arm ends in a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has three arms. The first and second arms terminate in grippers; the third ends in a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    # "Cadiere forceps" had been a verb ("forceps/VBZ"), so no arm had an instrument and no setup was
    # found; "Camera arm (ECM)" had been two arms, the camera arm and a fourth arm with the endoscope
    (
        "Setup\n- Left arm (PSM1): Cadiere forceps\n- Right arm (PSM2): Cadiere forceps\n"
        "- Camera arm (ECM): 30-degree endoscope",
        {"first_arm": F, "second_arm": F, "third_arm": C},
    ),
    ("The robot has a camera arm (ECM) and two gripper arms.", {"first_arm": G, "second_arm": G, "third_arm": C}),
    # a camera arm beside gripper arms the text numbers (by dVRK name, "Arm A", "arm 1") had been the
    # first arm, or the PSMs had its camera too
    *(
        (text, {"first_arm": G, "second_arm": G, "third_arm": C})
        for text in (
            "Our robot has a camera arm and two gripper arms, PSM1 and PSM2.",
            "Our robot has two gripper arms, PSM1 and PSM2, and a camera arm.",
            "Our robot has a camera arm and two gripper arms (PSM1 and PSM2).",
            "Our robot has a camera arm and two gripper arms, Arm A and Arm B.",
            "The robot has a camera arm, and the first and second arms carry grippers.",
        )
    ),
    ("The robot has two gripper arms and a camera arm.", {"first_arm": G, "second_arm": G, "third_arm": C}),
    # dVRK names in brackets before the instrument: the grippers had gone to PSM2 alone, and the
    # the arms named in brackets after a count are the counted ones: the right arm had carried the
    # camera and the third arm nothing (and with a comma, the left arm both instruments)
    (
        "The robot has three arms: two with grippers (the left arm and the right arm) and one with a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has three arms, two with grippers (the left and the right arm) and one with a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    # ECM (with the camera) had been PSM1; "used as grippers" had given PSM2 a gripper of its own
    (
        "The dVRK has two patient-side manipulators (PSM1 and PSM2) with grippers, and an endoscopic "
        "camera manipulator (ECM).",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "Our dVRK has two patient-side manipulators (PSM1 and PSM2) with needle drivers used as grippers, "
        "and an endoscopic camera manipulator (ECM).",
        {"first_arm": N, "second_arm": N, "third_arm": C},
    ),
    (
        "The robot has three arms: the first and the second arm hold grippers and the third arm holds a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has three arms. The first arm holds a gripper, the second arm a gripper and the third arm a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The first and second arms are equipped with grippers, and the third arm with a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "Grippers are mounted on the first and the second arm, and the third arm is equipped with a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has three arms. The first and second arms have grippers mounted on them. The third arm holds a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has three arms. The third arm has a camera mounted on it. The other two arms carry grippers.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The system consists of three arms. Both the first and the second arm are fitted with a gripper. "
        "The third arm is outfitted with a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    ("The robot has two arms. Each arm is equipped with a gripper.", {"first_arm": G, "second_arm": G}),
    (
        "The first, second and third arms hold a gripper, a needle driver and a camera respectively.",
        {"first_arm": G, "second_arm": N, "third_arm": C},
    ),
    (
        "There are three arms. The first arm carries scissors. The second arm bears forceps. The third arm supports a camera.",
        {"first_arm": ("scissors",), "second_arm": ("forceps",), "third_arm": C},
    ),
    (
        "The robot has four arms. The first three arms are equipped with grippers and the fourth arm holds a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": G, "fourth_arm": C},
    ),
    (
        "The setup has three arms: the first arm holds a needle driver, the second arm carries a needle driver "
        "and the third arm has a camera mounted on it.",
        {"first_arm": N, "second_arm": N, "third_arm": C},
    ),
    (
        "The robot is composed of three arms. Arm one and arm two are equipped with graspers, "
        "while arm three carries an endoscope.",
        {"first_arm": ("grasper",), "second_arm": ("grasper",), "third_arm": ("endoscope",)},
    ),
    # these docked nothing, the camera on the second arm, or lost the third arm
    (
        "The robot has three arms: two with grippers and one with a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has three arms: one with a camera and two with grippers.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has three arms. The first two arms are equipped with grippers and the last one with a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has three arms. The first two arms carry grippers, and the last arm carries a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has three arms. The third one holds a camera, and the other two carry grippers.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has two arms with grippers and one arm with a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has three arms. Arms 1 and 2 are equipped with grippers. Arm 3 is equipped with a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "A camera is attached to the third arm, and grippers to the first and second arms.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has three arms; the camera is on the third arm and the grippers are on the others.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    # the second arm had no gripper ("the first two" without a noun; "hold" tagged a noun), or the
    # third no endoscope ("to the third", an ordinal standing for its arm)
    (
        "The robot has three arms; the first two carry grippers and the third one carries a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has three arms. The first two hold grippers. The third holds a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "A gripper is attached to each of the first two arms, and an endoscope to the third.",
        {"first_arm": G, "second_arm": G, "third_arm": ("endoscope",)},
    ),
    # the dVRK's own names: PSM1 and PSM2 are the first and second arms, the ECM the endoscope's arm
    (
        "PSM1 and PSM2 are equipped with grippers, and the ECM holds the endoscope.",
        {"first_arm": G, "second_arm": G, "third_arm": ("endoscope",)},
    ),
    (
        "The ECM holds the endoscope, and PSM1 and PSM2 hold grippers.",
        {"first_arm": G, "second_arm": G, "third_arm": ("endoscope",)},
    ),
    (
        "PSM1 holds a needle driver and PSM2 holds a gripper. The camera is on the ECM.",
        {"first_arm": N, "second_arm": G, "third_arm": C},
    ),
    # a list after a colon: "the first with a gripper" named no arm (no instrument docked at all),
    # and "PSM1 and PSM2 with needle drivers, and the ECM with an endoscope" gave PSM2 the endoscope
    (
        "The robot has three arms: the first with a gripper, the second with a gripper, and the third with a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has three arms: the first and the second with grippers, and the third with a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    # "the first two" before a "with": with the camera clause it was one clause, and every arm got
    # both the gripper and the camera
    (
        "The robot has three arms: the first two with grippers and the third with a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    # a bare ordinal ("the first | and second hold/NN grippers") named no arm: every arm got both
    # instruments; "a gripper on the first, ..." gave every arm both too
    (
        "The robot has three arms: the first and second hold grippers, the third holds a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has three arms: a gripper on the first, a gripper on the second and a camera on the third.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The dVRK has three arms: PSM1 and PSM2 with needle drivers, and the ECM with an endoscope.",
        {"first_arm": N, "second_arm": N, "third_arm": ("endoscope",)},
    ),
    # the PSMs' own clause was read as the subject of the ECM's: both PSMs had the endoscope, and
    # no third arm
    (
        "The robot has two patient-side manipulators, PSM1 and PSM2, each with a needle driver, and an endoscope"
        " camera manipulator (ECM) that holds an endoscope.",
        {"first_arm": N, "second_arm": N, "third_arm": ("endoscope", "camera")},
    ),
    # a setup with no verb at all was taken for a title, and no arm was declared
    ("Arm 1: gripper. Arm 2: gripper. Arm 3: camera.", {"first_arm": G, "second_arm": G, "third_arm": C}),
    ("Arm 1: gripper\nArm 2: gripper\nArm 3: camera", {"first_arm": G, "second_arm": G, "third_arm": C}),
    (
        "PSM1: needle driver; PSM2: gripper; ECM: endoscope.",
        {"first_arm": N, "second_arm": G, "third_arm": ("endoscope",)},
    ),
    ("Two gripper arms and one camera arm.", {"first_arm": G, "second_arm": G, "third_arm": C}),
    # the parser hung the "2" on "hold" (read as a noun): the second arm was missing
    ("Arms 1 and 2 hold grippers, arm 3 holds a camera.", {"first_arm": G, "second_arm": G, "third_arm": C}),
    # "Arm 1 and arm 2 hold graspers": the parser read the second "arm" as a verb and "hold" as a
    # noun, and "#" as a quantifier of the verb; only the third arm got its instrument
    (
        "The robot has three arms. Arm 1 and arm 2 hold graspers, arm 3 holds the endoscope.",
        {"first_arm": ("grasper",), "second_arm": ("grasper",), "third_arm": ("endoscope",)},
    ),
    (
        "Three arms: arm number 1 and arm #2 hold graspers, arm no. 3 holds the endoscope.",
        {"first_arm": ("grasper",), "second_arm": ("grasper",), "third_arm": ("endoscope",)},
    ),
    # arms named by where they stand are numbered in the order named (they docked nothing, or wrongly)
    (
        "The robot has three arms: a left arm and a right arm with grippers, and a middle arm with a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The left and right arms carry grippers; the middle arm carries a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    # instruments counted alone, as many as the arms: one each (nothing was docked)
    ("Three arms are used: two grippers and a camera.", {"first_arm": G, "second_arm": G, "third_arm": C}),
    (
        "The robot has three arms. It carries two grippers and a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    # arms counted as the subject of their docking verb (nothing was docked, or all of it on every arm)
    (
        "The robot has three arms: two carry grippers, one carries a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has three arms, two of which hold grippers; the third holds a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The first two arms hold grippers and the other one holds a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    # "the first two arms" counted two arms, so "the last one" was the second, with both instruments
    (
        "The first two arms hold grippers and the last one holds the camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The left arm holds a gripper, the right arm holds a gripper and the centre arm holds the camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    # counted arms in the passive: every arm had the grippers (the third a camera too), or none
    (
        "The robot has three arms. Two of them are equipped with grippers, the third one with an endoscopic camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has three arms. Two are equipped with grippers, the third with a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    # labelled lines of two arms (the first arm had nothing), one with a two-word instrument
    (
        "Robot: three arms. Arms 1 and 2: grasping forceps. Arm 3: endoscope.",
        {"first_arm": ("forceps",), "second_arm": ("forceps",), "third_arm": ("endoscope",)},
    ),
    (
        "The first and second arms: grippers. The third arm: a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    # the camera of "one with a camera (the third)" was docked nowhere
    (
        "The robot will use three arms: two with grippers and one with a camera (the third).",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    # arms named by their instrument and by their side: the sides had been numbered first, so the
    # camera arm was the left arm (and the third arm lost), or the camera was lost; the text numbers
    # no arm, so the camera arm is the robot's third (it had been the first arm, and nothing planned)
    (
        "The robot consists of a camera arm and two gripper arms, the left arm and the right arm.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has two gripper arms, the left arm and the right arm, and a camera arm.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    # an arm named by its instrument beside arms named by their side was lost, and a plural
    # instrument after coordinated arms docked on the last of them only
    (
        "The robot has a left arm and a right arm, each with a gripper, and a camera arm in the middle.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has a left arm and a right arm with grippers, and a camera arm.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has a camera arm, a left arm and a right arm. The left and right arms hold grippers.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has the first arm and the second arm with grippers, and the third arm with a camera.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    # "the other two" with the verb left out (they had nothing)
    (
        "The robot has three arms. One is equipped with a camera, the other two with grippers.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    # arms that are gripper arms: "are gripper" had been taken for an instrument's two-word name, so
    # the clause had no verb and every arm got both instruments
    (
        "Three arms are used. The first and second arms are gripper arms; the third arm is a camera arm.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    (
        "The robot has three arms. The first and second arms are gripper arms, and the third arm is a camera arm.",
        {"first_arm": G, "second_arm": G, "third_arm": C},
    ),
    # a dVRK arm with its instrument in brackets, no verb: the first arm had got the endoscope and
    # the ECM's name, the second nothing, and the third arm was lost
    (
        "Robot configuration: PSM1 (large needle driver), PSM2 (large needle driver), ECM (30° endoscope).",
        {"first_arm": N, "second_arm": N, "third_arm": ("endoscope",)},
    ),
    (
        "The robot has PSM1 (needle driver), PSM2 (needle driver) and the ECM (endoscope).",
        {"first_arm": N, "second_arm": N, "third_arm": ("endoscope",)},
    ),
]


@pytest.fixture(scope="module")
def analyzer() -> Analyzer:
    return Analyzer()


@pytest.mark.parametrize(("setup", "want"), CASES)
def test_setup_links(analyzer: Analyzer, setup: str, want: dict[str, tuple[str, ...]]) -> None:
    doc = analyzer.analyze(setup + "\n\nThe first arm grasps the ring.")
    assert {a.id: a.instruments for a in doc.setup.arms} == want
    assert all(s.kind == "setup" and not s.actions for s in doc.sentences[:-1])
    assert doc.sentences[-1].kind == "procedural"


def test_instrument_kinds_resolve_aliases(analyzer: Analyzer) -> None:
    endoscope = next(setup for setup, _ in CASES if "endoscope" in setup)
    doc = analyzer.analyze(endoscope + "\n\nThe camera locates the peg. The first grasper releases the ring.")
    assert [a.agent for s in doc.sentences[2:] for a in s.actions] == ["third_arm", "first_arm"]


def test_a_title_that_names_arms_is_no_setup(analyzer: Analyzer) -> None:
    # a verbless paragraph is the setup only when it docks an instrument on an arm
    doc = analyzer.analyze(
        "Peg transfer with three arms\n\nThe first and second arms hold grippers. The third arm holds a camera.\n\n"
        "The first arm grasps the ring."
    )
    assert doc.setup.paragraph == 1
    assert {a.id: a.instruments for a in doc.setup.arms} == {"first_arm": G, "second_arm": G, "third_arm": C}


def test_title_line_and_procedure_in_the_setup_paragraph(analyzer: Analyzer) -> None:
    text = (
        "Peg transfer\n\nThe robot has three arms. The first and second arms hold grippers. "
        "The camera is mounted on the third arm. Then, the camera identifies the ring."
    )
    doc = analyzer.analyze(text)
    assert [s.kind for s in doc.sentences] == ["descriptive", "setup", "setup", "setup", "procedural"]
    assert doc.setup.sentences == (1, 2, 3)
    assert doc.sentences[-1].actions[0].agent == "third_arm"


def test_the_dvrk_names_its_arms(analyzer: Analyzer) -> None:
    # "PSM1 and PSM2 ... the ECM" declared no arm at all (a setup error), and "PSM1 reaches it"
    # had no agent
    text = (
        "The dVRK has three arms. PSM1 and PSM2 are equipped with grippers, and the ECM holds the endoscope.\n\n"
        "The ECM identifies the ring. If the ring is close to PSM1, PSM1 reaches it; otherwise, PSM2 reaches it."
    )
    doc = analyzer.analyze(text)
    assert [a.aliases[2] for a in doc.setup.arms] == ["PSM1", "PSM2", "ECM"]
    got = [(a.action, a.agent) for s in doc.sentences[2:] for a in s.actions]
    assert got == [("identify", "third_arm"), ("reach", "first_arm"), ("reach", "second_arm")]
    assert ltl.unicode(doc.sentences[-1].actions[0].template) == "reach(first_arm, ring) ← close_to(ring, first_arm)"


def test_dvrk_arms_listed_with_their_instruments(analyzer: Analyzer) -> None:
    # "(PSM1 with a grasper, PSM2 with a grasper) and an endoscope manipulator (ECM)" gave the first
    # arm the endoscope and both names, and PSM2 nothing; "PSM1 and PSM2 with graspers and an ECM"
    # gave PSM1 nothing and lost the ECM; "Arm 3 (the ECM)" did not name the third arm
    grasper = ("grasper",)
    for setup in (
        "Equipment: two patient-side manipulators (PSM1 with a grasper, PSM2 with a grasper) and an "
        "endoscope manipulator (ECM).",
        "The robot has PSM1 and PSM2 with graspers and an ECM.",
    ):
        doc = analyzer.analyze(setup + "\n\nThe ECM identifies the ring. PSM2 grasps it.")
        assert [(a.id, a.instruments, a.names) for a in doc.setup.arms] == [
            ("first_arm", grasper, ("PSM1",)),
            ("second_arm", grasper, ("PSM2",)),
            ("third_arm", ("endoscope",), ("ECM",)),
        ], setup
        assert [(a.action, a.agent) for s in doc.sentences[-2:] for a in s.actions] == [
            ("identify", "third_arm"),
            ("grasp", "second_arm"),
        ]
    doc = analyzer.analyze("Arm 3 (the ECM) holds a stereo camera. Arms 1 and 2 hold graspers.\n\nThe ECM waits.")
    assert [(a.id, a.instruments, a.names) for a in doc.setup.arms] == [
        ("first_arm", grasper, ()),
        ("second_arm", grasper, ()),
        ("third_arm", ("camera",), ("ECM",)),
    ]
    assert doc.sentences[-1].actions[0].agent == "third_arm"


def test_dvrk_names_parse_as_the_arms_they_name(analyzer: Analyzer) -> None:
    # after "If the grasp (tissue) slips,", the parser read "PSM1 lets go" and "PSM1 grasps it" as
    # nouns: the sentences had no step (with "the first arm" they had one)
    text = (
        "The dVRK has PSM1 and PSM2 with large needle drivers, and the ECM holds the endoscope.\n\n"
        "If the grasp slips, PSM1 lets go. If the tissue slips, PSM1 grasps it again. The ECM waits."
    )
    doc = analyzer.analyze(text)
    # (PSM1, parsed as a subject after "has", had no needle driver, and the ECM was the first arm)
    assert [(a.instruments, a.names) for a in doc.setup.arms] == [
        (N, ("PSM1",)),
        (N, ("PSM2",)),
        (("endoscope",), ("ECM",)),
    ]
    got = [(s.kind, [ltl.unicode(a.template) for a in s.actions]) for s in doc.sentences[1:]]
    assert got == [
        ("procedural", ["release(first_arm) ← slip(grasp)"]),
        ("procedural", ["grasp(first_arm, tissue) ← slip(tissue)"]),
        ("procedural", ["wait(third_arm)"]),
    ]
    # the spans are still the text as written
    assert doc.sentences[1].actions[0].agent_span.text == "PSM1"


def test_a_dvrk_name_the_setup_does_not_give_is_unknown(analyzer: Analyzer) -> None:
    # "PSM3 grasps the ring" was grasp(third_arm, ring): the third arm is the ECM here
    text = "PSM1 and PSM2 are equipped with grippers, and the ECM holds the endoscope.\n\nPSM3 grasps the ring."
    doc = analyzer.analyze(text)
    action = doc.sentences[-1].actions[0]
    assert (action.agent, action.extra.get("unknown_agent")) == (None, True)
    assert [a.label for a in doc.setup.arms] == ["first arm (PSM1)", "second arm (PSM2)", "third arm (ECM)"]


def test_arms_named_by_where_they_stand(analyzer: Analyzer) -> None:
    # "the left arm reaches it" had no agent, and "the left gripper" was either gripper arm
    text = (
        "The robot has three arms: a left arm and a right arm with grippers, and a middle arm with a camera.\n\n"
        "If the ring is close to the left arm, the left arm reaches it; otherwise, the right arm reaches it. "
        "The left gripper opens. The upper arm waits."
    )
    doc = analyzer.analyze(text)
    assert [a.label for a in doc.setup.arms] == [
        "first arm (left arm)",
        "second arm (right arm)",
        "third arm (middle arm)",
    ]
    got = [(a.action, a.agent, a.extra.get("unknown_agent")) for s in doc.sentences[1:] for a in s.actions]
    assert got == [
        ("reach", "first_arm", None),
        ("reach", "second_arm", None),
        ("open", "first_arm", None),
        ("wait", None, None),
    ]
    sides = next(setup for setup, _ in CASES if setup.startswith("The robot has two gripper arms, the left arm"))
    doc = analyzer.analyze(sides + "\n\nThe left arm grasps the ring. The right arm waits.")
    assert [a.label for a in doc.setup.arms] == ["first arm (left arm)", "second arm (right arm)", "third arm"]
    assert [(a.action, a.agent) for s in doc.sentences[-2:] for a in s.actions] == [
        ("grasp", "first_arm"),
        ("wait", "second_arm"),
    ]
    # a side the setup does not name is no arm of it
    doc = analyzer.analyze(CASES[1][0] + "\n\nThe left arm grasps the ring.")
    action = doc.sentences[-1].actions[0]
    assert (action.agent, action.extra.get("unknown_agent")) == (None, True)


def test_arms_named_by_the_setup(analyzer: Analyzer) -> None:
    # "three arms (A1, A2 and A3)" declared no names: "A1 and A2 carry grippers" docked nothing,
    # "A1 grasps it" had no agent, "closer to A1" was close_to(ring, a1), and "A1 moves to the ring"
    # was a scene (a thing that moves of itself)
    text = (
        "The robot has three arms (A1, A2 and A3). A1 and A2 carry grippers; A3 carries the endoscope.\n\n"
        "A3 looks for the ring. If the ring is closer to A1, A1 grasps it; otherwise A2 grasps it. "
        "A1 moves to the peg. If A2 holds the ring, it opens its gripper."
    )
    doc = analyzer.analyze(text)
    assert [a.label for a in doc.setup.arms] == ["first arm (A1)", "second arm (A2)", "third arm (A3)"]
    assert [a.instruments for a in doc.setup.arms] == [G, G, ("endoscope",)]
    got = [(s.kind, a.action, a.agent, ltl.unicode(a.template)) for s in doc.sentences[2:] for a in s.actions]
    assert got == [
        ("procedural", "identify", "third_arm", "identify(third_arm, ring)"),
        ("procedural", "grasp", "first_arm", "grasp(first_arm, ring) ← close_to(ring, first_arm)"),
        ("procedural", "grasp", "second_arm", "grasp(second_arm, ring) ← ¬close_to(ring, first_arm)"),
        ("procedural", "move", "first_arm", "move(first_arm, peg)"),
        ("procedural", "open", "second_arm", "open(second_arm, gripper) ← held(ring, second_arm)"),
    ]
    # the spans still point at the names as written
    first = doc.sentences[3].actions[0].agent_span
    assert first is not None and text[first.start : first.end] == "A1"


def test_one_letter_names_and_the_article(analyzer: Analyzer) -> None:
    # an arm called "A" is not the article of "A ring lies on the board"
    text = (
        "The first arm (A) and the second arm (B) carry grippers. The third arm (C) carries a camera.\n\n"
        "A ring lies on the board. C finds the ring. A moves to the ring. A and B open their grippers."
    )
    doc = analyzer.analyze(text)
    got = [(s.kind, [(a.action, a.agent, a.extra.get("agents")) for a in s.actions]) for s in doc.sentences[2:]]
    assert got == [
        ("descriptive", []),
        ("procedural", [("identify", "third_arm", None)]),
        ("procedural", [("move", "first_arm", None)]),
        ("procedural", [("open", None, ["first_arm", "second_arm"])]),
    ]


def test_names_of_arms_numbered_in_the_order_named(analyzer: Analyzer) -> None:
    # "two gripper arms (L and R) and a camera arm (C)" lost the camera arm (the names had numbered
    # the arms, so the arms were no longer numbered by their kinds), and "two instrument arms, both
    # with graspers" docked an "instrument"
    for text, want in [
        ("The robot has two gripper arms (L and R) and a camera arm (C).", ["L", "R", "C"]),
        # arms the text does not number take the robot's numbers: the camera arm is the third
        ("The robot has a camera arm (C) and two gripper arms (L and R).", ["L", "R", "C"]),
        ("Robot: two instrument arms (L and R), both with graspers, and a camera arm (C).", ["L", "R", "C"]),
    ]:
        doc = analyzer.analyze(text + "\n\nC finds the ring. L grasps it.")
        assert [a.names for a in doc.setup.arms] == [(n,) for n in want], text
        kinds = {a.names[0]: a.instruments for a in doc.setup.arms}
        assert kinds["C"] == C and kinds["L"] == kinds["R"] != C, text
        agents = [a.agent for s in doc.sentences[1:] for a in s.actions]
        assert agents == [next(a.id for a in doc.setup.arms if a.names == (n,)) for n in ("C", "L")], text
    # an ordinal arm named by its instrument keeps its name
    doc = analyzer.analyze(
        "The first gripper arm (G1) and the second gripper arm (G2) are mounted, and the third arm (C) has a "
        "camera.\n\nG1 grasps the ring."
    )
    assert [a.names for a in doc.setup.arms] == [("G1",), ("G2",), ("C",)]
    assert doc.sentences[-1].actions[0].agent == "first_arm"
    doc = analyzer.analyze("The robot has two instrument arms with graspers and a camera arm.")
    assert [a.instruments for a in doc.setup.arms] == [("grasper",), ("grasper",), C]


def test_one_letter_names_end_a_sentence_and_dock_in_the_next(analyzer: Analyzer) -> None:
    # "called L, R and C. L and R hold ..." was one sentence (the "C." an initial), and the docking
    # sentence after it, parsed with "hold" as a noun, docked nothing on the right arms
    text = "The robot has three arms, called L, R and C. L and R hold grippers, and C holds the camera.\n\nC finds the ring."
    doc = analyzer.analyze(text)
    assert [s.kind for s in doc.sentences] == ["setup", "setup", "procedural"]
    assert [(a.names, a.instruments) for a in doc.setup.arms] == [(("L",), G), (("R",), G), (("C",), C)]
    assert doc.sentences[-1].actions[0].agent == "third_arm"


def test_arms_named_by_their_side_or_a_name_in_apposition(analyzer: Analyzer) -> None:
    # "two gripper arms (left and right)" named nothing, so "the left arm goes to it" had no agent;
    # in "two gripper arms (L and R) and a camera arm" the parser joins the camera arm to "R", and
    # the names were lost
    steps = "\n\nIf the ring is close to the left arm, the left arm grasps it; otherwise, R grasps it."
    for setup, names in [
        ("The robot has two gripper arms (left and right) and a camera arm.", ["left arm", "right arm"]),
        ("The robot has two gripper arms, left and right, and a camera arm.", ["left arm", "right arm"]),
        ("The robot has two gripper arms (L and R) and a camera arm.", ["L", "R"]),
    ]:
        doc = analyzer.analyze(setup + steps)
        assert [a.names for a in doc.setup.arms] == [(names[0],), (names[1],), ()], setup
        assert [a.instruments for a in doc.setup.arms] == [G, G, C], setup
        agents = [a.agent for a in doc.sentences[-1].actions]
        assert agents == (["first_arm", None] if names[0] == "left arm" else [None, "second_arm"]), setup
    doc = analyzer.analyze(
        "The robot has three arms (left, right and middle). The left and right arms hold grippers, and the "
        "middle arm holds a camera.\n\nThe middle arm finds the ring. The right arm grasps it."
    )
    assert [(a.names, a.instruments) for a in doc.setup.arms] == [
        (("left arm",), G),
        (("right arm",), G),
        (("middle arm",), C),
    ]
    assert [a.agent for s in doc.sentences[-2:] for a in s.actions] == ["third_arm", "second_arm"]


def test_a_setup_table_docks_each_row(analyzer: Analyzer) -> None:
    # a markdown table was one sentence with no setup: "no setup paragraph found", every arm unknown
    text = (
        "| Arm | Instrument |\n|-----|------------|\n| Arm 1 | Gripper |\n| Arm 2 | Gripper |\n| Arm 3 | Camera |\n\n"
        "If arm 1 is nearer to the ring, arm 1 grasps it."
    )
    doc = analyzer.analyze(text)
    assert [a.instruments for a in doc.setup.arms] == [G, G, C]
    assert [s.kind for s in doc.sentences] == ["setup"] * 4 + ["procedural"]
    # the spans are the text as written, bars and all
    arm = doc.setup.arms[2].span
    assert arm is not None and text[arm.start : arm.end] == "Arm 3"
    assert doc.sentences[-1].actions[0].agent == "first_arm"


def test_arms_introduced_with_their_instruments_after_them(analyzer: Analyzer) -> None:
    # "both fitted with grippers" docked nothing, "left-hand arm" was no side, and "a camera arm"
    # after "a first arm and a second arm" was lost
    for setup, names in [
        ("Our robot has a left-hand arm and a right-hand arm, both fitted with grippers, plus a camera arm.", True),
        ("The robot has a first arm and a second arm, both fitted with grippers, and a camera arm.", False),
    ]:
        doc = analyzer.analyze(setup + "\n\nThe camera arm finds the ring. The right-hand arm grasps it.")
        assert [a.instruments for a in doc.setup.arms] == [G, G, C], setup
        agents = [a.agent for s in doc.sentences[1:] for a in s.actions]
        assert agents == (["third_arm", "second_arm"] if names else ["third_arm", None]), setup
    # the side an arm stands on is closeness to it (it was on(point), on(point, right))
    doc = analyzer.analyze(
        "The robot has a left arm and a right arm with grippers, and a camera arm.\n\n"
        "The left arm moves to the point if the point is on the left; if it is on the right, the right arm moves there."
    )
    assert [ltl.unicode(a.template) for a in doc.sentences[-1].actions] == [
        "move(first_arm, point) ← close_to(point, first_arm)",
        "move(second_arm, point) ← close_to(point, second_arm)",
    ]


def test_manipulators_by_number_word_and_an_instrument_named_with_a_participle(analyzer: Analyzer) -> None:
    # "Manipulators one and two have grasping forceps" was the step grasp(first_arm, forceps) ∧ ...
    # (the participle the verb), so the rest of the setup was a procedure and no arm docked
    # anything; "manipulator one" in the steps named no arm
    doc = analyzer.analyze(
        "Hardware: three manipulators. Manipulators one and two have grasping forceps. Manipulator three has "
        "the laparoscope.\n\nMove manipulator one to the point if it is nearer to manipulator one."
    )
    assert [s.kind for s in doc.sentences] == ["setup", "setup", "setup", "procedural"]
    assert [a.instruments for a in doc.setup.arms] == [("forceps",), ("forceps",), ("laparoscope",)]
    (move,) = doc.sentences[-1].actions
    assert ltl.unicode(move.template) == "move(first_arm, point) ← close_to(point, first_arm)"
    doc = analyzer.analyze("The robot has three arms. PSM1 holds grasping forceps. PSM2 holds grasping forceps.")
    assert [a.instruments for a in doc.setup.arms][:2] == [("forceps",), ("forceps",)]
