"""Planning end to end on hand-built templates (no language model): both programs find plans that
the validator accepts, unsatisfiable texts say which sentence blocks them, the time limit holds,
and re-planning from a sensed state works."""

from __future__ import annotations

import time
from pathlib import Path

import pytest

from core.ltl import And, Atom, Formula, Implies, Next, Not, Or, Until, Var, substitute
from core.planning import PlanStep, compile_templates, load_scenario, plan, validate_plan, with_state
from core.planning import tissue_model as tm

ROOT = Path(__file__).resolve().parents[1]
A = Var("Agent")

PEG = [
    (4, Atom("identify", ("third_arm", "ring"))),
    (5, Implies(Atom("close_to", ("ring", "first_arm")), Atom("reach", ("first_arm", "ring")))),
    (5, Implies(Not(Atom("close_to", ("ring", "first_arm"))), Atom("reach", ("second_arm", "ring")))),
    (6, Next(Atom("grasp", (A, "ring")))),
    (7, Implies(Atom("on", ("ring", "peg")), Atom("extract", (A, "ring")))),
    (8, Implies(Not(Atom("close_to", ("peg", A))), Atom("transfer", (A, "ring")))),
    (9, Next(Atom("reach", (A, "peg")))),
    (10, Next(Atom("place", (A, "ring")))),
    (11, Next(Atom("open", (A, "gripper")))),
    (11, Next(Atom("move", (A, "home")))),
    (12, Until(Atom("repeat", ("procedure",)), Atom("on", ("ring", "peg")))),
]
TISSUE = [
    (5, Atom("select", ("third_arm", "point"))),
    (6, Implies(Atom("close_to", ("point", "first_arm")), Atom("reach", ("first_arm", "point")))),
    (6, Implies(Not(Atom("close_to", ("point", "first_arm"))), Atom("reach", ("second_arm", "point")))),
    (7, Next(Atom("grasp", (A, "tissue")))),
    (
        8,
        Until(
            Atom("lift", (A, "tissue")),
            Or((Atom("reached", ("max_height",)), Atom("reached", ("max_force",)), Atom("visible", ("roi",)))),
        ),
    ),
    (9, Implies(Not(Atom("visible", ("roi",))), Atom("move", (A, "tissue")))),
    (10, Implies(Not(Atom("visible", ("roi",))), Atom("release", (A, "tissue")))),
    (10, Implies(Not(Atom("visible", ("roi",))), Atom("select", ("third_arm", "point")))),
    (11, Until(Atom("repeat", ("procedure",)), Atom("visible", ("roi",)))),
]


def peg(name: str):
    return load_scenario(ROOT / "scenarios" / "peg" / f"{name}.json")


def planned(text: list, task: str, scn):
    """``text`` (templates by sentence) compiles with no problem and plans on ``scn`` a plan that
    the validator accepts; the plan result."""
    compiled = compile_templates(text, task)
    assert compiled.problems == ()
    res = plan(compiled, task, scn, timeout=60)
    assert res.status == "found", res.explanation
    assert validate_plan(scn, res.plan).ok
    return res


def assert_plans_as_shipped(text: list, task: str, scn) -> None:
    """``text`` plans on ``scn`` (:func:`planned`) exactly the steps that the shipped text's
    templates do."""
    res = planned(text, task, scn)
    shipped = plan(compile_templates(PEG if task == "peg" else TISSUE, task), task, scn, timeout=60)
    assert steps(res) == steps(shipped)


def steps(res) -> list:  # type: ignore[no-untyped-def]
    """A plan's steps, to compare two plans."""
    return [(s.action, s.agent, s.args) for s in res.plan]


@pytest.mark.parametrize("name", ["peg-000", "peg-001", "peg-004", "peg-010"])
@pytest.mark.parametrize("program", ["templates", "expert"])
def test_peg_plans_validate(name: str, program: str) -> None:
    scn = peg(name)
    res = plan(compile_templates(PEG, "peg"), "peg", scn, program=program, timeout=60)
    assert res.status == "found", res.explanation
    v = validate_plan(scn, res.plan)
    assert v.ok, v.reason
    assert res.stats["horizon"] == len(res.plan)
    sentences = {s.sentence for s in res.plan}
    assert sentences <= set(range(4, 12)) if program == "templates" else sentences == {None}


@pytest.mark.parametrize("name", ["peg-000", "peg-004", "peg-007"])
def test_unless_the_ring_lies_on_the_board_is_read_after_the_grasp(name: str) -> None:
    # "The ring is then lifted from its peg, unless it lies on the board": a ring grasped on the
    # board had been off it at once, so its extract was always tried, and failed
    text = [
        p if p[0] != 7 else (7, Implies(Not(Atom("on", ("ring", "board"))), Atom("extract", (A, "ring")))) for p in PEG
    ]
    assert_plans_as_shipped(text, "peg", peg(name))


def test_template_plan_follows_the_text() -> None:
    scn = peg("peg-003")
    res = plan(compile_templates(PEG, "peg"), "peg", scn)
    assert [s.action for s in res.plan][:3] == ["identify", "reach", "grasp"]
    assert [s.action for s in res.plan][-2:] == ["open", "move"]
    assert res.plan[0].sentence == 4 and res.plan[-1].sentence == 11


@pytest.mark.parametrize("program", ["templates", "expert"])
def test_tissue_plans_validate(program: str) -> None:
    for f in sorted((ROOT / "scenarios" / "tissue-n5").glob("*.json"))[:3]:
        scn = load_scenario(f)
        res = plan(compile_templates(TISSUE, "tissue"), "tissue", scn, program=program, timeout=60)
        assert res.status == "found", res.explanation
        assert validate_plan(scn, res.plan).ok


def test_tissue_replans_from_a_sensed_state() -> None:
    scn = load_scenario(sorted((ROOT / "scenarios" / "tissue-n5").glob("*.json"))[0])
    compiled = compile_templates(TISSUE, "tissue")
    first = plan(compiled, "tissue", scn)
    point = first.plan[0].args[0]
    i, j = (int(v) for v in point[2:-1].split(","))
    later = with_state(scn, {"tried": [[i, j]], "visible": False})
    again = plan(compiled, "tissue", later)
    if tm.solvable(later):
        assert again.status == "found"
        assert again.plan[0].args[0] != point
        assert validate_plan(later, again.plan).ok
    else:
        assert again.status == "unsatisfiable"
    seen = with_state(scn, {"tried": [], "visible": True})
    assert plan(compiled, "tissue", seen).plan == ()


def test_missing_transfer_sentence_blocks_with_explanation() -> None:
    no_transfer = [p for p in PEG if p[0] != 8]
    scn = peg("peg-003")  # its ring must be handed over
    res = plan(compile_templates(no_transfer, "peg"), "peg", scn, timeout=30)
    assert res.status == "unsatisfiable"
    assert "sentence 10" in res.explanation  # reach(Agent, peg): index 9 -> "sentence 10"
    assert "cannot reach peg" in res.explanation


def test_a_text_that_reaches_the_peg_but_never_the_ring_plans() -> None:
    # "It is then picked up by the gripper arm that is closer to it" with no reach of the ring, in a
    # text that does reach the target peg: every approach had been off, so the grasp was impossible
    no_ring_reach = [p for p in PEG if p[0] != 5]
    for name in ("peg-000", "peg-003"):
        res = planned(no_ring_reach, "peg", peg(name))
        assert res.plan[1].action == "reach" and res.plan[2].action == "grasp"
        assert res.plan[1].sentence == res.plan[2].sentence  # the reach is the grasp sentence's


def test_a_grasp_by_an_arm_that_cannot_get_to_the_ring_says_so() -> None:
    # a text that never reaches (the planner's approach rules are on) and always grasps with the
    # first arm: the explanation had said "first_arm is not at ring_yellow", although the planner
    # would have sent it there; the ring is out of its reach
    text = [
        (0, Atom("identify", ("third_arm", "ring"))),
        (1, Atom("grasp", ("first_arm", "ring"))),
        (2, Atom("transfer", ("first_arm", "ring"))),
        (3, Atom("place", ("second_arm", "ring"))),
        (4, Until(Atom("repeat", ("procedure",)), Atom("on", ("ring", "peg")))),
    ]
    scn = peg("peg-000")
    res = plan(compile_templates(text, "peg"), "peg", scn, timeout=30)
    assert res.status == "unsatisfiable"
    assert "sentence 2" in res.explanation
    assert "first_arm cannot reach ring_yellow (only second_arm can)" in res.explanation


def test_loop_that_stops_early_is_explained() -> None:
    early = [p for p in PEG if p[0] != 12] + [(12, Until(Atom("repeat", ("procedure",)), Atom("on", ("ring", "peg"))))]
    early[-1] = (12, Until(Atom("repeat", ("procedure",)), Atom("held", ("ring",))))
    scn = peg("peg-000")
    res = plan(compile_templates(early, "peg"), "peg", scn, timeout=30)
    assert res.status == "unsatisfiable"
    assert res.explanation


def test_unknown_atom_refuses_to_plan() -> None:
    bad = PEG + [(13, Implies(Atom("shiny", ("ring",)), Atom("grasp", (A, "ring"))))]
    res = plan(compile_templates(bad, "peg"), "peg", peg("peg-000"))
    assert res.status == "unsatisfiable"
    assert "does not know what `shiny(ring)` means" in res.explanation
    assert res.problems[0].sentence == 13


def test_an_unknown_atom_says_what_the_task_knows_of_that_predicate() -> None:
    # "until the board is visible": the tissue task knows the visibility of the region of interest
    # (a kidney it reads as that region: test_the_flap_and_the_organ_it_hides_are_the_tissue_and_the_roi)
    text = [(k, substitute(f, lambda a: "board" if a == "roi" else a)) for k, f in TISSUE]
    problems = compile_templates(text, "tissue").problems
    assert problems and all("(it knows visible(roi))" in p.message for p in problems)


def test_timeout_is_honoured() -> None:
    scn = peg(next(f"peg-{k:03d}" for k in range(100) if len(peg(f"peg-{k:03d}").rings) == 4))
    t = time.perf_counter()
    res = plan(None, "peg", scn, program="expert", timeout=0.2)
    elapsed = time.perf_counter() - t
    assert res.status == "timeout"
    assert elapsed < 1.5
    assert "time limit" in res.explanation


@pytest.mark.model
def test_real_text_plans_a_four_ring_scenario() -> None:
    from core.pipeline import analyze

    text = shipped_text("peg")
    doc = analyze(text)
    scn = peg(next(f"peg-{k:03d}" for k in range(100) if len(peg(f"peg-{k:03d}").rings) == 4))
    res = plan(doc, "peg", scn)
    assert res.status == "found" and validate_plan(scn, res.plan).ok
    assert all(s.sentence is not None for s in res.plan)


# Texts written apart from texts/, in other words: a numbered imperative peg text with a forceps and
# scope setup, "else"-less gapped otherwise, "outside the workspace of the holding arm" and "send
# the arm back home"; and a dVRK tissue paragraph with "otherwise PSM2 moves there". Before, the
# first planned no scenario at all and the second only refused ("does not know how to move").
OTHER_WORDS = {
    "peg": (
        "Robot setup: arm 1 and arm 2 are fitted with Cadiere forceps; arm 3 carries the 30-degree scope.\n\n"
        "Procedure:\n"
        "1. Use the scope to locate the next ring.\n"
        "2. Approach the ring with arm 1 if it is within its workspace, otherwise with arm 2.\n"
        "3. Close the forceps around the ring.\n"
        "4. If the ring sits on a peg, lift it off.\n"
        "5. If the destination peg is outside the workspace of the holding arm, pass the ring to the other arm.\n"
        "6. Bring the ring over its peg and lower it onto the peg.\n"
        "7. Open the forceps and send the arm back home.\n"
        "8. Go back to step 1 until all rings are on their pegs.\n"
    ),
    "tissue": (
        "Setup: a dVRK with PSM1 and PSM2, both holding graspers, and the ECM with the endoscope.\n\n"
        "The endoscope picks a grasping point far from the attachment points. PSM1 moves to the point if it is "
        "closer to PSM1; otherwise PSM2 moves there. The grasper closes on the tissue. It lifts the flap until the "
        "ROI becomes visible or the force limit is hit. If the ROI is still not visible, the grasper pulls the flap "
        "towards the center. If the ROI remains hidden, the grasper opens and a new grasping point is chosen by the "
        "endoscope. The whole thing is repeated until the ROI can be seen.\n"
    ),
    # the surgeon's words: "two of them are equipped with grippers, the third one with ..." (the
    # third arm had had grippers too), "if not, the second arm is used" (lost), "the fat" (unknown)
    "tissue-surgeon": (
        "The robot used in this task has three arms. Two of them are equipped with grippers, the third one with "
        "an endoscopic camera.\n\nA flap of fat covers the region of interest.\n\n"
        "First, the surgeon selects a grasping point on the flap with the camera. If the point is reachable by the "
        "first arm, the surgeon uses the first arm to reach it; if not, the second arm is used. The surgeon grasps "
        "the fat at the point. Then the surgeon lifts the flap until either the region of interest becomes visible "
        "or the maximum height is reached. If the region of interest is still not visible, the flap is pulled "
        "towards the centre. If the region of interest still cannot be seen, the surgeon releases the fat and "
        "selects a different point. These steps are repeated until the region of interest is exposed.\n"
    ),
    # "the target area" for the ROI (an unknown visible(area)), "if it is not" for the otherwise
    # (¬be(ring)), "the arm that is nearer to the point goes to it" (to the edge), "returns to its
    # home pose" (move(pose)), "after that" in a condition (visible(area, that))
    "tissue-target-area": (
        "The system consists of three robotic arms: two instrument arms with grippers and one camera arm.\n\n"
        "A thin layer of tissue lies over the target area. It is fixed to the surrounding organ along one edge.\n\n"
        "First, the camera arm picks a grasping point on the free edge of the tissue. The instrument arm that is "
        "nearer to the point goes to it. The tissue is then grasped by that arm. The arm raises the tissue slowly "
        "until the target area becomes visible or the force limit is reached. When the target area is still "
        "hidden, the arm pulls the tissue towards the fixed edge. If the target area is still not visible after "
        "that, the arm lets go of the tissue, and the camera arm chooses a new grasping point. This is repeated "
        "until the target area can be seen.\n"
    ),
    # "...; else PSM2 approaches it" (a scene), "If that does not expose the target region"
    # (¬retract(that, region)), "... opens its jaws and the ECM picks a new grasping point" (lost)
    "tissue-psm": (
        "Setup: PSM1 and PSM2 are equipped with large needle drivers; the ECM carries a stereo endoscope.\n\n"
        "A flap of connective tissue covers the target region. The flap is fixed along its lower edge.\n\n"
        "The ECM picks the grasping point with the best score. PSM1 approaches the point if the point lies "
        "within its workspace; else PSM2 approaches it. The approaching PSM closes its jaws on the flap. Next, "
        "the PSM raises the flap until the target region is visible or the maximum height is reached. If the "
        "target region is still hidden, the PSM moves the flap towards the middle of the flap. If that does not "
        "expose the target region, the PSM opens its jaws and the ECM picks a new grasping point. The steps are "
        "repeated until the target region is exposed.\n"
    ),
    "peg-psm": (
        "Setup: the dVRK has two patient-side manipulators, PSM1 and PSM2, each with a large needle driver, and an "
        "endoscopic camera manipulator (ECM) holding a stereo endoscope.\n\n"
        "The peg board carries six pegs. Three rings are placed on the left pegs at the start.\n\n"
        "The ECM locates the next ring and the peg it must go to. PSM1 approaches the ring when it is within its "
        "reach; if it is not, PSM2 approaches the ring instead. The PSM that approached the ring closes its jaws on "
        "it. When the ring is on a peg, the PSM lifts it off the peg. If the destination peg lies outside the "
        "workspace of that PSM, the ring is passed to the other PSM. The PSM holding the ring then moves over the "
        "destination peg, lowers the ring onto it and opens its jaws. Afterwards it returns to its home pose. These "
        "steps are repeated until every ring sits on its destination peg.\n"
    ),
    # arms the setup names ("A1 grasps it" had no agent), a grasp with no reach before it and "places
    # it on the target peg" with no move there (neither could be done: the arm was not at the ring,
    # or at the peg), "lets go" with no object (the planner knew no release)
    "peg-named": (
        "The robot has three arms (A1, A2 and A3). A1 and A2 carry grippers; A3 carries the endoscope.\n\n"
        "Pegs stand on a board, and coloured rings sit on some of them.\n\n"
        "A3 looks for a ring and its target peg. If the ring is closer to A1, A1 grasps it; otherwise A2 grasps "
        "it. If the ring is on a peg, the arm lifts it off. If the target peg is on the far side, the ring is "
        "handed to the other arm. The arm holding the ring then places it on the target peg, lets go and moves "
        "home. This is repeated until every ring is on its target peg.\n"
    ),
    # "the first arm grasps the tissue at the point" with no reach before it (it could not be done)
    "tissue-grasp": (
        "The robot has three arms. The first and second arms carry grippers, and the third arm carries a "
        "camera.\n\nA flap of tissue covers the region of interest.\n\n"
        "The camera selects a grasping point far from the attachment points. If the point is close to the first "
        "arm, the first arm grasps the tissue at the point; otherwise, the second arm grasps it. Then, the arm "
        "lifts the flap until the region of interest is visible or the maximum height is reached. If the region "
        "of interest is still hidden, the arm releases the tissue and the procedure is repeated.\n"
    ),
    # arms named in the setup ("(L and R)", "(C)"): "C chooses a point" had no agent, and "two
    # instrument arms, both with graspers, and a camera arm (C)" had lost the camera arm; "goes to it"
    # went to the flap (where the point lies), "closes its grasper" was unknown, "; it stops as soon as"
    # was a wait after the lift, "if even that fails" fail(that), and "the target" an unknown
    "tissue-names": (
        "Robot: two instrument arms (L and R), both with graspers, and a camera arm (C).\n\n"
        "A fat flap hides the target. It is attached at a few points.\n\n"
        "C chooses a point on the flap, away from the attachment points. The arm on the side of the point "
        "(L or R) goes to it and closes its grasper. The arm then raises the flap slowly; it stops as soon as "
        "the target can be seen, or when the force limit is reached. If the target is still covered, the arm "
        "pulls the flap toward its centre. If even that fails, the arm opens its grasper and C chooses another "
        "point. Repeat until the target is exposed.\n"
    ),
    # "As soon as the ring is found": the condition the planner did not know (found(ring), then
    # identified(ring)); dVRK names with no numbers ("two PSMs ... and an ECM")
    "peg-found": (
        "Our robot has two PSMs with grippers and an ECM that carries the endoscope.\n\n"
        "The board has four coloured pegs and four grey pegs; four coloured rings sit on the board or on "
        "the grey pegs.\n\n"
        "We use the ECM to find a ring and the peg of the same colour. As soon as the ring is found, the "
        "PSM nearer to it approaches it and grips it. When the ring sits on a peg, the PSM lifts it off. "
        "If the coloured peg is far from this PSM, the ring is handed over to the other PSM. The PSM with "
        "the ring then goes to the coloured peg and drops the ring onto it. Afterwards it returns home. "
        "We repeat this for every ring.\n"
    ),
    # "As soon as the point is selected": selected(point), which the planner did not know
    "tissue-selected": (
        "The robot has three arms. The first arm and the second arm are equipped with grippers. The third arm "
        "holds a camera.\n\nA flap of fat tissue covers a region of interest.\n\n"
        "The camera selects a grasping point far from the attachment points. As soon as the point is selected, the "
        "arm closest to it reaches it. Then, the gripper grasps the tissue at the point. The gripper lifts the "
        "tissue until the maximum height is reached, the maximum force is reached or the region of interest is "
        "visible. If the region of interest is not visible, the gripper moves the tissue toward the centre of the "
        "flap. If the region of interest is still not visible, the gripper releases the tissue and the camera "
        "selects another point. The procedure is repeated until the region of interest is visible.\n"
    ),
}


@pytest.mark.model
@pytest.mark.parametrize(
    ("task", "scenario"),
    [
        ("peg", "peg/peg-001.json"),
        ("peg", "peg/peg-003.json"),
        ("peg", "peg/peg-007.json"),
        ("tissue", "tissue-n5/tissue-n5-000.json"),
        ("tissue", "tissue-n5/tissue-n5-003.json"),
        ("tissue-surgeon", "tissue-n5/tissue-n5-000.json"),
        ("tissue-surgeon", "tissue-n5/tissue-n5-003.json"),
        ("tissue-target-area", "tissue-n5/tissue-n5-003.json"),
        ("tissue-psm", "tissue-n5/tissue-n5-003.json"),
        ("peg-psm", "peg/peg-003.json"),
        ("peg-named", "peg/peg-001.json"),
        ("peg-named", "peg/peg-007.json"),
        ("tissue-grasp", "tissue-n5/tissue-n5-003.json"),
        ("tissue-names", "tissue-n5/tissue-n5-000.json"),
        ("tissue-names", "tissue-n5/tissue-n5-003.json"),
        ("peg-found", "peg/peg-003.json"),
        ("tissue-selected", "tissue-n5/tissue-n5-003.json"),
    ],
)
def test_a_text_in_other_words_plans_as_the_shipped_one(task: str, scenario: str) -> None:
    assert_text_plans_as_shipped(OTHER_WORDS[task], task.split("-")[0], scenario)


def shipped_text(task: str) -> str:
    name = "peg_transfer_robot.txt" if task == "peg" else "tissue_retraction_robot.txt"
    return (ROOT / "texts" / name).read_text(encoding="utf-8")


def assert_text_plans_as_shipped(text: str, task: str, scenario: str) -> None:
    """``text`` plans on ``scenario`` (a path under scenarios/) the same steps as the shipped text."""
    from core.pipeline import analyze

    scn = load_scenario(ROOT / "scenarios" / scenario)
    res = plan(analyze(text), task, scn)
    want = plan(analyze(shipped_text(task)), task, scn)
    assert res.status == "found", res.explanation
    assert steps(res) == steps(want)


@pytest.mark.parametrize("program", ["templates", "expert"])
def test_replan_while_holding_the_flap_continues_the_procedure(program: str) -> None:
    scn = load_scenario(sorted((ROOT / "scenarios" / "tissue-n5").glob("*.json"))[0])
    compiled = compile_templates(TISSUE, "tissue")
    reach = plan(compiled, "tissue", scn).plan[1]
    i, j = (int(v) for v in reach.args[0][2:-1].split(","))
    # sensed: lifted to the top, ROI still hidden (the model had predicted it visible)
    state = {"tried": [], "visible": False, "grasp": {"arm": reach.agent, "point": [i, j], "height": 3, "moved": False}}
    later = with_state(scn, state)
    res = plan(compiled, "tissue", later, program=program)
    assert res.status == "found" and res.plan, res.explanation
    assert res.plan[0].action == "move"  # not a new select: the flow resumes after the lift
    assert validate_plan(later, res.plan).ok


def test_replan_with_a_held_ring_resumes_after_the_grasp() -> None:
    scn = peg("peg-003")
    state = {
        "rings": [{"color": "red", "at": "held", "reach": ["first_arm"], "held_by": "second_arm"}],
        "arms": {"second_arm": {"at": "ring_red", "gripper": "closed"}},
    }
    later = with_state(scn, state)
    res = plan(compile_templates(PEG, "peg"), "peg", later)
    assert [s.action for s in res.plan][:2] == ["transfer", "reach"]
    assert validate_plan(later, res.plan).ok


def test_pulling_the_tissue_is_the_tissue_task_move() -> None:
    # "the gripper pulls the tissue toward the centre of the flap": the planner knew no pull(tissue)
    # and refused the whole text; the domain says that pulling the held tissue is its move
    pulled = [
        (k, Implies(f.antecedent, Atom("pull", f.consequent.args)))
        if isinstance(f, Implies) and isinstance(f.consequent, Atom) and f.consequent.name == "move"
        else (k, f)
        for k, f in TISSUE
    ]
    assert pulled != TISSUE
    for f in sorted((ROOT / "scenarios" / "tissue-n5").glob("*.json"))[:5]:
        scn = load_scenario(f)
        res = plan(compile_templates(pulled, "tissue"), "tissue", scn, timeout=60)
        assert res.status == "found", res.explanation
        assert res.plan == plan(compile_templates(TISSUE, "tissue"), "tissue", scn, timeout=60).plan
    # "retracts the flap until ...": retracting the tissue is its lift (the planner knew no retract)
    retracted = [
        (k, Until(Atom("retract", f.left.args), f.right)) if isinstance(f, Until) and f.left.name == "lift" else (k, f)
        for k, f in TISSUE
    ]
    assert retracted != TISSUE
    scn = load_scenario(sorted((ROOT / "scenarios" / "tissue-n5").glob("*.json"))[0])
    got = plan(compile_templates(retracted, "tissue"), "tissue", scn, timeout=60)
    assert got.plan == plan(compile_templates(TISSUE, "tissue"), "tissue", scn, timeout=60).plan
    # the peg task has no such move: a pull there is still named as a problem
    out = compile_templates([(1, Atom("pull", ("first_arm", "ring")))], "peg")
    assert "does not know how to `pull(ring)`" in out.problems[0].message


@pytest.mark.parametrize(
    ("word", "said"),
    [
        # "grasps the flap at the point and lifts it": grasp(flap), lift(flap), ... were four problems
        ("tissue", "flap"),
        # "until the kidney can be seen": the organ the flap hides is the region of interest
        # (visible(kidney) was a condition the planner did not know)
        ("roi", "kidney"),
    ],
)
def test_the_flap_and_the_organ_it_hides_are_the_tissue_and_the_roi(word: str, said: str) -> None:
    text = [(k, substitute(f, lambda a: said if a == word else a)) for k, f in TISSUE]
    assert text != TISSUE
    compiled = compile_templates(text, "tissue")
    assert compiled.problems == ()
    scn = load_scenario(sorted((ROOT / "scenarios" / "tissue-n5").glob("*.json"))[0])
    assert plan(compiled, "tissue", scn).plan == plan(compile_templates(TISSUE, "tissue"), "tissue", scn).plan


def test_locating_the_region_of_interest_is_the_tissue_task_locate() -> None:
    # "The camera locates the region of interest." is identify(third_arm, roi) in the text (locate is a
    # synonym of identify), and the planner refused the whole text: it knew only locate(roi)
    located = [(4, Atom("identify", ("third_arm", "roi"))), *TISSUE]
    scn = load_scenario(sorted((ROOT / "scenarios" / "tissue-n5").glob("*.json"))[0])
    res = planned(located, "tissue", scn)
    assert [(s.action, s.agent) for s in res.plan[:2]] == [("locate", "third_arm"), ("select", "third_arm")]
    # "The ECM identifies the flap.": finding the flap over the region of interest is that locate (the
    # planner refused the text: it knew no identify(tissue))
    for thing in ("tissue", "flap"):
        found = [(4, Atom("identify", ("third_arm", thing))), *TISSUE]
        res = planned(found, "tissue", scn)
        assert [(s.action, s.agent, s.args) for s in res.plan[:2]] == [
            ("locate", "third_arm", ("roi",)),
            ("select", "third_arm", ("p(2,2)",)),
        ]


def test_an_arm_that_waits_is_a_plan_step_that_changes_nothing() -> None:
    # "The third arm waits." (or "stays at the home position") is wait(third_arm): the planners knew
    # no wait, and refused the whole text
    waits = [*PEG[:4], (6, Atom("wait", ("third_arm",))), *PEG[4:]]
    scn = peg("peg-001")
    res = planned(waits, "peg", scn)
    without = plan(compile_templates(PEG, "peg"), "peg", scn, timeout=60).plan
    assert [(s.action, s.agent, s.args) for s in res.plan if s.action != "wait"] == [
        (s.action, s.agent, s.args) for s in without
    ]
    assert [s.agent for s in res.plan if s.action == "wait"] == ["third_arm"] * len(scn.current_rings)
    tissue = [(6, Atom("wait", (A,))), *TISSUE]
    planned(tissue, "tissue", load_scenario(sorted((ROOT / "scenarios" / "tissue-n5").glob("*.json"))[0]))
    # the validator still knows who may wait
    bad = (*res.plan[:1], PlanStep(2, "wait", "fourth_arm", ()))
    assert "fourth_arm is not an arm of the robot" in validate_plan(scn, bad).reason


def test_a_condition_on_an_open_gripper_names_its_arm() -> None:
    # "If the gripper is open, the arm moves to the home position" is move(Agent, home) ← open(Agent):
    # the planners knew only open(gripper), and refused the whole text
    opened = [
        (k, Implies(Atom("open", (A,)), f.operand)) if isinstance(f, Next) and f.operand.name == "move" else (k, f)
        for k, f in PEG
    ]
    assert opened != PEG
    planned(opened, "peg", peg("peg-004"))
    assert (
        compile_templates([(1, Implies(Atom("open", (A,)), Atom("release", (A, "tissue"))))], "tissue").problems == ()
    )


def test_moving_to_the_peg_is_reaching_it_and_all_rings_transferred_is_the_goal() -> None:
    # "the arm that holds the ring moves to the target peg" (move(Agent, peg)) and "until all rings
    # have been transferred" (transferred(ring)) were refused: the peg task knew only move(home)
    # and on/placed as the goal
    worded = [(k, Next(Atom("move", (A, "peg")))) if f == Next(Atom("reach", (A, "peg"))) else (k, f) for k, f in PEG]
    worded[-1] = (12, Until(Atom("repeat", ("procedure",)), Atom("transferred", ("ring",))))
    assert_plans_as_shipped(worded, "peg", peg("peg-004"))
    # an action the peg task has no meaning for is refused, with what it does with that thing
    (problem,) = compile_templates([(3, Atom("rotate", ("first_arm", "ring")))], "peg").problems
    assert "`rotate(ring)`" in problem.message
    assert (
        "what it does with a ring: extract, grasp, identify, move, place, reach, release, transfer" in problem.message
    )


def test_a_flow_that_stops_before_solving_reports_no_solving_time() -> None:
    # a flow that stops before its goal is never solved, and Clingo's summary time read then was
    # about 1.8e9 s in the JSON stats
    no_transfer = [p for p in PEG if p[0] != 8]
    res = plan(compile_templates(no_transfer, "peg"), "peg", peg("peg-003"), timeout=30)
    assert res.status == "unsatisfiable"
    assert res.stats["solve_calls"] == 0
    assert res.stats["clingo_total_s"] <= res.stats["total_s"]


def test_both_arms_go_home_when_one_never_left() -> None:
    # "Then, both arms move to the home position": the arm already at home could not be sent there,
    # so the flow blocked on every scenario
    both = Next(And((Atom("move", ("first_arm", "home")), Atom("move", ("second_arm", "home")))))
    text = [(k, both) if f == Next(Atom("move", (A, "home"))) else (k, f) for k, f in PEG]
    assert text != PEG
    res = planned(text, "peg", peg("peg-000"))
    homes = [s.agent for s in res.plan if s.action == "move"]
    assert set(homes) == {"first_arm", "second_arm"}


def test_a_release_onto_the_peg_after_placing_it_plans() -> None:
    # "places the ring on it. Then, the gripper releases the ring onto the peg" reads place, place,
    # release: the second place was refused ("still on peg"), so no scenario had a plan
    opens = (11, Next(Atom("open", (A, "gripper"))))
    at = PEG.index(opens)
    text = [*PEG[:at], (11, Next(Atom("place", (A, "ring")))), (11, Next(Atom("release", (A, "ring")))), *PEG[at + 1 :]]
    scn = peg("peg-004")
    res = planned(text, "peg", scn)
    shipped = plan(compile_templates(PEG, "peg"), "peg", scn, timeout=60)
    rings = {s.args[0] for s in shipped.plan if s.action == "place"}
    assert [s.action for s in res.plan].count("place") == 2 * len(rings)


def test_a_repeat_with_no_until_plans_to_the_goal() -> None:
    # "The procedure is repeated." (and "Do this for all rings", "until no rings remain") is
    # repeat(procedure) U goal, which the planner refused: "does not know what `goal` means"
    text = [(k, Until(Atom("repeat", ("procedure",)), Atom("goal"))) if k == 12 else (k, f) for k, f in PEG]
    planned(text, "peg", peg("peg-001"))


def test_selecting_a_ring_and_moving_to_it_or_carrying_it_are_peg_actions() -> None:
    # "The camera selects a ring and identifies its target peg": select(ring) and identify(peg)
    # were refused; "the first arm moves to the ring" and "the arm that holds the ring carries it to
    # the target peg" (both move(ring)) were refused too
    select = [(4, Atom("select", ("third_arm", "ring"))), (4, Atom("identify", ("third_arm", "peg")))]
    moved = {
        Atom("reach", ("first_arm", "ring")): Atom("move", ("first_arm", "ring")),
        Atom("reach", ("second_arm", "ring")): Atom("move", ("second_arm", "ring")),
        Atom("reach", (A, "peg")): Atom("move", (A, "ring")),
    }
    text = [*select, *((k, _swap(f, moved)) for k, f in PEG[1:])]
    assert_plans_as_shipped(text, "peg", peg("peg-004"))


def _swap(f: Formula, table: dict[Atom, Atom]) -> Formula:
    """``f`` with each action atom in ``table`` replaced."""
    match f:
        case Atom():
            return table.get(f, f)
        case Next(o):
            return Next(_swap(o, table))
        case Implies(a, c):
            return Implies(a, _swap(c, table))
        case _:
            return f


def test_opening_the_gripper_in_tissue_retraction_lets_go_of_the_flap() -> None:
    # "If the region of interest remains hidden, the gripper opens and the camera selects another
    # point": open(gripper) was refused in the tissue task
    hidden = Not(Atom("visible", ("roi",)))
    released = (10, Implies(hidden, Atom("release", (A, "tissue"))))
    opened = [(10, Implies(hidden, Atom("open", (A, "gripper")))) if p == released else p for p in TISSUE]
    assert opened != TISSUE
    # the shipped scenarios expose the region before any let-go, so the plans are the same
    assert_plans_as_shipped(opened, "tissue", load_scenario(ROOT / "scenarios" / "tissue-n5" / "tissue-n5-003.json"))


def test_opening_again_after_a_drop_onto_the_peg_plans() -> None:
    # "Once the peg is reached, the gripper drops the ring onto it. Then, the arm opens the gripper
    # and moves to the home position": the drop (place, then release) opened it, and the second
    # open was refused ("already open") on every scenario
    dropped = [(10, Next(Atom("place", (A, "ring")))), (10, Next(Atom("release", (A, "ring"))))]
    at = PEG.index((10, Next(Atom("place", (A, "ring")))))
    text = [*PEG[:at], *dropped, *PEG[at + 1 :]]
    planned(text, "peg", peg("peg-001"))


@pytest.mark.model
def test_a_setup_that_numbers_the_camera_arm_first_is_a_problem_of_its_sentence() -> None:
    # the camera on the text's first arm: its select was "not possible: there is no point to
    # select", far from the cause
    from core.pipeline import analyze

    steps = "The camera arm selects a grasping point. The closer gripper arm reaches it and grasps the tissue.\n"
    doc = analyze("The robot has three arms. The first arm holds the camera; the others have grippers.\n\n" + steps)
    problems = compile_templates(doc, "tissue").problems
    assert [(p.sentence, p.message.split(",")[1].strip()) for p in problems] == [
        (1, "the first arm carries the camera"),
        (0, "the third arm carries the gripper"),  # docked by "the others": the setup's first sentence
    ]
    assert "the robot's first arm holds a gripper" in problems[0].message
    # a setup that numbers no arm takes the robot's numbers: the camera arm is the third
    doc = analyze("The robot consists of a camera arm and two gripper arms.\n\n" + steps)
    assert compile_templates(doc, "tissue").problems == ()
    assert [a.agent for s in doc.sentences for a in s.actions][0] == "third_arm"
    shipped = analyze((ROOT / "texts" / "tissue_retraction_surgeon.txt").read_text(encoding="utf-8"))
    assert compile_templates(shipped, "tissue").problems == ()


@pytest.mark.model
def test_steps_under_a_for_each_heading_repeat_for_every_ring() -> None:
    # "For each ring:" was a heading with no step: the plan ended after the first ring
    from core.pipeline import analyze

    text = (
        "Setup: PSM1 and PSM2 hold Cadiere forceps. The ECM holds the endoscope.\n\n"
        "For each ring:\n"
        "- The ECM finds the ring and its peg.\n"
        "- The PSM nearest to the ring grasps it.\n"
        "- If the ring is on a peg, the PSM pulls it up.\n"
        "- If the peg is out of its reach, the PSM hands the ring to the other PSM.\n"
        "- The PSM holding the ring drops it onto the peg.\n"
        "- It then opens the forceps and goes home.\n"
    )
    doc = analyze(text)
    heading = doc.sentences[2]
    assert heading.kind == "procedural" and [a.action for a in heading.actions] == ["repeat"]
    for name in ("peg-000", "peg-007"):  # two rings (one on a grey peg) and four rings
        scn = peg(name)
        res = plan(doc, "peg", scn)
        assert res.status == "found", res.explanation
        assert validate_plan(scn, res.plan).ok
        assert sum(s.action == "place" for s in res.plan) == len(scn.rings)


@pytest.mark.parametrize(
    ("written", "rewritten"),
    [
        # "It also finds that peg.": identify(peg) had been an action the planner did not know,
        # though in the same sentence as the ring's ("identifies a ring and its target peg") it was
        # the ring's
        ("The camera identifies a ring and its target peg.", "The camera identifies a ring. It also finds that peg."),
        # "The camera identifies the next ring, and the procedure is repeated ...": the identify had
        # been done twice a round, and once more after the last ring (no plan on any scenario)
        (
            "The procedure is repeated until",
            "The camera identifies the next ring, and the procedure is repeated until",
        ),
    ],
)
def test_a_shipped_peg_sentence_said_otherwise_plans_the_same(written: str, rewritten: str) -> None:
    shipped = shipped_text("peg")
    text = shipped.replace(written, rewritten)
    assert text != shipped
    assert_text_plans_as_shipped(text, "peg", "peg/peg-003.json")


@pytest.mark.model
def test_a_numbered_tissue_list_in_other_words_plans_as_shipped() -> None:
    # "Of the two PSMs, the one closer to the point goes there" had been no step (so no arm held
    # the tissue), "pushes the tissue" an action the planner did not know, "we start again at (1)"
    # start(Agent), and "We are done when ..." do(Agent, we): no scenario planned
    text = (
        "Robot setup: PSM1 and PSM2 carry graspers; the ECM carries the endoscope.\n\n"
        "The flap of fat hides the region of interest. Several attachment points hold it in place.\n\n"
        "(1) With the endoscope, pick a grasping point that is far from the attachment points.\n"
        "(2) Of the two PSMs, the one closer to the point goes there; the other one stays still.\n"
        "(3) It closes its grasper on the tissue.\n"
        "(4) It raises the tissue slowly, stopping as soon as the region of interest becomes visible or the "
        "force gets too high, or once the height limit is hit.\n"
        "(5) If the region of interest is still covered, it pushes the tissue toward the middle of the flap.\n"
        "(6) Should that fail too, it lets go of the tissue, and we start again at (1).\n"
        "(7) We are done when the region of interest can be seen.\n"
    )
    assert_text_plans_as_shipped(text, "tissue", "tissue-n5/tissue-n5-000.json")


def test_notes_without_articles_plan_as_shipped() -> None:
    # "Camera identifies ring", "Gripper places ring on target peg", "Arm 1 and arm 2 have gripper":
    # no identify, no place and no gripper arm, so no scenario planned
    text = (
        "Robot has three arms. Arm 1 and arm 2 have gripper, arm 3 has camera.\n\n"
        "Board has four pegs with colour and four grey pegs. Rings are on board or on grey pegs.\n\n"
        "Camera identifies ring and its target peg. If ring is close to arm 1, arm 1 reaches ring; otherwise "
        "arm 2 reaches ring. Gripper grasps ring. If ring is on peg, gripper extracts ring. If target peg is not "
        "close to gripper, gripper gives ring to other arm. Arm with ring reaches target peg. Gripper places ring "
        "on target peg. Arm opens gripper and goes to home position. Procedure is repeated until all rings are on "
        "target pegs.\n"
    )
    assert_text_plans_as_shipped(text, "peg", "peg/peg-000.json")


def test_a_tissue_text_with_whilst_and_but_it_stops_plans_as_shipped() -> None:
    # "Whilst" had been no connector and "but it stops if ..." a wait after the lift, so the lift did
    # not end when the ROI became visible
    text = (
        "The robot has three arms. The first arm and the second arm carry graspers; the third arm carries the "
        "endoscope.\n\n"
        "A flap of tissue hides the region of interest (ROI). The flap is fixed at several attachment points.\n\n"
        "The endoscope selects a grasping point on the flap, away from the attachment points. Whichever grasper "
        "is closer to that point moves to it and grasps the tissue there. Whilst the ROI is hidden, the grasper "
        "lifts the tissue gently, but it stops if the force reaches its maximum or if the maximum height is "
        "reached. If the ROI is still hidden afterwards, the grasper moves the tissue towards the centre of the "
        "flap. If the ROI still cannot be seen, the grasper releases the tissue and the endoscope selects another "
        "grasping point. The procedure ends once the ROI is visible.\n"
    )
    assert_text_plans_as_shipped(text, "tissue", "tissue-n5/tissue-n5-000.json")


def test_a_list_with_sub_steps_under_a_title_plans_as_shipped() -> None:
    # "2a."/"2b." had not been markers, "Reach the ring:" over them a reach of its own, and "Repeat
    # steps 1 to 7 for each ring" a scene: no scenario planned as the shipped text does
    text = (
        "The robot has three arms. The first and second arms have grippers, and the third arm has a camera.\n\n"
        "1. The camera identifies a ring and its target peg.\n"
        "2. Reach the ring:\n"
        "   2a. If the ring is close to the first arm, the first arm reaches it.\n"
        "   2b. Otherwise, the second arm reaches it.\n"
        "3. The gripper grasps the ring.\n"
        "4. If the ring is on a peg, the gripper extracts it.\n"
        "5. Transfer if needed: if the target peg is not close to the gripper, the gripper transfers the ring to "
        "the other arm.\n"
        "6. The arm holding the ring reaches the target peg and places the ring on it.\n"
        "7. The arm opens its gripper and moves to its home position.\n"
        "8. Repeat steps 1 to 7 for each ring.\n"
    )
    assert_text_plans_as_shipped(text, "peg", "peg/peg-000.json")


def test_a_dvrk_text_that_pulls_the_ring_free_plans_as_shipped() -> None:
    # "pulls it free" had been pull(ring), which the peg planner does not know
    text = (
        "Hardware: the dVRK has two patient-side manipulators (PSM1, PSM2), each fitted with a large needle "
        "driver, and an endoscope camera manipulator (ECM).\n\n"
        "Four coloured rings are placed on the board. Each ring must go to the peg of its colour.\n\n"
        "The ECM first looks for a ring, along with the matching peg. The PSM nearer to the ring then approaches "
        "it, closes its jaws on it and, if it is sitting on a peg, pulls it free. When the matching peg lies "
        "beyond this PSM's workspace, the ring is passed to the other PSM. The PSM now holding the ring carries "
        "it over the matching peg, lowers it onto the peg and opens its jaws. It then returns home. These steps "
        "are repeated for every ring.\n"
    )
    assert_text_plans_as_shipped(text, "peg", "peg/peg-001.json")


def test_a_sectioned_surgeon_text_with_named_instruments_plans_as_shipped() -> None:
    # the setup (forceps read as a verb, a fourth arm for "(ECM)") had been lost, and the "Task"
    # paragraph's goal a step place(Agent, each)
    text = (
        "Setup\n- Left arm (PSM1): Cadiere forceps\n- Right arm (PSM2): Cadiere forceps\n"
        "- Camera arm (ECM): 30-degree endoscope\n\n"
        "Task\nFour rings sit on the board; each has to be put on the peg of its own colour.\n\n"
        "Steps\n"
        "1. Using the endoscope, identify a ring and its target peg.\n"
        "2. If the ring is closer to the left arm, use the left arm to reach it; otherwise use the right arm.\n"
        "3. Grasp the ring with the forceps of that arm.\n"
        "4. If the ring is on a peg, lift it off the peg.\n"
        "5. If the target peg is out of reach of the holding arm, hand the ring over to the other arm.\n"
        "6. Move the ring above the target peg and release it onto the peg.\n"
        "7. Bring the arm back to its home position.\n"
        "8. Repeat until every ring is on its target peg.\n"
    )
    assert_text_plans_as_shipped(text, "peg", "peg/peg-000.json")


def test_a_narrative_peg_text_with_duties_plans_every_scenario() -> None:
    # "The first thing to do is to find a ring" had been a scene, "In the case where ..." lost its
    # condition and "All of this is done again" was do(all): no scenario planned
    text = (
        "We have a three-armed robot. The first two arms have grippers, while the third arm carries a camera.\n\n"
        "There are four rings and four pegs of matching colours on the board.\n\n"
        "The first thing to do is to find a ring and its peg with the camera. After that, the gripper that is "
        "closer to the ring should reach it and close around it. In the case where the ring is still on a peg, "
        "the gripper has to lift it off first. Whenever the goal peg cannot be reached by this gripper, the ring "
        "needs to be handed to the other gripper. The ring is then carried to the goal peg by the gripper that "
        "holds it, and dropped onto it. Then the gripper goes back to where it started. All of this is done "
        "again until no ring is left off its peg.\n"
    )
    assert_text_plans_as_shipped(text, "peg", "peg/peg-000.json")


def test_telegraphic_notes_that_let_go_above_the_peg_plan_every_scenario() -> None:
    # "camera: find a ring" had no agent, "compute its grasping point" was unknown to the planner,
    # "release it" after a comma was lost, and a ring let go above its peg fell on the board
    text = (
        "Robot: three arms. Arm 1 and arm 2: grippers. Arm 3: camera.\n"
        "Scene: 4 rings on a base with 6 pegs.\n\n"
        "camera: find a ring; compute its grasping point.\n"
        "closer gripper: reach the ring, grasp it.\n"
        "if the ring is on a peg: lift it off.\n"
        "if the target peg is out of reach: hand the ring over to the other gripper.\n"
        "gripper holding the ring: move it over the target peg, release it.\n"
        "repeat until all rings are on their target pegs.\n"
    )
    from core.pipeline import analyze

    doc = analyze(text)
    for name in ("peg-000", "peg-001", "peg-007"):
        scn = load_scenario(ROOT / "scenarios" / "peg" / f"{name}.json")
        res = plan(doc, "peg", scn)
        assert res.status == "found", res.explanation
        assert validate_plan(scn, res.plan).ok
        acts = [s.action for s in res.plan]
        assert acts[0] == "identify" and acts[-2:] == ["reach", "open"], acts


STATE_MACHINE = (
    "The robot has two gripper arms (PSM1, PSM2) and a camera arm (ECM).\n\n"
    "State 1 (FIND): the ECM finds a ring and its target peg. Go to state 2.\n"
    "State 2 (REACH): if the ring is close to PSM1, PSM1 reaches it; otherwise PSM2 reaches it. Go to state 3.\n"
    "State 3 (GRASP): the arm closes its gripper on the ring. If the ring is on a peg, it pulls the ring off the "
    "peg. Go to state 4.\n"
    "State 4 (HANDOVER): if the target peg is out of reach of the arm, the arm hands the ring to the other PSM. "
    "Go to state 5.\n"
    "State 5 (PLACE): the arm holding the ring moves to the target peg and places the ring on it. Go to state 6.\n"
    "State 6 (RELEASE): the arm opens its gripper and returns home. If a ring is not on its target peg, go to "
    "state 1; otherwise stop.\n"
)


def test_a_state_machine_text_plans_as_shipped() -> None:
    # each "Go to state N" had been a move to a "state", "PSM1 reaches it" under the state's heading
    # had lost its PSM1, "returns home" was lost, and "otherwise stop" was a wait
    assert_text_plans_as_shipped(STATE_MACHINE, "peg", "peg/peg-000.json")
    assert_text_plans_as_shipped(STATE_MACHINE, "peg", "peg/peg-001.json")


def test_an_otherwise_after_an_if_branch_that_changes_its_condition_is_passed_over() -> None:
    # "If the ring is on a peg, the gripper picks it up from the peg; otherwise, it grasps it": once
    # the ring was off its peg, the otherwise's condition held, the ring was grasped again: no plan
    text = shipped_text("peg").replace(
        "Then, the gripper grasps the ring. If the ring is on a peg, the gripper extracts it.",
        "If the ring is on a peg, the gripper picks it up from the peg; otherwise, the gripper grasps it.",
    )
    assert "picks it up" in text
    for name in ("peg-000", "peg-001", "peg-002"):
        assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_tissue_notes_without_articles_or_verbs_of_state_plan_as_shipped() -> None:
    # "camera: select grasping point on flap" had been a scene, "grasp tissue" and "release tissue"
    # after a comma were lost, "until ROI visible" was "U visible(roi)"'s "U reach(roi)", and
    # "move tissue to centre" an action the tissue planner did not know
    text = (
        "Robot: 3 arms. Arm 1, arm 2: grippers. Arm 3: camera.\n\n"
        "camera: select grasping point on flap.\n"
        "closer gripper: reach point, grasp tissue.\n"
        "gripper: lift tissue until ROI visible or max force reached.\n"
        "if ROI hidden: move tissue to centre.\n"
        "if ROI still hidden: release tissue, repeat from start.\n"
    )
    for name in ("tissue-n5-000", "tissue-n5-001"):
        assert_text_plans_as_shipped(text, "tissue", f"tissue-n5/{name}.json")


def test_peg_notes_without_articles_or_verbs_of_state_plan_as_shipped() -> None:
    # "if ring close to arm 1" had been the condition re(first_arm) ("ring" read as the -ing form
    # of "re"), and "if ring on peg", "until all rings on target pegs" had lost their states
    text = (
        "Robot: 3 arms. Arm 1, arm 2: grippers. Arm 3: camera.\n"
        "Scene: 4 rings, 8 pegs.\n\n"
        "camera: find ring, find target peg.\n"
        "if ring close to arm 1: arm 1 reaches ring; else arm 2 reaches ring.\n"
        "gripper: grasp ring; if ring on peg, lift ring off peg.\n"
        "if target peg out of reach: pass ring to other gripper.\n"
        "gripper holding ring: move ring over target peg, drop ring.\n"
        "arm: return home.\n"
        "repeat until all rings on target pegs.\n"
    )
    for name in ("peg-000", "peg-001"):
        assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_a_numbered_list_with_bracketed_arm_numbers_plans_as_shipped() -> None:
    # the setup had four arms (the gripper every arm's, and a fourth for the camera), "lifts it clear
    # of the peg" left the ring on its peg, and "Should the goal peg lie ..." lost its condition
    text = (
        "The robot has three arms: two gripper arms (the first and the second) and a camera arm (the third).\n\n"
        "There are four rings on the board, each with a peg of its own colour as its goal.\n\n"
        "For each ring:\n"
        "1. The camera arm spots the ring and its goal peg.\n"
        "2. The gripper arm nearest to the ring approaches it and takes hold of it.\n"
        "3. In case the ring rests on a peg, the gripper arm lifts it clear of the peg.\n"
        "4. Should the goal peg lie outside the reach of that arm, it passes the ring to the other gripper arm.\n"
        "5. The arm now holding the ring goes to the goal peg and puts the ring onto it.\n"
        "6. That arm lets go of the ring and returns to its home position.\n"
        "Stop once every ring is on its goal peg.\n"
    )
    for name in ("peg-000", "peg-001"):
        assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_a_teleoperation_style_tissue_text_plans_as_shipped() -> None:
    # "until you can see the ROI or until the force or height limit is hit" had been
    # U (visible(max_height) ∨ ...), "If you cannot see it yet" was ¬visible(max_height), and
    # "Carry on like this until ..." a move to nowhere
    text = (
        "Setup: the patient-side cart has three manipulators. Manipulators one and two carry graspers, and "
        "manipulator three carries the endoscope.\n\n"
        "The region of interest lies under a flap of fat that is attached at a few places.\n\n"
        "Using the endoscope, choose a point on the flap to grasp, far from the attachments. Bring the nearer "
        "grasper to the point. Close the grasper on the tissue. Raise the tissue until you can see the region of "
        "interest or until the force or height limit is hit. If you cannot see it yet, pull the tissue towards the "
        "middle of the flap. If it is still not in view, open the grasper and choose another point with the "
        "endoscope. Carry on like this until the region of interest is in view.\n"
    )
    for name in ("tissue-n5-000", "tissue-n5-001"):
        assert_text_plans_as_shipped(text, "tissue", f"tissue-n5/{name}.json")


def test_a_tissue_text_lifted_up_to_a_limit_with_neither_limit_plans_as_shipped() -> None:
    # "lifted up to the height limit, stopping early if ..." had been a lift with no end, conditional
    # on the states; "If neither limit has been reached" was reached(limit), which no planner knows
    text = (
        "The robot has three arms. The first arm and the second arm are equipped with grippers. The third arm "
        "holds a camera.\n\nA flap of fat tissue covers a region of interest.\n\n"
        "The camera selects a grasping point on the flap. The gripper closer to the point reaches it and grasps "
        "the tissue there. Once grasped, the tissue is lifted up to the height limit, stopping early if the region "
        "of interest becomes visible or the force limit is hit. If neither limit has been reached and the region of "
        "interest is still covered, the gripper pulls the tissue toward the centre of the flap. If it is still not "
        "visible after that, the gripper releases the tissue and the camera selects a new point. These steps are "
        "repeated until the region of interest is visible.\n"
    )
    for name in ("tissue-n5-000", "tissue-n5-001"):
        assert_text_plans_as_shipped(text, "tissue", f"tissue-n5/{name}.json")


def test_a_peg_text_in_the_second_person_with_a_relative_clause_plans_as_shipped() -> None:
    # "... with the arm that holds it and place it on the peg" had lost the place
    text = (
        "The robot has three arms. The first and second arms have grippers, and the third arm has a camera.\n\n"
        "Rings lie on the board and on grey pegs.\n\n"
        "You use the camera to find a ring and its target peg. You then reach the ring with the gripper arm closer "
        "to it and grasp it. If the ring is on a peg, you extract it. If the target peg is far from that arm, you "
        "pass the ring to the other arm. You move the ring over the target peg with the arm that holds it and place "
        "it on the peg. You open the gripper and send the arm home. You repeat these steps until all rings are on "
        "their target pegs.\n"
    )
    for name in ("peg-000", "peg-001"):
        assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_a_dvrk_tissue_text_with_that_psm_plans_as_shipped() -> None:
    # "That PSM then retracts the flap" had been the ECM named two sentences before
    text = (
        "The robot has three arms: PSM1 and PSM2 hold graspers and the ECM holds the endoscope.\n\n"
        "A flap of fat hides the region of interest.\n\n"
        "The ECM picks a grasping point on the flap. Whichever PSM is closer to it approaches the point and grasps "
        "the flap. That PSM then retracts the flap upward until the region of interest is exposed, the force limit "
        "is reached or the height limit is reached. If the region of interest is still covered, the PSM pulls the "
        "flap toward its centre. If it is still covered after that, the PSM lets go and the ECM picks another point. "
        "The ECM and the PSMs continue in this way until the region of interest is exposed.\n"
    )
    for name in ("tissue-n5-000", "tissue-n5-001"):
        assert_text_plans_as_shipped(text, "tissue", f"tissue-n5/{name}.json")


def test_a_peg_text_transferring_each_ring_as_follows_plans_as_shipped() -> None:
    # "Each ring is transferred as follows." had been a transfer before the ring was found
    text = (
        "The robot has three arms. The first and second arms have grippers, and the third arm has a camera.\n\n"
        "Four rings are placed on the board.\n\n"
        "Each ring is transferred as follows.\n"
        "1. The camera identifies the ring and its target peg.\n"
        "2. The first arm reaches the ring if it is closer to the first arm; otherwise the second arm reaches it.\n"
        "3. The arm grasps the ring and, if the ring is on a peg, extracts it.\n"
        "4. If the target peg is closer to the other arm, the ring is transferred to that arm.\n"
        "5. The arm holding the ring reaches the target peg, places the ring on it and opens its gripper.\n"
        "6. The arm moves to its home position.\n"
        "Once all rings are on their target pegs, the task is complete.\n"
    )
    for name in ("peg-000", "peg-001"):
        assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_a_peg_text_in_the_first_person_plural_plans_as_shipped() -> None:
    # "close it on the ring" had been close(Agent, gripper), and "With the gripper that holds the ring
    # we reach the target peg and put the ring on it" a scene: no plan was found
    text = (
        "The robot has three arms. The first and second arms have grippers, and the third arm has a camera.\n\n"
        "Four rings are placed on the board.\n\n"
        "We start by locating a ring and its target peg with the camera. We then move the nearer gripper to the "
        "ring and close it on the ring. If the ring sits on a peg, we lift it off. If the target peg is too far for "
        "this gripper, we pass the ring to the other one. With the gripper that holds the ring we reach the target "
        "peg and put the ring on it. We then open the gripper and bring the arm back home. We continue until every "
        "ring is on its target peg.\n"
    )
    for name in ("peg-000", "peg-001"):
        assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_a_peg_loop_with_a_condition_inside_its_subject_plans_as_shipped() -> None:
    # "Loop:" had been a step with no action, "The first arm, if it is closer to the ring" the
    # condition close_to(ring, ring) and "End the loop when ..." a wait of `loop`: no plan was found
    text = (
        "The robot has three arms. The first and second arms have grippers, and the third arm has a camera.\n\n"
        "Four rings are placed on the board.\n\n"
        "Loop:\n"
        "1) The camera identifies a ring and its target peg.\n"
        "2) The first arm, if it is closer to the ring, reaches it. Otherwise, the second arm reaches it.\n"
        "3) The gripper grasps the ring (and extracts it if the ring is on a peg).\n"
        "4) If the target peg is out of reach of that arm, the ring is handed over to the other arm.\n"
        "5) The arm with the ring reaches the target peg and places the ring there.\n"
        "6) The gripper opens and the arm goes back home.\n"
        "End the loop when all rings are on their target pegs.\n"
    )
    for name in ("peg-000", "peg-001"):
        assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_a_peg_text_for_every_ring_with_states_and_participles_plans_as_shipped() -> None:
    # "For every ring, ..." had been the first step alone (one ring moved), "A ring sitting on a peg is
    # extracted" done whatever the state, and ", extracting it if ..." lost
    text = (
        "The robot has three arms. The first and second arms have grippers, and the third arm has a camera.\n\n"
        "Four rings are placed on the board.\n\n"
        "For every ring, the camera first identifies the ring and its target peg. The nearest gripper arm then "
        "reaches the ring. A ring sitting on a peg is grasped and extracted from it; a ring on the board is only "
        "grasped. Should the target peg be too far from that arm, the arm transfers the ring to the other arm. "
        "Thereafter, the arm holding the ring reaches the target peg, places the ring on it, opens its gripper and "
        "moves to its home position.\n"
    )
    for name in ("peg-000", "peg-001"):
        assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_a_tissue_text_of_what_each_step_reveals_plans_as_shipped() -> None:
    # "until one of three things happens: ..." had been an until of `happen(thing)` and a reach of each
    # limit, "If moving it does not reveal the region either" the condition ¬move(tissue)
    text = (
        "The robot has three arms. The first and second arms have grippers, and the third arm has a camera.\n\n"
        "A flap of fat tissue covers a region of interest.\n\n"
        "The camera chooses a grasping point that is far from the attachment points. The gripper arm nearest to "
        "that point reaches it and grasps the tissue there. The gripper lifts the tissue until one of three things "
        "happens: the region of interest becomes visible, the maximum force is reached, or the maximum height is "
        "reached. If lifting does not reveal the region of interest, the gripper moves the tissue toward the centre "
        "of the flap. If moving it does not reveal the region either, the gripper releases the tissue and the "
        "camera chooses a different point. The whole procedure is repeated until the region of interest is "
        "visible.\n"
    )
    for name in ("tissue-n5-000", "tissue-n5-001"):
        assert_text_plans_as_shipped(text, "tissue", f"tissue-n5/{name}.json")


def test_a_tissue_text_failing_that_plans_as_shipped() -> None:
    # "Failing that" had been no condition (the drag and the release done always), and "Whichever
    # gripper arm is closer reaches that point" had lost its reach: no plan was found
    text = (
        "The robot has three arms. The first and second arms have grippers, and the third arm has a camera.\n\n"
        "A flap of fat tissue covers a region of interest.\n\n"
        "The camera arm selects a grasping point on the flap, far from where it is attached. Whichever gripper arm "
        "is closer reaches that point and grasps the flap. The flap is then lifted, at most up to the maximum height "
        "and without exceeding the maximum force, until the region of interest can be seen. Failing that, the "
        "gripper drags the flap toward its centre. Failing that too, the gripper lets go of the flap and the camera "
        "arm selects another grasping point. The camera arm and the gripper arms go on like this until the region "
        "of interest can be seen.\n"
    )
    for name in ("tissue-n5-000", "tissue-n5-001"):
        assert_text_plans_as_shipped(text, "tissue", f"tissue-n5/{name}.json")


# the shipped peg text's setup paragraph, for texts that keep it and say the rest in their own words
EQUIPPED = (
    "The robot has three arms. The first arm and the second arm are equipped with grippers, and a camera is mounted "
    "on the third arm.\n\n"
)


def test_a_requirements_style_text_plans_as_shipped() -> None:
    # "When a ring is not on its target peg, the camera shall identify ..." had been ¬on(ring, peg),
    # asked of the ring just placed: no ring after the first was identified, and no plan was found
    # with two rings or more; ", after which" in an if-sentence had sent the arm to the peg twice
    requirements = EQUIPPED + (
        "When a ring is not on its target peg, the camera shall identify the ring and its target peg.\n"
        "If the ring is close to the first arm, then the first arm shall reach the ring.\n"
        "If the ring is not close to the first arm, then the second arm shall reach the ring.\n"
        "When the ring is reached, the gripper shall grasp the ring.\n"
        "If the ring is on a peg, then the gripper shall extract the ring.\n"
        "If the target peg is not close to the gripper, then the gripper shall transfer the ring to the other arm.\n"
        "When the ring is held, the arm that holds the ring shall reach the target peg.\n"
        "When the target peg is reached, the gripper shall place the ring on the peg.\n"
        "The arm shall then open the gripper and move to the home position.\n"
        "These steps shall be repeated until all rings are on their target pegs.\n"
    )
    relative = EQUIPPED + (
        "The camera identifies a ring and its target peg. Once the ring is identified, the arm closer to it reaches "
        "it. Having reached the ring, the gripper grasps it. If the ring is on a peg, the gripper extracts it. If the "
        "target peg can't be reached by the gripper, the gripper hands the ring over to the other arm, after which "
        "the other arm reaches the target peg. Otherwise, the gripper reaches the target peg itself. Once there, the "
        "gripper places the ring on the peg, opens and returns to its home position. Repeat for each ring.\n"
    )
    for text in (requirements, relative):
        for name in ("peg-000", "peg-004"):
            assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_a_step_table_and_a_cycle_text_plan_as_shipped() -> None:
    # the table's rows had lost their doers, and its transfer row was a scene; the cycle text had
    # lost its identify ("Each cycle starts with the camera identifying ...") and its transfer ("A
    # ring whose target peg is out of reach is handed ..."): no plan with two rings or more
    table = EQUIPPED + (
        "| Step | Arm | Action |\n|---|---|---|\n"
        "| 1 | camera | identifies a ring and its target peg |\n"
        "| 2 | closer gripper | reaches the ring and grasps it |\n"
        "| 3 | same gripper | extracts the ring if it is on a peg |\n"
        "| 4 | same gripper | transfers the ring to the other arm if the target peg is far from it |\n"
        "| 5 | arm holding the ring | reaches the target peg and places the ring on it |\n"
        "| 6 | that arm | opens the gripper and moves to the home position |\n\n"
        "Steps 1 to 6 are repeated until all rings are on their pegs.\n"
    )
    cycle = EQUIPPED + (
        "Each cycle starts with the camera identifying a ring and its target peg. The gripper that is closer to the "
        "ring then reaches the ring and grasps it. A ring that sits on a peg is extracted from it. A ring whose "
        "target peg is out of reach is handed to the other arm. The arm that now holds the ring reaches the target "
        "peg and places the ring on it. The gripper then opens, and the arm returns home. The cycle is repeated "
        "until all rings are on their target pegs.\n"
    )
    for text in (table, cycle):
        for name in ("peg-000", "peg-004"):
            assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_texts_with_typos_amounts_and_questions_plan_as_shipped() -> None:
    # a Markdown setup list and procedure with "identifes", "transfered" and a bracketed
    # condition (an unknown action; a scene; the extract done whatever the ring's place); a tissue
    # list with "by up to 3 cm" and "the force exceeds 2 N" (exceed(force, n)); a tissue text
    # with "as follows", "Still nothing?" and "we try again" (retract(roi), nothing, try)
    peg = (
        "## Setup\n\n- Arm 1: gripper\n- Arm 2: gripper\n- Arm 3: camera\n\n## Procedure\n\n"
        "1. The camera identifes a ring and its target peg.\n"
        "2. If the ring is closer to arm 1, arm 1 reaches it; otherwise arm 2 reaches it.\n"
        "3. The gripper grasps the ring (if the ring is on a peg, the gripper first extracts it).\n"
        "4. If the target peg is not reachable by this arm, the ring is transfered to the other arm.\n"
        "5. The arm now holding the ring reaches the target peg and places the ring on it.\n"
        "6. The gripper opens, and the arm goes back home.\n"
        "7. Go back to step 1 until all rings are on their pegs.\n"
    )
    tissue_setup = EQUIPPED + "A flap of fat tissue covers the region of interest (ROI).\n\n"
    amounts = tissue_setup + (
        "1. The camera selects a grasping point on the flap, far from the attachment points.\n"
        "2. The gripper closer to the point reaches it and grasps the tissue.\n"
        "3. The gripper lifts the flap by up to 3 cm, stopping when the force exceeds 2 N or the ROI is visible.\n"
        "4. If the ROI is still covered, the gripper moves the flap toward its centre.\n"
        "5. If it is still covered, the gripper releases the flap.\n"
        "6. Repeat steps 1-5 with a new grasping point until the ROI is visible.\n"
    )
    questions = tissue_setup + (
        "Try to expose the region of interest as follows. The camera picks a grasping point far from the "
        "attachment points. The nearest gripper goes to that point and grasps the flap. It then raises the flap "
        "until the region of interest becomes visible, or until it hits the height or force limit. Still not "
        "visible? Then the gripper pulls the flap toward the centre. Still nothing? The gripper lets go, and we try "
        "again with another point.\n"
    )
    for name in ("peg-000", "peg-004"):
        assert_text_plans_as_shipped(peg, "peg", f"peg/{name}.json")
    for text in (amounts, questions):
        for name in ("tissue-n5-000", "tissue-n5-001"):
            assert_text_plans_as_shipped(text, "tissue", f"tissue-n5/{name}.json")


def test_a_first_person_text_and_a_stop_after_a_lift_plan_as_shipped() -> None:
    # "Check whether the ring is on a peg; if so, extract it" had been an identify by an arm (no
    # plan for most scenarios); "Stop as soon as the ROI is exposed" after the lift had been a wait,
    # one more step in every plan
    peg = (
        "The robot has a left arm and a right arm, both with grippers, and a middle arm that holds the camera.\n\n"
        "I use the camera to find a ring and its target peg. If the ring is closer to the left arm, I reach it with "
        "the left arm; otherwise I use the right arm. I grasp the ring. Check whether the ring is on a peg; if so, "
        "extract it. If the target peg cannot be reached by the arm holding the ring, I pass the ring to the other "
        "arm. Then I move the ring to the target peg and place it there. I open the gripper and send the arm back "
        "home. I repeat this until all rings are on their pegs.\n"
    )
    tissue = (
        "The dVRK has three arms: PSM1 and PSM2 hold large needle drivers, and the ECM holds the endoscope.\n\n"
        "A flap of fat covers the target anatomy (the ROI). The flap is attached at several points.\n\n"
        "The ECM selects a grasping point on the flap, away from the attachment points. The PSM in whose workspace "
        "the point lies reaches it and closes its jaws on the flap. It retracts the flap upward until the ROI is "
        "exposed or the maximum height or force is reached. Stop as soon as the ROI is exposed. If the ROI is still "
        "covered, the PSM drags the flap toward its centre. If the ROI remains covered, the PSM opens its jaws, and "
        "the ECM selects a different grasping point. Repeat until the ROI is exposed.\n"
    )
    for name in ("peg-000", "peg-001"):
        assert_text_plans_as_shipped(peg, "peg", f"peg/{name}.json")
    for name in ("tissue-n5-000", "tissue-n5-001"):
        assert_text_plans_as_shipped(tissue, "tissue", f"tissue-n5/{name}.json")


def test_a_case_split_with_no_otherwise_sends_one_arm() -> None:
    # "If the ring is close to the first arm, the first arm reaches it; if it is close to the second
    # arm, the second arm reaches it": when both held, both arms had reached the ring (peg-000)
    rest = (
        " Then, the gripper grasps the ring. If the ring is on a peg, the gripper extracts it. If the target peg is"
        " not close to the gripper, the gripper transfers the ring to the other arm. Then, the arm that holds the"
        " ring reaches the target peg. Once the peg is reached, the gripper places the ring on it. Then, the arm"
        " opens the gripper and moves to the home position. The procedure is repeated until all rings are on their"
        " pegs.\n"
    )
    one = (
        "If the ring is close to the first arm, the first arm reaches it; if it is close to the second arm, the"
        " second arm reaches it."
    )
    two = (
        "When the ring is closer to the first arm, the first arm reaches it. When the ring is closer to the second"
        " arm, the second arm reaches it."
    )
    for split in (one, two):
        text = EQUIPPED + "The camera identifies a ring and its target peg. " + split + rest
        for name in ("peg-000", "peg-001"):
            assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_ordinal_steps_and_moving_on_to_the_next_ring_plan_as_shipped() -> None:
    # "Move on to the next ring until all rings are on their pegs" had been a move to the ring (no plan)
    text = EQUIPPED + (
        "First, the camera identifies a ring and its target peg. Second, the arm closer to the ring reaches it."
        " Third, the gripper grasps the ring, and if the ring is on a peg, it extracts it. Fourth, if the target peg"
        " is far from the gripper, the gripper transfers the ring to the other arm. Fifth, the arm holding the ring"
        " reaches the target peg and places the ring on it. Last, the arm opens the gripper and returns home. Move"
        " on to the next ring until all rings are on their pegs.\n"
    )
    for name in ("peg-000", "peg-001"):
        assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_drops_there_is_and_or_if_not_texts_plan_as_shipped() -> None:
    # "drops the ring onto it. It then opens" had planned a second open (the drop let go already);
    # "as long as there are rings that are not on their pegs" had been be(ring, that); ", or by the
    # second arm if it is not" had been lost; "Lifting stops when ..." had been a scene
    drops = EQUIPPED + (
        "The camera identifies a ring and its target peg, and the arm nearest to the ring reaches it and grasps it. If"
        " the ring is on a peg, the gripper lifts it off the peg. If the target peg is beyond the reach of the"
        " gripper, the ring is handed over to the other gripper. The gripper that now holds the ring goes to the"
        " target peg and drops the ring onto it. It then opens and the arm goes back to the home position. The"
        " whole sequence is repeated as long as there are rings that are not on their pegs.\n"
    )
    passive = EQUIPPED + (
        "The camera identifies a ring and its target peg. The ring is reached by the first arm if it is close to the"
        " first arm, or by the second arm if it is not. The ring is then grasped by the gripper that reached it. The"
        " ring is extracted from its peg in case it sits on one. If the target peg is out of the gripper's reach,"
        " the ring is transferred to the other arm. The target peg is reached by the arm that holds the ring, and"
        " the ring is placed on it. The gripper is then opened and the arm is moved to its home position. These"
        " steps are repeated until all rings are on their pegs.\n"
    )
    lifting = EQUIPPED + (
        "The camera selects a grasping point far from the attachment points. If the point is close to the first"
        " arm, the first arm reaches it; otherwise, the second arm reaches it. The gripper grasps the tissue at the"
        " point and lifts it. Lifting stops when the maximum height is reached, the maximum force is reached or the"
        " region of interest is visible. If the region of interest is not visible, the gripper moves the tissue"
        " toward the centre of the flap. If the region of interest is still not visible, the gripper releases the"
        " tissue and the camera selects another point. The procedure is repeated until the region of interest is"
        " visible.\n"
    )
    for text in (drops, passive):
        for name in ("peg-000", "peg-001"):
            assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")
    for name in ("tissue-n5-000", "tissue-n5-001"):
        assert_text_plans_as_shipped(lifting, "tissue", f"tissue-n5/{name}.json")


def test_bulleted_notes_and_relative_clause_texts_plan_as_shipped() -> None:
    # "Repeat until the goal is reached" had been reached(goal) (no plan); "identify ring + target
    # peg" had lost the ring; ", which it extracts if the ring is on a peg" had grasped only a ring
    # on a peg
    bullets = (
        "# Peg transfer\n\nSetup: the robot has three arms. Arms 1 and 2 carry grippers; arm 3 carries the camera.\n\n"
        "Goal: every ring ends on the peg of its own color.\n\n"
        "* The camera identifies a ring and its target peg.\n"
        "* The gripper closer to the ring reaches it and grasps it.\n"
        "  * If the ring is on a peg, the gripper extracts it.\n"
        "  * If the target peg is out of reach, the gripper hands the ring over to the other arm.\n"
        "* The gripper holding the ring reaches the target peg and places the ring on it.\n"
        "* The gripper opens and the arm returns home.\n"
        "* Repeat until the goal is reached.\n"
    )
    notes = EQUIPPED + (
        "camera: identify ring + target peg.\ncloser gripper: reach ring, grasp it.\nif ring on peg: extract it.\n"
        "if target peg out of reach: transfer ring to other arm.\n"
        "holding gripper: reach target peg, place ring, open gripper, go home.\nrepeat until all rings placed.\n"
    )
    which = EQUIPPED + (
        "The camera identifies a ring and its target peg, which the arm closer to the ring then reaches. The gripper"
        " grasps the ring, which it extracts if the ring is on a peg. If the target peg is far from the gripper, the"
        " gripper transfers the ring to the other arm, which then reaches the target peg. Otherwise, the gripper"
        " itself reaches the target peg. The ring is placed on the peg, after which the arm opens the gripper and"
        " moves to the home position. The procedure is repeated until all rings are on their pegs.\n"
    )
    for text in (bullets, notes, which):
        for name in ("peg-000", "peg-001"):
            assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_while_after_and_before_clauses_plan_as_shipped() -> None:
    # "After grasping the ring, the gripper extracts it if it is on a peg" had never grasped the ring
    text = EQUIPPED + (
        "While some ring is not on its peg, the robot repeats these steps. The camera identifies a ring and its"
        " target peg. The first arm reaches the ring if it is close to it, and the second arm otherwise. After"
        " grasping the ring, the gripper extracts it if it is on a peg. Before reaching the target peg, the gripper"
        " hands the ring to the other arm if the target peg is not close to it. The arm that holds the ring then"
        " reaches the target peg and places the ring on it. Then it opens the gripper and moves home.\n"
    )
    for name in ("peg-000", "peg-001"):
        assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_arrows_and_a_camera_that_keeps_track_plan_as_shipped() -> None:
    # "→" between steps had lost the step after it (reach(Agent, target)); "The camera keeps track of
    # the rings. It identifies a ring ..." had identified each ring twice
    arrows = EQUIPPED + (
        "The camera identifies a ring and its target peg → the closer arm reaches the ring → the gripper grasps it.\n"
        "If the ring is on a peg, the gripper extracts it.\n"
        "If the target peg is out of reach, the gripper transfers the ring to the other arm.\n"
        "The arm holding the ring reaches the target peg → places the ring on it → opens the gripper → moves home.\n"
        "Repeat until all rings are on their pegs.\n"
    )
    tracking = EQUIPPED + (
        "The camera keeps track of the rings. It identifies a ring and its target peg. If the ring is close to the"
        " first arm, the first arm reaches it; otherwise, the second arm reaches it. Then, the gripper closes on the"
        " ring. If the ring is on a peg, the gripper pulls it up off the peg. If the target peg is not close to the"
        " gripper, the gripper passes the ring to the other arm. Then, the arm that holds the ring brings it over the"
        " target peg and lowers it onto the peg. Then, the arm releases the ring and moves to the home position. The"
        " procedure is repeated until all rings are on their pegs.\n"
    )
    for text in (arrows, tracking):
        for name in ("peg-000", "peg-001"):
            assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_lay_tissue_and_peg_texts_plan_as_shipped() -> None:
    # "the site" after "a grasp site" had been the ROI (reach(roi)); "the force limit is exceeded"
    # exceeded(max_force); "it keeps pulling until" pull(Agent); "if both can, the first arm does" a
    # second grasp under "both"
    sites = EQUIPPED + (
        "The camera chooses a grasp site far from the attachment points. The arm closest to the site approaches it"
        " and seizes the tissue there. It raises the flap until it hits the height limit, the force limit is"
        " exceeded or the ROI becomes visible. If the ROI is still hidden, the arm shifts the flap toward its middle."
        " If the ROI remains hidden, the arm lets the flap go and the camera chooses a new site. This goes on until"
        " the ROI can be seen.\n"
    )
    pulling = EQUIPPED + (
        "The camera picks a spot on the flap that is far from the attachment points. Whichever arm is closer to that"
        " spot goes there and takes hold of the tissue. Then it pulls the tissue upwards, and it keeps pulling until"
        " the tissue is at the maximum height, the force is at its maximum or the region of interest is visible. If"
        " the region of interest is not yet visible, the arm drags the tissue toward the centre of the flap. If it is"
        " still not visible after that, the arm lets go and the camera picks another spot. The whole thing is"
        " repeated until the region of interest is visible.\n"
    )
    both = EQUIPPED + (
        "The camera spots a ring and the peg that matches its colour. The arm that can reach the ring moves to it and"
        " picks it up; if both can, the first arm does. If the ring sits on a peg, the arm lifts it off. When the"
        " matching peg is out of this arm's reach, the arm hands the ring to the other arm. The arm with the ring then"
        " moves to the matching peg and puts the ring on it. It lets go of the ring and goes back home. This goes on"
        " until each ring is on the peg of its colour.\n"
    )
    for text in (sites, pulling):
        for name in ("tissue-n5-000", "tissue-n5-001"):
            assert_text_plans_as_shipped(text, "tissue", f"tissue-n5/{name}.json")
    for name in ("peg-000", "peg-001"):
        assert_text_plans_as_shipped(both, "peg", f"peg/{name}.json")


def test_an_operators_text_plans_as_shipped() -> None:
    text = EQUIPPED + (
        "Looking through the camera, the operator identifies a ring and its target peg. The operator then steers the"
        " arm nearest to the ring towards it and closes the gripper on the ring. If the ring is on a peg, the"
        " operator pulls it off the peg with the gripper. If the target peg is beyond the reach of this arm, the"
        " operator passes the ring over to the other arm. The operator then guides the arm holding the ring to the"
        " target peg and lowers the ring onto it. Finally, the operator opens the gripper and brings the arm back"
        " to its home position. The operator continues in this way until every ring is on its peg.\n"
    )
    for name in ("peg-000", "peg-001"):
        assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_a_numbered_tissue_note_and_a_list_of_stops_plan_as_shipped() -> None:
    notes = EQUIPPED + (
        "1. Select, with the camera, a grasping point far from the attachment points.\n"
        "2. Reach the point with the closer arm and grasp the tissue there.\n"
        "3. Lift the tissue gradually until the maximum height or force is reached, or until the ROI is visible.\n"
        "4. ROI not visible? Move the tissue toward the centre of the flap.\n"
        "5. ROI still not visible? Release the tissue and go back to step 1.\n"
        "6. Done when the ROI is visible.\n"
    )
    stops = EQUIPPED + (
        "The camera selects a grasping point far from the attachment points. If the point is close to the first arm,"
        " the first arm reaches it; otherwise, the second arm reaches it. Once the point is reached, the gripper"
        " grasps the tissue. The gripper then lifts the tissue and stops lifting as soon as any of the following"
        " happens: the maximum height is reached, the maximum force is reached, or the region of interest becomes"
        " visible. If, after the lift, the region of interest is still not visible, the gripper moves the tissue"
        " toward the centre of the flap. If, even then, the region of interest is not visible, the gripper releases"
        " the tissue and the camera selects another point. The procedure is repeated until the region of interest"
        " is visible.\n"
    )
    for text in (notes, stops):
        for name in ("tissue-n5-000", "tissue-n5-001"):
            assert_text_plans_as_shipped(text, "tissue", f"tissue-n5/{name}.json")


def test_a_gripper_that_lets_the_other_arm_take_the_ring_plans_as_shipped() -> None:
    # "the gripper lets the other arm take the ring" had been a second grasp by the gripper (no plan)
    text = shipped_text("peg").replace(
        "the gripper transfers the ring to the other arm", "the gripper lets the other arm take the ring"
    )
    assert "lets the other arm take" in text
    for name in ("peg-000", "peg-001"):
        assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_an_american_lay_text_plans_as_shipped() -> None:
    text = EQUIPPED + (
        "The board has four colored pegs and four gray pegs.\n\n"
        "First the camera finds a ring and the peg with the same color. The closest gripper then goes to the ring"
        " and grabs it. In case the ring is sitting on a peg, the gripper takes it off. In case the colored peg is"
        " too far away for this gripper, it hands the ring off to the other gripper. Next, the gripper with the ring"
        " goes to the colored peg and sets the ring on it. After that, it opens up and heads back to home. Keep going"
        " until every ring sits on the peg with its color.\n"
    )
    for name in ("peg-000", "peg-001"):
        assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_a_text_that_stops_at_the_limits_plans_as_shipped() -> None:
    text = EQUIPPED + (
        "The camera picks a grasping point far away from the attachment points, and the nearer gripper grabs the"
        " tissue at that point. The gripper then pulls the tissue up, stopping at the height limit, at the force"
        " limit, or as soon as the region of interest shows. If the region of interest does not show, the gripper"
        " pulls the tissue towards the middle of the flap. Should it still not show, the gripper lets go and the"
        " camera picks a different point. Keep going until the region of interest shows.\n"
    )
    for name in ("tissue-n5-000", "tissue-n5-001"):
        assert_text_plans_as_shipped(text, "tissue", f"tissue-n5/{name}.json")


def test_a_first_person_text_with_instrument_case_splits_plans_as_shipped() -> None:
    # "We then reach the ring with the first arm if it is close to that arm, and with the second arm
    # if it is not" had given the planner with(ring, second_arm), and no plan was found
    text = (
        "We use a robot with three arms. Two of them, the first and the second arm, have grippers; the third one has"
        " a camera.\n\n"
        "First we identify a ring and its target peg with the camera. We then reach the ring with the first arm if"
        " it is close to that arm, and with the second arm if it is not. We grasp the ring with the gripper and, if"
        " the ring is on a peg, we extract it. If the target peg is far from the gripper, we pass the ring to the"
        " other arm. We then take the ring to the target peg with the arm holding it, and once we are there, we"
        " place the ring on the peg. Then, we open the gripper and move the arm to its home position. We repeat all"
        " of this until all rings are on their pegs.\n"
    )
    for name in ("peg-000", "peg-001"):
        assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_a_numbered_list_with_a_tie_break_item_plans_as_shipped() -> None:
    # "2a. If both arms are equally close, arm 1 reaches it." had been close_to(first_arm), which no
    # planner knows
    text = (
        "Setup: three arms. Arms 1 and 2 have grippers; arm 3 has the camera.\n\n"
        "1. The camera identifies a ring and its target peg.\n"
        "2. The arm closest to the ring reaches it.\n"
        "   2a. If both arms are equally close, arm 1 reaches it.\n"
        "3. The gripper grasps the ring.\n"
        "4. If the ring sits on a peg, the gripper pulls it off.\n"
        "5. If the target peg is out of reach, the ring is handed to the other arm.\n"
        "6. The arm with the ring reaches the target peg.\n"
        "7. The gripper puts the ring on the peg.\n"
        "8. The gripper opens and the arm goes home.\n"
        "9. Steps 1 to 8 are repeated until no ring is left off its peg.\n"
    )
    for name in ("peg-000", "peg-001"):
        assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_a_numbered_list_that_stops_after_a_loop_back_plans_as_shipped() -> None:
    # "7. Stop once the region of interest is visible." after "go back to step 1" had been a wait,
    # one more step at the end of every plan
    text = (
        "Setup: three arms. Arms 1 and 2 have grippers; arm 3 has the camera.\n\n"
        "1. The camera picks a grasping point far from the attachment points.\n"
        "2. The arm nearest to that point reaches it.\n"
        "3. The gripper grasps the tissue at the point.\n"
        "4. The gripper lifts the tissue until the maximum height is reached, the maximum force is reached, or the"
        " region of interest is visible.\n"
        "5. If the region of interest is not visible, the gripper pulls the tissue towards the centre of the flap.\n"
        "6. If the region of interest is still not visible, the gripper releases the tissue and we go back to step 1.\n"
        "7. Stop once the region of interest is visible.\n"
    )
    for name in ("tissue-n5-000", "tissue-n5-001"):
        assert_text_plans_as_shipped(text, "tissue", f"tissue-n5/{name}.json")


@pytest.mark.parametrize(
    "check",
    [
        # the camera's check is no step, and "If it is" asks what it checks
        "The camera then checks whether the ring is on a peg. If it is, the gripper extracts the ring.",
        # identifying the ring an arm holds changes nothing (it had turned the focus to the next ring)
        "The camera then identifies the ring. If it is on a peg, the gripper extracts it.",
    ],
)
def test_a_camera_that_looks_at_the_ring_in_hand_plans_as_shipped(check: str) -> None:
    text = EQUIPPED + (
        "The camera identifies a ring and its target peg. To pick up the ring, the arm that is closer to it reaches"
        f" it and grasps it. {check} If the target peg is too far away from the gripper, the ring is passed to the"
        " other arm. To place the ring, the arm holding it reaches the target peg, and the gripper puts the ring on"
        " it. Then, the gripper opens and the arm goes back to its home position. The camera identifies the next"
        " ring, and the robot does the same again, until all rings are on their pegs.\n"
    )
    for name in ("peg-000", "peg-001"):
        assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_a_text_of_when_clauses_plans_as_shipped() -> None:
    # "When that is done, the arm that holds the ring reaches the target peg" had been done(that)
    text = EQUIPPED + (
        "The camera identifies a ring and its target peg. When the ring is nearer to the first arm than to the second"
        " arm, then the first arm reaches it; when it is not, the second arm reaches it. When the ring has been"
        " reached, the gripper grasps it. When the ring is on a peg, the gripper then extracts it. When the target"
        " peg cannot be reached by the gripper, the ring is handed over to the other arm. When that is done, the arm"
        " that holds the ring reaches the target peg and places the ring on it. The gripper then opens and the arm"
        " moves to its home position. This continues until all rings are on their pegs.\n"
    )
    for name in ("peg-000", "peg-001"):
        assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_a_note_with_no_articles_plans_as_shipped() -> None:
    peg_text = EQUIPPED + (
        "- Camera: identify ring and target peg.\n"
        "- Closest arm: reach ring, grasp ring.\n"
        "- If ring on peg: extract ring.\n"
        "- If target peg far from gripper: transfer ring to other arm.\n"
        "- Arm holding ring: reach target peg, place ring.\n"
        "- Open gripper, move arm home.\n"
        "- Repeat until all rings on pegs.\n"
    )
    tissue_text = EQUIPPED + (
        "- Camera: select grasping point far from attachment points.\n"
        "- Closest arm: reach point, grasp tissue.\n"
        "- Lift tissue until max height, max force, or ROI visible.\n"
        "- If ROI not visible: move tissue toward flap centre.\n"
        "- If ROI still not visible: release tissue, select new point.\n"
        "- Repeat until ROI visible.\n"
    )
    for name in ("peg-000", "peg-001"):
        assert_text_plans_as_shipped(peg_text, "peg", f"peg/{name}.json")
    for name in ("tissue-n5-000", "tissue-n5-001"):
        assert_text_plans_as_shipped(tissue_text, "tissue", f"tissue-n5/{name}.json")


@pytest.mark.parametrize(
    "hand_over",
    [
        "the other arm grasps the ring too, and the gripper that held it opens",
        "the gripper brings the ring over to the other arm",
    ],
)
def test_a_hand_over_in_other_words_plans_as_shipped(hand_over: str) -> None:
    text = shipped_text("peg").replace("the gripper transfers the ring to the other arm", hand_over)
    assert hand_over in text
    for name in ("peg-000", "peg-001"):
        assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")


def test_a_text_in_the_progressive_with_going_to_plans_as_shipped() -> None:
    text = EQUIPPED + (
        "The camera is identifying a ring and its target peg. The arm which is more close to the ring is going to"
        " reach it. After, the gripper is grasping the ring. In case the ring is on a peg, the gripper is extracting"
        " it. In case the target peg is not close to the gripper, the gripper is giving the ring to the other arm."
        " After, the arm which holds the ring is reaching the target peg. When the peg is reached, the gripper is"
        " placing the ring on it. After, the arm is opening the gripper and is going to the home position. All this"
        " is repeated until all the rings are on their pegs.\n"
    )
    for name in ("peg-000", "peg-001"):
        assert_text_plans_as_shipped(text, "peg", f"peg/{name}.json")
