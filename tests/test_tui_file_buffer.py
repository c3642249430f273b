"""Saving never loses text: encoding and line endings kept, atomic replace, changes on disk seen."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from automate_tui.file_buffer import FileBuffer
from core.textio import InputError

TEXT = "The robot has two arms.\n\nThe first arm grasps the ring.\n"


@pytest.mark.parametrize(
    ("encoding", "newline", "raw"),
    [
        ("utf-8", "\n", TEXT.encode()),
        ("utf-8", "\r\n", TEXT.replace("\n", "\r\n").encode()),
        ("utf-8-sig", "\r\n", b"\xef\xbb\xbf" + TEXT.replace("\n", "\r\n").encode()),
        ("utf-8-sig", "\n", b"\xef\xbb\xbf" + "Le bras saisit l’anneau.\n".encode()),
    ],
)
def test_save_keeps_encoding_and_line_endings(tmp_path: Path, encoding: str, newline: str, raw: bytes) -> None:
    p = tmp_path / "proc.txt"
    p.write_bytes(raw)
    buf = FileBuffer.open(p)
    assert (buf.encoding, buf.newline) == (encoding, newline)
    assert "\r" not in buf.text
    buf.save(buf.text + "Then it lifts it.\n")
    data = p.read_bytes()
    assert data.startswith(b"\xef\xbb\xbf") == (encoding == "utf-8-sig")
    body = data.decode(encoding)
    assert body.endswith("Then it lifts it." + newline)
    if newline == "\r\n":
        assert body.count("\r\n") == body.count("\n")
    assert body.replace("\r\n", "\n") == buf.text


def test_missing_file_is_created_on_first_save(tmp_path: Path) -> None:
    p = tmp_path / "new.txt"
    buf = FileBuffer.open(p)
    assert buf.text == "" and not buf.exists and not p.exists()
    buf.save("The first arm reaches the ring.\n")
    assert p.read_text(encoding="utf-8") == "The first arm reaches the ring.\n"
    assert buf.exists and not buf.changed_on_disk()


def test_save_is_atomic_and_leaves_no_temporary_file(tmp_path: Path) -> None:
    p = tmp_path / "proc.txt"
    p.write_text(TEXT, encoding="utf-8")
    os.chmod(p, 0o640)
    buf = FileBuffer.open(p)
    inode = p.stat().st_ino
    buf.save("changed\n")
    assert p.read_text(encoding="utf-8") == "changed\n"
    assert p.stat().st_ino != inode  # replaced by rename, not rewritten in place
    assert p.stat().st_mode & 0o777 == 0o640
    assert sorted(x.name for x in tmp_path.iterdir()) == ["proc.txt"]


def test_failed_save_keeps_the_old_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    p = tmp_path / "proc.txt"
    p.write_text(TEXT, encoding="utf-8")
    buf = FileBuffer.open(p)

    def boom(src: str, dst: str) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", boom)
    with pytest.raises(OSError):
        buf.save("new text\n")
    assert p.read_text(encoding="utf-8") == TEXT
    assert sorted(x.name for x in tmp_path.iterdir()) == ["proc.txt"]


def test_change_on_disk_is_detected_but_touch_is_not(tmp_path: Path) -> None:
    p = tmp_path / "proc.txt"
    p.write_text(TEXT, encoding="utf-8")
    buf = FileBuffer.open(p)
    assert not buf.changed_on_disk()
    os.utime(p, ns=(p.stat().st_atime_ns, p.stat().st_mtime_ns + 5_000_000_000))
    assert not buf.changed_on_disk()  # same bytes
    p.write_text(TEXT + "Someone else wrote this.\n", encoding="utf-8")
    assert buf.changed_on_disk()
    assert buf.reload().endswith("Someone else wrote this.\n")
    assert not buf.changed_on_disk()
    p.unlink()
    assert buf.changed_on_disk()


@pytest.mark.parametrize(
    ("make", "needle"),
    [
        (lambda p: p.mkdir(), "directory"),
        (lambda p: p.write_bytes(b"\x89PNG\r\n\x1a\n\x00\x00"), "binary"),
        (lambda p: p.write_bytes("caf\xe9\n".encode("latin-1")), "UTF-8"),
    ],
)
def test_unreadable_paths_raise_one_line(tmp_path: Path, make, needle: str) -> None:  # type: ignore[no-untyped-def]
    p = tmp_path / "bad"
    make(p)
    with pytest.raises(InputError, match=needle) as info:
        FileBuffer.open(p)
    assert "\n" not in str(info.value)


def test_missing_directory_is_refused(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="does not exist"):
        FileBuffer.open(tmp_path / "nope" / "x.txt")
