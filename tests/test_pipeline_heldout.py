"""A held-out set: sentences written to vary what the constraints allow, not to match our texts.

Active and passive, robot and surgeon as agent, imperatives, WordNet synonyms (attain, seize,
raise, grab, detect), use-verbs (utilize), phrasal verbs (pick up, hand over, go back), pronouns,
typos ("teh", a double space, "Then" without a comma), unknown and ambiguous arms, and the
grammar violations the checker flags (-ing, modal, past), which stay actions with their facts.
"""

from collections.abc import Mapping

import pytest

from core import ltl
from core.pipeline import Analyzer

pytestmark = pytest.mark.model

H1 = "The robot has three arms. The first and second arms are equipped with grippers. A camera is mounted on the third arm.\n\nA ring lies on a grey peg.\n\nGrasp the ring with the first arm. The camera arm detects the blue ring. The first arm attains the ring and seizes it. Then the first arm raises it. The ring is lifted by the second arm. The surgeon utilizes the second arm to pick up the ring. If the ring is not held, the first gripper opens. The second gripper closes; otherwise, the first gripper releases the ring. The surgeon moves the second arm to the home position. Once the ring is on the peg, the second arm goes back to the home position. The fourth arm grasps the ring. The other arm grasps the ring. The surgeon grabs teh ring with the second gripper. Then, the needle is grasped by the first arm and it is moved to the peg. The ring is  placed on the peg by the second arm. The camera is identifying the ring. The first arm should grasp the ring. The first arm grasped the ring. The surgeon extracts the ring from the peg with help of the first arm. If the ring is close to the first arm or the ring is on a peg, the first arm reaches it.\n"

H2 = "The setup has three arms: the first arm holds a needle driver, the second arm carries a needle driver and the third arm has a camera mounted on it.\n\nFirst, the camera locates the needle. Then, the first and second arms open the needle drivers. If the needle is close to the first arm, the first arm grasps it; otherwise, the second arm reaches the needle. Once the needle is held, the surgeon uses the second arm to pull the thread until the knot is tight. The camera selects the next needle and the procedure repeats until all needles are placed. The needle is passed to the second arm. The first needle driver hands the needle over to the second needle driver. The procedure is repeated.\n"

H3 = "The robot has three arms: the first and the second arm hold grippers and the third arm holds a camera.\n\nThe camera selects a grasping point. In case the region of interest is not visible, the surgeon pulls the tissue toward the centre with the gripper. If the region of interest is still hidden, the surgeon releases it. If the peg is far from the first arm, the second arm reaches it. Until the region of interest is visible, the gripper lifts the tissue. The first arm reaches the ring if it is close to it. The surgeon grasps the ring with the first arm and lifts it until the maximum height is reached. Next, the second arm takes the ring. The surgeon then places the ring on the peg with the second gripper. After the ring is placed, the first arm returns to the home position. When the ring is on the peg, the second arm opens its gripper. The first arm holds the ring while the second arm grasps it. The surgeon employs the camera to locate the ring. Repeat the procedure until all rings are on their pegs. The surgeon pulls the thread with the second needle driver.\n"

H4 = "The robot has three arms. The first arm and the second arm are equipped with grippers, and the third arm holds a camera.\n\nThe region of interest is under the flap. Each peg has a colour. There are four rings on the board. The pegs are arranged in two rows. The tissue is soft and attached to the anatomy.\n\nThe surgeon, using the first arm, grasps the ring. With the second arm, the surgeon lifts the tissue. Via the camera, the surgeon identifies the ring. If the ring is close to the first arm the first arm grasps it, otherwise the second arm grasps it. The ring is reached with the first arm if it is close to the first arm; otherwise it is reached with the second arm. In case the needle is not visible, the camera moves. The first arm opens its gripper. The second arm closes the gripper on the ring. Then the first arm transfers the ring to the second arm. The second arm receives the ring. The first gripper hands the needle to the second gripper. Once the ring is extracted, it is moved toward the target peg by the gripper. The camera frames the tissue. The surgeon repeats the steps above until the region of interest is exposed. Lift the tissue with the first arm until the force is maximal. The first arm grasps the ring and the second arm grasps the needle. The first arm and the second arm open the grippers. If the ring is on a grey peg or on the board, the first arm grasps it. If the ring is close to the first arm and it is not held, the first arm reaches it. The process is repeated for each ring. Until all rings are placed, the procedure repeats. The surgeon retracts the tissue with the second gripper. The first arm pulls the needle out of the tissue. The second arm pushes the needle into the tissue. The first arm cuts the thread with the scissors. The camera follows the first arm.\n"

H5 = "The robot has three arms. The first arm and the second arm are equipped with grippers, and the third arm holds a camera.\n\nFour rings are placed on the pegs of a board.\n\nThe surgeon identifies the ring to be moved with the camera. The surgeon takes the ring with the gripper of the first arm. The first arm's gripper lifts the ring. If the ring is nearer to the second arm, the second arm approaches it. If not, the first arm approaches it. Otherwise, the first arm waits. The ring is then passed from the first arm to the second arm. The second arm puts it on the target peg. If the ring is reachable by the first arm, the first arm grasps it. The surgeon makes the second arm release the ring. Once it is on the peg, the ring is released. The second gripper opens and the second arm goes back to the home position. The task is repeated for all the rings until each ring is on the peg of its colour.\n"

H6 = "The robot has three arms. The first arm and the second arm are equipped with grippers, and the third arm holds a camera.\n\nThe board has eight pegs. Each ring fits on a peg. Grey pegs serve as obstacles. The camera provides a view of the board. The rings are red, green, blue and yellow. A ring falls on the board. The flap is connected to the anatomy by ligaments. The region of interest lies beneath the flap. The tissue is held in place at the attachment points. Four grey pegs surround the coloured pegs.\n\nThe camera identifies a ring.\n"

H7 = "The robot has three arms. The first arm and the second arm are equipped with grippers, and the third arm holds a camera.\n\nA flap of fat covers the region of interest.\n\nSelect a grasping point with the camera. If the grasping point is close to the first arm, reach it with the first arm; otherwise, reach it with the second arm. Grasp the tissue. Lift the tissue until the maximum force is reached or the region of interest is visible. If the region of interest is not visible, move the tissue towards the center of the flap. Release the tissue if the region of interest is still hidden. Repeat until the region of interest is visible.\n"

H8 = "The robot has three arms. The first and second arms are equipped with needle drivers. The third arm is equipped with a camera.\n\nThe camera locates the needle and the thread. The first arm reaches the needle. It then grasps it. The second arm takes the thread and pulls it. They are released by the arms once the knot is tight. The needle is grasped by the first arm; then it is moved to the second arm. If it is held by the second arm, the first arm opens its needle driver. The surgeon locates them with the camera.\n"

H9 = "The robot has three arms. The first arm and the second arm are equipped with grippers, and the third arm holds a camera.\n\nIf the ring is close to the first arm, then the first arm grasps it. Then, if the ring is on a peg, the gripper extracts it. The first arm grasps the ring and then lifts it. The gripper keeps lifting the tissue. The surgeon continues to move the tissue with the second arm.\n"

H10 = "The robot has three arms. The fisrt arm and the secodn arm are equipped with grippers, and the thrid arm holds a camrea.\n\nTeh fisrt arm grasps teh ring. The secodn gripepr releases the ring. Then teh camrea locates the peg.  The  second arm\tgrasps it.\n"

H11 = "The robot has three arms. The first arm and the second arm are equipped with grippers, and the third arm holds a camera.\n\nThe first arm grasps the ring or the second arm grasps it. Steps two to four are repeated until all rings are placed. The first arm moves toward the ring. Afterwards, the second arm places the ring onto its peg. Finally, the camera identifies the ring. The first arm goes to the ring and picks it up.\n"

H12 = "The robot has three arms. The first arm and the second arm are equipped with grippers, and the third arm holds a camera.\n\nThe camera chooses a grasping point that is far from the attachment points. The arm closest to the point reaches it. The gripper raises the flap until it reaches the maximum height. The gripper pulls the flap until the region of interest becomes visible. The gripper lifts the flap until the region of interest can be seen. If the ring gets close to the first arm, the first arm grasps it.\n"

H13 = "The robot has three arms. The first arm and the second arm are equipped with grippers, and the third arm holds a camera.\n\nFour rings are placed on a base. The rings are placed on the board. The camera identifies the ring. If the ring is close to the first arm, it is reached by the first arm; otherwise, it is reached by the second arm. The ring is then grasped and lifted by the gripper. In case the target peg is far from the gripper, the ring is handed over to the other gripper. The ring is placed on its peg and released. Then the arm returns home. The whole procedure is repeated for every ring.\n"

# the setup most held-out tests below start from
THREE_ARMS = (
    "The robot has three arms. The first arm and the second arm are equipped with grippers, "
    "and the third arm holds a camera.\n\n"
)


def assert_templates(analyzer: Analyzer, cases: Mapping[str, str | list[str]], setup: str = THREE_ARMS) -> None:
    """Each sentence, after the setup (the three-arm one by default), gives exactly these templates
    (one, or a list)."""
    for sentence, want in cases.items():
        doc = analyzer.analyze(setup + sentence)
        got = [ltl.unicode(a.template) for a in doc.sentences[-1].actions]
        assert got == ([want] if isinstance(want, str) else want), sentence


EXPECTED = {
    "H13": [
        ("setup", []),
        ("setup", []),
        ("descriptive", []),
        ("descriptive", []),
        ("procedural", [("identify", "third_arm", "ring", (), "identify(third_arm, ring)")]),
        (
            "procedural",
            [
                ("reach", "first_arm", "ring", ("implies",), "reach(first_arm, ring) ← close_to(ring, first_arm)"),
                (
                    "reach",
                    "second_arm",
                    "ring",
                    ("implies", "not"),
                    "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
                ),
            ],
        ),
        (
            "procedural",
            [
                ("grasp", None, "ring", ("next",), "○ grasp(Agent, ring)"),
                ("lift", None, "ring", ("next",), "○ lift(Agent, ring)"),
            ],
        ),
        (
            "procedural",
            [("transfer", None, "ring", ("implies", "not"), "transfer(Agent, ring) ← ¬close_to(peg, Agent)")],
        ),
        (
            "procedural",
            [("place", None, "ring", (), "place(Agent, ring)"), ("release", None, "ring", (), "release(Agent, ring)")],
        ),
        ("procedural", [("move", None, "home", ("next",), "○ move(Agent, home)")]),
        ("procedural", [("repeat", None, "procedure", ("until",), "repeat(procedure) U goal")]),
    ],
    "H12": [
        ("setup", []),
        ("setup", []),
        ("procedural", [("select", "third_arm", "point", (), "select(third_arm, point)")]),
        ("procedural", [("reach", None, "point", (), "reach(Agent, point)")]),
        ("procedural", [("lift", None, "flap", ("until",), "lift(Agent, flap) U reached(max_height)")]),
        ("procedural", [("pull", None, "flap", ("until",), "pull(Agent, flap) U visible(roi)")]),
        ("procedural", [("lift", None, "flap", ("until",), "lift(Agent, flap) U visible(roi)")]),
        (
            "procedural",
            [("grasp", "first_arm", "ring", ("implies",), "grasp(first_arm, ring) ← close_to(ring, first_arm)")],
        ),
    ],
    "H11": [
        ("setup", []),
        ("setup", []),
        (
            "procedural",
            [
                ("grasp", "first_arm", "ring", (), "grasp(first_arm, ring)"),
                ("grasp", "second_arm", "ring", (), "grasp(second_arm, ring)"),
            ],
        ),
        ("procedural", [("repeat", None, "procedure", ("until",), "repeat(procedure) U placed(ring)")]),
        ("procedural", [("move", "first_arm", "ring", (), "move(first_arm, ring)")]),
        ("procedural", [("place", "second_arm", "ring", ("next",), "○ place(second_arm, ring)")]),
        ("procedural", [("identify", "third_arm", "ring", ("next",), "○ identify(third_arm, ring)")]),
        (
            "procedural",
            [
                ("move", "first_arm", "ring", (), "move(first_arm, ring)"),
                ("grasp", "first_arm", "ring", (), "grasp(first_arm, ring)"),
            ],
        ),
    ],
    "H10": [
        ("setup", []),
        ("setup", []),
        ("procedural", [("grasp", "first_arm", "ring", (), "grasp(first_arm, ring)")]),
        ("procedural", [("release", "second_arm", "ring", (), "release(second_arm, ring)")]),
        ("procedural", [("identify", "third_arm", "peg", ("next",), "○ identify(third_arm, peg)")]),
        ("procedural", [("grasp", "second_arm", "peg", (), "grasp(second_arm, peg)")]),
    ],
    "H9": [
        ("setup", []),
        ("setup", []),
        (
            "procedural",
            [("grasp", "first_arm", "ring", ("implies",), "grasp(first_arm, ring) ← close_to(ring, first_arm)")],
        ),
        ("procedural", [("extract", None, "ring", ("next", "implies"), "○ (extract(Agent, ring) ← on(ring, peg))")]),
        (
            "procedural",
            [
                ("grasp", "first_arm", "ring", (), "grasp(first_arm, ring)"),
                ("lift", "first_arm", "ring", ("next",), "○ lift(first_arm, ring)"),
            ],
        ),
        ("procedural", [("lift", None, "tissue", (), "lift(Agent, tissue)")]),
        ("procedural", [("move", "second_arm", "tissue", (), "move(second_arm, tissue)")]),
    ],
    "H8": [
        ("setup", []),
        ("setup", []),
        ("setup", []),
        (
            "procedural",
            [
                (
                    "identify",
                    "third_arm",
                    "needle",
                    ("and",),
                    "identify(third_arm, needle) ∧ identify(third_arm, thread)",
                )
            ],
        ),
        ("procedural", [("reach", "first_arm", "needle", (), "reach(first_arm, needle)")]),
        ("procedural", [("grasp", "first_arm", "needle", ("next",), "○ grasp(first_arm, needle)")]),
        (
            "procedural",
            [
                ("grasp", "second_arm", "thread", (), "grasp(second_arm, thread)"),
                ("pull", "second_arm", "thread", (), "pull(second_arm, thread)"),
            ],
        ),
        ("procedural", [("release", None, "needle", ("next",), "○ release(Agent, needle)")]),
        (
            "procedural",
            [
                ("grasp", "first_arm", "needle", (), "grasp(first_arm, needle)"),
                ("move", None, "needle", ("next",), "○ move(Agent, needle)"),
            ],
        ),
        (
            "procedural",
            [
                (
                    "open",
                    "first_arm",
                    "needle_driver",
                    ("implies",),
                    "open(first_arm, needle_driver) ← held(needle, second_arm)",
                )
            ],
        ),
        ("procedural", [("identify", "third_arm", "needle", (), "identify(third_arm, needle)")]),
    ],
    "H7": [
        ("setup", []),
        ("setup", []),
        ("descriptive", []),
        ("procedural", [("select", "third_arm", "point", (), "select(third_arm, point)")]),
        (
            "procedural",
            [
                ("reach", "first_arm", "point", ("implies",), "reach(first_arm, point) ← close_to(point, first_arm)"),
                (
                    "reach",
                    "second_arm",
                    "point",
                    ("implies", "not"),
                    "reach(second_arm, point) ← ¬close_to(point, first_arm)",
                ),
            ],
        ),
        ("procedural", [("grasp", None, "tissue", (), "grasp(Agent, tissue)")]),
        (
            "procedural",
            [("lift", None, "tissue", ("until", "or"), "lift(Agent, tissue) U (reached(max_force) ∨ visible(roi))")],
        ),
        ("procedural", [("move", None, "tissue", ("implies", "not"), "move(Agent, tissue) ← ¬visible(roi)")]),
        ("procedural", [("release", None, "tissue", ("implies", "not"), "release(Agent, tissue) ← ¬visible(roi)")]),
        ("procedural", [("repeat", None, "procedure", ("until",), "repeat(procedure) U visible(roi)")]),
    ],
    "H6": [
        ("setup", []),
        ("setup", []),
        ("descriptive", []),
        ("descriptive", []),
        ("descriptive", []),
        ("descriptive", []),
        ("descriptive", []),
        ("descriptive", []),
        ("descriptive", []),
        ("descriptive", []),
        ("descriptive", []),
        ("descriptive", []),
        ("procedural", [("identify", "third_arm", "ring", (), "identify(third_arm, ring)")]),
    ],
    "H5": [
        ("setup", []),
        ("setup", []),
        ("descriptive", []),
        ("procedural", [("identify", "third_arm", "ring", (), "identify(third_arm, ring)")]),
        ("procedural", [("grasp", "first_arm", "ring", (), "grasp(first_arm, ring)")]),
        ("procedural", [("lift", "first_arm", "ring", (), "lift(first_arm, ring)")]),
        (
            "procedural",
            [("reach", "second_arm", "ring", ("implies",), "reach(second_arm, ring) ← close_to(ring, second_arm)")],
        ),
        (
            "procedural",
            [
                (
                    "reach",
                    "first_arm",
                    "ring",
                    ("implies", "not"),
                    "reach(first_arm, ring) ← ¬close_to(ring, second_arm)",
                )
            ],
        ),
        (
            "procedural",
            [("wait", "first_arm", None, ("implies", "not"), "wait(first_arm) ← ¬close_to(ring, second_arm)")],
        ),
        ("procedural", [("transfer", "first_arm", "ring", ("next",), "○ transfer(first_arm, ring)")]),
        ("procedural", [("place", "second_arm", "ring", (), "place(second_arm, ring)")]),
        (
            "procedural",
            [("grasp", "first_arm", "ring", ("implies",), "grasp(first_arm, ring) ← close_to(ring, first_arm)")],
        ),
        ("procedural", [("release", "second_arm", "ring", (), "release(second_arm, ring)")]),
        ("procedural", [("release", None, "ring", ("next",), "○ release(Agent, ring)")]),
        (
            "procedural",
            [
                ("open", "second_arm", "gripper", (), "open(second_arm, gripper)"),
                ("move", "second_arm", "home", (), "move(second_arm, home)"),
            ],
        ),
        ("procedural", [("repeat", None, "procedure", ("until",), "repeat(procedure) U placed(ring)")]),
    ],
    "H3": [
        ("setup", []),
        ("procedural", [("select", "third_arm", "point", (), "select(third_arm, point)")]),
        ("procedural", [("pull", None, "tissue", ("implies", "not"), "pull(Agent, tissue) ← ¬visible(roi)")]),
        ("procedural", [("release", None, "tissue", ("implies", "not"), "release(Agent, tissue) ← ¬visible(roi)")]),
        (
            "procedural",
            [("reach", "second_arm", "peg", ("implies", "not"), "reach(second_arm, peg) ← ¬close_to(peg, first_arm)")],
        ),
        ("procedural", [("lift", None, "tissue", ("until",), "lift(Agent, tissue) U visible(roi)")]),
        (
            "procedural",
            [("reach", "first_arm", "ring", ("implies",), "reach(first_arm, ring) ← close_to(ring, first_arm)")],
        ),
        (
            "procedural",
            [
                ("grasp", "first_arm", "ring", (), "grasp(first_arm, ring)"),
                ("lift", "first_arm", "ring", ("until",), "lift(first_arm, ring) U reached(max_height)"),
            ],
        ),
        ("procedural", [("grasp", "second_arm", "ring", ("next",), "○ grasp(second_arm, ring)")]),
        ("procedural", [("place", "second_arm", "ring", ("next",), "○ place(second_arm, ring)")]),
        (
            "procedural",
            [("move", "first_arm", "home", ("next", "implies"), "○ (move(first_arm, home) ← placed(ring))")],
        ),
        ("procedural", [("open", "second_arm", "gripper", ("implies",), "open(second_arm, gripper) ← on(ring, peg)")]),
        (
            "procedural",
            [("grasp", "first_arm", "ring", ("until", "not"), "grasp(first_arm, ring) U ¬grasp(second_arm, ring)")],
        ),
        ("procedural", [("identify", "third_arm", "ring", (), "identify(third_arm, ring)")]),
        ("procedural", [("repeat", None, "procedure", ("until",), "repeat(procedure) U on(ring, peg)")]),
        ("procedural", [("pull", None, "thread", (), "pull(Agent, thread)")]),
    ],
    "H4": [
        ("setup", []),
        ("setup", []),
        ("descriptive", []),
        ("descriptive", []),
        ("descriptive", []),
        ("descriptive", []),
        ("descriptive", []),
        ("procedural", [("grasp", "first_arm", "ring", (), "grasp(first_arm, ring)")]),
        ("procedural", [("lift", "second_arm", "tissue", (), "lift(second_arm, tissue)")]),
        ("procedural", [("identify", "third_arm", "ring", (), "identify(third_arm, ring)")]),
        (
            "procedural",
            [
                ("grasp", "first_arm", "ring", ("implies",), "grasp(first_arm, ring) ← close_to(ring, first_arm)"),
                (
                    "grasp",
                    "second_arm",
                    "ring",
                    ("implies", "not"),
                    "grasp(second_arm, ring) ← ¬close_to(ring, first_arm)",
                ),
            ],
        ),
        (
            "procedural",
            [
                ("reach", "first_arm", "ring", ("implies",), "reach(first_arm, ring) ← close_to(ring, first_arm)"),
                (
                    "reach",
                    "second_arm",
                    "ring",
                    ("implies", "not"),
                    "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
                ),
            ],
        ),
        ("procedural", [("move", "third_arm", None, ("implies", "not"), "move(third_arm) ← ¬visible(needle)")]),
        ("procedural", [("open", "first_arm", "gripper", (), "open(first_arm, gripper)")]),
        # closing the gripper on the ring grasps it (it was close(second_arm, gripper), which no planner knows)
        ("procedural", [("grasp", "second_arm", "ring", (), "grasp(second_arm, ring)")]),
        ("procedural", [("transfer", "first_arm", "ring", ("next",), "○ transfer(first_arm, ring)")]),
        # receiving is grasping (a verb no planner knew); from an arm, it is that arm's transfer
        ("procedural", [("grasp", "second_arm", "ring", (), "grasp(second_arm, ring)")]),
        ("procedural", [("transfer", "first_arm", "needle", (), "transfer(first_arm, needle)")]),
        ("procedural", [("move", None, "ring", ("next",), "○ move(Agent, ring)")]),
        ("procedural", [("identify", "third_arm", "tissue", (), "identify(third_arm, tissue)")]),
        ("procedural", [("repeat", None, "procedure", ("until",), "repeat(procedure) U visible(roi)")]),
        ("procedural", [("lift", "first_arm", "tissue", ("until",), "lift(first_arm, tissue) U reached(max_force)")]),
        (
            "procedural",
            [
                ("grasp", "first_arm", "ring", (), "grasp(first_arm, ring)"),
                ("grasp", "second_arm", "needle", (), "grasp(second_arm, needle)"),
            ],
        ),
        # coordinated arms: each of them acts
        ("procedural", [("open", None, "gripper", ("and",), "open(first_arm, gripper) ∧ open(second_arm, gripper)")]),
        (
            "procedural",
            [
                (
                    "grasp",
                    "first_arm",
                    "ring",
                    ("implies", "or"),
                    "grasp(first_arm, ring) ← on(ring, peg) ∨ on(ring, board)",
                )
            ],
        ),
        (
            "procedural",
            [
                (
                    "reach",
                    "first_arm",
                    "ring",
                    ("implies", "and", "not"),
                    "reach(first_arm, ring) ← close_to(ring, first_arm) ∧ ¬held(ring)",
                )
            ],
        ),
        ("procedural", [("repeat", None, "procedure", ("until",), "repeat(procedure) U goal")]),
        ("procedural", [("repeat", None, "procedure", ("until",), "repeat(procedure) U placed(ring)")]),
        ("procedural", [("retract", "second_arm", "tissue", (), "retract(second_arm, tissue)")]),
        ("procedural", [("pull", "first_arm", "needle", (), "pull(first_arm, needle)")]),
        ("procedural", [("push", "second_arm", "needle", (), "push(second_arm, needle)")]),
        ("procedural", [("cut", "first_arm", "thread", (), "cut(first_arm, thread)")]),
        ("procedural", [("identify", "third_arm", "first_arm", (), "identify(third_arm, first_arm)")]),
    ],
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
        (
            "procedural",
            [("open", "first_arm", "gripper", ("implies", "not"), "open(first_arm, gripper) ← ¬held(ring)")],
        ),
        (
            "procedural",
            [
                ("close", "second_arm", "gripper", (), "close(second_arm, gripper)"),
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
                ("move", None, "peg", ("next",), "○ move(Agent, peg)"),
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
        (
            "procedural",
            [
                (
                    "open",
                    None,
                    "needle_driver",
                    ("next", "and"),
                    "○ (open(first_arm, needle_driver) ∧ open(second_arm, needle_driver))",
                )
            ],
        ),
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


@pytest.mark.parametrize("name", ["H1", "H2", "H3", "H4", "H5", "H6", "H7", "H8", "H9", "H10", "H11", "H12", "H13"])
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


def test_coordinated_arms_each_do_the_action(analyzer: Analyzer) -> None:
    from core.planning import compile_templates

    text = (
        "The robot has three arms. The first arm and the second arm are equipped with grippers, "
        "and the third arm holds a camera.\n\nThe first and second arms open their grippers. "
        "Then, the first arm and the second arm move to the home position. The first and fourth arms grasp the ring."
    )
    doc = analyzer.analyze(text)
    opens, moves, bad = (s.actions[0] for s in doc.sentences[-3:])
    assert opens.agent is None and opens.extra["agents"] == ["first_arm", "second_arm"]
    assert "ambiguous_agent" not in opens.extra
    assert ltl.unicode(moves.template) == "○ (move(first_arm, home) ∧ move(second_arm, home))"
    # an arm the setup does not have is not silently dropped from the team
    assert "agents" not in bad.extra and ltl.unicode(bad.template) == "grasp(Agent, ring)"
    flow = compile_templates(doc, "peg").flow
    assert [(f.action, f.agent, f.sentence) for f in flow[:4]] == [
        ("open", "first_arm", 2),
        ("open", "second_arm", 2),
        ("move", "first_arm", 3),
        ("move", "second_arm", 3),
    ]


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


def test_cached_results_follow_an_edit_of_the_antecedent(analyzer: Analyzer) -> None:
    setup = "The robot has two arms. The first arm and the second arm hold grippers.\n\n"
    before = analyzer.analyze(setup + "The first arm reaches the ring. Then, the second arm grasps it.")
    after = analyzer.analyze(setup + "The first arm reaches the needle. Then, the second arm grasps it.")
    again = analyzer.analyze(setup + "The first arm reaches the ring. Then, the second arm grasps it.")
    assert before.sentences[-1].actions[0].object == "ring"
    assert after.sentences[-1].actions[0].object == "needle"
    assert again == before


def test_word_soup_never_breaks_offsets_or_the_analysis(analyzer: Analyzer) -> None:
    import random

    words = (H1 + " if otherwise ; , it them until then once in case not e.g. 1.5 ( ) … “ ”").split()
    rng = random.Random(11)
    for _ in range(60):
        text = " ".join(rng.choice(words) for _ in range(rng.randint(1, 30)))
        doc = analyzer.analyze(text)
        for s in doc.sentences:
            assert text[s.start : s.end] == s.text
            assert not analyzer.sentence_analysis(s.text).extra.get("error"), s.text
            for a in s.actions:
                assert text[a.verb_span.start : a.verb_span.end] == a.verb_span.text
                assert all(text[r.start : r.end] == r.text for r in a.roles.values())


# -- round 2: general problems a second held-out set found ----------------------------------------

SETUP2 = "The robot has three arms. The first and the second arm carry graspers, and the third arm holds a camera.\n\n"


def _acts(analyzer: Analyzer, body: str) -> list[list[tuple[str, str, str | None, str | None]]]:
    doc = analyzer.analyze(SETUP2 + body)
    return [[(a.verb, a.action, a.agent, a.object) for a in s.actions] for s in doc.sentences if s.paragraph > 0]


def test_phrasal_verbs_also_under_a_use_verb(analyzer: Analyzer) -> None:
    got = _acts(
        analyzer,
        "The surgeon exploits the second arm to pick up the suture. The first arm sets down the ring. "
        "The second grasper lets go of the suture. The surgeon employs the first arm to pull out the peg. "
        "The second arm lifts up the flap.",
    )
    assert got == [
        [("pick up", "grasp", "second_arm", "suture")],
        [("set down", "place", "first_arm", "ring")],
        [("let go", "release", "second_arm", "suture")],
        [("pull out", "extract", "first_arm", "peg")],
        [("lift up", "lift", "second_arm", "flap")],
    ]


def test_drop_releases_and_an_unknown_verb_stays_itself(analyzer: Analyzer) -> None:
    got = _acts(analyzer, "The second arm drops the needle. The surgeon uses the first arm to tighten the knot.")
    assert got == [[("drop", "release", "second_arm", "needle")], [("tighten", "tighten", "first_arm", "knot")]]


def test_an_adjective_condition_is_its_own_atom_not_an_antonym(analyzer: Analyzer) -> None:
    doc = analyzer.analyze(
        SETUP2 + "In case the suture is loose, the second arm tugs the suture. Otherwise, the second arm cuts it."
    )
    templates = [ltl.unicode(t) for s in doc.sentences for t in s.templates]
    assert templates == [
        "pull(second_arm, suture) ← loose(suture)",
        "cut(second_arm, suture) ← ¬loose(suture)",
    ]


def test_a_pronoun_agent_after_an_ambiguous_alias_stays_unresolved(analyzer: Analyzer) -> None:
    got = _acts(
        analyzer,
        "The first arm approaches the flap. The grasper clutches the flap. Then, it raises the flap. "
        "The second arm grasps the ring. Then, it lifts the ring.",
    )
    assert [a[0][2] for a in got] == ["first_arm", None, None, "second_arm", "second_arm"]


def test_generic_sentences_about_an_activity_are_descriptive(analyzer: Analyzer) -> None:
    doc = analyzer.analyze(
        SETUP2
        + "Retraction uncovers the region of interest. Knotting secures the suture. "
        + "The dissection separates the layers.\n\nThe first arm retracts the flap. The procedure is repeated."
    )
    kinds = [(s.kind, len(s.actions)) for s in doc.sentences if s.paragraph > 0]
    assert kinds == [("descriptive", 0), ("descriptive", 0), ("descriptive", 0), ("procedural", 1), ("procedural", 1)]


def test_setup_survives_a_procedure_sentence_typed_before_it(analyzer: Analyzer) -> None:
    text = (
        "Once the needle is released, the second arm takes it. The system is composed of three arms. "
        "The first arm and the second arm carry needle drivers, and the third arm holds a camera.\n\n"
        "The camera locates the needle. The robot has three arms."
    )
    doc = analyzer.analyze(text)
    assert [(a.id, a.instruments) for a in doc.setup.arms] == [
        ("first_arm", ("needle driver",)),
        ("second_arm", ("needle driver",)),
        ("third_arm", ("camera",)),
    ]
    assert [s.kind for s in doc.sentences] == ["procedural", "setup", "setup", "procedural", "descriptive"]
    assert doc.sentences[-1].actions == ()


def test_a_huge_sentence_is_analysed_in_seconds_and_says_it_was_capped(analyzer: Analyzer) -> None:
    import time

    body = "The first arm grasps the ring " + " and the second arm lifts the tissue" * 1500 + ".\n"
    t0 = time.perf_counter()
    doc = analyzer.analyze(SETUP2 + body)
    assert time.perf_counter() - t0 < 30  # was minutes (a quadratic scan per verb)
    last = doc.sentences[-1]
    assert last.actions and last.actions[0].agent == "first_arm"
    assert last.extra.get("truncated_at_token")


def test_an_edit_early_in_the_text_moves_the_cached_later_sentences_exactly(analyzer: Analyzer) -> None:
    text = H4
    analyzer.analyze(text)
    cut = text.index("grasps the ring")
    for edited in (text[:cut] + "xx " + text[cut:], text[:cut] + text[cut + 2 :]):
        warm = analyzer.analyze(edited)
        cold = Analyzer().analyze(edited)
        assert [s.to_json() for s in warm.sentences] == [s.to_json() for s in cold.sentences]
        for s in warm.sentences:
            for a in s.actions:
                for sp in (a.verb_span, *a.roles.values()):
                    assert edited[sp.start : sp.end] == sp.text


def test_prepositional_phrasal_verbs_and_in_order_to(analyzer: Analyzer) -> None:
    got = _acts(
        analyzer,
        "The surgeon utilizes the camera to search for the needle. "
        "The surgeon employs the first arm in order to set down the needle. "
        "The second arm moves in order to reach the ring.",
    )
    assert got == [
        [("search for", "identify", "third_arm", "needle")],
        [("set down", "place", "first_arm", "needle")],
        [("move", "move", "second_arm", None)],
    ]


def test_let_go_in_its_other_word_orders_and_look_at(analyzer: Analyzer) -> None:
    got = _acts(
        analyzer,
        "The second arm lets the needle go. The first arm grasps the suture. Then, the first arm lets go. "
        "The camera looks at the needle.",
    )
    assert got == [
        [("let go", "release", "second_arm", "needle")],
        [("grasp", "grasp", "first_arm", "suture")],
        [("let go", "release", "first_arm", None)],
        [("look at", "identify", "third_arm", "needle")],
    ]


def test_a_bare_predicate_noun_is_its_own_condition_atom(analyzer: Analyzer) -> None:
    doc = analyzer.analyze(SETUP2 + "If the suture is slack, the first arm pulls it. Otherwise, the first arm cuts it.")
    assert [ltl.unicode(t) for s in doc.sentences for t in s.templates] == [
        "pull(first_arm, suture) ← slack(suture)",
        "cut(first_arm, suture) ← ¬slack(suture)",
    ]


def test_a_light_verb_with_an_activity_noun_is_that_action(analyzer: Analyzer) -> None:
    got = _acts(
        analyzer,
        "The second arm performs the retraction of the flap. "
        "The extraction of the needle is carried out by the first arm.",
    )
    assert got == [[("perform", "retract", "second_arm", "flap")], [("carry out", "extract", "first_arm", "needle")]]


def test_a_list_of_three_actions_shares_its_subject(analyzer: Analyzer) -> None:
    # the parser hangs "grasps" under "lifts" (ccomp before a comma): the list still has one agent
    setup = "The robot has two arms. The first arm and the second arm are equipped with grippers.\n\n"
    doc = analyzer.analyze(
        setup + "The first arm grasps the ring, lifts it and places it on the peg. "
        "The first arm grasps the ring, and the second arm lifts it and places it on the peg."
    )
    three, two_agents = doc.sentences[-2:]
    then = analyzer.analyze(setup + "The first arm reaches the ring, then grasps it.").sentences[-1]
    assert [ltl.unicode(a.template) for a in then.actions] == ["reach(first_arm, ring)", "○ grasp(first_arm, ring)"]
    assert [(a.action, a.agent) for a in three.actions] == [
        ("grasp", "first_arm"),
        ("lift", "first_arm"),
        ("place", "first_arm"),
    ]
    # a verb with its own subject stays the subject of the verbs joined to it
    assert [(a.action, a.agent) for a in two_agents.actions] == [
        ("grasp", "first_arm"),
        ("lift", "second_arm"),
        ("place", "second_arm"),
    ]


def test_arms_joined_by_or_are_one_of_them_not_both(analyzer: Analyzer) -> None:
    sentences = [
        "Either the first arm or the second arm grasps the ring.",
        "The first or second arm grasps the ring.",
        "The ring is grasped by the first arm or the second arm.",
    ]
    doc = analyzer.analyze(THREE_ARMS + " ".join(sentences))
    for s in doc.sentences[-3:]:
        (a,) = s.actions
        assert (a.agent, ltl.unicode(a.template)) == (None, "grasp(Agent, ring)"), s.text
        assert "agents" not in a.extra  # no team: the two arms do not both grasp it


def test_a_condition_that_leaves_out_its_subject_and_verb_keeps_both_parts(analyzer: Analyzer) -> None:
    cases = {
        "If the ring is close to the first arm and not on a peg, the first arm grasps it.": (
            "grasp(first_arm, ring) ← close_to(ring, first_arm) ∧ ¬on(ring, peg)"
        ),
        "If the ring is neither close to the first arm nor on a peg, the second arm grasps it.": (
            "grasp(second_arm, ring) ← ¬close_to(ring, first_arm) ∧ ¬on(ring, peg)"
        ),
        "If the ring is on the peg and not grasped, the first arm grasps it.": (
            "grasp(first_arm, ring) ← on(ring, peg) ∧ ¬held(ring)"
        ),
        "If the ring is close to the first arm or to the second arm, the camera identifies it.": (
            "identify(third_arm, ring) ← close_to(ring, first_arm) ∨ close_to(ring, second_arm)"
        ),
        # the negation of a predicate shared by two places covers both: ¬(A ∨ B) = ¬A ∧ ¬B
        "If the ring is not on a peg or on the board, the camera moves.": (
            "move(third_arm) ← ¬on(ring, peg) ∧ ¬on(ring, board)"
        ),
        "If the ring is not close to the first arm or to the second arm, the camera moves.": (
            "move(third_arm) ← ¬close_to(ring, first_arm) ∧ ¬close_to(ring, second_arm)"
        ),
        # an object joined to another is no second condition
        "If the ring is on a grey peg or on the board, the first arm grasps it.": (
            "grasp(first_arm, ring) ← on(ring, peg) ∨ on(ring, board)"
        ),
    }
    assert_templates(analyzer, cases)


def test_a_negated_docking_clause_docks_nothing(analyzer: Analyzer) -> None:
    doc = analyzer.analyze(
        "The robot has three arms. The first arm holds a gripper, the second arm is not equipped with a "
        "gripper, and a camera is mounted on the third arm.\n\nThe gripper grasps the ring."
    )
    assert {a.id: a.instruments for a in doc.setup.arms} == {
        "first_arm": ("gripper",),
        "second_arm": (),
        "third_arm": ("camera",),
    }
    assert doc.sentences[-1].actions[0].agent == "first_arm"  # the one gripper there is


def test_an_otherwise_pronoun_mirrors_the_if_branch(analyzer: Analyzer) -> None:
    text = (
        "In case the point is close to the first arm, the first arm reaches the point and grasps the fat; "
        "otherwise, the second arm reaches it and grasps the fat. The gripper lifts it."
    )
    doc = analyzer.analyze(THREE_ARMS + text)
    branches, after = doc.sentences[-2:]
    assert [(a.action, a.agent, a.object) for a in branches.actions] == [
        ("reach", "first_arm", "point"),
        ("grasp", "first_arm", "fat"),
        ("reach", "second_arm", "point"),  # the point it reached in the if-branch, not the nearer fat
        ("grasp", "second_arm", "fat"),
    ]
    assert after.actions[0].object == "fat"  # outside an otherwise, the nearest phrase as before


def test_a_verb_read_as_a_plural_noun_before_a_joined_verb_is_an_action(analyzer: Analyzer) -> None:
    # the tagger reads "the camera moves and identifies ..." as a noun phrase "camera moves"
    doc = analyzer.analyze(
        THREE_ARMS + "If the ring is visible, the camera identifies it. Otherwise, the camera moves and identifies it."
    )
    first, otherwise = doc.sentences[-2:]
    assert [(a.action, a.agent, a.object) for a in first.actions] == [("identify", "third_arm", "ring")]
    assert [(a.action, a.agent) for a in otherwise.actions] == [("move", "third_arm"), ("identify", "third_arm")]
    assert otherwise.actions[1].object == "ring"
    # the camera moves itself: a move takes no object shared from the joined verb (was move(…, ring))
    assert otherwise.actions[0].object is None
    doc = analyzer.analyze(THREE_ARMS + "The first arm moves and grasps the ring. The first arm opens and closes it.")
    moves, opens = doc.sentences[-2:]
    assert [ltl.unicode(a.template) for a in moves.actions] == ["move(first_arm)", "grasp(first_arm, ring)"]
    assert [a.object for a in opens.actions] == ["ring", "ring"]  # any other verb shares it


def test_plural_or_quantified_instruments_are_every_arm_that_carries_one(analyzer: Analyzer) -> None:
    doc = analyzer.analyze(THREE_ARMS + "The grippers open. Each gripper closes. The gripper opens.")
    every, each, one = doc.sentences[-3:]
    assert ltl.unicode(every.actions[0].template) == "open(first_arm, gripper) ∧ open(second_arm, gripper)"
    assert ltl.unicode(each.actions[0].template) == "close(first_arm, gripper) ∧ close(second_arm, gripper)"
    assert ltl.unicode(one.actions[0].template) == "open(Agent, gripper)"  # one of them, unresolved
    two = analyzer.analyze("The robot has two arms with grippers.\n\nBoth arms open the grippers.")
    assert two.sentences[-1].actions[0].extra.get("agents") == ["first_arm", "second_arm"]


def test_a_pronoun_subject_after_a_condition_about_an_arm_is_that_arm(analyzer: Analyzer) -> None:
    doc = analyzer.analyze(
        THREE_ARMS + "The second arm opens its gripper. If the first arm holds the ring, it places it on the peg."
    )
    (place,) = doc.sentences[-1].actions
    assert (place.action, place.agent, place.object) == ("place", "first_arm", "ring")  # not the second arm


def test_joined_objects_are_each_named(analyzer: Analyzer) -> None:
    doc = analyzer.analyze(
        THREE_ARMS + "The first arm grasps the ring or the needle. The camera identifies a ring and its target peg."
    )
    either, both = doc.sentences[-2:]
    assert ltl.unicode(either.actions[0].template) == "grasp(first_arm, ring) ∨ grasp(first_arm, needle)"
    assert ltl.unicode(both.actions[0].template) == "identify(third_arm, ring) ∧ identify(third_arm, peg)"
    assert both.actions[0].object == "ring" and both.actions[0].extra["objects"] == ["ring", "peg"]


def test_a_condition_about_joined_nouns_names_each_of_them(analyzer: Analyzer) -> None:
    # each of these kept one noun (or turned two arms into `Agent`) without a word
    cases = {
        "If the ring is close to the first arm and the second arm, the camera moves.": (
            "move(third_arm) ← close_to(ring, first_arm) ∧ close_to(ring, second_arm)"
        ),
        "If the ring is close to the first or the second arm, the camera moves.": (
            "move(third_arm) ← close_to(ring, first_arm) ∨ close_to(ring, second_arm)"
        ),
        "If the ring is held by the first and the second arm, the camera moves.": (
            "move(third_arm) ← held(ring, first_arm) ∧ held(ring, second_arm)"
        ),
        "If the first and second arms are open, the camera moves.": "move(third_arm) ← open(first_arm) ∧ open(second_arm)",
        "If the ring and the needle are on the peg, the camera moves.": "move(third_arm) ← on(ring, peg) ∧ on(needle, peg)",
        "If the ring is on the peg or the board, the camera moves.": "move(third_arm) ← on(ring, peg) ∨ on(ring, board)",
        "The first arm lifts the tissue until the kidney and the ROI are visible.": (
            "lift(first_arm, tissue) U (visible(kidney) ∧ visible(roi))"
        ),
        # the parser made both subjects of "is reached", with no conjunct between them
        "The first arm lifts the tissue until the maximum force or the maximum height is reached.": (
            "lift(first_arm, tissue) U (reached(max_force) ∨ reached(max_height))"
        ),
        # a negation: each joined subject keeps its joiner; joined objects are under it
        "If the kidney or the ROI is not visible, the camera moves.": "move(third_arm) ← ¬visible(kidney) ∨ ¬visible(roi)",
        "If neither the kidney nor the ROI is visible, the camera moves.": (
            "move(third_arm) ← ¬visible(kidney) ∧ ¬visible(roi)"
        ),
        "If the ring is not close to the first arm or the second arm, the camera moves.": (
            "move(third_arm) ← ¬close_to(ring, first_arm) ∧ ¬close_to(ring, second_arm)"
        ),
    }
    assert_templates(analyzer, cases)


def test_an_ordinal_before_a_joined_arm_is_an_arm(analyzer: Analyzer) -> None:
    # the parser heads "the first and the second arm" with "first"; both arms grasp
    doc = analyzer.analyze(
        THREE_ARMS + "The first and the second arm grasp the ring. The first or the second arm lifts it."
    )
    both, either = doc.sentences[-2:]
    assert ltl.unicode(both.actions[0].template) == "grasp(first_arm, ring) ∧ grasp(second_arm, ring)"
    (a,) = either.actions
    assert (a.agent, a.extra.get("agent_candidates")) == (None, ["first_arm", "second_arm"])


def test_a_pronoun_after_a_move_to_a_place_is_that_place(analyzer: Analyzer) -> None:
    # *it* was left unresolved, and after an earlier object it was that object (the needle)
    doc = analyzer.analyze(
        THREE_ARMS + "The first arm moves to the ring and grasps it. The second arm grasps the needle. Then it moves"
        " to the peg and releases it. Then it moves to the tissue and grasps it."
    )
    first, _, release, grasp = doc.sentences[-4:]
    assert [ltl.unicode(a.template) for a in first.actions] == ["move(first_arm, ring)", "grasp(first_arm, ring)"]
    assert "unresolved_pronoun" not in first.actions[1].extra
    # an arm releases what it holds, not the place it moved to; it grasps what is at that place
    assert [ltl.unicode(a.template) for a in release.actions] == [
        "○ move(second_arm, peg)",
        "○ release(second_arm, needle)",
    ]
    assert [ltl.unicode(a.template) for a in grasp.actions] == [
        "○ move(second_arm, tissue)",
        "○ grasp(second_arm, tissue)",
    ]


def test_keeping_an_object_in_a_state_is_that_action_on_it(analyzer: Analyzer) -> None:
    # "keeps the tissue lifted" lost its object; "keeps the gripper open" was grasp(…, gripper)
    cases = {
        "The first arm keeps the tissue lifted until the ROI is visible.": "lift(first_arm, tissue) U visible(roi)",
        "The first arm keeps the gripper open.": "open(first_arm, gripper)",
        "The first arm keeps the gripper closed.": "close(first_arm, gripper)",
        "The first arm keeps lifting the tissue.": "lift(first_arm, tissue)",
    }
    assert_templates(analyzer, cases)


def test_passive_conjuncts_share_the_subject_and_the_by_phrase(analyzer: Analyzer) -> None:
    # grasp had no agent, and in the list of three, place took the peg for its object
    cases = {
        "The ring is grasped and lifted by the first arm.": ["grasp(first_arm, ring)", "lift(first_arm, ring)"],
        "The ring is grasped, lifted and placed on the peg by the first arm.": [
            "grasp(first_arm, ring)",
            "lift(first_arm, ring)",
            "place(first_arm, ring)",
        ],
        "The ring is grasped by the second arm and lifted by the first arm.": [
            "grasp(second_arm, ring)",
            "lift(first_arm, ring)",
        ],
        # an instrument of its own: the gripper (either arm), not the later by-phrase
        "The ring is grasped with the gripper and lifted by the first arm.": [
            "grasp(Agent, ring)",
            "lift(first_arm, ring)",
        ],
    }
    assert_templates(analyzer, cases)


def test_a_second_use_with_its_verb_left_out_is_an_action(analyzer: Analyzer) -> None:
    # "… and the first arm to grasp it": the grasp was dropped without a word
    doc = analyzer.analyze(
        THREE_ARMS + "The surgeon uses the camera to identify the ring and the first arm to grasp it. The surgeon uses"
        " the first arm to grasp the ring and the second arm to lift the tissue."
    )
    gapped, two = doc.sentences[-2:]
    assert [ltl.unicode(a.template) for a in gapped.actions] == ["identify(third_arm, ring)", "grasp(first_arm, ring)"]
    assert [ltl.unicode(a.template) for a in two.actions] == ["grasp(first_arm, ring)", "lift(second_arm, tissue)"]


def test_an_event_condition_keeps_its_subject(analyzer: Analyzer) -> None:
    # the parser made the subject a compound of the verb: `tear` and `slip` had no argument, and *it*
    # after them named nothing
    cases = {
        "If the tissue tears, the first arm releases it.": "release(first_arm, tissue) ← tear(tissue)",
        "If the needle slips, the first arm grasps it.": "grasp(first_arm, needle) ← slip(needle)",
    }
    assert_templates(analyzer, cases)


def test_repeating_an_action_noun_is_that_action_not_the_procedure(analyzer: Analyzer) -> None:
    # "repeats the grasp" restarted the whole procedure: repeat(procedure) U goal
    cases = {
        "If the tissue is not grasped, the surgeon repeats the grasp with the first arm.": (
            "grasp(first_arm) ← ¬held(tissue)"
        ),
        "The surgeon repeats the retraction of the tissue with the second arm.": "retract(second_arm, tissue)",
        "The surgeon performs the grasp of the ring with the first arm.": "grasp(first_arm, ring)",
        "The procedure is repeated until all rings are on their pegs.": "repeat(procedure) U on(ring, peg)",
        "The first arm repeats the action.": "repeat(procedure) U goal",
    }
    assert_templates(analyzer, cases)


def test_numbered_arms_joined_are_each_an_arm(analyzer: Analyzer) -> None:
    doc = analyzer.analyze(
        "The robot has three arms. Arms 1 and 2 are equipped with grippers. Arm 3 is equipped with a camera.\n\n"
        "Arms 1 and 2 open their grippers. Arm 2 grasps the ring."
    )
    both, one = doc.sentences[-2:]
    assert ltl.unicode(both.actions[0].template) == "open(first_arm, gripper) ∧ open(second_arm, gripper)"
    assert ltl.unicode(one.actions[0].template) == "grasp(second_arm, ring)"


def test_a_condition_about_every_arm_names_each_arm(analyzer: Analyzer) -> None:
    # "the grippers", "both arms" of a two-arm robot were `Agent`: some arm, not each
    doc = analyzer.analyze(
        "The robot has two arms. Both arms are equipped with grippers.\n\nIf the ring is close to both arms, the"
        " second arm reaches it. The first arm lifts the ring until the grippers are closed."
    )
    close, until = doc.sentences[-2:]
    assert [ltl.unicode(t) for t in close.templates] == [
        "reach(second_arm, ring) ← close_to(ring, first_arm) ∧ close_to(ring, second_arm)"
    ]
    assert [ltl.unicode(t) for t in until.templates] == [
        "lift(first_arm, ring) U (closed(first_arm) ∧ closed(second_arm))"
    ]


def test_what_a_relative_clause_names_is_an_antecedent(analyzer: Analyzer) -> None:
    # *it* named nothing: the ring of "the arm that holds the ring" was no candidate
    cases = {
        "The arm that holds the ring places it on the peg.": ["place(Agent, ring)"],
        "The arm holding the ring releases it.": ["release(Agent, ring)"],
        "The arm that holds the needle grasps the ring and lifts it.": ["grasp(Agent, ring)", "lift(Agent, ring)"],
    }
    assert_templates(analyzer, cases)
    for sentence in cases:
        s = analyzer.analyze(THREE_ARMS + sentence).sentences[-1]
        assert not any("unresolved_pronoun" in a.extra for a in s.actions), sentence


def test_two_conditional_clauses_joined_by_a_semicolon_keep_both_actions(analyzer: Analyzer) -> None:
    # the camera's move was lost: the parser hung "camera" on "moves" as a compound (or read "moves"
    # as a plural noun, with a verb after the semicolon)
    cases = {
        "If the ring is not visible, the camera moves to the ring; if it is visible, the first arm grasps it.": [
            "move(third_arm, ring) ← ¬visible(ring)",
            "grasp(first_arm, ring) ← visible(ring)",
        ],
        "If the ring is not visible, the camera moves; if it is visible, the first arm grasps it.": [
            "move(third_arm) ← ¬visible(ring)",
            "grasp(first_arm, ring) ← visible(ring)",
        ],
    }
    assert_templates(analyzer, cases)


def test_a_forbidden_connector_is_read_as_the_checker_rewrites_it(analyzer: Analyzer) -> None:
    # The checker flags each of these and suggests its rewrite; the template used to say something
    # else: "unless X" gave `← X` (the opposite), "while" and "as long as" lost their clause, and
    # "afterwards" gave no next
    cases = {
        "Unless the ring is visible, the camera moves; otherwise, the first arm grasps it.": [
            "move(third_arm) ← ¬visible(ring)",
            "grasp(first_arm, ring) ← visible(ring)",
        ],
        "The gripper lifts the tissue while the region of interest is not visible.": "lift(Agent, tissue) U visible(roi)",
        "As long as the force is low, the gripper lifts the tissue.": "lift(Agent, tissue) U ¬low(force)",
        "The gripper lifts the tissue as long as the region of interest is hidden.": "lift(Agent, tissue) U visible(roi)",
        "Afterwards, the first arm opens its gripper.": "○ open(first_arm, gripper)",
        # "After that" and "Eventually" were no next; "Eventually" also took the sentence for its clause
        # (no action: a scene sentence); "Second," and "Lastly," were no next and no checker error
        "After that, the second arm reaches the ring.": "○ reach(second_arm, ring)",
        "Following this, the first arm lifts the ring.": "○ lift(first_arm, ring)",
        "Eventually, the first arm opens its gripper.": "○ open(first_arm, gripper)",
        "Second, the first arm opens its gripper.": "○ open(first_arm, gripper)",
        "Lastly, the first arm opens its gripper.": "○ open(first_arm, gripper)",
        "After that peg is reached, the first arm opens its gripper.": "○ (open(first_arm, gripper) ← reached(peg))",
        # the pronoun of an action in the clause is its object (it was the first arm)
        "The first arm holds the ring while the second arm grasps it.": "grasp(first_arm, ring) U ¬grasp(second_arm, ring)",
    }
    assert_templates(analyzer, cases)


def test_an_in_case_clause_after_its_verb_is_a_condition(analyzer: Analyzer) -> None:
    # the parser makes "in" a preposition and "case" its object there: the condition was dropped
    cases = {
        "The first arm grasps the ring in case it is visible.": "grasp(first_arm, ring) ← visible(ring)",
        "The second arm reaches the ring in case the ring is far from the first arm; otherwise, the first arm "
        "reaches it.": [
            "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
            "reach(first_arm, ring) ← close_to(ring, first_arm)",
        ],
        "The first arm puts the needle in case of emergency.": "place(first_arm, needle)",
    }
    assert_templates(analyzer, cases)


def test_a_pronoun_names_the_subject_before_it_in_its_own_condition(analyzer: Analyzer) -> None:
    # *it* stayed a placeholder (close_to(it, first_arm)) with no earlier sentence to look in
    cases = {
        "If the ring is not on a peg and it is close to the first arm, the first arm grasps it.": (
            "grasp(first_arm, ring) ← ¬on(ring, peg) ∧ close_to(ring, first_arm)"
        ),
        "If the first arm grasps the ring and it is visible, the camera identifies it.": (
            "identify(third_arm, ring) ← held(ring, first_arm) ∧ visible(ring)"
        ),
    }
    assert_templates(analyzer, cases)


def test_an_arm_picked_by_where_it_is(analyzer: Analyzer) -> None:
    # "nearest" was read as the predicate (no action at all), "closest" in a conjunct lost the
    # reach, and *it* named nothing
    cases = {
        "The arm nearest to the ring grasps it.": "grasp(Agent, ring)",
        "The gripper nearest to the tissue lifts it.": "lift(Agent, tissue)",
        "The camera locates the ring, and the arm closest to it reaches it.": [
            "identify(third_arm, ring)",
            "reach(Agent, ring)",
        ],
    }
    assert_templates(analyzer, cases)


def test_a_wh_clause_is_what_the_camera_identifies(analyzer: Analyzer) -> None:
    # "identifies" was tagged a plural noun before "where": a descriptive sentence, no action
    cases = {
        "The camera identifies where the ring is.": "identify(third_arm, ring)",
        "The camera locates which peg is free.": "identify(third_arm, peg)",
    }
    assert_templates(analyzer, cases)


def test_a_when_clause_after_its_verb_is_a_condition(analyzer: Analyzer) -> None:
    # "when" is the parser's adverb there, not a mark: the condition was dropped
    cases = {
        "The first arm releases the tissue when the force exceeds the limit.": (
            "release(first_arm, tissue) ← reached(max_force)"
        ),
        "The first arm releases the ring when it is on the peg; otherwise, it keeps it.": [
            "release(first_arm, ring) ← on(ring, peg)",
            "grasp(first_arm, ring) ← ¬on(ring, peg)",
        ],
    }
    assert_templates(analyzer, cases)


def test_a_verb_joined_through_adverbs_keeps_its_subject(analyzer: Analyzer) -> None:
    # the parser hung "lifts" under "grasps" as an adverbial clause: the lift was lost
    assert_templates(
        analyzer,
        {
            "The first arm grasps the tissue firmly and slowly lifts it.": [
                "grasp(first_arm, tissue)",
                "lift(first_arm, tissue)",
            ],
        },
    )


def test_an_object_with_a_comparative_after_it_is_the_object(analyzer: Analyzer) -> None:
    # "lifts the tissue higher": the parser made the tissue the subject of "higher"; lift had none
    cases = {
        "The first arm lifts the tissue higher.": "lift(first_arm, tissue)",
        "The first arm moves the ring closer.": "move(first_arm, ring)",
    }
    assert_templates(analyzer, cases)


def test_off_a_place_is_the_phrasal_verb(analyzer: Analyzer) -> None:
    # "pulls it off the peg" was *pull*, which the peg planner has no action for; in the passive,
    # the parser read "off" as a particle and the peg as the object: extract(first_arm, peg)
    cases = {
        "If the ring is on a peg, the gripper pulls it off the peg.": "extract(Agent, ring) ← on(ring, peg)",
        "The first arm takes the ring off the peg.": "extract(first_arm, ring)",
        "The ring is grasped by the first arm and lifted off the peg.": [
            "grasp(first_arm, ring)",
            "extract(first_arm, ring)",
        ],
        "The first arm pulls the needle out of the tissue.": "pull(first_arm, needle)",
    }
    assert_templates(analyzer, cases)


def test_a_state_that_remains_is_the_state(analyzer: Analyzer) -> None:
    # "remains hidden" was the event hide(roi); "stays covered" (the tagger's noun) cover(roi);
    # "near the first arm" was near(point, first_arm); "the height limit" reached(limit)
    cases = {
        "If the region of interest remains hidden, the gripper releases the tissue.": (
            "release(Agent, tissue) ← ¬visible(roi)"
        ),
        "If the region of interest stays covered, the gripper releases the tissue.": (
            "release(Agent, tissue) ← ¬visible(roi)"
        ),
        "If the ring remains on the peg, the first arm grasps it.": "grasp(first_arm, ring) ← on(ring, peg)",
        "In case the point is near the first arm, the first arm approaches it.": (
            "reach(first_arm, point) ← close_to(point, first_arm)"
        ),
        "The gripper raises the tissue until the height limit is reached or the force limit is reached.": (
            "lift(Agent, tissue) U (reached(max_height) ∨ reached(max_force))"
        ),
    }
    assert_templates(analyzer, cases)


def test_lets_go_of_with_the_parser_s_subject(analyzer: Analyzer) -> None:
    # the parser made "lets" the subject of "go": the release was move(Agent), with no object
    cases = {
        "If the region of interest remains hidden, the gripper lets go of the tissue, and the camera selects "
        "a new point.": [
            "release(Agent, tissue) ← ¬visible(roi)",
            "select(third_arm, point) ← ¬visible(roi)",
        ],
        "The second arm lets go of the ring.": "release(second_arm, ring)",
        "The first arm lets the ring go.": "release(first_arm, ring)",
    }
    assert_templates(analyzer, cases)


def test_camera_motions_are_moves(analyzer: Analyzer) -> None:
    # "zooms" and "pans" were tagged plural nouns and known to no action: a no-action error on a
    # sentence with a verb
    cases = {
        "The camera zooms in on the ring.": "move(third_arm, ring)",
        "The endoscope zooms out.": "move(third_arm)",
        "The camera tilts toward the peg.": "move(third_arm, peg)",
    }
    assert_templates(analyzer, cases)


def test_what_an_instrument_has_is_a_description(analyzer: Analyzer) -> None:
    # "The gripper has two jaws" was a step: have(Agent, jaw)
    for sentence in ("The gripper has two jaws.", "The first arm has the ring."):
        s = analyzer.analyze(THREE_ARMS + sentence).sentences[-1]
        assert (s.kind, s.actions) == ("descriptive", ()), sentence
    s = analyzer.analyze(THREE_ARMS + "The surgeon has to grasp the ring.").sentences[-1]
    assert [ltl.unicode(a.template) for a in s.actions] == ["grasp(Agent, ring)"]


def test_a_ring_left_on_the_board_is_on_it(analyzer: Analyzer) -> None:
    # "until no ring is left on the board" was ¬left(ring): the board was lost
    cases = {
        "The process is repeated with the next ring until no ring is left on the board.": (
            "repeat(procedure) U ¬on(ring, board)"
        ),
        "If the ring is left on the board, the first arm grasps it.": "grasp(first_arm, ring) ← on(ring, board)",
    }
    assert_templates(analyzer, cases)


def test_the_jaws_are_the_gripper(analyzer: Analyzer) -> None:
    # "opens its jaws" was open(first_arm, jaw), which no planner knows
    cases = {
        "The first arm opens its jaws.": "open(first_arm, gripper)",
        "The second arm closes the gripper jaws.": "close(second_arm, gripper)",
    }
    assert_templates(analyzer, cases)


def test_a_list_of_verbs_keeps_every_verb(analyzer: Analyzer) -> None:
    # the parser hung "grasps" under "moves" as an adverbial clause after a comma: the grasp was lost
    assert_templates(
        analyzer,
        {
            "The first arm moves to the ring, grasps it, lifts it, and moves it to the peg.": [
                "move(first_arm, ring)",
                "grasp(first_arm, ring)",
                "lift(first_arm, ring)",
                # moving the ring to the peg is the arm's move to the peg, with the ring
                "move(first_arm, peg)",
            ],
        },
    )


def test_a_time_is_no_object(analyzer: Analyzer) -> None:
    # "in the meantime" was the place waited at: wait(second_arm, meantime)
    cases = {
        "In the meantime, the second arm waits.": "wait(second_arm)",
        "The second arm waits in the meantime.": "wait(second_arm)",
    }
    assert_templates(analyzer, cases)


def test_a_force_over_its_limit_supplies_no_object(analyzer: Analyzer) -> None:
    # "releases it" released the force: a threshold's subject was taken for a physical object
    cases = {
        "The first arm grasps the tissue. If the force on the tissue exceeds the limit, the gripper releases it.": (
            "release(Agent, tissue) ← reached(max_force)"
        ),
    }
    assert_templates(analyzer, cases)


def test_both_arms_of_two_gripper_arms_and_a_camera_arm(analyzer: Analyzer) -> None:
    # "both arms" on a three-arm robot was one arm of three (the camera's among them)
    cases = {
        "Then both arms move to their home positions.": "○ (move(first_arm, home) ∧ move(second_arm, home))",
        "Both arms release the ring.": "release(first_arm, ring) ∧ release(second_arm, ring)",
        # and "all arms", "each arm" were one of them too
        "All arms move to the home position.": (
            "move(first_arm, home) ∧ move(second_arm, home) ∧ move(third_arm, home)"
        ),
        "Each arm moves to its home position.": (
            "move(first_arm, home) ∧ move(second_arm, home) ∧ move(third_arm, home)"
        ),
        "The arms open their grippers.": "open(Agent, gripper)",  # which arms: left to the planner
    }
    assert_templates(analyzer, cases)


def test_keeping_something_in_view_is_identifying_it(analyzer: Analyzer) -> None:
    # "keep" is "hold": the camera grasped the ring
    cases = {
        "The camera keeps the ring in view.": "identify(third_arm, ring)",
        "The first arm keeps the ring in the gripper.": "grasp(first_arm, ring)",
    }
    assert_templates(analyzer, cases)


def test_a_directive_verb_with_a_to_infinitive_has_its_object_act(analyzer: Analyzer) -> None:
    # "commands the first arm to grasp" was command(Agent, first_arm): the grasp was lost
    cases = {
        "The operator commands the first arm to grasp the ring.": "grasp(first_arm, ring)",
        "The surgeon instructs the second arm to lift the tissue.": "lift(second_arm, tissue)",
        "The surgeon orders the camera to identify the ring.": "identify(third_arm, ring)",
        "The surgeon gets the second arm to lift the tissue.": "lift(second_arm, tissue)",
        # a causative without "to" was right before, and stays so
        "The surgeon makes the first arm grasp the ring.": "grasp(first_arm, ring)",
    }
    assert_templates(analyzer, cases)


def test_the_arm_that_carries_a_moved_or_opened_instrument_acts(analyzer: Analyzer) -> None:
    # "Move the camera to the ring" was move(Agent, camera); "Open the gripper of the first arm" and
    # "Close the first gripper" had no agent
    cases = {
        "Move the camera to the ring.": "move(third_arm, ring)",
        "The surgeon moves the camera toward the peg.": "move(third_arm, peg)",
        "Open the gripper of the first arm.": "open(first_arm, gripper)",
        "Close the first gripper.": "close(first_arm, gripper)",
        "The surgeon opens the gripper of the second arm.": "open(second_arm, gripper)",
        # a gripper that two arms carry leaves the agent open, with the destination as the object
        "Move the gripper to the ring.": "move(Agent, ring)",
        "Open the gripper.": "open(Agent, gripper)",
    }
    assert_templates(analyzer, cases)


def test_an_arms_reach_is_closeness_to_the_arm(analyzer: Analyzer) -> None:
    # "out of reach of the first arm" was out(ring, reach), "within reach of" in(ring, reach)
    cases = {
        "If the ring is out of reach of the first arm, the second arm reaches it.": "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
        "If the ring is within reach of the second arm, the second arm reaches it.": "reach(second_arm, ring) ← close_to(ring, second_arm)",
        "If the ring is in the workspace of the first arm, the first arm reaches it.": "reach(first_arm, ring) ← close_to(ring, first_arm)",
        "If the ring is not within reach of the first arm, the second arm reaches it.": "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
        "If the ring is beyond the reach of the first arm, the second arm reaches it.": "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
        # a place that is no arm's reach stays a place
        "If the ring is in the box, the first arm reaches it.": "reach(first_arm, ring) ← in(ring, box)",
    }
    assert_templates(analyzer, cases)


def test_a_verb_read_as_a_noun_after_the_object_is_an_action(analyzer: Analyzer) -> None:
    # "releases the needle and retracts" was release(first_arm, retract); "regrasps" was no action;
    # "If the needle slips, PSM2 grasps it": the parser hung "If" on "grasps", and the condition
    # took the whole sentence (no action)
    cases = {
        "Then the first arm releases the needle and retracts.": [
            "○ release(first_arm, needle)",
            "○ retract(first_arm)",
        ],
        "The first arm holds the needle and moves.": ["grasp(first_arm, needle)", "move(first_arm)"],
        "If the needle slips, the second arm regrasps it.": "grasp(second_arm, needle) ← slip(needle)",
        "If the needle slips, PSM2 grasps it.": "grasp(second_arm, needle) ← slip(needle)",
    }
    assert_templates(analyzer, cases)


def test_the_arm_nearest_a_thing_names_what_it_then_acts_on(analyzer: Analyzer) -> None:
    # "The arm nearest the point reaches it" was reach(Agent, it): the parser made "the point" the
    # subject; "near the ring" gave no antecedent either; "the force limit is hit" was hit(max_force)
    cases = {
        "The arm nearest the point reaches it.": "reach(Agent, point)",
        "The arm near the ring grasps it.": "grasp(Agent, ring)",
        "The gripper lifts the tissue until the force limit is hit.": "lift(Agent, tissue) U reached(max_force)",
        "The first arm reaches the nearest ring.": "reach(first_arm, ring)",
    }
    assert_templates(analyzer, cases)


def test_lowering_a_thing_onto_a_place_places_it(analyzer: Analyzer) -> None:
    # "lowers the ring onto the target peg" was move(first_arm, ring), which the peg planner reads as
    # a motion to the ring; "drops ... onto" was release
    cases = {
        "The first arm lowers the ring onto the target peg.": "place(first_arm, ring)",
        # dropping it there also lets go of it (test_releasing_a_ring_onto_a_peg_places_it_and_lets_go)
        "The first arm drops the ring onto the peg.": ["place(first_arm, ring)", "release(first_arm, ring)"],
        "The first arm slides the ring onto the peg.": "place(first_arm, ring)",
        # with no object, or to a place, it is still a motion: to the place the ring is taken to
        # (it was move(first_arm, ring), a move to where the ring was)
        "The first arm moves onto the board.": "move(first_arm, board)",
        "The first arm moves the ring to the peg.": "move(first_arm, peg)",
    }
    assert_templates(analyzer, cases)


def test_taking_a_thing_from_an_arm_is_the_handover_by_that_arm(analyzer: Analyzer) -> None:
    # "takes the ring from the second arm" was grasp(first_arm, ring): the peg planner cannot grasp
    # a ring another arm holds; the handover is the giver's transfer
    cases = {
        "The first arm takes the ring from the second arm.": "transfer(second_arm, ring)",
        "The first arm receives the ring from the second arm.": "transfer(second_arm, ring)",
        # from a gripper that both gripper arms carry: one of them gives it
        "The other arm takes the ring from the gripper.": "transfer(Agent, ring)",
        "The first arm receives the ring.": "grasp(first_arm, ring)",
        # from a peg it is no handover: taken, then off the peg
        "The first arm grasps the ring from the peg.": ["grasp(first_arm, ring)", "extract(first_arm, ring)"],
    }
    assert_templates(analyzer, cases)


def test_keeping_track_of_a_thing_is_the_action_the_noun_names(analyzer: Analyzer) -> None:
    # "keeps track of the ring" was grasp(third_arm, track) ("keep" is "hold")
    cases = {
        "The camera keeps track of the ring.": "identify(third_arm, ring)",
        "The first arm takes hold of the tissue.": "grasp(first_arm, tissue)",
        "The first arm takes the ring.": "grasp(first_arm, ring)",
    }
    assert_templates(analyzer, cases)


def test_an_arm_that_stays_or_remains_waits(analyzer: Analyzer) -> None:
    # "The first arm stays at the home position" was a scene sentence with no action; a thing that
    # stays somewhere is still the scene
    cases = {
        "The first arm stays at the home position.": "wait(first_arm)",
        "The second arm remains idle.": "wait(second_arm)",
        "The first arm stays still until the camera identifies the ring.": "wait(first_arm) U identify(third_arm, ring)",
        "The ring remains on the peg.": [],
    }
    assert_templates(analyzer, cases)


def test_closing_an_instrument_on_a_thing_grasps_it(analyzer: Analyzer) -> None:
    # "closes its gripper on the tissue" was close(first_arm, gripper), which no planner knows;
    # "The second gripper closes." was ○ close(Agent, gripper): the verb, read as a noun, was
    # re-parsed as "grasps", which the parser also read as a noun, and "second" became a connector
    cases = {
        "The first arm closes its gripper on the tissue.": "grasp(first_arm, tissue)",
        "The first arm closes the gripper around the ring.": "grasp(first_arm, ring)",
        "Close the first gripper on the ring.": "grasp(first_arm, ring)",
        "The first gripper closes on the ring.": "grasp(first_arm, ring)",
        "The first arm closes the gripper.": "close(first_arm, gripper)",
        "The second gripper closes.": "close(second_arm, gripper)",
        "The second arm closes its gripper on the first arm.": "close(second_arm, gripper)",
        # "the jaws" are one gripper's, not every gripper ("the grippers close" is every one)
        "The jaws close on the needle.": "grasp(Agent, needle)",
        "The grippers close on the tissue.": "grasp(first_arm, tissue) ∧ grasp(second_arm, tissue)",
    }
    assert_templates(analyzer, cases)


def test_a_moved_arm_and_a_thing_let_drop(analyzer: Analyzer) -> None:
    # "Move the first arm 2 cm up" was move(Agent, first_arm): the arm was the object of its own move;
    # "lets the ring drop onto the peg" was release(first_arm, peg)
    cases = {
        "Move the first arm 2 cm up.": "move(first_arm)",
        "The surgeon moves the first arm.": "move(first_arm)",
        "Move the camera to the ring.": "move(third_arm, ring)",
        "The first arm moves the second arm.": "move(first_arm, second_arm)",
        "The first arm lets the ring drop onto the peg.": ["place(first_arm, ring)", "release(first_arm, ring)"],
        "The surgeon makes the second arm release the ring.": "release(second_arm, ring)",
    }
    assert_templates(analyzer, cases)
    doc = analyzer.analyze(THREE_ARMS + "The first arm grasps the ring. Then, the first arm lets it drop.")
    assert [ltl.unicode(t) for t in doc.sentences[-1].templates] == ["○ release(first_arm, ring)"]


def test_doing_the_same_and_the_same_arm_refer_back(analyzer: Analyzer) -> None:
    # "the second arm does the same" was do(second_arm, same), and "The same arm lifts it" had any arm
    # as its agent
    cases = {
        "The first arm grasps the ring; the second arm does the same.": [
            "grasp(first_arm, ring)",
            "grasp(second_arm, ring)",
        ],
        "The first arm grasps the ring, and so does the second arm.": [
            "grasp(first_arm, ring)",
            "grasp(second_arm, ring)",
        ],
        "The first arm grasps the ring. Then, the second arm does the same with the needle.": [
            "○ grasp(second_arm, needle)"
        ],
        "If the ring is close to the first arm, the first arm reaches it. Otherwise, the second arm does the same.": [
            "reach(second_arm, ring) ← ¬close_to(ring, first_arm)"
        ],
        "The first arm grasps the ring. The same arm lifts it.": ["lift(first_arm, ring)"],
        "The second gripper grasps the ring. Then, this gripper lifts it.": ["○ lift(second_arm, ring)"],
        # the camera arm carries no gripper: "the same gripper" is one of the gripper arms
        "The camera identifies the ring. The same gripper lifts it.": ["lift(Agent, ring)"],
    }
    assert_templates(analyzer, cases)


def test_a_sentence_that_refers_back_follows_an_edit_of_the_one_before(analyzer: Analyzer) -> None:
    # "does the same" and "the same arm" read the sentence before: a cached result must not outlive it
    first = analyzer.analyze(THREE_ARMS + "The first arm grasps the ring. The same arm does the same.")
    second = analyzer.analyze(THREE_ARMS + "The second arm lifts the ring. The same arm does the same.")
    assert [ltl.unicode(t) for t in first.sentences[-1].templates] == ["grasp(first_arm, ring)"]
    assert [ltl.unicode(t) for t in second.sentences[-1].templates] == ["lift(second_arm, ring)"]


def test_in_view_and_out_of_sight_are_visibility(analyzer: Analyzer) -> None:
    # "If the ring is out of view" was out(ring, view), which no planner knows
    cases = {
        "If the ring is out of view, the camera moves.": "move(third_arm) ← ¬visible(ring)",
        "If the ring is in view, the camera identifies it.": "identify(third_arm, ring) ← visible(ring)",
        "If the peg is out of sight of the camera, the camera moves.": "move(third_arm) ← ¬visible(peg)",
        "If the ring is in the field of view, the first arm grasps it.": "grasp(first_arm, ring) ← visible(ring)",
        "The camera moves until the ring is in view.": "move(third_arm) U visible(ring)",
        # "moves" read as a noun was repaired only when no other verb followed: the "is" of the
        # until-clause made the step a scene sentence
        "The camera moves until the ring is visible.": "move(third_arm) U visible(ring)",
    }
    assert_templates(analyzer, cases)


def test_arms_named_by_number(analyzer: Analyzer) -> None:
    # "Arm #1 grasps the ring" and "Arm number 2 lifts it" had no agent (grasp(Agent, ring)), and
    # "Arm 1 and arm 2 release the ring" no action: the parser read "arm" as a verb
    cases = {
        "Arm #1 grasps the ring.": "grasp(first_arm, ring)",
        "Arm number 2 lifts the ring.": "lift(second_arm, ring)",
        "Arm no. 2 lifts the ring.": "lift(second_arm, ring)",
        "The ring is grasped by arm #1.": "grasp(first_arm, ring)",
        "Arm 1 and arm 2 release the ring.": "release(first_arm, ring) ∧ release(second_arm, ring)",
        "Then arm 1 and arm 2 move the ring.": "○ (move(first_arm, ring) ∧ move(second_arm, ring))",
        "Arms 1 and 2 open.": "open(first_arm) ∧ open(second_arm)",
        # a number with a unit is a distance, not the arm's
        "Move the first arm 10 mm up.": "move(first_arm)",
    }
    assert_templates(analyzer, cases)
    doc = analyzer.analyze(THREE_ARMS + "Arm #4 waits.")
    (action,) = doc.sentences[-1].actions
    assert action.extra.get("unknown_agent") and action.agent is None


def test_an_opening_clause_the_parser_made_the_root(analyzer: Analyzer) -> None:
    # the parser made the opening clause's verb the root and hung the main verb under it ("PSM1
    # releases/relcl it", "release/conj the ring"): the sentence was a scene with no action, or the
    # condition's grasp was the step
    dvrk = "PSM1 and PSM2 carry grippers. The ECM holds the camera.\n\n"
    cases = {
        "After PSM2 has grasped the ring, PSM1 releases it.": ["○ (release(first_arm, ring) ← held(ring, second_arm))"],
        "Once PSM2 has grasped the ring, PSM1 releases it.": ["○ release(first_arm, ring)"],
        "If PSM2 has grasped the ring, PSM1 releases it.": ["release(first_arm, ring) ← held(ring, second_arm)"],
        "In case the ring falls, PSM1 releases it.": ["release(first_arm, ring) ← fall(ring)"],
        "After the ring has been lifted, release the ring.": ["○ (release(Agent, ring) ← lifted(ring))"],
        # a main clause after the comma that the parser already read as one stays as it was
        "If the ring is visible, PSM1 grasps it and lifts it.": [
            "grasp(first_arm, ring) ← visible(ring)",
            "lift(first_arm, ring) ← visible(ring)",
        ],
    }
    for sentence, want in cases.items():
        doc = analyzer.analyze(dvrk + sentence)
        last = doc.sentences[-1]
        assert last.kind == "procedural", sentence
        assert [ltl.unicode(a.template) for a in last.actions] == want, sentence


def test_a_relative_clause_s_object_is_not_the_subject_of_the_step(analyzer: Analyzer) -> None:
    # "The arm that holds the ring moves to the peg": the parser made "the ring" the subject of
    # "moves" and the arm the root, so the step was a scene with no action (so was "... waits",
    # with "waits" read as a plural noun)
    cases = {
        "The arm that holds the ring moves to the peg.": "move(Agent, peg)",
        "Then, the arm that holds the ring moves to the target peg.": "○ move(Agent, peg)",
        "The arm which holds the needle moves away.": "move(Agent)",
        "The arm that does not hold the ring moves to the home position.": "move(Agent, home)",
        "The arm that holds the ring transfers it.": "transfer(Agent, ring)",
        "The arm that holds the ring waits.": "wait(Agent)",
        "The camera that sees the ring moves.": "move(third_arm)",
        # parsed right already: unchanged
        "The gripper that holds the tissue lifts it.": "lift(Agent, tissue)",
        # "moves/NNS" joined to "releases": the move was dropped
        "Then, the arm holding the ring moves to the target peg and releases the ring onto it.": [
            "○ move(Agent, peg)",
            "○ place(Agent, ring)",
            "○ release(Agent, ring)",
        ],
    }
    assert_templates(analyzer, cases)


def test_verbs_read_as_nouns_after_an_adverb_or_an_instrument_read_as_an_adjective(analyzer: Analyzer) -> None:
    # 14 of 1,470 generated steps had no action: "The second gripper/JJ moves/NNS to the peg",
    # "PSM1 carefully waits/NNS", "Each gripper waits", and a relative subject under an if-clause
    cases = {
        "The second gripper moves to the peg.": "move(second_arm, peg)",
        "Finally the second gripper waits.": "○ wait(second_arm)",
        "The second gripper carefully waits.": "wait(second_arm)",
        "Each gripper waits.": "wait(first_arm) ∧ wait(second_arm)",
        # "gripper" read as an adjective of the verb: the agent was lost
        "Next, each gripper waits.": "○ (wait(first_arm) ∧ wait(second_arm))",
        "Once the ring is grasped, each gripper moves to the peg.": "○ (move(first_arm, peg) ∧ move(second_arm, peg))",
        "If the ring is visible, the arm that holds the ring moves to the peg.": "move(Agent, peg) ← visible(ring)",
        "If the ring is visible, the arm that holds the ring waits.": "wait(Agent) ← visible(ring)",
    }
    assert_templates(analyzer, cases)


def test_an_arm_that_positions_itself_moves_there(analyzer: Analyzer) -> None:
    # "positions itself above the ring" was place(first_arm, itself), with an unresolved pronoun
    cases = {
        "The first arm positions itself above the ring.": "move(first_arm, ring)",
        "The first arm positions itself above the target peg.": "move(first_arm, peg)",
        "The camera orients itself towards the ring.": "move(third_arm, ring)",
        # "itself" hung on the verb as an apposition, and the ring taken for the object
        "The second gripper positions itself above the ring and waits.": ["move(second_arm, ring)", "wait(second_arm)"],
        "The first arm positions the ring above the peg.": "place(first_arm, ring)",
    }
    assert_templates(analyzer, cases)


def test_arms_that_act_together_until_a_condition_are_each_named(analyzer: Analyzer) -> None:
    # "Each gripper grasps the ring until ..." was grasp(Agent, ring) U ...: one of them, without a
    # word; the planner now says it cannot keep up two actions at once
    cases = {
        "Each gripper grasps the ring until the ring is on the peg.": (
            "(grasp(first_arm, ring) ∧ grasp(second_arm, ring)) U on(ring, peg)"
        ),
        "Both grippers wait until the ring is on the peg.": "(wait(first_arm) ∧ wait(second_arm)) U on(ring, peg)",
    }
    assert_templates(analyzer, cases)
    from core.planning import compile_templates

    doc = analyzer.analyze(THREE_ARMS + "Both grippers lift the tissue until the region of interest is visible.")
    (problem,) = compile_templates(doc, "tissue").problems
    assert "only a single action can go on until a condition" in problem.message


def test_conditions_in_other_words(analyzer: Analyzer) -> None:
    # each was an atom no planner knows (lie(ring, first_arm), sit(ring, peg), next(ring, first_arm),
    # in(ring, workspace), revealed(roi), be(roi), identify(third_arm, roi), in(ring, Agent)) or had
    # its places swapped (close_to(first_arm, ring))
    cases = {
        "If the ring lies close to the first arm": "close_to(ring, first_arm)",
        "If the ring sits on a peg": "on(ring, peg)",
        "If the ring rests on the board": "on(ring, board)",
        "If the ring is next to the first arm": "close_to(ring, first_arm)",
        "If the ring is in the first arm's workspace": "close_to(ring, first_arm)",
        "If the first arm is close to the ring": "close_to(ring, first_arm)",
        "If the region of interest is revealed": "visible(roi)",
        "If the ROI appears": "visible(roi)",
        "If the camera sees the region of interest": "visible(roi)",
        "If the camera does not see the region of interest": "¬visible(roi)",
        "If the ring is in the second gripper": "held(ring, second_arm)",
        # an action of the camera in a condition stays that action
        "If the camera identifies the ring": "identify(third_arm, ring)",
    }
    for condition, want in cases.items():
        doc = analyzer.analyze(THREE_ARMS + condition + ", the second arm waits.")
        (action,) = doc.sentences[-1].actions
        assert action.condition is not None and ltl.unicode(action.condition) == want, condition
    # the arm written first is still what a later "it" names
    doc = analyzer.analyze(THREE_ARMS + "If the first arm is close to the ring, it grasps it.")
    assert [ltl.unicode(t) for t in doc.sentences[-1].templates] == [
        "grasp(first_arm, ring) ← close_to(ring, first_arm)"
    ]


def test_doing_it_again_for_every_ring_repeats_the_procedure(analyzer: Analyzer) -> None:
    # "Do this for all rings" was do(Agent, this), "Do the same for the remaining rings" do(Agent),
    # and "The same steps are performed for each ring" no step at all
    cases = {
        "Do this for all rings.": "repeat(procedure) U goal",
        "Do the same for the remaining rings.": "repeat(procedure) U goal",
        "The same steps are performed for each ring.": "repeat(procedure) U goal",
        "Do this for each ring until all rings are on their pegs.": "repeat(procedure) U on(ring, peg)",
        # "until the force reaches its maximum" was reached(maximum)
        "The first arm lifts the tissue until the force reaches its maximum.": "lift(first_arm, tissue) U reached(max_force)",
        "The first arm lifts the tissue until the force reaches the limit.": "lift(first_arm, tissue) U reached(max_force)",
    }
    assert_templates(analyzer, cases)
    # one more thing, not every one: the action before it again
    doc = analyzer.analyze(THREE_ARMS + "The first arm grasps the ring. Then, it does the same for the other ring.")
    assert [ltl.unicode(t) for t in doc.sentences[-1].templates] != ["repeat(procedure) U goal"]


def test_pronouns_of_a_place_and_of_a_hidden_thing(analyzer: Analyzer) -> None:
    # "PSM1 moves to *it*" was the attachment points of the sentence before (an earlier place
    # before this sentence's condition), and "if *it* remains hidden" the flap just pulled
    text = (
        "The robot has three arms: PSM1 and PSM2 hold graspers, and the ECM holds the endoscope.\n\n"
        "The endoscope selects a grasping point on the flap, away from the attachment points. "
        "If PSM1 is closer to the point, PSM1 moves to it; otherwise PSM2 moves to it. "
        "If the ROI is still hidden, the grasper pulls the flap toward the centre; if it remains hidden, "
        "the grasper lets go of the flap."
    )
    doc = analyzer.analyze(text)
    got = [ltl.unicode(t) for s in doc.sentences[-2:] for t in s.templates]
    assert got == [
        "move(first_arm, point) ← close_to(point, first_arm)",
        "move(second_arm, point) ← ¬close_to(point, first_arm)",
        "pull(Agent, flap) ← ¬visible(roi)",
        "release(Agent, flap) ← ¬visible(roi)",
    ]


def test_releasing_a_ring_onto_a_peg_places_it_and_lets_go(analyzer: Analyzer) -> None:
    # "releases the ring onto the peg" was place only, which keeps the ring held (the next move
    # home was refused); "releases the ring on the peg" was release only, an open gripper over the
    # peg that drops the ring on the board
    cases = {
        "Then, the first arm releases the ring onto the peg.": [
            "○ place(first_arm, ring)",
            "○ release(first_arm, ring)",
        ],
        "The first arm releases the ring on the peg.": ["place(first_arm, ring)", "release(first_arm, ring)"],
        # "on it" hung from the ring
        "Once the peg is reached, the gripper releases the ring on it.": [
            "○ place(Agent, ring)",
            "○ release(Agent, ring)",
        ],
        "The first arm drops the ring onto the peg and moves to the home position.": [
            "place(first_arm, ring)",
            "release(first_arm, ring)",
            "move(first_arm, home)",
        ],
        # "there": the place just reached (the parser hangs it on the verb or on the thing)
        "Then it carries the ring to the target peg and drops it there.": [
            "○ move(Agent, peg)",
            "○ place(Agent, ring)",
            "○ release(Agent, ring)",
        ],
        "The first arm reaches the peg and releases the ring there.": [
            "reach(first_arm, peg)",
            "place(first_arm, ring)",
            "release(first_arm, ring)",
        ],
        # still one action: a let-go with nowhere to put it, a side, a lowering (which keeps it held)
        "The first arm releases the ring.": "release(first_arm, ring)",
        "The first arm releases the tissue on the left.": "release(first_arm, tissue)",
        "The first arm lowers the ring onto the peg.": "place(first_arm, ring)",
    }
    assert_templates(analyzer, cases)


def test_whether_an_arm_can_reach_a_thing_is_closeness(analyzer: Analyzer) -> None:
    # "if the first arm cannot reach the ring" was ¬reached(ring) (no arm is at the ring yet: true
    # before every reach, so the second arm always went); "is unable to reach" lost its negation;
    # "can be reached by the first arm" was reached(ring, first_arm), which no planner knows
    cases = {
        "If the first arm cannot reach the ring, the second arm reaches it.": "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
        "If the first arm can reach the ring, it grasps it.": "grasp(first_arm, ring) ← close_to(ring, first_arm)",
        "If the first arm is unable to reach the ring, the second arm reaches it.": "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
        "If the first arm is able to reach the ring, the first arm reaches it.": "reach(first_arm, ring) ← close_to(ring, first_arm)",
        "If the ring cannot be reached by the first arm, the second arm reaches it.": "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
        "If the first arm can't reach the target peg, it transfers the ring.": "transfer(first_arm, ring) ← ¬close_to(peg, first_arm)",
        # a reach done, and a limit reached, are unchanged ("it" is the arm the condition names)
        "If the first arm reaches the ring, it grasps it.": "grasp(first_arm, ring) ← reached(ring)",
        "The first arm lifts the tissue until the force can reach its maximum.": "lift(first_arm, tissue) U reached(max_force)",
    }
    assert_templates(analyzer, cases)


def test_an_arm_holding_a_thing_in_a_condition_is_the_held_state(analyzer: Analyzer) -> None:
    # "if the first arm holds the ring" was grasp(first_arm, ring), an action no planner reads as a
    # condition; the passive ("is held by the first arm") was already held(ring, first_arm)
    cases = {
        "If the first arm holds the ring, it moves to the peg.": "move(first_arm, peg) ← held(ring, first_arm)",
        "If the first arm is holding the ring, it moves to the peg.": "move(first_arm, peg) ← held(ring, first_arm)",
        "If the first arm has the ring, it moves to the peg.": "move(first_arm, peg) ← held(ring, first_arm)",
        "If the first arm has grasped the ring, it moves to the peg.": "move(first_arm, peg) ← held(ring, first_arm)",
        "If the first arm does not hold the ring, it waits.": "wait(first_arm) ← ¬held(ring, first_arm)",
        # any arm: someone holds it
        "If a gripper holds the ring, it moves to the peg.": "move(Agent, peg) ← held(ring)",
        "If no arm holds the ring, the first arm reaches it.": "reach(first_arm, ring) ← ¬held(ring)",
        # a camera that has a thing in view sees it
        "If the camera has the ring in view, the first arm reaches it.": "reach(first_arm, ring) ← visible(ring)",
    }
    assert_templates(analyzer, cases)


def test_an_arm_that_lets_a_thing_fall_releases_it(analyzer: Analyzer) -> None:
    # "lets the ring fall" was release(first_arm, fall) (the tagger's noun "ring fall"), and "lets
    # the ring fall onto the peg" was fall(first_arm, ring), an action no planner knows
    cases = {
        "The first arm lets the ring fall.": "release(first_arm, ring)",
        "The first arm lets the red ring slip.": "release(first_arm, ring)",
        "The first arm lets the ring fall onto the peg.": ["place(first_arm, ring)", "release(first_arm, ring)"],
        "Let the ring fall onto the peg.": ["place(Agent, ring)", "release(Agent, ring)"],
    }
    assert_templates(analyzer, cases)


def test_a_repeat_until_the_work_is_over_is_until_the_goal(analyzer: Analyzer) -> None:
    # these were ¬be(ring), ¬left(ring), complete(task), done(ring): atoms no planner knows
    cases = {
        "The procedure is repeated until no rings remain.": "repeat(procedure) U goal",
        "The procedure is repeated until no ring is left.": "repeat(procedure) U goal",
        "Repeat until the task is complete.": "repeat(procedure) U goal",
        "Repeat until all rings are done.": "repeat(procedure) U goal",
        # how it ends, when the text says it, stays; and an action's until is its own
        "Repeat until all rings are on their pegs.": "repeat(procedure) U on(ring, peg)",
        "The first arm lifts the tissue until it is done.": "lift(first_arm, tissue) U done(tissue)",
    }
    assert_templates(analyzer, cases)


def test_short_openings_and_a_pronoun_after_two_branches(analyzer: Analyzer) -> None:
    # "Once there, ..." and "In case of a collision, ..." had no step (the opening clause ran to
    # the end of the sentence); "When done" was the condition done, "If so" the condition so;
    # "Then, it grasps the ring" after an if/otherwise pair was the otherwise-branch's arm
    reach = "If the ring is visible, the first arm reaches the peg. "
    cases = {
        reach + "Once there, the gripper places the ring on the peg.": "○ place(Agent, ring)",
        reach + "Once at the peg, the first arm places the ring on it.": "○ place(first_arm, ring)",
        "In case of a collision, the first arm stops.": "wait(first_arm) ← collision",
        reach + "When done, the first arm opens.": "○ open(first_arm, gripper)",
        reach + "If so, the second arm waits.": "wait(second_arm) ← visible(ring)",
        reach + "If not, the second arm waits.": "wait(second_arm) ← ¬visible(ring)",
        "If the ring is close to the first arm, the first arm reaches it; otherwise, the second arm "
        "reaches it. Then, it grasps the ring.": "○ grasp(Agent, ring)",
        "If the ring is close to the first arm, the first arm reaches it. Otherwise, the second arm "
        "reaches it. Then, it grasps the ring.": "○ grasp(Agent, ring)",
        # one arm before: it is that arm
        "The first arm reaches the ring. Then, it grasps the ring.": "○ grasp(first_arm, ring)",
        # an arm with a gripper that opens opens its gripper
        "The second arm closes.": "close(second_arm, gripper)",
        # the verb left out: "does" is the action before it (it was do(second_arm))
        "If the ring is close to the first arm, the first arm reaches it; otherwise, the second arm does.": [
            "reach(first_arm, ring) ← close_to(ring, first_arm)",
            "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
        ],
        "The first arm grasps the ring. The second arm does too.": "grasp(second_arm, ring)",
    }
    assert_templates(analyzer, cases)


def test_reaching_for_a_thing_and_a_main_verb_read_as_a_noun_after_a_relative_clause(analyzer: Analyzer) -> None:
    # "reaches for it" was reach with no object; "the arm that holds the ring moves/NNS above the
    # target peg" was a scene (the relative clause took "ring moves" for a noun); "Go back to the
    # first step" was move(Agent, step)
    cases = {
        "If the ring is close to the first arm, the first arm reaches for it; otherwise, the second arm reaches for it.": [
            "reach(first_arm, ring) ← close_to(ring, first_arm)",
            "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
        ],
        "Then, the arm that holds the ring moves above the target peg.": "○ move(Agent, peg)",
        "Then, the arm that holds the ring moves over the target peg.": "○ move(Agent, peg)",
        "Go back to the first step until all rings are on their pegs.": "repeat(procedure) U on(ring, peg)",
        "Return to the beginning.": "repeat(procedure) U goal",
        # a place that is not a step stays a move
        "The arm goes back to the home position.": "move(Agent, home)",
    }
    assert_templates(analyzer, cases)


def test_dvrk_names_an_if_clause_that_swallowed_its_step_and_a_shared_subject(analyzer: Analyzer) -> None:
    # "If PSM1 can reach the ring, PSM1 moves/relcl to it; otherwise, PSM2 does": the parser made
    # the step a relative clause of "the ring", so it was part of the condition and "does" the
    # action of the sentence before; "... and cannot reach the target peg" (no subject of its own)
    # was ¬reached(peg); "the grasper opens" was open(Agent, grasper), which no planner knows
    setup = "The robot has three arms: PSM1 and PSM2 hold graspers, and the ECM holds the endoscope.\n\n"
    cases = {
        "If PSM1 can reach the ring, PSM1 moves to it; otherwise, PSM2 does.": [
            "move(first_arm, ring) ← close_to(ring, first_arm)",
            "move(second_arm, ring) ← ¬close_to(ring, first_arm)",
        ],
        "If PSM1 holds the ring and cannot reach the target peg, PSM1 hands the ring over to PSM2.": [
            "transfer(first_arm, ring) ← held(ring, first_arm) ∧ ¬close_to(peg, first_arm)"
        ],
        "Then, the grasper opens.": ["○ open(Agent, gripper)"],
        "Then, PSM2 opens.": ["○ open(second_arm, gripper)"],
        # a real relative clause, after a comma, stays one
        "The ring, which PSM1 holds, is red.": [],
    }
    assert_templates(analyzer, cases, setup)


def test_there_is_a_thing_somewhere_is_the_thing_there(analyzer: Analyzer) -> None:
    # "if there is a ring on the peg" was be(there, ring), and its "it" was "there":
    # extract(first_arm, there)
    cases = {
        "If there is a ring on the peg, the first arm extracts it.": "extract(first_arm, ring) ← on(ring, peg)",
        "If there is no ring on the target peg, the first arm places it.": "place(first_arm, ring) ← ¬placed(ring)",
        "If there is still a ring on a grey peg, the camera identifies it.": "identify(third_arm, ring) ← on(ring, peg)",
        "If there is a ring close to the first arm, the first arm reaches it.": "reach(first_arm, ring) ← close_to(ring, first_arm)",
        "If there is a collision, the first arm stops.": "wait(first_arm) ← be(collision)",
    }
    assert_templates(analyzer, cases)


def test_a_condition_that_leaves_out_the_arm_is_about_the_acting_arm(analyzer: Analyzer) -> None:
    # "if the target peg is out of reach" was out(peg, reach), "unreachable" ¬reachable(peg), and
    # "far away" ¬close_to(peg): atoms no planner knows, so the hand-over never planned
    cases = {
        "If the target peg is out of reach, the arm hands the ring over to the other arm.": "transfer(Agent, ring) ← ¬close_to(peg, Agent)",
        "If the target peg is unreachable, the gripper transfers the ring.": "transfer(Agent, ring) ← ¬close_to(peg, Agent)",
        "If the target peg is not reachable, the gripper transfers the ring.": "transfer(Agent, ring) ← ¬close_to(peg, Agent)",
        "If the target peg is far away, the gripper transfers the ring.": "transfer(Agent, ring) ← ¬close_to(peg, Agent)",
        "If the target peg is out of reach, the first arm transfers the ring.": "transfer(first_arm, ring) ← ¬close_to(peg, first_arm)",
        "If the target peg is not reachable by the first arm, the first arm transfers the ring.": "transfer(first_arm, ring) ← ¬close_to(peg, first_arm)",
        # "on the far side" was on(peg, side)
        "If the goal peg is on the far side, hand the ring over to the other arm.": "transfer(Agent, ring) ← ¬close_to(peg, Agent)",
        "If the ring is on the near side of the board, the first arm grasps it.": "grasp(first_arm, ring) ← close_to(ring, first_arm)",
        # the otherwise keeps the if-branch's arm
        "If the ring is close, the first arm reaches it; otherwise, the second arm reaches it.": [
            "reach(first_arm, ring) ← close_to(ring, first_arm)",
            "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
        ],
    }
    assert_templates(analyzer, cases)


def test_there_is_the_place_moved_to_before(analyzer: Analyzer) -> None:
    # "otherwise PSM2 moves there" was move(second_arm), which no planner knows; and the "it" of a
    # condition after its verb ("moves to the point if it is closer") was left unresolved
    cases = {
        "PSM1 moves to the point if it is closer to PSM1; otherwise PSM2 moves there.": [
            "move(first_arm, point) ← close_to(point, first_arm)",
            "move(second_arm, point) ← ¬close_to(point, first_arm)",
        ],
        "The first arm goes to the home position. Then, the second arm grasps the ring and goes there.": [
            "○ grasp(second_arm, ring)",
            "○ move(second_arm, home)",
        ],
        # the thing reached is a place too, and a wait there is still a wait
        "The first arm reaches the ring. Then the second arm goes there.": "○ move(second_arm, ring)",
        "The first arm moves to the peg and waits there.": ["move(first_arm, peg)", "wait(first_arm)"],
    }
    assert_templates(analyzer, cases)


def test_an_otherwise_that_leaves_out_its_verb_repeats_the_branch_before(analyzer: Analyzer) -> None:
    # "otherwise, the second arm" (and "else with arm 2") had no action: the branch was lost
    # without a word, and the plan never used the second arm
    cases = {
        "If the ring is close to the first arm, the first arm grasps it; otherwise, the second arm.": [
            "grasp(first_arm, ring) ← close_to(ring, first_arm)",
            "grasp(second_arm, ring) ← ¬close_to(ring, first_arm)",
        ],
        "Approach the ring with arm 1 if it is within its workspace, otherwise with arm 2.": [
            "reach(first_arm, ring) ← close_to(ring, first_arm)",
            "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
        ],
        "If the ring is close to the first arm, the first arm reaches it and grasps it; otherwise, the second arm.": [
            "reach(first_arm, ring) ← close_to(ring, first_arm)",
            "grasp(first_arm, ring) ← close_to(ring, first_arm)",
            "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
            "grasp(second_arm, ring) ← ¬close_to(ring, first_arm)",
        ],
        # a use-verb with no purpose, and "if not" (which the checker rewrites to "otherwise")
        "If the point is close to the first arm, the surgeon uses the first arm to reach it; if not, the second arm is used.": [
            "reach(first_arm, point) ← close_to(point, first_arm)",
            "reach(second_arm, point) ← ¬close_to(point, first_arm)",
        ],
        "If the point is close to the first arm, the first arm reaches it; otherwise, the surgeon uses the second arm.": [
            "reach(first_arm, point) ← close_to(point, first_arm)",
            "reach(second_arm, point) ← ¬close_to(point, first_arm)",
        ],
        # no arm named: nothing to repeat
        "If the ring is visible, the first arm grasps it; otherwise, nothing.": "grasp(first_arm, ring) ← visible(ring)",
    }
    assert_templates(analyzer, cases)


def test_sending_an_arm_home_and_an_arm_named_by_a_modifier(analyzer: Analyzer) -> None:
    # "send the arm back home" was send(Agent, arm), "Bring the arm back home" move(Agent) (the place
    # lost), "Move the camera there" place(Agent, camera); "outside the workspace of the holding arm"
    # was grasp(peg, Agent): the modifier "holding" read as the condition's verb
    cases = {
        "Open the gripper and send the arm back home.": ["open(Agent, gripper)", "move(Agent, home)"],
        "Send the first arm to the home position.": "move(first_arm, home)",
        "Bring the arm back home.": "move(Agent, home)",
        "The first arm returns home. Then, move the camera there.": "○ move(third_arm, home)",
        "If the destination peg is outside the workspace of the holding arm, pass the ring to the other arm.": "transfer(Agent, ring) ← ¬close_to(peg, Agent)",
        "If the target peg is out of reach of the arm holding the ring, the arm transfers the ring.": "transfer(Agent, ring) ← ¬close_to(peg, Agent)",
    }
    assert_templates(analyzer, cases)


def test_forceps_are_grippers_and_a_scope_is_a_camera(analyzer: Analyzer) -> None:
    setup = "Robot setup: arm 1 and arm 2 are fitted with Cadiere forceps; arm 3 carries the 30-degree scope.\n\n"
    doc = analyzer.analyze(setup + "Use the scope to locate the ring. Open the forceps of arm 1.")
    assert [a.instruments for a in doc.setup.arms] == [("forceps",), ("forceps",), ("scope",)]
    assert [ltl.unicode(a.template) for s in doc.sentences[-2:] for a in s.actions] == [
        "identify(third_arm, ring)",
        "open(first_arm, gripper)",
    ]


def test_a_main_clause_the_parser_hid_and_a_ring_lifted_from_its_peg(analyzer: Analyzer) -> None:
    # the first two were scenes (no step: the main verb hung on the condition's noun, or made its
    # conjunct); "the second arm waits" was extract(first_arm, wait); "lifted from its peg" was a
    # lift, and "can be reached with PSM1" reached(ring), which the planner reads as a reach done
    cases = {
        "In case the ring's peg is too far from the arm that holds it, the ring is handed to the other arm.": "transfer(Agent, ring) ← ¬close_to(peg, Agent)",
        "If the ring is on a peg, the first arm extracts it and the second arm waits.": [
            "extract(first_arm, ring) ← on(ring, peg)",
            "wait(second_arm) ← on(ring, peg)",
        ],
        "The ring is then lifted from its peg, unless it already lies on the board.": "○ (extract(Agent, ring) ← ¬on(ring, board))",
        "The first arm lifts the tissue from the board.": "lift(first_arm, tissue)",
        "If the ring cannot be reached with the first arm, the second arm reaches it.": "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
    }
    assert_templates(analyzer, cases)
    # (its "it" is the nearer peg: the pipeline has no types to prefer the ring a transfer takes)
    doc = analyzer.analyze(THREE_ARMS + "If the ring is close and the peg is far, the first arm transfers it.")
    (act,) = doc.sentences[-1].actions
    assert doc.sentences[-1].kind == "procedural" and (act.action, act.agent) == ("transfer", "first_arm")
    assert ltl.unicode(act.condition) == "close_to(ring, first_arm) ∧ ¬close_to(peg, first_arm)"


def test_an_imperative_before_an_until_and_a_force_that_gets_too_high(analyzer: Analyzer) -> None:
    # the first was a scene: the parser hung "Raise" on the until clause's "reached"; "gets too
    # high" was high(force), and "the region of interest with the endoscope" was region
    cases = {
        "Raise the flap until the ROI is uncovered, the maximum height is reached or the force gets too high.": "lift(Agent, flap) U (visible(roi) ∨ reached(max_height) ∨ reached(max_force))",
        "The first arm lifts the flap until the force is too high.": "lift(first_arm, flap) U reached(max_force)",
        "Locate the region of interest with the endoscope.": "identify(third_arm, roi)",
        # a high force, not too high, is what it says
        "If the force is high, the first arm waits.": "wait(first_arm) ← high(force)",
    }
    assert_templates(analyzer, cases)


def test_an_inverted_condition_is_an_if(analyzer: Analyzer) -> None:
    # "Should the ROI still be covered, pull the flap" was a scene (no step), then, once the step
    # was found, a pull with no condition
    cases = {
        "The first arm lifts the flap. Should the ROI still be covered, pull the flap towards the middle.": "pull(Agent, flap) ← ¬visible(roi)",
        "Should the ROI still be covered, pull the flap. Should it remain covered, let go of the flap and choose another point.": [
            "release(Agent, flap) ← ¬visible(roi)",
            "select(Agent, point) ← ¬visible(roi)",
        ],
        "Should the ring be on a peg, the first arm extracts it.": "extract(first_arm, ring) ← on(ring, peg)",
        "The camera should identify the ring.": "identify(third_arm, ring)",
    }
    assert_templates(analyzer, cases)


def test_step_labels_an_arm_closest_to_a_thing_and_a_ring_sitting_on_a_peg(analyzer: Analyzer) -> None:
    # "Step 4: If ..." was a scene (the label in the parse); "The arm closest to the ring moves
    # towards it" was grasp(Agent, move) (the tagger's noun "ring moves"); "is sitting on a peg"
    # was sit(ring, peg)
    cases = {
        "Step 4: If the target peg cannot be reached by the first arm, it passes the ring to the other arm.": "transfer(first_arm, ring) ← ¬close_to(peg, first_arm)",
        "The arm closest to the ring moves towards it and picks it up.": ["move(Agent, ring)", "grasp(Agent, ring)"],
        "If the ring is sitting on a peg, the first arm extracts it.": "extract(first_arm, ring) ← on(ring, peg)",
        "If the ring is still lying on the board, the first arm grasps it.": "grasp(first_arm, ring) ← on(ring, board)",
    }
    assert_templates(analyzer, cases)


def test_a_condition_restated_by_it_is_not_or_the_case(analyzer: Analyzer) -> None:
    # "if it is not" was ¬be(ring) and "if this is not the case" ¬be(ring, case): conditions that
    # no planner knows. They restate the condition before, in the sentence or the one before
    cases = {
        "PSM1 approaches the ring when it is within its reach; if it is not, PSM2 approaches the ring instead.": [
            "reach(first_arm, ring) ← close_to(ring, first_arm)",
            "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
        ],
        "If the ring is close to the first arm, the first arm reaches it. If this is not the case, the second arm reaches it.": "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
        "If the ring is not on a peg, the first arm grasps it; if it isn't, the second arm extracts it.": [
            "grasp(first_arm, ring) ← ¬on(ring, peg)",
            "extract(second_arm, ring) ← on(ring, peg)",
        ],
        # "if so" in the same sentence is its if, not the sentence before's
        "The camera identifies the ring. If the ring is on a peg, the arm reaches it; if so, the arm extracts it.": [
            "reach(Agent, ring) ← on(ring, peg)",
            "extract(Agent, ring) ← on(ring, peg)",
        ],
        "If the ring is there, the arm grasps it.": "grasp(Agent, ring) ← be(ring)",
    }
    assert_templates(analyzer, cases)


def test_a_time_in_a_condition_a_home_pose_and_the_arm_nearer_to_a_thing(analyzer: Analyzer) -> None:
    # "still not visible after that" was ¬visible(area, that); "its home pose" was move(pose);
    # "The instrument arm that is nearer to the point goes to it" went to the edge of the sentence
    # before; "The arm that holds the ring moves to the peg and releases it" lost its release (the
    # parser's "releases" was a second verb of "holds")
    pick = "First, the camera arm picks a grasping point on the free edge of the tissue. "
    cases = {
        "If the region of interest is still not visible after that, the arm lets go of the tissue.": "release(Agent, tissue) ← ¬visible(roi)",
        "Afterwards the first arm returns to its home pose.": "○ move(first_arm, home)",
        pick + "The instrument arm that is nearer to the point goes to it.": "move(Agent, point)",
        pick + "The arm closest to the point moves towards it.": "move(Agent, point)",
        "The arm that holds the ring moves to the peg and releases it.": ["move(Agent, peg)", "release(Agent, ring)"],
    }
    assert_templates(analyzer, cases)


def test_else_or_else_and_alternatively_are_otherwise(analyzer: Analyzer) -> None:
    # a clause opened by "Else" or "Alternatively" was a scene with no step (a region as an if's),
    # "or else" lost its negation, and "..., else with arm 2" read as ¬close_to ∧ close_to
    first = "If the first arm can reach the ring, the first arm grasps it. "
    cases = {
        first + "Else the second arm grasps it.": "grasp(second_arm, ring) ← ¬close_to(ring, first_arm)",
        first + "Alternatively, the second arm grasps it.": "grasp(second_arm, ring) ← ¬close_to(ring, first_arm)",
        "If the ring is close to the first arm, the first arm grasps it; or else the second arm grasps it.": [
            "grasp(first_arm, ring) ← close_to(ring, first_arm)",
            "grasp(second_arm, ring) ← ¬close_to(ring, first_arm)",
        ],
        "Approach the ring with arm 1 if it is within its workspace, else with arm 2.": [
            "reach(first_arm, ring) ← close_to(ring, first_arm)",
            "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
        ],
        "The camera identifies something else.": "identify(third_arm, something)",
    }
    assert_templates(analyzer, cases)


def test_a_condition_on_the_arm_holding_the_ring_is_about_that_arm(analyzer: Analyzer) -> None:
    # the subject's own verb was the condition: ¬held(ring, Agent) for "If the arm holding the
    # ring cannot reach the target peg", held(ring, Agent) for "... is far from the target peg",
    # and "it" the arm of the sentence before
    before = "The first arm grasps the ring. "
    cases = {
        before
        + "If the arm holding the ring cannot reach the target peg, it hands the ring to the other arm.": "transfer(Agent, ring) ← ¬close_to(peg, Agent)",
        before
        + "If the arm that holds the ring is far from the target peg, it hands the ring to the other arm.": "transfer(Agent, ring) ← ¬close_to(peg, Agent)",
        "If the arm holding the ring is not close to the target peg, the ring is handed to the other arm.": "transfer(Agent, ring) ← ¬close_to(peg, Agent)",
    }
    assert_templates(analyzer, cases)


def test_a_thing_carried_to_a_place_and_dropped_there(analyzer: Analyzer) -> None:
    # "carries the ring to the target peg" was move(ring), a move to where the ring was; "The ring
    # is carried to the target peg" was a scene (carrying as a state); "... and dropped onto it"
    # (the tagger's past tense) a release of "it" with no place; "... and drops it" a release in
    # the air
    cases = {
        "The first arm carries the ring to the target peg.": "move(first_arm, peg)",
        "The first arm brings the ring over the target peg.": "move(first_arm, peg)",
        "The ring is carried to the target peg and dropped onto it.": [
            "move(Agent, peg)",
            "place(Agent, ring)",
            "release(Agent, ring)",
        ],
        "The first arm grasps the ring. It carries it above the target peg and drops it.": [
            "move(first_arm, peg)",
            "place(first_arm, ring)",
            "release(first_arm, ring)",
        ],
        "The ring is lifted and dropped onto the peg.": [
            "lift(Agent, ring)",
            "place(Agent, ring)",
            "release(Agent, ring)",
        ],
        "The ring is grasped by the first arm and then lifted.": ["grasp(first_arm, ring)", "○ lift(first_arm, ring)"],
        # a move towards a place keeps its object: the tissue task's pull
        "The first arm brings the tissue towards the centre.": "move(first_arm, tissue)",
        "The first arm drops the ring.": "release(first_arm, ring)",
        # a thing that moves of itself is where things end up, no step ("Each must go to the peg of
        # its colour" had planned as a move no arm could do)
        "The ring goes to the peg of its colour.": [],
        "The flap moves up.": [],
        "The robot moves the first arm to the ring.": "move(first_arm, ring)",
        "PSM1 moves to the ring.": "move(first_arm, ring)",
    }
    assert_templates(analyzer, cases)


def test_an_imperative_after_an_in_case_clause_is_the_step(analyzer: Analyzer) -> None:
    # the "in case" clause ran on over the imperative after its comma: the if-branch was lost, and
    # the otherwise read ¬(close_to(ring, first_arm) ∧ move(first_arm))
    cases = {
        "In case the ring is near PSM1, move PSM1 to the ring; otherwise move PSM2 to it.": [
            "move(first_arm, ring) ← close_to(ring, first_arm)",
            "move(second_arm, ring) ← ¬close_to(ring, first_arm)",
        ],
        "In case the ring is on a peg, lift it off the peg.": "extract(Agent, ring) ← on(ring, peg)",
    }
    assert_templates(analyzer, cases)


def test_arms_named_by_letters(analyzer: Analyzer) -> None:
    # "Arm A and arm B hold graspers" docked nothing, and "arm A grasps it" had no agent
    setup = "The robot has three arms. Arm A and arm B hold graspers; arm C holds the camera.\n\n"
    cases = {
        "If the ring is close to arm A, arm A grasps it; otherwise, arm B grasps it.": [
            "grasp(first_arm, ring) ← close_to(ring, first_arm)",
            "grasp(second_arm, ring) ← ¬close_to(ring, first_arm)",
        ],
        "Arms A and B wait.": "wait(first_arm) ∧ wait(second_arm)",
        "The camera identifies the ring.": "identify(third_arm, ring)",
        "Move the arm a few millimetres up.": "move(Agent)",
    }
    assert_templates(analyzer, cases, setup)


def test_a_participle_subject_pull_up_off_as_long_as_both_and_a_where_clause(analyzer: Analyzer) -> None:
    # "The arm now holding the ring moves ..." was grasp(Agent, move) (the tagger's noun "moves");
    # "pulls it up off the peg" a lift, not an extract; "as long as the ROI is hidden and the
    # maximum force is not reached" an unconditional lift and ¬reach(Agent, max_force) U ...; "both
    # arms meet at the hand-off position, where the ring is passed to the idle arm" was
    # identify(first_arm) ∧ identify(second_arm) (WordNet's "meet"), and the hand-over lost
    cases = {
        "The arm now holding the ring moves to the target peg and places the ring on it.": [
            "move(Agent, peg)",
            "place(Agent, ring)",
        ],
        "If the ring is on a peg, the arm pulls it up off the peg.": "extract(Agent, ring) ← on(ring, peg)",
        "The first arm lifts the ring up.": "lift(first_arm, ring)",
        "It lifts the flap as long as the region of interest is hidden and the maximum force is not reached.": "lift(Agent, flap) U (visible(roi) ∨ reached(max_force))",
        "If the target peg is too far away from the arm, both arms meet at the hand-off position, where the ring is passed to the idle arm.": [
            "move(first_arm, handoff) ∧ move(second_arm, handoff) ← ¬close_to(peg, Agent)",
            "transfer(Agent, ring) ← ¬close_to(peg, Agent)",
        ],
        "The camera identifies the peg where the ring lies.": "identify(third_arm, peg)",
    }
    assert_templates(analyzer, cases)


def test_a_condition_that_says_what_shows_and_a_subject_joined_to_the_object(analyzer: Analyzer) -> None:
    # "If that does not expose the target region" was ¬retract(that, region) ("expose" read as
    # the retraction), and "... opens its jaws and the ECM picks a new grasping point" lost the
    # pick (the parser joined "the ECM" to "its jaws")
    cases = {
        "If that does not expose the region of interest, the first arm opens its gripper and the camera picks a new grasping point.": [
            "open(first_arm, gripper) ← ¬visible(roi)",
            "select(third_arm, point) ← ¬visible(roi)",
        ],
        "If the lift does not reveal the region of interest, the first arm releases the tissue.": "release(first_arm, tissue) ← ¬visible(roi)",
        "The first arm grasps the ring and the peg.": "grasp(first_arm, ring) ∧ grasp(first_arm, peg)",
    }
    assert_templates(analyzer, cases)


def test_whichever_arm_is_closer_does_the_step(analyzer: Analyzer) -> None:
    # a scene with no step: the parser made the free relative's "is" the root
    pick = "First, the camera arm picks a grasping point on the free edge of the tissue. "
    cases = {
        "Whichever arm is closer to the ring grasps it.": "grasp(Agent, ring)",
        pick + "Whichever arm is closer to the point moves to it.": "move(Agent, point)",
        "Whichever arm is closer grasps the ring.": "grasp(Agent, ring)",
    }
    assert_templates(analyzer, cases)


def test_stopping_when_ends_the_action_before(analyzer: Analyzer) -> None:
    # "and stops when" made the lift conditional (lift ← visible(roi)), "; it stops as soon as" a
    # wait after the lift, and ", stopping when" lost the condition
    cases = {
        "The first arm lifts the flap and stops when the ROI is visible.": "lift(first_arm, flap) U visible(roi)",
        "The first arm lifts the flap; it stops as soon as the ROI can be seen, or when the force limit is "
        "reached.": "lift(first_arm, flap) U (visible(roi) ∨ reached(max_force))",
        "The first arm lifts the flap, stopping when the ROI is visible.": "lift(first_arm, flap) U visible(roi)",
        "The first arm raises the flap and stops lifting once the maximum height is reached.": (
            "lift(first_arm, flap) U reached(max_height)"
        ),
        # a stop with no action before it is still a step of its own
        "The first arm stops when the force is too high.": "wait(first_arm) ← reached(max_force)",
    }
    assert_templates(analyzer, cases)
    doc = analyzer.analyze(THREE_ARMS + "The first arm lifts the flap and stops when the ROI is visible.")
    stop = doc.sentences[-1].actions[0].roles["ARGM-TMP"]
    assert stop.text == "stops when the ROI is visible"  # the span is the text as written


def test_going_to_a_point_chosen_on_the_flap_goes_to_the_point(analyzer: Analyzer) -> None:
    # "goes to it" went to the flap: where the chosen point lies was taken as a place to go to
    cases = {
        "The camera chooses a point on the flap. The first arm goes to it.": "move(first_arm, point)",
        "The camera selects a grasping point on the flap. Then, the second arm moves to it.": "○ move(second_arm, point)",
    }
    assert_templates(analyzer, cases)


def test_if_that_fails_is_the_condition_before_still_holding(analyzer: Analyzer) -> None:
    # "if even that fails" was fail(that); a second "if so" in a row was the word "so"
    pull = "If the ROI is still covered, the first arm pulls the flap toward its centre. "
    cases = {
        pull + "If even that fails, the arm opens its gripper.": "open(Agent, gripper) ← ¬visible(roi)",
        pull + "If this does not work, the second arm waits.": "wait(second_arm) ← ¬visible(roi)",
        pull + "If that works, the camera finds the ring.": "identify(third_arm, ring) ← visible(roi)",
        pull + "If so, the second arm waits. If so, the first arm waits.": "wait(first_arm) ← ¬visible(roi)",
    }
    assert_templates(analyzer, cases)


def test_a_ring_that_starts_on_a_peg_is_on_it(analyzer: Analyzer) -> None:
    # "if the ring starts on a peg" was start(ring, peg), which no planner knows
    cases = {
        "If the ring starts on a peg, the arm extracts it.": "extract(Agent, ring) ← on(ring, peg)",
        "If the ring begins on the board, the first arm grasps it.": "grasp(first_arm, ring) ← on(ring, board)",
        "If the lift starts, the camera waits.": "wait(third_arm) ← start(lift)",
    }
    assert_templates(analyzer, cases)


def test_a_for_each_heading_repeats_the_procedure(analyzer: Analyzer) -> None:
    # "For each ring:" over a list of steps was a heading with no step
    for heading in ("For each ring:", "For every ring:", "For all rings:", "For the remaining rings:"):
        doc = analyzer.analyze(THREE_ARMS + heading + "\n- The camera finds the ring.")
        first = doc.sentences[-2]
        assert first.kind == "procedural", heading
        assert [ltl.unicode(a.template) for a in first.actions] == ["repeat(procedure) U goal"], heading
        assert doc.text[first.actions[0].verb_span.start : first.actions[0].verb_span.end] == "For"
    # a sentence that goes on after its "for each" is the repeat and its first step (it had been
    # the step alone: test_a_for_each_before_the_first_step_repeats_the_steps)
    cases = {"For each ring, the camera finds the ring.": ["repeat(procedure) U goal", "identify(third_arm, ring)"]}
    assert_templates(analyzer, cases)


def test_an_obligation_in_other_words_is_the_step_it_asks_for(analyzer: Analyzer) -> None:
    # "needs to", "is to", "is required to" made the sentence descriptive, with no step (only
    # "has to" was read); the checker flags each as a modal
    assert_templates(
        analyzer,
        {
            "The first arm needs to grasp the ring.": "grasp(first_arm, ring)",
            "The camera is to locate the ring first.": "identify(third_arm, ring)",
            "The first arm is required to reach the ring.": "reach(first_arm, ring)",
            "The ring is to be placed on the peg by the second arm.": "place(second_arm, ring)",
            "The ring needs to be grasped by the first arm.": "grasp(first_arm, ring)",
        },
    )
    doc = analyzer.analyze(THREE_ARMS + "The goal is to place the rings on their pegs.")
    assert doc.sentences[-1].kind == "descriptive" and not doc.sentences[-1].actions


def test_starting_by_doing_a_thing_is_doing_it(analyzer: Analyzer) -> None:
    # "starts by grasping the ring" was start(first_arm), the grasp lost
    assert_templates(
        analyzer,
        {
            "The first arm starts by grasping the ring.": "grasp(first_arm, ring)",
            "Begin by locating the ring with the camera.": "identify(third_arm, ring)",
        },
    )


def test_pointing_a_tool_at_a_thing_acts_on_the_thing(analyzer: Analyzer) -> None:
    # "points the camera at the rings" was select(third_arm, camera); "aims its endoscope at the
    # ring" was grasp(third_arm, endoscope) ("aim" is "take" in WordNet)
    assert_templates(
        analyzer,
        {
            "The third arm points the camera at the rings.": "identify(third_arm, ring)",
            "The camera arm aims its camera at the ring.": "identify(third_arm, ring)",
        },
    )


def test_an_arm_moving_its_own_tool_somewhere_goes_there(analyzer: Analyzer) -> None:
    # "moves its gripper to the ring" was move(first_arm, gripper), a move to its own tool
    assert_templates(
        analyzer,
        {
            "The first arm moves its gripper to the ring.": "move(first_arm, ring)",
            "The first arm brings the gripper to the ring.": "move(first_arm, ring)",
            "The second arm moves the ring to the centre.": "move(second_arm, centre)",
        },
    )


def test_a_verb_the_tagger_took_for_a_noun_after_a_modified_arm(analyzer: Analyzer) -> None:
    # "the arm holding the ring moves/NNS over the peg": the move was lost; "whichever arm is closer
    # to that ring moves/NNS to it and closes ...": the move was lost, or (with "the ring") the close
    assert_templates(
        analyzer,
        {
            "The arm holding the ring moves over the target peg and lowers the ring onto it.": [
                "move(Agent, peg)",
                "place(Agent, ring)",
            ],
            "Whichever gripper arm is closer to that ring moves to it and closes its gripper.": [
                "move(Agent, ring)",
                "close(Agent, gripper)",
            ],
            "Whichever gripper arm is closer to the ring moves to it and closes its gripper.": [
                "move(Agent, ring)",
                "close(Agent, gripper)",
            ],
        },
    )


def test_going_back_to_a_lettered_step_repeats(analyzer: Analyzer) -> None:
    # "Go back to a) until ..." was move(Agent, a) U ..., "to step a" a move with no object
    assert_templates(
        analyzer,
        {
            "Go back to a) until every ring is on its target peg.": "repeat(procedure) U placed(ring)",
            "Go back to step a until every ring is on its target peg.": "repeat(procedure) U placed(ring)",
            "Return to step (a) until every ring is on its peg.": "repeat(procedure) U on(ring, peg)",
        },
    )


def test_more_ways_to_say_a_step(analyzer: Analyzer) -> None:
    cases = {
        # "; raising stops once X, or once Y" ends the lift (it was a lift with no until, then ○)
        "The first arm raises the tissue slowly; raising stops once the region of interest can be seen, "
        "or once the gripper reaches its height limit.": "lift(first_arm, tissue) U (visible(roi) ∨ reached(max_height))",
        # closing on a thing after a passive grasps it, by the gripper's arm, and "it" is no gripper
        # (it was close(Agent, ring), then grasp(Agent, gripper))
        "The first gripper is brought to the ring and closes on it.": [
            "move(first_arm, ring)",
            "grasp(first_arm, ring)",
        ],
        # carried to a place, and a procedure carried out again (they were grasp, move(Agent, step))
        "The first arm takes the ring over to the target peg.": "move(first_arm, peg)",
        "These steps are carried out again for the remaining rings.": "repeat(procedure) U goal",
        # the passive of pointing a tool (it was select(Agent, camera))
        "The camera is pointed at the ring.": "identify(third_arm, ring)",
        # an agentless passive that chooses one thing is a step (it was a scene sentence)
        "A grasp site is picked.": "select(Agent, point)",
    }
    assert_templates(analyzer, cases)
    doc = analyzer.analyze(THREE_ARMS + "Four rings are selected for the task. A ring is placed on each peg.")
    assert [s.kind for s in doc.sentences[-2:]] == ["descriptive", "descriptive"]


def test_steps_done_again_repeat_the_procedure(analyzer: Analyzer) -> None:
    # "This is done again until ..." was do(Agent, this) U ..., which no planner knows; an arm that
    # does it again does its own action before once more (it was do(first_arm, step))
    assert_templates(
        analyzer,
        {
            "This is done again until the ROI can be seen.": "repeat(procedure) U visible(roi)",
            "Do this again until all rings are on their pegs.": "repeat(procedure) U on(ring, peg)",
            "Perform these steps again until the ROI is visible.": "repeat(procedure) U visible(roi)",
            "The same is done until every ring is placed.": "repeat(procedure) U placed(ring)",
        },
    )
    doc = analyzer.analyze(THREE_ARMS + "The first arm grasps the ring. The second arm does it again.")
    assert ltl.unicode(doc.sentences[-1].actions[0].template) == "grasp(second_arm, ring)"


def test_plural_gripper_arms_and_the_side_of_an_arm(analyzer: Analyzer) -> None:
    # "Both gripper arms return/NN to their home positions" was a scene (and "positions" its verb);
    # "the gripper arms" were one arm left to the planner; "on its side" was on(point, side)
    assert_templates(
        analyzer,
        {
            "Both gripper arms return to their home positions.": "move(first_arm, home) ∧ move(second_arm, home)",
            "The gripper arms return to their home positions.": "move(first_arm, home) ∧ move(second_arm, home)",
            "Both gripper arms go home.": "move(first_arm, home) ∧ move(second_arm, home)",
            "The first arm approaches the point if the point lies on its side; else the second arm approaches it.": [
                "reach(first_arm, point) ← close_to(point, first_arm)",
                "reach(second_arm, point) ← ¬close_to(point, first_arm)",
            ],
            "If the ring is on the side of the second arm, the second arm grasps it.": (
                "grasp(second_arm, ring) ← close_to(ring, second_arm)"
            ),
            # how a ring lies is no place
            "If the ring is on its side, the camera finds it.": "identify(third_arm, ring) ← on(ring, side)",
        },
    )


def test_going_on_where_a_condition_where_it_started_and_the_arm_of_a_condition(analyzer: Analyzer) -> None:
    # "The task goes on until ..." was a move to nowhere (or a scene); "carries on lifting" was
    # move(Agent, flap); "Where X, it ..." lost its condition; "to where it started" had no place;
    # a subject "it" after a condition that names one arm had no agent
    assert_templates(
        analyzer,
        {
            "The task goes on until every ring is on its peg.": "repeat(procedure) U on(ring, peg)",
            "The procedure carries on until every ring is placed.": "repeat(procedure) U placed(ring)",
            "The first arm goes on to the peg.": "move(first_arm, peg)",
            # "Keep going" was move(Agent) U ...; "Pull the flap upward" a pull, which needs a lift first
            "Keep going until the target structure can be seen.": "repeat(procedure) U visible(structure)",
            "Keep going home.": "move(Agent, home)",
            # an arm's number as a word, but not "both" ("arms both" is no second arm)
            "Arm one grasps the ring.": "grasp(first_arm, ring)",
            "The arms both open their grippers.": "open(Agent, gripper)",
            "The first arm pulls the tissue upwards until the ROI is visible.": "lift(first_arm, tissue) U visible(roi)",
            # the goal peg is the target peg (it was close_to(goal, ...))
            "If the goal peg is out of reach of the first arm, it hands the ring over.": (
                "transfer(first_arm, ring) ← ¬close_to(peg, first_arm)"
            ),
            "The arm carries on lifting the flap until the ROI is visible.": "lift(Agent, flap) U visible(roi)",
            "Where the target peg is too far for the first arm, it passes the ring to the second arm.": (
                "transfer(first_arm, ring) ← ¬close_to(peg, first_arm)"
            ),
            "If the ring is close to the first arm, it grasps the ring.": "grasp(first_arm, ring) ← close_to(ring, first_arm)",
            "The first arm places the ring where the peg is.": "place(first_arm, ring)",
            "Then the first arm moves back to where it started.": "○ move(first_arm, home)",
            # "holding it" was the root, so the step had been grasp(Agent) beside the lift
            "If the ring is on a peg, the arm holding it lifts it off.": "extract(Agent, ring) ← on(ring, peg)",
            "The first arm goes back to its start position.": "move(first_arm, home)",
        },
    )


def test_the_psm_as_a_word_is_an_arm(analyzer: Analyzer) -> None:
    # "The PSM now holding the ring puts it on the peg and lets go" was grasp(Agent, ring) alone: the
    # parser read "PSM" as a name and "holding" as the verb
    dvrk = "The robot is a dVRK. PSM1 and PSM2 hold graspers, and the ECM holds the endoscope.\n\n"
    assert_templates(
        analyzer,
        {
            "The PSM now holding the ring puts it on the peg and lets go.": ["place(Agent, ring)", "release(Agent)"],
            "Both PSMs open their grippers.": "open(first_arm, gripper) ∧ open(second_arm, gripper)",
        },
        setup=dvrk,
    )


def test_hyphenated_psm_names_and_an_arm_that_picks_a_thing(analyzer: Analyzer) -> None:
    # "PSM-1" read as "arm-1" (the acronym "PSM" was taken for the word "arm"), so the setup had the
    # ECM alone, as its first arm; and "PSM-1 picks the ring" was a select, which only the camera does
    dvrk = "Set-up: the dVRK has PSM-1 and PSM-2, each with a gripper, and an ECM carrying the endoscope.\n\n"
    doc = analyzer.analyze(dvrk + "The ECM spots a ring.")
    assert [(a.id, a.names, a.instruments) for a in doc.setup.arms] == [
        ("first_arm", ("PSM-1",), ("gripper",)),
        ("second_arm", ("PSM-2",), ("gripper",)),
        ("third_arm", ("ECM",), ("endoscope",)),
    ]
    assert_templates(
        analyzer,
        {
            "PSM-1 picks the ring if it is nearer to PSM-1; if not, PSM-2 picks it.": [
                "grasp(first_arm, ring) ← close_to(ring, first_arm)",
                "grasp(second_arm, ring) ← ¬close_to(ring, first_arm)",
            ],
            "The ECM picks a ring.": "select(third_arm, ring)",
            "The gripper picks the ring.": "grasp(Agent, ring)",
        },
        setup=dvrk,
    )


def test_an_imperative_before_a_semicolon_and_a_stop_that_ends_the_step_before(analyzer: Analyzer) -> None:
    # "Grasp the ring; if ..." lost the grasp (the parser hung it on "extract"); "; stop when" and
    # "Stop when ..." after a step were a wait (the lift was done once), and the list after "when"
    # took its first condition alone (a reach of the force limit)
    assert_templates(
        analyzer,
        {
            "Grasp the ring; if it is on a peg, extract it.": [
                "grasp(Agent, ring)",
                "extract(Agent, ring) ← on(ring, peg)",
            ],
            "Lift the tissue; stop when the ROI is visible.": "lift(Agent, tissue) U visible(roi)",
            "Pull the flap upward. Stop when the ROI is visible.": "lift(Agent, flap) U visible(roi)",
            "The gripper lifts the tissue. It stops when the maximum height is reached, the maximum force is reached"
            " or the region of interest is visible.": (
                "lift(Agent, tissue) U (reached(max_height) ∨ reached(max_force) ∨ visible(roi))"
            ),
            # a stop with no step of its arm before it is a wait, as written
            "The first arm lifts the tissue. The second arm stops once the ROI is visible.": (
                "wait(second_arm) ← visible(roi)"
            ),
            "Stop when the ROI is visible.": "wait(Agent) ← visible(roi)",
            # a stop its condition opens ("○ (wait(Agent) ← visible(roi))" after the lift)
            "The grasper lifts the flap. As soon as the region of interest is visible, it stops lifting.": (
                "lift(Agent, flap) U visible(roi)"
            ),
            "As soon as the region of interest is visible, the first arm stops.": "○ (wait(first_arm) ← visible(roi))",
            "The first arm lifts the flap. Then, it stops when the ROI is visible.": "○ (lift(first_arm, flap) U visible(roi))",
            "Then, the first arm stops when the ROI is visible.": "○ (wait(first_arm) ← visible(roi))",
        },
    )
    doc = analyzer.analyze(THREE_ARMS + "Pull the flap upward. Stop when the ROI is visible.")
    stop = doc.sentences[-1].actions[0]
    assert (stop.verb, stop.verb_span.text) == ("stop", "Stop")


def test_a_late_otherwise_a_second_end_of_an_until_and_conditions_after_their_verb(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # the otherwise at the end opened a part of its own: the second reach had no condition
            "The first arm reaches the point if it is close to the first arm; the second arm reaches it otherwise.": [
                "reach(first_arm, point) ← close_to(point, first_arm)",
                "reach(second_arm, point) ← ¬close_to(point, first_arm)",
            ],
            # "unless ... first" was a condition: lift U (visible ∧ reached) ← ¬reached
            "The first arm lifts the tissue until the ROI is visible, unless the maximum force is reached first.": (
                "lift(first_arm, tissue) U (visible(roi) ∨ reached(max_force))"
            ),
            "The first arm lifts the flap unless the force is too high.": "lift(first_arm, flap) ← ¬reached(max_force)",
            # a condition after its verb went to the next verb; the step after a condition of the peg
            # was a part of it (∧ place(peg)), and "puts it on the peg" put the peg
            "The first arm extracts the ring if it is on a peg and passes it to the second arm.": [
                "extract(first_arm, ring) ← on(ring, peg)",
                "transfer(first_arm, ring)",
            ],
            "The first arm grabs the ring, extracts it if it is on a peg, passes it to the second arm if the peg is"
            " far away, and puts it on the peg.": [
                "grasp(first_arm, ring)",
                "extract(first_arm, ring) ← on(ring, peg)",
                "transfer(first_arm, ring) ← ¬close_to(peg, first_arm)",
                "place(first_arm, ring)",
            ],
            "The first arm grasps the ring. If the peg is far, the first arm puts it on the peg.": (
                "place(first_arm, ring) ← ¬close_to(peg, first_arm)"
            ),
            # a condition that opens the next clause stays that clause's
            "The camera identifies the ring and if it is close to the first arm, the first arm grasps it.": [
                "identify(third_arm, ring)",
                "grasp(first_arm, ring) ← close_to(ring, first_arm)",
            ],
        },
    )


def test_a_noun_the_parser_joined_to_the_verb_is_joined_to_its_object(analyzer: Analyzer) -> None:
    # "the peg" hung on "locate" as its conjunct, and the peg was not located
    assert_templates(
        analyzer,
        {
            "Using the camera, locate a ring and the peg it must go to.": (
                "identify(third_arm, ring) ∧ identify(third_arm, peg)"
            ),
        },
    )


def test_numbered_steps_after_a_joining_word_are_repeated_not_stepped(analyzer: Analyzer) -> None:
    # "steps" was read as a verb: step(Agent), which no planner knows, beside the repeat
    assert_templates(
        analyzer,
        {
            "If the ROI is still hidden after that, the gripper releases the tissue, and steps 1 to 5 are repeated"
            " with a new point.": [
                "release(Agent, tissue) ← ¬visible(roi)",
                "repeat(procedure) U goal ← ¬visible(roi)",
            ],
            "Steps 1 to 5 are repeated.": "repeat(procedure) U goal",
        },
    )


def test_sides_of_the_board_arms_named_by_side_off_a_peg_and_a_thing_that_ends_somewhere(analyzer: Analyzer) -> None:
    sided = (
        "Robot setup: the first arm (left) and the second arm (right) each hold a gripper, and the third arm"
        " holds the camera.\n\n"
    )
    doc = analyzer.analyze(sided + "The camera finds a ring.")
    assert [a.names for a in doc.setup.arms] == [("left arm",), ("right arm",), ()]
    assert_templates(
        analyzer,
        {
            # on(ring, side) and on(peg, side), which no planner knows; the right gripper was no arm
            "If the ring is on the left side, the left gripper reaches it; otherwise the right gripper reaches it.": [
                "reach(first_arm, ring) ← close_to(ring, first_arm)",
                "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
            ],
            "If the target peg is on the other side of the board, the first arm hands the ring to the second arm.": (
                "transfer(first_arm, ring) ← ¬close_to(peg, first_arm)"
            ),
            # a lift: "off" hangs on the particle "up"
            "The first arm pulls the ring up and off the peg.": "extract(first_arm, ring)",
        },
        setup=sided,
    )
    # a wait of the ring (wait(Agent, peg)), a step in the scene
    doc = analyzer.analyze(THREE_ARMS + "Four rings sit on pegs. Each ring must end on the peg of its colour.")
    assert [s.kind for s in doc.sentences[-2:]] == ["descriptive", "descriptive"]


def test_a_when_clause_the_parser_hung_on_a_place_and_a_list_after_a_relative_subject(analyzer: Analyzer) -> None:
    dvrk = "Three arms are available: PSM1 and PSM2 carry grippers, and the ECM carries the camera.\n\n"
    assert_templates(
        analyzer,
        {
            # "when it can reach it" was a relative clause of "the point": no condition at all
            "PSM1 goes to the point when it can reach it; PSM2 goes there otherwise.": [
                "move(first_arm, point) ← close_to(point, first_arm)",
                "move(second_arm, point) ← ¬close_to(point, first_arm)",
            ],
        },
        setup=dvrk,
    )
    assert_templates(
        analyzer,
        {
            # the ring was the subject of "approaches", a clause of "holds": the reach was lost
            "The arm that holds the ring approaches the peg, places the ring on it and releases it.": [
                "reach(Agent, peg)",
                "place(Agent, ring)",
                "release(Agent, ring)",
            ],
        },
    )


def test_a_verb_the_tagger_took_for_a_noun_in_a_condition_keeps_its_arm(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # "waits" was a noun: the condition was `wait`, of no arm, which no planner can read
            "The first arm lifts the ring while the second arm waits.": "lift(first_arm, ring) U ¬wait(second_arm)",
            "If the camera arm waits, the first arm lifts the ring.": "lift(first_arm, ring) ← wait(third_arm)",
        },
    )


def test_a_second_object_after_then_is_a_step_of_its_own(analyzer: Analyzer) -> None:
    ring_then_peg = ["identify(third_arm, ring)", "○ identify(third_arm, peg)"]
    assert_templates(
        analyzer,
        {
            # the peg had been lost, or joined to the ring under the next: ○ (identify(ring) ∧ identify(peg))
            "The camera first locates a ring, then its target peg.": ring_then_peg,
            "The camera locates a ring and then its target peg.": ring_then_peg,
            "The camera first locates a ring, then the peg it must go to.": ring_then_peg,
            # the second imperative had been lost, and the first one was the next
            "Locate a ring, then locate the peg.": ["identify(Agent, ring)", "○ identify(Agent, peg)"],
            "Locate a ring, then the peg it must go to.": ["identify(Agent, ring)", "○ identify(Agent, peg)"],
        },
    )


def test_in_case_before_a_clause_is_read_as_if(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # the condition had been `interest`, and "lets go" a release and a move
            "In case the region of interest does not appear, the gripper lets go of the tissue.": (
                "release(Agent, tissue) ← ¬visible(roi)"
            ),
            # a reach step had come from "is reached first"
            "In case the maximum force or the maximum height is reached first, the arm releases the tissue.": (
                "release(Agent, tissue) ← reached(max_force) ∨ reached(max_height)"
            ),
        },
    )
    assert_templates(
        analyzer,
        {
            # "PSM2" was a loose noun phrase of the second move, which had lost its arm
            "If the ring is near PSM1, move PSM1 to the ring; otherwise move PSM2 to it.": [
                "move(first_arm, ring) ← close_to(ring, first_arm)",
                "move(second_arm, ring) ← ¬close_to(ring, first_arm)",
            ],
        },
    )
    doc = analyzer.analyze(THREE_ARMS + "In case the ring falls, the first arm grasps it.")
    assert [a.extra["connectors"] for a in doc.sentences[-1].actions] == [["in case"]]  # as written


def test_it_after_the_camera_is_no_camera_when_it_grasps(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # it had been the camera arm, `○ grasp(third_arm, ring)`, which no plan can do
            "The camera identifies a ring and its target peg. Then, it grasps the ring.": "○ grasp(Agent, ring)",
            "The first arm reaches the ring. The camera identifies the peg. Then, it grasps the ring.": (
                "○ grasp(first_arm, ring)"
            ),
            # the camera arm moving is the camera arm still
            "The camera identifies the ring. Then, it moves to the peg.": "○ move(third_arm, peg)",
        },
    )


def test_manoeuvre_is_a_move_and_a_task_done_one_by_one_is_no_step(analyzer: Analyzer) -> None:
    # "manoeuvres" was a noun: the sentence had no step, and the checker called it one with no action
    assert_templates(analyzer, {"The first gripper manoeuvres to the ring.": "move(first_arm, ring)"})
    for overview in ("Each ring is transferred in turn.", "The rings are moved one by one to their pegs."):
        # it had been the first step, transfer(Agent, ring), which no plan can do before a grasp
        last = analyzer.analyze(THREE_ARMS + overview).sentences[-1]
        assert (last.kind, last.actions) == ("descriptive", ()), overview
    assert_templates(analyzer, {"The rings are grasped one at a time by the first arm.": "grasp(first_arm, ring)"})


def test_a_tissue_flap_let_go_and_a_lift_kept_on(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # "the tissue flap" was a clause ("tissue" its subject): the camera identified nothing
            "The camera identifies the tissue flap and a grasping point on the flap.": (
                "identify(third_arm, flap) ∧ identify(third_arm, point)"
            ),
            # the grasp had been of the tissue, "flap" a clause of its own
            "The first arm grasps the tissue flap.": "grasp(first_arm, flap)",
            # release(first_arm, go)
            "The first arm lets the flap go.": "release(first_arm, flap)",
            # "keeps lifting" had been a grasp ("keep" as "hold") of nothing, or of "lifting"
            "The arm keeps lifting while the region of interest is not visible.": "lift(Agent) U visible(roi)",
            # (one lift of the flap until then: it had been a lift, then a lift of nothing until then)
            "The arm lifts the flap, and it keeps lifting until the region of interest is visible.": (
                "lift(Agent, flap) U visible(roi)"
            ),
            "The arm keeps the ring.": "grasp(Agent, ring)",
        },
    )


def test_the_gripper_closest_to_a_ring_and_one_of_the_rings(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # "gripper" was an adjective of "closest": the move was lost, and "it" was the peg
            "The gripper closest to that ring moves to it and takes it.": ["move(Agent, ring)", "grasp(Agent, ring)"],
            # a scene, with no step
            "The gripper closest to the ring moves to it.": "move(Agent, ring)",
            # select(third_arm, one), identify(third_arm, each): no thing a planner knows
            "The camera selects one of the rings.": "select(third_arm, ring)",
            "The camera identifies each of the rings.": "identify(third_arm, ring)",
        },
    )


def test_a_half_of_the_board_is_a_side(analyzer: Analyzer) -> None:
    sides = "The robot has three arms: a left arm and a right arm with grippers, and a camera arm.\n\n"
    assert_templates(
        analyzer,
        {
            # on(ring, half), which no planner knows
            "The first arm reaches the ring when the ring is on the left half of the board; the second arm "
            "reaches it when the ring is on the right half.": [
                "reach(first_arm, ring) ← close_to(ring, first_arm)",
                "reach(second_arm, ring) ← close_to(ring, second_arm)",
            ],
            "If the target peg is on the other half, the ring is handed to the other arm.": (
                "transfer(Agent, ring) ← ¬close_to(peg, Agent)"
            ),
        },
        setup=sides,
    )


def test_move_the_gripper_that_is_closest_to_the_point_to_it(analyzer: Analyzer) -> None:
    # the second "to" hung on "closest": the move had no place (move(Agent)); then "it" was the flap
    text = "Identify the tissue flap and a grasping point. Move the grasper that is closest to the point to it."
    assert_templates(analyzer, {text: "move(Agent, point)"})


def test_nearest_arm_moving_there_pulling_back_and_picking_out(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # "moves" was a noun under "nearest": a scene, with no step
            "The camera chooses a point. Then, the arm nearest to that point moves there.": "○ move(Agent, point)",
            # pull(first_arm, flap), which the tissue planner does not know
            "The first arm pulls the flap back.": "retract(first_arm, flap)",
            # select(third_arm, peg), which the peg planner refuses: the camera sees it
            "The camera picks out a ring and the peg of the same colour.": (
                "identify(third_arm, ring) ∧ identify(third_arm, peg)"
            ),
        },
    )


def test_closer_to_the_other_arm_is_not_close_to_the_arm_that_acts(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # close_to(peg, Agent): the handover was planned when the peg was near the arm holding it
            "If the target peg is closer to the other arm, the ring is transferred to the other arm.": (
                "transfer(Agent, ring) ← ¬close_to(peg, Agent)"
            ),
            "If the target peg is close to the other arm, the first arm transfers the ring to the other arm.": (
                "transfer(first_arm, ring) ← ¬close_to(peg, first_arm)"
            ),
        },
    )


def test_the_whole_procedure_starts_again_is_a_repeat(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # the repeat had been lost (a scene alone, or nothing beside the open)
            "If the region of interest is still covered, the arm opens its gripper and the whole procedure "
            "starts again.": ["open(Agent, gripper) ← ¬visible(roi)", "repeat(procedure) U goal ← ¬visible(roi)"],
            "The procedure starts over until the ROI is visible.": "repeat(procedure) U visible(roi)",
        },
    )


def test_the_closer_of_two_arms_is_one_of_them_chosen(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # both arms reached it (reach(first_arm, ring) ∧ reach(second_arm, ring))
            "The closer of the first and second arms reaches the ring.": "reach(Agent, ring)",
            # the first arm alone
            "The closer of arm 1 and arm 2 reaches the point and grasps the flap there.": [
                "reach(Agent, point)",
                "grasp(Agent, flap)",
            ],
            # a scene, with no step
            "Whichever of the two grippers is closer reaches the ring.": "reach(Agent, ring)",
        },
    )


def test_we_work_with_three_arms_is_the_setup(analyzer: Analyzer) -> None:
    # the paragraph had been a procedure (work(Agent), and "carries the endoscope" a move), so the
    # text had no setup and the endoscope's select no arm
    doc = analyzer.analyze(
        "We work with three arms: arm 1 and arm 2 each carry a grasper, and arm 3 carries the endoscope.\n\n"
        "A layer of fat covers the region of interest.\n\n"
        "We select a grasping point with the endoscope."
    )
    assert [(a.id, a.instruments) for a in doc.setup.arms] == [
        ("first_arm", ("grasper",)),
        ("second_arm", ("grasper",)),
        ("third_arm", ("endoscope",)),
    ]
    assert [s.kind for s in doc.sentences] == ["setup", "descriptive", "procedural"]
    assert [ltl.unicode(a.template) for a in doc.sentences[-1].actions] == ["select(third_arm, point)"]


def test_on_one_after_a_preposition_is_one_of_the_things_just_named(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # on(ring), which no planner knows
            "The first arm pulls the ring off the peg if it is on one.": "extract(first_arm, ring) ← on(ring, peg)",
            # (not the board, named before: "one of the pegs" says which)
            "The first arm lifts the ring off the board if it is on one of the pegs.": (
                "extract(first_arm, ring) ← on(ring, peg)"
            ),
        },
    )


def test_or_until_and_limits_of_two_measures_end_one_lift(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # the second until had taken the first one's place: lift U reached(max_height) alone
            "The first arm lifts the tissue until the region of interest is visible, or until the height or the "
            "force reaches its limit.": (
                "lift(first_arm, tissue) U (visible(roi) ∨ reached(max_height) ∨ reached(max_force))"
            ),
            "The first arm lifts the tissue until the region of interest is visible or until the force reaches "
            "its limit.": "lift(first_arm, tissue) U (visible(roi) ∨ reached(max_force))",
            # three untils: the last had taken the place of the other two
            "The first arm lifts the tissue until the region of interest is visible or until the force reaches "
            "its limit or until the height reaches its limit.": (
                "lift(first_arm, tissue) U (visible(roi) ∨ reached(max_force) ∨ reached(max_height))"
            ),
            # the force had been lost
            "The first arm lifts the tissue until the height or the force reaches its limit.": (
                "lift(first_arm, tissue) U (reached(max_height) ∨ reached(max_force))"
            ),
        },
    )


def test_markdown_list_conditions_jumps_and_homing(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # a colon after the condition: the move had no condition
            "If the region of interest is still hidden: move the flap toward the centre.": (
                "move(Agent, flap) ← ¬visible(roi)"
            ),
            # move(Agent, 1): a step of a numbered list, by its number
            "The first arm releases the tissue. Then, go back to 1.": "○ (repeat(procedure) U goal)",
            # retract(Agent, home), which no planner knows
            "The arm then retracts to its home position.": "○ move(Agent, home)",
            # lift(first_arm), with no object; lifted clear of its peg, the ring is taken off it
            "The first arm reaches the ring. The first arm lifts it clear of the peg.": "extract(first_arm, ring)",
        },
    )


def test_a_state_that_may_hold_then_in_that_case(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # the transfer had been done always
            "The target peg may be out of this gripper's reach; in that case the ring is handed to the other "
            "gripper.": "transfer(Agent, ring) ← ¬close_to(peg, Agent)",
            # read as a marker of its own, "in that case" had made the sentence a scene, with no step
            "The first arm grasps the ring. In that case, the first arm extracts it.": "extract(first_arm, ring)",
        },
    )


def test_lowering_the_ring_where_it_was_carried_places_it(analyzer: Analyzer) -> None:
    # move(first_arm, ring): the arm went back to the ring it holds, and the ring was never placed
    assert_templates(
        analyzer,
        {
            "The first arm grasps the ring. The first arm carries it over the target peg, lowers it and opens.": [
                "move(first_arm, peg)",
                "place(first_arm, ring)",
                "open(first_arm, gripper)",
            ],
        },
    )


def test_a_spot_to_grasp_is_the_grasping_point(analyzer: Analyzer) -> None:
    # select(third_arm, spot), which the tissue planner does not know
    assert_templates(
        analyzer,
        {
            "The camera picks a spot on the flap that is far from the attachment points.": "select(third_arm, point)",
            "The camera selects a new grasping location.": "select(third_arm, point)",
        },
    )


def test_the_surgeon_teleoperating_the_robot_is_the_setup(analyzer: Analyzer) -> None:
    # a first step, teleoperate(Agent, robot), which no planner knows
    doc = analyzer.analyze(
        "The surgeon teleoperates a robot with three arms. The first and second arms are equipped with "
        "graspers; the third arm holds the endoscope.\n\nA fat flap covers the region of interest.\n\n"
        "Using the endoscope, the surgeon chooses a grasping point."
    )
    assert [s.kind for s in doc.sentences] == ["setup", "setup", "descriptive", "procedural"]
    assert [ltl.unicode(a.template) for s in doc.sentences for a in s.actions] == ["select(third_arm, point)"]


def test_if_not_before_a_quantified_clause_is_an_if(analyzer: Analyzer) -> None:
    # read as the alternative marker "if not" ("if not, ..."), the condition had been lost
    assert_templates(
        analyzer,
        {
            "The first arm grasps the ring if not all rings are on their pegs.": "grasp(first_arm, ring) ← ¬on(ring, peg)"
        },
    )


def test_the_first_of_the_two_arms_is_the_first_arm(analyzer: Analyzer) -> None:
    # the arm had been unknown (grasp(Agent, ring)), and "the first of the rings" the object "first"
    assert_templates(
        analyzer,
        {
            "The first of the two arms grasps the ring.": "grasp(first_arm, ring)",
            "The ring is grasped by the second of the two arms.": "grasp(second_arm, ring)",
            "The first of the two grippers grasps the ring.": "grasp(first_arm, ring)",
            "The first arm grasps the second of the four rings.": "grasp(first_arm, ring)",
        },
    )


def test_a_distance_before_the_place_is_not_the_place(analyzer: Analyzer) -> None:
    # move(first_arm, cm): the distance had taken the place of the ring
    assert_templates(
        analyzer,
        {
            "The first arm moves back to 2 cm above the ring.": "move(first_arm, ring)",
            "The first arm moves to a point 2 cm above the ring.": "move(first_arm, ring)",
            "The first arm moves to 2 cm above the ring.": "move(first_arm, ring)",
        },
    )


def test_particles_the_parser_took_for_adverbs_or_lost_to_a_place(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # "back" as an adverb: pull(second_arm, flap), which the tissue planner does not know
            "The second arm pulls the flap back.": "retract(second_arm, flap)",
            # "up ... from the peg" had been a lift, and the ring stayed on the peg
            "The first arm lifts the ring up from the peg.": "extract(first_arm, ring)",
            "The first arm pulls the ring up from the peg.": "extract(first_arm, ring)",
            "The first arm pulls the ring up off the peg.": "extract(first_arm, ring)",
            "The first arm pulls the tissue up.": "lift(first_arm, tissue)",
            # "free"/"loose" had been lost: pull(first_arm) with no object, or a pull of the ring
            "If the ring is on a peg, the first arm pulls it free.": "extract(first_arm, ring) ← on(ring, peg)",
            "The first arm pulls the ring free of the peg.": "extract(first_arm, ring)",
            "The first arm pulls the ring loose.": "extract(first_arm, ring)",
        },
    )


def test_the_one_closer_starting_again_and_being_done(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # "the one" an apposition of "arms" (no step), or an unknown agent that made it a scene
            "Of the two arms, the one closer to the point reaches it.": "reach(Agent, point)",
            "Then, of the two grippers, the one nearer to the point grasps the tissue.": "○ grasp(Agent, tissue)",
            "The one nearest to the point grasps the tissue.": "grasp(Agent, tissue)",
            # start(Agent)
            "The first arm releases the tissue, and we start again at step 1.": [
                "release(first_arm, tissue)",
                "repeat(procedure) U goal",
            ],
            # do(Agent, we) ← visible(roi), or a scene
            "We are done when the region of interest can be seen.": "repeat(procedure) U visible(roi)",
            "The task is complete once all rings are on their pegs.": "repeat(procedure) U on(ring, peg)",
            "The procedure ends as soon as the region of interest is visible.": "repeat(procedure) U visible(roi)",
        },
    )


def test_sending_whichever_arm_and_a_target_peg_that_lies(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # move(Agent) with no object, then the grasp: the parser made "is nearer" a clause
            "Send whichever arm is nearer to the ring to grasp the ring.": "grasp(Agent, ring)",
            # tell(Agent, first_arm), place(Agent, second_arm): the order was the step
            "You tell the first arm to grasp the ring.": "grasp(first_arm, ring)",
            "Direct the second arm to move to the peg.": "move(second_arm, peg)",
            # close_to(target, ...): "target" had been the subject, the parser's "peg" a second one
            "If the target peg lies far from the first arm, the first arm passes the ring to the second arm.": (
                "transfer(first_arm, ring) ← ¬close_to(peg, first_arm)"
            ),
            "When the target peg lies on the far side, the first arm passes the ring to the second arm.": (
                "transfer(first_arm, ring) ← ¬close_to(peg, first_arm)"
            ),
        },
    )


def test_notes_written_without_articles(analyzer: Analyzer) -> None:
    # each had been a scene with no step: the parser read "identifies ring" as a noun phrase
    assert_templates(
        analyzer,
        {
            "Camera identifies ring and its target peg.": "identify(third_arm, ring) ∧ identify(third_arm, peg)",
            "Gripper places ring on target peg.": "place(Agent, ring)",
            "Grasp ring with first gripper.": "grasp(first_arm, ring)",
            "Gripper lifts tissue until ROI is visible.": "lift(Agent, tissue) U visible(roi)",
            "Camera selects point on flap.": "select(third_arm, point)",
            # headings stay no step
            "Transfer phase": [],
            "Grasp phase:": [],
            "Release procedure.": [],
        },
    )
    # "Arm 1 has gripper": the tagger made the bare instrument a participle, and the arm had none
    doc = analyzer.analyze("Robot has three arms. Arm 1 has gripper, arm 2 has gripper, arm 3 has camera.\n\n")
    assert [(a.id, a.instruments) for a in doc.setup.arms] == [
        ("first_arm", ("gripper",)),
        ("second_arm", ("gripper",)),
        ("third_arm", ("camera",)),
    ]


def test_conditions_and_ends_in_other_words(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # the condition had been lost: the extraction was done always
            "Provided that the ring is on a peg, the first arm extracts it.": "extract(first_arm, ring) ← on(ring, peg)",
            "Assuming the ring is on a peg, the first arm extracts it.": "extract(first_arm, ring) ← on(ring, peg)",
            "The first arm extracts the ring, given that it is on a peg.": "extract(first_arm, ring) ← on(ring, peg)",
            "The first arm grasps the ring provided by the kit.": "grasp(first_arm, ring)",
            # reach(second_arm, case), done always
            "If the ring is close to the first arm, the first arm reaches it; in any other case, the second arm does.": [
                "reach(first_arm, ring) ← close_to(ring, first_arm)",
                "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
            ],
            # "whilst" had been no connector, so the lift had no end
            "The first arm lifts the tissue whilst the ROI is hidden.": "lift(first_arm, tissue) U visible(roi)",
            # "but it stops if" had been a wait after the lift, and a while before an until had been lost
            "The first arm lifts the tissue, but it stops if the force reaches its maximum.": (
                "lift(first_arm, tissue) U reached(max_force)"
            ),
            "The first arm lifts the tissue until the ROI is visible, but it stops if the force is too high.": (
                "lift(first_arm, tissue) U (visible(roi) ∨ reached(max_force))"
            ),
            "While the ROI is hidden, the first arm lifts the tissue until the force is too high.": (
                "lift(first_arm, tissue) U (visible(roi) ∨ reached(max_force))"
            ),
            # the condition had been lost
            "In the case where the ring is still on a peg, the first arm extracts it.": (
                "extract(first_arm, ring) ← on(ring, peg)"
            ),
            # do(Agent, all) U ¬left(ring)
            "All of this is done again until no ring is left off its peg.": "repeat(procedure) U goal",
            # a scene with no step (as "The goal is to place all rings on their pegs" stays)
            "The first thing to do is to find a ring with the camera.": "identify(third_arm, ring)",
            "The next step is to grasp the ring with the first arm.": "grasp(first_arm, ring)",
            "The goal is to place all rings on their pegs.": [],
            # "Repeat" had been a noun and "steps" its verb: a scene, or step(Agent, 7)
            "Repeat steps 1 to 7 for each ring.": "repeat(procedure) U goal",
            "Repeat steps 1-6 until the ROI is visible.": "repeat(procedure) U visible(roi)",
        },
    )


def test_a_label_before_a_colon_or_dash_is_the_agent_of_the_bare_verbs_after_it(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # identify(Agent, ring): the parser left the lower-case label a loose dep
            "camera: find a ring; compute its grasping point.": [
                "identify(third_arm, ring)",
                "identify(third_arm, point)",
            ],
            "first arm - grasp the ring.": "grasp(first_arm, ring)",
            "second gripper: if the ring is on a peg, lift it off.": "extract(second_arm, ring) ← on(ring, peg)",
            # a label that names no arm is not an agent
            "Transfer phase: grasp the ring.": "grasp(Agent, ring)",
            # the release after the comma had been lost
            "Move it over the target peg, release it.": ["move(Agent, peg)", "release(Agent, it)"],
            "Arm 2: move the ring over the target peg, release it.": [
                "move(second_arm, peg)",
                "release(second_arm, ring)",
            ],
        },
    )


def test_a_jump_to_the_state_that_comes_next_is_no_step(analyzer: Analyzer) -> None:
    doc = analyzer.analyze(
        THREE_ARMS + "State 1 (FIND): the camera finds a ring. Go to state 2.\n"
        "State 2 (GRASP): the first arm grasps it. If it is on a peg, go to state 1; otherwise stop.\n"
    )
    got = [[ltl.unicode(a.template) for a in s.actions] for s in doc.sentences if s.kind != "setup"]
    # "Go to state 2" had been a repeat of the procedure; the stop, a wait of its own
    assert got == [
        ["identify(third_arm, ring)"],
        [],
        ["grasp(first_arm, ring)"],
        ["repeat(procedure) U goal ← on(ring, peg)"],
    ]
    # a jump to a state that does not come next is still a jump (a repeat)
    doc = analyzer.analyze(
        THREE_ARMS + "State 1: the camera finds a ring. Go to state 3.\nState 2: the first arm waits.\n"
    )
    assert [ltl.unicode(a.template) for a in doc.sentences[-2].actions] == ["repeat(procedure) U goal"]


def test_picking_a_ring_up_from_its_peg_grasps_it_and_extracts_it(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # the grasp alone: the ring stayed on its peg
            "The first arm picks up the ring from the peg.": ["grasp(first_arm, ring)", "extract(first_arm, ring)"],
            "The first arm picks the ring up off its peg.": ["grasp(first_arm, ring)", "extract(first_arm, ring)"],
            "The second arm grasps the ring off the peg.": ["grasp(second_arm, ring)", "extract(second_arm, ring)"],
            # from anywhere else it is only taken
            "The first arm picks up the ring from the board.": "grasp(first_arm, ring)",
        },
    )


def test_joined_nouns_that_share_a_word_are_each_the_phrase_the_profile_names(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # the height limit had been lost: lift U reached(max_force)
            "The first arm lifts the tissue until the height or force limit is reached.": (
                "lift(first_arm, tissue) U (reached(max_height) ∨ reached(max_force))"
            ),
            "The first arm lifts the tissue until the ROI is visible or the height or force limit is reached.": (
                "lift(first_arm, tissue) U (visible(roi) ∨ reached(max_height) ∨ reached(max_force))"
            ),
            # reached(force), reached(height)
            "The first arm lifts the tissue until the maximum height or force is reached.": (
                "lift(first_arm, tissue) U (reached(max_height) ∨ reached(max_force))"
            ),
            "The first arm lifts the tissue until the height or the force limit is reached.": (
                "lift(first_arm, tissue) U (reached(max_height) ∨ reached(max_force))"
            ),
            "If the height and force limits are not reached, the first arm lifts the tissue.": (
                "lift(first_arm, tissue) ← ¬reached(max_height) ∧ ¬reached(max_force)"
            ),
        },
    )


def test_arms_joined_by_an_ampersand_are_both_arms(analyzer: Analyzer) -> None:
    # the second arm had been lost: open(first_arm, gripper) alone
    assert_templates(
        analyzer,
        {"Arms 1 & 2 open their grippers.": "open(first_arm, gripper) ∧ open(second_arm, gripper)"},
    )


def test_a_state_written_without_its_verb_is_read_with_it(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # lift U roi, move ← hide(roi), a scene, lift U (visible(roi) ∨ reach(max_force))
            "The first arm lifts the tissue until the ROI visible.": "lift(first_arm, tissue) U visible(roi)",
            "If the ROI still hidden, the first arm releases the tissue.": "release(first_arm, tissue) ← ¬visible(roi)",
            "If the ring on a peg, the first arm extracts it.": "extract(first_arm, ring) ← on(ring, peg)",
            "The first arm lifts the tissue until the ROI is visible or the maximum force reached.": (
                "lift(first_arm, tissue) U (visible(roi) ∨ reached(max_force))"
            ),
            # a condition with no state is left as written
            "If needed, the second arm grasps the tissue.": "grasp(second_arm, tissue) ← needed",
        },
    )


def test_a_bare_verb_after_a_comma_or_a_label_before_a_bare_noun_is_a_step(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # the grasp had been read as a noun ("grasp tissue", like "grasp point")
            "Arm 1: reach point, grasp tissue.": ["reach(first_arm, point)", "grasp(first_arm, tissue)"],
            # a scene
            "camera: select grasping point on flap.": "select(third_arm, point)",
            # a heading still names no step
            "Grasp phase:": [],
        },
    )


def test_a_stop_that_names_the_step_it_ends(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # "ends the lift", "terminates the lift": a wait of the lift (wait(first_arm, lift) ← ...),
            # which no planner knows; "finishes lifting when" was a second lift that the force started
            "The first arm lifts the flap. It ends the lift when the force is too high.": (
                "lift(first_arm, flap) U reached(max_force)"
            ),
            "The first arm lifts the flap. It terminates the lift once the force is too high.": (
                "lift(first_arm, flap) U reached(max_force)"
            ),
            "The first arm lifts the flap. It finishes lifting when the force is too high.": (
                "lift(first_arm, flap) U reached(max_force)"
            ),
            "The first arm lifts the flap. The lift ends when the force is too high.": (
                "lift(first_arm, flap) U reached(max_force)"
            ),
            "The first arm lifts the flap and ends the lift when the force is too high.": (
                "lift(first_arm, flap) U reached(max_force)"
            ),
            # "when A, when B or when C": the first condition had been lost
            "The first arm lifts the flap. It stops when the maximum height is reached, when the maximum force is"
            " reached or when the ROI is visible.": (
                "lift(first_arm, flap) U (reached(max_height) ∨ reached(max_force) ∨ visible(roi))"
            ),
            "The first arm lifts the flap, and halts as soon as the maximum height is reached, when the maximum"
            " force is reached or when the ROI is visible.": (
                "lift(first_arm, flap) U (reached(max_height) ∨ reached(max_force) ∨ visible(roi))"
            ),
            # what names no step is left as written, and so is the procedure's end (its goal)
            "The first arm grasps the ring. It ends the session when the ring is lifted.": (
                "wait(first_arm, session) ← lifted(ring)"
            ),
            "The procedure ends when the ROI is visible.": "repeat(procedure) U visible(roi)",
        },
    )


def test_a_limit_not_to_pass_ends_the_action(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # the limit had been lost, or read as a second argument of the state
            "The first arm lifts the flap, never past the maximum height.": "lift(first_arm, flap) U reached(max_height)",
            "The first arm lifts the flap without exceeding the force limit.": (
                "lift(first_arm, flap) U reached(max_force)"
            ),
            "The first arm lifts the flap until the ROI is visible, but not beyond the height limit.": (
                "lift(first_arm, flap) U (visible(roi) ∨ reached(max_height))"
            ),
            "The first arm keeps lifting the flap as long as the ROI is hidden, but never past the height limit or"
            " the force limit.": "lift(first_arm, flap) U (visible(roi) ∨ reached(max_height) ∨ reached(max_force))",
            # either limit ends it
            "The first arm lifts the flap until the ROI is visible, without exceeding the height and force limits.": (
                "lift(first_arm, flap) U (visible(roi) ∨ reached(max_height) ∨ reached(max_force))"
            ),
            # what is no limit is left as written
            "The first arm moves the ring over the peg, not above the peg.": "move(first_arm, peg)",
        },
    )


def test_an_arm_joined_to_the_object_before_its_verb_is_its_subject(analyzer: Analyzer) -> None:
    # after an if-clause, "the camera" had been joined to "its jaws" and the select had no agent
    assert_templates(
        analyzer,
        {
            "If that does not reveal the ROI either, the first arm opens its jaws and the camera picks a new point.": [
                "open(first_arm, gripper) ← ¬visible(roi)",
                "select(third_arm, point) ← ¬visible(roi)",
            ],
        },
    )


def test_an_inverted_condition_whose_verb_the_tagger_read_as_a_noun(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # the condition had been lost: the grasp was done whatever happened
            "Should the ring fall, the first arm grasps it.": "grasp(first_arm, ring) ← fall(ring)",
            "Should the goal peg lie outside the reach of the first arm, it passes the ring to the second arm.": (
                "transfer(first_arm, ring) ← ¬close_to(peg, first_arm)"
            ),
            # a scene
            "Should the flap tear, the first arm releases it.": "release(first_arm, flap) ← tear(flap)",
            # a verb the tagger knows is read as before
            "Should the first arm lose the ring, it grasps it again.": "grasp(first_arm, ring) ← lose(first_arm, ring)",
        },
    )


def test_moving_a_ring_away_from_its_peg_takes_it_off(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # a lift, a pull or a move: the ring stayed on its peg
            "The first arm lifts the ring clear of the peg.": "extract(first_arm, ring)",
            "The first arm lifts the ring out of the peg.": "extract(first_arm, ring)",
            "The first arm raises the ring off its peg.": "extract(first_arm, ring)",
            "The first arm slides the ring away from its peg.": "extract(first_arm, ring)",
            # away from what is no peg stays as written
            "The first arm pulls the needle out of the tissue.": "pull(first_arm, needle)",
        },
    )


def test_a_stop_once_every_thing_is_done_is_the_procedures_end(analyzer: Analyzer) -> None:
    # it had been the until of the step before: the move home went on until every ring was placed
    assert_templates(
        analyzer,
        {
            "The first arm moves home. Stop once every ring is on its goal peg.": "repeat(procedure) U placed(ring)",
            "The first arm moves home. Stop when all rings are on their pegs.": "repeat(procedure) U on(ring, peg)",
            "The first arm lifts the flap. Stop when the ROI is visible.": "lift(first_arm, flap) U visible(roi)",
        },
    )


def test_seeing_going_on_and_what_a_seen_pronoun_names(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # the parser made the ROI and the limit one clause that is seen: U (visible(max_height) ∨ ...)
            "The first arm raises the tissue until you can see the region of interest or until the force or height"
            " limit is hit.": "lift(first_arm, tissue) U (visible(roi) ∨ reached(max_force) ∨ reached(max_height))",
            # a pronoun in a perceptual condition is what was seen, not the limit reached last (¬visible(max_height))
            "The first arm raises the tissue until you can see the ROI or the force limit is hit. If you cannot see"
            " it yet, the first arm pulls the tissue.": "pull(first_arm, tissue) ← ¬visible(roi)",
            # a move to nowhere
            "Carry on like this until the region of interest is in view.": "repeat(procedure) U visible(roi)",
            "Go on like this until the ROI is visible.": "repeat(procedure) U visible(roi)",
            "The first arm goes on to the peg.": "move(first_arm, peg)",
            # move(first_arm, lifting)
            "The first arm goes on lifting until the ROI is visible.": "lift(first_arm) U visible(roi)",
        },
    )


def test_a_step_before_then_a_view_to_come_and_an_end_named_by_its_action(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # the move was lost: "moves" read as a noun with the arm as its subject, or rooted under
            # the grip with the once-clause
            "The camera selects a point. The first arm moves there, then it grips the tissue.": [
                "move(first_arm, point)",
                "○ grasp(first_arm, tissue)",
            ],
            "The camera selects a point. Once the point is selected, the arm closest to it moves there, then grips"
            " the tissue.": ["○ move(Agent, point)", "○ grasp(Agent, tissue)"],
            # move(roi, view)
            "The first arm lifts the tissue until the ROI comes into view.": "lift(first_arm, tissue) U visible(roi)",
            # "; the lift ends as soon as" was a wait, and the height limit a reach of its own
            "The tissue is raised by the first arm; the lift ends as soon as the ROI comes into view, the force gets"
            " too high, or the height limit is reached.": (
                "lift(first_arm, tissue) U (visible(roi) ∨ reached(max_force) ∨ reached(max_height))"
            ),
            # the procedure's end after "; " was lost
            "The first arm lifts the tissue; the procedure ends when the ROI is visible.": [
                "lift(first_arm, tissue)",
                "repeat(procedure) U visible(roi)",
            ],
            # mark(third_arm, point), which no planner knows
            "The camera marks a grasping point.": "select(third_arm, point)",
        },
    )


def test_that_arm_after_whichever_arm_is_that_one(analyzer: Analyzer) -> None:
    # "that arm" had been the camera arm named before the whichever (no camera takes a ring off)
    assert_templates(
        analyzer,
        {
            "The camera finds a ring. Whichever of the first and second arms is closer to the ring goes to it. If"
            " the ring is on a peg, that arm lifts it off the peg.": "extract(Agent, ring) ← on(ring, peg)",
        },
    )


def test_a_second_object_together_with_the_first(analyzer: Analyzer) -> None:
    # the peg was not identified
    assert_templates(
        analyzer,
        {
            "The camera identifies a ring that is not yet on its target peg, together with that target peg.": (
                "identify(third_arm, ring) ∧ identify(third_arm, peg)"
            ),
            "The camera identifies a ring together with its target peg.": (
                "identify(third_arm, ring) ∧ identify(third_arm, peg)"
            ),
            "The first arm moves together with the second arm.": "move(first_arm)",
        },
    )


def test_an_until_lists_its_whens_and_a_step_going_on_keeps_its_object(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # the whens after the first were conditions of the lift, and the lift was of nothing
            "The first arm lifts the flap. It keeps lifting until the maximum height is reached, when the maximum"
            " force is reached or when the ROI is visible.": (
                "lift(first_arm, flap) U (reached(max_height) ∨ reached(max_force) ∨ visible(roi))"
            ),
            "The first arm lifts the flap until the ROI is visible or when the force is too high.": (
                "lift(first_arm, flap) U (visible(roi) ∨ reached(max_force))"
            ),
            # another arm's step does not take the object of the one before
            "The first arm lifts the flap. The second arm keeps lifting until the ROI is visible.": (
                "lift(second_arm) U visible(roi)"
            ),
        },
    )


def test_a_step_joined_to_a_relative_clause_on_an_object_is_the_main_verbs(analyzer: Analyzer) -> None:
    # the grasp and the place had been lost, joined to "lies" and "holds"
    assert_templates(
        analyzer,
        {
            "The second arm reaches the ring that lies on the peg and grasps it.": [
                "reach(second_arm, ring)",
                "grasp(second_arm, ring)",
            ],
            "You move the ring over the target peg with the arm that holds it and place it on the peg.": [
                "move(Agent, peg)",
                "place(Agent, ring)",
            ],
            # a relative clause of its own stays one
            "The second arm reaches the ring that lies on the peg and has the same colour.": "reach(second_arm, ring)",
        },
    )


def test_a_purpose_names_what_a_pronoun_after_it_is(analyzer: Analyzer) -> None:
    # "it" had named nothing (identify(third_arm, it))
    assert_templates(
        analyzer,
        {
            "To move a ring, the camera first locates it and its target peg.": (
                "identify(third_arm, ring) ∧ identify(third_arm, peg)"
            )
        },
    )


def test_in_that_case_after_unless_is_the_exception_and_after_if_the_same_case(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # the second reach had been done always
            "Unless the ring is closer to the second arm, the first arm reaches it; in that case the second arm "
            "reaches it instead.": [
                "reach(first_arm, ring) ← ¬close_to(ring, second_arm)",
                "reach(second_arm, ring) ← close_to(ring, second_arm)",
            ],
            # the wait had been the otherwise, the opposite case
            "The first arm reaches the ring if it is closer to the first arm, in which case the second arm waits.": [
                "reach(first_arm, ring) ← close_to(ring, first_arm)",
                "wait(second_arm) ← close_to(ring, first_arm)",
            ],
            "If the ring is on a peg, the first arm grasps it; in that case the second arm waits.": [
                "grasp(first_arm, ring) ← on(ring, peg)",
                "wait(second_arm) ← on(ring, peg)",
            ],
        },
    )


def test_a_limit_to_lift_up_to_and_a_stop_said_early(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # the limit had been lost, and "stopping early if" a condition of the lift
            "Once grasped, the tissue is lifted up to the height limit, stopping early if the region of interest "
            "becomes visible or the force limit is hit.": (
                "○ (lift(Agent, tissue) U (reached(max_height) ∨ visible(roi) ∨ reached(max_force)))"
            ),
            "The gripper lifts the tissue as far as the maximum height.": "lift(Agent, tissue) U reached(max_height)",
            "The gripper lifts the tissue and stops immediately when the force limit is hit.": (
                "lift(Agent, tissue) U reached(max_force)"
            ),
            "The gripper lifts the tissue. It stops at once when the force limit is hit.": (
                "lift(Agent, tissue) U reached(max_force)"
            ),
        },
    )


def test_a_limit_of_no_kind_is_each_of_the_domains(analyzer: Analyzer) -> None:
    # each had been reached(limit), which the planner does not know
    assert_templates(
        analyzer,
        {
            "If neither limit has been reached and the region of interest is still covered, the gripper moves the "
            "tissue toward the centre.": "move(Agent, tissue) ← ¬reached(max_height) ∧ ¬reached(max_force) ∧ ¬visible(roi)",
            "The gripper lifts the tissue until the region of interest is visible or either limit is hit.": (
                "lift(Agent, tissue) U (visible(roi) ∨ reached(max_height) ∨ reached(max_force))"
            ),
            "The gripper lifts the tissue until one of the limits is reached.": (
                "lift(Agent, tissue) U (reached(max_height) ∨ reached(max_force))"
            ),
            "The gripper lifts the flap, never exceeding the safety limits.": (
                "lift(Agent, flap) U (reached(max_height) ∨ reached(max_force))"
            ),
            # a limit named before stays as written
            "The gripper lifts the tissue until the limit is reached.": "lift(Agent, tissue) U reached(limit)",
        },
    )


def test_doing_this_until_every_thing_is_done_is_a_repeat(analyzer: Analyzer) -> None:
    # it had been do(Agent, ring), which no planner knows
    assert_templates(
        analyzer,
        {
            "The camera finds a ring. Do this until all rings are on their pegs.": "repeat(procedure) U on(ring, peg)",
            "The camera finds a ring. Keep doing this until every ring is on its peg.": (
                "repeat(procedure) U on(ring, peg)"
            ),
            # (the action before, maybe: as written)
            "The first arm lifts the flap. Do this until the ROI is visible.": "do(Agent, flap) U visible(roi)",
        },
    )


def test_repeating_the_following_is_a_repeat(analyzer: Analyzer) -> None:
    # the heading had been a scene, and the procedure ended after one ring
    assert_templates(
        analyzer,
        {
            "Repeat the following until all rings are on their target pegs:": "repeat(procedure) U placed(ring)",
            "Until all rings are on their target pegs, repeat the following:": "repeat(procedure) U placed(ring)",
            "Do the following until all rings are on their target pegs:": "repeat(procedure) U placed(ring)",
        },
    )


def test_an_acronym_names_the_arms_numbered_by_it(analyzer: Analyzer) -> None:
    # "that PSM" had been the ECM named before, and "the PSMs" any one arm
    dvrk = "The robot has three arms: PSM1 and PSM2 hold graspers and the ECM holds the endoscope.\n\n"
    assert_templates(
        analyzer,
        {
            "The ECM picks a grasping point. Whichever PSM is closer to it approaches the point. That PSM lifts the"
            " flap.": "lift(Agent, flap)",
            "The PSMs move home.": "move(first_arm, home) ∧ move(second_arm, home)",
            "PSM2 grasps the ring.": "grasp(second_arm, ring)",
            "The ECM finds a ring.": "identify(third_arm, ring)",
        },
        setup=dvrk,
    )
    doc = analyzer.analyze(dvrk + "The ECM finds a ring. The PSM grasps it.")
    assert doc.sentences[-1].actions[0].extra["agent_candidates"] == ["first_arm", "second_arm"]


def test_a_phase_name_over_a_step_is_a_heading(analyzer: Analyzer) -> None:
    # "Adjust:" had been a step of its own, place(Agent), which the tissue planner does not know
    assert_templates(
        analyzer,
        {
            "Adjust: if the region of interest is not visible, the gripper moves the tissue toward the centre of the"
            " flap.": "move(Agent, tissue) ← ¬visible(roi)",
            # a loop's name is kept
            "Repeat: the camera finds a ring.": "identify(third_arm, ring)",
        },
    )


def test_each_thing_done_as_follows_and_a_goal_written_first(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # a transfer of its own, before the ring was found
            "Each ring is transferred as follows.": "repeat(procedure) U goal",
            "Every ring is moved in the following way:": "repeat(procedure) U goal",
            # a scene, so the procedure ended after one ring
            "Once all rings are on their target pegs, the task is complete.": "repeat(procedure) U placed(ring)",
            "When the region of interest is visible, we are done.": "repeat(procedure) U visible(roi)",
        },
    )


def test_a_checklist_question_is_the_condition_of_its_lines_step(analyzer: Analyzer) -> None:
    # the question had been a scene of its own (ring(Agent, peg)), and the step done always
    assert_templates(
        analyzer,
        {
            "The camera finds a ring.\nRing on a peg? Extract it.": "extract(Agent, ring) ← on(ring, peg)",
            "The camera finds a ring.\nTarget peg out of reach? Hand the ring over to the other gripper.": (
                "transfer(Agent, ring) ← ¬close_to(peg, Agent)"
            ),
            "The gripper lifts the tissue.\nROI still hidden? Move the tissue toward the flap centre.": (
                "move(Agent, tissue) ← ¬visible(roi)"
            ),
            # "if the target peg/VBP out of reach": the copula is still written in
            "The camera finds a ring. If the target peg out of reach, hand the ring over to the other gripper.": (
                "transfer(Agent, ring) ← ¬close_to(peg, Agent)"
            ),
        },
    )
    # a question that asks, and one at the end of its line, stay sentences of their own
    for text in ("Is the ring on a peg? Extract it.", "Ring on a peg?\nExtract it."):
        doc = analyzer.analyze(THREE_ARMS + "The camera finds a ring. " + text)
        assert doc.sentences[-1].text == "Extract it.", text
        assert [ltl.unicode(a.template) for a in doc.sentences[-1].actions] == ["extract(Agent, ring)"], text


def test_a_bare_open_in_a_list_of_imperatives_is_a_step(analyzer: Analyzer) -> None:
    # "open" had been an adjective of the ring, and the gripper never opened
    assert_templates(
        analyzer,
        {
            "Reach the target peg, place the ring, open, go home.": [
                "reach(Agent, peg)",
                "place(Agent, ring)",
                "open(Agent)",
                "move(Agent, home)",
            ],
            "Reach the target peg, place the ring, open and go home.": [
                "reach(Agent, peg)",
                "place(Agent, ring)",
                "open(Agent)",
                "move(Agent, home)",
            ],
        },
    )


def test_after_which_is_the_next_step(analyzer: Analyzer) -> None:
    # the reach and the grasp had been lost (a relative clause of the peg)
    assert_templates(
        analyzer,
        {
            "The camera identifies a ring and its target peg, after which the closer gripper reaches the ring and"
            " grasps it.": [
                "identify(third_arm, ring) ∧ identify(third_arm, peg)",
                "○ reach(Agent, ring)",
                "○ grasp(Agent, ring)",
            ],
        },
    )


def test_a_state_after_a_loops_clause_is_that_clauses(analyzer: Analyzer) -> None:
    # the second state had been a step of its own (reach(Agent, max_height)), lost to the loop
    assert_templates(
        analyzer,
        {
            "The first arm lifts the tissue. It keeps lifting while the region of interest is hidden and neither the"
            " maximum height nor the maximum force has been reached.": (
                "lift(first_arm, tissue) U (visible(roi) ∨ reached(max_height) ∨ reached(max_force))"
            ),
            "The first arm lifts the tissue while the region of interest is hidden and the maximum force is not"
            " reached.": "lift(first_arm, tissue) U (visible(roi) ∨ reached(max_force))",
        },
    )


def test_a_fronted_instrument_with_no_comma_and_closing_it_on_a_thing(analyzer: Analyzer) -> None:
    assert_templates(
        analyzer,
        {
            # a scene: "we reach" had been a relative clause of the ring
            "With the gripper that holds the ring we reach the target peg and put the ring on it.": [
                "reach(Agent, peg)",
                "place(Agent, ring)",
            ],
            # close(Agent, gripper), which no planner knows
            "We then move the nearer gripper to the ring and close it on the ring.": [
                "○ move(Agent, ring)",
                "○ grasp(Agent, ring)",
            ],
        },
    )


def test_a_yes_no_question_is_the_condition_that_if_so_restates(analyzer: Analyzer) -> None:
    # "If so" had been a condition `so`, which no planner knows, and the question a step or a scene
    assert_templates(
        analyzer,
        {
            "The camera finds a ring. Is the ring closer to the first arm? If so, the first arm reaches it.": (
                "reach(first_arm, ring) ← close_to(ring, first_arm)"
            ),
            "The camera finds a ring. Is the ring closer to the first arm? If not, the second arm reaches it.": (
                "reach(second_arm, ring) ← ¬close_to(ring, first_arm)"
            ),
            "The camera finds a ring. Does the ring sit on a peg? If so, the first arm extracts it.": (
                "extract(first_arm, ring) ← on(ring, peg)"
            ),
            # (a question of what the arm can do: no reach of its own)
            "The first arm grasps the ring. Can the arm reach the target peg? If not, it transfers the ring to the"
            " other arm.": "transfer(first_arm, ring) ← ¬close_to(peg, Agent)",
        },
    )
    doc = analyzer.analyze(THREE_ARMS + "The first arm grasps the ring. Can the arm reach the target peg?")
    assert doc.sentences[-1].actions == ()


def test_a_relative_clause_after_a_comma_on_an_arm_is_its_step(analyzer: Analyzer) -> None:
    # the place had been lost (a relative clause describes its noun)
    assert_templates(
        analyzer,
        {
            "The first arm passes the ring to the second arm, which places it on the peg.": [
                "transfer(first_arm, ring)",
                "place(second_arm, ring)",
            ],
            # a state of the arm is no step (the move of the ring to the arm is the hand-over)
            "Move the ring to the second arm, which holds it.": "transfer(Agent, ring)",
            "The camera arm, which is fixed, finds a ring.": "identify(third_arm, ring)",
        },
    )


def test_a_pronoun_close_to_a_thing_is_the_arm(analyzer: Analyzer) -> None:
    # "it" had been the ring: close_to(ring, ring), which no planner knows
    assert_templates(
        analyzer,
        {
            "The camera finds a ring. The first arm, if it is closer to the ring, reaches it.": (
                "reach(first_arm, ring) ← close_to(ring, first_arm)"
            ),
            "The camera finds a ring. The first arm, if it is closer to the ring, reaches it. Otherwise, the second"
            " arm reaches it.": "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
            "The first arm waits. If it is closer to the ring, it reaches it.": (
                "reach(first_arm, ring) ← close_to(ring, first_arm)"
            ),
            # an arm the text did not name is any arm, as "far from the gripper" is (it had been
            # close_to(peg, gripper))
            "The arm closer to the ring reaches it. The gripper hands the ring over to the other arm if the target"
            " peg is far from it.": "transfer(Agent, ring) ← ¬close_to(peg, Agent)",
            # (a pronoun close to an arm is still the thing)
            "The camera finds a ring. If it is close to the first arm, the first arm reaches it.": (
                "reach(first_arm, ring) ← close_to(ring, first_arm)"
            ),
        },
    )


def test_a_loop_heading_and_the_end_of_the_loop_are_its_repeat(analyzer: Analyzer) -> None:
    # "Loop:" had been a scene, "End the loop when ..." a wait of `loop`
    assert_templates(
        analyzer,
        {
            "Loop:": "repeat(procedure) U goal",
            "Main loop:": "repeat(procedure) U goal",
            "The camera finds a ring. End the loop when all rings are on their target pegs.": (
                "repeat(procedure) U placed(ring)"
            ),
            "The camera finds a ring. Exit the loop as soon as every ring is on its peg.": (
                "repeat(procedure) U on(ring, peg)"
            ),
            "The first arm lifts the tissue. The loop ends once the region of interest is visible.": (
                "repeat(procedure) U visible(roi)"
            ),
        },
    )


def test_a_for_each_before_the_first_step_repeats_the_steps(analyzer: Analyzer) -> None:
    # the step had been alone, so the plan ended after the first ring
    assert_templates(
        analyzer,
        {
            "For every ring, the camera identifies it and its target peg.": [
                "repeat(procedure) U goal",
                "identify(third_arm, ring) ∧ identify(third_arm, peg)",
            ],
            "Repeat for every ring: the camera identifies it.": [
                "repeat(procedure) U goal",
                "identify(third_arm, ring)",
            ],
            # (a repeat already: one)
            "For each ring, repeat steps 1 to 3.": "repeat(procedure) U goal",
        },
    )


def test_a_participle_after_the_verb_is_a_step_of_its_own(analyzer: Analyzer) -> None:
    # the extract had been lost, and its condition put on the grasp
    assert_templates(
        analyzer,
        {
            "The camera finds a ring. The first arm grasps it, extracting it if it is on a peg.": [
                "grasp(first_arm, ring)",
                "extract(first_arm, ring) ← on(ring, peg)",
            ],
            "The camera finds a ring. The first arm grasps it (extracting it if it is on a peg).": [
                "grasp(first_arm, ring)",
                "extract(first_arm, ring) ← on(ring, peg)",
            ],
            "The first arm grasps the tissue, pulling it upward until the region of interest is visible.": [
                "grasp(first_arm, tissue)",
                "lift(first_arm, tissue) U visible(roi)",
            ],
            # (not a state, nor a manner)
            "The first arm lifts the tissue, keeping it taut.": "lift(first_arm, tissue)",
            "The first arm moves to the ring, using the gripper.": "move(first_arm, ring)",
        },
    )


def test_a_state_that_picks_the_things_of_a_step_is_its_condition(analyzer: Analyzer) -> None:
    # the extract had been done whatever the state, so a ring on the board was extracted
    assert_templates(
        analyzer,
        {
            "The camera finds a ring. A ring sitting on a peg is first extracted from it.": (
                "extract(Agent, ring) ← on(ring, peg)"
            ),
            "The camera finds a ring. A ring that is on a peg is extracted first.": (
                "extract(Agent, ring) ← on(ring, peg)"
            ),
            "The camera finds a ring. The first arm extracts any ring that is on a peg.": (
                "extract(first_arm, ring) ← on(ring, peg)"
            ),
            "A ring on the board is grasped directly.": "grasp(Agent, ring) ← on(ring, board)",
        },
    )
    doc = analyzer.analyze(THREE_ARMS + "A ring lying on a peg is red.")
    assert doc.sentences[-1].actions == ()


def test_what_a_step_reveals_is_whether_it_is_visible(analyzer: Analyzer) -> None:
    # "If moving it does not reveal the region" had been the condition move(tissue), and the three
    # things that happen a step each
    lifted = "The first arm grasps the tissue and lifts it until the region of interest is visible. "
    assert_templates(
        analyzer,
        {
            lifted + "If moving it does not reveal the region either, the gripper releases the tissue.": (
                "release(Agent, tissue) ← ¬visible(roi)"
            ),
            lifted + "If lifting does not reveal it, the gripper releases the tissue.": (
                "release(Agent, tissue) ← ¬visible(roi)"
            ),
            lifted + "If lifting reveals the region of interest, the camera selects the point.": (
                "select(third_arm, point) ← visible(roi)"
            ),
            "The gripper lifts the tissue until one of three things happens: the region of interest becomes visible,"
            " the maximum force is reached, or the maximum height is reached.": (
                "lift(Agent, tissue) U (visible(roi) ∨ reached(max_force) ∨ reached(max_height))"
            ),
        },
    )


def test_seeing_has_one_place_whoever_sees(analyzer: Analyzer) -> None:
    # these had been visible(roi, third_arm), visible(roi, flap), visible(roi, view), which no planner
    # knows, and the limits after "visible to the camera and" had hung on the camera, and were lost
    grasped = "The first arm grasps the tissue. "
    assert_templates(
        analyzer,
        {
            grasped + "If the region of interest is not visible to the camera, the first arm lifts the tissue.": (
                "lift(first_arm, tissue) ← ¬visible(roi)"
            ),
            grasped + "If the region of interest is hidden by the flap, the first arm lifts the tissue.": (
                "lift(first_arm, tissue) ← ¬visible(roi)"
            ),
            grasped
            + "If the region of interest is visible in the endoscope view, the first arm releases the tissue.": (
                "release(first_arm, tissue) ← visible(roi)"
            ),
            "The gripper lifts the tissue as long as the region of interest is not visible to the camera and neither"
            " limit has been reached.": "lift(Agent, tissue) U (visible(roi) ∨ reached(max_height) ∨ reached(max_force))",
        },
    )


def test_the_other_arm_after_an_arm_is_the_one_of_its_kind(analyzer: Analyzer) -> None:
    # "the other arm" and "the other one" had been any arm (Agent), and "use the other one" no step
    close = "The camera finds a ring. If the ring is close to the first arm, the first arm reaches it"
    other = "reach(second_arm, ring) ← ¬close_to(ring, first_arm)"
    assert_templates(
        analyzer,
        {
            close + "; otherwise, the other arm reaches it.": [
                "reach(first_arm, ring) ← close_to(ring, first_arm)",
                other,
            ],
            close + "; otherwise, the other one does.": ["reach(first_arm, ring) ← close_to(ring, first_arm)", other],
            close + "; otherwise, use the other one.": ["reach(first_arm, ring) ← close_to(ring, first_arm)", other],
            "The first arm grasps the ring. The other arm then reaches the peg.": "○ reach(second_arm, peg)",
            # (no arm of the camera's kind but the camera's)
            "The camera finds a ring. The other arm reaches it.": "reach(Agent, ring)",
        },
    )


def test_a_condition_that_leaves_out_its_subject(analyzer: Analyzer) -> None:
    # "if not close enough" had lost the branch; "If not visible" the condition; "If visible" and
    # "If close enough" had been the atoms `visible` and `enough`
    found = "The camera finds a ring. "
    assert_templates(
        analyzer,
        {
            found + "The first arm reaches it if it is close enough; if not close enough, use the second arm.": [
                "reach(first_arm, ring) ← close_to(ring, first_arm)",
                "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
            ],
            found + "If not visible, the camera finds it again.": "identify(third_arm, ring) ← ¬visible(ring)",
            found + "If visible, the first arm reaches it.": "reach(first_arm, ring) ← visible(ring)",
            found + "If close enough, the first arm reaches it.": "reach(first_arm, ring) ← close_to(ring, first_arm)",
        },
    )


def test_a_sequence_word_before_a_colon_and_a_verbless_way_home(analyzer: Analyzer) -> None:
    # "Then:" had no ○, and "Then: back home." was a step with no action
    assert_templates(
        analyzer,
        {
            "The camera finds a ring. Then: the first arm grasps the ring.": "○ grasp(first_arm, ring)",
            "The first arm grasps the ring. Then: back home.": "○ move(Agent, home)",
            "The first arm opens the gripper, then back home.": ["open(first_arm, gripper)", "○ move(first_arm, home)"],
        },
    )


def test_the_region_of_interest_shows_and_a_thing_goes_to_an_arm(analyzer: Analyzer) -> None:
    # "shows" had been lost (the tagger's noun "interest shows") or the condition show(roi), and "the
    # ring goes to the other arm" move(Agent, arm); "This goes on until ... shows" a move of the arm
    grasped = "The first arm grasps the tissue. "
    assert_templates(
        analyzer,
        {
            grasped + "It raises the tissue and stops when the region of interest shows, when the force reaches its"
            " limit or when the height reaches its limit.": (
                "lift(first_arm, tissue) U (visible(roi) ∨ reached(max_force) ∨ reached(max_height))"
            ),
            grasped + "When the region of interest still does not show, the arm pulls the tissue toward the middle.": (
                "pull(Agent, tissue) ← ¬visible(roi)"
            ),
            grasped + "This goes on until the region of interest shows.": "repeat(procedure) U visible(roi)",
            "The first arm grasps the ring. If the target peg is far from this arm, the ring goes to the other arm.": (
                "transfer(Agent, ring) ← ¬close_to(peg, Agent)"
            ),
            "The first arm grasps the ring. The ring then passes to the second arm.": "○ transfer(Agent, ring)",
            # (an arm that goes to an arm moves)
            "The first arm goes to the second arm.": "move(first_arm, second_arm)",
        },
    )


def test_a_heading_of_a_loops_state_and_the_robot_going_on_like_this(analyzer: Analyzer) -> None:
    # "While ...:" over the steps had been a scene, "The arms go on like this until ..." a move, and
    # "Whichever gripper arm is closer reaches that point" had lost its reach (the tagger's noun)
    found = "The camera finds a ring. "
    assert_templates(
        analyzer,
        {
            "While some ring is not on its target peg:": "repeat(procedure) U placed(ring)",
            "As long as the region of interest is hidden:": "repeat(procedure) U visible(roi)",
            "Until all rings are on their target pegs:": "repeat(procedure) U placed(ring)",
            found + "The camera arm and the gripper arms go on like this until the region of interest can be seen.": (
                "repeat(procedure) U visible(roi)"
            ),
            found + "We go on in this way until all rings are on their pegs.": "repeat(procedure) U on(ring, peg)",
            # (not an arm going on to a place)
            found + "The first arm goes on to the peg.": "move(first_arm, peg)",
            "The camera selects a point. Whichever gripper arm is closer reaches that point and grasps the flap.": [
                "reach(Agent, point)",
                "grasp(Agent, flap)",
            ],
        },
    )
    # (a state joined to a step stays the step's: two steps at once)
    assert_templates(
        analyzer,
        {"While the first arm holds the ring, the second arm waits.": "wait(second_arm) U ¬held(ring, first_arm)"},
    )


def test_failing_that_after_an_until_is_the_thing_not_seen(analyzer: Analyzer) -> None:
    # "Failing that" had been no condition (the drag done always), and "If that fails" after an
    # until the condition `so`, which no planner knows
    lifted = (
        "The camera selects a point. The first arm grasps the tissue at the point. The flap is then lifted until"
        " the region of interest can be seen. "
    )
    assert_templates(
        analyzer,
        {
            lifted + "Failing that, the gripper drags the flap toward its centre.": "move(Agent, flap) ← ¬visible(roi)",
            lifted + "If that fails, the gripper drags the flap toward its centre.": (
                "move(Agent, flap) ← ¬visible(roi)"
            ),
            lifted + "If not, the gripper drags the flap toward its centre.": "move(Agent, flap) ← ¬visible(roi)",
            lifted + "If so, the gripper holds the flap.": "grasp(Agent, flap) ← visible(roi)",
            lifted + "Failing that, the gripper drags the flap. Failing that too, the gripper lets go of the flap.": (
                "release(Agent, flap) ← ¬visible(roi)"
            ),
            # (after an if, the if's state still holding)
            "If the region of interest is hidden, the first arm lifts the tissue. If that fails, it releases it.": (
                "release(first_arm, tissue) ← ¬visible(roi)"
            ),
        },
    )


def test_a_thing_on_its_target_peg_is_placed(analyzer: Analyzer) -> None:
    # "on its target peg" had been on(ring, peg), on any peg: "When a ring is not on its target
    # peg, the camera identifies it" left out every ring on a grey peg
    assert_templates(
        analyzer,
        {
            "If the ring is not on its target peg, the first arm grasps it.": "grasp(first_arm, ring) ← ¬placed(ring)",
            "If the ring is already on its own peg, the first arm waits.": "wait(first_arm) ← placed(ring)",
            "If the ring is on the peg of its colour, the first arm waits.": "wait(first_arm) ← placed(ring)",
            "If the ring is on the destination peg or on the board, the first arm waits.": (
                "wait(first_arm) ← placed(ring) ∨ on(ring, board)"
            ),
            # any peg, and the shipped text's "on their pegs", stay as they were
            "If the ring is on a grey peg, the first arm extracts it.": "extract(first_arm, ring) ← on(ring, peg)",
            "The procedure is repeated until all rings are on their pegs.": "repeat(procedure) U on(ring, peg)",
        },
    )


def test_no_things_left_is_the_end_of_the_work(analyzer: Analyzer) -> None:
    # "there are no rings left" had been ¬on(ring), which no planner knows
    assert_templates(
        analyzer,
        {
            "These steps are repeated until there are no rings left.": "repeat(procedure) U goal",
            "These steps are repeated until there are no rings left to move.": "repeat(procedure) U goal",
            "These steps are repeated until there is no ring left to place.": "repeat(procedure) U goal",
            # a place named: where it is left
            "These steps are repeated until no ring is left on the board.": "repeat(procedure) U ¬on(ring, board)",
        },
    )


def test_a_step_ordered_by_a_relative_stays_in_its_branch(analyzer: Analyzer) -> None:
    # "If C, A, after which B": B had been done whatever C ("; then"), and an otherwise after it
    # sent the arm to the peg twice
    assert_templates(
        analyzer,
        {
            "If the target peg is far from the gripper, the gripper hands the ring over to the other arm, after which"
            " the other arm reaches the target peg.": [
                "transfer(Agent, ring) ← ¬close_to(peg, Agent)",
                "○ (reach(Agent, peg) ← ¬close_to(peg, Agent))",
            ],
            "The camera identifies a ring, after which the first arm reaches it.": [
                "identify(third_arm, ring)",
                "○ reach(first_arm, ring)",
            ],
        },
    )


def test_a_contracted_is_before_a_state(analyzer: Analyzer) -> None:
    # "the ROI's exposed" had been read as a possessive: visible with no argument
    assert_templates(
        analyzer,
        {
            "The first arm lifts the flap until the ROI's exposed or the height limit's reached.": (
                "lift(first_arm, flap) U (visible(roi) ∨ reached(max_height))"
            ),
            "If the ROI's still hidden, the first arm pulls the flap towards the flap's centre.": (
                "pull(first_arm, flap) ← ¬visible(roi)"
            ),
            "If the point's close to the first arm, the first arm reaches it.": (
                "reach(first_arm, point) ← close_to(point, first_arm)"
            ),
            # a possessive stays one
            "The first arm moves to the flap's centre.": "move(first_arm, centre)",
        },
    )


def test_a_handoff_to_the_other_arm_is_a_transfer_of_the_thing(analyzer: Analyzer) -> None:
    # "do a handoff" had been do(handoff), "a hand-off" do(off), and the arm handed to the object
    # of the transfer (transfer(Agent, arm))
    assert_templates(
        analyzer,
        {
            "If the target peg is out of reach, do a handoff to the other arm.": "transfer(Agent) ← ¬close_to(peg, Agent)",
            "If the target peg is out of reach, do a hand-off to the other arm.": (
                "transfer(Agent) ← ¬close_to(peg, Agent)"
            ),
            "If the target peg is out of reach, perform a handover to the other arm.": (
                "transfer(Agent) ← ¬close_to(peg, Agent)"
            ),
            "The first arm does a hand-over of the ring to the second arm.": "transfer(first_arm, ring)",
            # a move to an arm is still one
            "The first arm moves to the second arm.": "move(first_arm, second_arm)",
        },
    )


def test_a_step_tables_row_is_its_doer_and_its_deed(analyzer: Analyzer) -> None:
    # "| 2 | closer gripper | reaches the ring |" had been read "2: closer gripper: reaches the
    # ring" (the doer lost), and a row with an if a scene (no step)
    assert_templates(
        analyzer,
        {
            "| 1 | camera | identifies a ring and its target peg |": (
                "identify(third_arm, ring) ∧ identify(third_arm, peg)"
            ),
            "| 4 | same gripper | transfers the ring to the other arm if the target peg is far from it |": (
                "transfer(Agent, ring) ← ¬close_to(peg, Agent)"
            ),
            "| 6 | the first arm | opens the gripper |": "open(first_arm, gripper)",
        },
    )


def test_a_depending_on_heading_is_what_its_items_it_names(analyzer: Analyzer) -> None:
    # the "it" of the items had been "nothing" (of "nothing else is needed") and the ring
    text = (
        "The camera identifies a ring. The gripper grasps the ring.\n"
        "Depending on where the ring is:\n- if it is on a peg, the gripper extracts it;\n"
        "- if it is on the board, nothing else is needed.\nDepending on the target peg:\n"
        "- if it is close to the gripper, the gripper keeps the ring;\n"
    )
    assert_templates(
        analyzer,
        {
            text + "- if it is far from the gripper, the gripper transfers the ring to the other arm.": (
                "transfer(Agent, ring) ← ¬close_to(peg, Agent)"
            ),
            # after the items, "it" is the nearest object again
            text + "- if it is far from the gripper, the gripper transfers the ring to the other arm.\n"
            "The gripper reaches the target peg. If it is on the board, the gripper waits.": (
                "wait(Agent) ← on(peg, board)"
            ),
        },
    )


def test_a_step_given_as_what_the_cycle_starts_with(analyzer: Analyzer) -> None:
    # the identify had been lost ("starts" the only finite verb)
    assert_templates(
        analyzer,
        {
            "Each cycle starts with the camera identifying a ring and its target peg.": (
                "identify(third_arm, ring) ∧ identify(third_arm, peg)"
            ),
            "The procedure begins with the camera locating a ring.": "identify(third_arm, ring)",
            "A ring whose target peg is out of reach is handed to the other arm.": (
                "transfer(Agent, ring) ← ¬close_to(peg, Agent)"
            ),
        },
    )


def test_a_misspelt_action_verb_is_read_as_meant(analyzer: Analyzer) -> None:
    # "identifes" had been the action identife, which no planner knows; a real word stays itself
    assert_templates(
        analyzer,
        {
            "The camera identifes a ring.": "identify(third_arm, ring)",
            "The gripper grapss the ring.": "grasp(Agent, ring)",
            "The first arm extrats the ring.": "extract(first_arm, ring)",
            "If the target peg is far, the ring is transfered to the other arm.": (
                "transfer(Agent, ring) ← ¬close_to(peg, Agent)"
            ),
            "The first arm teaches the ring.": "teach(first_arm, ring)",
        },
    )


def test_a_bracketed_condition_and_step_after_a_step(analyzer: Analyzer) -> None:
    # the condition had gone to the grasp, and the extract was done whatever it
    assert_templates(
        analyzer,
        {
            "The gripper grasps the ring (if the ring is on a peg, the gripper first extracts it).": [
                "grasp(Agent, ring)",
                "extract(Agent, ring) ← on(ring, peg)",
            ],
        },
    )


def test_a_limit_given_as_an_amount_or_passed(analyzer: Analyzer) -> None:
    # "exceeds 2 N" had been exceed(force, n), "by up to 3 cm" lost, "reaches 3 cm" reached(cm)
    assert_templates(
        analyzer,
        {
            "The first arm lifts the flap by up to 3 cm, stopping when the force exceeds 2 N or the ROI is visible.": (
                "lift(first_arm, flap) U (reached(max_height) ∨ reached(max_force) ∨ visible(roi))"
            ),
            "The first arm lifts the flap until the force exceeds the limit.": "lift(first_arm, flap) U reached(max_force)",
            "The first arm lifts the flap until the height reaches 3 cm.": "lift(first_arm, flap) U reached(max_height)",
            "The first arm lifts the flap by at most 30 mm.": "lift(first_arm, flap) U reached(max_height)",
            # passing a thing to an arm is still a transfer
            "If the first arm passes the ring to the second arm, the second arm grasps it.": (
                "grasp(second_arm, ring) ← transfer(first_arm, ring)"
            ),
        },
    )


def test_trying_again_and_still_nothing(analyzer: Analyzer) -> None:
    # "we try again" had been try(Agent), "Still nothing?" the condition nothing
    lifted = (
        "The camera selects a point. The first arm grasps the tissue at the point. The first arm lifts the tissue"
        " until the region of interest is visible. "
    )
    assert_templates(
        analyzer,
        {
            lifted + "Still nothing? The gripper lets go, and we try again with another point.": [
                "release(Agent) ← ¬visible(roi)",
                "repeat(procedure) U goal ← ¬visible(roi)",
            ],
            lifted + "If there is no change, start over.": "repeat(procedure) U goal ← ¬visible(roi)",
        },
    )


def test_a_sentence_that_announces_the_steps_is_no_step(analyzer: Analyzer) -> None:
    # "Try to expose the region of interest as follows." had been retract(roi), "Proceed as
    # follows" move(Agent)
    assert_templates(
        analyzer,
        {
            "Try to expose the region of interest as follows.": [],
            "To expose the region of interest, proceed as follows:": [],
            "The flap is retracted in the following way.": [],
            # (for each thing, still the repeat)
            "Each ring is transferred as follows.": "repeat(procedure) U goal",
        },
    )


def test_a_check_of_a_state_is_no_step(analyzer: Analyzer) -> None:
    # "Check whether ..." had been identify(Agent) ← on(ring, peg) (a plan step of no camera),
    # "Make sure that ..." make(Agent), "Verify that ..." verify(Agent)
    assert_templates(
        analyzer,
        {
            "Check whether the ring is on a peg; if so, extract it.": "extract(Agent, ring) ← on(ring, peg)",
            "Make sure that the ring is on the peg.": [],
            "Verify that the gripper is open.": [],
            # the camera's own step stays
            "The camera checks the ring.": "identify(third_arm, ring)",
        },
    )


def test_a_stop_after_an_until_says_when_it_ends(analyzer: Analyzer) -> None:
    # "Stop as soon as the ROI is exposed" after a lift until it had been a wait of its own (one
    # more step in every plan); a state of its own had not ended the lift before it
    lifted = (
        "The camera selects a point. The first arm grasps the tissue at the point. The first arm lifts the tissue"
        " until the ROI is visible or the maximum height is reached. "
    )
    both = "lift(first_arm, tissue) U (visible(roi) ∨ reached(max_height))"
    three = "lift(first_arm, tissue) U (visible(roi) ∨ reached(max_height) ∨ reached(max_force))"
    for stop, want in (("Stop as soon as the ROI is exposed.", both), ("Stop when the force is too high.", three)):
        doc = analyzer.analyze(THREE_ARMS + lifted + stop)
        assert [ltl.unicode(a.template) for s in doc.sentences[-2:] for a in s.actions] == [want, want], stop


def test_an_instrument_arm_label_over_its_steps(analyzer: Analyzer) -> None:
    # "Gripper arm nearest to the point: go to the point" had lost its move: "arm" read as a verb
    assert_templates(
        analyzer,
        {
            "The camera selects a point. Gripper arm nearest to the point: go to the point; grasp the flap.": [
                "move(Agent, point)",
                "grasp(Agent, flap)",
            ],
        },
    )


def test_the_state_of_the_arm_used_and_the_way_it_goes(analyzer: Analyzer) -> None:
    # "Use whichever arm is free to grasp the ring" had no step ("free to grasp"), "step by step"
    # had been the object of the lift, and ", and it stops when" a wait after a lift done once
    grasped = "The camera selects a point. The first arm grasps the tissue at the point. "
    assert_templates(
        analyzer,
        {
            "Use whichever arm is free to grasp the ring.": "grasp(Agent, ring)",
            "The surgeon uses whichever arm is nearer to reach the ring.": "reach(Agent, ring)",
            "Use the arm that is free to grasp the ring.": "grasp(Agent, ring)",
            grasped + "The first arm lifts the tissue step by step until the ROI is visible.": (
                "lift(first_arm, tissue) U visible(roi)"
            ),
            grasped + "The first arm lifts the tissue, and it stops when the ROI is visible.": (
                "lift(first_arm, tissue) U visible(roi)"
            ),
            grasped + "The tissue is lifted gradually, and the lift stops when the ROI is visible.": (
                "lift(Agent, tissue) U visible(roi)"
            ),
            # another arm's stop is its own
            grasped + "The first arm lifts the tissue and the second arm stops when the ROI is visible.": [
                "lift(first_arm, tissue)",
                "wait(second_arm) ← visible(roi)",
            ],
        },
    )


def test_an_opening_condition_with_no_comma(analyzer: Analyzer) -> None:
    # "If the ring is on a peg it extracts it" had been no step at all (the parser took the step
    # into the condition)
    grasped = "The camera identifies a ring. The first arm grasps it. "
    assert_templates(
        analyzer,
        {
            grasped + "If the ring is on a peg it extracts it.": "extract(first_arm, ring) ← on(ring, peg)",
            grasped + "The gripper grasps the ring, and if the ring is on a peg it extracts it.": [
                "grasp(Agent, ring)",
                "extract(Agent, ring) ← on(ring, peg)",
            ],
            "The camera selects a point. The first arm grasps the tissue at the point. If the ROI is still hidden the"
            " gripper moves the tissue toward the centre.": "move(Agent, tissue) ← ¬visible(roi)",
            # a doer inside the condition is not its step
            grasped + "If the camera sees that the first arm holds it, the second arm waits.": (
                "wait(second_arm) ← identify(third_arm)"
            ),
        },
    )


def test_a_second_condition_joined_by_and(analyzer: Analyzer) -> None:
    # "..., and (then,) if C2, B" after "If C1, A" had given B the condition C1 (C2 lost), and
    # ", and if not, B" had been B under C1 itself
    found = "The camera identifies a ring. The gripper grasps the ring. "
    assert_templates(
        analyzer,
        {
            found + "If the ring is on a peg, it extracts it, and then, if the target peg is far from it, it transfers"
            " the ring to the other arm.": [
                "extract(Agent, ring) ← on(ring, peg)",
                "○ (transfer(Agent, ring) ← ¬close_to(peg, Agent))",
            ],
            "The camera identifies a ring. If the ring is close to the first arm, the first arm reaches it, and if"
            " not, the second arm reaches it.": [
                "reach(first_arm, ring) ← close_to(ring, first_arm)",
                "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
            ],
            # with no condition before, the and-if was read so already
            found + "The gripper grasps the ring, and if the ring is on a peg, it extracts it.": [
                "grasp(Agent, ring)",
                "extract(Agent, ring) ← on(ring, peg)",
            ],
        },
    )


def test_announcing_the_steps_and_moving_on_to_the_next_thing(analyzer: Analyzer) -> None:
    # "does the following" had been do(Agent, following); "move on to the next ring" a move to the ring
    assert_templates(
        analyzer,
        {
            "For each ring, the robot does the following.": "repeat(procedure) U goal",
            "The camera does the following for each ring.": "repeat(procedure) U goal",
            "The following steps are carried out for each ring:": "repeat(procedure) U goal",
            "Do the following:": [],
            "Move on to the next ring until all rings are on their pegs.": "repeat(procedure) U on(ring, peg)",
            "Then, the robot moves on to the next ring.": "○ (repeat(procedure) U goal)",
            "Proceed to the next ring.": "repeat(procedure) U goal",
            # an arm that goes somewhere still moves
            "The arm moves to the next peg.": "move(Agent, peg)",
            "The first arm proceeds to the next ring.": "move(first_arm, ring)",
        },
    )


def test_there_are_things_that_and_a_second_by_phrase(analyzer: Analyzer) -> None:
    # "there are rings that are not on their pegs" had been be(ring, that); a second by-phrase (the
    # otherwise's arm) had become the doer of the first branch; ", or by the second arm if it is
    # not" had been lost or joined to the condition
    found = "The camera identifies a ring. "
    reach = [
        "reach(first_arm, ring) ← close_to(ring, first_arm)",
        "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
    ]
    assert_templates(
        analyzer,
        {
            "The whole sequence is repeated as long as there are rings that are not on their pegs.": (
                "repeat(procedure) U on(ring, peg)"
            ),
            "If there is a ring that is on a peg, the gripper extracts it.": "extract(Agent, ring) ← on(ring, peg)",
            found + "The ring is reached by the first arm if it is close to the first arm; otherwise, by the second"
            " arm.": reach,
            found + "The ring is reached by the first arm if it is close to the first arm, or by the second arm if it"
            " is not.": reach,
            found + "The first arm reaches the ring if it is close to it, or the second arm if not.": [
                "reach(first_arm, ring) ← close_to(ring, first_arm)",
                "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
            ],
        },
    )


def test_a_stop_whose_subject_is_the_step(analyzer: Analyzer) -> None:
    # "Lifting stops when ..." had been a scene (no doer), and the lift was done once
    lifts = "The camera selects a point. The first arm lifts the tissue. "
    assert_templates(
        analyzer,
        {
            lifts + "Lifting stops when the maximum height is reached, the maximum force is reached or the region of"
            " interest is visible.": "lift(first_arm, tissue) U (reached(max_height) ∨ reached(max_force) ∨ visible(roi))",
            lifts + "The lifting stops once the ROI is visible.": "lift(first_arm, tissue) U visible(roi)",
            lifts + "The lift stops when the force is too high.": "lift(first_arm, tissue) U reached(max_force)",
        },
    )


def test_notes_with_plus_signs_goals_and_which_clauses(analyzer: Analyzer) -> None:
    # "identify ring + target peg" (and "ring and target peg") had been the peg's identify alone;
    # "until the goal is reached" had been reached(goal); ", which it extracts if ..." had lost the
    # extract and given its condition to the grasp
    found = "The camera identifies a ring. "
    assert_templates(
        analyzer,
        {
            "camera: identify ring + target peg.": "identify(third_arm, ring) ∧ identify(third_arm, peg)",
            "camera: identify ring and target peg.": "identify(third_arm, ring) ∧ identify(third_arm, peg)",
            "The first arm reaches & grasps the ring.": ["reach(first_arm, ring)", "grasp(first_arm, ring)"],
            "Repeat until the goal is reached.": "repeat(procedure) U goal",
            "The procedure is repeated until the goal is met.": "repeat(procedure) U goal",
            found + "The gripper grasps the ring, which it extracts if the ring is on a peg.": [
                "grasp(Agent, ring)",
                "extract(Agent, ring) ← on(ring, peg)",
            ],
            "The camera selects a point, which the closer arm then reaches.": [
                "select(third_arm, point)",
                "○ reach(Agent, point)",
            ],
            # a relative clause of state still describes its noun, and so does one of another doer
            found + "The gripper grasps the ring, which lies on a peg.": "grasp(Agent, ring)",
            found + "The gripper grasps the ring, which the camera sees.": "grasp(Agent, ring)",
        },
    )


def test_a_step_said_as_done_in_an_opening_clause(analyzer: Analyzer) -> None:
    # "After grasping the ring, ..." with no grasp before had dropped the grasp (a time clause)
    found = "The camera identifies a ring. "
    assert_templates(
        analyzer,
        {
            found + "After grasping the ring, the gripper extracts it if it is on a peg.": [
                "grasp(Agent, ring)",
                "extract(Agent, ring) ← on(ring, peg)",
            ],
            found + "Having grasped it, the first arm extracts it.": [
                "grasp(first_arm, ring)",
                "extract(first_arm, ring)",
            ],
            # said in the step before: the clause only says when
            found
            + "The first arm grasps the ring. After grasping the ring, it extracts it.": "extract(first_arm, ring)",
            "The camera selects a point. The first arm reaches the point. After reaching the point, the gripper grasps"
            " the tissue.": "grasp(Agent, tissue)",
        },
    )


def test_limits_said_as_passed_or_as_a_place_and_a_verb_kept_on(analyzer: Analyzer) -> None:
    # "the force limit is exceeded" had been exceeded(max_force); "the force is at its maximum"
    # at(force, maximum); "... on the peg or the ROI is visible" had added on(ring, roi); "it pulls the
    # tissue upwards, and it keeps pulling until ..." had been pull(Agent) U ..., no lift
    grasped = "The camera selects a point. The first arm grasps the tissue. "
    assert_templates(
        analyzer,
        {
            "The first arm lifts the flap until the force limit is exceeded.": "lift(first_arm, flap) U reached(max_force)",
            "The first arm lifts the flap until the height limit is passed.": "lift(first_arm, flap) U reached(max_height)",
            "The first arm lifts the flap until the tissue is at the maximum height, the force is at its maximum or"
            " the region of interest is visible.": (
                "lift(first_arm, flap) U (reached(max_height) ∨ reached(max_force) ∨ visible(roi))"
            ),
            "The first arm lifts the flap until the ring is on the peg or the region of interest is visible.": (
                "lift(first_arm, flap) U (on(ring, peg) ∨ visible(roi))"
            ),
            grasped
            + "Then it pulls the tissue upwards, and it keeps pulling until the region of interest is visible.": (
                "○ (lift(first_arm, tissue) U visible(roi))"
            ),
            grasped + "It lifts the tissue and keeps lifting until the ROI is visible.": (
                "lift(first_arm, tissue) U visible(roi)"
            ),
            # a place is still a place
            "If the ring is at the peg, the arm opens the gripper.": "open(Agent, gripper) ← at(ring, peg)",
        },
    )


def test_who_acts_when_both_arms_can(analyzer: Analyzer) -> None:
    # "if both can, the first arm does" had been a second grasp under the unknown condition "both"
    both = "close_to(ring, first_arm) ∧ close_to(ring, second_arm)"
    found = "The camera identifies a ring. "
    assert_templates(
        analyzer,
        {
            found + "The arm that can reach the ring picks it up; if both can, the first arm does.": [
                f"grasp(Agent, ring) ← ¬({both})",
                f"grasp(first_arm, ring) ← {both}",
            ],
            found + "The arm that can reach the ring picks it up. If both arms can reach it, the second arm does.": (
                f"grasp(second_arm, ring) ← {both}"
            ),
        },
    )


def test_an_operator_looking_through_the_camera_and_guiding_the_holding_arm(analyzer: Analyzer) -> None:
    # "Looking through the camera, ..." had left the identify with no agent; "guides the arm holding the
    # ring to the target peg" had been move(Agent) (the peg hung on "holding")
    found = "The camera identifies a ring. "
    assert_templates(
        analyzer,
        {
            "Looking through the camera, the operator identifies a ring.": "identify(third_arm, ring)",
            "Looking at the camera image, the surgeon identifies a ring.": "identify(third_arm, ring)",
            found + "The operator guides the arm holding the ring to the target peg.": "move(Agent, peg)",
            found + "The operator moves the arm that holds the ring to the target peg.": "move(Agent, peg)",
        },
    )


def test_terse_tissue_notes_and_a_list_of_stops(analyzer: Analyzer) -> None:
    # "Select, with the camera, a grasping point" had been a scene ("Select" an adjective); "ROI still
    # not visible?" ¬roi; "Done when the ROI is visible." the step before again; "stops lifting as soon
    # as any of the following happens: A, B, or C" an until identify(any) and two reaches
    lifts = "The camera selects a point. The first arm lifts the tissue. "
    assert_templates(
        analyzer,
        {
            "Select, with the camera, a grasping point far from the attachment points.": "select(third_arm, point)",
            "The camera arm selects, with the camera, a grasping point.": "select(third_arm, point)",
            lifts + "ROI still not visible? Release the tissue.": "release(Agent, tissue) ← ¬visible(roi)",
            lifts + "If ROI not yet visible, release the tissue.": "release(Agent, tissue) ← ¬visible(roi)",
            lifts + "Done when the ROI is visible.": "repeat(procedure) U visible(roi)",
            "The camera selects a point. The first arm grasps the tissue. The gripper then lifts the tissue and stops"
            " lifting as soon as any of the following happens: the maximum height is reached, the maximum force is"
            " reached, or the region of interest becomes visible.": (
                "○ (lift(Agent, tissue) U (reached(max_height) ∨ reached(max_force) ∨ visible(roi)))"
            ),
        },
    )


def test_an_arm_that_lets_the_other_arm_take_the_ring_hands_it_over(analyzer: Analyzer) -> None:
    # it had been the first arm's own grasp
    found = "The camera identifies a ring. "
    assert_templates(
        analyzer,
        {
            found + "The first arm lets the second arm take the ring.": "transfer(first_arm, ring)",
            found + "The first arm allows the second arm to grasp the ring.": "transfer(first_arm, ring)",
            # the surgeon lets the arm act: its grasp
            found + "The surgeon lets the second arm take the ring.": "grasp(second_arm, ring)",
        },
    )


def test_a_second_state_of_a_condition_with_an_arm_as_its_subject(analyzer: Analyzer) -> None:
    # "... and the first arm holds it," had been a grasp step under the first state, and "... and the
    # gripper holds it" had been lost
    found = "The camera identifies a ring. "
    assert_templates(
        analyzer,
        {
            found + "If the ring is on a peg and the first arm holds it, the first arm extracts it.": (
                "extract(first_arm, ring) ← on(ring, peg) ∧ held(ring, first_arm)"
            ),
            found + "If the ring is on a peg and the gripper holds it, it extracts it.": (
                "extract(Agent, ring) ← on(ring, peg) ∧ held(ring, Agent)"
            ),
            # with no comma, the arm still starts the main clause
            found + "If the ring is close to the first arm the first arm grasps it.": (
                "grasp(first_arm, ring) ← close_to(ring, first_arm)"
            ),
        },
    )


def test_a_verb_the_parser_joined_to_the_place_before_it(analyzer: Analyzer) -> None:
    # "goes to the ring and grabs it": "grabs" had been joined to "the ring", and the grasp lost
    assert_templates(
        analyzer,
        {
            "The camera finds a ring. The closest gripper then goes to the ring and grabs it.": [
                "○ move(Agent, ring)",
                "○ grasp(Agent, ring)",
            ],
            "The camera finds a ring. The first arm reaches the ring and grabs it.": [
                "reach(first_arm, ring)",
                "grasp(first_arm, ring)",
            ],
        },
    )


def test_stopping_at_the_limits(analyzer: Analyzer) -> None:
    # ", stopping at the height limit, at the force limit, or as soon as the ROI shows" had been the
    # lift done once, then a wait for the ROI
    grasped = "The camera selects a point. The first arm grasps the tissue. "
    assert_templates(
        analyzer,
        {
            grasped + "The gripper then pulls the tissue up, stopping at the height limit, at the force limit, or as"
            " soon as the region of interest shows.": (
                "○ (lift(Agent, tissue) U (reached(max_height) ∨ reached(max_force) ∨ visible(roi)))"
            ),
            grasped + "It lifts the tissue and stops at the height limit or at the force limit.": (
                "lift(first_arm, tissue) U (reached(max_height) ∨ reached(max_force))"
            ),
            # a place is no limit (the stop stays what it was)
            "The camera identifies a ring. The first arm moves to the peg and stops at the peg.": [
                "move(first_arm, peg)",
                "wait(first_arm)",
            ],
        },
    )


def test_a_doers_label_over_a_conditioned_step(analyzer: Analyzer) -> None:
    # "Gripper: if C, transfer ..." had been a scene (the parser rooted it on the label)
    assert_templates(
        analyzer,
        {
            "The camera finds a ring. The first arm grasps it. Gripper: if the target peg is not close, transfer the"
            " ring to the other arm.": "transfer(Agent, ring) ← ¬close_to(peg, Agent)",
            "The camera finds a ring. Gripper: grasp the ring; if it is on a peg, extract it.": [
                "grasp(Agent, ring)",
                "extract(Agent, ring) ← on(ring, peg)",
            ],
        },
    )


def test_a_list_of_imperatives_with_no_articles(analyzer: Analyzer) -> None:
    # "then grasp ring" had been a noun ("grasp" with "ring" its object), and the grasp lost
    assert_templates(
        analyzer,
        {
            "identify ring, then reach ring, then grasp ring.": [
                "identify(Agent, ring)",
                "○ reach(Agent, ring)",
                "○ grasp(Agent, ring)",
            ],
            "identify ring -> reach ring -> grasp ring.": [
                "identify(Agent, ring)",
                "○ reach(Agent, ring)",
                "○ grasp(Agent, ring)",
            ],
        },
    )


def test_an_instrument_case_split_with_and_if_it_is_not(analyzer: Analyzer) -> None:
    # ", and with the second arm if it is not" had been joined to the condition (with(ring,
    # second_arm)), and "that arm" had been any arm
    assert_templates(
        analyzer,
        {
            "The camera finds a ring. We reach the ring with the first arm if it is close to that arm, and with the"
            " second arm if it is not.": [
                "reach(first_arm, ring) ← close_to(ring, first_arm)",
                "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
            ],
            "The camera finds a ring. The first arm reaches it if it is close to it, and the second arm reaches it"
            " if it is not.": [
                "reach(first_arm, ring) ← close_to(ring, first_arm)",
                "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
            ],
        },
    )


def test_this_arm_after_a_condition_that_names_one(analyzer: Analyzer) -> None:
    # "this arm" (that arm) had been any arm; "the same arm" after a step is still that step's arm
    assert_templates(
        analyzer,
        {
            "The camera finds a ring. If the ring is close to the first arm, this arm reaches it; otherwise, the"
            " second arm reaches it.": [
                "reach(first_arm, ring) ← close_to(ring, first_arm)",
                "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
            ],
            "The camera finds a ring. If the ring is close to the second arm, that arm grasps it.": (
                "grasp(second_arm, ring) ← close_to(ring, second_arm)"
            ),
            "The second arm grasps the ring. Then, the same arm lifts it.": "○ lift(second_arm, ring)",
        },
    )


def test_an_arm_close_to_nothing_named_is_close_to_the_thing(analyzer: Analyzer) -> None:
    # "If both arms are equally close" had been close_to(first_arm) ∧ close_to(second_arm), which no
    # planner knows
    assert_templates(
        analyzer,
        {
            "The camera finds a ring. If both arms are equally close, the first arm reaches it.": (
                "reach(first_arm, ring) ← close_to(ring, first_arm) ∧ close_to(ring, second_arm)"
            ),
            "The camera finds a ring. If the first arm is close, it reaches the ring; otherwise, the second arm"
            " reaches it.": [
                "reach(first_arm, ring) ← close_to(ring, first_arm)",
                "reach(second_arm, ring) ← ¬close_to(ring, first_arm)",
            ],
        },
    )


def test_a_stop_after_a_loop_back_ends_the_procedure(analyzer: Analyzer) -> None:
    # "Stop once the ROI is visible." after "go back to step 1" had been a wait, one more step at the
    # end of every plan; after a lift it still ends the lift
    loop = (
        "The camera selects a grasping point. The gripper grasps the tissue at the point and lifts it. If the region"
        " of interest is not visible, the gripper releases the tissue and we go back to step 1. "
    )
    assert_templates(
        analyzer,
        {
            loop + "Stop once the region of interest is visible.": "repeat(procedure) U visible(roi)",
            loop + "We stop when the region of interest is visible.": "repeat(procedure) U visible(roi)",
        },
    )
    assert_templates(
        analyzer,
        {
            "The gripper lifts the tissue. Stop once the region of interest is visible.": "lift(Agent, tissue) U visible(roi)"
        },
    )


def test_the_cameras_check_whether_is_no_step(analyzer: Analyzer) -> None:
    # "The camera then checks whether the ring is on a peg" had been identify(third_arm) ← on(ring,
    # peg), which no planner knows; the state it checks is still what "If it is" asks
    doc = analyzer.analyze(
        THREE_ARMS + "The camera finds a ring. The first arm grasps it. The camera then checks whether the ring is on"
        " a peg. If it is, the gripper extracts the ring."
    )
    check, extract = doc.sentences[-2:]
    assert (check.kind, check.templates) == ("descriptive", ())
    assert [ltl.unicode(t) for t in extract.templates] == ["extract(Agent, ring) ← on(ring, peg)"]


def test_when_that_is_done_is_the_next_step(analyzer: Analyzer) -> None:
    # "When that is done" had been done(that), which no planner knows, and "it" after it was "that"
    assert_templates(
        analyzer,
        {
            "The first arm reaches the ring. When that is done, the gripper grasps it.": "○ grasp(Agent, ring)",
            "The first arm reaches the ring. When this step is complete, the gripper grasps it.": (
                "○ grasp(Agent, ring)"
            ),
            "The first arm lifts the tissue. When the lift is done, the gripper releases it.": (
                "○ release(Agent, tissue)"
            ),
        },
    )


def test_an_until_list_of_limits_with_no_verbs(analyzer: Analyzer) -> None:
    # "until max height, max force, or ROI visible" had been U roi (the last noun of the list)
    assert_templates(
        analyzer,
        {
            "The gripper lifts the tissue until max height, max force, or ROI visible.": (
                "lift(Agent, tissue) U (reached(max_height) ∨ reached(max_force) ∨ visible(roi))"
            ),
            "Lift tissue until the height limit or the force limit.": (
                "lift(Agent, tissue) U (reached(max_height) ∨ reached(max_force))"
            ),
        },
    )


def test_a_step_after_an_until_and_then(analyzer: Analyzer) -> None:
    # the step after ", (and) then" had been one more state of the until: visible(roi) ∧ release(roi)
    assert_templates(
        analyzer,
        {
            "Lift the tissue until the ROI is visible, then release it.": [
                "lift(Agent, tissue) U visible(roi)",
                "○ release(Agent, tissue)",
            ],
            "The gripper lifts the tissue until the region of interest is visible, and then it releases the tissue.": [
                "lift(Agent, tissue) U visible(roi)",
                "○ release(Agent, tissue)",
            ],
            "The gripper lifts the tissue until the ROI is visible or the force limit is reached.": (
                "lift(Agent, tissue) U (visible(roi) ∨ reached(max_force))"
            ),
        },
    )


def test_a_note_of_imperatives_with_no_articles(analyzer: Analyzer) -> None:
    # "Open gripper" had been an adjective (the open lost), "release tissue" a clause of the select,
    # and "If target peg far from gripper" the condition gripper
    assert_templates(
        analyzer,
        {
            "Open gripper, move arm home.": ["open(Agent, gripper)", "move(Agent, home)"],
            "If ROI still not visible: release tissue, select new point.": [
                "release(Agent, tissue) ← ¬visible(roi)",
                "select(Agent, point) ← ¬visible(roi)",
            ],
            "The camera finds a ring. If target peg far from gripper: transfer ring to other arm.": (
                "transfer(Agent, ring) ← ¬close_to(peg, Agent)"
            ),
            "Open grippers are shown.": [],
        },
    )


def test_a_hand_over_said_as_a_take_and_a_let_go(analyzer: Analyzer) -> None:
    # a grasp of the ring another arm holds had been a grasp (which no planner can do) and a
    # release; "lets go of it" after "and" had been release(first_arm) of nothing and a move
    grasped = "The first arm grasps the ring. "
    assert_templates(
        analyzer,
        {
            grasped + "Then, the second arm takes the ring and the first arm lets go of it.": (
                "○ transfer(first_arm, ring)"
            ),
            grasped + "If the target peg is not close to the gripper, the other arm grasps the ring and the gripper"
            " releases it.": "transfer(Agent, ring) ← ¬close_to(peg, Agent)",
            grasped + "If the target peg is not close to the gripper, the other arm takes the ring from it.": (
                "transfer(first_arm, ring) ← ¬close_to(peg, Agent)"
            ),
            # one arm that grasps and lets go is no hand-over
            "The gripper grasps the ring and releases it.": ["grasp(Agent, ring)", "release(Agent, ring)"],
            "The camera finds a ring on a peg. The second arm takes the ring from it.": "grasp(second_arm, ring)",
        },
    )


def test_except_when_is_unless(analyzer: Analyzer) -> None:
    # "except when C" had been lost, and the transfer done always
    assert_templates(
        analyzer,
        {
            "The gripper grasps the ring. Except when the target peg is close to the gripper, the gripper transfers"
            " the ring to the other arm.": "transfer(Agent, ring) ← ¬close_to(peg, Agent)",
            "The gripper grasps the ring. The gripper extracts the ring, except if it is on the board.": (
                "extract(Agent, ring) ← ¬on(ring, board)"
            ),
        },
    )


def test_a_step_in_a_relative_clause_on_the_closer_arm(analyzer: Analyzer) -> None:
    # "..., which extracts it if it is on a peg" had been lost, its condition given to the grasp
    assert_templates(
        analyzer,
        {
            "The camera finds a ring. It is then grasped by the closer arm, which extracts it if it is on a peg.": [
                "○ grasp(Agent, ring)",
                "○ (extract(Agent, ring) ← on(ring, peg))",
            ],
            "The camera finds a ring. The ring is held by the gripper, which holds it firmly.": "grasp(Agent, ring)",
        },
    )


def test_a_thing_brought_to_another_arm_is_handed_over(analyzer: Analyzer) -> None:
    # "brings (moves, carries) the ring over to the second arm" had been move(first_arm, ring)
    grasped = "The first arm grasps the ring. "
    assert_templates(
        analyzer,
        {
            grasped + "The first arm brings the ring over to the second arm.": "transfer(first_arm, ring)",
            grasped + "The gripper carries the ring over to the other gripper.": "transfer(Agent, ring)",
            # a move of the arm itself, or of the thing to a place, stays a move
            grasped + "The first arm moves to the second arm.": "move(first_arm, second_arm)",
            grasped + "The first arm moves the ring to the target peg.": "move(first_arm, peg)",
        },
    )


def test_a_future_with_going_to_is_the_step(analyzer: Analyzer) -> None:
    # "is going to reach it" had been move(Agent) (the "going"), and the reach lost
    assert_templates(
        analyzer,
        {
            "The camera finds a ring. The first arm is going to reach the ring.": "reach(first_arm, ring)",
            "The camera finds a ring. The arm which is more close to the ring is going to reach it.": (
                "reach(Agent, ring)"
            ),
            # going to a place is still a move
            "The camera finds a ring. The first arm is going to the ring.": "move(first_arm, ring)",
        },
    )


def test_a_lift_as_high_as_it_goes_ends_at_the_height_limit(analyzer: Analyzer) -> None:
    # "to the maximum height" and "as high as possible" had been a lift with no end
    assert_templates(
        analyzer,
        {
            "The gripper lifts the tissue to the maximum height.": "lift(Agent, tissue) U reached(max_height)",
            "The gripper raises the tissue as high as possible.": "lift(Agent, tissue) U reached(max_height)",
            "The gripper lifts the tissue as high as it can, or until the region of interest is visible.": (
                "lift(Agent, tissue) U (reached(max_height) ∨ visible(roi))"
            ),
            "The gripper moves the tissue to the centre of the flap.": "move(Agent, centre)",
        },
    )


def test_a_state_only_part_of_the_way_there_does_not_hold(analyzer: Analyzer) -> None:
    # "only partly visible" had been visible(roi): the pull was done once the ROI showed
    assert_templates(
        analyzer,
        {
            "If the region of interest is only partly visible, the gripper pulls the flap toward its centre.": (
                "pull(Agent, flap) ← ¬visible(roi)"
            ),
            "If the region of interest is fully visible, the gripper stops.": "wait(Agent) ← visible(roi)",
        },
    )


def test_a_step_that_fails_is_a_condition_of_no_thing(analyzer: Analyzer) -> None:
    # "If the grasp fails" had been fail(grasp), and the "it" after it the grasp
    assert_templates(
        analyzer,
        {
            "The camera finds a ring. The first arm grasps it. If the grasp fails, the first arm grasps it again.": (
                "grasp(first_arm, ring) ← fails"
            ),
        },
    )


def test_no_thing_that_is_not_is_every_thing_that_is(analyzer: Analyzer) -> None:
    # "until there is no ring that is not on its peg" had been ¬on(ring, peg): the loop ended at once
    assert_templates(
        analyzer,
        {
            "The camera finds a ring. The procedure is repeated until there is no ring that is not on its peg.": (
                "repeat(procedure) U on(ring, peg)"
            ),
            "The camera finds a ring. If there is a ring that is not on its peg, the camera finds it.": (
                "identify(third_arm, ring) ← ¬on(ring, peg)"
            ),
            "The camera finds a ring. If there is no ring that is on the board, the first arm waits.": (
                "wait(first_arm) ← ¬on(ring, board)"
            ),
        },
    )


def test_the_arm_on_the_same_side_as_the_ring(analyzer: Analyzer) -> None:
    # "as the ring reaches it" had been a clause under the arm, and the sentence a scene
    assert_templates(
        analyzer,
        {
            "The camera identifies a ring. The arm on the same side as the ring reaches it.": "reach(Agent, ring)",
            "The camera identifies a ring. The gripper on the same side as the ring grasps it and lifts it.": [
                "grasp(Agent, ring)",
                "lift(Agent, ring)",
            ],
            "The camera identifies a ring. The ring lies on the same side as the first arm.": [],
        },
    )
