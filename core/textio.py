"""Reading user files safely: every failure becomes one clear line, never a traceback.

The editor keeps the encoding and line endings of a file so that a save writes them back as they
were; the command line only needs the text.
"""

from __future__ import annotations

import codecs
from dataclasses import dataclass
from pathlib import Path

# Above this the NLP pipeline would take minutes; say so instead of hanging.
MAX_BYTES = 2 * 1024 * 1024


class InputError(Exception):
    """A file that cannot be read as a procedure text; ``str(err)`` is the one-line message."""


@dataclass(frozen=True)
class LoadedText:
    path: str
    text: str  # with "\n" line endings
    encoding: str  # "utf-8" or "utf-8-sig"
    newline: str  # "\n", "\r\n" or "\r": what the file used


def detect_newline(raw: str) -> str:
    if "\r\n" in raw:
        return "\r\n"
    if "\r" in raw:
        return "\r"
    return "\n"


def read_text(path: str | Path, max_bytes: int = MAX_BYTES) -> LoadedText:
    p = Path(path)
    if not p.exists():
        raise InputError(f"{p}: no such file")
    if p.is_dir():
        raise InputError(f"{p}: is a directory, not a text file")
    try:
        data = p.read_bytes()
    except OSError as exc:
        raise InputError(f"{p}: cannot read ({exc.strerror or exc})") from None
    if len(data) > max_bytes:
        raise InputError(
            f"{p}: {len(data) / 1e6:.1f} MB is too large to analyse (limit {max_bytes / 1e6:.1f} MB); split the procedure"
        )
    if b"\x00" in data:
        raise InputError(f"{p}: looks like a binary file (it contains NUL bytes), not a procedure text")
    encoding = "utf-8-sig" if data.startswith(codecs.BOM_UTF8) else "utf-8"
    try:
        raw = data.decode(encoding)
    except UnicodeDecodeError as exc:
        raise InputError(
            f"{p}: not valid UTF-8 (byte 0x{data[exc.start]:02x} at offset {exc.start}); save the file as UTF-8"
        ) from None
    newline = detect_newline(raw)
    text = raw.replace("\r\n", "\n").replace("\r", "\n")
    return LoadedText(str(p), text, encoding, newline)
