"""The planner's geometric model of tissue retraction: what lifting a grasp point does.

The planner cannot see under the flap, so it predicts. Lifting the flap at a point raises a
patch around it: the higher the lift, the wider the patch, and the region of interest becomes
visible once it lies within that patch. Attachment points (APs) hold the flap down, so lifting near
one reaches the force limit early. Moving the lifted point toward the flap's centre widens the
patch by a fixed amount. The simulation senses real visibility; when the prediction was wrong it
adds the point to ``state.tried`` and asks for a new plan.

Both the ASP facts (:mod:`core.planning.facts`) and the plain-Python validator read these numbers,
so the two can never disagree about the model.
"""

from __future__ import annotations

import math

from core.planning.scenario import MAX_HEIGHT, Cell, TissueScenario

FAR_FROM_APS = 0.2  # a point this far from every AP may be grasped
PATCH_PER_LEVEL = 0.12  # patch radius gained per lift level
MOVE_GAIN = 0.15  # extra patch radius from moving the lifted point toward the centre
FORCE_BASE = 0.05  # force limit at level h when the nearest AP is closer than FORCE_BASE + 0.1 h
FORCE_PER_LEVEL = 0.1


def ap_distance(scn: TissueScenario, c: Cell) -> float:
    x, y = scn.centre(c)
    return min(math.hypot(x - ax, y - ay) for ax, ay in scn.aps)


def roi_distance(scn: TissueScenario, c: Cell) -> float:
    x, y = scn.centre(c)
    return math.hypot(x - scn.roi.x, y - scn.roi.y)


def eligible(scn: TissueScenario, c: Cell) -> bool:
    """Far enough from the APs to be grasped at all."""
    return ap_distance(scn, c) >= FAR_FROM_APS


def force_level(scn: TissueScenario, c: Cell) -> int | None:
    """The lift level at which the force limit is reached at this point, None if never (<= MAX_HEIGHT)."""
    d = ap_distance(scn, c)
    for h in range(1, MAX_HEIGHT + 1):
        if d < FORCE_BASE + FORCE_PER_LEVEL * h:
            return h
    return None


def visible_after(scn: TissueScenario, c: Cell, height: int, moved: bool) -> bool:
    """Whether the model predicts the ROI visible with the flap lifted at ``c`` to ``height``."""
    if height <= 0:
        return False
    patch = PATCH_PER_LEVEL * height + (MOVE_GAIN if moved else 0.0)
    return roi_distance(scn, c) + 0.5 * scn.roi.r <= patch


def vis_level(scn: TissueScenario, c: Cell, moved: bool) -> int | None:
    """The lowest lift level at which the ROI is predicted visible, None if never."""
    return next((h for h in range(1, MAX_HEIGHT + 1) if visible_after(scn, c, h, moved)), None)


def sensed_vis_level(scn: TissueScenario, c: Cell, moved: bool) -> int | None:
    """:func:`vis_level` corrected by what was sensed: if the scenario's state holds the flap at
    ``c`` at some height with the ROI sensed hidden, the model was wrong there, so visibility at
    this point needs at least one level more than that height (for the sensed ``moved``, and also
    unmoved when the sensed flap was moved: moving only ever widens the patch)."""
    v = vis_level(scn, c, moved)
    g = scn.grasp
    refuted = g is not None and not scn.visible and g.point == c and (g.moved == moved or g.moved)
    if v is not None and g is not None and refuted and v <= g.height:
        return g.height + 1 if g.height + 1 <= MAX_HEIGHT else None
    return v


def sensed_visible_after(scn: TissueScenario, c: Cell, height: int, moved: bool) -> bool:
    """:func:`visible_after` corrected by the sensed state (see :func:`sensed_vis_level`)."""
    v = sensed_vis_level(scn, c, moved)
    return v is not None and height >= v


def select_order(scn: TissueScenario) -> list[Cell]:
    """The camera's order of choice for "a grasping point far from the attachment points": only
    points far enough from every AP, the one nearest the ROI it must uncover first (ties by
    position)."""
    pts = [c for c in scn.cells() if eligible(scn, c)]
    return sorted(pts, key=lambda c: (round(roi_distance(scn, c), 9), c))


def solvable(scn: TissueScenario) -> bool:
    """Some eligible, untried point is predicted to expose the ROI."""
    for c in select_order(scn):
        if c in scn.tried:
            continue
        f = force_level(scn, c)
        top = min(MAX_HEIGHT, f) if f is not None else MAX_HEIGHT
        if any(visible_after(scn, c, h, m) for h in range(1, top + 1) for m in (False, True)):
            return True
    return False
