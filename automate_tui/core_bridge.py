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
        self.path: str | None = None
        self.task: str | None = None
        self._last_problems: tuple[Any, ...] = ()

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

            if self._analyzer is None:
                self._analyzer = Analyzer()
            self._session = AnalysisSession(analyzer=self._analyzer, path=self.path)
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
        makes this one moot, and it returns None without analysing.

        When a task is known (the user planned for one), the planner's problems with the
        templates (conditions it cannot read) go back to the checker as diagnostics.
        """
        with self._lock:
            if cancelled is not None and cancelled():
                return None
            if path is not None:
                self.path = path
            session = self._ensure_session()
            doc: DocumentResult = session.update(text)
            if self.task is not None:
                problems = self._problems(doc, self.task)
                if problems != self._last_problems:
                    self._last_problems = problems
                    doc = session.update(text, problems=problems)
        return doc

    @staticmethod
    def _problems(doc: DocumentResult, task: str) -> tuple[Any, ...]:
        from core.planning import compile_templates

        return tuple(compile_templates(doc, task).problems)

    def set_task(self, task: str | None) -> None:
        """The task the text is for; its planner problems are checked live from now on."""
        with self._lock:
            if task != self.task:
                self.task = task
                self._last_problems = ()

    def load_scorer(self) -> str:
        """Load the procedural-sentence classifier and plug it into the analyzer; return its name.

        Raises if the weights are missing; the analysis then keeps the rule-based sentence kinds.
        """
        import torch

        # The editor scores a sentence or two at a time, next to the parser and the UI: one
        # intra-op thread. With the default (all cores) the OpenMP workers spin against the
        # other threads, and one sentence took 1.6 s instead of 50 ms on a busy 2-core machine.
        torch.set_num_threads(1)
        from core.classifier import TransformerScorer

        scorer = TransformerScorer()
        scorer.load()
        scorer.score(["The first arm grasps the ring."])
        with self._lock:
            if self._analyzer is None:
                from core.pipeline import Analyzer

                self._analyzer = Analyzer()
            self._analyzer.set_scorer(scorer)
            self._session = None  # the next update re-derives every sentence kind with the scores
            self._last_problems = ()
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
    def export(self, doc: DocumentResult, base: str, task: str) -> tuple[list[str], list[str]]:
        """Write ``BASE.ltl`` (Unicode), ``BASE.spot`` (Spot), ``BASE.lp`` (the ASP program the
        templates compile to for ``task``) and ``BASE.json`` (what ``automate extract`` prints)."""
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
        extract = {"documents": [document_to_json(doc)]}  # the shape `automate extract --format json` prints
        js.write_text(json.dumps(extract, ensure_ascii=False, indent=2) + "\n", encoding="utf-8")
        written.append(str(js))
        from core.planning import compile_templates

        compiled = compile_templates(doc, task)
        lp = stem.with_name(stem.name + ".lp")
        lp.write_text(compiled.asp if compiled.asp.endswith("\n") else compiled.asp + "\n", encoding="utf-8")
        written.append(str(lp))
        for p in compiled.problems:
            where = f"sentence {p.sentence + 1}: " if p.sentence is not None else ""
            problems.append(f"{where}{p.message}")
        return written, problems
