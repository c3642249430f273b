"""The peg-transfer scene built from a scenario, its motion primitives and what it senses.

Reachability in the scenario is geometry here: the left column of the board is reachable only by
the first arm, the right column only by the second, the middle by both. A grasp switches on a weld
between the hand and the ring (held where it is, no jump); a release switches it off and the ring
falls down the peg under gravity. Success is read from the physics: every ring rests around the
peg of its colour.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np

from sim.world import Arm, SimError, World, finger_actuators_xml, finger_xml

COLOURS = {
    "red": "0.85 0.15 0.15 1",
    "green": "0.15 0.7 0.2 1",
    "blue": "0.15 0.3 0.9 1",
    "yellow": "0.95 0.85 0.1 1",
    "grey": "0.55 0.55 0.55 1",
}
PEG_R = 0.0025
PEG_H = 0.025
RING_R = 0.0075  # centre-line radius of the torus
RING_TUBE = 0.0015
RING_SEGMENTS = 10
HOLE = RING_R - RING_TUBE  # 6 mm: clearance of 3.5 mm around a peg
CARRY_Z = 0.05  # ring centre height when carried over the pegs
PLACE_Z = 0.018  # ring centre height at which the ring is let go around the peg top
REGION_X = {"first": -0.09, "both": 0.0, "second": 0.09}
SLOTS = [(dx, dy) for dy in (-0.06, -0.03, 0.0, 0.03, 0.06) for dx in (0.0, -0.027, 0.027)]
ARM_XLIM = {"first_arm": (-0.16, 0.045), "second_arm": (-0.045, 0.16)}
GRASP_ANGLE = {"first_arm": math.pi, "second_arm": 0.0}  # which rim point each arm takes


def region_of(reach: list[str] | tuple[str, ...]) -> str:
    r = set(reach)
    if {"first_arm", "second_arm"} <= r:
        return "both"
    if "first_arm" in r:
        return "first"
    if "second_arm" in r:
        return "second"
    raise SimError(f"reach {sorted(r)} names no gripper arm (first_arm, second_arm)")


@dataclass
class PegLayout:
    pegs: dict[str, tuple[float, float, str]]  # peg id -> (x, y, colour)
    rings: dict[str, tuple[float, float, str]]  # ring colour -> (x, y, start 'at')


def layout(scn: dict[str, Any]) -> PegLayout:
    """Place pegs and rings on the board so that reach in the scenario is reach in space."""
    used: dict[str, int] = {k: 0 for k in REGION_X}

    def slot(region: str, what: str) -> tuple[float, float]:
        k = used[region]
        if k >= len(SLOTS):
            raise SimError(f"too many pegs and rings in the {region} region of the board to place {what}")
        used[region] += 1
        dx, dy = SLOTS[k]
        return REGION_X[region] + dx, dy

    pegs: dict[str, tuple[float, float, str]] = {}
    for p in scn.get("pegs", []):
        x, y = slot(region_of(p.get("reach", [])), f"peg {p['id']}")
        pegs[str(p["id"])] = (x, y, str(p.get("color", "grey")))
    rings: dict[str, tuple[float, float, str]] = {}
    for r in scn.get("rings", []):
        colour, at = str(r["color"]), str(r.get("at", "board"))
        if colour in rings:
            raise SimError(f"two rings of colour {colour}")
        if at == "board":
            x, y = slot(region_of(r.get("reach", [])), f"the {colour} ring")
        elif at in pegs:
            x, y = pegs[at][0], pegs[at][1]
        else:
            raise SimError(f"the {colour} ring is at {at!r}, which is neither 'board' nor a peg id")
        rings[colour] = (x, y, at)
    return PegLayout(pegs, rings)


def scene_xml(lay: PegLayout) -> str:
    peg_geoms = "".join(
        f'<geom name="peg_{pid}" type="cylinder" size="{PEG_R} {PEG_H / 2}" pos="{x} {y} {PEG_H / 2}" '
        f'rgba="{COLOURS.get(c, COLOURS["grey"])}"/>'
        for pid, (x, y, c) in lay.pegs.items()
    )
    seg_len = 2 * math.pi * RING_R / RING_SEGMENTS
    rings = []
    for colour, (x, y, _at) in lay.rings.items():
        segs = []
        for k in range(RING_SEGMENTS):
            a = 2 * math.pi * (k + 0.5) / RING_SEGMENTS
            cx, cy = RING_R * math.cos(a), RING_R * math.sin(a)
            tx, ty = -math.sin(a), math.cos(a)
            segs.append(
                f'<geom type="capsule" size="{RING_TUBE} {seg_len / 2 * 0.9:.5f}" pos="{cx:.5f} {cy:.5f} 0" '
                f'zaxis="{tx:.5f} {ty:.5f} 0" rgba="{COLOURS.get(colour, COLOURS["grey"])}" mass="0.0003"/>'
            )
        rings.append(
            f'<body name="ring_{colour}" pos="{x} {y} {RING_TUBE + 0.0002}"><freejoint name="ring_{colour}"/>'
            + "".join(segs)
            + "</body>"
        )
    arms = []
    for arm_id, rgba in (("first_arm", "0.8 0.8 0.9 1"), ("second_arm", "0.9 0.8 0.8 1")):
        home = _home(arm_id)
        arms.append(
            f'<body name="{arm_id}" mocap="true" pos="{home[0]} {home[1]} {home[2]}">'
            f'<geom type="cylinder" size="0.003 0.01" pos="0 0 0.01" rgba="{rgba}" contype="0" conaffinity="0"/>'
            + finger_xml(arm_id, rgba)
            + "</body>"
        )
    welds = "".join(
        f'<weld name="{arm_id}-{colour}" body1="{arm_id}" body2="ring_{colour}" active="false" solref="0.004 1"/>'
        for arm_id in ("first_arm", "second_arm")
        for colour in lay.rings
    )
    actuators = finger_actuators_xml("first_arm") + finger_actuators_xml("second_arm")
    return f"""<mujoco model="peg_transfer">
<option timestep="0.002" integrator="implicitfast" cone="elliptic" iterations="30"/>
<visual><global offwidth="640" offheight="480"/></visual>
<default><geom friction="0.6 0.01 0.001" solref="0.004 1"/></default>
<worldbody>
<light pos="0 0 0.6" dir="0 0 -1"/>
<geom name="board" type="box" size="0.16 0.1 0.005" pos="0 0 -0.005" rgba="0.35 0.25 0.2 1"/>
<camera name="third_arm" pos="0 -0.28 0.26" xyaxes="1 0 0 0 0.68 0.73"/>
{peg_geoms}
{"".join(rings)}
{"".join(arms)}
</worldbody>
<equality>{welds}</equality>
<actuator>{actuators}</actuator>
</mujoco>"""


def _home(arm_id: str) -> np.ndarray:
    return np.array([-0.12 if arm_id == "first_arm" else 0.12, -0.08, 0.07])


class PegWorld(World):
    """The peg board in MuJoCo with its primitives (one method per canonical action)."""

    task = "peg"

    def __init__(self, scn: dict[str, Any], wall_budget_s: float = 120.0) -> None:
        self.layout = layout(scn)
        super().__init__(scene_xml(self.layout), wall_budget_s)
        m = self.model
        for arm_id in ("first_arm", "second_arm"):
            body = m.body(arm_id).id
            self.arms[arm_id] = Arm(
                id=arm_id,
                body=body,
                mocap=int(m.body_mocapid[body]),
                actuators=(m.actuator(f"{arm_id}_finger1").id, m.actuator(f"{arm_id}_finger2").id),
                home=_home(arm_id),
                xlim=ARM_XLIM[arm_id],
            )
        self.ring_body = {c: m.body(f"ring_{c}").id for c in self.layout.rings}
        self.weld = {(a, c): m.equality(f"{a}-{c}").id for a in self.arms for c in self.layout.rings}
        self.current_ring: str | None = None
        for arm in self.arms.values():
            self.data.ctrl[list(arm.actuators)] = 0.0
        self.wait(0.3)  # let rings settle on the board

    # -- sensing ----------------------------------------------------------------------------------
    def ring_pos(self, colour: str) -> np.ndarray:
        return np.array(self.data.xpos[self.ring_body[colour]], dtype=float)

    def holder(self, colour: str) -> str | None:
        for arm_id in self.arms:
            if self.data.eq_active[self.weld[(arm_id, colour)]]:
                return arm_id
        return None

    def ring_at(self, colour: str) -> str:
        """The peg a ring rests around, or 'board' (or 'held')."""
        if self.holder(colour):
            return "held"
        p = self.ring_pos(colour)
        for pid, (x, y, _c) in self.layout.pegs.items():
            if math.hypot(p[0] - x, p[1] - y) < HOLE - PEG_R + 0.0008 and p[2] < PEG_H:
                return pid
        return "board"

    def target_peg(self, colour: str) -> str:
        for pid, (_x, _y, c) in self.layout.pegs.items():
            if c == colour:
                return pid
        raise SimError(f"the board has no {colour} peg for the {colour} ring")

    def ring_settled(self, colour: str) -> bool:
        b = self.ring_body[colour]
        v = np.zeros(6)
        mujoco.mj_objectVelocity(self.model, self.data, mujoco.mjtObj.mjOBJ_BODY, b, v, 0)
        return bool(np.linalg.norm(v[3:]) < 0.01)

    def rings_home(self) -> dict[str, bool]:
        return {c: self.ring_at(c) == self.target_peg(c) for c in self.layout.rings}

    def goal(self) -> bool:
        return all(self.rings_home().values())

    def sense(self) -> dict[str, Any]:
        return {
            "rings": {c: {"at": self.ring_at(c), "pos": self.ring_pos(c).round(4).tolist()} for c in self.layout.rings},
            "held": {c: self.holder(c) for c in self.layout.rings},
            "opening": {a: self.opening(arm) for a, arm in self.arms.items()},
            "goal": self.goal(),
        }

    def reach_of(self, colour: str) -> list[str]:
        p = self.ring_pos(colour)
        return [a for a, arm in self.arms.items() if arm.xlim[0] + 0.02 <= p[0] <= arm.xlim[1] - 0.02]

    def sensed_scenario(self, scn: dict[str, Any]) -> dict[str, Any]:
        """The scenario with a ``state`` read from the world: where each ring is now."""
        rings = []
        for r in scn.get("rings", []):
            c = str(r["color"])
            at = self.ring_at(c)
            rings.append({"color": c, "at": "board" if at == "held" else at, "reach": self.reach_of(c)})
        return {**scn, "state": {"rings": rings}}

    # -- helpers ----------------------------------------------------------------------------------
    def _ring_arg(self, args: tuple[str, ...]) -> str:
        for a in args:
            for c in self.layout.rings:
                if a in (c, f"ring_{c}", f"{c}_ring"):
                    return c
        if self.current_ring is None:
            raise SimError("the step names no ring and none has been identified")
        return self.current_ring

    def _peg_arg(self, args: tuple[str, ...], colour: str) -> str:
        for a in args:
            if a in self.layout.pegs:
                return a
            if a.startswith("peg_") and a[4:] in self.layout.pegs:
                return a[4:]
        return self.target_peg(colour)

    def _grasp_point(self, arm_id: str, colour: str) -> np.ndarray:
        p = self.ring_pos(colour)
        a = GRASP_ANGLE[arm_id]
        return p + np.array([RING_R * math.cos(a), RING_R * math.sin(a), 0.0])

    def _holding(self, arm_id: str | None, colour: str) -> Arm:
        holder = self.holder(colour)
        if holder is None:
            raise SimError(f"the {colour} ring is not held by any arm")
        if arm_id is not None and arm_id != holder and arm_id in self.arms:
            # "the arm that holds the ring" resolved to the other arm: the holder does it.
            return self.arms[holder]
        return self.arms[holder]

    def _agent(self, agent: str | None, colour: str) -> Arm:
        if agent in self.arms:
            return self.arms[str(agent)]
        holder = self.holder(colour)
        if holder is not None:
            return self.arms[holder]
        reach = self.reach_of(colour)
        if not reach:
            raise SimError(f"no arm can reach the {colour} ring")
        return self.arms[reach[0]]

    # -- primitives -------------------------------------------------------------------------------
    def do_identify(self, agent: str | None, args: tuple[str, ...]) -> str:
        colour = None
        for a in args:
            for c in self.layout.rings:
                if a in (c, f"ring_{c}", f"{c}_ring"):
                    colour = c
        if colour is None:
            misplaced = [c for c, ok in self.rings_home().items() if not ok]
            colour = misplaced[0] if misplaced else next(iter(self.layout.rings))
        self.current_ring = colour
        self.wait(0.1)  # the camera looks
        return f"{colour} ring at {self.ring_at(colour)}, target peg {self.target_peg(colour)}"

    def do_reach(self, agent: str | None, args: tuple[str, ...]) -> str:
        colour = self._ring_arg(args)
        if self.holder(colour) is not None:  # a held ring is carried to its peg
            arm = self._holding(agent, colour)
            peg = self._peg_arg(args, colour)
            px, py, _ = self.layout.pegs[peg]
            offset = self.hand_pos(arm) - self.ring_pos(colour)
            above = np.array([px, py, CARRY_Z]) + offset
            self.move_hand(arm, np.array([*self.hand_pos(arm)[:2], above[2]]), what=f"the {colour} ring")
            self.move_hand(arm, above, what=f"peg {peg}")
            return f"{arm.id} holds the {colour} ring above peg {peg}"
        arm = self._agent(agent, colour)
        self.set_fingers(arm, True, 0.15)
        g = self._grasp_point(arm.id, colour)
        above = g + np.array([0, 0, 0.03])
        self.move_hand(arm, np.array([*self.hand_pos(arm)[:2], max(self.hand_pos(arm)[2], above[2])]), what="lift")
        self.move_hand(arm, above, what=f"the {colour} ring")
        self.move_hand(arm, g + np.array([0, 0, 0.0005]), speed=0.05, what=f"the {colour} ring")
        return f"{arm.id} at the {colour} ring"

    def do_grasp(self, agent: str | None, args: tuple[str, ...]) -> str:
        colour = self._ring_arg(args)
        arm = self._agent(agent, colour)
        self.set_fingers(arm, False, 0.2)
        g = self._grasp_point(arm.id, colour)
        gap = float(np.linalg.norm(self.hand_pos(arm) - g))
        if gap > 0.003:
            raise SimError(f"{arm.id} closed its gripper {gap * 1000:.0f} mm away from the {colour} ring: grasp missed")
        self.activate_weld(self.weld[(arm.id, colour)], arm)
        self.wait(0.05)
        return f"{arm.id} holds the {colour} ring"

    def do_extract(self, agent: str | None, args: tuple[str, ...]) -> str:
        colour = self._ring_arg(args)
        arm = self._holding(agent, colour)
        p = self.hand_pos(arm)
        offset = p - self.ring_pos(colour)
        self.move_hand(arm, np.array([p[0], p[1], CARRY_Z + offset[2]]), speed=0.06, what="extraction")
        return f"{arm.id} lifted the {colour} ring off {self.ring_at(colour)}"

    def do_lift(self, agent: str | None, args: tuple[str, ...]) -> str:
        return self.do_extract(agent, args)

    def do_transfer(self, agent: str | None, args: tuple[str, ...]) -> str:
        """Hand the ring over to the other arm in the middle of the board, where both reach."""
        colour = self._ring_arg(args)
        giver = self._holding(agent, colour)
        taker = self.arms["second_arm" if giver.id == "first_arm" else "first_arm"]
        ring = self.ring_pos(colour)
        offset = self.hand_pos(giver) - ring
        handover = np.array([0.0, ring[1], CARRY_Z])
        self.move_hand(giver, np.array([*self.hand_pos(giver)[:2], CARRY_Z + offset[2]]), what="transfer")
        self.move_hand(giver, handover + offset, what="the handover point")
        self.set_fingers(taker, True, 0.1)
        g = self._grasp_point(taker.id, colour)
        self.move_hand(taker, g + np.array([0, 0, 0.02]), what="the handover point")
        self.move_hand(taker, g, speed=0.05, what="the handover point")
        self.set_fingers(taker, False, 0.2)
        gap = float(np.linalg.norm(self.hand_pos(taker) - self._grasp_point(taker.id, colour)))
        if gap > 0.003:
            raise SimError(f"{taker.id} missed the {colour} ring at the handover ({gap * 1000:.0f} mm)")
        self.activate_weld(self.weld[(taker.id, colour)], taker)
        self.release_welds(giver)
        self.set_fingers(giver, True, 0.15)
        self.move_hand(giver, self.hand_pos(giver) + np.array([0, 0, 0.02]), what="retreat")
        self.move_hand(giver, giver.home, what="home")
        return f"{giver.id} handed the {colour} ring to {taker.id}"

    def do_place(self, agent: str | None, args: tuple[str, ...]) -> str:
        colour = self._ring_arg(args)
        arm = self._holding(agent, colour)
        peg = self._peg_arg(args, colour)
        px, py, _ = self.layout.pegs[peg]
        offset = self.hand_pos(arm) - self.ring_pos(colour)
        ring = self.ring_pos(colour)
        if math.hypot(ring[0] - px, ring[1] - py) > 0.002:
            self.do_reach(arm.id, (colour, peg))
        self.move_hand(arm, np.array([px, py, PLACE_Z]) + offset, speed=0.04, what=f"peg {peg}")
        return f"{arm.id} placed the {colour} ring on peg {peg}"

    def do_open(self, agent: str | None, args: tuple[str, ...]) -> str:
        if agent not in self.arms:
            held = [self.holder(c) for c in self.layout.rings if self.holder(c)]
            agent = held[0] if held else None
        if agent is None:
            return "no gripper to open"
        arm = self.arms[str(agent)]
        dropped = [c for c in self.layout.rings if self.holder(c) == arm.id]
        self.release_welds(arm)
        self.set_fingers(arm, True, 0.2)
        self.wait(0.4)  # the ring falls down the peg and settles
        return f"{arm.id} opened" + (f", let go of the {', '.join(dropped)} ring" if dropped else "")

    def do_release(self, agent: str | None, args: tuple[str, ...]) -> str:
        return self.do_open(agent, args)

    def do_move(self, agent: str | None, args: tuple[str, ...]) -> str:
        arm = self.arm(agent if agent in self.arms else "first_arm")
        p = self.hand_pos(arm)
        self.move_hand(arm, np.array([p[0], p[1], max(p[2], CARRY_Z)]), what="retreat")
        self.move_hand(arm, arm.home, what="home")
        return f"{arm.id} at home"

    def do_close(self, agent: str | None, args: tuple[str, ...]) -> str:
        arm = self.arm(agent)
        self.set_fingers(arm, False)
        return f"{arm.id} closed"

    def do_repeat(self, agent: str | None, args: tuple[str, ...]) -> str:
        return "repeat"

    def scalars(self) -> dict[str, float]:
        out = {f"opening/{a}": self.opening(arm) for a, arm in self.arms.items()}
        out["rings_on_peg"] = float(sum(self.rings_home().values()))
        return out
