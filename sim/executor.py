"""Running a plan in the simulation: step by step, sensing after each step, re-planning when needed.

The planner (``core.planning.plan``) predicts; the physics decides. After every step the executor
reads the world. Where the text's conditions depend on what is sensed, the run follows the world,
not the prediction: a tissue run stops as soon as the ROI is sensed visible ("until the ROI is
visible"; a lift under way first finishes at its own sensed stop, the whole ROI in view or the
maximum height or force), and after a release, or whenever a plan runs out with the goal not sensed, the planner
is called again from the sensed state (a scenario with ``state``). Every failure becomes a
:class:`~sim.result.SimResult` with ``success`` false and a one-line ``reason``; nothing raises.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from sim.peg import PegWorld
from sim.primitives import PRIMITIVES, primitive
from sim.result import SimResult, StepRecord
from sim.tissue import TissueWorld
from sim.world import SimError, World

Progress = Callable[[int, int, str], None]
TASKS = ("peg", "tissue")
RELEASES = {a for a, p in PRIMITIVES["tissue"].items() if p == "release"}


def _load(scn: Any, task: str) -> Any:
    from core.planning import ScenarioError, load_scenario

    try:
        loaded = load_scenario(scn if isinstance(scn, str | Path | dict) else scn.to_json(), task=task)
    except ScenarioError as exc:
        raise SimError(str(exc)) from None
    except (OSError, ValueError) as exc:
        raise SimError(f"cannot read the scenario: {exc}") from None
    return loaded


def _template(doc: Any, sentence: int | None, action: str, agent: str | None = None) -> str | None:
    if doc is None or sentence is None:
        return None
    from core import ltl

    sent = next((s for s in doc.sentences if s.index == sentence), None)
    if sent is None:
        return None
    matching = [a for a in sent.actions if a.action == action]
    mine = [a for a in matching if a.agent == agent] or matching
    texts = [ltl.unicode(a.template) for a in mine] or [ltl.unicode(t) for t in sent.templates]
    return "  ∧  ".join(texts) if texts else None


def _sentence_of(doc: Any, action: str) -> int | None:
    """The first sentence of the text whose actions include ``action`` (None without a text)."""
    if doc is None:
        return None
    return next((s.index for s in doc.sentences for a in s.actions if a.action == action), None)


def _sentence_text(doc: Any, sentence: int | None) -> str:
    if doc is None or sentence is None:
        return ""
    sent = next((s for s in doc.sentences if s.index == sentence), None)
    return "" if sent is None else sent.text


def _call(args: tuple[str, ...]) -> str:
    return ", ".join(str(a) for a in args)


class Executor:
    """One run: a world, a planner loop, an optional recorder."""

    def __init__(
        self,
        doc: Any,
        task: str,
        scenario: Any,
        world: World,
        program: str,
        timeout: float,
        max_replans: int,
        recorder: Any = None,
        progress: Progress | None = None,
    ) -> None:
        self.doc, self.task, self.scenario, self.world = doc, task, scenario, world
        self.program, self.timeout, self.max_replans = program, timeout, max_replans
        self.recorder, self.progress = recorder, progress
        self.trace: list[StepRecord] = []
        self.replans = 0
        self.plan_s = 0.0
        self.plan_cpu_s = 0.0
        self._total = 0

    def _plan(self, scn: Any) -> tuple[Any, ...]:
        from core.planning import plan

        t0, c0 = time.perf_counter(), time.process_time()
        res = plan(self.doc, self.task, scn, program=self.program, timeout=self.timeout)
        self.plan_s += time.perf_counter() - t0
        self.plan_cpu_s += time.process_time() - c0
        if res.status != "found":
            why = res.explanation or res.status
            when = "" if not self.trace else f" after {len(self.trace)} steps (re-plan {self.replans})"
            raise SimError(f"the planner found no plan{when}: {why}")
        return tuple(res.plan)

    def _done(self) -> bool:
        return bool(self.world.goal())

    def run(self) -> None:
        w = self.world
        steps = self._plan(self.scenario)
        while True:
            self._total = len(self.trace) + len(steps)
            replan = False
            for k, step in enumerate(steps):
                if self.task == "tissue" and self._done() and not w.continues(step.action):
                    break  # "until the ROI is visible": the rest of the plan is not needed
                self._execute(step)
                nxt = steps[k + 1] if k + 1 < len(steps) else None
                # An until-action ("lifts ... until the maximum height, the maximum force or the ROI
                # visible") ends on what is sensed, not on the planner's prediction of it.
                while (nxt is None or nxt.action != step.action) and w.continues(step.action):
                    self._execute(step, note="continued until a sensed stop")
                if self.task == "tissue" and step.action in RELEASES and not self._done():
                    replan = True  # the loop goes on from what the camera sees now
                    break
            if self.task == "peg":
                w.wait(0.3)  # rings settle before the final reading
            if self._done():
                return
            if self.replans >= self.max_replans:
                raise SimError(self._not_reached(f"gave up after {self.replans} re-plans"))
            if not replan and not steps:
                raise SimError(self._not_reached("the planner returned an empty plan"))
            self.replans += 1
            steps = self._replan()

    def _holding(self) -> str | None:
        held = getattr(self.world, "held", None)
        return None if held is None else str(held[0])

    def _replan(self) -> tuple[Any, ...]:
        sensed = self._sensed_scenario()
        if self.recorder is not None:
            self.recorder.text(self.recorder.paths.sensing, f"re-plan {self.replans} from {sensed.get('state')}")
        arm = self._holding()
        try:
            steps = self._plan(_load(sensed, self.task))
        except SimError:
            if arm is None:
                raise
            steps = ()
        if steps or arm is None:
            return steps
        # No plan goes on from the held flap: take the text's otherwise-branch as the planner's
        # protocol asks ("if the ROI is still not visible, the gripper releases the tissue"), then
        # plan again from what is sensed, with the point among the tried ones.
        from core.planning import PlanStep

        self._execute(
            PlanStep(0, "release", arm, ("tissue",), _sentence_of(self.doc, "release")), note="ROI still not visible"
        )
        if self._done():
            return ()
        sensed = self._sensed_scenario()
        if self.recorder is not None:
            self.recorder.text(self.recorder.paths.sensing, f"re-plan {self.replans} from {sensed.get('state')}")
        return self._plan(_load(sensed, self.task))

    def _sensed_scenario(self) -> dict[str, Any]:
        base = self.scenario.to_json()
        base.pop("state", None)
        return self.world.sensed_scenario(base)

    def _not_reached(self, why: str) -> str:
        if self.task == "tissue":
            return f"{why}: the ROI is not visible (exposure {self.world.exposure():.0%})"  # type: ignore[attr-defined]
        home = self.world.rings_home()  # type: ignore[attr-defined]
        missing = [c for c, ok in home.items() if not ok]
        return f"{why}: the {', '.join(missing)} ring(s) are not on their pegs"

    def _execute(self, step: Any, note: str = "") -> None:
        w = self.world
        index = len(self.trace) + 1
        action, agent, args = str(step.action), step.agent, tuple(str(a) for a in step.args)
        label = f"{action}({', '.join([agent or 'Agent', *args])})" + (f" [{note}]" if note else "")
        self._total = max(self._total, index)
        if self.progress is not None:
            self.progress(index - 1, self._total, label)
        sentence = getattr(step, "sentence", None)
        if self.recorder is not None:
            text = _sentence_text(self.doc, sentence)
            src = f" — sentence {sentence}: {text}" if sentence is not None else ""
            self.recorder.step(w.time, f"step {index}: {label}{src}", _template(self.doc, sentence, action, agent))
        start = w.time
        try:
            outcome = primitive(w, self.task, action)(agent, args)
        except SimError as exc:
            raise SimError(f"step {index} {label}: {exc}") from None
        sensed = w.sense()
        self.trace.append(StepRecord(index, action, agent, args, sentence, start, w.time, outcome, sensed))
        if self.recorder is not None:
            self.recorder.text(self.recorder.paths.sensing, f"after step {index}: {outcome}")
        if self.progress is not None:
            self.progress(index, self._total, label)


def simulate(
    doc: Any,
    task: str,
    scn: Any,
    program: str = "templates",
    rrd: str | Path | None = None,
    images: bool = False,
    progress: Progress | None = None,
    timeout: float = 30.0,
    wall_budget_s: float = 300.0,
    max_replans: int | None = None,
) -> SimResult:
    """Plan ``task`` for scenario ``scn`` (path, dict or loaded scenario) and run it in MuJoCo."""
    wall0, cpu0 = time.perf_counter(), time.process_time()
    world: World | None = None
    recorder: Any = None
    executor: Executor | None = None
    reason: str | None = None
    success = False
    rrd_path = None if rrd is None else str(rrd)
    try:
        if task not in TASKS:
            raise SimError(f"unknown task {task!r} (choose peg or tissue)")
        scenario = _load(scn, task)
        data = scenario.to_json()
        world = PegWorld(data, wall_budget_s) if task == "peg" else TissueWorld(data, wall_budget_s)
        if rrd_path is not None:
            if images:
                os.environ.setdefault("MUJOCO_GL", "egl")
            from sim.recording import Recorder

            Path(rrd_path).parent.mkdir(parents=True, exist_ok=True)
            recorder = Recorder(rrd_path, world.model, images=images, name=str(data.get("name", "")))
            rec = recorder
            world.observers.append(lambda w: rec.frame(w.data, w.scalars()))
            recorder.frame(world.data, world.scalars())
        limit = max_replans if max_replans is not None else (3 if task == "peg" else int(data.get("n", 5)) ** 2)
        executor = Executor(doc, task, scenario, world, program, timeout, limit, recorder, progress)
        world.reset_clock()
        executor.run()
        success = world.success()
        if not success:
            reason = executor._not_reached("the run ended")
    except SimError as exc:
        reason = str(exc)
    except OSError as exc:
        reason = f"cannot write the recording: {exc}"
    exposure = world.exposure() if isinstance(world, TissueWorld) else None
    if recorder is not None:
        summary = "success" if success else f"failed: {reason}"
        recorder.text(recorder.paths.outcome, summary, level="INFO" if success else "ERROR")
        recorder.close()
    elif rrd_path is not None and reason is not None:
        from sim.recording import write_failure

        try:
            write_failure(rrd_path, reason)
        except OSError as exc:
            reason += f" (and the recording could not be written: {exc})"
    if success and reason is None and exposure is not None:
        reason = f"ROI exposure {exposure:.0%}"
    trace = tuple(executor.trace) if executor is not None else ()
    return SimResult(
        success=success,
        steps=len(trace),
        replans=executor.replans if executor is not None else 0,
        sim_time_s=world.time if world is not None else 0.0,
        wall_s=time.perf_counter() - wall0,
        exposure=exposure,
        rrd=rrd_path,
        reason=reason,
        task=task,
        trace=trace,
        plan_s=executor.plan_s if executor is not None else 0.0,
        cpu_s=time.process_time() - cpu0,
        plan_cpu_s=executor.plan_cpu_s if executor is not None else 0.0,
    )
