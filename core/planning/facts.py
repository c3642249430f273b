"""The one boundary between Python and ASP: scenario facts in, plan steps out.

Both programs (templates and expert) read the same world facts, written here from a scenario, and
both show ``occ(Action, T)`` (plus ``sent(T, Sentence)`` for the template program). A shown action
term ``name(Agent, Arg, ...)`` becomes ``PlanStep(step=T, action=name, agent=Agent, args=(Arg,
...))``. Grasp points ``p(I,J)`` are written ``"p(I,J)"`` in args (:func:`point_arg`).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import clingo

from core.planning import tissue_model as tm
from core.planning.scenario import CAMERA_ARM, GRIPPER_ARMS, MAX_HEIGHT, Cell, PegScenario, Scenario, TissueScenario


@dataclass(frozen=True)
class PlanStep:
    """One ground action of a plan. ``sentence`` is the index of the sentence that produced it
    (template program) or None (expert program)."""

    step: int
    action: str
    agent: str | None
    args: tuple[str, ...]
    sentence: int | None = None

    def to_json(self) -> dict[str, Any]:
        return {
            "step": self.step,
            "action": self.action,
            "agent": self.agent,
            "args": list(self.args),
            "sentence": self.sentence,
        }

    def __str__(self) -> str:
        inner = ", ".join(([self.agent] if self.agent else []) + list(self.args))
        return f"{self.action}({inner})"


def point_arg(c: Cell) -> str:
    return f"p({c[0]},{c[1]})"


def parse_point(arg: str) -> Cell | None:
    """``"p(2,3)"`` -> ``(2, 3)``; None if the arg is not a grasp point."""
    if not (arg.startswith("p(") and arg.endswith(")")):
        return None
    try:
        i, j = (int(v) for v in arg[2:-1].split(","))
    except ValueError:
        return None
    return (i, j)


def _common() -> list[str]:
    return [f"arm({a})." for a in GRIPPER_ARMS] + [f"camera({CAMERA_ARM})."]


def peg_facts(scn: PegScenario) -> str:
    out = _common()
    for p in scn.pegs:
        out.append(f"peg({p.id}).")
        out.extend(f"preach({p.id},{a})." for a in p.reach)
    for k, r in enumerate(scn.current_rings):
        out.append(f"ring({r.id}). target({r.id},{r.color}). order({r.id},{k}).")
        out.extend(f"rreach({r.id},{a})." for a in r.reach)
        if r.at == "board":
            out.append(f"init(board({r.id})).")
        elif r.at != "held":
            out.append(f"init(on({r.id},{r.at})).")
        if r.held_by is not None:
            out.append(f"init(hold({r.held_by},{r.id})). init(current({r.id})).")
    for arm, st in scn.arms:
        out.append(f"init(at({arm},{st.at})).")
        if st.gripper == "closed":
            out.append(f"init(closed({arm})).")
    return "\n".join(out) + "\n"


def tissue_facts(scn: TissueScenario) -> str:
    out = _common() + [f"maxh({MAX_HEIGHT})."]
    order = tm.select_order(scn)
    for rank, c in enumerate(order, start=1):
        out.append(f"rank({point_arg(c)},{rank}).")
    out.append(f"maxrank({len(order)}).")
    for c in scn.cells():
        p = point_arg(c)
        out.append(f"point({p}).")
        out.extend(f"preach({p},{arm})." for arm in GRIPPER_ARMS if scn.reaches(arm, c))
        f = tm.force_level(scn, c)
        if f is not None:
            out.append(f"force({p},{f}).")
        for moved in (False, True):
            v = tm.sensed_vis_level(scn, c, moved)
            if v is not None:
                out.append(f"vis({p},{v},{int(moved)}).")
    out.extend(f"init(tried({point_arg(c)}))." for c in sorted(scn.tried))
    if scn.visible:
        out.append("init_visible.")
    if scn.grasp is not None:
        g = scn.grasp
        p = point_arg(g.point)
        out.append(f"init(sel({p})). init(at({g.arm},{p})). init(grasp({g.arm},{p})).")
        if g.height > 0:
            out.append(f"init(height({g.height})).")
        if g.moved:
            out.append("init(moved).")
    return "\n".join(out) + "\n"


def scenario_facts(scn: Scenario) -> str:
    return peg_facts(scn) if isinstance(scn, PegScenario) else tissue_facts(scn)


def _text(sym: clingo.Symbol) -> str:
    if sym.type == clingo.SymbolType.Number:
        return str(sym.number)
    if sym.type == clingo.SymbolType.String:
        return sym.string
    return str(sym)


def steps_from_symbols(symbols: Iterable[clingo.Symbol]) -> tuple[PlanStep, ...]:
    """Turn shown ``occ/2`` and ``sent/2`` atoms into plan steps, ordered by time."""
    acts: dict[int, clingo.Symbol] = {}
    sents: dict[int, int] = {}
    for s in symbols:
        if s.name == "occ" and len(s.arguments) == 2:
            acts[s.arguments[1].number] = s.arguments[0]
        elif s.name == "sent" and len(s.arguments) == 2 and s.arguments[1].type == clingo.SymbolType.Number:
            sents[s.arguments[0].number] = s.arguments[1].number
    steps = []
    for t in sorted(acts):
        term = acts[t]
        args: Sequence[clingo.Symbol] = term.arguments
        agent = _text(args[0]) if args else None
        steps.append(PlanStep(t, term.name, agent, tuple(_text(a) for a in args[1:]), sents.get(t)))
    return tuple(steps)
