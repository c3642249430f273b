"""``automate classify`` as a user runs it: scores for any input, quiet stderr, clear weight errors."""

from __future__ import annotations

import hashlib
import io
import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from core.classifier.data import default_location
from core.classifier.model import WEIGHTS_DIR

REPO = Path(__file__).resolve().parents[1]
SPKS = default_location(REPO)


def automate(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "core.cli", *args], capture_output=True, text=True, cwd=REPO, timeout=300
    )


@pytest.mark.model
def test_classify_lines_scores_awkward_input_quietly(tmp_path: Path) -> None:
    long_sentence = "Grasp the tissue and retract it " + "very " * 2000 + "gently."
    lines = [
        "Then, the gripper grasps the ring.",
        "",
        "   ",
        "Complications are rare in experienced hands.",
        long_sentence,
        "La pince saisit l'anneau et le place sur la tige.",
        "🤖 🔧 ✂️",
        "...",
    ]
    f = tmp_path / "in.txt"
    f.write_text("\n".join(lines) + "\n", encoding="utf-8")
    proc = automate("classify", "--lines", str(f), "--format", "json")
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr == "", "no warnings or progress noise on a normal run"
    rows = json.loads(proc.stdout)["sentences"]
    assert [r["text"] for r in rows] == [line.strip() for line in lines if line.strip()]
    for r in rows:
        assert set(r) >= {"text", "procedural", "score"}
        assert 0.0 <= r["score"] <= 1.0
        assert r["procedural"] == (r["score"] >= 0.5)
    by_text = {r["text"]: r for r in rows}
    assert by_text["Then, the gripper grasps the ring."]["procedural"] is True
    assert by_text["Complications are rare in experienced hands."]["procedural"] is False


@pytest.mark.model
def test_classify_segments_a_document_into_sentences(tmp_path: Path) -> None:
    f = tmp_path / "doc.txt"
    f.write_text(
        "The robot has two arms.\n\nThe first arm grasps the needle. Then, it pulls the thread.\n", encoding="utf-8"
    )
    proc = automate("classify", str(f))
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr == ""
    out = proc.stdout.strip().splitlines()
    assert len(out) == 3
    assert out[1].endswith("The first arm grasps the needle.")
    assert "procedural" in out[1].split()[1]


@pytest.mark.model
def test_classify_a_document_combines_the_grammar_with_the_model() -> None:
    text = REPO / "texts" / "tissue_retraction_robot.txt"
    proc = automate("classify", str(text), "--format", "json")
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr == ""
    rows = json.loads(proc.stdout)["sentences"]
    by_text = {r["text"]: r for r in rows}
    for r in rows:
        assert 0.0 <= r["score"] <= 1.0, "the raw model score of every sentence, setup ones included"
        assert r["procedural"] == (r["kind"] == "procedural")
    setup = by_text["The third arm holds a camera."]
    scene = by_text["A flap of fat tissue covers a region of interest."]
    assert setup["kind"] == "setup" and not setup["procedural"]
    assert scene["kind"] == "descriptive" and not scene["procedural"]
    assert by_text["Then, the gripper grasps the tissue at the point."]["procedural"]
    # The model alone (--raw) takes both for steps: the grammar is what keeps them out.
    raw = {
        r["text"]: r
        for r in json.loads(automate("classify", "--raw", str(text), "--format", "json").stdout)["sentences"]
    }
    assert raw.keys() == by_text.keys()
    assert all(r["procedural"] == (r["score"] >= 0.5) for r in raw.values())
    assert raw[setup["text"]]["procedural"] and raw[scene["text"]]["procedural"]
    assert raw[scene["text"]]["score"] == scene["score"]


@pytest.mark.model
def test_extract_with_the_classifier_keeps_its_scores() -> None:
    proc = automate("extract", "--classifier", "--format", "json", "texts/peg_transfer_robot.txt")
    assert proc.returncode == 0, proc.stderr
    sentences = json.loads(proc.stdout)["documents"][0]["sentences"]
    for s in sentences:
        if s["kind"] == "setup":
            assert s["score"] is None
        else:
            assert 0.0 <= s["score"] <= 1.0
    assert [s["kind"] for s in sentences][:4] == ["setup", "setup", "descriptive", "descriptive"]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--threshold", "0.3"], "use it with --lines or --raw"),
        (["--lines", "--threshold", "1.5"], "between 0 and 1"),
    ],
)
def test_classify_rejects_a_threshold_it_cannot_use(args: list[str], message: str, tmp_path: Path) -> None:
    f = tmp_path / "in.txt"
    f.write_text("The gripper grasps the ring.\n", encoding="utf-8")
    proc = automate("classify", *args, str(f))
    assert proc.returncode == 2
    assert proc.stdout == ""
    assert proc.stderr.count("\n") == 1 and message in proc.stderr


def test_missing_weights_name_the_training_command(tmp_path: Path) -> None:
    f = tmp_path / "in.txt"
    f.write_text("Cut the suture.\n", encoding="utf-8")
    proc = automate("classify", "--lines", str(f), "--weights", str(tmp_path / "nowhere"))
    assert proc.returncode != 0
    assert proc.stdout == ""
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("automate: error:")
    assert "automate train-classifier --data" in lines[0]


def test_corrupt_weights_name_the_training_command(tmp_path: Path) -> None:
    bad = tmp_path / "weights"
    shutil.copytree(WEIGHTS_DIR, bad)
    data = (bad / "head.safetensors").read_bytes()
    (bad / "head.safetensors").write_bytes(data[: len(data) // 3])
    f = tmp_path / "in.txt"
    f.write_text("Cut the suture.\n", encoding="utf-8")
    proc = automate("classify", "--lines", str(f), "--weights", str(bad))
    assert proc.returncode != 0
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "corrupt" in lines[0] and "automate train-classifier" in lines[0]
    assert "Traceback" not in proc.stderr


def test_unreadable_file_is_one_line(tmp_path: Path) -> None:
    proc = automate("classify", "--lines", str(tmp_path / "missing.txt"))
    assert proc.returncode != 0
    assert proc.stderr.strip().splitlines() == [f"automate: error: {tmp_path / 'missing.txt'}: no such file"]


def test_shipped_weights_are_small_and_documented() -> None:
    weights = WEIGHTS_DIR / "head.safetensors"
    assert weights.stat().st_size <= 10 * 1024 * 1024
    meta = json.loads((WEIGHTS_DIR / "meta.json").read_text(encoding="utf-8"))
    assert meta["weights_sha256"] == hashlib.sha256(weights.read_bytes()).hexdigest()
    assert len(meta["data"]["sha256"]) == 64 and meta["data"]["train"] == 1757
    assert meta["metrics"]["test"]["n"] == 420


@pytest.mark.model
@pytest.mark.skipif(not (SPKS / "SPKS.txt").is_file(), reason=f"SPKS data not found at {SPKS} (set AUTOMATE_SPKS)")
def test_shipped_weights_score_what_meta_json_reports() -> None:
    from core.classifier.data import load_spks
    from core.classifier.model import load
    from core.classifier.train import evaluate

    meta = json.loads((WEIGHTS_DIR / "meta.json").read_text(encoding="utf-8"))
    got = evaluate(load(), load_spks(SPKS).test).to_json()
    want = meta["metrics"]["test"]
    assert got["confusion"] == want["confusion"]
    for k in ("accuracy", "macro_f1", "weighted_f1"):
        assert got[k] == pytest.approx(want[k], abs=1e-3)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--workers", "0"], "--workers must be at least 1"),
        (["--members", "0"], "--members must be at least 1"),
        (["--validate", "--fold", "0"], "--fold must be 1, 2, 3 or 4"),
        (["--seed", "-1"], "--seed must be between 0 and"),
    ],
)
def test_train_classifier_rejects_bad_settings_in_one_line(args: list[str], message: str, tmp_path: Path) -> None:
    (tmp_path / "SPKS.txt").write_text("label@sentence\n__label__1@ Cut the tissue.\n", encoding="utf-8")
    proc = automate("train-classifier", "--data", str(tmp_path), "--out", str(tmp_path / "w"), *args)
    assert proc.returncode == 2
    assert len(proc.stderr.strip().splitlines()) == 1 and message in proc.stderr
    assert not (tmp_path / "w").exists(), "nothing is trained or written"


class _CountingScorer:
    def __init__(self) -> None:
        self.calls: list[int] = []

    def score(self, texts: list[str]) -> list[float]:
        self.calls.append(len(texts))
        return [len(t) / 100 for t in texts]


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_long_classification_shows_progress_on_a_terminal_only() -> None:
    from core.commands.classify import PROGRESS_CHUNK, _score_with_progress

    texts = [f"sentence {i}" for i in range(2 * PROGRESS_CHUNK + 5)]
    want = [len(t) / 100 for t in texts]
    piped, scorer = io.StringIO(), _CountingScorer()
    assert _score_with_progress(scorer, texts, stream=piped) == want
    assert piped.getvalue() == "" and scorer.calls == [len(texts)]
    tty, scorer = _Terminal(), _CountingScorer()
    assert _score_with_progress(scorer, texts, stream=tty) == want
    assert "classifying" in tty.getvalue() and f"{len(texts)}/{len(texts)}" in tty.getvalue()
    assert scorer.calls == [PROGRESS_CHUNK, PROGRESS_CHUNK, 5]
