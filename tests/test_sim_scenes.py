"""The MuJoCo scenes: built from scenario dicts, primitives that really move things, sensing."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sim.peg import PEG_H, PegWorld
from sim.tissue import TissueWorld
from sim.world import SimError

PEG_SCENARIO = {
    "task": "peg",
    "name": "peg-test",
    "pegs": [
        {"id": "red", "color": "red", "reach": ["second_arm"]},
        {"id": "green", "color": "green", "reach": ["first_arm", "second_arm"]},
        {"id": "blue", "color": "blue", "reach": ["first_arm"]},
        {"id": "yellow", "color": "yellow", "reach": ["second_arm"]},
        {"id": "grey_1", "color": "grey", "reach": ["first_arm"]},
        {"id": "grey_2", "color": "grey", "reach": ["first_arm", "second_arm"]},
        {"id": "grey_3", "color": "grey", "reach": ["second_arm"]},
        {"id": "grey_4", "color": "grey", "reach": ["first_arm"]},
    ],
    "rings": [
        {"color": "red", "at": "grey_1", "reach": ["first_arm"]},
        {"color": "blue", "at": "board", "reach": ["first_arm"]},
    ],
}


def tissue_scenario(roi: tuple[float, float, float] = (0.5, 0.5, 0.12)) -> dict:
    cells = [[i, j] for i in range(5) for j in range(5)]
    return {
        "task": "tissue",
        "name": "tissue-test",
        "n": 5,
        "aps": [[0.05, 0.05], [0.05, 0.95]],
        "roi": {"x": roi[0], "y": roi[1], "r": roi[2]},
        "reach": {"first_arm": [c for c in cells if c[0] <= 2], "second_arm": [c for c in cells if c[0] >= 2]},
    }


@pytest.fixture(scope="module")
def peg_world() -> PegWorld:
    return PegWorld(PEG_SCENARIO)


def test_peg_scene_places_what_the_scenario_says_where_reach_says(peg_world: PegWorld) -> None:
    w = peg_world
    assert len(w.layout.pegs) == 8 and set(w.ring_body) == {"red", "blue"}
    xs = {pid: x for pid, (x, _y, _c) in w.layout.pegs.items()}
    assert xs["blue"] < -0.05 and xs["red"] > 0.05 and abs(xs["green"]) < 0.04
    # the red ring starts around the grey_1 peg, the blue one on the board
    assert w.ring_at("red") == "grey_1" and w.ring_at("blue") == "board"
    # reach in the scenario is reach in space
    assert w.reach_of("red") == ["first_arm"]
    assert not w.reachable(w.arms["second_arm"], np.array([xs["blue"], 0.0, 0.02]))
    assert not w.goal()


def test_a_grasp_holds_the_ring_through_extraction_and_a_release_lands_it_on_the_peg() -> None:
    w = PegWorld(PEG_SCENARIO)
    w.do_identify("third_arm", ("ring_red",))
    w.do_reach("first_arm", ("ring_red",))
    w.do_grasp("first_arm", ("ring_red",))
    z0 = w.ring_pos("red")[2]
    w.do_extract("first_arm", ("ring_red",))
    assert w.holder("red") == "first_arm"
    assert w.ring_pos("red")[2] - z0 > PEG_H  # lifted clear of the peg, carried by the weld
    w.do_transfer("first_arm", ("ring_red",))
    assert w.holder("red") == "second_arm"
    w.do_reach("second_arm", ("ring_red", "red"))
    w.do_place("second_arm", ("ring_red", "red"))
    assert w.ring_at("red") == "held"
    w.do_open("second_arm", ())
    # released: it fell down the peg under gravity and rests on the board around it
    px, py, _ = w.layout.pegs["red"]
    p = w.ring_pos("red")
    assert w.holder("red") is None and math.hypot(p[0] - px, p[1] - py) < 0.004 and p[2] < 0.005
    assert w.ring_at("red") == "red" and w.rings_home()["red"]


def test_a_ring_out_of_the_arms_reach_stops_with_a_reason(peg_world: PegWorld) -> None:
    with pytest.raises(SimError, match="out of reach of second_arm"):
        peg_world.do_reach("second_arm", ("ring_blue",))


def test_a_grasp_far_from_the_ring_is_missed_not_faked() -> None:
    w = PegWorld(PEG_SCENARIO)
    with pytest.raises(SimError, match="grasp missed"):
        w.do_grasp("first_arm", ("ring_blue",))
    assert w.holder("blue") is None


def test_nan_in_the_state_is_caught() -> None:
    w = PegWorld(PEG_SCENARIO)
    w.data.qvel[0] = float("nan")
    with pytest.raises(SimError, match="unstable"):
        w.wait(0.1)


def test_inconsistent_peg_scenario_is_a_sim_error() -> None:
    bad = {**PEG_SCENARIO, "rings": [{"color": "red", "at": "nowhere", "reach": ["first_arm"]}]}
    with pytest.raises(SimError, match="nowhere"):
        PegWorld(bad)


def test_tissue_flap_covers_the_roi_and_lifting_exposes_it() -> None:
    w = TissueWorld(tissue_scenario())
    before = w.exposure()
    assert before < 0.1  # the flap lies over the ROI
    pinned = np.array(w.data.flexvert_xpos[w.pins])
    w.do_select("third_arm", ("point_4_2",))
    w.do_reach("second_arm", ())
    w.do_grasp("second_arm", ())
    w.do_lift("second_arm", ())
    assert w.height() > 0.01 and w.force() > 0.0
    for _ in range(2):
        if not w.visible():
            w.do_lift("second_arm", ())
    if not w.visible():
        w.do_move("second_arm", ())
    after = w.exposure()
    assert after > before + 0.5
    assert np.allclose(np.array(w.data.flexvert_xpos[w.pins]), pinned, atol=1e-6)  # APs hold
    w.do_release("second_arm", ())
    assert w.tried == [(4, 2)]
    assert w.held is None and w.force() == 0.0 and not w.arms["second_arm"].welded


def test_a_released_flap_slides_back_onto_its_bed() -> None:
    # The ROI far from the grasped point: lifting and dragging never expose it, so the flap is dragged
    # all the way toward the centre; let go, it must lie where it started, not stay folded there.
    w = TissueWorld(tissue_scenario((0.1, 0.9, 0.06)))
    rest = np.array(w.data.flexvert_xpos)
    w.do_select("third_arm", ("p(4,2)",))
    w.do_reach("second_arm", ())
    w.do_grasp("second_arm", ())
    for _ in range(3):
        w.do_lift("second_arm", ())
    w.do_move("second_arm", ())
    assert np.abs(np.array(w.data.flexvert_xpos) - rest)[:, :2].max() > 0.01  # really dragged
    w.do_release("second_arm", ())
    now = np.array(w.data.flexvert_xpos)
    assert np.abs(now - rest)[:, :2].max() < 0.003
    assert now[:, 2].max() < 0.004  # no fold left standing


def test_tissue_point_out_of_reach_stops_with_a_reason() -> None:
    w = TissueWorld(tissue_scenario())
    w.do_select("third_arm", ("p_0_0",))
    with pytest.raises(SimError, match="out of reach of second_arm"):
        w.do_reach("second_arm", ())


def test_deep_penetration_is_caught() -> None:
    import mujoco

    w = PegWorld(PEG_SCENARIO)
    j = w.model.joint("ring_red").id
    adr = w.model.jnt_qposadr[j]
    w.data.qpos[adr + 2] = -0.006  # the ring sunk into the board
    mujoco.mj_forward(w.model, w.data)
    with pytest.raises(SimError, match="penetration"):
        w.check()


def test_the_wall_clock_budget_stops_a_run() -> None:
    w = PegWorld(PEG_SCENARIO)
    w.wall_budget_s = 0.0
    with pytest.raises(SimError, match="wall-clock budget"):
        w.do_reach("first_arm", ("ring_blue",))
