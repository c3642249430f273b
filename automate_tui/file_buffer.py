"""The file behind the editor: load, atomic save, and noticing when someone else changed it.

Kept apart from the widgets so that what protects the user's text (encoding and line endings
kept, atomic replace, on-disk change detection) can be tested without a terminal.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

from core.textio import InputError, read_text


@dataclass(frozen=True)
class DiskState:
    """What the file looked like on disk when we last read or wrote it."""

    mtime_ns: int
    size: int
    digest: str


def _digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _disk_state(path: Path) -> DiskState | None:
    try:
        st = path.stat()
        data = path.read_bytes()
    except (FileNotFoundError, IsADirectoryError, NotADirectoryError):
        return None
    return DiskState(st.st_mtime_ns, st.st_size, _digest(data))


class FileBuffer:
    """One procedure file: its path, encoding and line endings, and the last state we saw on disk.

    ``text`` always uses ``"\\n"``; :meth:`save` writes the file's own line endings back.
    A path that does not exist yet is a new file, created by the first save.
    """

    def __init__(self, path: str | Path, text: str = "", encoding: str = "utf-8", newline: str = "\n") -> None:
        self.path = Path(path)
        self.text = text
        self.encoding = encoding
        self.newline = newline
        self.disk: DiskState | None = None

    @classmethod
    def open(cls, path: str | Path) -> FileBuffer:
        """Open ``path``; raise :class:`InputError` (one line) if it cannot be edited as text."""
        p = Path(path)
        if not p.exists():
            parent = p.parent if str(p.parent) else Path(".")
            if not parent.is_dir():
                raise InputError(f"{p}: directory {parent} does not exist")
            return cls(p)
        loaded = read_text(p)
        buf = cls(p, loaded.text, loaded.encoding, loaded.newline)
        buf.disk = _disk_state(p)
        return buf

    @property
    def exists(self) -> bool:
        return self.disk is not None

    def encode(self, text: str) -> bytes:
        body = text.replace("\n", self.newline) if self.newline != "\n" else text
        return body.encode(self.encoding)

    def changed_on_disk(self) -> bool:
        """True when the file on disk is no longer what we last loaded or saved.

        A cheap ``stat`` first; the contents are hashed only when size or mtime moved, so a
        ``touch`` alone is not a change.
        """
        try:
            st = self.path.stat()
        except (FileNotFoundError, NotADirectoryError):
            return self.disk is not None
        if self.disk is None:
            return True
        if (st.st_mtime_ns, st.st_size) == (self.disk.mtime_ns, self.disk.size):
            return False
        now = _disk_state(self.path)
        if now is None or now.digest != self.disk.digest:
            return True
        self.disk = now
        return False

    def accept_disk(self) -> None:
        """The user chose to keep their text: what is on disk now counts as seen."""
        self.disk = _disk_state(self.path)

    def reload(self) -> str:
        """Read the file again from disk (after the user chose to); return its text."""
        loaded = read_text(self.path)
        self.text, self.encoding, self.newline = loaded.text, loaded.encoding, loaded.newline
        self.disk = _disk_state(self.path)
        return self.text

    def save(self, text: str, path: str | Path | None = None) -> Path:
        """Write atomically: a temporary file in the same directory, fsync, then ``os.replace``."""
        target = Path(path) if path is not None else self.path
        data = self.encode(text)
        directory = target.parent if str(target.parent) else Path(".")
        mode = None
        if target.exists():
            mode = target.stat().st_mode & 0o7777
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=directory)
        try:
            with os.fdopen(fd, "wb") as fh:
                fh.write(data)
                fh.flush()
                os.fsync(fh.fileno())
            os.chmod(tmp, mode if mode is not None else 0o666 & ~_umask())
            os.replace(tmp, target)
        except BaseException:
            with contextlib.suppress(FileNotFoundError):
                os.unlink(tmp)
            raise
        self.path = target
        self.text = text
        st = target.stat()
        self.disk = DiskState(st.st_mtime_ns, st.st_size, _digest(data))
        return target


def _umask() -> int:
    current = os.umask(0)
    os.umask(current)
    return current
