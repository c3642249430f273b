"""``automate check``: output formats, exit status, bad input, and the pre-commit hook."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from core.check import CATALOGUE
from core.cli import main

ROOT = Path(__file__).parent.parent
SETUP = (
    "The robot has three arms. The first arm and the second arm are equipped with grippers, "
    "and a camera is mounted on the third arm.\n\n"
)
BAD = SETUP + "The camera identifies a ring.\nThen, the first arm grasped the ring.\n"
GOOD = SETUP + "The camera identifies a ring. Then, the first arm grasps the ring.\n"


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    status = main(["check", *argv])
    out = capsys.readouterr()
    return status, out.out, out.err


def json_findings(capsys: pytest.CaptureFixture[str], f: Path, text: str, *fields: str) -> list[tuple[str, ...]]:
    """``text`` written to ``f`` and checked with ``--format json``: each diagnostic as its rule, the
    text it covers, its suggestion and the other ``fields`` asked for ("message")."""
    f.write_text(text, encoding="utf-8")
    _status, out, _ = run(capsys, str(f), "--format", "json")
    return [
        (d["rule"], text[d["start"] : d["end"]], d["suggestion"], *(d[k] for k in fields))
        for d in json.loads(out)["documents"][0]["diagnostics"]
    ]


# -- bad input: no model needed, never a traceback -------------------------------------------
@pytest.mark.parametrize(
    ("content", "expect"),
    [
        (b"", "is empty"),
        (b"  \n\n \t\n", "is empty"),
        (b"The robot \x00\x01 has arms.", "binary"),
        (b"The robot has arms \xff\xfe.", "not valid UTF-8"),
    ],
    ids=["empty", "blank", "binary", "non-utf8"],
)
def test_unreadable_files_exit_2_with_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], content: bytes, expect: str
) -> None:
    f = tmp_path / "x.txt"
    f.write_bytes(content)
    status, out, err = run(capsys, str(f))
    assert status == 2
    assert expect in err and err.startswith("automate: error: ") and err.count("\n") == 1
    assert "Traceback" not in err


def test_missing_directory_and_huge_files_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    huge = tmp_path / "huge.txt"
    huge.write_bytes(b"The gripper grasps the ring. " * 100_000)
    for path, expect in ((tmp_path / "nope.txt", "no such file"), (tmp_path, "directory"), (huge, "too large")):
        status, _, err = run(capsys, str(path))
        assert status == 2 and expect in err and "Traceback" not in err


def test_no_file_is_a_usage_error(capsys: pytest.CaptureFixture[str]) -> None:
    status, _, err = run(capsys)
    assert status == 2 and "FILE" in err


def test_rules_lists_the_whole_catalogue(capsys: pytest.CaptureFixture[str]) -> None:
    status, out, _ = run(capsys, "--rules", "--format", "json")
    assert status == 0
    rules = json.loads(out)["rules"]
    assert [r["id"] for r in rules] == list(CATALOGUE)
    for rid in (
        "tense",
        "modal",
        "verb-form",
        "condition-connector",
        "sequence-connector",
        "loop-connector",
        "otherwise-without-condition",
        "unknown-agent",
        "unresolved-pronoun",
        "no-action",
        "setup",
        "unknown-condition",
    ):
        assert rid in CATALOGUE
    assert all(r["explanation"] and r["example"] and r["fixed_example"] for r in rules)
    severities = {r["id"]: r["severity"] for r in rules}
    assert severities["unknown-agent"] == severities["unresolved-pronoun"] == "warning"
    assert severities["tense"] == severities["setup"] == "error"


# -- with the model ------------------------------------------------------------------------
@pytest.mark.model
def test_text_output_reads_like_a_compiler(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    f = tmp_path / "bad.txt"
    f.write_text(BAD, encoding="utf-8")
    status, out, _ = run(capsys, str(f))
    assert status == 1
    lines = out.splitlines()
    assert lines[0] == f'{f}:4:21: error[tense]: "grasped" is past tense; write "grasps"'
    assert lines[1] == "    Then, the first arm grasped the ring."
    assert re.fullmatch(r" {4}\s{20}\^~{6}  suggestion: grasps", lines[2])
    assert "1 error" in lines[-1]


@pytest.mark.model
def test_an_inverted_condition_is_a_connector_with_an_if_rewrite(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # "Should it remain covered, ..." was a modal error whose fix ("It remains") dropped the
    # condition, "let go" a past tense, and the step ran unconditionally
    f = tmp_path / "inverted.txt"
    text = (
        SETUP + "The first arm lifts the tissue. Should the region of interest still be covered, pull the flap. "
        "Should it remain covered, let go of the flap. The camera should identify a ring.\n"
    )
    assert json_findings(capsys, f, text) == [
        (
            "condition-connector",
            "Should the region of interest still be covered",
            # (it had been "If the region of interest still is covered")
            "If the region of interest is still covered",
        ),
        ("condition-connector", "Should it remain covered", "If it remains covered"),
        ("modal", "should identify", "identifies"),  # a modal elsewhere is still one
    ]
    # the imperative's exception leaves the other tenses as they were
    f.write_text(SETUP + "The first arm had reached the ring.\n", encoding="utf-8")
    _status, out, _ = run(capsys, str(f), "--format", "json")
    (d,) = json.loads(out)["documents"][0]["diagnostics"]
    assert d["message"] == '"had reached" is past perfect tense; write "reaches"'


@pytest.mark.model
def test_requirements_shall_is_a_modal_and_a_relative_step_keeps_its_branch(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # "shall" had been called the future tense; ", after which" in an if-sentence had been
    # rewritten "; then", which took the step out of the branch the author wrote it in
    f = tmp_path / "requirements.txt"
    text = (
        SETUP + "If the ring is close to the first arm, then the first arm shall reach the ring. "
        "If the target peg is far from the gripper, the gripper hands the ring over, after which the other arm "
        "reaches the target peg. The camera identifies a ring, after which the first arm reaches it.\n"
    )
    assert json_findings(capsys, f, text, "message") == [
        ("modal", "shall reach", "reaches", '"shall reach" carries the modal "shall"; write "reaches"'),
        ("sequence-connector", ", after which", ", and then", '"after which" orders the steps; write ", and then"'),
        ("sequence-connector", ", after which", "; then", '"after which" orders the steps; write "; then"'),
    ]


@pytest.mark.model
def test_a_misspelt_action_verb_gets_its_spelling(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # "identifes" had gone unflagged (the plan then said it knew no action `identife`), and
    # "grapss" had been a past tense with the fix "grapses"
    f = tmp_path / "typos.txt"
    text = SETUP + "The camera identifes a ring. The gripper grapss the ring. The first arm teaches the ring.\n"
    assert json_findings(capsys, f, text) == [("spelling", "identifes", "identifies"), ("spelling", "grapss", "grasps")]


@pytest.mark.model
def test_json_output_is_exactly_the_documented_shape(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad, good = tmp_path / "bad.txt", tmp_path / "good.txt"
    bad.write_text(BAD, encoding="utf-8")
    good.write_text(GOOD, encoding="utf-8")
    status, out, _ = run(capsys, str(bad), str(good), "--format", "json")
    assert status == 1
    data = json.loads(out)
    assert list(data) == ["documents"]
    assert [d["path"] for d in data["documents"]] == [str(bad), str(good)]
    (d,) = data["documents"][0]["diagnostics"]
    assert set(d) == {"rule", "severity", "start", "end", "line", "column", "message", "suggestion"}
    assert (d["rule"], d["severity"], d["line"], d["column"], d["suggestion"]) == ("tense", "error", 4, 21, "grasps")
    assert BAD[d["start"] : d["end"]] == "grasped"
    assert data["documents"][1]["diagnostics"] == []


@pytest.mark.model
def test_exit_status_0_on_clean_files_and_2_wins_over_1(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    good, bad = tmp_path / "good.txt", tmp_path / "bad.txt"
    good.write_text(GOOD, encoding="utf-8")
    bad.write_text(BAD, encoding="utf-8")
    assert run(capsys, str(good))[0] == 0
    assert run(capsys, *[str(p) for p in sorted((ROOT / "texts").glob("*.txt"))])[0] == 0
    status, out, err = run(capsys, str(bad), str(tmp_path / "missing.txt"), "--format", "json")
    assert status == 2 and "no such file" in err
    assert len(json.loads(out)["documents"]) == 1  # the readable file is still reported
    status, out, _ = run(capsys, str(good), str(tmp_path / "missing.txt"))
    assert status == 2 and out.strip().endswith("no problems in 1 file; 1 file not checked")


def _hook_script() -> str:
    doc = (ROOT / "docs" / "pre-commit.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```sh\n(.*?)```", doc, re.S)
    assert len(blocks) == 1
    return blocks[0]


def test_documented_pre_commit_config_is_valid_yaml() -> None:
    import yaml

    doc = (ROOT / "docs" / "pre-commit.md").read_text(encoding="utf-8")
    (block,) = re.findall(r"```yaml\n(.*?)```", doc, re.S)
    (hook,) = yaml.safe_load(block)["repos"][0]["hooks"]
    assert hook["entry"] == "automate check" and hook["language"] == "system"
    assert re.search(hook["files"], "texts/peg_transfer_robot.txt")


@pytest.mark.model
@pytest.mark.skipif(shutil.which("git") is None, reason="git is not installed")
def test_plain_git_hook_blocks_a_bad_commit_and_lets_a_good_one_through(tmp_path: Path) -> None:
    env = dict(os.environ)
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"
    if shutil.which("automate", path=env["PATH"]) is None:
        pytest.skip("the automate command is not installed")
    env.update(GIT_AUTHOR_NAME="t", GIT_AUTHOR_EMAIL="t@e", GIT_COMMITTER_NAME="t", GIT_COMMITTER_EMAIL="t@e")
    env.pop("GIT_DIR", None)
    env.pop("GIT_INDEX_FILE", None)

    def git(*args: str) -> subprocess.CompletedProcess[str]:
        return subprocess.run(["git", *args], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300)

    git("init", "-q")
    hook = tmp_path / ".git" / "hooks" / "pre-commit"
    hook.write_text(_hook_script(), encoding="utf-8")
    hook.chmod(0o755)
    (tmp_path / "texts").mkdir()
    text = tmp_path / "texts" / "proc.txt"
    text.write_text(BAD, encoding="utf-8")
    git("add", "texts/proc.txt")
    refused = git("commit", "-q", "-m", "bad")
    assert refused.returncode != 0
    assert "error[tense]" in refused.stdout + refused.stderr
    text.write_text(GOOD, encoding="utf-8")
    git("add", "texts/proc.txt")
    accepted = git("commit", "-q", "-m", "good")
    assert accepted.returncode == 0, accepted.stdout + accepted.stderr
    # a commit without procedure texts does not run the checker at all
    (tmp_path / "README").write_text("x", encoding="utf-8")
    git("add", "README")
    assert git("commit", "-q", "-m", "readme").returncode == 0


def test_excerpt_of_a_huge_sentence_is_cut_around_the_span() -> None:
    from core.commands.check import _excerpt
    from core.types import Diagnostic, DocumentResult, Sentence, Setup

    text = "Then, " + "the gripper grasps the ring and " * 1000 + "lifts it."
    doc = DocumentResult(text, (), (Sentence(0, 0, len(text), 0, text),), Setup())
    shown, lo, hi = _excerpt(doc, Diagnostic("long-sentence", "info", 0, len(text), 1, 1, "x"))
    assert len(shown) < 400 and (lo, hi) == (0, 300) and shown.endswith("…")
    shown, lo, hi = _excerpt(doc, Diagnostic("tense", "error", 5000, 5007, 1, 5001, "x"))
    assert shown.startswith("…") and shown[lo:hi] == text[5000:5007]
