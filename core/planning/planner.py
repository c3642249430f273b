"""``plan()``: a procedure's templates (or the expert encoding) + a scenario -> a plan, with Clingo.

The template program is flow.lp + the task's domain knowledge + the compiled templates; the
expert program is the hand-written encoding. Both read the same world facts and are solved the
same way (solver.py). An unsatisfiable template program is explained by replaying the flow with
the goal switched off: the first sentence whose action could not be done, or the point where the
procedure ends with the goal unmet.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any, Literal

import clingo

from core import ltl
from core.planning import solver
from core.planning.compiler import CompiledProgram, Problem, compile_templates, focused_program, program_text
from core.planning.facts import PlanStep, scenario_facts, steps_from_symbols
from core.planning.scenario import PegScenario, Scenario, TissueScenario
from core.types import DocumentResult

Program = Literal["templates", "expert"]


@dataclass(frozen=True)
class PlanResult:
    status: str  # "found" | "unsatisfiable" | "timeout"
    plan: tuple[PlanStep, ...]
    stats: dict[str, Any]
    explanation: str | None = None
    problems: tuple[Problem, ...] = ()
    program: str = "templates"
    task: str = "peg"
    extra: dict[str, Any] = field(default_factory=dict, compare=False)

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "status": self.status,
            "plan": [s.to_json() for s in self.plan],
            "stats": self.stats,
            "program": self.program,
            "task": self.task,
        }
        if self.explanation is not None:
            out["explanation"] = self.explanation
        if self.problems:
            out["problems"] = [p.to_json() for p in self.problems]
        return out


def max_horizon(scn: Scenario, program: str) -> int:
    """A bound no sensible plan exceeds: per ring (peg) or per point still to try (tissue)."""
    if isinstance(scn, PegScenario):
        return 12 * len(scn.current_rings) + 6
    if program == "expert":
        return 12
    from core.planning import tissue_model as tm

    left = sum(1 for c in tm.select_order(scn) if c not in scn.tried)
    return 10 * left + 12


def _task_of(scn: Scenario) -> str:
    return "peg" if isinstance(scn, PegScenario) else "tissue"


def plan(
    doc: DocumentResult | CompiledProgram | None,
    task: str,
    scn: Scenario,
    program: Program | str = "templates",
    timeout: float = 30.0,
) -> PlanResult:
    """Plan ``task`` in scenario ``scn``. ``doc`` is the analysed text (or an already compiled
    program); it is ignored for ``program="expert"``. To re-plan from a sensed state, pass a
    scenario whose ``state`` holds what was sensed (see scenario.py, :func:`with_state`)."""
    if program not in ("templates", "expert"):
        raise ValueError(f"unknown program {program!r} (expected templates or expert)")
    if _task_of(scn) != task:
        raise ValueError(f"the scenario is a {_task_of(scn)} scenario, not {task}")
    start = time.perf_counter()
    facts = scenario_facts(scn)
    compiled: CompiledProgram | None = None
    if program == "templates":
        if doc is None:
            raise ValueError("the template program needs an analysed text")
        compiled = doc if isinstance(doc, CompiledProgram) else compile_templates(doc, task)
        if compiled.problems:
            msg = "; ".join(_where(p) + p.message for p in compiled.problems)
            stats = {"ground_s": 0.0, "solve_s": 0.0, "horizon": 0, "compile_s": time.perf_counter() - start}
            return PlanResult("unsatisfiable", (), stats, msg, compiled.problems, program, task)
        text = focused_program(task, compiled) + "\n" + compiled.asp
    else:
        text = program_text(task, "expert")
    bound = max_horizon(scn, program)
    budget = max(0.0, timeout - (time.perf_counter() - start))
    if program == "templates":
        out = solver.solve_flow(text, facts, bound, budget)
    else:
        out = solver.solve_incremental(text, facts, bound, budget)
    stats = {
        "ground_s": round(out.ground_s, 6),
        "solve_s": round(out.solve_s, 6),
        "horizon": out.horizon,
        "total_s": round(time.perf_counter() - start, 6),
        "clingo_total_s": round(out.clingo_total_s, 6),
        "solve_calls": out.solve_calls,
        "atoms": out.atoms,
        "rules": out.rules,
    }
    steps = steps_from_symbols(out.symbols) if out.status == "found" else ()
    explanation = None
    if out.status == "unsatisfiable":
        if compiled is not None and out.control is not None:
            explanation = explain(
                out.control, out.horizon, compiled, scn, doc if isinstance(doc, DocumentResult) else None
            )
        else:
            explanation = f"the scenario has no plan within {bound} steps"
    elif out.status == "timeout":
        explanation = f"no plan within the time limit of {timeout:g} s (horizon {out.horizon} reached)"
    return PlanResult(out.status, steps, stats, explanation, (), program, task)


def _where(p: Problem) -> str:
    return f"sentence {p.sentence + 1}: " if p.sentence is not None else ""


def _sentence_ref(doc: DocumentResult | None, index: int | None) -> str:
    if index is None:
        return "the text"
    if doc is not None and 0 <= index < len(doc.sentences):
        text = doc.sentences[index].text.strip()
        if len(text) > 70:
            text = text[:67] + "..."
        return f'sentence {index + 1} ("{text}")'
    return f"sentence {index + 1}"


def explain(
    ctl: clingo.Control, horizon: int, compiled: CompiledProgram, scn: Scenario, doc: DocumentResult | None
) -> str:
    """Say in words why the template flow cannot reach the goal."""
    from core.planning.validate import why_not

    atoms = solver.solve_relaxed(ctl, horizon, 5.0)
    if atoms is None:
        return "the procedure cannot be followed from this scenario at all"
    steps = steps_from_symbols(a for a in atoms if a.name in ("occ", "sent"))
    by_name: dict[str, list[clingo.Symbol]] = {}
    for a in atoms:
        by_name.setdefault(a.name, []).append(a)
    flow = {ft.index: ft for ft in compiled.flow}
    goal_name = "every ring is on its own peg" if isinstance(scn, PegScenario) else "the region of interest is visible"

    able = {(a.arguments[0].number, a.arguments[2].number) for a in by_name.get("can", [])}
    blocked = sorted(
        (a.arguments[1].number, a.arguments[0].number)
        for a in by_name.get("at", [])
        if len(a.arguments) == 2
        and all(x.type == clingo.SymbolType.Number for x in a.arguments)
        and (a.arguments[0].number, a.arguments[1].number) not in able
    )
    if blocked:
        t, k = blocked[0]
        ft = flow[k]
        prefix = tuple(s for s in steps if s.step <= t)
        reason = why_not(scn, prefix, ft.action, ft.agent, ft.word, compiled.features)
        act = ltl.unicode(ft.source)
        return f"{_sentence_ref(doc, ft.sentence)}: `{act}` cannot be done after step {t}: {reason}"
    ended = sorted(a.arguments[0].number for a in by_name.get("ended", []))
    if ended:
        t = ended[0]
        if compiled.loop is None:
            return f"the procedure ends after step {t} without repeating, before {goal_name}"
        return (
            f"{_sentence_ref(doc, compiled.loop.sentence)}: the loop stops after step {t} because its condition "
            f"holds, before {goal_name}"
        )
    acted = {a.arguments[0].number for a in by_name.get("acted", [])}
    last = max(acted) if acted else 0
    if last < horizon:
        return (
            f"after step {last} no sentence of the procedure applies any more (every condition is false), "
            f"before {goal_name}"
        )
    if isinstance(scn, TissueScenario):
        return f"no plan within {horizon} steps: the planner's model predicts no grasp point that exposes the region of interest"
    return f"no plan within {horizon} steps"
