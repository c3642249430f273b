"""``automate-edit FILE``: open a procedure text in the editor.

The file is checked before anything heavy is imported, so a bad path gives one line on stderr
and exit status 2 at once; the models load in the background after the editor has painted.
"""

from __future__ import annotations

import argparse
import os
import sys


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="automate-edit",
        description=(
            "Edit a robot-task procedure with live checking of the language constraints, the extracted "
            "setup, actions and LTL templates, and planning, simulation and export on demand."
        ),
        epilog="Keys: ctrl+s save, ctrl+q quit, F1 rules and keys, ctrl+p commands, ctrl+f apply fix, "
        "F3 next diagnostic, F5 plan, F8 simulate and record, F9 export.",
    )
    parser.add_argument("file", metavar="FILE", help="procedure text (UTF-8); created on first save if missing")
    parser.add_argument(
        "--no-classifier",
        action="store_true",
        help="do not load the transformer sentence classifier (rule-based sentence kinds only)",
    )
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(sys.argv[1:] if argv is None else argv)
    for key, value in (
        ("TRANSFORMERS_VERBOSITY", "error"),
        ("TOKENIZERS_PARALLELISM", "false"),
        ("HF_HUB_OFFLINE", "1"),
        ("TRANSFORMERS_OFFLINE", "1"),
        ("HF_HUB_DISABLE_PROGRESS_BARS", "1"),
    ):
        os.environ.setdefault(key, value)

    from automate_tui.file_buffer import FileBuffer
    from core.textio import InputError

    try:
        buffer = FileBuffer.open(args.file)
    except InputError as exc:
        print(f"automate-edit: error: {exc}", file=sys.stderr)
        return 2

    from automate_tui.app import AutomateEditApp

    app = AutomateEditApp(buffer, load_classifier=not args.no_classifier)
    code = int(app.run() or 0)
    # The text is saved (or the user chose not to) and no recording is being written (quit asks
    # first). Tearing down spaCy and torch object by object takes seconds: skip it.
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)


if __name__ == "__main__":
    sys.exit(main())
