"""Training members in worker processes gives exactly the weights of training them one by one."""

from __future__ import annotations

import pytest
import torch

from core.classifier.data import Example
from core.classifier.model import Hyper
from core.classifier.train import train

EXAMPLES = tuple(
    Example(text, label)
    for text, label in [
        ("The trocar is inserted through the umbilicus.", 1),
        ("The gallbladder lies under the liver.", 0),
        ("Grasp the ring with the first arm.", 1),
        ("Bleeding is rare in this region.", 0),
        ("The peritoneum is incised with the hook.", 1),
        ("The ureter crosses the iliac artery.", 0),
        ("Move the camera to the region of interest.", 1),
        ("Complications include infection and pain.", 0),
    ]
    * 3
)


class Record:
    """A picklable on_epoch that returns a fingerprint of the member after the epoch."""

    def __call__(self, member: int, epoch: int, clf):  # type: ignore[no-untyped-def]
        return round(float(clf.heads[member].weight.detach().sum()), 6)


@pytest.mark.model
@pytest.mark.slow
def test_two_workers_train_the_same_members_as_one_process() -> None:
    hyper = Hyper(members=2, epochs=1, batch_size=8)
    alone = train(EXAMPLES, hyper, on_epoch=Record())
    logs: list[str] = []
    pooled = train(EXAMPLES, hyper, on_epoch=Record(), workers=2, log=logs.append)
    a, b = alone.trainable(), pooled.trainable()
    assert set(a) == set(b)
    assert all(torch.equal(a[k], b[k]) for k in a), "the same seeds give bit-identical members"
    assert not torch.equal(a["m0.head.weight"], a["m1.head.weight"]), "the members differ"
    assert alone.epoch_notes == pooled.epoch_notes and set(pooled.epoch_notes) == {(0, 1), (1, 1)}
    assert sum("member 1/2" in line for line in logs) == 1 and sum("member 2/2" in line for line in logs) == 1


class Fail:
    def __call__(self, member: int, epoch: int, clf):  # type: ignore[no-untyped-def]
        raise ValueError(f"no room for member {member}")


@pytest.mark.model
@pytest.mark.slow
def test_a_failing_worker_stops_training_with_its_error() -> None:
    with pytest.raises(RuntimeError, match="ValueError: no room for member"):
        train(EXAMPLES, Hyper(members=2, epochs=1, batch_size=8), on_epoch=Fail(), workers=2)
