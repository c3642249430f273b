"""The tissue-retraction scene built from a scenario, its motion primitives and what it senses.

The flap is a MuJoCo ``flexcomp`` 2D grid lying on the anatomy, pinned at the vertices nearest the
attachment points (APs), over a region of interest (ROI) drawn on the anatomy; weak horizontal
springs tie each vertex to its bed, so a released flap slides back instead of staying folded. A grasp switches on
a ``connect`` equality between the hand and the flex vertex nearest the chosen grid point. ROI
exposure is the fraction of ROI sample points the camera sees: rays from the camera
(``mj_rayFlex`` for the flap, ``mj_ray`` for the rigid grippers), no renderer needed.
"""

from __future__ import annotations

import math
import re
from typing import Any

import mujoco
import numpy as np

from sim.primitives import PRIMITIVES
from sim.world import Arm, SimError, World, finger_actuators_xml, finger_xml

FLAP = 0.1  # flap side (m); flap coordinates (u, v) in [0,1]^2 map onto [-FLAP/2, FLAP/2]^2
VERTS = 11  # flex vertices per side
FLAP_Z = 0.002
MAX_HEIGHT = 0.06  # "the maximum height" (m) of the grasped point above the anatomy
LEVELS = 3  # lift steps to the maximum height (the planner's lift levels)
MAX_FORCE = 1.0  # "the maximum force" (N) on the grasp
SUCCESS = 0.7  # ROI exposure that counts as success (as in the original)
VISIBLE = 0.95  # exposure at which the camera reports the ROI visible (the goal; the stop of the move)
# A lift goes on until the whole ROI is in view (or the maximum height or force), not merely until
# the camera would call it visible: it stops at a clear view, and only a flap that is still below
# VISIBLE afterwards counts as "still not visible" for the text's otherwise-branch.
FULL_VIEW = 1.0
CAMERA = np.array([0.0, 0.0, 0.3])  # the overhead view (and the recorded camera image)
# The camera arm aims the endoscope: besides the overhead view it can look from low around the
# ROI (radius, height in m, 8 azimuths), under a raised flap. Exposure is that of its best view.
VIEW_RADIUS, VIEW_HEIGHT, VIEW_AZIMUTHS = 0.2, 0.05, 8
LIFT_SPEED = 0.02
BED_STIFFNESS = 0.5  # N/m per flap vertex and horizontal axis (see TissueWorld._bed_springs)
HAND_GROUP = 1


def to_world(u: float, v: float, z: float = 0.0) -> np.ndarray:
    return np.array([-FLAP / 2 + FLAP * u, -FLAP / 2 + FLAP * v, z])


def vertex_id(ix: int, iy: int) -> int:
    return ix * VERTS + iy  # flexcomp grid order: y runs fastest


def nearest_vertex(u: float, v: float) -> tuple[int, int]:
    return (
        min(VERTS - 1, max(0, int(round(u * (VERTS - 1))))),
        min(VERTS - 1, max(0, int(round(v * (VERTS - 1))))),
    )


def roi_samples(roi: dict[str, Any], per_axis: int = 9) -> np.ndarray:
    cx, cy, r = float(roi["x"]), float(roi["y"]), float(roi["r"])
    pts = [
        to_world(cx + a, cy + b, 0.0)
        for a in np.linspace(-r, r, per_axis)
        for b in np.linspace(-r, r, per_axis)
        if a * a + b * b <= r * r + 1e-12
    ]
    return np.array(pts)


class TissueWorld(World):
    """The flap over the anatomy in MuJoCo, with retraction primitives and ray-cast exposure."""

    task = "tissue"

    def __init__(self, scn: dict[str, Any], wall_budget_s: float = 120.0) -> None:
        self.scn = scn
        try:
            self.n = int(scn["n"])
            aps = [(float(a[0]), float(a[1])) for a in scn["aps"]]
            self.roi = dict(scn["roi"])
            float(self.roi["x"]), float(self.roi["y"]), float(self.roi["r"])
        except (KeyError, TypeError, ValueError, IndexError) as exc:
            raise SimError(f"the tissue scenario lacks a valid {exc} (needs n, aps, roi)") from None
        if self.n < 1:
            raise SimError("the tissue scenario needs n >= 1")
        self.reach = {a: {(int(c[0]), int(c[1])) for c in cells} for a, cells in dict(scn.get("reach", {})).items()}
        self.pins = sorted({vertex_id(*nearest_vertex(u, v)) for u, v in aps})
        self.samples = roi_samples(self.roi, 7)
        self.views = self._views()
        self.best_view = 0
        if len(self.samples) == 0:
            raise SimError("the ROI has no area")
        self.point_vertex: dict[tuple[int, int], int] = {}
        for i in range(self.n):
            for j in range(self.n):
                self.point_vertex[(i, j)] = self._grasp_vertex(i, j)
        super().__init__(self._xml(), wall_budget_s)
        self.max_penetration = 0.012  # flex vertices landing on the anatomy dip deeper than rigid contacts
        m = self.model
        self.flex_id = 0
        self.vertex_body = {vid: m.body(f"flap_{vid}").id for vid in set(self.point_vertex.values())}
        for arm_id, home in self._homes().items():
            body = m.body(arm_id).id
            self.arms[arm_id] = Arm(
                id=arm_id,
                body=body,
                mocap=int(m.body_mocapid[body]),
                actuators=(m.actuator(f"{arm_id}_finger1").id, m.actuator(f"{arm_id}_finger2").id),
                home=home,
                xlim=(-0.2, 0.2),
            )
        self.connect = {(a, vid): m.equality(f"{a}-v{vid}").id for a in self.arms for vid in self.vertex_body}
        self.current: tuple[int, int] | None = None
        self.tried: list[tuple[int, int]] = [tuple(c) for c in scn.get("state", {}).get("tried", [])]  # type: ignore[misc]
        self.held: tuple[str, tuple[int, int]] | None = None
        self.level = 0  # lift levels done on the current grasp
        self.moved = False  # moved toward the centre on the current grasp
        self._grasp_z = FLAP_Z
        self.last_stop = ""
        self._exposure_cache = (-1.0, 0.0)
        self._visible_cache: dict[tuple[float, float], bool] = {}
        self._view_rays = self._rays()
        self._ray_groups = np.zeros(6, np.uint8)
        self._ray_groups[HAND_GROUP] = 1
        self._ray_vid = np.zeros(1, np.int32)
        self._ray_gid = np.zeros(1, np.int32)
        self.wait(0.3)  # the flap settles on the anatomy
        self._bed_springs()

    # -- building ---------------------------------------------------------------------------------
    def _bed_springs(self) -> None:
        """Tie every flap vertex to where it settled on its bed with a weak horizontal spring: the
        connective tissue under the flap. Without it a released flap stays where it was dragged
        (folded, shifted) and every later grasp starts from that crumpled state; with it a released
        flap slides back. Vertical motion is left to gravity and the grasp, so lifting is unchanged
        but for the small pull of the springs on the tissue drawn in under the tent."""
        m, d = self.model, self.data
        for j in range(m.njnt):
            if m.jnt_type[j] != mujoco.mjtJoint.mjJNT_SLIDE or abs(float(m.jnt_axis[j][2])) > 0.5:
                continue
            if not m.body(int(m.jnt_bodyid[j])).name.startswith("flap_"):
                continue
            m.jnt_stiffness[j] = BED_STIFFNESS
            m.qpos_spring[m.jnt_qposadr[j]] = d.qpos[m.jnt_qposadr[j]]

    def _grasp_vertex(self, i: int, j: int) -> int:
        u, v = (i + 0.5) / self.n, (j + 0.5) / self.n
        ix, iy = nearest_vertex(u, v)
        if vertex_id(ix, iy) not in self.pins:
            return vertex_id(ix, iy)
        free = [
            (math.hypot(x / (VERTS - 1) - u, y / (VERTS - 1) - v), vertex_id(x, y))
            for x in range(VERTS)
            for y in range(VERTS)
            if vertex_id(x, y) not in self.pins
        ]
        if not free:
            raise SimError("every vertex of the flap is pinned")
        return min(free)[1]

    @staticmethod
    def _homes() -> dict[str, np.ndarray]:
        return {"first_arm": np.array([-0.08, -0.07, 0.06]), "second_arm": np.array([0.08, -0.07, 0.06])}

    def _xml(self) -> str:
        sp = FLAP / (VERTS - 1)
        roi_c = to_world(float(self.roi["x"]), float(self.roi["y"]))
        arms = []
        for arm_id, home in self._homes().items():
            rgba = "0.8 0.8 0.9 1" if arm_id == "first_arm" else "0.9 0.8 0.8 1"
            arms.append(
                f'<body name="{arm_id}" mocap="true" pos="{home[0]} {home[1]} {home[2]}">'
                f'<geom type="cylinder" size="0.003 0.01" pos="0 0 0.012" rgba="{rgba}" group="{HAND_GROUP}" '
                f'contype="0" conaffinity="0"/>' + finger_xml(arm_id, rgba) + "</body>"
            )
        vids = sorted(set(self.point_vertex.values()))
        eqs = "".join(
            f'<connect name="{a}-v{vid}" body1="{a}" body2="flap_{vid}" anchor="0 0 0" active="false" solref="0.005 1"/>'
            for a in ("first_arm", "second_arm")
            for vid in vids
        )
        acts = finger_actuators_xml("first_arm") + finger_actuators_xml("second_arm")
        return f"""<mujoco model="tissue_retraction">
<option timestep="0.005" integrator="implicitfast" cone="elliptic" solver="CG" iterations="20" ls_iterations="10"/>
<visual><global offwidth="640" offheight="480"/></visual>
<worldbody>
<light pos="0 0 0.6" dir="0 0 -1"/>
<geom name="anatomy" type="plane" size="0.1 0.1 0.005" rgba="0.75 0.45 0.4 1" condim="3"/>
<geom name="roi" type="cylinder" size="{float(self.roi["r"]) * FLAP} 0.0002" pos="{roi_c[0]} {roi_c[1]} 0.0002"
      rgba="0.2 0.8 0.3 1" contype="0" conaffinity="0" group="2"/>
<camera name="third_arm" pos="{CAMERA[0]} {CAMERA[1]} {CAMERA[2]}" xyaxes="1 0 0 0 1 0" fovy="30"/>
<flexcomp name="flap" type="grid" count="{VERTS} {VERTS} 1" spacing="{sp} {sp} {sp}" pos="0 0 {FLAP_Z}"
          radius="0.001" dim="2" mass="0.02" rgba="0.95 0.85 0.5 1">
  <edge equality="true" damping="0.01"/>
  <contact selfcollide="none" condim="3"/>
  <pin id="{" ".join(str(p) for p in self.pins)}"/>
</flexcomp>
{"".join(arms)}
</worldbody>
<equality>{eqs}</equality>
<actuator>{acts}</actuator>
</mujoco>"""

    # -- sensing ----------------------------------------------------------------------------------
    def _views(self) -> list[np.ndarray]:
        c = to_world(float(self.roi["x"]), float(self.roi["y"]))
        views = [CAMERA.copy()]
        for k in range(VIEW_AZIMUTHS):
            a = 2 * math.pi * k / VIEW_AZIMUTHS
            views.append(c + np.array([VIEW_RADIUS * math.cos(a), VIEW_RADIUS * math.sin(a), VIEW_HEIGHT]))
        return views

    def _rays(self) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
        """Per view: the camera position, unit directions to every ROI sample and their distances."""
        out = []
        for cam in self.views:
            vec = self.samples - cam
            dist = np.linalg.norm(vec, axis=1)
            out.append((np.array(cam, dtype=float), vec / dist[:, None], dist - 5e-4))
        return out

    def _view_seen(self, view: int, need: int = 0) -> int:
        """ROI samples with a clear line of sight from view ``view`` (flap and grippers). With ``need``,
        gives up (returning a lower bound) as soon as ``need`` can no longer be reached."""
        m, d = self.model, self.data
        cam, dirs, dist = self._view_rays[view]
        groups, vid, gid = self._ray_groups, self._ray_vid, self._ray_gid
        seen, total = 0, len(dirs)
        for k in range(total):
            if seen + (total - k) < need:
                break
            vec = dirs[k]
            hit = mujoco.mj_rayFlex(m, d, 0, False, False, True, False, self.flex_id, cam, vec, vid)
            if 0 <= hit < dist[k]:
                continue
            hit = mujoco.mj_ray(m, d, cam, vec, groups, True, -1, gid)
            if 0 <= hit < dist[k]:
                continue
            seen += 1
        return seen

    def _view_order(self) -> list[int]:
        return [self.best_view] + [k for k in range(len(self.views)) if k != self.best_view]

    def exposure(self) -> float:
        """ROI exposure from the camera's best view (ray casts, no renderer)."""
        if self._exposure_cache[0] == self.data.time:
            return self._exposure_cache[1]
        total = len(self.samples)
        best, best_view = -1, self.best_view
        for k in self._view_order():
            seen = self._view_seen(k, best + 1)
            if seen > best:
                best, best_view = seen, k
            if best >= total:
                break
        self.best_view = best_view
        self._exposure_cache = (self.data.time, best / total)
        return best / total

    def visible(self, threshold: float | None = None) -> bool:
        """Whether some view sees at least ``threshold`` (default ``VISIBLE``) of the ROI. Cheaper than
        :meth:`exposure` while the ROI is hidden: a view is dropped at its first few hidden samples."""
        level = VISIBLE if threshold is None else threshold
        if self._exposure_cache[0] == self.data.time:
            return self._exposure_cache[1] >= level - 1e-9
        key = (self.data.time, level)
        if key in self._visible_cache:
            return self._visible_cache[key]
        need = math.ceil(level * len(self.samples) - 1e-9)
        out = False
        for k in self._view_order():
            if self._view_seen(k, need) >= need:
                self.best_view, out = k, True
                break
        if len(self._visible_cache) > 8:
            self._visible_cache.clear()
        self._visible_cache[key] = out
        return out

    def goal(self) -> bool:
        return self.visible()

    def success(self) -> bool:
        return self.exposure() >= SUCCESS

    def height(self) -> float:
        if self.held is None:
            return 0.0
        return float(self.data.xpos[self.vertex_body[self.point_vertex[self.held[1]]]][2] - FLAP_Z)

    def force(self) -> float:
        if self.held is None:
            return 0.0
        arm_id, point = self.held
        return self.weld_force(self.connect[(arm_id, self.point_vertex[point])])

    def sense(self) -> dict[str, Any]:
        return {
            "exposure": self.exposure(),
            "visible": self.visible(),
            "height": self.height(),
            "force": self.force(),
            "held": None if self.held is None else {"arm": self.held[0], "point": list(self.held[1])},
            "tried": [list(t) for t in self.tried],
            "goal": self.goal(),
        }

    def sensed_scenario(self, scn: dict[str, Any]) -> dict[str, Any]:
        state: dict[str, Any] = {"tried": [list(t) for t in self.tried], "visible": self.visible()}
        if self.held is not None:
            arm_id, point = self.held
            state["grasp"] = {"arm": arm_id, "point": list(point), "height": self.level, "moved": self.moved}
        return {**scn, "state": state}

    def scalars(self) -> dict[str, float]:
        out = {f"opening/{a}": self.opening(arm) for a, arm in self.arms.items()}
        out["lift_height"] = self.height()
        out["force"] = self.force()
        out["exposure"] = self.exposure()
        out["camera_view"] = float(self.best_view)
        return out

    # -- helpers ----------------------------------------------------------------------------------
    def _point_arg(self, args: tuple[str, ...]) -> tuple[int, int]:
        nums: list[int] = []
        for a in args:
            nums += [int(x) for x in re.findall(r"\d+", str(a))]
        if len(nums) >= 2:
            p = (nums[-2], nums[-1])
            if p not in self.point_vertex:
                raise SimError(f"grasp point {p} is outside the {self.n}x{self.n} grid")
            return p
        if self.current is None:
            raise SimError("the step names no grasp point and none has been selected")
        return self.current

    def _arm(self, agent: str | None) -> Arm:
        if agent in self.arms:
            return self.arms[str(agent)]
        if self.held is not None:
            return self.arms[self.held[0]]
        if self.current is not None:
            for a in self.arms:
                if self.current in self.reach.get(a, set()):
                    return self.arms[a]
        raise SimError(f"cannot tell which gripper should act (agent {agent!r})")

    def _grip_pos(self, point: tuple[int, int]) -> np.ndarray:
        return np.array(self.data.xpos[self.vertex_body[self.point_vertex[point]]], dtype=float)

    # -- primitives -------------------------------------------------------------------------------
    def do_select(self, agent: str | None, args: tuple[str, ...]) -> str:
        self.current = self._point_arg(args)
        self.wait(0.1)  # the camera looks
        return f"point {list(self.current)} selected"

    do_identify = do_select

    def do_locate(self, agent: str | None, args: tuple[str, ...]) -> str:
        self.wait(0.1)  # the camera looks for the region of interest
        return "region of interest " + ("in view" if self.visible() else "located under the flap")

    def do_reach(self, agent: str | None, args: tuple[str, ...]) -> str:
        point = self._point_arg(args)
        arm = self._arm(agent)
        if self.reach and point not in self.reach.get(arm.id, set()):
            raise SimError(f"grasp point {list(point)} is out of reach of {arm.id}")
        self.current = point
        self.set_fingers(arm, True, 0.1)
        g = self._grip_pos(point)
        self.move_hand(arm, g + np.array([0, 0, 0.02]), speed=0.15, what=f"point {list(point)}")
        self.move_hand(arm, g, speed=0.05, what=f"point {list(point)}")
        for _ in range(3):  # the camera tracks the point while the flap still settles
            g = self._grip_pos(point)
            if np.linalg.norm(self.hand_pos(arm) - g) < 0.001:
                break
            self.move_hand(arm, g, speed=0.05, what=f"point {list(point)}", min_time=0.05)
        return f"{arm.id} at point {list(point)}"

    def do_grasp(self, agent: str | None, args: tuple[str, ...]) -> str:
        arm = self._arm(agent)
        point = self.current if self.current is not None else self._point_arg(args)
        self.set_fingers(arm, False, 0.15)
        gap = float(np.linalg.norm(self.hand_pos(arm) - self._grip_pos(point)))
        if gap > 0.003:
            raise SimError(f"{arm.id} closed {gap * 1000:.0f} mm away from point {list(point)}: grasp missed")
        self.activate_weld(self.connect[(arm.id, self.point_vertex[point])], arm)
        self.held = (arm.id, point)
        self.level, self.moved = 0, False
        self._grasp_z = float(self.hand_pos(arm)[2])
        self.wait(0.05)
        return f"{arm.id} holds the tissue at point {list(point)}"

    def _stop_lift(self) -> bool:
        if self.visible(FULL_VIEW):
            self.last_stop = "visible(roi)"
        elif self.height() >= MAX_HEIGHT - 0.002:
            self.last_stop = "reached(max_height)"
        elif self.force() >= MAX_FORCE:
            self.last_stop = "reached(max_force)"
        else:
            return False
        return True

    def do_lift(self, agent: str | None, args: tuple[str, ...]) -> str:
        """One lift level straight up, stopping early at the maximum force or a visible ROI."""
        if self.held is None:
            raise SimError("lift: the gripper holds no tissue")
        arm = self.arms[self.held[0]]
        self.last_stop = ""
        if self.level < LEVELS and not self._stop_lift():
            self.level += 1
            rise = MAX_HEIGHT / LEVELS
            p = self.hand_pos(arm)
            target = np.array([p[0], p[1], self._grasp_z + self.level * rise])
            self.move_hand(arm, target, speed=LIFT_SPEED, what="lift", stop=self._stop_lift)
            if not self.last_stop:
                self._stop_lift()
        return f"lifted to level {self.level} ({self.height() * 1000:.0f} mm), force {self.force():.2f} N" + (
            f", {self.last_stop}" if self.last_stop else ""
        )

    def continues(self, action: str) -> bool:
        if PRIMITIVES["tissue"].get(action) != "lift" or self.held is None:
            return False
        return self.level < LEVELS and not self._stop_lift()

    do_raise = do_lift
    do_retract = do_lift

    def do_move(self, agent: str | None, args: tuple[str, ...]) -> str:
        """Move the held tissue toward the centre of the flap, at its height."""
        if self.held is None:
            arm = self._arm(agent)
            self.move_hand(arm, arm.home, what="home")
            return f"{arm.id} at home"
        arm = self.arms[self.held[0]]
        p = self.hand_pos(arm)
        target = to_world(0.5, 0.5, p[2])
        self.moved = True
        if float(np.linalg.norm(target[:2] - p[:2])) < 0.005:
            return "already over the centre of the flap"

        def stop() -> bool:
            if self.visible():
                self.last_stop = "visible(roi)"
                return True
            if self.force() >= MAX_FORCE:
                self.last_stop = "reached(max_force)"
                return True
            return False

        self.last_stop = ""
        self.moved = True
        self.move_hand(arm, target, speed=LIFT_SPEED, what="the flap centre", stop=stop)
        return f"moved toward the centre, exposure {self.exposure():.0%}" + (
            f", until {self.last_stop}" if self.last_stop else ""
        )

    def do_release(self, agent: str | None, args: tuple[str, ...]) -> str:
        if self.held is None:
            return "nothing held"
        arm = self.arms[self.held[0]]
        point = self.held[1]
        self.release_welds(arm)
        self.held = None
        self.level, self.moved = 0, False
        if point not in self.tried:
            self.tried.append(point)
        self.set_fingers(arm, True, 0.1)
        self.move_hand(arm, self.hand_pos(arm) + np.array([0, 0, 0.02]), what="retreat")
        self.move_hand(arm, arm.home, speed=0.2, what="home")
        self.wait(0.5)  # the flap falls back
        return f"{arm.id} let go of point {list(point)}"

    do_open = do_release

    def do_repeat(self, agent: str | None, args: tuple[str, ...]) -> str:
        return "repeat"
