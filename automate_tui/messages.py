"""Every message the editor's parts send each other: edits in, results out, user choices.

Workers never touch widgets; they post one of these and the app hands the payload to the
widgets that render it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from textual.message import Message

from core.types import Diagnostic, DocumentResult


class AnalysisRequested(Message):
    """The text changed (or a re-analysis is wanted): analyse version ``version`` of it."""

    def __init__(self, text: str, version: int) -> None:
        super().__init__()
        self.text = text
        self.version = version


class AnalysisState(Message):
    """What the analysis is doing: ``"model loading"``, ``"parsing"``, ``"up to date"``, ..."""

    def __init__(self, state: str, detail: str = "") -> None:
        super().__init__()
        self.state = state
        self.detail = detail


class AnalysisReady(Message):
    """A whole-document result (diagnostics included) for text version ``version``."""

    def __init__(self, result: DocumentResult, version: int, elapsed_s: float) -> None:
        super().__init__()
        self.result = result
        self.version = version
        self.elapsed_s = elapsed_s


class WorkerFailed(Message):
    """A background job raised: say so, keep the editor and its text as they are."""

    def __init__(self, job: str, error: str) -> None:
        super().__init__()
        self.job = job
        self.error = error


class ScorerReady(Message):
    """The procedural-sentence classifier finished loading in the background."""

    def __init__(self, name: str) -> None:
        super().__init__()
        self.name = name


class DiagnosticChosen(Message):
    """The user picked a diagnostic in the panel: move the cursor to it."""

    def __init__(self, diagnostic: Diagnostic) -> None:
        super().__init__()
        self.diagnostic = diagnostic


class PlanStepChosen(Message):
    """The user picked a plan step: highlight the sentence it came from."""

    def __init__(self, sentence: int | None) -> None:
        super().__init__()
        self.sentence = sentence


class TemplateChosen(Message):
    """The user picked a template: move the cursor to its sentence."""

    def __init__(self, sentence: int) -> None:
        super().__init__()
        self.sentence = sentence


@dataclass(frozen=True)
class PlanRequest:
    """What the plan dialog returns: a task and a scenario file."""

    task: str
    scenario: str
    timeout: float = 30.0


class PlanStarted(Message):
    def __init__(self, request: PlanRequest) -> None:
        super().__init__()
        self.request = request


class PlanReady(Message):
    """The planner answered (found, unsatisfiable or timeout)."""

    def __init__(self, request: PlanRequest, result: Any, elapsed_s: float) -> None:
        super().__init__()
        self.request = request
        self.result = result
        self.elapsed_s = elapsed_s


class SimProgress(Message):
    def __init__(self, done: int, total: int, label: str) -> None:
        super().__init__()
        self.done = done
        self.total = total
        self.label = label


class SimFinished(Message):
    """The simulation ended and its recording is on disk at ``rrd`` (if one was asked for)."""

    def __init__(self, request: PlanRequest, result: Any, rrd: str | None) -> None:
        super().__init__()
        self.request = request
        self.result = result
        self.rrd = rrd


class ExportDone(Message):
    def __init__(self, paths: list[str], problems: list[str]) -> None:
        super().__init__()
        self.paths = paths
        self.problems = problems


class CatalogueReady(Message):
    """The rule catalogue, imported off the UI thread (None and ``error`` if it could not be)."""

    def __init__(self, catalogue: dict[str, Any] | None, error: str = "") -> None:
        super().__init__()
        self.catalogue = catalogue
        self.error = error
