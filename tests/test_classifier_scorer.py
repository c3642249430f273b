"""``TransformerScorer``: lazy, thread-safe loading and a cache by sentence text."""

from __future__ import annotations

import os
import threading
from pathlib import Path

import pytest

from core.classifier import TransformerScorer, WeightsError
from core.classifier.scorer import THREADS_ENV, inference_threads
from core.kinds import ProceduralScorer


def test_construction_loads_nothing_and_bad_weights_fail_clearly(tmp_path: Path) -> None:
    scorer = TransformerScorer(tmp_path)
    assert not scorer.is_loaded()
    with pytest.raises(WeightsError, match="automate train-classifier"):
        scorer.score(["Cut the suture."])
    # A background load keeps its failure for the next call instead of dying in its thread.
    scorer.load_in_background().join()
    with pytest.raises(WeightsError):
        scorer.score(["Cut the suture."])


def test_inference_uses_one_torch_thread_unless_the_environment_says_otherwise(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.delenv(THREADS_ENV, raising=False)
    assert inference_threads() == 1
    monkeypatch.setenv(THREADS_ENV, "2")
    assert inference_threads() == 2
    for bad in ("0", "-3", "many", ""):
        monkeypatch.setenv(THREADS_ENV, bad)
        assert inference_threads() == 1, bad


@pytest.mark.model
def test_scorer_loads_once_in_background_and_caches_by_text() -> None:
    scorer = TransformerScorer()
    as_protocol: ProceduralScorer = scorer  # the pipeline's interface, checked by mypy
    assert as_protocol is scorer
    threads = [scorer.load_in_background() for _ in range(3)]
    for t in threads:
        t.join()
    assert scorer.is_loaded()
    clf = scorer._clf
    calls: list[list[str]] = []
    real = clf.probabilities  # type: ignore[union-attr]

    def counting(texts: list[str], batch_size: int = 32) -> list[float]:
        calls.append(list(texts))
        return real(texts, batch_size)

    clf.probabilities = counting  # type: ignore[union-attr,method-assign]
    texts = ["Then, the gripper grasps the ring.", "A board holds four pegs.", "Then, the gripper grasps the ring."]
    first = scorer.score(texts)
    import torch

    if THREADS_ENV not in os.environ:
        assert torch.get_num_threads() == 1, "scoring on a shared machine uses one thread by default"
    assert calls == [["Then, the gripper grasps the ring.", "A board holds four pegs."]], "each new text once"
    assert first[0] == first[2]
    again = scorer.score(list(reversed(texts)))
    assert again == list(reversed(first))
    assert len(calls) == 1, "cached texts are not scored again"
    # Scores from several threads at once are the same as from one.
    results: list[list[float]] = []
    more = [f"The surgeon cuts suture number {i}." for i in range(8)]
    workers = [threading.Thread(target=lambda: results.append(scorer.score(more))) for _ in range(3)]
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    assert len(results) == 3 and results[0] == results[1] == results[2]
    assert scorer._clf is clf, "loaded once"


@pytest.mark.model
def test_score_is_independent_of_batch_company() -> None:
    a, b = TransformerScorer(), TransformerScorer()
    alone = a.score(["The camera selects a grasping point."])[0]
    mixed = b.score(["Short.", "The camera selects a grasping point.", "x " * 300])[1]
    assert alone == pytest.approx(mixed, abs=1e-4)
