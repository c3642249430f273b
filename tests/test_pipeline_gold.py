"""Extraction against hand-annotated gold, scored the way the issue will judge other people's texts.

`tests/data/gold/*.txt` are procedure texts written apart from `texts/` and never tuned on sentence
by sentence; each `.gold` line is `sentence-index action agent object operators` (`-` for none;
operators without and/or). Recall and precision count (sentence, action) matches; "fully right"
also needs agent, object and operators.
"""

from pathlib import Path

import pytest

from core.pipeline import analyze

GOLD = Path(__file__).parent / "data" / "gold"


def _score() -> tuple[float, float, float, list[str]]:
    gold_n = pred_n = matched = full = 0
    misses: list[str] = []
    for txt in sorted(GOLD.glob("*.txt")):
        doc = analyze(txt.read_text(encoding="utf-8"))
        pred = [
            (
                s.index,
                a.action,
                a.agent or "-",
                a.object or "-",
                ",".join(sorted(set(a.operators) - {"and", "or"})) or "-",
            )
            for s in doc.sentences
            for a in s.actions
        ]
        used: set[int] = set()
        gold = [line.split() for line in (txt.with_suffix(".gold")).read_text().splitlines() if line.strip()]
        for idx, action, agent, obj, ops in gold:
            ops = ",".join(sorted(ops.split(","))) if ops != "-" else "-"
            cand = [k for k, p in enumerate(pred) if k not in used and p[0] == int(idx) and p[1] == action]
            if not cand:
                misses.append(f"{txt.name}: missing {idx} {action}")
                continue
            used.add(cand[0])
            matched += 1
            if pred[cand[0]][2:] == (agent, obj, ops):
                full += 1
            else:
                misses.append(f"{txt.name}: {idx} {action} got {pred[cand[0]][2:]}")
        gold_n += len(gold)
        pred_n += len(pred)
    return matched / gold_n, matched / max(pred_n, 1), full / max(matched, 1), misses


@pytest.mark.model
def test_gold_actions_are_found_with_their_agent_object_and_operators() -> None:
    recall, precision, fully_right, misses = _score()
    assert recall >= 0.95, misses
    assert precision >= 0.90, misses
    assert fully_right >= 0.90, misses


@pytest.mark.model
def test_gold_setup_and_scene_sentences_get_no_action() -> None:
    for txt in sorted(GOLD.glob("*.txt")):
        doc = analyze(txt.read_text(encoding="utf-8"))
        gold_sentences = {int(line.split()[0]) for line in txt.with_suffix(".gold").read_text().splitlines() if line}
        for s in doc.sentences:
            if s.index not in gold_sentences:
                assert not s.actions, (txt.name, s.text)


@pytest.mark.model
def test_gold_setups_link_every_arm_to_its_instrument() -> None:
    expected = {
        "h1_peg_passive.txt": {"first_arm": ("gripper",), "second_arm": ("gripper",), "third_arm": ("camera",)},
        "h3_handoff.txt": {"first_arm": ("gripper",), "second_arm": ("gripper",)},
        "h4_suture.txt": {"first_arm": ("needle driver",), "second_arm": ("gripper",), "third_arm": ("camera",)},
    }
    for name, arms in expected.items():
        doc = analyze((GOLD / name).read_text(encoding="utf-8"))
        assert {a.id: a.instruments for a in doc.setup.arms} == arms, name
