"""``automate train-classifier``: reproduce the shipped classifier weights from the SPKS data."""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING

from core.commands._common import add_format, error, print_json

if TYPE_CHECKING:
    from core.classifier.data import Example
    from core.classifier.model import Classifier


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser(
        "train-classifier",
        help="train the procedural-sentence classifier",
        description=(
            "Fine-tune a seed ensemble of LoRA adapters + linear heads on all-MiniLM-L6-v2 with the SPKS "
            "train split (length-grouped batches, weights saved in float16), deterministically (seeded, "
            "fixed threads), then print the metrics on the SPKS test split."
        ),
    )
    p.add_argument("--data", required=True, help="the SPKS directory (or its SPKS.txt), e.g. ../shared/data/spks")
    p.add_argument("--out", help="directory for head.safetensors + meta.json (default: the shipped weights)")
    p.add_argument(
        "--validate",
        action="store_true",
        help="train on the other folds of train and report on one validation fold instead (for choosing settings)",
    )
    p.add_argument("--fold", type=int, default=1, help="the validation fold of train with --validate: 1-4 (default 1)")
    p.add_argument("--epochs", type=int, help="override the number of epochs (the shipped weights use the default)")
    p.add_argument("--members", type=int, help="override the ensemble size (the shipped weights use the default)")
    p.add_argument(
        "--seed",
        type=int,
        help="override the base seed: member k is seeded with it + k (the shipped weights use 0); "
        "another seed shows how much the figures move with the training seed alone",
    )
    p.add_argument(
        "--tapt-epochs",
        type=int,
        help="override the masked-LM (task-adaptive pre-training) epochs per member; 0 turns it off",
    )
    p.add_argument(
        "--workers",
        type=int,
        default=default_workers(),
        help="members trained at once, each in its own process on one thread; the weights do not "
        "depend on it (default: 2, or 1 on a one-core machine)",
    )
    add_format(p)
    p.set_defaults(func=run)


def default_workers() -> int:
    """2, or 1 where this process may run on one core only."""
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    return max(1, min(2, cores))


class EpochOneCheckpoint:
    """``on_epoch`` of the real run: each member's test figures after its first epoch, which the
    reduced reproduction test replays. A class, so that worker processes can receive it."""

    def __init__(self, examples: tuple[Example, ...]) -> None:
        self.examples = examples

    def __call__(self, member: int, epoch: int, clf: Classifier) -> dict[str, float] | None:
        from core.classifier.train import evaluate

        if epoch != 1:
            return None
        m = evaluate(clf, self.examples, members=[member])
        return {"test_macro_f1": round(m.macro_f1, 4), "test_accuracy": round(m.accuracy, 4)}


def run(args: argparse.Namespace) -> int:
    from core.classifier.data import DataError, describe, load_spks
    from core.classifier.model import WEIGHTS_DIR, Hyper
    from core.classifier.train import evaluate, fold, train

    try:
        split = load_spks(args.data)
    except DataError as exc:
        error(str(exc))
        return 2
    for name in ("epochs", "members"):
        value = getattr(args, name)
        if value is not None and value < 1:
            error(f"--{name} must be at least 1")
            return 2
    if args.fold not in (1, 2, 3, 4):
        error("--fold must be 1, 2, 3 or 4 (fold 0 is the test split)")
        return 2
    if args.workers < 1:
        error("--workers must be at least 1")
        return 2
    if args.tapt_epochs is not None and args.tapt_epochs < 0:
        error("--tapt-epochs must be 0 or more")
        return 2
    if args.seed is not None and not 0 <= args.seed < 2**31:
        error("--seed must be between 0 and 2147483647")
        return 2
    names = ("epochs", "members", "tapt_epochs", "seed")
    overrides = {k: getattr(args, k) for k in names if getattr(args, k) is not None}
    hyper = Hyper(**overrides)
    quiet = args.format == "json"

    def log(msg: str) -> None:
        if not quiet:
            print(msg, file=sys.stderr, flush=True)

    log(describe(split))
    train_set, eval_set, eval_name = split.train, split.test, "test"
    if args.validate:
        train_set = tuple(e for e in split.train if fold(e.text) != args.fold)
        eval_set = tuple(e for e in split.train if fold(e.text) == args.fold)
        eval_name = f"validation (train fold {args.fold})"
    t0 = time.monotonic()
    clf = train(
        train_set,
        hyper,
        log=log,
        on_epoch=None if args.validate else EpochOneCheckpoint(split.test),
        workers=args.workers,
    )
    checkpoints = {f"member{k}_epoch{e}": note for (k, e), note in sorted(clf.epoch_notes.items())}
    seconds = time.monotonic() - t0
    clf.round_to_stored()  # evaluate exactly what is saved (float16)
    m = evaluate(clf, eval_set, ci=True)
    alone = {f"member{k}": round(evaluate(clf, eval_set, members=[k]).macro_f1, 4) for k in range(hyper.members)}
    meta = {
        "data": {"file": "SPKS.txt", "sha256": split.sha256, "train": len(train_set), "evaluated_on": eval_name},
        "seed": hyper.seed,
        "train_seconds": round(seconds, 1),
        "train_workers": args.workers,
        "metrics": {"test" if not args.validate else "validation": m.to_json()},
        "members_alone_macro_f1": alone,
        "checkpoints": checkpoints,
        "command": "automate train-classifier --data ../shared/data/spks"
        + "".join(f" --{k.replace('_', '-')} {v}" for k, v in overrides.items())
        + (f" --validate --fold {args.fold}" if args.validate else ""),
    }
    out = Path(args.out) if args.out else WEIGHTS_DIR
    if args.validate and not args.out:
        out = Path("classifier-validate")
    path = clf.save(out, meta)
    if quiet:
        print_json({"weights": str(path), **meta})
    else:
        print(f"trained in {seconds / 60:.1f} min; weights: {path} ({path.stat().st_size / 1e6:.2f} MB)")
        print(f"{eval_name}:")
        print(m.table())
        print("members alone, macro-F1: " + ", ".join(f"{k} {v:.4f}" for k, v in alone.items()))
    sys.stdout.flush()
    return 0
