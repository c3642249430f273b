"""``TransformerScorer``: the trained classifier behind the pipeline's ``ProceduralScorer`` protocol.

Loading the encoder takes seconds, so nothing happens at construction: :meth:`load` (idempotent,
thread-safe) may run in a background thread while the editor stays responsive, and :meth:`score`
loads on first use otherwise. Scores are cached by sentence text, since an edit changes few
sentences of a document.

Inference runs torch with one intra-op thread unless ``AUTOMATE_TORCH_THREADS`` says otherwise: on a
shared 2-core machine one sentence took 1.65 s with torch's default thread count and 50 ms with one.
"""

from __future__ import annotations

import contextlib
import os
import threading
from collections import OrderedDict
from collections.abc import Sequence
from pathlib import Path

from core.classifier.model import WEIGHTS_DIR, Classifier, WeightsError, load, read_meta

THREADS_ENV = "AUTOMATE_TORCH_THREADS"


def inference_threads() -> int:
    """torch intra-op threads for scoring: ``$AUTOMATE_TORCH_THREADS`` if a positive integer, else 1."""
    raw = os.environ.get(THREADS_ENV, "").strip()
    try:
        n = int(raw)
    except ValueError:
        return 1
    return n if n >= 1 else 1


class TransformerScorer:
    """P(procedural) per sentence from the shipped weights (or those in ``weights_dir``)."""

    def __init__(self, weights_dir: str | Path | None = None, cache_size: int = 20_000) -> None:
        self.weights_dir = Path(weights_dir) if weights_dir is not None else WEIGHTS_DIR
        self.cache_size = cache_size
        self._clf: Classifier | None = None
        self._error: WeightsError | None = None
        self._load_lock = threading.Lock()
        self._run_lock = threading.Lock()
        self._cache: OrderedDict[str, float] = OrderedDict()

    def load(self) -> None:
        """Load encoder and weights once; later calls return at once. Raises :class:`WeightsError`."""
        if self._clf is not None:
            return
        with self._load_lock:
            if self._clf is not None:
                return
            if self._error is not None:
                raise self._error
            try:
                read_meta(self.weights_dir)  # a missing weights file fails before torch is imported
                self._clf = load(self.weights_dir)
            except WeightsError as exc:
                self._error = exc
                raise

    def load_in_background(self) -> threading.Thread:
        """Start :meth:`load` in a daemon thread; a failure is kept and raised by the next :meth:`score`."""

        def run() -> None:
            with contextlib.suppress(WeightsError):
                self.load()

        thread = threading.Thread(target=run, name="classifier-load", daemon=True)
        thread.start()
        return thread

    def is_loaded(self) -> bool:
        return self._clf is not None

    @property
    def meta(self) -> dict[str, object]:
        self.load()
        assert self._clf is not None
        return self._clf.meta

    def score(self, texts: Sequence[str]) -> list[float]:
        """P(procedural) for each text, in order; any string gets a score (long ones are truncated)."""
        texts = [str(t) for t in texts]
        missing = list(dict.fromkeys(t for t in texts if t not in self._cache))
        if missing:
            self.load()
            assert self._clf is not None
            import torch

            with self._run_lock:
                # torch's intra-op thread count belongs to the calling thread: set it where we score.
                threads = inference_threads()
                if torch.get_num_threads() != threads:
                    torch.set_num_threads(threads)
                scores = self._clf.probabilities(missing)
            for t, s in zip(missing, scores):
                self._cache[t] = s
        out = []
        for t in texts:
            s = self._cache[t]
            self._cache.move_to_end(t)
            out.append(s)
        while len(self._cache) > self.cache_size:
            self._cache.popitem(last=False)
        return out

    def cache_info(self) -> dict[str, int]:
        return {"size": len(self._cache), "max": self.cache_size}
