"""Logging a simulation run to a Rerun ``.rrd`` file: static geometry once, then poses over time.

One :class:`Recorder` per run, with an explicit ``rr.RecordingStream`` (never the global one, so
runs in threads or in a benchmark never mix), saving to a file before anything is logged. Every
moving body's pose goes on the ``sim_time`` timeline; the plan, the LTL template of the running
step and the outcome are text logs; gripper opening, lift height, force and ROI exposure are
scalars. All entity paths live in :class:`EntityPaths`, which the tests read too.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import mujoco
import numpy as np
import rerun as rr

IMAGE_EVERY_S = 0.2  # camera frames, when asked for (software rendering costs ~40 ms a frame)


@dataclass(frozen=True)
class EntityPaths:
    world: str = "world"
    flap: str = "world/flap"
    plan: str = "plan/steps"  # one TextLog per step, at the time the step starts
    ltl: str = "plan/ltl"  # the LTL template of the running step
    outcome: str = "plan/outcome"  # the end of the run: success, or the reason it stopped
    sensing: str = "sensing"  # what the executor sensed after each step (TextLog)
    scalars: str = "scalars"  # scalars/<name>
    camera: str = "camera/image"
    timeline: str = "sim_time"

    def body(self, name: str) -> str:
        return f"{self.world}/{name}"

    def scalar(self, name: str) -> str:
        return f"{self.scalars}/{name}"


PATHS = EntityPaths()


def _xyzw(wxyz: np.ndarray) -> list[float]:
    return [float(wxyz[1]), float(wxyz[2]), float(wxyz[3]), float(wxyz[0])]


def _rgba(rgba: np.ndarray) -> list[int]:
    return [int(round(255 * float(c))) for c in rgba]


class Recorder:
    """Writes one run to ``path``; call :meth:`frame` as the simulation advances."""

    def __init__(self, path: str | Path, model: mujoco.MjModel, images: bool = False, name: str = "") -> None:
        self.path = str(path)
        self.model = model
        self.paths = PATHS
        self.rec = rr.RecordingStream("automate", recording_id=name or None)
        self.rec.save(self.path)
        self.images = images
        self.frames = 0
        self._next_image = 0.0
        self._renderer: Any = None
        self._moving = [b for b in range(1, model.nbody) if model.body_mocapid[b] >= 0 or model.body_dofnum[b] > 0]
        self._flex_bodies = {int(b) for b in model.flex_vertbodyid} if model.nflex else set()
        self._log_static()

    # -- static geometry --------------------------------------------------------------------------
    def _log_static(self) -> None:
        m = self.model
        for g in range(m.ngeom):
            body = int(m.geom_bodyid[g])
            if body in self._flex_bodies and body != 0:
                continue  # flex vertex bodies are drawn as the flap mesh
            name = m.geom(g).name or f"geom{g}"
            parent = self.paths.body(m.body(body).name or f"body{body}") if body else self.paths.world
            entity = f"{parent}/{name}"
            size, pos, quat, rgba = m.geom_size[g], m.geom_pos[g], m.geom_quat[g], m.geom_rgba[g]
            kind = int(m.geom_type[g])
            colour = _rgba(rgba)
            q = rr.Quaternion(xyzw=_xyzw(quat))
            if kind == mujoco.mjtGeom.mjGEOM_BOX:
                arch: Any = rr.Boxes3D(
                    half_sizes=[size], centers=[pos], quaternions=[q], colors=[colour], fill_mode="solid"
                )
            elif kind == mujoco.mjtGeom.mjGEOM_PLANE:
                half = [size[0] or 0.2, size[1] or 0.2, 0.0005]
                arch = rr.Boxes3D(half_sizes=[half], centers=[pos], colors=[colour], fill_mode="solid")
            elif kind == mujoco.mjtGeom.mjGEOM_CYLINDER:
                arch = rr.Cylinders3D(
                    lengths=[2 * size[1]], radii=[size[0]], centers=[pos], quaternions=[q], colors=[colour]
                )
            elif kind == mujoco.mjtGeom.mjGEOM_CAPSULE:
                mat = np.zeros(9)
                mujoco.mju_quat2Mat(mat, quat)
                start = pos - mat.reshape(3, 3) @ np.array([0.0, 0.0, size[1]])
                arch = rr.Capsules3D(
                    lengths=[2 * size[1]], radii=[size[0]], translations=[start], quaternions=[q], colors=[colour]
                )
            elif kind in (mujoco.mjtGeom.mjGEOM_SPHERE, mujoco.mjtGeom.mjGEOM_ELLIPSOID):
                half = [size[0]] * 3 if kind == mujoco.mjtGeom.mjGEOM_SPHERE else list(size)
                arch = rr.Ellipsoids3D(half_sizes=[half], centers=[pos], quaternions=[q], colors=[colour])
            else:
                continue
            self.rec.log(entity, arch, static=True)
        if m.nflex:
            self._flex_faces = np.array(m.flex_elem[: 3 * int(m.flex_elemnum[0])]).reshape(-1, 3)
            self._flex_colour = _rgba(m.flex_rgba[0])

    # -- per frame --------------------------------------------------------------------------------
    def frame(self, data: mujoco.MjData, scalars: dict[str, float] | None = None) -> None:
        m = self.model
        self.rec.set_time(self.paths.timeline, duration=float(data.time))
        for b in self._moving:
            if b in self._flex_bodies:
                continue
            self.rec.log(
                self.paths.body(m.body(b).name or f"body{b}"),
                rr.Transform3D(translation=data.xpos[b], quaternion=rr.Quaternion(xyzw=_xyzw(data.xquat[b]))),
            )
        if m.nflex:
            verts = np.array(data.flexvert_xpos[: int(m.flex_vertnum[0])])
            self.rec.log(
                self.paths.flap,
                rr.Mesh3D(vertex_positions=verts, triangle_indices=self._flex_faces, albedo_factor=self._flex_colour),
            )
        for name, value in (scalars or {}).items():
            self.rec.log(self.paths.scalar(name), rr.Scalars([float(value)]))
        if self.images and data.time >= self._next_image:
            self._next_image = float(data.time) + IMAGE_EVERY_S
            self._log_image(data)
        self.frames += 1

    def _log_image(self, data: mujoco.MjData) -> None:
        if self._renderer is None:
            try:
                self._renderer = mujoco.Renderer(self.model, height=240, width=320)
            except Exception as exc:  # no GL on this machine: say so once, never fail the run
                self.images = False
                self.text(self.paths.outcome, f"camera images disabled: {exc}", level="WARN")
                return
        self._renderer.update_scene(data, camera="third_arm")
        self.rec.log(self.paths.camera, rr.Image(self._renderer.render()))

    # -- text -------------------------------------------------------------------------------------
    def text(self, entity: str, message: str, level: str = "INFO") -> None:
        self.rec.log(entity, rr.TextLog(message, level=level))

    def step(self, time_s: float, message: str, template: str | None) -> None:
        self.rec.set_time(self.paths.timeline, duration=time_s)
        self.text(self.paths.plan, message)
        if template:
            self.text(self.paths.ltl, template)

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        self.rec.flush()
        self.rec.disconnect()


def write_failure(path: str | Path, reason: str) -> None:
    """A recording for a run that never got a scene: it still says why it stopped."""
    rec = rr.RecordingStream("automate")
    rec.save(str(path))
    rec.set_time(PATHS.timeline, duration=0.0)
    rec.log(PATHS.outcome, rr.TextLog(f"failed: {reason}", level="ERROR"))
    rec.flush()
    rec.disconnect()


@dataclass(frozen=True)
class RecordingSummary:
    """What a saved recording holds, read back with the SDK's own reader."""

    entities: frozenset[str]
    static_entities: frozenset[str]
    time_points: int  # distinct sim_time values
    texts: dict[str, list[str]]  # entity -> TextLog texts, in time order

    def to_json(self) -> dict[str, Any]:
        return {
            "entities": sorted(self.entities),
            "static_entities": sorted(self.static_entities),
            "time_points": self.time_points,
            "texts": self.texts,
        }


def read_recording(path: str | Path) -> RecordingSummary:
    from rerun.chunk import RrdReader

    entities: set[str] = set()
    static: set[str] = set()
    times: set[int] = set()
    texts: dict[str, list[tuple[int, str]]] = {}
    for chunk in RrdReader(str(path)).stream():
        entity = str(chunk.entity_path)
        entities.add(entity)
        if chunk.is_static:
            static.add(entity)
        batch = chunk.to_record_batch()
        names = batch.schema.names
        stamps: list[int] = []
        if PATHS.timeline in names:
            col = batch.column(PATHS.timeline).cast("int64")
            stamps = [int(v) for v in col.to_pylist() if v is not None]
            times.update(stamps)
        if "TextLog:text" in names:
            rows = batch.column("TextLog:text").to_pylist()
            for k, row in enumerate(rows):
                for text in row if isinstance(row, list) else [row]:
                    if text is not None:
                        texts.setdefault(entity, []).append((stamps[k] if k < len(stamps) else 0, str(text)))
    ordered = {e: [t for _, t in sorted(v, key=lambda p: p[0])] for e, v in texts.items()}
    return RecordingSummary(frozenset(entities), frozenset(static), len(times), ordered)
