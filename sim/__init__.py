"""MuJoCo simulation of the benchmark tasks: plans executed with sensing and re-planning, recorded to Rerun.

``simulate(doc, task, scenario, ...)`` returns a :class:`SimResult`. Offscreen camera images use
EGL (software rendering here); the default is set before MuJoCo is first imported.
"""

import os

os.environ.setdefault("MUJOCO_GL", "egl")

from sim.executor import simulate  # noqa: E402
from sim.result import SimResult, StepRecord  # noqa: E402

__all__ = ["simulate", "SimResult", "StepRecord"]
