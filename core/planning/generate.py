"""Seeded scenario suites with the make-up of the original study.

Peg transfer (100 scenarios): 19 with one ring, 30 with two, 22 with three, 29 with four; 84
with at least one ring on a grey peg (to extract) and 80 that need a transfer (a ring that the
arm that reaches it cannot bring to its peg). For another count the same proportions are kept.
Tissue retraction: N x N grasp points, attachment points on the rim of the flap, a hidden ROI
under it that the planner's flap model can expose from some grasp point, and a split of the
flap between the arms.
"""

from __future__ import annotations

import json
import random
from pathlib import Path
from typing import Any

from core.planning import tissue_model as tm
from core.planning.scenario import COLOURS, GRIPPER_ARMS, PegScenario, TissueScenario, load_scenario

RING_MAKEUP = {1: 19, 2: 30, 3: 22, 4: 29}
EXTRACT_SHARE = 84 / 100
TRANSFER_SHARE = 80 / 100
REGIONS = (("first_arm",), ("second_arm",), ("first_arm", "second_arm"))
GREY_PEGS = tuple(f"grey_{k}" for k in range(1, 5))


def _apportion(count: int, shares: dict[int, int]) -> list[int]:
    """Largest-remainder apportionment of ``count`` over the keys of ``shares``."""
    total = sum(shares.values())
    raw = {k: count * v / total for k, v in shares.items()}
    n = {k: int(r) for k, r in raw.items()}
    for k in sorted(raw, key=lambda k: raw[k] - n[k], reverse=True)[: count - sum(n.values())]:
        n[k] += 1
    return [k for k in shares for _ in range(n[k])]


def holding_arm(reach: tuple[str, ...]) -> str:
    """The arm the procedure sends to a ring: the first arm if it reaches it, else the second."""
    return "first_arm" if "first_arm" in reach else "second_arm"


def needs_transfer(scn: PegScenario) -> bool:
    def peg_reach(colour: str) -> tuple[str, ...]:
        p = scn.peg(colour)
        return p.reach if p is not None else ()

    return any(holding_arm(r.reach) not in peg_reach(r.color) for r in scn.rings)


def needs_extract(scn: PegScenario) -> bool:
    return any(r.at.startswith("grey") for r in scn.rings)


def _peg_one(rng: random.Random, name: str, seed: int, k: int, extract: bool, transfer: bool) -> dict[str, Any]:
    while True:
        pegs = [{"id": c, "color": c, "reach": list(rng.choice(REGIONS))} for c in COLOURS]
        pegs += [{"id": g, "color": "grey", "reach": list(rng.choice(REGIONS))} for g in GREY_PEGS]
        reach = {p["id"]: tuple(p["reach"]) for p in pegs}
        colours = rng.sample(COLOURS, k)
        free_grey = list(GREY_PEGS)
        rng.shuffle(free_grey)
        rings = []
        for c in colours:
            if free_grey and rng.random() < (0.6 if extract else 0.0):
                at = free_grey.pop()
                r_reach = reach[at]
            else:
                at = "board"
                r_reach = rng.choice(REGIONS)
            rings.append({"color": c, "at": at, "reach": list(r_reach)})
        data = {"task": "peg", "name": name, "seed": seed, "pegs": pegs, "rings": rings}
        scn = load_scenario(data)
        assert isinstance(scn, PegScenario)
        if needs_extract(scn) == extract and needs_transfer(scn) == transfer:
            return data


def peg_suite(count: int = 100, seed: int = 0) -> list[dict[str, Any]]:
    rng = random.Random(seed)
    rings = _apportion(count, RING_MAKEUP)
    n_extract = round(count * EXTRACT_SHARE)
    n_transfer = round(count * TRANSFER_SHARE)
    extract = [True] * n_extract + [False] * (count - n_extract)
    transfer = [True] * n_transfer + [False] * (count - n_transfer)
    rng.shuffle(rings)
    rng.shuffle(extract)
    rng.shuffle(transfer)
    out = []
    for i in range(count):
        s = seed * 100_000 + i
        out.append(_peg_one(random.Random(s), f"peg-{i:03d}", s, rings[i], extract[i], transfer[i]))
    return out


def _tissue_one(rng: random.Random, name: str, seed: int, n: int) -> dict[str, Any]:
    while True:
        aps = []
        for _ in range(rng.randint(3, 6)):
            edge = rng.randrange(4)
            u, inset = rng.random(), rng.uniform(0.0, 0.08)
            aps.append([(u, inset), (u, 1 - inset), (inset, u), (1 - inset, u)][edge])
        roi = {"x": rng.uniform(0.2, 0.8), "y": rng.uniform(0.2, 0.8), "r": rng.uniform(0.08, 0.16)}
        split = rng.uniform(0.4, 0.7)
        cells = [(i, j) for i in range(n) for j in range(n)]
        first = [list(c) for c in cells if (c[0] + 0.5) / n <= split + 0.1]
        second = [list(c) for c in cells if (c[0] + 0.5) / n >= split - 0.1]
        data = {
            "task": "tissue",
            "name": name,
            "seed": seed,
            "n": n,
            "aps": [[round(x, 4), round(y, 4)] for x, y in aps],
            "roi": {k: round(v, 4) for k, v in roi.items()},
            "reach": {"first_arm": first, "second_arm": second},
            "state": {"tried": [], "visible": False},
        }
        scn = load_scenario(data)
        assert isinstance(scn, TissueScenario)
        if tm.solvable(scn):
            return data


def tissue_suite(count: int = 100, seed: int = 0, sizes: tuple[int, ...] = (5,)) -> list[dict[str, Any]]:
    """``count`` contexts for every N in ``sizes``."""
    out = []
    for n in sizes:
        for i in range(count):
            s = seed * 100_000 + n * 1000 + i
            tag = f"n{n}" if len(sizes) == 1 else f"n{n:02d}"
            out.append(_tissue_one(random.Random(s), f"tissue-{tag}-{i:03d}", s, n))
    return out


def write_suite(scenarios: list[dict[str, Any]], out: str | Path) -> list[Path]:
    d = Path(out)
    d.mkdir(parents=True, exist_ok=True)
    paths = []
    for data in scenarios:
        p = d / f"{data['name']}.json"
        p.write_text(json.dumps(data, indent=None, separators=(",", ":")) + "\n", encoding="utf-8")
        paths.append(p)
    return paths


__all__ = ["peg_suite", "tissue_suite", "write_suite", "needs_transfer", "needs_extract", "holding_arm", "GRIPPER_ARMS"]
