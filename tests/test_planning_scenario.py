"""Scenario files: what is accepted, the one-line errors for what is not, and the generated suites."""

from __future__ import annotations

import copy
import json
from collections import Counter
from pathlib import Path

import pytest

from core.planning import PegScenario, ScenarioError, TissueScenario, load_scenario, with_state
from core.planning import tissue_model as tm
from core.planning.generate import needs_extract, needs_transfer, peg_suite, tissue_suite

ROOT = Path(__file__).resolve().parents[1]

PEG = {
    "task": "peg",
    "name": "t",
    "seed": 1,
    "pegs": [{"id": c, "color": c, "reach": ["first_arm"]} for c in ("red", "green", "blue", "yellow")]
    + [{"id": "grey_1", "color": "grey", "reach": ["second_arm"]}],
    "rings": [{"color": "red", "at": "grey_1", "reach": ["second_arm"]}],
}


def bad(**change: object) -> dict:
    d = copy.deepcopy(PEG)
    d.update(change)
    return d


@pytest.mark.parametrize(
    ("data", "message"),
    [
        (
            bad(
                rings=[
                    {"color": "red", "at": "grey_1", "reach": ["second_arm"]},
                    {"color": "red", "at": "blue", "reach": ["first_arm"]},
                ]
            ),
            "the red ring is on two pegs (grey_1 and blue)",
        ),
        (bad(rings=[{"color": "purple", "at": "board", "reach": ["first_arm"]}]), "unknown colour 'purple'"),
        (bad(rings=[{"color": "red", "at": "grey_9", "reach": ["first_arm"]}]), "unknown peg 'grey_9'"),
        (bad(rings=[{"color": "red", "at": "board", "reach": ["third_arm"]}]), "bad reach 'third_arm'"),
        (bad(rings=[{"color": "red", "at": "board", "reach": []}]), '"reach" must be a non-empty list'),
        ({k: v for k, v in PEG.items() if k != "task"}, 'no "task"'),
        (bad(task="knot"), "unknown task 'knot'"),
    ],
)
def test_invalid_peg_scenarios_fail_with_one_line(data: dict, message: str) -> None:
    with pytest.raises(ScenarioError) as err:
        load_scenario(data)
    assert message in str(err.value)
    assert "\n" not in str(err.value)


def test_file_errors_name_the_file(tmp_path: Path) -> None:
    p = tmp_path / "s.json"
    p.write_text("{not json", encoding="utf-8")
    with pytest.raises(ScenarioError, match=r"s\.json: not valid JSON"):
        load_scenario(p)
    with pytest.raises(ScenarioError, match="no such scenario file"):
        load_scenario(tmp_path / "missing.json")


def test_task_mismatch_is_an_error() -> None:
    with pytest.raises(ScenarioError, match="not a tissue one"):
        load_scenario(PEG, task="tissue")


def test_sensed_state_replaces_the_rings() -> None:
    scn = load_scenario(PEG)
    later = with_state(scn, {"rings": [{"color": "red", "at": "board", "reach": ["first_arm"]}]})
    assert isinstance(later, PegScenario)
    assert later.current_rings[0].at == "board" and later.rings[0].at == "grey_1"


def test_tissue_state_and_bad_reach() -> None:
    d = tissue_suite(1, 0, (5,))[0]
    scn = load_scenario(d)
    assert isinstance(scn, TissueScenario) and not scn.visible
    d2 = json.loads(json.dumps(d))
    d2["reach"] = {"first_arm": [[0, 0]], "second_arm": []}
    with pytest.raises(ScenarioError, match="reachable by no arm"):
        load_scenario(d2)
    d2 = json.loads(json.dumps(d))
    d2["state"] = {"tried": [[9, 9]], "visible": False}
    with pytest.raises(ScenarioError, match="outside the 5x5 grid"):
        load_scenario(d2)


def test_peg_suite_has_the_study_make_up() -> None:
    scns = [load_scenario(d) for d in peg_suite(100, 0)]
    assert Counter(len(s.rings) for s in scns) == {1: 19, 2: 30, 3: 22, 4: 29}
    assert sum(needs_extract(s) for s in scns) == 84
    assert sum(needs_transfer(s) for s in scns) == 80
    assert peg_suite(5, 0) == peg_suite(5, 0)  # seeded


def test_committed_suites_match_the_generator() -> None:
    files = sorted((ROOT / "scenarios" / "peg").glob("*.json"))
    assert len(files) == 100
    assert json.loads(files[7].read_text()) == peg_suite(100, 0)[7]
    assert len(list((ROOT / "scenarios" / "tissue-n5").glob("*.json"))) == 100
    assert len(list((ROOT / "scenarios" / "tissue-sizes").glob("*.json"))) == 220


def test_tissue_contexts_hide_the_roi_and_can_expose_it() -> None:
    for d in tissue_suite(10, 0, (5, 9)):
        scn = load_scenario(d)
        assert isinstance(scn, TissueScenario)
        assert not scn.visible and scn.tried == frozenset()
        assert tm.solvable(scn)
