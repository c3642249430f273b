"""The plain-Python validator: possible steps, the first impossible one and why, and the goal."""

from __future__ import annotations

from core.planning import PlanStep, load_scenario, validate_plan
from core.planning import tissue_model as tm
from core.planning.generate import tissue_suite

PEG = {
    "task": "peg",
    "name": "t",
    "pegs": [{"id": c, "color": c, "reach": ["first_arm"]} for c in ("red", "green", "blue", "yellow")]
    + [{"id": "grey_1", "color": "grey", "reach": ["second_arm"]}],
    "rings": [{"color": "red", "at": "grey_1", "reach": ["second_arm"]}],
}


def steps(*acts: tuple[str, str, tuple[str, ...]]) -> list[PlanStep]:
    return [PlanStep(i + 1, a, ag, args) for i, (a, ag, args) in enumerate(acts)]


GOOD = steps(
    ("identify", "third_arm", ("ring_red",)),
    ("reach", "second_arm", ("ring_red",)),
    ("grasp", "second_arm", ("ring_red",)),
    ("extract", "second_arm", ("ring_red",)),
    ("transfer", "second_arm", ("ring_red", "first_arm")),
    ("reach", "first_arm", ("red",)),
    ("place", "first_arm", ("ring_red", "red")),
    ("open", "first_arm", ("gripper",)),
)


def test_good_plan_reaches_the_goal() -> None:
    v = validate_plan(load_scenario(PEG), GOOD)
    assert v.ok, v.reason
    assert v.final_state["rings"]["ring_red"] == {"on": "red", "held_by": None, "board": False}


def test_a_ring_grasped_on_the_board_stays_on_it_until_it_is_carried_away() -> None:
    # a grasp had taken the ring off the board at once, so "unless it lies on the board" (after the
    # grasp) always extracted, and the extract of a board ring failed
    board = {**PEG, "rings": [{"color": "red", "at": "board", "reach": ["first_arm"]}]}
    grasped = steps(
        ("identify", "third_arm", ("ring_red",)),
        ("reach", "first_arm", ("ring_red",)),
        ("grasp", "first_arm", ("ring_red",)),
    )
    assert validate_plan(load_scenario(board), grasped).final_state["rings"]["ring_red"]["board"] is True
    carried = [*grasped, PlanStep(4, "reach", "first_arm", ("red",))]
    assert validate_plan(load_scenario(board), carried).final_state["rings"]["ring_red"]["board"] is False


def test_unreachable_ring_fails_at_that_step() -> None:
    plan = [GOOD[0], PlanStep(2, "reach", "first_arm", ("ring_red",))]
    v = validate_plan(load_scenario(PEG), plan)
    assert not v.ok and v.failed_step == 2
    assert "first_arm cannot reach ring_red" in v.reason


def test_moving_a_ring_still_on_its_peg_fails() -> None:
    plan = GOOD[:3] + [PlanStep(4, "reach", "second_arm", ("grey_1",))]
    v = validate_plan(load_scenario(PEG), plan)
    assert v.failed_step == 4
    assert "ring_red is still on peg grey_1: it must be extracted first" in v.reason


def test_peg_out_of_reach_fails() -> None:
    plan = GOOD[:4] + [PlanStep(5, "reach", "second_arm", ("red",))]
    v = validate_plan(load_scenario(PEG), plan)
    assert v.failed_step == 5 and "second_arm cannot reach peg red" in v.reason


def test_grasp_with_closed_gripper_fails() -> None:
    plan = GOOD[:3] + [PlanStep(4, "grasp", "second_arm", ("ring_red",))]
    v = validate_plan(load_scenario(PEG), plan)
    assert v.failed_step == 4 and "closed" in v.reason


def test_placing_a_ring_where_it_already_is_changes_nothing() -> None:
    # "places the ring on the peg. Then releases the ring onto the peg": the release places it again
    again = GOOD[:7] + [
        PlanStep(8, "place", "first_arm", ("ring_red", "red")),
        PlanStep(9, "open", "first_arm", ("gripper",)),
    ]
    assert validate_plan(load_scenario(PEG), again).ok
    # on another peg it is still refused
    other = GOOD[:4] + [PlanStep(5, "place", "second_arm", ("ring_red", "grey_1"))]
    v = validate_plan(load_scenario(PEG), other)
    assert not v.ok


def test_an_open_gripper_opened_again_changes_nothing_unless_another_is_closed() -> None:
    # "drops the ring onto the peg. Then, the arm opens the gripper": the drop already opened it
    again = [*GOOD, PlanStep(9, "open", "first_arm", ("gripper",))]
    assert validate_plan(load_scenario(PEG), again).ok
    # while the second arm holds the ring, opening the first arm's open gripper is a mistake
    v = validate_plan(load_scenario(PEG), [*GOOD[:3], PlanStep(4, "open", "first_arm", ("gripper",))])
    assert not v.ok and "already open" in v.reason


def test_a_ring_let_go_above_a_peg_drops_down_it() -> None:
    # "moves it over the target peg and releases it": the ring had landed on the board, so no such
    # text planned, although in the simulation the ring falls down the peg
    above = [*GOOD[:6], PlanStep(7, "open", "first_arm", ("gripper",))]
    v = validate_plan(load_scenario(PEG), above)
    assert v.ok, v.reason
    assert v.final_state["rings"]["ring_red"] == {"on": "red", "held_by": None, "board": False}
    # let go anywhere else, it still falls on the board
    v = validate_plan(load_scenario(PEG), [*GOOD[:5], PlanStep(6, "open", "first_arm", ("gripper",))])
    assert not v.ok and v.final_state["rings"]["ring_red"]["board"] is True


def test_held_ring_is_not_placed() -> None:
    v = validate_plan(load_scenario(PEG), GOOD[:-1])
    assert v.steps_ok and not v.ok and "ring_red" in v.reason


def test_tissue_plan_exposes_roi_by_the_model() -> None:
    scn = load_scenario(tissue_suite(1, 0, (5,))[0])
    c = tm.select_order(scn)[0]
    arm = "first_arm" if scn.reaches("first_arm", c) else "second_arm"
    p = f"p({c[0]},{c[1]})"
    lifts = tm.vis_level(scn, c, False) or 1
    plan = steps(("select", "third_arm", (p,)), ("reach", arm, (p,)), ("grasp", arm, (p,)))
    plan += [PlanStep(4 + k, "lift", arm, ("tissue",)) for k in range(lifts)]
    v = validate_plan(scn, plan)
    assert v.ok == tm.visible_after(scn, c, lifts, False)
    v = validate_plan(scn, plan[:3])
    assert not v.ok and "not visible" in v.reason
