"""The outcome of one simulated run: what ``automate simulate`` prints and the editor shows."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True)
class StepRecord:
    """One executed plan step: what was asked, when, and what the world looked like after it."""

    index: int  # 1-based over the whole run (across re-plans)
    action: str
    agent: str | None
    args: tuple[str, ...]
    sentence: int | None
    start_s: float
    end_s: float
    outcome: str  # what the primitive reports, e.g. "first_arm holds the red ring"
    sensed: dict[str, Any] = field(default_factory=dict, compare=False)


@dataclass(frozen=True)
class SimResult:
    success: bool
    steps: int  # plan steps executed (across re-plans)
    replans: int  # planner calls after the first one
    sim_time_s: float
    wall_s: float
    exposure: float | None  # tissue: final ROI exposure in [0, 1]; peg: None
    rrd: str | None
    reason: str | None = None  # why it failed, or a short summary of why it succeeded
    plan_s: float = 0.0  # wall time spent in the planner (part of wall_s)
    cpu_s: float = 0.0  # CPU time of the whole run (this process), planner included
    plan_cpu_s: float = 0.0  # CPU time spent in the planner
    task: str = ""
    trace: tuple[StepRecord, ...] = ()

    @property
    def real_time_factor(self) -> float:
        """Simulated seconds per wall second of simulation (planner time left out)."""
        sim_wall = self.wall_s - self.plan_s
        return self.sim_time_s / sim_wall if sim_wall > 0 else 0.0

    @property
    def cpu_real_time_factor(self) -> float:
        """Simulated seconds per CPU second of simulation: the figure unaffected by other load."""
        cpu = self.cpu_s - self.plan_cpu_s
        return self.sim_time_s / cpu if cpu > 0 else 0.0

    def to_json(self) -> dict[str, Any]:
        return {
            "success": self.success,
            "steps": self.steps,
            "replans": self.replans,
            "sim_time_s": round(self.sim_time_s, 3),
            "wall_s": round(self.wall_s, 3),
            "exposure": None if self.exposure is None else round(self.exposure, 4),
            "rrd": self.rrd,
            "reason": self.reason,
        }
