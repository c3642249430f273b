"""Length-grouped training batches: every sentence once per epoch, similar lengths, seeded."""

from __future__ import annotations

import random

import torch

from core.classifier.model import Hyper
from core.classifier.train import batches


def test_grouped_batches_cover_every_index_once_and_pad_less() -> None:
    rng = random.Random(7)
    lengths = [rng.randint(5, 110) for _ in range(1000)]
    hyper = Hyper(grouped=True, batch_size=16, group_batches=8)
    got = batches(len(lengths), lengths, hyper, torch.Generator().manual_seed(3))
    assert sorted(i for b in got for i in b) == list(range(1000))
    assert all(len(b) <= 16 for b in got)
    plain = batches(len(lengths), lengths, Hyper(grouped=False), torch.Generator().manual_seed(3))
    padded = sum(len(b) * max(lengths[i] for i in b) for b in got)
    padded_plain = sum(len(b) * max(lengths[i] for i in b) for b in plain)
    assert padded < 0.8 * padded_plain
    again = batches(len(lengths), lengths, hyper, torch.Generator().manual_seed(3))
    assert again == got, "the same seed gives the same batches"
    assert batches(len(lengths), lengths, hyper, torch.Generator().manual_seed(4)) != got
