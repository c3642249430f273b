"""A plan validator in plain Python, independent of the ASP: replay every step against the scenario.

It checks what a robot would: which arm reaches what, whether a gripper is open or closed, what
it holds, where each ring is (or, for tissue, where the flap is held, how high, and what the
planner's flap model predicts). The benchmark counts a plan as a success only if this replay
reaches the goal with every step possible; Clingo returning a model is not enough.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

from core.planning import tissue_model as tm
from core.planning.facts import PlanStep, parse_point, point_arg
from core.planning.scenario import CAMERA_ARM, GRIPPER_ARMS, MAX_HEIGHT, Cell, PegScenario, Scenario, TissueScenario


@dataclass(frozen=True)
class Validation:
    ok: bool  # every step possible and the goal reached
    reason: str  # what went wrong, or "goal reached"
    final_state: dict[str, Any]
    failed_step: int | None = None  # the step number of the first impossible step
    steps_ok: bool = True  # every step was possible (even if the goal was not reached)

    def to_json(self) -> dict[str, Any]:
        return {
            "ok": self.ok,
            "reason": self.reason,
            "failed_step": self.failed_step,
            "final_state": self.final_state,
        }


class _Fail(Exception):
    pass


def _waiting_arm(a: str | None) -> None:
    """A wait changes nothing, but it is an arm's: the camera's or a gripper arm's."""
    if a != CAMERA_ARM and a not in GRIPPER_ARMS:
        raise _Fail(f"{a} is not an arm of the robot")


# ----------------------------------------------------------------------------------------- peg


@dataclass
class _PegWorld:
    scn: PegScenario
    on: dict[str, str | None] = field(default_factory=dict)  # ring -> peg it is on
    board: set[str] = field(default_factory=set)
    held_by: dict[str, str] = field(default_factory=dict)  # ring -> arm
    at: dict[str, str] = field(default_factory=dict)  # arm -> place
    closed: set[str] = field(default_factory=set)
    current: str | None = None

    @classmethod
    def start(cls, scn: PegScenario) -> _PegWorld:
        w = cls(scn)
        for r in scn.current_rings:
            w.on[r.id] = r.at if r.at not in ("board", "held") else None
            if r.at == "board":
                w.board.add(r.id)
            if r.held_by:
                w.held_by[r.id] = r.held_by
                w.current = r.id
        for arm, st in scn.arms:
            w.at[arm] = st.at
            if st.gripper == "closed":
                w.closed.add(arm)
        return w

    def ring(self, rid: str) -> Any:
        r = next((r for r in self.scn.current_rings if r.id == rid), None)
        if r is None:
            raise _Fail(f"there is no {rid} in this scenario")
        return r

    def holding(self, arm: str) -> str | None:
        return next((r for r, a in self.held_by.items() if a == arm), None)

    def gripper_arm(self, arm: str | None) -> str:
        if arm not in GRIPPER_ARMS:
            raise _Fail(f"{arm} is not a gripper arm")
        return arm

    def apply(self, s: PlanStep) -> None:
        a = s.agent
        args = s.args
        match s.action:
            case "identify":
                if a != CAMERA_ARM:
                    raise _Fail(f"only the camera ({CAMERA_ARM}) identifies rings, not {a}")
                self.current = self.ring(args[0]).id
            case "reach":
                arm = self.gripper_arm(a)
                target = args[0]
                if target.startswith("ring_"):
                    r = self.ring(target)
                    if self.current != r.id:
                        raise _Fail(f"the camera has not identified {r.id}")
                    if arm not in r.reach:
                        raise _Fail(f"{arm} cannot reach {r.id} (only {', '.join(r.reach)} can)")
                    if self.holding(arm):
                        raise _Fail(f"{arm} already holds {self.holding(arm)}")
                    if r.id in self.held_by:
                        raise _Fail(f"{r.id} is held by {self.held_by[r.id]}")
                else:
                    p = self.scn.peg(target)
                    if p is None:
                        raise _Fail(f"there is no peg {target}")
                    if arm not in p.reach:
                        raise _Fail(f"{arm} cannot reach peg {p.id} (only {', '.join(p.reach)} can)")
                    held = self.holding(arm)
                    if held and self.on.get(held):
                        raise _Fail(f"{held} is still on peg {self.on[held]}: it must be extracted first")
                self.board.discard(self.holding(arm) or "")  # a ring it holds goes with it
                self.at[arm] = target
            case "grasp":
                arm = self.gripper_arm(a)
                r = self.ring(args[0])
                if self.at.get(arm) != r.id:
                    raise _Fail(f"{arm} is not at {r.id}")
                if arm in self.closed:
                    raise _Fail(f"the gripper of {arm} is closed")
                if r.id in self.held_by:
                    raise _Fail(f"{r.id} is already held by {self.held_by[r.id]}")
                self.held_by[r.id] = arm
                self.closed.add(arm)  # still on the board, until it is carried away (as in peg.lp)
            case "extract":
                arm = self.gripper_arm(a)
                r = self.ring(args[0])
                if self.held_by.get(r.id) != arm:
                    raise _Fail(f"{arm} does not hold {r.id}")
                if not self.on.get(r.id):
                    raise _Fail(f"{r.id} is not on a peg")
                self.on[r.id] = None
            case "transfer":
                arm = self.gripper_arm(a)
                r = self.ring(args[0])
                other = args[1] if len(args) > 1 else next(x for x in GRIPPER_ARMS if x != arm)
                other = self.gripper_arm(other)
                if self.held_by.get(r.id) != arm:
                    raise _Fail(f"{arm} does not hold {r.id}")
                if self.on.get(r.id):
                    raise _Fail(f"{r.id} is still on peg {self.on[r.id]}")
                if other == arm:
                    raise _Fail(f"{arm} cannot hand {r.id} to itself")
                if other in self.closed or self.holding(other):
                    raise _Fail(f"the gripper of {other} is not free")
                self.held_by[r.id] = other
                self.board.discard(r.id)
                self.closed.discard(arm)
                self.closed.add(other)
                self.at[other] = r.id
            case "place":
                arm = self.gripper_arm(a)
                r = self.ring(args[0])
                peg = args[1] if len(args) > 1 else self.at.get(arm, "")
                if self.held_by.get(r.id) != arm:
                    raise _Fail(f"{arm} does not hold {r.id}")
                if self.at.get(arm) != peg or self.scn.peg(peg) is None:
                    raise _Fail(f"{arm} is not at peg {peg}")
                if self.on.get(r.id) not in (None, peg):  # on this very peg: placing it again changes nothing
                    raise _Fail(f"{r.id} is still on peg {self.on[r.id]}")
                self.on[r.id] = peg
            case "open":
                arm = self.gripper_arm(a)
                if arm not in self.closed and self.closed:
                    # an open gripper opened again changes nothing; while another arm's gripper is
                    # closed, the text most likely meant that one
                    raise _Fail(f"the gripper of {arm} is already open")
                self.closed.discard(arm)
                held = self.holding(arm)
                if held:
                    del self.held_by[held]
                    if not self.on.get(held) and self.scn.peg(self.at.get(arm, "")) is not None:
                        self.on[held] = self.at[arm]  # let go above a peg, the ring drops down it
                    elif not self.on.get(held):
                        self.board.add(held)
            case "move":
                arm = self.gripper_arm(a)
                held = self.holding(arm)
                if held and self.on.get(held):
                    raise _Fail(f"{arm} holds {held}, which is on peg {self.on[held]}: moving would pull it off")
                self.board.discard(held or "")
                self.at[arm] = args[0] if args else "home"
            case "wait":
                _waiting_arm(a)
            case other:
                raise _Fail(f"unknown action {other!r} in the peg task")

    def missing(self) -> list[str]:
        return [r.id for r in self.scn.current_rings if self.on.get(r.id) != r.color or r.id in self.held_by]

    def state(self) -> dict[str, Any]:
        return {
            "rings": {
                r.id: {"on": self.on.get(r.id), "held_by": self.held_by.get(r.id), "board": r.id in self.board}
                for r in self.scn.current_rings
            },
            "arms": {
                a: {"at": self.at.get(a), "gripper": "closed" if a in self.closed else "open"} for a in GRIPPER_ARMS
            },
        }


# -------------------------------------------------------------------------------------- tissue


@dataclass
class _TissueWorld:
    scn: TissueScenario
    selected: Cell | None = None
    at: dict[str, Cell] = field(default_factory=dict)
    grasp: tuple[str, Cell] | None = None
    height: int = 0
    moved: bool = False
    tried: set[Cell] = field(default_factory=set)

    @classmethod
    def start(cls, scn: TissueScenario) -> _TissueWorld:
        w = cls(scn, tried=set(scn.tried))
        if scn.grasp is not None:
            g = scn.grasp
            w.selected = g.point
            w.at[g.arm] = g.point
            w.grasp = (g.arm, g.point)
            w.height = g.height
            w.moved = g.moved
        return w

    def point(self, arg: str) -> Cell:
        c = parse_point(arg)
        if c is None or not (0 <= c[0] < self.scn.n and 0 <= c[1] < self.scn.n):
            raise _Fail(f"{arg} is not a grasp point of the {self.scn.n}x{self.scn.n} grid")
        return c

    def visible(self) -> bool:
        if self.grasp is None:
            return self.scn.visible and self.selected is None
        return tm.sensed_visible_after(self.scn, self.grasp[1], self.height, self.moved)

    def apply(self, s: PlanStep) -> None:
        a = s.agent
        match s.action:
            case "locate":
                if a != CAMERA_ARM:
                    raise _Fail(f"only the camera ({CAMERA_ARM}) locates the region of interest, not {a}")
            case "wait":
                _waiting_arm(a)
            case "select":
                if a != CAMERA_ARM:
                    raise _Fail(f"only the camera ({CAMERA_ARM}) selects grasp points, not {a}")
                c = self.point(s.args[0])
                if not tm.eligible(self.scn, c):
                    raise _Fail(f"{point_arg(c)} is too close to an attachment point to be grasped")
                self.selected = c
            case "reach":
                if a not in GRIPPER_ARMS:
                    raise _Fail(f"{a} is not a gripper arm")
                c = self.point(s.args[0])
                if c != self.selected:
                    raise _Fail(f"{point_arg(c)} is not the selected point")
                if not self.scn.reaches(a, c):
                    raise _Fail(f"{a} cannot reach {point_arg(c)}")
                if self.grasp and self.grasp[0] == a:
                    raise _Fail(f"{a} is holding the flap")
                self.at[a] = c
            case "grasp":
                where = self.point(s.args[0]) if s.args and parse_point(s.args[0]) else self.at.get(a or "")
                if a not in GRIPPER_ARMS or where is None or self.at.get(a) != where:
                    raise _Fail(f"{a} is not at the grasp point")
                c = where
                if self.grasp is not None:
                    raise _Fail(f"the flap is already held by {self.grasp[0]}")
                self.grasp = (a, c)
                self.height = 0
                self.moved = False
            case "lift":
                self._holder(a)
                assert self.grasp is not None
                if self.height >= MAX_HEIGHT:
                    raise _Fail("the flap is already at the maximum height")
                f = tm.force_level(self.scn, self.grasp[1])
                if f is not None and self.height >= f:
                    raise _Fail("the maximum force is already reached")
                self.height += 1
            case "move":
                self._holder(a)
                if self.height <= 0:
                    raise _Fail("the flap must be lifted before it is moved")
                if self.moved:
                    raise _Fail("the flap was already moved toward the centre")
                self.moved = True
            case "release":
                self._holder(a)
                assert self.grasp is not None
                self.tried.add(self.grasp[1])
                self.grasp = None
                self.height = 0
                self.moved = False
            case other:
                raise _Fail(f"unknown action {other!r} in the tissue task")

    def _holder(self, a: str | None) -> None:
        if self.grasp is None or self.grasp[0] != a:
            raise _Fail(f"{a} does not hold the flap")

    def state(self) -> dict[str, Any]:
        return {
            "selected": list(self.selected) if self.selected else None,
            "grasp": {"arm": self.grasp[0], "point": list(self.grasp[1]), "height": self.height, "moved": self.moved}
            if self.grasp
            else None,
            "tried": [list(c) for c in sorted(self.tried)],
            "visible": self.visible(),
        }


# ---------------------------------------------------------------------------------------- api


def _world(scn: Scenario) -> _PegWorld | _TissueWorld:
    return _PegWorld.start(scn) if isinstance(scn, PegScenario) else _TissueWorld.start(scn)


def validate_plan(scn: Scenario, plan: Iterable[PlanStep] | Sequence[dict[str, Any]]) -> Validation:
    """Replay ``plan`` on ``scn``: every step must be possible, and the goal must hold at the end."""
    w = _world(scn)
    for s in plan:
        step = (
            s
            if isinstance(s, PlanStep)
            else PlanStep(int(s["step"]), s["action"], s.get("agent"), tuple(s.get("args", ())))
        )
        try:
            w.apply(step)
        except _Fail as exc:
            return Validation(False, f"step {step.step} {step}: {exc}", w.state(), step.step, False)
    if isinstance(w, _PegWorld):
        missing = w.missing()
        if missing:
            return Validation(False, f"not every ring is on its peg: {', '.join(missing)}", w.state())
    elif not w.visible():
        return Validation(
            False, "the region of interest is not visible at the end (per the planner's flap model)", w.state()
        )
    return Validation(True, "goal reached", w.state())


def why_not(
    scn: Scenario,
    prefix: Sequence[PlanStep],
    action: str,
    agent: str | None,
    word: str,
    features: frozenset[str] = frozenset(),
) -> str:
    """Why the action a sentence asks for cannot be done after ``prefix`` (for explanations). With
    the domain's approach rules on (``features`` of the compiled text: it never sends an arm to the
    ring, the peg or the point), a grasp or a place by an arm not there is tried after the reach the
    planner would add."""
    w = _world(scn)
    for s in prefix:
        try:
            w.apply(s)
        except _Fail:
            break
    agents = [agent] if agent else list(GRIPPER_ARMS)
    reasons = []
    for a in agents:
        step = _concrete(w, action, a, word)
        if step is None:
            reasons.append(f"there is no {word} to {action}")
            continue
        needs = agent is None and isinstance(w, _PegWorld) and _needs_ring(action, word) and w.current
        if needs and isinstance(w, _PegWorld) and w.held_by.get(w.current or "") != a:
            reasons.append(f"{a} does not hold {w.current}")
            continue
        first = _approach(w, action, word, features)
        try:
            w2 = _world(scn)
            for s in prefix:
                w2.apply(s)
            try:
                w2.apply(PlanStep(0, step[0], a, step[1]))
            except _Fail:
                if first is None:
                    raise
                # the arm goes there first, as the planner would: "first_arm cannot reach ring_yellow"
                w2.apply(PlanStep(0, first[0], a, first[1]))
                after = _concrete(w2, action, a, word) or step
                w2.apply(PlanStep(0, after[0], a, after[1]))
        except _Fail as exc:
            reasons.append(str(exc))
        else:
            reasons.append(f"{a} could, but the text does not ask for it at this point")
    uniq = list(dict.fromkeys(reasons))
    return ("no arm can: " if agent is None and len(uniq) > 1 else "") + "; ".join(uniq)


def _approach(
    w: _PegWorld | _TissueWorld, action: str, word: str, features: frozenset[str]
) -> tuple[str, tuple[str, ...]] | None:
    """The reach that the approach rules of peg.lp and tissue.lp put before a grasp (a place) by an
    arm that is not at the ring (the point; at the ring's target peg), when they are on."""
    if isinstance(w, _PegWorld):
        if w.current is None or word != "ring":
            return None
        if action == "grasp" and "approach_ring" in features:
            return ("reach", (w.current,))
        if action == "place" and "approach_peg" in features:
            return ("reach", (w.ring(w.current).color,))
        return None
    if action == "grasp" and word in ("tissue", "point") and w.selected and "approach_point" in features:
        return ("reach", (point_arg(w.selected),))
    return None


def _needs_ring(action: str, word: str) -> bool:
    """Actions of the peg domain that only the arm holding the ring in focus can do."""
    return (action, word) in {
        ("reach", "peg"),
        ("extract", "ring"),
        ("transfer", "ring"),
        ("place", "ring"),
        ("release", "ring"),
    }


def _concrete(w: _PegWorld | _TissueWorld, action: str, agent: str, word: str) -> tuple[str, tuple[str, ...]] | None:
    """The plan step that the domain makes of the text's action by ``agent``, as the ``occ`` rules of
    peg.lp and tissue.lp do: in the peg task, moving to the ring is reaching it, or, for the arm that
    holds it, reaching its target peg, and releasing the ring opens the gripper; in tissue
    retraction, opening the gripper releases the flap and identifying a point selects it."""
    if isinstance(w, _PegWorld) and (action, word) == ("move", "ring"):
        if w.current is None:
            return None
        held = w.held_by.get(w.current) == agent
        return ("reach", (w.ring(w.current).color,) if held else (w.current,))
    if isinstance(w, _PegWorld) and action == "release":
        return ("open", ("gripper",))
    if isinstance(w, _TissueWorld) and (action, word) == ("open", "gripper"):
        return ("release", ("tissue",))
    if isinstance(w, _TissueWorld) and action == "identify":
        action = "select"
    args = _resolve(w, action, agent, word)
    return None if args is None else (action, args)


def _resolve(w: _PegWorld | _TissueWorld, action: str, agent: str, word: str) -> tuple[str, ...] | None:
    if isinstance(w, _PegWorld):
        cur = w.current
        if word == "ring":
            if cur is None:
                return None
            if action == "place":
                return (cur, w.at.get(agent, ""))
            return (cur,)
        if word == "peg":
            return (w.ring(cur).color,) if cur else None
        return (word,)
    if word == "point":
        return (point_arg(w.selected),) if w.selected else None
    if action == "grasp":
        c = w.at.get(agent)
        return (point_arg(c),) if c else None
    return (word,)
