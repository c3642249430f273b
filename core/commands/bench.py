"""``automate bench KIND``: each benchmark lives beside what it measures and registers itself here."""

from __future__ import annotations

import argparse
import importlib

# kind -> (module with register(subparsers), help)
BENCHES: dict[str, tuple[str, str]] = {
    "analysis": ("core.bench_analysis", "analysis time of a 200-sentence document, cold, warm and incremental"),
    "check": ("core.check.bench", "checker: cold check, warm full check, one-character edit re-analysis"),
    "classifier": ("core.classifier.bench", "classifier latency (cold, cached) and added memory"),
    "planning": ("core.planning.bench", "template program against the expert program on the scenario suites"),
    "simulation": ("sim.bench", "the scenario suites run through the simulation with both programs"),
}


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    parser = sub.add_parser("bench", help="benchmarks: planning, simulation, analysis, classifier")
    kinds = parser.add_subparsers(dest="bench", metavar="KIND", required=True)
    for name, (module, help_text) in BENCHES.items():
        try:
            importlib.import_module(module).register(kinds)
        except ModuleNotFoundError as exc:
            if exc.name is None or not module.startswith(exc.name):
                raise
            kinds.add_parser(name, help=f"{help_text} (not available in this build)")
