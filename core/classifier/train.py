"""Deterministic training and the SPKS metrics (accuracy, macro-F1, weighted-F1, confusion matrix).

Training is seeded end to end (initial heads, adapter init, dropout, batch order), runs with a fixed
number of threads and torch's deterministic algorithms, so that ``automate train-classifier``
gives back the shipped weights on the same data. Every setting was chosen on validation folds of
train (``fold(text)`` below, 1-4; fold 0 is test), never on test.

First round (fold 1 only: trained on folds 2-4, 1,322 sentences; validated on 435), macro-F1:
frozen encoder + logistic regression 0.78 (4-fold mean), 0.81 on layer-4 states, 0.84 with TF-IDF
features added (0.80 on fold 1); full fine-tuning of the top 1/2/3 layers 0.81/0.83/0.82; LoRA r=8
on four linears 0.82; LoRA r=16 on all six linears 0.82 after 3 epochs, 0.83 with the
class-balanced loss, 0.84 with it after 2 epochs; averaging LoRA with the TF-IDF model lowered it
(0.82-0.83). Stacking the LoRA logit with spaCy grammatical features (imperative start, modal,
passive, tense of the root, person, numbers, length) did not help (0.83-0.84 against 0.843): SPKS
steps are mostly passive descriptions ("The trocar is inserted ..."), only 4% start with an
imperative. Seed ensembles did: single members 0.843 / 0.835 / 0.843, pairs 0.849 (mean of the
three pairs), all three 0.853. That gave the earlier shipped model: 2 members x 2 epochs, random
batches padded to their longest sentence, float32 (7.5 min).

Second round (folds 1 and 2, each trained on the other three folds; figures are fold 1 / fold 2):

- Length-grouped batches (``Hyper.grouped``: chunks of 8 batches sorted by token length) pad much
  less: an epoch on about 1,300-1,400 sentences took 29-40 s on one thread against 47-51 s for
  random batches (measured side by side, two jobs on the two cores), at the same accuracy (2 epochs, members 0-4 alone: 0.844 0.863 0.847 0.851 0.844 / 0.844 0.835 0.846 0.840
  0.834, mean 0.845). Two torch threads are deterministic run to run but were slower than one on
  this shared machine, so training stays on one thread.
- Seed ensembles of these 2-epoch members (mean over all subsets of that size): 2 members
  0.852 / 0.846, 3: 0.855 / 0.853, 4: 0.853 / 0.853, 5: 0.848 / 0.861.
- Softer class weights (``balance_power`` 0.5), 3 members: 0.845 / 0.855 at 0.5, against 0.851 /
  0.867 for the same seeds with the balanced loss; it only moves the best threshold up.
- 3 epochs (members 0-3 alone 0.848 0.850 0.841 0.821 / 0.852 0.843 0.854 0.848, mean 0.845, as
  with 2), ensembles 2: 0.845 / 0.856, 3: 0.852 / 0.859, 4: 0.853 / 0.864 (mean 0.858, the best
  seen; the 2-epoch 4-member ensemble is 0.853 / 0.853).
- Decision threshold: the best threshold of the ensembles is 0.55-0.75 on fold 1 and 0.35-0.45 on
  fold 2, so no threshold other than 0.5 is supported; mixing epoch-1 and final probabilities,
  and mixing 2- and 3-epoch members, gave nothing either.

Shipped: 4 members (seeds 0-3) x 3 epochs, grouped batches, balanced loss, lr 1e-3, rank 16 on all
six linears, weights stored in float16 (``Classifier.round_to_stored``) so four members fit in
5.3 MB (four float32 members would be 10.7 MB). Validation differences of 0.01 are within the
noise of a 435-sentence fold. Checked afterwards on folds 3 and 4 (476 and 413 sentences), with
nothing changed: the shipped configuration 0.875 / 0.880 (4-fold mean 0.868), the earlier one
(2 members x 2 epochs, random batches) 0.864 / 0.880. SPKS test, evaluated once for this
configuration: accuracy 0.871, macro-F1 0.845, weighted-F1 0.873 (the earlier model: 0.867 /
0.842 / 0.869), confusion rows true: non-procedural 96 right / 23 wrong, procedural 31 wrong / 270
right. Training took 8.8 min (9.4 min with loading and evaluation) on one thread of the 2 cores.

Third round, task-adaptive pre-training (``Hyper.tapt_epochs``, off by default): before its
fine-tuning, each member's adapters are trained with masked-LM (15% of the word pieces, 80/10/10,
seeded) on the training sentences of the run only, through a temporary head (the wheel ships the
bare BertModel, no MLM head: a seeded dense + GELU + LayerNorm and a decoder tied to the frozen word
embeddings, thrown away afterwards). One TAPT epoch (37-40 s a member) before the shipped 3 epochs:
validation macro-F1 0.844 / 0.861 on folds 1 / 2 (members alone 0.846 0.824 0.841 0.802 / 0.853
0.836 0.854 0.844), against 0.853 / 0.864 without it (9.2-9.6 min a fold). The MLM loss was
still 7.5 after the epoch (ln 30,522 = 10.3): the cold head learns little in about 83 steps.
Two TAPT epochs (MLM loss 7.5 then 6.2-6.4): 0.837 / 0.861 (members alone 0.846 0.851 0.833
0.810 / 0.849 0.846 0.839 0.843), and 13.8-14.2 min a fold, so about 18 min on all of train (over
the 15 min budget). Neither beats the shipped configuration (mean 0.858 on folds 1-2, against
0.852 and 0.849), so TAPT stays off, no final model was trained with it and test was not scored.

Fourth round (members now train in two worker processes, ``train(workers=2)``, bit-identical to one
process; 4 members x 3 epochs, validation macro-F1 of the ensemble on folds 1 / 2 / 3 / 4 against
the shipped configuration's 0.853 / 0.864 / 0.875 / 0.880, mean 0.868; test not scored):

- A larger encoder, all-mpnet-base-v2 (109 M parameters; PyPI holds it as a zip cut into five
  packages), LoRA r=16 on its six linears, one member, 3 epochs, folds 1 / 2: lr 1e-3 0.808 / 0.854,
  lr 3e-4 0.858 / 0.857 and with a second seed 0.840 / 0.852; the two-seed ensemble 0.848 / 0.848,
  mixed with the four MiniLM members 0.857 / 0.868. About 200 s an epoch (5x MiniLM), 120 ms a
  sentence; not adopted.
- Label smoothing 0.1: 0.851 / 0.861 / 0.877 / 0.881 (mean 0.868).
- The head on the mean of the last three layers' token states: 0.843 / 0.875 / 0.869 / 0.881
  (mean 0.867).
- R-Drop (weight 1, each batch twice; twice the cost), folds 1 / 2: 0.850 / 0.867, stopped there.
- Decision threshold on folds 1-4 pooled: flat, best at 0.45-0.55 (0.868-0.869), so 0.5 stays.
- Near-duplicates: a validation sentence whose nearest training sentence (character n-gram
  TF-IDF) has cosine >= 0.9 carries that neighbour's label only 40-80% of the time per fold, so
  part of the remaining error is label noise that no model of the sentence alone can fix.

None of these beats the shipped configuration by more than the noise, so it is unchanged.

Fifth round, small-loss filtering against the label noise (each member, after its first epoch, scores
its own training sentences and leaves out the 10% with the highest loss, in proportion per class,
for epochs 2-3; the schedule counts the shorter epochs): 0.845 / 0.821 on folds 1 / 2, against
0.853 / 0.864, so stopped there. The sentences with the highest loss are not only the mislabelled
ones; leaving them out loses real information. Word-piece dropout (10% of the word pieces replaced
by [MASK] in training batches): 0.847 / 0.858, stopped there too. Four epochs instead of three:
0.846 / 0.856 (the members overfit: training loss 0.07). Half the learning rate (5e-4 for adapters
and head) on all four folds: 0.856 / 0.861 / 0.869 / 0.883, mean 0.867 against 0.868. None of these
is kept. The test figures' 95% bootstrap intervals (now printed by ``train-classifier``) are wide:
macro-F1 0.804-0.880 for the shipped model, which holds the published 0.860.

Sixth round. Mixing the ensemble's validation probabilities with a TF-IDF logistic model (word
1-2-grams and character 2-5-grams, class-balanced, trained on the other three folds), p = (1 - w)
ensemble + w TF-IDF: at C = 1, w = 0.1 gives 0.853 / 0.861 / 0.879 / 0.882 (mean 0.869 against
0.868), w = 0.2 0.866, w = 0.5 0.860, the TF-IDF model alone 0.823; C = 4 and 16 are no better. Not
adopted: the 0.001 is noise, and it would add a second model. LP-FT (each member's head first fitted
for 300 full-batch Adam steps on the frozen encoder's pooled features, then fine-tuned as shipped):
0.817 on fold 1 against 0.853, stopped there; the head fitted to the frozen features (92% training
accuracy) starts the adapters from a worse place. On folds 1 / 2 against 0.853 / 0.864: dropout 0.3
on the pooled features 0.847 / 0.856; weight decay 0.1 0.853 / 0.864 (the same decisions, the
probabilities move by at most 0.03); batches of 32 0.855 / 0.855. None is kept.

Seventh round, a supervised contrastive term (Gunel et al. 2021) added to the loss on the pooled
embedding of each batch, loss = (1 - w) cross-entropy + w SupCon (temperature 0.3; no extra cost
an epoch), the shipped configuration otherwise, folds 1 / 2 against 0.853 / 0.864: w = 0.5 0.840 /
0.865 (members alone 0.844 0.841 0.833 0.786 / 0.843 0.862 0.861 0.865), w = 0.2 0.828 / 0.864.
Pulling the two classes apart in the embedding does not help a head that already separates them;
not kept, and test was not scored.

Eighth round, EDA-style augmentation (Wei and Zou 2019): one seeded copy of every training sentence
with WordNet synonyms (of spaCy-tagged nouns, verbs, adjectives and adverbs, first three senses) in
place of some words, the shipped configuration otherwise (the schedule counts the doubled data).
Synonyms for 10% of the words and 10% of the words deleted: 0.813 / 0.844 on folds 1 / 2 (members
alone 0.833 0.818 0.807 0.806 / 0.839 0.839 0.865 0.828), against 0.853 / 0.864; synonyms for 5%,
no deletion: 0.828 on fold 1. WordNet's synonyms are general English ("the iliac vessels" became
"the iliac watercraft", "the paracolic gutter" "the paracolic toilet"), and the copies keep a label
that the changed words may no longer support; not kept, and test was not scored.

Ninth round, a larger ensemble in the same 5.3 MB: eight members of rank 8 (alpha 16, the same
alpha / rank) instead of four of rank 16, the shipped configuration otherwise (11-14 min a fold in
two workers). Folds 1 / 2: the eight-member ensemble 0.847 / 0.860 against 0.853 / 0.864 (members
alone 0.847 0.858 0.833 0.811 0.815 0.841 0.821 0.814 / 0.856 0.852 0.843 0.828 0.859 0.831 0.839
0.847; the mean of all four-member subsets 0.844 / 0.855). Rank-8 members are weaker than rank-16
ones, and doubling them does not make that up; not kept, and test was not scored.
"""

from __future__ import annotations

import hashlib
import os
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from core.classifier import encoder
from core.classifier.data import Example
from core.classifier.model import Classifier, Hyper

Log = Callable[[str], None]
OnEpoch = Callable[[int, int, Classifier], Any]


def fold(text: str) -> int:
    """The README's hash, mod 5: 0 is test; train is folds 1-4 and fold 1 is the validation part."""
    return int(hashlib.sha1(text.encode("utf-8")).hexdigest(), 16) % 5


@dataclass(frozen=True)
class Metrics:
    n: int
    accuracy: float
    macro_f1: float
    weighted_f1: float
    confusion: tuple[tuple[int, int], tuple[int, int]]  # rows true (non-proc, proc), cols predicted
    per_class: dict[str, dict[str, float]]
    # 95% bootstrap intervals by figure name ("accuracy", "macro_f1", "weighted_f1"), when asked for
    ci95: dict[str, tuple[float, float]] | None = None

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "n": self.n,
            "accuracy": round(self.accuracy, 4),
            "macro_f1": round(self.macro_f1, 4),
            "weighted_f1": round(self.weighted_f1, 4),
            "confusion": {
                "labels": ["non-procedural", "procedural"],
                "rows_true_cols_predicted": [list(r) for r in self.confusion],
            },
            "per_class": {k: {m: round(v, 4) for m, v in d.items()} for k, d in self.per_class.items()},
        }
        if self.ci95 is not None:
            out["ci95"] = {k: [round(lo, 4), round(hi, 4)] for k, (lo, hi) in self.ci95.items()}
            out["ci95_method"] = CI_METHOD
        return out

    def table(self) -> str:
        (tn, fp), (fn, tp) = self.confusion
        lines = [
            f"accuracy {self.accuracy:.4f}   macro-F1 {self.macro_f1:.4f}   weighted-F1 {self.weighted_f1:.4f}   (n={self.n})",
            "confusion (rows true, columns predicted):",
            f"  {'':16}{'non-proc':>10}{'proc':>10}",
            f"  {'non-procedural':16}{tn:>10}{fp:>10}",
            f"  {'procedural':16}{fn:>10}{tp:>10}",
        ]
        for name, d in self.per_class.items():
            lines.append(
                f"  {name:16} precision {d['precision']:.3f}  recall {d['recall']:.3f}  F1 {d['f1']:.3f}  support {int(d['support'])}"
            )
        if self.ci95 is not None:
            ci = self.ci95
            lines.append(
                f"95% confidence intervals ({CI_METHOD}): accuracy {_span(ci['accuracy'])}   "
                f"macro-F1 {_span(ci['macro_f1'])}   weighted-F1 {_span(ci['weighted_f1'])}"
            )
        return "\n".join(lines)


CI_METHOD = "BCa bootstrap over sentences, 9,999 seeded resamples"


def _span(lo_hi: tuple[float, float]) -> str:
    return f"[{lo_hi[0]:.3f}, {lo_hi[1]:.3f}]"


def _f1(hit: Any, errors: Any) -> Any:
    """A class's F1, 2 hit / (2 hit + errors), 0 when undefined; ``errors`` (fp + fn) is the same for
    both classes. Scalars or arrays alike."""
    import numpy as np

    hit, den = np.asarray(hit), 2 * np.asarray(hit) + errors
    return np.divide(2 * hit, den, out=np.zeros(np.shape(den)), where=den > 0)


def _figures(t: Any, p: Any, axis: int = -1) -> Any:
    """Accuracy, macro-F1 and weighted-F1 of 0/1 arrays along ``axis``: what :func:`metrics` reports,
    vectorised so that the bootstrap can recompute it on every resample."""
    import numpy as np

    tp = ((t == 1) & (p == 1)).sum(axis)
    tn = ((t == 0) & (p == 0)).sum(axis)
    errors = (t != p).sum(axis)
    n = t.shape[axis]
    f1_proc, f1_non = _f1(tp, errors), _f1(tn, errors)
    support_proc = (t == 1).sum(axis)
    return np.stack([(tp + tn) / n, (f1_proc + f1_non) / 2, (f1_proc * support_proc + f1_non * (n - support_proc)) / n])


def confidence_intervals(y_true: Sequence[int], y_pred: Sequence[int]) -> dict[str, tuple[float, float]] | None:
    """95% BCa bootstrap intervals of the three figures, resampling sentences (seeded, so the same
    predictions always give the same intervals). None when there is too little to resample."""
    import warnings

    import numpy as np
    from scipy.stats import bootstrap

    t, p = np.asarray(y_true), np.asarray(y_pred)
    if len(t) < 10 or len(set(t.tolist())) < 2:
        return None
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # a degenerate resample distribution gives nan, handled below
        res = bootstrap(
            (t, p),
            _figures,
            paired=True,
            vectorized=True,
            n_resamples=9999,
            method="BCa",
            random_state=np.random.default_rng(0),
        )
    lo, hi = res.confidence_interval
    if np.isnan(lo).any() or np.isnan(hi).any():
        return None
    names = ("accuracy", "macro_f1", "weighted_f1")
    return {k: (float(a), float(b)) for k, a, b in zip(names, lo, hi)}


def metrics(y_true: Sequence[int], y_pred: Sequence[int], ci: bool = False) -> Metrics:
    """The figures of ``y_pred`` against ``y_true``; with ``ci``, also their 95% bootstrap intervals."""
    import numpy as np

    cm = [[0, 0], [0, 0]]
    for t, p in zip(y_true, y_pred):
        cm[t][p] += 1
    n = len(y_true)
    per: dict[str, dict[str, float]] = {}
    for c, name in ((0, "non-procedural"), (1, "procedural")):
        tp = cm[c][c]
        pred = cm[0][c] + cm[1][c]
        support = cm[c][0] + cm[c][1]
        per[name] = {
            "precision": tp / pred if pred else 0.0,
            "recall": tp / support if support else 0.0,
            "f1": float(_f1(tp, cm[0][1] + cm[1][0])),
            "support": float(support),
        }
    accuracy, macro_f1, weighted_f1 = (
        (float(x) for x in _figures(np.asarray(y_true), np.asarray(y_pred))) if n else (0.0, 0.0, 0.0)
    )
    return Metrics(
        n=n,
        accuracy=accuracy,
        macro_f1=macro_f1,
        weighted_f1=weighted_f1,
        confusion=((cm[0][0], cm[0][1]), (cm[1][0], cm[1][1])),
        per_class=per,
        ci95=confidence_intervals(y_true, y_pred) if ci else None,
    )


def evaluate(
    clf: Classifier, examples: Sequence[Example], members: Sequence[int] | None = None, ci: bool = False
) -> Metrics:
    """Metrics of the ensemble (or of some ``members``) at the 0.5 threshold."""
    probs = clf.probabilities([e.text for e in examples], members=members)
    return metrics([e.label for e in examples], [int(p >= 0.5) for p in probs], ci=ci)


def deterministic(threads: int) -> None:
    import torch

    torch.set_num_threads(threads)
    torch.set_flush_denormal(True)
    torch.use_deterministic_algorithms(True)


def train(
    examples: Sequence[Example],
    hyper: Hyper,
    log: Log = lambda _msg: None,
    stop_after_epochs: int | None = None,
    on_epoch: OnEpoch | None = None,
    members: Sequence[int] | None = None,
    workers: int = 1,
) -> Classifier:
    """Fine-tune each member's adapters + head on ``examples``.

    Members are independent: member ``k`` starts from its own seeded initialisation and is trained
    with seed ``hyper.seed + k``, so training only some ``members`` gives exactly their state in the
    full run, and so does training them in ``workers`` processes at once (each with
    ``hyper.threads`` torch threads; the trained tensors are sent back to this process).
    ``stop_after_epochs`` stops early while keeping the full run's learning-rate schedule, so the
    result is exactly the full run's state after that many epochs (the reduced reproduction test).
    ``on_epoch(member, epoch, clf)`` is called after every epoch, in the process that trains the
    member (so with workers it must be picklable: a module-level function or class); what it
    returns, if not None, is kept in ``clf.epoch_notes[(member, epoch)]``.
    """
    deterministic(hyper.threads)
    clf = Classifier.fresh(hyper)
    which = list(range(hyper.members)) if members is None else list(members)
    if workers <= 1 or len(which) <= 1:
        clf.epoch_notes.update(_train_members(clf, which, examples, log, stop_after_epochs, on_epoch))
        return clf
    _train_in_workers(clf, which, examples, log, stop_after_epochs, on_epoch, workers)
    return clf


def _train_in_workers(
    clf: Classifier,
    which: list[int],
    examples: Sequence[Example],
    log: Log,
    stop_after_epochs: int | None,
    on_epoch: OnEpoch | None,
    workers: int,
) -> None:
    """Train ``which`` members in ``workers`` spawned processes and copy their tensors into ``clf``.

    Each worker loads its own encoder and trains its share (member ``k`` goes to worker
    ``k mod workers``). Log lines come back live through a queue, then the tensors as safetensors
    bytes. The workers ignore Ctrl-C: this process gets it, stops them and raises it on.
    """
    import multiprocessing
    import queue as queue_module

    import torch
    from safetensors.torch import load as load_tensors

    groups = [which[i::workers] for i in range(min(workers, len(which)))]
    ctx = multiprocessing.get_context("spawn")  # no fork of a process that holds torch threads
    inbox = ctx.Queue()
    procs = [
        ctx.Process(
            target=_worker,
            args=(i, tuple(examples), clf.hyper, g, stop_after_epochs, on_epoch, inbox),
            daemon=True,
        )
        for i, g in enumerate(groups)
    ]
    results: dict[int, tuple[bytes, dict[tuple[int, int], Any]]] = {}
    started: list[Any] = []
    try:
        for proc in procs:
            proc.start()
            started.append(proc)
        while len(results) < len(procs):
            try:
                kind, i, payload = inbox.get(timeout=1.0)
            except queue_module.Empty:
                for j, proc in enumerate(procs):
                    # a worker that exits normally has sent its result first (still to be read)
                    if j not in results and proc.exitcode not in (None, 0):
                        raise RuntimeError(f"training worker {j} died (exit code {proc.exitcode})") from None
                continue
            if kind == "log":
                log(payload)
            elif kind == "error":
                raise RuntimeError(f"training worker {i} failed: {payload}")
            else:
                results[i] = payload
    finally:
        for proc in started:
            if proc.is_alive() and len(results) < len(procs):
                proc.terminate()
            proc.join()
    params = clf.trainable()
    with torch.no_grad():
        for i in sorted(results):
            blob, notes = results[i]
            for name, tensor in load_tensors(blob).items():
                params[name].copy_(tensor)
            clf.epoch_notes.update(notes)


def _worker(
    i: int,
    examples: tuple[Example, ...],
    hyper: Hyper,
    members: list[int],
    stop_after_epochs: int | None,
    on_epoch: OnEpoch | None,
    outbox: Any,
) -> None:
    """One training process: train ``members`` and send ("log", i, line) ... then ("done", i, result)."""
    import multiprocessing
    import signal
    import threading
    from multiprocessing.connection import wait

    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent handles Ctrl-C and stops the workers
    parent = multiprocessing.parent_process()
    if parent is not None:  # a parent killed outright cannot stop us: stop when it is gone
        threading.Thread(target=lambda: (wait([parent.sentinel]), os._exit(1)), daemon=True).start()
    try:
        from safetensors.torch import save as save_tensors

        deterministic(hyper.threads)
        clf = Classifier.fresh(hyper)
        notes = _train_members(
            clf, members, examples, lambda msg: outbox.put(("log", i, msg)), stop_after_epochs, on_epoch
        )
        tensors = {f"m{k}.{n}": p.detach().contiguous() for k in members for n, p in clf.member_params(k).items()}
        outbox.put(("done", i, (save_tensors(tensors), notes)))
    except Exception as exc:  # reported in the parent, which stops the other workers
        outbox.put(("error", i, f"{type(exc).__name__}: {exc}"))


def _train_members(
    clf: Classifier,
    members: Sequence[int],
    examples: Sequence[Example],
    log: Log,
    stop_after_epochs: int | None,
    on_epoch: OnEpoch | None,
) -> dict[tuple[int, int], Any]:
    """Train ``members`` one after the other in this process; what ``on_epoch`` said, by (member, epoch)."""
    notes: dict[tuple[int, int], Any] = {}
    for k in members:
        notes.update(_train_member(clf, k, examples, log, stop_after_epochs, on_epoch))
    return notes


def batches(n: int, lengths: Sequence[int], hyper: Hyper, gen: Any) -> list[list[int]]:
    """One epoch's batches (indices) from the seeded generator ``gen``.

    Plain: a random permutation cut into batches. Grouped: the permutation is cut into chunks of
    ``group_batches`` batches, each chunk is sorted by token length and cut into batches, and the
    batches are shuffled, so a batch holds sentences of similar length and pads little.
    """
    import torch

    perm = torch.randperm(n, generator=gen).tolist()
    size = hyper.batch_size
    if not hyper.grouped:
        return [perm[b : b + size] for b in range(0, n, size)]
    out: list[list[int]] = []
    chunk = size * hyper.group_batches
    for c in range(0, n, chunk):
        part = sorted(perm[c : c + chunk], key=lambda i: lengths[i])
        out.extend(part[b : b + size] for b in range(0, len(part), size))
    order = torch.randperm(len(out), generator=gen).tolist()
    return [out[i] for i in order]


def _warmup_linear(opt: Any, hyper: Hyper, epochs: int, n: int) -> Any:
    """The learning-rate schedule of every training stage: linear warm-up over ``hyper.warmup`` of
    the steps, then linear decay to 0 (transformers' own schedule)."""
    from transformers import get_linear_schedule_with_warmup

    total = epochs * ((n + hyper.batch_size - 1) // hyper.batch_size)
    return get_linear_schedule_with_warmup(opt, max(1, int(hyper.warmup * total)), total)


def _train_member(
    clf: Classifier,
    k: int,
    examples: Sequence[Example],
    log: Log,
    stop_after_epochs: int | None,
    on_epoch: OnEpoch | None,
) -> dict[tuple[int, int], Any]:
    """Train member ``k``; return what ``on_epoch`` said after each epoch (when not None)."""
    import torch

    hyper = clf.hyper
    seed = hyper.seed + k
    if hyper.tapt_epochs > 0:
        _tapt_member(clf, k, [e.text for e in examples], log)
    torch.manual_seed(seed)  # dropout
    params = clf.member_params(k)
    adapters = [p for n, p in params.items() if not n.startswith("head.")]
    opt = torch.optim.AdamW(
        [
            {"params": adapters, "lr": hyper.lr},
            {"params": list(clf.heads[k].parameters()), "lr": hyper.head_lr},
        ],
        weight_decay=hyper.weight_decay,
    )
    sched = _warmup_linear(opt, hyper, hyper.epochs, len(examples))
    gen = torch.Generator().manual_seed(seed)
    texts = [e.text for e in examples]
    labels = torch.tensor([e.label for e in examples])
    class_weight = None
    if hyper.balanced:
        counts = torch.bincount(labels, minlength=2).clamp(min=1).to(torch.float32)
        class_weight = (len(labels) / (2 * counts)) ** hyper.balance_power
    lengths = [len(ids) for ids in clf.tokenizer(texts, truncation=True, max_length=hyper.max_tokens)["input_ids"]]
    epochs = hyper.epochs if stop_after_epochs is None else min(hyper.epochs, stop_after_epochs)
    notes: dict[tuple[int, int], Any] = {}
    for epoch in range(1, epochs + 1):
        t0 = time.monotonic()
        clf.model.train()
        total_loss = 0.0
        for idx in batches(len(texts), lengths, hyper, gen):
            logits = clf.logits([texts[i] for i in idx], member=k, train=True)
            loss = torch.nn.functional.cross_entropy(logits, labels[idx], weight=class_weight)
            opt.zero_grad()
            loss.backward()
            opt.step()
            sched.step()
            total_loss += float(loss.detach()) * len(idx)
        clf.model.eval()
        log(
            f"member {k + 1}/{hyper.members} (seed {seed}) epoch {epoch}/{hyper.epochs}: "
            f"loss {total_loss / len(texts):.4f} ({time.monotonic() - t0:.0f} s)"
        )
        if on_epoch is not None and (note := on_epoch(k, epoch, clf)) is not None:
            notes[(k, epoch)] = note
    return notes


TAPT_SEED_OFFSET = 7919  # TAPT draws (head, masks, batches) from seed + this, apart from fine-tuning's


def mask_tokens(input_ids: Any, special: Any, share: float, vocab: int, mask_id: int, gen: Any) -> tuple[Any, Any]:
    """BERT masking: ``share`` of the non-special pieces are targets; of those 80% become [MASK],
    10% a random piece, 10% stay. Returns (masked ids, labels with -100 off the targets)."""
    import torch

    ids = input_ids.clone()
    pick = (torch.rand(ids.shape, generator=gen) < share) & ~special
    labels = torch.where(pick, input_ids, torch.full_like(input_ids, -100))
    roll = torch.rand(ids.shape, generator=gen)
    ids[pick & (roll < 0.8)] = mask_id
    rand = pick & (roll >= 0.8) & (roll < 0.9)
    ids[rand] = torch.randint(vocab, ids.shape, generator=gen)[rand]
    return ids, labels


def _tapt_member(clf: Classifier, k: int, texts: Sequence[str], log: Log) -> None:
    """Task-adaptive pre-training: masked-LM on ``texts`` (the training sentences only) for member
    ``k``'s adapters, before its classification fine-tuning.

    The wheel ships the bare BertModel (no MLM head), so a temporary head is built: a seeded dense +
    GELU + LayerNorm transform and a decoder tied to the frozen word embeddings with a trainable
    bias. Only the adapters are kept; the head is thrown away (it is not needed at inference).
    """
    import torch

    hyper = clf.hyper
    seed = hyper.seed + k + TAPT_SEED_OFFSET
    torch.manual_seed(seed)  # head init, dropout
    emb = clf.model.embeddings.word_embeddings.weight  # frozen, tied decoder
    transform = torch.nn.Sequential(
        torch.nn.Linear(emb.shape[1], emb.shape[1]), torch.nn.GELU(), torch.nn.LayerNorm(emb.shape[1], eps=1e-12)
    )
    bias = torch.nn.Parameter(torch.zeros(emb.shape[0]))
    adapters = list(clf.adapters[k].values())
    opt = torch.optim.AdamW(
        [{"params": adapters}, {"params": [*transform.parameters(), bias]}],
        lr=hyper.tapt_lr,
        weight_decay=hyper.weight_decay,
    )
    sched = _warmup_linear(opt, hyper, hyper.tapt_epochs, len(texts))
    gen = torch.Generator().manual_seed(seed)
    tok = clf.tokenizer
    lengths = [len(ids) for ids in tok(list(texts), truncation=True, max_length=hyper.max_tokens)["input_ids"]]
    encoder.use_member(clf.model, k)
    for epoch in range(1, hyper.tapt_epochs + 1):
        t0 = time.monotonic()
        clf.model.train()
        total_loss, count = 0.0, 0
        for idx in batches(len(texts), lengths, hyper, gen):
            batch = tok(
                [texts[i] for i in idx],
                truncation=True,
                max_length=hyper.max_tokens,
                padding=True,
                return_tensors="pt",
                return_special_tokens_mask=True,
            )
            special = batch["special_tokens_mask"].bool() | (batch["attention_mask"] == 0)
            ids, labels = mask_tokens(
                batch["input_ids"], special, hyper.tapt_mask, emb.shape[0], tok.mask_token_id, gen
            )
            target = labels != -100
            if not bool(target.any()):
                continue
            hidden = clf.model(input_ids=ids, attention_mask=batch["attention_mask"]).last_hidden_state
            logits = transform(hidden[target]) @ emb.T + bias
            loss = torch.nn.functional.cross_entropy(logits, labels[target])
            opt.zero_grad()
            loss.backward()
            opt.step()
            sched.step()
            total_loss += float(loss.detach()) * int(target.sum())
            count += int(target.sum())
        clf.model.eval()
        log(
            f"member {k + 1}/{hyper.members} TAPT epoch {epoch}/{hyper.tapt_epochs}: "
            f"MLM loss {total_loss / max(1, count):.4f} ({time.monotonic() - t0:.0f} s)"
        )
