"""The ``automate`` command line: one subcommand module per job, registered here.

Each module in :mod:`core.commands` exposes ``register(subparsers)``, which adds its parser and
sets ``func`` (``args -> exit status``). Modules are imported lazily so that ``automate --help``
stays fast and a subcommand never pays for another's heavy imports.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys

# name -> (module, one-line help). Order is the order of `automate --help`.
SUBCOMMANDS: dict[str, tuple[str, str]] = {
    "extract": ("core.commands.extract", "extract setup, actions and LTL templates from procedure texts"),
    "check": ("core.commands.check", "check procedure texts against the domain language constraints"),
    "classify": ("core.commands.classify", "score sentences as procedural or not with the trained classifier"),
    "train-classifier": ("core.commands.train_classifier", "train the procedural-sentence classifier"),
    "scenarios": ("core.commands.scenarios", "generate a seeded suite of planning scenarios"),
    "plan": ("core.commands.plan", "plan a task with Clingo from a procedure text and a scenario"),
    "simulate": ("core.commands.simulate", "run a plan in MuJoCo and record it to a Rerun .rrd file"),
    "bench": ("core.commands.bench", "benchmarks: planning, simulation, analysis, classifier"),
}


def _quiet_libraries() -> None:
    # transformers/tokenizers/torch print progress and advice on import; a normal run prints none.
    os.environ.setdefault("TRANSFORMERS_VERBOSITY", "error")
    os.environ.setdefault("TOKENIZERS_PARALLELISM", "false")
    os.environ.setdefault("HF_HUB_OFFLINE", "1")
    os.environ.setdefault("TRANSFORMERS_OFFLINE", "1")
    os.environ.setdefault("HF_HUB_DISABLE_PROGRESS_BARS", "1")


def build_parser(argv: list[str]) -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="automate",
        description="Turn a robot-task procedure in constrained English into actions, LTL templates, plans and recordings.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    wanted = next((a for a in argv if not a.startswith("-")), None)
    for name, (module, help_text) in SUBCOMMANDS.items():
        if wanted == name:
            try:
                importlib.import_module(module).register(sub)
                continue
            except ModuleNotFoundError as exc:
                if exc.name != module:
                    raise
        sub.add_parser(name, help=help_text, add_help=False)
    return parser


def main(argv: list[str] | None = None) -> int:
    _quiet_libraries()
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser(argv)
    args = parser.parse_args(argv)
    func = getattr(args, "func", None)
    if args.command is None:
        parser.print_help()
        return 2
    if func is None:
        print(f"automate: error: '{args.command}' is not available in this build", file=sys.stderr)
        return 2
    try:
        return int(func(args) or 0)
    except KeyboardInterrupt:
        print("automate: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    sys.exit(main())
