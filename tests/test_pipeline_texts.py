"""What the pipeline extracts from each shipped text, sentence by sentence (kind, actions, templates).

Each row: (kind, [(action, agent, object, operators, Unicode template), ...]) for one sentence, in
text order. These are the targets in CONTRACTS.md; a change here is a change of behaviour.
"""

from pathlib import Path

import pytest

from core import ltl
from core.pipeline import Analyzer

TEXTS = Path(__file__).resolve().parent.parent / "texts"

pytestmark = pytest.mark.model

EXPECTED = {
    "suturing_surgeon.txt": [
        ("setup", []),
        ("setup", []),
        ("setup", []),
        ("descriptive", []),
        ("descriptive", []),
        ("procedural", [("identify", "third_arm", "needle", (), "identify(third_arm, needle)")]),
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
                    "grasp",
                    "second_arm",
                    "needle",
                    ("implies", "not"),
                    "grasp(second_arm, needle) ← ¬close_to(needle, first_arm)",
                ),
            ],
        ),
        ("procedural", [("insert", "first_arm", "needle", ("next",), "○ insert(first_arm, needle)")]),
        ("procedural", [("grasp", "second_arm", "needle", ("next",), "○ grasp(second_arm, needle)")]),
        ("procedural", [("release", "first_arm", "needle", ("next",), "○ release(first_arm, needle)")]),
        ("procedural", [("pull", "second_arm", "needle", ("until",), "pull(second_arm, needle) U tight(thread)")]),
        ("procedural", [("transfer", None, "needle", ("next",), "○ transfer(Agent, needle)")]),
        ("procedural", [("repeat", None, "procedure", ("until",), "repeat(procedure) U placed(stitch)")]),
    ],
    "needle_handoff_robot.txt": [
        ("setup", []),
        ("setup", []),
        ("descriptive", []),
        ("procedural", [("identify", "third_arm", "needle", (), "identify(third_arm, needle)")]),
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
                (
                    "grasp",
                    "second_arm",
                    "needle",
                    ("implies", "not"),
                    "grasp(second_arm, needle) ← ¬close_to(needle, first_arm)",
                ),
            ],
        ),
        ("procedural", [("lift", None, "needle", ("next",), "○ lift(Agent, needle)")]),
        # "the other needle driver grasps the needle and the first needle driver releases it": the
        # hand-off, which the arm that lets go does
        ("procedural", [("transfer", "first_arm", "needle", ("next",), "○ transfer(first_arm, needle)")]),
        ("procedural", [("move", "second_arm", "tissue", ("next",), "○ move(second_arm, tissue)")]),
        ("procedural", [("repeat", None, "procedure", ("until",), "repeat(procedure) U held(needle, second_arm)")]),
    ],
    "peg_transfer_robot.txt": [
        ("setup", []),
        ("setup", []),
        ("descriptive", []),
        ("descriptive", []),
        (
            "procedural",
            [("identify", "third_arm", "ring", ("and",), "identify(third_arm, ring) ∧ identify(third_arm, peg)")],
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
        ("procedural", [("grasp", None, "ring", ("next",), "○ grasp(Agent, ring)")]),
        ("procedural", [("extract", None, "ring", ("implies",), "extract(Agent, ring) ← on(ring, peg)")]),
        (
            "procedural",
            [("transfer", None, "ring", ("implies", "not"), "transfer(Agent, ring) ← ¬close_to(peg, Agent)")],
        ),
        ("procedural", [("reach", None, "peg", ("next",), "○ reach(Agent, peg)")]),
        ("procedural", [("place", None, "ring", ("next",), "○ place(Agent, ring)")]),
        (
            "procedural",
            [
                ("open", None, "gripper", ("next",), "○ open(Agent, gripper)"),
                ("move", None, "home", ("next",), "○ move(Agent, home)"),
            ],
        ),
        ("procedural", [("repeat", None, "procedure", ("until",), "repeat(procedure) U on(ring, peg)")]),
    ],
    "peg_transfer_surgeon.txt": [
        ("setup", []),
        ("setup", []),
        ("setup", []),
        ("descriptive", []),
        ("descriptive", []),
        (
            "procedural",
            [("identify", "third_arm", "ring", ("and",), "identify(third_arm, ring) ∧ identify(third_arm, peg)")],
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
        ("procedural", [("grasp", None, "ring", ("next",), "○ grasp(Agent, ring)")]),
        ("procedural", [("extract", None, "ring", ("implies",), "extract(Agent, ring) ← on(ring, peg)")]),
        (
            "procedural",
            [("transfer", None, "ring", ("implies", "not"), "transfer(Agent, ring) ← ¬close_to(peg, Agent)")],
        ),
        ("procedural", [("reach", None, "peg", ("next",), "○ reach(Agent, peg)")]),
        ("procedural", [("place", None, "ring", ("next",), "○ place(Agent, ring)")]),
        (
            "procedural",
            [
                ("open", None, "gripper", ("next",), "○ open(Agent, gripper)"),
                ("move", None, "home", ("next",), "○ move(Agent, home)"),
            ],
        ),
        ("procedural", [("repeat", None, "procedure", ("until",), "repeat(procedure) U on(ring, peg)")]),
    ],
    "tissue_retraction_robot.txt": [
        ("setup", []),
        ("setup", []),
        ("setup", []),
        ("descriptive", []),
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
        ("procedural", [("grasp", None, "tissue", ("next",), "○ grasp(Agent, tissue)")]),
        (
            "procedural",
            [
                (
                    "lift",
                    None,
                    "tissue",
                    ("until", "or"),
                    "lift(Agent, tissue) U (reached(max_height) ∨ reached(max_force) ∨ visible(roi))",
                )
            ],
        ),
        ("procedural", [("move", None, "tissue", ("implies", "not"), "move(Agent, tissue) ← ¬visible(roi)")]),
        (
            "procedural",
            [
                ("release", None, "tissue", ("implies", "not"), "release(Agent, tissue) ← ¬visible(roi)"),
                ("select", "third_arm", "point", ("implies", "not"), "select(third_arm, point) ← ¬visible(roi)"),
            ],
        ),
        ("procedural", [("repeat", None, "procedure", ("until",), "repeat(procedure) U visible(roi)")]),
    ],
    "tissue_retraction_surgeon.txt": [
        ("setup", []),
        ("setup", []),
        ("descriptive", []),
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
        ("procedural", [("grasp", None, "tissue", ("next",), "○ grasp(Agent, tissue)")]),
        (
            "procedural",
            [
                (
                    "lift",
                    None,
                    "tissue",
                    ("until", "or"),
                    "lift(Agent, tissue) U (reached(max_height) ∨ reached(max_force) ∨ visible(roi))",
                )
            ],
        ),
        ("procedural", [("move", None, "tissue", ("implies", "not"), "move(Agent, tissue) ← ¬visible(roi)")]),
        (
            "procedural",
            [
                ("release", None, "tissue", ("implies", "not"), "release(Agent, tissue) ← ¬visible(roi)"),
                ("select", "third_arm", "point", ("implies", "not"), "select(third_arm, point) ← ¬visible(roi)"),
            ],
        ),
        ("procedural", [("repeat", None, "procedure", ("until",), "repeat(procedure) U visible(roi)")]),
    ],
}


@pytest.fixture(scope="module")
def analyzer() -> Analyzer:
    return Analyzer()


def rows(analyzer: Analyzer, text: str) -> list[tuple[str, list[tuple[object, ...]]]]:
    doc = analyzer.analyze(text)
    return [
        (
            s.kind,
            [(a.action, a.agent, a.object, tuple(a.operators), ltl.unicode(a.template)) for a in s.actions],
        )
        for s in doc.sentences
    ]


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_shipped_text_sentence_by_sentence(analyzer: Analyzer, name: str) -> None:
    got = rows(analyzer, (TEXTS / name).read_text(encoding="utf-8"))
    want = EXPECTED[name]
    assert len(got) == len(want)
    for i, (g, w) in enumerate(zip(got, want)):
        assert g == w, f"sentence {i}"


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_setup_links_two_grippers_or_drivers_and_a_camera(analyzer: Analyzer, name: str) -> None:
    doc = analyzer.analyze((TEXTS / name).read_text(encoding="utf-8"))
    arms = {a.id: a.instruments for a in doc.setup.arms}
    tool = "needle driver" if name in ("needle_handoff_robot.txt", "suturing_surgeon.txt") else "gripper"
    assert arms == {"first_arm": (tool,), "second_arm": (tool,), "third_arm": ("camera",)}
    assert "camera arm" in doc.setup.arm("third_arm").aliases  # type: ignore[union-attr]


def test_lifted_templates_use_the_agent_variable(analyzer: Analyzer) -> None:
    doc = analyzer.analyze((TEXTS / "peg_transfer_robot.txt").read_text(encoding="utf-8"))
    reach = doc.sentences[5].actions[0].template
    assert ltl.unicode(ltl.lift(reach, doc.setup.arm_ids)) == "reach(Agent, ring) ← close_to(ring, Agent)"
    assert ltl.spot(reach) == '"close_to(ring,first_arm)" -> "reach(first_arm,ring)"'


PEG_IN_OTHER_WORDS = """Arm 1: gripper. Arm 2: gripper. Arm 3: camera.

A board holds four coloured pegs and four grey pegs. Four rings of the same colours lie on the board or on the pegs.

The camera identifies a ring and its target peg
If the ring is within reach of arm 1, arm 1 approaches it; otherwise, arm 2 approaches it
Then the gripper grasps the ring
If the ring is on a peg, the gripper lifts it off the peg
If the target peg is out of reach of the gripper, the other arm takes the ring from the gripper
Then the arm that holds the ring reaches the target peg
Once the peg is reached, the gripper lowers the ring onto it
Then the arm opens the gripper and returns to the home position
The procedure is repeated until all rings are on their pegs
"""


def test_the_peg_text_in_other_words_plans_as_the_shipped_one(analyzer: Analyzer) -> None:
    # a table for the setup, a step per line without periods, "within / out of reach of", "takes the
    # ring from the gripper", "lowers the ring onto it": each of these read wrong or not at all, and
    # the text planned on none of the scenarios
    from core.planning import load_scenario, plan

    ours = analyzer.analyze(PEG_IN_OTHER_WORDS)
    shipped = analyzer.analyze((TEXTS / "peg_transfer_robot.txt").read_text(encoding="utf-8"))
    assert [ltl.unicode(t) for s in ours.sentences for t in s.templates] == [
        ltl.unicode(t) for s in shipped.sentences for t in s.templates
    ]
    for f in sorted((TEXTS.parent / "scenarios" / "peg").glob("*.json"))[:3]:
        scn = load_scenario(f)
        got, want = plan(ours, "peg", scn), plan(shipped, "peg", scn)
        assert got.status == want.status == "found"
        assert [str(x) for x in got.plan] == [str(x) for x in want.plan]


TISSUE_IN_OTHER_WORDS = """Setup: the robot has three arms: the first and the second with grippers, and the third with a camera.

A flap of fat tissue covers a region of interest. The flap is attached to the surrounding anatomy at some points.

Procedure:
1. The camera picks a grasping point far from the attachment points.
2. If the point is within reach of the first arm, the first arm approaches it; otherwise, the second arm approaches it.
3. After that, the gripper grabs the tissue at the point.
4. The gripper raises the tissue until the height limit is hit, the force limit is hit or the region of interest is exposed.
5. If the region of interest remains hidden, the gripper moves the tissue toward the centre of the flap.
6. If the region of interest is still hidden, the gripper lets go of the tissue and the camera chooses another point.
7. The procedure is repeated until the region of interest is visible.
"""


def test_the_tissue_text_in_other_words_gives_the_shipped_templates(analyzer: Analyzer) -> None:
    # "three arms: the first and the second with grippers, ..." docked nothing, "After that" was no
    # next, "the height limit is hit" was hit(max_height)
    ours = analyzer.analyze(TISSUE_IN_OTHER_WORDS)
    shipped = analyzer.analyze((TEXTS / "tissue_retraction_robot.txt").read_text(encoding="utf-8"))
    assert {a.id: a.instruments for a in ours.setup.arms} == {a.id: a.instruments for a in shipped.setup.arms}
    assert [ltl.unicode(t) for s in ours.sentences for t in s.templates] == [
        ltl.unicode(t) for s in shipped.sentences for t in s.templates
    ]
