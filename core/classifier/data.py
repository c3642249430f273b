"""The SPKS data set and its one fixed train/test split (``shared/data/spks/README.md``).

The data set has no licence, so it is read from where it lives and never copied into the project.
Every reported figure uses :func:`load_spks`, which implements the README's split exactly.
"""

from __future__ import annotations

import hashlib
import os
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

LABELS = {"__label__1": 1, "__label__2": 0}  # 1 = procedural, 0 = non-procedural
ENV_VAR = "AUTOMATE_SPKS"


class DataError(Exception):
    """The data set cannot be found or read; ``str(err)`` is a one-line message."""


@dataclass(frozen=True)
class Example:
    text: str
    label: int  # 1 procedural, 0 not


@dataclass(frozen=True)
class Split:
    train: tuple[Example, ...]
    test: tuple[Example, ...]
    sha256: str  # of the raw SPKS.txt bytes, recorded beside the weights
    dropped_conflicting: int


def is_test(text: str) -> bool:
    return int(hashlib.sha1(text.encode("utf-8")).hexdigest(), 16) % 5 == 0


def default_location(repo_root: Path | None = None) -> Path:
    """``$AUTOMATE_SPKS`` if set, else ``<repo>/../shared/data/spks`` (where CI puts shared/)."""
    env = os.environ.get(ENV_VAR)
    if env:
        return Path(env)
    root = repo_root or Path(__file__).resolve().parents[2]
    return root.parent / "shared" / "data" / "spks"


def resolve(path: str | Path) -> Path:
    """Accept the SPKS directory or the SPKS.txt file itself."""
    p = Path(path)
    if p.is_dir():
        p = p / "SPKS.txt"
    if not p.is_file():
        raise DataError(f"{p}: no SPKS.txt there (pass --data DIR or set {ENV_VAR})")
    return p


def load_spks(path: str | Path) -> Split:
    """Read SPKS.txt and return the README's split: strip, drop conflicting, dedupe, sha1 % 5."""
    p = resolve(path)
    raw = p.read_bytes()
    try:
        lines = raw.decode("utf-8").splitlines()
    except UnicodeDecodeError as exc:
        raise DataError(f"{p}: not valid UTF-8 ({exc.reason} at byte {exc.start})") from None
    labels_of: dict[str, set[int]] = {}
    order: list[str] = []
    for lineno, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        tag, sep, sentence = line.partition("@")
        if not sep or tag.strip() not in LABELS:
            raise DataError(f"{p}:{lineno}: expected '__label__1@ sentence' or '__label__2@ sentence'")
        text = sentence.strip()
        if not text:
            continue
        if text not in labels_of:
            labels_of[text] = set()
            order.append(text)
        labels_of[text].add(LABELS[tag.strip()])
    kept = [t for t in order if len(labels_of[t]) == 1]
    train: list[Example] = []
    test: list[Example] = []
    for t in kept:
        (test if is_test(t) else train).append(Example(t, next(iter(labels_of[t]))))
    return Split(tuple(train), tuple(test), hashlib.sha256(raw).hexdigest(), len(order) - len(kept))


def describe(split: Split) -> str:
    c_train = Counter(e.label for e in split.train)
    c_test = Counter(e.label for e in split.test)
    return (
        f"train {len(split.train)} ({c_train[1]} procedural), test {len(split.test)} ({c_test[1]} procedural), "
        f"{split.dropped_conflicting} conflicting dropped"
    )
