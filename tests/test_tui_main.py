"""``automate-edit`` on a path it cannot edit: one line on stderr and exit status 2, no traceback."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest


def run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "automate_tui", *args],
        capture_output=True,
        text=True,
        timeout=60,
        stdin=subprocess.DEVNULL,
    )


@pytest.mark.parametrize(
    ("content", "needle"),
    [(None, "is a directory"), (b"\x00\x01\x02binary", "binary"), ("café".encode("latin-1"), "not valid UTF-8")],
)
def test_bad_paths_exit_2_with_one_line(tmp_path: Path, content: bytes | None, needle: str) -> None:
    p = tmp_path / "input"
    if content is None:
        p.mkdir()
    else:
        p.write_bytes(content)
    proc = run(str(p))
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("automate-edit: error:") and needle in lines[0]
    assert "Traceback" not in proc.stderr


def test_help_lists_the_keys() -> None:
    proc = run("--help")
    assert proc.returncode == 0
    assert "FILE" in proc.stdout and "ctrl+s" in proc.stdout


def test_startup_path_imports_no_model_library() -> None:
    code = (
        "import sys, automate_tui.__main__, automate_tui.app\n"
        "heavy = [m for m in ('spacy', 'torch', 'transformers', 'clingo', 'mujoco', 'rerun') if m in sys.modules]\n"
        "print(','.join(heavy))"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == ""
