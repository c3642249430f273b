"""Which motion primitive each action of the plan vocabulary runs, per domain: data, not branches.

The canonical actions come from the domain profile (synonyms such as *attain* are already mapped to
*reach* by the pipeline); the few extra names here are the planner's or the text's variants.
Each value names a ``do_<primitive>`` method of the domain's world (:mod:`sim.peg`,
:mod:`sim.tissue`), which drives the mocap grippers through the physics.
"""

from __future__ import annotations

from collections.abc import Callable

from sim.world import SimError

PRIMITIVES: dict[str, dict[str, str]] = {
    "peg": {
        "identify": "identify",
        "locate": "identify",
        "select": "identify",
        "find": "identify",
        "reach": "reach",
        "approach": "reach",
        "grasp": "grasp",
        "grab": "grasp",
        "hold": "grasp",
        "extract": "extract",
        "lift": "extract",
        "raise": "extract",
        "transfer": "transfer",
        "handover": "transfer",
        "hand_over": "transfer",
        "pass": "transfer",
        "place": "place",
        "put": "place",
        "open": "open",
        "release": "open",
        "drop": "open",
        "close": "close",
        "move": "move",
        "go": "move",
        "return": "move",
        "wait": "wait",
        "repeat": "repeat",
    },
    "tissue": {
        "select": "select",
        "identify": "select",
        "choose": "select",
        "locate": "locate",
        "reach": "reach",
        "approach": "reach",
        "grasp": "grasp",
        "grab": "grasp",
        "hold": "grasp",
        "lift": "lift",
        "raise": "lift",
        "retract": "lift",
        "pull": "lift",
        "move": "move",
        "release": "release",
        "open": "release",
        "drop": "release",
        "wait": "wait",
        "repeat": "repeat",
    },
}

Primitive = Callable[[str | None, tuple[str, ...]], str]


def primitive(world: object, task: str, action: str) -> Primitive:
    """The bound primitive of ``world`` for ``action``; SimError if the domain has none."""
    name = PRIMITIVES.get(task, {}).get(action)
    method = getattr(world, f"do_{name}", None) if name else None
    if method is None:
        known = ", ".join(sorted(PRIMITIVES.get(task, {})))
        raise SimError(f"no motion primitive for the action {action!r} in the {task} domain (known: {known})")
    return method  # type: ignore[no-any-return]
