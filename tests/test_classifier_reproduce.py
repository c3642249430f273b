"""Training from ``../shared/data/spks`` reproduces the shipped classifier.

Reduced but honest budget: the full run (``automate train-classifier --data ../shared/data/spks``,
a 4-member seed ensemble of 3 epochs each, ``train_seconds`` in ``meta.json``) is too slow for the
test suite, so this test replays the first epoch of the first member exactly (same seed, same
length-grouped batches, learning-rate schedule of the 3-epoch run, one thread, deterministic
algorithms) and checks that it scores within 0.01 macro-F1 of what the shipped run recorded for it
(``meta.json`` ``checkpoints``, measured in float32 before the weights were rounded to float16 for
saving): a twelfth of the real training, on the full data, not a toy. Members are trained independently
(member ``k`` only depends on seed ``seed + k`` and the data), so the same code path reproduces the
others; ``AUTOMATE_REPRODUCE_ALL=1`` replays the first epoch of every member.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from core.classifier.data import default_location, load_spks
from core.classifier.model import WEIGHTS_DIR, Hyper
from core.classifier.train import evaluate, train

REPO = Path(__file__).resolve().parents[1]
SPKS = default_location(REPO)


@pytest.mark.model
@pytest.mark.slow
@pytest.mark.skipif(not (SPKS / "SPKS.txt").is_file(), reason=f"SPKS data not found at {SPKS} (set AUTOMATE_SPKS)")
def test_first_epoch_of_training_reproduces_the_shipped_run() -> None:
    meta = json.loads((WEIGHTS_DIR / "meta.json").read_text(encoding="utf-8"))
    split = load_spks(SPKS)
    assert split.sha256 == meta["data"]["sha256"], "the shipped weights were trained on this very file"
    hyper = Hyper.from_json(meta["hyper"])
    assert hyper == Hyper(), "the shipped weights use the default settings of train-classifier"
    members = list(range(hyper.members)) if os.environ.get("AUTOMATE_REPRODUCE_ALL") == "1" else [0]
    clf = train(split.train, hyper, stop_after_epochs=1, members=members)
    for k in members:
        got = evaluate(clf, split.test, members=[k])
        want = meta["checkpoints"][f"member{k}_epoch1"]["test_macro_f1"]
        assert abs(got.macro_f1 - want) <= 0.01, (
            f"member {k} epoch-1 macro-F1 {got.macro_f1:.4f}, shipped run had {want:.4f}"
        )
