"""The editor's only door into the headless core: analysis, planning, simulation, export.

Everything heavy (spaCy, torch, clingo, mujoco) is imported here lazily, inside the calls that
workers make, so that ``automate-edit`` paints before any model is loaded. There is no NLP or
planning logic here: each method forwards to the core and returns its typed result.
"""

from __future__ import annotations

import json
import threading
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from core.types import DocumentResult, document_to_json

TASKS = ("peg", "tissue")


@dataclass(frozen=True)
class ScenarioChoice:
    """One scenario file of a standard suite, as offered in the plan dialog."""

    task: str
    name: str
    path: str


def scenario_roots() -> list[Path]:
    """Where the standard suites live: ``scenarios/`` in the project and in the working directory."""
    roots = [Path(__file__).resolve().parent.parent / "scenarios", Path.cwd() / "scenarios"]
    out: list[Path] = []
    for r in roots:
        if r.is_dir() and r.resolve() not in [o.resolve() for o in out]:
            out.append(r)
    return out


def _task_of(path: Path) -> str | None:
    for part in reversed(path.parts[:-1]):
        for task in TASKS:
            if part.startswith(task):
                return task
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    found = data.get("task") if isinstance(data, dict) else None
    return found if isinstance(found, str) and found in TASKS else None


def list_scenarios(task: str | None = None, limit: int = 500) -> list[ScenarioChoice]:
    """Scenario files of the standard suites, sorted by suite then name."""
    found: list[ScenarioChoice] = []
    for root in scenario_roots():
        for p in sorted(root.rglob("*.json")):
            t = _task_of(p)
            if t is None or (task is not None and t != task):
                continue
            rel = p.relative_to(root)
            found.append(ScenarioChoice(t, str(rel.with_suffix("")), str(p)))
            if len(found) >= limit:
                return found
    return found


class CoreBridge:
    """Holds the incremental analysis session; one analysis at a time (a lock), any thread."""

    def __init__(self, load_classifier: bool = True) -> None:
        self.load_classifier = load_classifier
        self._lock = threading.Lock()
        self._session: Any = None
        self._analyzer: Any = None
        self.scorer_name: str | None = None

    # -- analysis -------------------------------------------------------------------------
    def model_loaded(self) -> bool:
        try:
            from core import nlp
        except ImportError:
            return False
        is_loaded = getattr(nlp, "is_loaded", None)
        return bool(is_loaded()) if callable(is_loaded) else False

    def _ensure_session(self) -> Any:
        if self._session is None:
            from core.pipeline import Analyzer

            from core.session import AnalysisSession

            self._analyzer = Analyzer()
            self._session = AnalysisSession(analyzer=self._analyzer)
        return self._session

    def analyze(self, text: str, path: str | None = None) -> DocumentResult:
        """The whole document result, diagnostics included (the checker's incremental session)."""
        doc = self.analyze_latest(text, path)
        assert doc is not None
        return doc

    def analyze_latest(
        self, text: str, path: str | None = None, cancelled: Callable[[], bool] | None = None
    ) -> DocumentResult | None:
        """Like :meth:`analyze`, but ``cancelled`` is asked once the lock is ours: a newer edit
        makes this one moot, and it returns None without analysing."""
        with self._lock:
            if cancelled is not None and cancelled():
                return None
            doc: DocumentResult = self._ensure_session().update(text)
        if path is not None and doc.path is None:
            from dataclasses import replace

            doc = replace(doc, path=path)
        return doc

    def load_scorer(self) -> str:
        """Load the procedural-sentence classifier and plug it into the analyzer; return its name."""
        from core.classifier import TransformerScorer

        scorer = TransformerScorer()
        warm = getattr(scorer, "score", None)
        if callable(warm):
            warm(["The first arm grasps the ring."])
        with self._lock:
            self._ensure_session()
            self._analyzer.set_scorer(scorer)
            reset = getattr(self._session, "reset", None)
            if callable(reset):
                reset()
        self.scorer_name = type(scorer).__name__
        return self.scorer_name

    # -- catalogue --------------------------------------------------------------------------
    @staticmethod
    def catalogue() -> dict[str, Any]:
        from core.check import CATALOGUE

        return dict(CATALOGUE)

    # -- planning -------------------------------------------------------------------------------
    @staticmethod
    def load_scenario(path: str, task: str | None = None) -> Any:
        from core.planning import load_scenario

        return load_scenario(path, task=task)

    def plan(self, doc: DocumentResult, task: str, scenario: str, timeout: float = 30.0) -> Any:
        from core.planning import plan

        scn = self.load_scenario(scenario, task)
        return plan(doc, task, scn, program="templates", timeout=timeout)

    def simulate(
        self,
        doc: DocumentResult,
        task: str,
        scenario: str,
        rrd: str | None,
        progress: Callable[[int, int, str], None] | None = None,
    ) -> Any:
        from sim import simulate

        scn = self.load_scenario(scenario, task)
        return simulate(doc, task, scn, program="templates", rrd=rrd, images=False, progress=progress)

    # -- export ---------------------------------------------------------------------------------
    def export(self, doc: DocumentResult, base: str) -> tuple[list[str], list[str]]:
        """Write ``BASE.ltl`` (Unicode), ``BASE.spot`` (Spot), ``BASE.lp`` (ASP), ``BASE.json``."""
        from core import ltl

        written: list[str] = []
        problems: list[str] = []
        stem = Path(base)
        templates = doc.templates
        uni = stem.with_name(stem.name + ".ltl")
        uni.write_text("".join(f"{ltl.unicode(t)}\t% sentence {i + 1}\n" for i, t in templates), encoding="utf-8")
        written.append(str(uni))
        spot = stem.with_name(stem.name + ".spot")
        spot.write_text("".join(f"{ltl.spot(t)}\n" for _, t in templates), encoding="utf-8")
        written.append(str(spot))
        js = stem.with_name(stem.name + ".json")
        js.write_text(json.dumps(document_to_json(doc), ensure_ascii=False, indent=2) + "\n", encoding="utf-8")
        written.append(str(js))
        try:
            from core.planning import compile_templates
        except ImportError as exc:
            problems.append(f"ASP program not written: the planner is not available ({exc})")
            return written, problems
        compiled = compile_templates(doc)
        asp, messages = _asp_parts(compiled)
        lp = stem.with_name(stem.name + ".lp")
        lp.write_text(asp if asp.endswith("\n") else asp + "\n", encoding="utf-8")
        written.append(str(lp))
        problems.extend(messages)
        return written, problems


def _asp_parts(compiled: Any) -> tuple[str, list[str]]:
    """``compile_templates`` gives the ASP text and the per-template problems; accept its shapes."""
    if isinstance(compiled, str):
        return compiled, []
    if isinstance(compiled, tuple) and compiled and isinstance(compiled[0], str):
        probs = compiled[1] if len(compiled) > 1 else []
        return compiled[0], [str(p) for p in probs]
    asp = getattr(compiled, "program", None) or getattr(compiled, "asp", None) or getattr(compiled, "text", None)
    probs = getattr(compiled, "problems", None) or getattr(compiled, "messages", None) or []
    return str(asp if asp is not None else compiled), [str(p) for p in probs]
