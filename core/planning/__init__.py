"""Planning with Clingo: procedure templates compiled to ASP over domain knowledge, an expert
baseline, scenarios, a plain-Python validator, and the benchmark that compares the two programs.

Re-planning from a sensed state: build a scenario with a ``state`` (see :mod:`.scenario`), e.g.
``plan(doc, "tissue", with_state(scn, {"tried": [[2, 3]], "visible": False}))``.
"""

from core.planning.compiler import CompiledProgram, Problem, compile_templates
from core.planning.facts import PlanStep, parse_point, point_arg
from core.planning.planner import PlanResult, plan
from core.planning.scenario import PegScenario, Scenario, ScenarioError, TissueScenario, load_scenario, with_state
from core.planning.validate import Validation, validate_plan

__all__ = [
    "CompiledProgram",
    "PegScenario",
    "PlanResult",
    "PlanStep",
    "Problem",
    "Scenario",
    "ScenarioError",
    "TissueScenario",
    "Validation",
    "compile_templates",
    "load_scenario",
    "parse_point",
    "plan",
    "point_arg",
    "validate_plan",
    "with_state",
]
