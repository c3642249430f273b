"""Solving with Clingo under a wall-clock budget.

The expert program is a search problem, solved incrementally (:func:`solve_incremental`): ``base``
once, then ``step(t)`` and ``check(t)`` for t = 0, 1, 2, ... with ``query(t)`` true at the current
horizon only, until a model exists, the horizon bound is reached, or time runs out.

The template program is deterministic and every one of its ground calls is stratified, so
:func:`solve_flow` lets the grounder compute it step by step (``step(t)``, then ``state(t)`` and
``decide(t)`` together: two ground calls a step), reads ``done(t)``/``acted(t)`` from the symbolic
atoms, and solves once, at the end. Grounding cost is per non-ground rule and ground call, far
more than per ground instance, which is why the encodings keep per-step rules few and generic.

A watchdog thread calls ``Control.interrupt`` at the deadline, so that the budget holds inside one
hard search (synchronous solve calls cost far less than ``solve(async_=True)`` + ``wait`` for the
many tiny solves of a horizon loop); grounding is checked between steps. Model symbols are copied
out inside ``on_model``.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Literal

import clingo

Status = Literal["found", "unsatisfiable", "timeout"]


@dataclass
class SolveOutcome:
    status: Status
    horizon: int
    symbols: tuple[clingo.Symbol, ...] = ()
    ground_s: float = 0.0  # wall time inside Control.ground
    solve_s: float = 0.0  # Clingo's own solve time, summed over the horizon's solve calls
    clingo_total_s: float = 0.0  # Clingo's summary.times.total
    solve_calls: int = 0
    atoms: int = 0
    rules: int = 0
    dead_at: int | None = None  # horizon at which the liveness probe found the flow stuck
    control: clingo.Control | None = field(default=None, repr=False)


def _float(stats: object, *keys: str) -> float:
    try:
        v: object = stats
        for k in keys:
            v = v[k]  # type: ignore[index]
        return float(v)  # type: ignore[arg-type]
    except (KeyError, TypeError, ValueError):
        return 0.0


class _Watchdog(threading.Thread):
    """Interrupts the solver once the deadline has passed (repeatedly, until stopped), so that a
    synchronous solve call never outlives the budget; synchronous calls are much cheaper than
    asynchronous ones for the many small solves of an incremental horizon."""

    def __init__(self, ctl: clingo.Control, deadline: float):
        super().__init__(daemon=True)
        self.ctl = ctl
        self.deadline = deadline
        self.done = threading.Event()

    def run(self) -> None:
        while not self.done.wait(max(0.0, self.deadline - time.perf_counter())):
            self.ctl.interrupt()
            if self.done.wait(0.05):
                break

    def stop(self) -> None:
        self.done.set()
        self.join()


def _ground_base(facts: str, program: str, options: Sequence[str]) -> tuple[clingo.Control, SolveOutcome]:
    """A control with the scenario facts and the program added and ``base`` grounded (and timed)."""
    ctl = clingo.Control(["--warn=none", *options])
    ctl.add("base", [], facts)
    ctl.add("base", [], program)
    out = SolveOutcome("unsatisfiable", 0)
    t0 = time.perf_counter()
    ctl.ground([("base", [])])
    out.ground_s += time.perf_counter() - t0
    return ctl, out


def _finish(out: SolveOutcome, ctl: clingo.Control, status: Status, found: list[tuple[clingo.Symbol, ...]]) -> None:
    """Record the final status, the last model and Clingo's own statistics in ``out``."""
    out.status = status
    if status == "found" and found:
        out.symbols = found[-1]
    # with no solve call Clingo's summary times are not set: the "total" read about 1.8e9 s
    out.clingo_total_s = _float(ctl.statistics, "summary", "times", "total") if out.solve_calls else 0.0
    out.atoms = int(_float(ctl.statistics, "problem", "lp", "atoms"))
    out.rules = int(_float(ctl.statistics, "problem", "lp", "rules"))


def solve_incremental(
    program: str,
    facts: str,
    max_horizon: int,
    timeout: float,
    *,
    liveness_every: int = 0,
    keep_control: bool = False,
    on_step: Callable[[int], None] | None = None,
    options: Sequence[str] = (),
    parts: Sequence[str] = ("step",),
    start_parts: Sequence[str] = (),
) -> SolveOutcome:
    """Solve ``program`` + ``facts`` incrementally. ``parts`` are the program parts of one time step,
    each grounded in its own call (in order; ``check(t)`` goes with the last); ``start_parts``
    (no parameter) are grounded once, at t = 0, right before the last part. ``liveness_every``
    > 0 probes every k horizons whether ``live(t)`` can still hold (template program), and stops
    early when it cannot."""
    deadline = time.perf_counter() + timeout
    ctl, out = _ground_base(facts, program, options)
    found: list[tuple[clingo.Symbol, ...]] = []

    def on_model(model: clingo.Model) -> None:
        found.append(tuple(model.symbols(shown=True)))

    def run(assumptions: list[tuple[clingo.Symbol, bool]] | None = None) -> str:
        if time.perf_counter() >= deadline:
            return "timeout"
        result = ctl.solve(on_model=on_model, assumptions=assumptions or [])  # type: ignore[arg-type]
        out.solve_s += _float(ctl.statistics, "summary", "times", "solve")
        out.solve_calls += 1
        if result.interrupted:
            return "timeout"
        return "sat" if result.satisfiable else "unsat"

    watchdog = _Watchdog(ctl, deadline)
    watchdog.start()
    status: Status = "unsatisfiable"
    for t in range(max_horizon + 1):
        if time.perf_counter() >= deadline:
            status = "timeout"
            break
        if on_step is not None:
            on_step(t)
        t0 = time.perf_counter()
        for part in parts[:-1]:
            ctl.ground([(part, [clingo.Number(t)])])
        if t == 0:
            for part in start_parts:
                ctl.ground([(part, [])])
        ctl.ground([(parts[-1], [clingo.Number(t)]), ("check", [clingo.Number(t)])])
        out.ground_s += time.perf_counter() - t0
        if t > 0:
            ctl.release_external(clingo.Function("query", [clingo.Number(t - 1)]))
        ctl.assign_external(clingo.Function("query", [clingo.Number(t)]), True)
        out.horizon = t
        r = run()
        if r == "sat":
            status = "found"
            break
        if r == "timeout":
            status = "timeout"
            break
        if liveness_every and t > 0 and t % liveness_every == 0:
            ctl.assign_external(clingo.Function("query", [clingo.Number(t)]), False)
            r = run([(clingo.Function("live", [clingo.Number(t)]), True)])
            ctl.assign_external(clingo.Function("query", [clingo.Number(t)]), True)
            if r == "timeout":
                status = "timeout"
                break
            if r == "unsat":
                out.dead_at = t
                break
    watchdog.stop()
    _finish(out, ctl, status, found)
    if keep_control:
        out.control = ctl
    return out


def _lookup(ctl: clingo.Control, name: str, t: int) -> bool | None:
    """Whether ``name(t)`` is a fact (True), absent (False), or undecided by the grounder (None)."""
    a = ctl.symbolic_atoms[clingo.Function(name, [clingo.Number(t)])]
    if a is None:
        return False
    return True if a.is_fact else None


def solve_flow(
    program: str,
    facts: str,
    max_horizon: int,
    timeout: float,
    *,
    groups: Sequence[Sequence[str]] = (("step",), ("state", "decide")),
    start_parts: Sequence[str] = ("start",),
) -> SolveOutcome:
    """Run a deterministic (stratified) flow program step by step: the grounder computes each
    step's state as facts, so no solve call is needed per horizon. ``groups`` are the ground
    calls of one step, in order, each a list of parts grounded together (``start_parts`` go with
    the last group at t = 0); every call must be
    stratified on its own. After step t's parts are
    grounded, ``done(t)`` and ``acted(t)`` are looked up: ``done(t)`` a fact means the plan is
    complete (one solve confirms the plan and yields the model; ``check(t)`` is grounded first only
    when ``done(t)`` is undecided); ``acted(t)`` absent (t > 0) means
    the flow stopped (nothing can happen any more), so there is no plan. Should the grounder leave
    either undecided (a program that is not stratified), the step falls back to a solve call with
    ``query(t)``, as in :func:`solve_incremental`. The control is kept for explanations."""
    deadline = time.perf_counter() + timeout
    ctl, out = _ground_base(facts, program, ())
    found: list[tuple[clingo.Symbol, ...]] = []

    def on_model(model: clingo.Model) -> None:
        found.append(tuple(model.symbols(shown=True)))

    watchdog = _Watchdog(ctl, deadline)
    watchdog.start()
    status: Status = "unsatisfiable"

    def solve_at(t: int, settled: bool) -> str:
        # the goal check of horizon t is grounded only when it is asked, and not at all when the
        # grounder already settled done(t) as a fact (the constraint could not fail): the one
        # solve then just confirms the program and yields the plan
        if not settled:
            t0 = time.perf_counter()
            ctl.ground([("check", [clingo.Number(t)])])
            out.ground_s += time.perf_counter() - t0
            ctl.assign_external(clingo.Function("query", [clingo.Number(t)]), True)
        result = ctl.solve(on_model=on_model)  # type: ignore[arg-type]
        out.solve_s += _float(ctl.statistics, "summary", "times", "solve")
        out.solve_calls += 1
        if result.interrupted:
            return "timeout"
        if result.satisfiable:
            return "sat"
        if not settled:
            ctl.release_external(clingo.Function("query", [clingo.Number(t)]))
        return "unsat"

    for t in range(max_horizon + 1):
        if time.perf_counter() >= deadline:
            status = "timeout"
            break
        t0 = time.perf_counter()
        num = [clingo.Number(t)]
        for group in groups[:-1]:
            ctl.ground([(part, num) for part in group])
        last = [(part, num) for part in groups[-1]]
        last += [(part, []) for part in (start_parts if t == 0 else ())]
        ctl.ground(last)
        out.ground_s += time.perf_counter() - t0
        out.horizon = t
        done = _lookup(ctl, "done", t)
        acted = True if t == 0 else _lookup(ctl, "acted", t)
        if done is False and acted is False:
            break  # the flow stopped before the goal
        if done is False and acted is True:
            continue
        r = solve_at(t, done is True)
        if r == "sat":
            status = "found"
            break
        if r == "timeout":
            status = "timeout"
            break
        if acted is False:
            break
    watchdog.stop()
    _finish(out, ctl, status, found)
    out.control = ctl
    return out


def solve_relaxed(ctl: clingo.Control, horizon: int, timeout: float) -> tuple[clingo.Symbol, ...] | None:
    """One model of the program with the goal switched off at ``horizon`` (for explanations)."""
    ctl.assign_external(clingo.Function("query", [clingo.Number(horizon)]), False)
    found: list[tuple[clingo.Symbol, ...]] = []

    def on_model(model: clingo.Model) -> None:
        found.append(tuple(model.symbols(atoms=True)))

    with ctl.solve(on_model=on_model, async_=True) as handle:  # type: ignore[call-overload]
        if not handle.wait(max(timeout, 0.01)):
            handle.cancel()
            handle.wait()
            return None
    return found[-1] if found else None
