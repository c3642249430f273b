"""What both task scenes share: stepping MuJoCo under guards, and mocap grippers that move over time.

An arm here is a mocap-driven gripper (a kinematic hand with two slide fingers on position
actuators), not a full dVRK chain. Motions are interpolated targets stepped through the physics:
nothing is ever teleported. Every step checks for NaN, deep penetration and the wall-clock budget,
so that a bad scene or plan stops with a reason instead of hanging.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import mujoco
import numpy as np

# Fingers: slide joint range [0, FINGER_OPEN] per finger; "opening" is the gap between them.
FINGER_OPEN = 0.006
MAX_PENETRATION = 0.004  # metres; deeper than this and the contact solver has lost the plot
WAIT_S = 0.5  # seconds of simulated time a plan's wait step lasts (the text gives no duration)


def _quiet_warning(message: str) -> None:
    """MuJoCo's own warnings go nowhere: the guards in :meth:`World.check` turn them into reasons."""


class SimError(Exception):
    """The run cannot go on; ``str(err)`` is the one-line reason shown to the user."""


@dataclass
class Arm:
    """A mocap gripper: its mocap index, finger actuators, workspace and home pose."""

    id: str
    body: int
    mocap: int
    actuators: tuple[int, int]
    home: np.ndarray
    xlim: tuple[float, float]  # workspace along x (the arms face each other across the board)
    zlim: tuple[float, float] = (-0.01, 0.2)  # a flex vertex may sit a hair below the anatomy
    welded: set[int] = field(default_factory=set)  # active equality ids this hand holds


def finger_xml(prefix: str, rgba: str) -> str:
    """Two slide fingers under a hand body; purely visual, so they never fight the grasp weld."""
    parts = []
    for k, sign in ((1, 1), (2, -1)):
        parts.append(
            f'<body name="{prefix}_finger{k}" pos="0 0 -0.006">'
            f'<joint name="{prefix}_finger{k}" type="slide" axis="{sign} 0 0" range="0 {FINGER_OPEN}" damping="0.02"/>'
            f'<geom type="box" size="0.0008 0.002 0.005" pos="{sign * 0.0012} 0 0" rgba="{rgba}" '
            f'contype="0" conaffinity="0" mass="0.001"/></body>'
        )
    return "".join(parts)


def finger_actuators_xml(prefix: str) -> str:
    return "".join(
        f'<position name="{prefix}_finger{k}" joint="{prefix}_finger{k}" kp="2" ctrlrange="0 {FINGER_OPEN}"/>'
        for k in (1, 2)
    )


def min_jerk(s: float) -> float:
    s = min(max(s, 0.0), 1.0)
    return float(10 * s**3 - 15 * s**4 + 6 * s**5)


class World:
    """A compiled MuJoCo model and its data, stepped with guards and watched by observers."""

    def __init__(self, xml: str, wall_budget_s: float = 120.0) -> None:
        mujoco.set_mju_user_warning(_quiet_warning)
        try:
            self.model = mujoco.MjModel.from_xml_string(xml)
        except ValueError as exc:  # mujoco raises ValueError for compile errors
            raise SimError(f"the scene does not compile: {str(exc).splitlines()[0]}") from None
        self.data = mujoco.MjData(self.model)
        self.arms: dict[str, Arm] = {}
        self.wall_budget_s = wall_budget_s
        self._wall0 = time.perf_counter()
        self.max_penetration = MAX_PENETRATION
        self.observers: list[Callable[[World], None]] = []
        self.observe_every = 0.04  # seconds of sim time between observer calls (25 Hz)
        self._next_observe = 0.0
        self._last_time = 0.0
        mujoco.mj_forward(self.model, self.data)

    # -- what each task world provides -------------------------------------------------------------
    def goal(self) -> bool:
        """The task's goal as the sensors read it (all rings on their pegs; the ROI visible)."""
        raise NotImplementedError

    def success(self) -> bool:
        return self.goal()

    def sense(self) -> dict[str, Any]:
        raise NotImplementedError

    def sensed_scenario(self, scn: dict[str, Any]) -> dict[str, Any]:
        raise NotImplementedError

    def scalars(self) -> dict[str, float]:
        return {}

    def continues(self, action: str) -> bool:
        """Whether an until-action must go on because its stop condition is not sensed yet."""
        return False

    # -- stepping ---------------------------------------------------------------------------------
    @property
    def time(self) -> float:
        return float(self.data.time)

    @property
    def dt(self) -> float:
        return float(self.model.opt.timestep)

    def reset_clock(self) -> None:
        self._wall0 = time.perf_counter()

    def step(self, n: int = 1) -> None:
        m, d = self.model, self.data
        for _ in range(n):
            mujoco.mj_step(m, d)
            if d.time >= self._next_observe or d.time < self._last_time:
                self._next_observe = d.time + self.observe_every
                self._last_time = float(d.time)
                self.check()
                for obs in self.observers:
                    obs(self)

    def check(self) -> None:
        d = self.data
        for kind in (
            mujoco.mjtWarning.mjWARN_BADQPOS,
            mujoco.mjtWarning.mjWARN_BADQVEL,
            mujoco.mjtWarning.mjWARN_BADQACC,
        ):
            if d.warning[kind].number > 0:  # MuJoCo resets the state on NaN/Inf and counts it here
                raise SimError(
                    f"the simulation became unstable (NaN or huge values in the state near t={self._last_time:.2f} s)"
                )
        if not (np.isfinite(d.qpos).all() and np.isfinite(d.qvel).all()):
            raise SimError(f"the simulation became unstable (NaN in the state at t={d.time:.2f} s)")
        if d.ncon:
            depth = -float(d.contact.dist[: d.ncon].min())
            if depth > self.max_penetration:
                raise SimError(
                    f"the simulation became unstable (penetration of {depth * 1000:.1f} mm at t={d.time:.2f} s)"
                )
        if time.perf_counter() - self._wall0 > self.wall_budget_s:
            raise SimError(f"the run exceeded its wall-clock budget of {self.wall_budget_s:.0f} s")

    def wait(self, seconds: float) -> None:
        self.step(max(1, int(round(seconds / self.dt))))

    def do_wait(self, agent: str | None, args: tuple[str, ...]) -> str:
        """The plan's wait: the arm holds still (its hand and fingers keep their targets) for a moment."""
        self.wait(WAIT_S)
        return f"{agent or 'the robot'} waits {WAIT_S:.1f} s"

    # -- arms -------------------------------------------------------------------------------------
    def arm(self, arm_id: str | None) -> Arm:
        if arm_id is None or arm_id not in self.arms:
            raise SimError(f"no gripper arm called {arm_id!r} in this scene (arms: {', '.join(self.arms)})")
        return self.arms[arm_id]

    def hand_pos(self, arm: Arm) -> np.ndarray:
        return np.array(self.data.mocap_pos[arm.mocap], dtype=float)

    def reachable(self, arm: Arm, target: np.ndarray) -> bool:
        return bool(arm.xlim[0] - 1e-9 <= target[0] <= arm.xlim[1] + 1e-9 and arm.zlim[0] <= target[2] <= arm.zlim[1])

    def move_hand(
        self,
        arm: Arm,
        target: np.ndarray,
        speed: float = 0.12,
        what: str = "",
        stop: Callable[[], bool] | None = None,
        min_time: float = 0.1,
    ) -> bool:
        """Drive the hand to ``target`` along a min-jerk line; return False if ``stop`` fired first."""
        target = np.asarray(target, dtype=float)
        if not self.reachable(arm, target):
            raise SimError(
                f"{what or 'the target'} at ({target[0]:.3f}, {target[1]:.3f}, {target[2]:.3f}) is out of reach of {arm.id}"
            )
        start = self.hand_pos(arm)
        dist = float(np.linalg.norm(target - start))
        duration = max(min_time, dist / speed)
        steps = max(1, int(math.ceil(duration / self.dt)))
        check_every = max(1, int(round(0.04 / self.dt)))
        for k in range(1, steps + 1):
            s = min_jerk(k / steps)
            self.data.mocap_pos[arm.mocap] = start + s * (target - start)
            self.step()
            if stop is not None and k % check_every == 0 and stop():
                return False
        return True

    def opening(self, arm: Arm) -> float:
        j1, j2 = self.model.actuator_trnid[arm.actuators[0], 0], self.model.actuator_trnid[arm.actuators[1], 0]
        q = self.data.qpos
        return float(q[self.model.jnt_qposadr[j1]] + q[self.model.jnt_qposadr[j2]])

    def set_fingers(self, arm: Arm, open_: bool, seconds: float = 0.25) -> None:
        value = FINGER_OPEN if open_ else 0.0
        for a in arm.actuators:
            self.data.ctrl[a] = value
        self.wait(seconds)

    # -- grasp welds ------------------------------------------------------------------------------
    def activate_weld(self, eq: int, arm: Arm) -> None:
        """Switch a hand→object equality on, holding the object where it is now (no jump)."""
        m, d = self.model, self.data
        b1, b2 = int(m.eq_obj1id[eq]), int(m.eq_obj2id[eq])
        if m.eq_type[eq] == mujoco.mjtEq.mjEQ_WELD:
            qinv = np.zeros(4)
            mujoco.mju_negQuat(qinv, d.xquat[b1])
            rel = np.zeros(3)
            mujoco.mju_rotVecQuat(rel, d.xpos[b2] - d.xpos[b1], qinv)
            qrel = np.zeros(4)
            mujoco.mju_mulQuat(qrel, qinv, d.xquat[b2])
            m.eq_data[eq, 0:3] = 0.0
            m.eq_data[eq, 3:6] = rel
            m.eq_data[eq, 6:10] = qrel
        else:  # connect: anchor at the hand's origin, met by the body's origin
            m.eq_data[eq, 0:6] = 0.0
        d.eq_active[eq] = 1
        arm.welded.add(eq)

    def release_welds(self, arm: Arm) -> None:
        for eq in arm.welded:
            self.data.eq_active[eq] = 0
        arm.welded.clear()

    def weld_force(self, eq: int) -> float:
        """Magnitude of the constraint force an active equality carries (N): the force estimate."""
        d = self.data
        ne = int(d.ne)  # the equality rows, first in the constraint list
        rows = d.efc_id[:ne] == eq  # (comparing an array to a pybind enum is slow: not needed here)
        if not rows.any():
            return 0.0
        f = d.efc_force[:ne][rows]
        return float(np.linalg.norm(f[:3]))
