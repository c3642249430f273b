"""Scenario files: the initial (or sensed) state of a planning task, loaded and checked in one place.

A scenario is one JSON object. The planner, the validator, the generator and the simulation all
read it through :func:`load_scenario`, so an inconsistent file fails once, here, with one line.

Peg transfer::

    {"task": "peg", "name": "peg-007", "seed": 7,
     "pegs":  [{"id": "red", "color": "red", "reach": ["first_arm", "second_arm"]},
               {"id": "grey_1", "color": "grey", "reach": ["first_arm"]}, ...],
     "rings": [{"color": "red", "at": "grey_1", "reach": ["first_arm"]}, ...],
     "state": {...optional, see below...}}

- ``pegs``: the four coloured pegs (``id`` == ``color``) and any number of grey pegs
  (``color`` "grey", ids such as ``grey_1``). ``reach`` lists the gripper arms (``first_arm``,
  ``second_arm``) that can reach the peg; never empty.
- ``rings``: at most one ring per colour (red, green, blue, yellow). ``at`` is a peg id or
  ``"board"``; at most one ring per peg. ``reach``: the arms that can reach the ring where it lies
  (for a ring on a peg, normally the peg's reach). A ring's id in plans is ``ring_<color>``.
- ``state`` (optional; how the simulation re-plans from what it sensed): ``{"rings": [{"color",
  "at", "reach", "held_by"}], "arms": {"first_arm": {"at": "home" | ring id | peg id,
  "gripper": "open" | "closed"}}}``. ``rings`` replaces the initial rings (``at`` may also be
  ``"held"`` with ``held_by`` an arm; a held ring that is still on a peg keeps ``at`` = the peg and
  sets ``held_by``). ``arms`` defaults to both arms at home with open grippers.

Tissue retraction::

    {"task": "tissue", "name": "tissue-n5-003", "seed": 3, "n": 5,
     "aps":  [[x, y], ...],                     # attachment points, flap coordinates in [0,1]^2
     "roi":  {"x": 0.5, "y": 0.4, "r": 0.15},   # region of interest under the flap
     "reach": {"first_arm": [[i, j], ...], "second_arm": [[i, j], ...]},
     "state": {"tried": [[i, j], ...], "visible": false,
               "grasp": {"arm": "first_arm", "point": [i, j], "height": 0, "moved": false}}}

- Grasp point ``[i, j]`` (0 <= i, j < n) is the centre of grid cell i (along x) and j (along y):
  ``((i + 0.5) / n, (j + 0.5) / n)``. Every point must be reachable by at least one arm.
- ``state`` (optional): ``tried`` points are never selected again (the simulation adds a point
  here when lifting it did not expose the ROI); ``visible`` is the sensed ROI visibility (true:
  the goal already holds, the plan is empty); ``grasp`` (optional) says an arm holds the flap at a
  point, lifted ``height`` levels (0..3), moved toward the centre or not.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

COLOURS = ("red", "green", "blue", "yellow")
GRIPPER_ARMS = ("first_arm", "second_arm")
CAMERA_ARM = "third_arm"
MAX_HEIGHT = 3  # lift levels of the tissue model


class ScenarioError(Exception):
    """An invalid or inconsistent scenario; ``str(err)`` is the one-line message shown to the user."""


# ----------------------------------------------------------------------------------------- peg


@dataclass(frozen=True)
class Peg:
    id: str
    color: str  # one of COLOURS or "grey"
    reach: tuple[str, ...]


@dataclass(frozen=True)
class Ring:
    color: str
    at: str  # peg id, "board" or "held"
    reach: tuple[str, ...]
    held_by: str | None = None

    @property
    def id(self) -> str:
        return f"ring_{self.color}"


@dataclass(frozen=True)
class ArmState:
    at: str = "home"  # "home", a ring id or a peg id
    gripper: str = "open"  # "open" | "closed"


@dataclass(frozen=True)
class PegScenario:
    name: str
    seed: int | None
    pegs: tuple[Peg, ...]
    rings: tuple[Ring, ...]  # the initial rings
    state_rings: tuple[Ring, ...] | None = None  # sensed rings (re-planning), None at the start
    arms: tuple[tuple[str, ArmState], ...] = (("first_arm", ArmState()), ("second_arm", ArmState()))
    task: str = "peg"

    @property
    def current_rings(self) -> tuple[Ring, ...]:
        """The rings the planner starts from: the sensed ones if any, else the initial ones."""
        return self.state_rings if self.state_rings is not None else self.rings

    def peg(self, peg_id: str) -> Peg | None:
        return next((p for p in self.pegs if p.id == peg_id), None)

    def arm_state(self, arm: str) -> ArmState:
        return dict(self.arms).get(arm, ArmState())

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "task": "peg",
            "name": self.name,
            "seed": self.seed,
            "pegs": [{"id": p.id, "color": p.color, "reach": list(p.reach)} for p in self.pegs],
            "rings": [{"color": r.color, "at": r.at, "reach": list(r.reach)} for r in self.rings],
        }
        if self.state_rings is not None or any(a != ArmState() for _, a in self.arms):
            out["state"] = {
                "rings": [
                    {"color": r.color, "at": r.at, "reach": list(r.reach), "held_by": r.held_by}
                    for r in self.current_rings
                ],
                "arms": {k: {"at": a.at, "gripper": a.gripper} for k, a in self.arms},
            }
        return out


# -------------------------------------------------------------------------------------- tissue

Cell = tuple[int, int]


@dataclass(frozen=True)
class Roi:
    x: float
    y: float
    r: float


@dataclass(frozen=True)
class Grasp:
    arm: str
    point: Cell
    height: int = 0
    moved: bool = False


@dataclass(frozen=True)
class TissueScenario:
    name: str
    seed: int | None
    n: int
    aps: tuple[tuple[float, float], ...]
    roi: Roi
    reach: tuple[tuple[str, frozenset[Cell]], ...]  # (arm, cells), in GRIPPER_ARMS order
    tried: frozenset[Cell] = frozenset()
    visible: bool = False
    grasp: Grasp | None = None
    task: str = "tissue"

    def cells(self) -> list[Cell]:
        return [(i, j) for i in range(self.n) for j in range(self.n)]

    def centre(self, c: Cell) -> tuple[float, float]:
        return ((c[0] + 0.5) / self.n, (c[1] + 0.5) / self.n)

    def reaches(self, arm: str, c: Cell) -> bool:
        return c in dict(self.reach).get(arm, frozenset())

    def to_json(self) -> dict[str, Any]:
        state: dict[str, Any] = {"tried": [list(c) for c in sorted(self.tried)], "visible": self.visible}
        if self.grasp is not None:
            g = self.grasp
            state["grasp"] = {"arm": g.arm, "point": list(g.point), "height": g.height, "moved": g.moved}
        return {
            "task": "tissue",
            "name": self.name,
            "seed": self.seed,
            "n": self.n,
            "aps": [[round(x, 4), round(y, 4)] for x, y in self.aps],
            "roi": {"x": round(self.roi.x, 4), "y": round(self.roi.y, 4), "r": round(self.roi.r, 4)},
            "reach": {arm: [list(c) for c in sorted(cells)] for arm, cells in self.reach},
            "state": state,
        }


Scenario = PegScenario | TissueScenario


# ------------------------------------------------------------------------------------- loading


def load_scenario(source: str | Path | dict[str, Any], task: str | None = None) -> Scenario:
    """Read and check a scenario (a path to a JSON file, or the decoded object).

    ``task``, if given, must match the scenario's own ``task``. Raises :class:`ScenarioError`.
    """
    where = ""
    if isinstance(source, dict):
        data: Any = source
    else:
        p = Path(source)
        where = f"{p}: "
        if not p.exists():
            raise ScenarioError(f"{p}: no such scenario file")
        if p.is_dir():
            raise ScenarioError(f"{p}: is a directory, not a scenario file")
        try:
            data = json.loads(p.read_text(encoding="utf-8"))
        except UnicodeDecodeError:
            raise ScenarioError(f"{p}: not a UTF-8 JSON file") from None
        except json.JSONDecodeError as exc:
            raise ScenarioError(f"{p}: not valid JSON ({exc.msg} at line {exc.lineno}, column {exc.colno})") from None
        except OSError as exc:
            raise ScenarioError(f"{p}: cannot read ({exc.strerror or exc})") from None
    try:
        return _parse(data, task)
    except ScenarioError as exc:
        raise ScenarioError(f"{where}{exc}") from None


def _parse(data: Any, task: str | None) -> Scenario:
    if not isinstance(data, dict):
        raise ScenarioError("a scenario must be a JSON object")
    kind = data.get("task")
    if kind is None:
        raise ScenarioError('the scenario has no "task" (expected "peg" or "tissue")')
    if kind not in ("peg", "tissue"):
        raise ScenarioError(f'unknown task {kind!r} (expected "peg" or "tissue")')
    if task is not None and task != kind:
        raise ScenarioError(f"this is a {kind} scenario, not a {task} one")
    name = data.get("name", "scenario")
    if not isinstance(name, str):
        raise ScenarioError('"name" must be a string')
    seed = data.get("seed")
    if seed is not None and not isinstance(seed, int):
        raise ScenarioError('"seed" must be an integer')
    return _parse_peg(data, name, seed) if kind == "peg" else _parse_tissue(data, name, seed)


def _reach(value: Any, what: str) -> tuple[str, ...]:
    if not isinstance(value, list) or not value:
        raise ScenarioError(f'{what}: "reach" must be a non-empty list of arms ({", ".join(GRIPPER_ARMS)})')
    for arm in value:
        if arm not in GRIPPER_ARMS:
            raise ScenarioError(f"{what}: bad reach {arm!r} (the gripper arms are {', '.join(GRIPPER_ARMS)})")
    if len(set(value)) != len(value):
        raise ScenarioError(f'{what}: an arm is listed twice in "reach"')
    return tuple(a for a in GRIPPER_ARMS if a in value)


def _parse_peg(data: dict[str, Any], name: str, seed: int | None) -> PegScenario:
    raw_pegs = data.get("pegs")
    if not isinstance(raw_pegs, list) or not raw_pegs:
        raise ScenarioError('a peg scenario needs a non-empty "pegs" list')
    pegs: list[Peg] = []
    for k, p in enumerate(raw_pegs):
        if not isinstance(p, dict) or not isinstance(p.get("id"), str) or not isinstance(p.get("color"), str):
            raise ScenarioError(f'peg {k + 1}: needs an "id" and a "color" (strings)')
        pid, colour = p["id"], p["color"]
        if colour not in (*COLOURS, "grey"):
            raise ScenarioError(f"peg {pid!r}: unknown colour {colour!r} (known: {', '.join(COLOURS)}, grey)")
        if colour != "grey" and pid != colour:
            raise ScenarioError(f"peg {pid!r}: a {colour} peg must have the id {colour!r}")
        if colour == "grey" and pid in COLOURS:
            raise ScenarioError(f"peg {pid!r}: a grey peg cannot take a colour's name as its id")
        if pid in ("board", "home", "held") or not pid.replace("_", "").isalnum() or not pid[0].isalpha():
            raise ScenarioError(f"peg {pid!r}: an id must be a lower-case word such as grey_1")
        if any(q.id == pid for q in pegs):
            raise ScenarioError(f"peg {pid!r} is listed twice")
        pegs.append(Peg(pid.lower(), colour, _reach(p.get("reach"), f"peg {pid!r}")))
    rings = _parse_rings(data.get("rings"), pegs, sensed=False)
    state = data.get("state")
    state_rings: tuple[Ring, ...] | None = None
    arms: dict[str, ArmState] = {a: ArmState() for a in GRIPPER_ARMS}
    if state is not None:
        if not isinstance(state, dict):
            raise ScenarioError('"state" must be an object')
        if "rings" in state:
            state_rings = _parse_rings(state["rings"], pegs, sensed=True)
        raw_arms = state.get("arms", {})
        if not isinstance(raw_arms, dict):
            raise ScenarioError('"state.arms" must be an object keyed by arm')
        for arm, st in raw_arms.items():
            if arm not in GRIPPER_ARMS:
                raise ScenarioError(f"state: unknown arm {arm!r} (the gripper arms are {', '.join(GRIPPER_ARMS)})")
            if not isinstance(st, dict):
                raise ScenarioError(f"state: arm {arm!r} must be an object")
            at = st.get("at", "home")
            grip = st.get("gripper", "open")
            known = {"home"} | {p.id for p in pegs} | {f"ring_{c}" for c in COLOURS}
            if at not in known:
                raise ScenarioError(f"state: arm {arm!r} is at {at!r}, which is not home, a peg or a ring")
            if grip not in ("open", "closed"):
                raise ScenarioError(f'state: arm {arm!r} gripper must be "open" or "closed", not {grip!r}')
            arms[arm] = ArmState(at, grip)
        for r in state_rings or ():
            if r.held_by is not None and arms[r.held_by].gripper != "closed":
                arms[r.held_by] = ArmState(arms[r.held_by].at, "closed")
    return PegScenario(name, seed, tuple(pegs), rings, state_rings, tuple(arms.items()))


def _parse_rings(raw: Any, pegs: list[Peg], sensed: bool) -> tuple[Ring, ...]:
    where = "state.rings" if sensed else "rings"
    if not isinstance(raw, list):
        raise ScenarioError(f'"{where}" must be a list')
    if not sensed and not raw:
        raise ScenarioError('a peg scenario needs at least one ring in "rings"')
    peg_ids = {p.id for p in pegs}
    rings: list[Ring] = []
    for k, r in enumerate(raw):
        if not isinstance(r, dict) or not isinstance(r.get("color"), str):
            raise ScenarioError(f'{where} {k + 1}: needs a "color"')
        colour = r["color"]
        if colour not in COLOURS:
            raise ScenarioError(f"ring {k + 1}: unknown colour {colour!r} (known: {', '.join(COLOURS)})")
        at = r.get("at")
        if not isinstance(at, str):
            raise ScenarioError(f'{colour} ring: "at" must be a peg id or "board"')
        held_by = r.get("held_by")
        if held_by is not None and (not sensed or held_by not in GRIPPER_ARMS):
            raise ScenarioError(f"{colour} ring: bad held_by {held_by!r}")
        if at == "held" and (not sensed or held_by is None):
            raise ScenarioError(f'{colour} ring: "at": "held" needs a sensed state with "held_by"')
        if at not in peg_ids and at not in ("board", "held"):
            raise ScenarioError(f"{colour} ring: unknown peg {at!r}")
        prev = next((q for q in rings if q.color == colour), None)
        if prev is not None:
            if prev.at != at and prev.at in peg_ids and at in peg_ids:
                raise ScenarioError(f"the {colour} ring is on two pegs ({prev.at} and {at})")
            raise ScenarioError(f"the {colour} ring is listed twice")
        other = next((q for q in rings if q.at == at and at in peg_ids), None)
        if other is not None:
            raise ScenarioError(f"two rings on peg {at!r} ({other.color} and {colour})")
        if held_by is not None and any(q.held_by == held_by for q in rings):
            raise ScenarioError(f"{held_by} holds two rings")
        rings.append(Ring(colour, at, _reach(r.get("reach"), f"{colour} ring"), held_by))
        if not any(p.id == colour for p in pegs):
            raise ScenarioError(f"the {colour} ring has no {colour} peg to go to")
    return tuple(rings)


def _number(value: Any, what: str, lo: float, hi: float) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ScenarioError(f"{what} must be a number")
    if not lo <= value <= hi:
        raise ScenarioError(f"{what} = {value} is outside [{lo}, {hi}]")
    return float(value)


def _cell(value: Any, n: int, what: str) -> Cell:
    if (
        not isinstance(value, list)
        or len(value) != 2
        or not all(isinstance(v, int) and not isinstance(v, bool) for v in value)
    ):
        raise ScenarioError(f"{what}: a grasp point is [i, j] with integers")
    i, j = value
    if not (0 <= i < n and 0 <= j < n):
        raise ScenarioError(f"{what}: point [{i}, {j}] is outside the {n}x{n} grid")
    return (i, j)


def _parse_tissue(data: dict[str, Any], name: str, seed: int | None) -> TissueScenario:
    n = data.get("n")
    if not isinstance(n, int) or isinstance(n, bool) or not 2 <= n <= 40:
        raise ScenarioError('"n" (grid size) must be an integer between 2 and 40')
    raw_aps = data.get("aps")
    if not isinstance(raw_aps, list) or not raw_aps:
        raise ScenarioError('a tissue scenario needs a non-empty "aps" list of [x, y]')
    aps: list[tuple[float, float]] = []
    for k, ap in enumerate(raw_aps):
        if not isinstance(ap, list) or len(ap) != 2:
            raise ScenarioError(f"ap {k + 1}: an attachment point is [x, y]")
        aps.append((_number(ap[0], f"ap {k + 1} x", 0, 1), _number(ap[1], f"ap {k + 1} y", 0, 1)))
    roi_raw = data.get("roi")
    if not isinstance(roi_raw, dict):
        raise ScenarioError('a tissue scenario needs "roi": {"x", "y", "r"}')
    roi = Roi(
        _number(roi_raw.get("x"), "roi x", 0, 1),
        _number(roi_raw.get("y"), "roi y", 0, 1),
        _number(roi_raw.get("r"), "roi r", 1e-6, 0.5),
    )
    reach_raw = data.get("reach")
    if not isinstance(reach_raw, dict):
        raise ScenarioError('a tissue scenario needs "reach": {"first_arm": [[i, j], ...], "second_arm": [...]}')
    reach: dict[str, frozenset[Cell]] = {a: frozenset() for a in GRIPPER_ARMS}
    for arm, cells in reach_raw.items():
        if arm not in GRIPPER_ARMS:
            raise ScenarioError(f"bad reach: unknown arm {arm!r} (the gripper arms are {', '.join(GRIPPER_ARMS)})")
        if not isinstance(cells, list):
            raise ScenarioError(f"bad reach: {arm} must list grasp points")
        reach[arm] = frozenset(_cell(c, n, f"reach of {arm}") for c in cells)
    unreached = [(i, j) for i in range(n) for j in range(n) if not any((i, j) in s for s in reach.values())]
    if unreached:
        i, j = unreached[0]
        raise ScenarioError(f"bad reach: point [{i}, {j}] is reachable by no arm ({len(unreached)} such points)")
    state = data.get("state") or {}
    if not isinstance(state, dict):
        raise ScenarioError('"state" must be an object')
    tried_raw = state.get("tried", [])
    if not isinstance(tried_raw, list):
        raise ScenarioError('"state.tried" must be a list of [i, j]')
    tried = frozenset(_cell(c, n, "state.tried") for c in tried_raw)
    visible = state.get("visible", False)
    if not isinstance(visible, bool):
        raise ScenarioError('"state.visible" must be true or false')
    grasp: Grasp | None = None
    g = state.get("grasp")
    if g is not None:
        if not isinstance(g, dict) or g.get("arm") not in GRIPPER_ARMS:
            raise ScenarioError('"state.grasp" needs "arm" (first_arm or second_arm) and "point"')
        h = g.get("height", 0)
        if not isinstance(h, int) or not 0 <= h <= MAX_HEIGHT:
            raise ScenarioError(f'"state.grasp.height" must be an integer 0..{MAX_HEIGHT}')
        grasp = Grasp(g["arm"], _cell(g.get("point"), n, "state.grasp"), h, bool(g.get("moved", False)))
        if not reach[grasp.arm] or grasp.point not in reach[grasp.arm]:
            raise ScenarioError(f"state.grasp: {grasp.arm} cannot reach point {list(grasp.point)}")
    return TissueScenario(
        name,
        seed,
        n,
        tuple(aps),
        roi,
        tuple((a, reach[a]) for a in GRIPPER_ARMS),
        tried,
        visible,
        grasp,
    )


def with_state(scn: Scenario, state: dict[str, Any]) -> Scenario:
    """The same scenario with a sensed ``state`` (same keys as the JSON ``state``), checked."""
    data = scn.to_json()
    data["state"] = state
    return load_scenario(data)


__all__ = [
    "COLOURS",
    "GRIPPER_ARMS",
    "CAMERA_ARM",
    "MAX_HEIGHT",
    "ScenarioError",
    "Peg",
    "Ring",
    "ArmState",
    "PegScenario",
    "Roi",
    "Grasp",
    "TissueScenario",
    "Scenario",
    "load_scenario",
    "with_state",
]
