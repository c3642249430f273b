"""What every subcommand shares: reading files, one-line errors, JSON and rich output."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Iterator
from typing import Any

from core.textio import InputError, LoadedText, read_text


def add_format(parser: argparse.ArgumentParser, default: str = "text") -> None:
    parser.add_argument(
        "--format", choices=("text", "json"), default=default, help=f"output format (default: {default})"
    )


def error(message: str) -> None:
    """Print one clear line to stderr, the way every subcommand reports bad input."""
    print(f"automate: error: {message}", file=sys.stderr)


def read_files(paths: list[str]) -> Iterator[LoadedText | InputError]:
    """Yield each file's text, or the InputError that says why it could not be read."""
    for path in paths:
        try:
            yield read_text(path)
        except InputError as exc:
            yield exc


def print_json(obj: Any) -> None:
    sys.stdout.write(json.dumps(obj, ensure_ascii=False, indent=2) + "\n")


def console() -> Any:
    from rich.console import Console

    return Console(highlight=False, soft_wrap=False)
