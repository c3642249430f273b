"""The masked-LM corruption of task-adaptive pre-training: seeded, BERT's 80/10/10, specials untouched."""

from __future__ import annotations

import torch

from core.classifier.model import Hyper
from core.classifier.train import mask_tokens


def test_masking_is_seeded_and_leaves_special_tokens_alone() -> None:
    ids = torch.randint(1000, 30000, (64, 40), generator=torch.Generator().manual_seed(1))
    special = torch.zeros_like(ids, dtype=torch.bool)
    special[:, 0] = True
    special[:, -1] = True

    def run() -> tuple[torch.Tensor, torch.Tensor]:
        return mask_tokens(ids, special, 0.15, 30522, 103, torch.Generator().manual_seed(5))

    a_ids, a_labels = run()
    b_ids, b_labels = run()
    assert torch.equal(a_ids, b_ids) and torch.equal(a_labels, b_labels)
    target = a_labels != -100
    assert not target[special].any()
    assert torch.equal(a_ids[~target], ids[~target]), "only targets are corrupted"
    assert torch.equal(a_labels[target], ids[target]), "targets predict the original piece"
    share = float(target.float().mean())
    assert 0.10 < share < 0.18
    masked = float((a_ids[target] == 103).float().mean())
    assert 0.7 < masked < 0.9


def test_tapt_setting_round_trips_and_old_meta_reads_as_off() -> None:
    hyper = Hyper(tapt_epochs=2)
    assert Hyper.from_json(hyper.to_json()) == hyper
    old = {k: v for k, v in Hyper().to_json().items() if not k.startswith("tapt")}
    assert Hyper.from_json(old).tapt_epochs == 0
