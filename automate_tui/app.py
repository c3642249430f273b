"""The editor application: layout, key bindings, and the message → worker → message glue.

Workers call :class:`~automate_tui.core_bridge.CoreBridge` in threads and post results from
:mod:`automate_tui.messages`; the handlers here pass them to widgets, which only render.
"""

from __future__ import annotations

import functools
import time
from collections.abc import Callable, Iterable
from datetime import datetime
from pathlib import Path
from typing import Any, Literal, TypeVar

from textual import on, work
from textual.app import App, ComposeResult, SystemCommand
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.events import AppFocus
from textual.screen import Screen
from textual.timer import Timer
from textual.widget import Widget
from textual.widgets import Footer, TabbedContent, TabPane, TextArea
from textual.worker import Worker, WorkerState, get_current_worker

from automate_tui.core_bridge import CoreBridge
from automate_tui.file_buffer import FileBuffer
from automate_tui.messages import (
    AnalysisReady,
    AnalysisRequested,
    AnalysisState,
    DiagnosticChosen,
    ExportDone,
    PlanReady,
    PlanRequest,
    PlanStarted,
    PlanStepChosen,
    ScorerReady,
    SimFinished,
    SimProgress,
    TemplateChosen,
    WorkerFailed,
)
from automate_tui.offsets import LineIndex, map_span, shift_map
from automate_tui.screens.confirm_screen import ConfirmScreen
from automate_tui.screens.help_screen import HelpScreen
from automate_tui.screens.path_dialog import PathDialog
from automate_tui.screens.plan_dialog import PlanDialog
from automate_tui.widgets.actions_table import ActionsTable
from automate_tui.widgets.diagnostics_panel import DiagnosticsPanel
from automate_tui.widgets.plan_panel import PlanPanel
from automate_tui.widgets.procedure_editor import ProcedureEditor
from automate_tui.widgets.setup_panel import SetupPanel
from automate_tui.widgets.status_bar import StatusBar
from automate_tui.widgets.status_line import StatusLine
from automate_tui.widgets.templates_panel import TemplatesPanel
from core.types import Diagnostic, DocumentResult, Sentence

W = TypeVar("W", bound=Widget)

EDITOR_KEYS = [
    ("ctrl+z / ctrl+y", "undo / redo"),
    ("ctrl+x/c/v", "cut / copy / paste"),
    ("ctrl+home / ctrl+end", "start / end of the text (with shift: select)"),
    ("tab", "next panel (shift+tab: previous)"),
    ("enter (panel)", "go to the diagnostic, template or plan step"),
]


def _error_text(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    return f"{type(exc).__name__}: {text[0] if text else ''}".rstrip(": ")


M = TypeVar("M")


def _while_running(handler: Callable[[Any, M], None]) -> Callable[[Any, M], None]:
    """Drop a message (a worker's result, an edit event) that is handled while the app shuts down.

    Textual removes the screens before its message loop stops, so a result that a worker posted
    just before the quit would otherwise be rendered into widgets that are gone, and crash the exit.
    """

    @functools.wraps(handler)
    def handle(app: Any, message: M) -> None:
        if app.is_running:
            handler(app, message)

    return handle


class AutomateEditApp(App[int]):
    CSS_PATH = str(Path(__file__).with_name("app.tcss"))
    TITLE = "automate-edit"
    BINDINGS = [
        Binding("ctrl+s", "save", "Save", priority=True),
        Binding("ctrl+q", "quit", "Quit", priority=True),
        Binding("f1", "help", "Help"),
        Binding("ctrl+f", "apply_fix", "Fix", priority=True),
        Binding("f3", "next_diagnostic", "Next diag", priority=True),
        Binding("shift+f3", "previous_diagnostic", "Prev diag", show=False, priority=True),
        Binding("f4", "toggle_scope", "Sentence/doc", priority=True),
        Binding("f5", "plan", "Plan", priority=True),
        Binding("f8", "simulate", "Simulate", priority=True),
        Binding("f9", "export", "Export", priority=True),
    ]

    def __init__(
        self,
        buffer: FileBuffer,
        *,
        bridge: CoreBridge | None = None,
        load_classifier: bool = True,
        debounce_s: float = 0.06,
        watch_interval_s: float = 2.0,
        cursor_blink: bool = True,
    ) -> None:
        super().__init__()
        self.buffer = buffer
        self.bridge = bridge or CoreBridge(load_classifier=load_classifier)
        self.debounce_s = debounce_s
        self.watch_interval_s = watch_interval_s
        self.cursor_blink = cursor_blink
        self.result: DocumentResult | None = None
        self.version = 0
        self.applied_version = -1
        self.latencies: list[float] = []
        self.last_plan: PlanRequest | None = None
        self.plan_result: Any = None
        self.sim_result: Any = None
        self._debounce: Timer | None = None
        self._last_edit = time.perf_counter()
        self._asking_disk = False
        self._scorer_started = False
        self._shown_key: tuple[object, ...] | None = None
        self._parts: dict[type[Widget], Widget] = {}
        self._last_analysis_error = ""

    # -- layout -------------------------------------------------------------------------------
    def compose(self) -> ComposeResult:
        parts: list[Widget] = [
            ProcedureEditor(self.buffer.text, id="editor"),
            StatusLine(id="status-line"),
            DiagnosticsPanel(id="diagnostics"),
            SetupPanel(id="setup"),
            ActionsTable(id="actions"),
            TemplatesPanel(id="templates"),
            PlanPanel(id="plan"),
            StatusBar(id="status-bar"),
        ]
        self._parts = {type(w): w for w in parts}
        editor, status_line, diagnostics, setup, actions, templates, plan, status_bar = parts
        with Horizontal(id="main"):
            with Vertical(id="left"):
                yield editor
                yield status_line
                yield diagnostics
            with TabbedContent(id="right"):
                with TabPane("Analysis", id="tab-analysis"):
                    yield setup
                    yield actions
                    yield templates
                with TabPane("Plan", id="tab-plan"):
                    yield plan
        yield status_bar
        yield Footer()

    def part(self, kind: type[W]) -> W:
        """A widget of the main screen, also while a dialog is on top (``query_one`` looks there)."""
        widget = self._parts.get(kind)
        if widget is None:
            return self.screen_stack[0].query_one(kind)
        assert isinstance(widget, kind)
        return widget

    @property
    def editor(self) -> ProcedureEditor:
        return self.part(ProcedureEditor)

    @property
    def status(self) -> StatusBar:
        return self.part(StatusBar)

    def on_mount(self) -> None:
        self.editor.cursor_blink = self.cursor_blink
        self.editor.focus()
        self.status.file_name = str(self.buffer.path)
        self.sub_title = str(self.buffer.path)
        self.set_interval(self.watch_interval_s, self.check_disk)
        # Paint first: the first analysis imports spaCy, which holds the GIL for a while.
        self.call_after_refresh(lambda: self.post_message(AnalysisRequested(self.editor.text, self.version)))

    # -- live analysis: edit → message → worker → message → widgets ----------------------------
    @on(TextArea.Changed, "#editor")
    @_while_running
    def _text_changed(self, event: TextArea.Changed) -> None:
        self.version += 1
        self._last_edit = time.perf_counter()
        text = self.editor.text
        self.status.modified = text != self.buffer.text or not self.buffer.exists
        self.post_message(AnalysisRequested(text, self.version))

    def on_analysis_requested(self, message: AnalysisRequested) -> None:
        if self._debounce is not None:
            self._debounce.stop()
        text, version = message.text, message.version
        if version == 0 or self.debounce_s <= 0:
            self._debounce = None
            self.run_analysis(text, version)
            return
        self._debounce = self.set_timer(self.debounce_s, lambda: self.run_analysis(text, version))

    @work(thread=True, exclusive=True, group="analysis", exit_on_error=False)
    def run_analysis(self, text: str, version: int) -> None:
        worker = get_current_worker()
        loaded = self.bridge.model_loaded()
        self.post_message(AnalysisState("parsing" if loaded else "model loading"))
        t0 = time.perf_counter()
        try:
            doc = self.bridge.analyze_latest(text, str(self.buffer.path), cancelled=lambda: worker.is_cancelled)
        except Exception as exc:  # a core failure must not take the editor down
            self.post_message(WorkerFailed("analysis", _error_text(exc)))
            return
        if doc is not None and not worker.is_cancelled:
            self.post_message(AnalysisReady(doc, version, time.perf_counter() - t0))

    @_while_running
    def on_analysis_state(self, message: AnalysisState) -> None:
        if message.state == "parsing" and self.status.state == "model loading":
            return
        self.status.state = message.state

    @_while_running
    def on_analysis_ready(self, message: AnalysisReady) -> None:
        if message.version < self.applied_version:
            return
        self.applied_version = message.version
        self._last_analysis_error = ""
        doc = self.result = message.result
        current = message.version == self.version
        if current:
            self.latencies.append(time.perf_counter() - self._last_edit)
        self.status.state = "up to date" if current else "parsing"
        diagnostics = doc.all_diagnostics
        self.editor.set_diagnostics(diagnostics, doc.text)
        self.part(DiagnosticsPanel).show(diagnostics)
        self.part(SetupPanel).show(doc.setup)
        self.status.errors = sum(d.severity == "error" for d in diagnostics)
        self.status.warnings = sum(d.severity == "warning" for d in diagnostics)
        self._shown_key = None
        self._follow_cursor()
        if not self._scorer_started and self.bridge.load_classifier:
            self._scorer_started = True
            self.status.extra = "classifier loading"
            self.load_scorer()

    @work(thread=True, exclusive=True, group="scorer", exit_on_error=False)
    def load_scorer(self) -> None:
        try:
            name = self.bridge.load_scorer()
        except Exception as exc:
            self.post_message(WorkerFailed("classifier", _error_text(exc)))
            return
        self.post_message(ScorerReady(name))

    @_while_running
    def on_scorer_ready(self, message: ScorerReady) -> None:
        self.status.extra = f"classifier: {message.name}"
        self.post_message(AnalysisRequested(self.editor.text, self.version))

    # -- the cursor drives the status line and the analysis panels ------------------------------
    @on(TextArea.SelectionChanged, "#editor")
    @_while_running
    def _cursor_moved(self, event: TextArea.SelectionChanged) -> None:
        self._follow_cursor()

    def _offset_in_result(self, offset: int) -> int:
        """Map a cursor offset in the current text onto the (maybe older) analysed text."""
        if self.result is None or self.result.text == self.editor.text:
            return offset
        mapped = map_span(offset, offset, shift_map(self.editor.text, self.result.text))
        return mapped[0] if mapped else offset

    def current_sentence(self) -> Sentence | None:
        if self.result is None:
            return None
        return self.result.sentence_at(self._offset_in_result(self.editor.cursor_offset))

    def _follow_cursor(self) -> None:
        editor = self.editor
        sentence = self.current_sentence()
        where = ""
        if sentence is not None:
            n = len(sentence.actions)
            where = f"sentence {sentence.index + 1} · {sentence.kind} · {n} action{'s' if n != 1 else ''}"
            if sentence.score is not None:
                where += f" · P(procedural) {sentence.score:.2f}"
        self.part(StatusLine).show(editor.diagnostics_at(editor.cursor_offset), where)
        actions = self.part(ActionsTable)
        # Re-render the panels only when what they show changed (not on every keystroke).
        templates = tuple(self.result.templates) if self.result is not None else ()
        key = (sentence, actions.whole_document, templates)
        if key == self._shown_key:
            return
        self._shown_key = key
        actions.show(self.result, sentence)
        self.part(TemplatesPanel).show(self.result, sentence.index if sentence else None)

    def _sentence_location(self, index: int) -> tuple[int, int] | None:
        if self.result is None or not (0 <= index < len(self.result.sentences)):
            return None
        s = self.result.sentences[index]
        start = s.start
        if self.result.text != self.editor.text:
            mapped = map_span(s.start, s.start, shift_map(self.result.text, self.editor.text))
            start = mapped[0] if mapped else s.start
        return LineIndex(self.editor.text).location(start)

    def on_diagnostic_chosen(self, message: DiagnosticChosen) -> None:
        for d, start, _end in self.editor.live_diagnostics():
            if d == message.diagnostic:
                self.editor.move_cursor(self.editor.offset_to_location(start), center=True)
                self.editor.focus()
                return

    def on_template_chosen(self, message: TemplateChosen) -> None:
        loc = self._sentence_location(message.sentence)
        if loc is not None:
            self.editor.move_cursor(loc, center=True)

    def on_plan_step_chosen(self, message: PlanStepChosen) -> None:
        if message.sentence is None or self.result is None or message.sentence >= len(self.result.sentences):
            self.editor.set_focus_span(None)
            return
        s = self.result.sentences[message.sentence]
        self.editor.set_focus_span((s.start, s.end), self.result.text)
        loc = self._sentence_location(message.sentence)
        if loc is not None:
            offset = self.editor.wrapped_document.location_to_offset(loc)
            self.editor.scroll_to(y=max(0, offset.y - 2), animate=False)

    def action_toggle_scope(self) -> None:
        actions = self.part(ActionsTable)
        actions.whole_document = not actions.whole_document
        self._shown_key = None
        self._follow_cursor()

    # -- diagnostics: navigate and fix -----------------------------------------------------------
    def _target_diagnostic(self) -> tuple[Diagnostic, int, int] | None:
        live = self.editor.live_diagnostics()
        panel = self.part(DiagnosticsPanel)
        if panel.has_focus and panel.current is not None:
            return next((t for t in live if t[0] == panel.current), None)
        here = self.editor.diagnostics_at(self.editor.cursor_offset)
        with_fix = [d for d in here if d.suggestion is not None] or here
        if not with_fix:
            return None
        return next((t for t in live if t[0] == with_fix[0]), None)

    def action_apply_fix(self) -> None:
        target = self._target_diagnostic()
        if target is None:
            self.notify("No diagnostic under the cursor (F3 goes to the next one).", severity="warning")
            return
        d, start, end = target
        if d.suggestion is None:
            self.notify(f"[{d.rule}] has no automatic fix: {d.message}", severity="warning")
            return
        editor = self.editor
        loc0, loc1 = editor.offset_to_location(start), editor.offset_to_location(end)
        old = editor.document.get_text_range(loc0, loc1)
        editor.replace(d.suggestion, loc0, loc1)
        editor.move_cursor(editor.offset_to_location(start + len(d.suggestion)))
        editor.focus()
        self.notify(f"fixed [{d.rule}]: {old!r} → {d.suggestion!r}", timeout=3)

    def _jump(self, forward: bool) -> None:
        live = sorted(self.editor.live_diagnostics(), key=lambda t: t[1])
        if not live:
            self.notify("No diagnostics.", timeout=2)
            return
        here = self.editor.cursor_offset
        if forward:
            target = next((t for t in live if t[1] > here), live[0])
        else:
            target = next((t for t in reversed(live) if t[1] < here), live[-1])
        self.editor.move_cursor(self.editor.offset_to_location(target[1]), center=True)
        self.editor.focus()

    def action_next_diagnostic(self) -> None:
        self._jump(True)

    def action_previous_diagnostic(self) -> None:
        self._jump(False)

    # -- files ------------------------------------------------------------------------------------
    def action_save(self) -> None:
        if self.buffer.changed_on_disk():

            def answered(answer: str | None) -> None:
                if answer == "overwrite":
                    self._save()

            self.push_screen(
                ConfirmScreen(
                    f"{self.buffer.path} changed on disk since it was opened. Overwrite it with your text?",
                    [("overwrite", "Overwrite"), ("cancel", "Cancel")],
                ),
                answered,
            )
            return
        self._save()

    def _save(self) -> bool:
        try:
            path = self.buffer.save(self.editor.text)
        except OSError as exc:
            self.notify(
                f"not saved: {exc.strerror or exc} ({self.buffer.path}); your text is still here", severity="error"
            )
            return False
        self.status.modified = False
        self.notify(f"saved {path}", timeout=2)
        return True

    def busy_jobs(self) -> list[str]:
        """Jobs that write files or compute something the user asked for, still running."""
        # not finished rather than running: a job just started is pending until its thread runs
        return sorted(
            {w.group for w in self.workers if w.group in ("plan", "simulate", "export") and not w.is_finished}
        )

    async def action_quit(self) -> None:
        busy = self.busy_jobs()
        if busy:

            def answered_busy(answer: str | None) -> None:
                if answer == "quit":
                    self.call_later(self._quit_checking_changes)

            self.push_screen(
                ConfirmScreen(
                    f"{', '.join(busy)} still running (a recording would be cut short). Quit anyway?",
                    [("cancel", "Keep running"), ("quit", "Quit")],
                ),
                answered_busy,
            )
            return
        self._quit_checking_changes()

    def _quit_checking_changes(self) -> None:
        if not self.status.modified:
            self.exit(0)
            return

        def answered(answer: str | None) -> None:
            if answer == "save" and self._save() or answer == "discard":
                self.exit(0)

        self.push_screen(
            ConfirmScreen(
                f"{self.buffer.path.name} has unsaved changes. Save them before quitting?",
                [("save", "Save and quit"), ("discard", "Quit without saving"), ("cancel", "Cancel")],
            ),
            answered,
        )

    def on_app_focus(self, event: AppFocus) -> None:
        self.check_disk()

    def check_disk(self) -> None:
        if not self.is_running or self._asking_disk or not self.buffer.changed_on_disk():
            return
        self._asking_disk = True
        gone = not self.buffer.path.exists()
        if gone:
            question = f"{self.buffer.path} was deleted on disk. Keep your text (it is written back on save)?"
            choices = [("keep", "Keep my text")]
        else:
            lost = " (your unsaved changes are lost)" if self.status.modified else ""
            question = f"{self.buffer.path} changed on disk. Reload it{lost}, or keep your text?"
            choices = [("reload", "Reload from disk"), ("keep", "Keep my text")]

        def answered(answer: str | None) -> None:
            self._asking_disk = False
            if answer == "reload":
                try:
                    text = self.buffer.reload()
                except Exception as exc:
                    self.notify(f"cannot reload: {exc}", severity="error")
                    self.buffer.accept_disk()
                    return
                self.editor.load_text(text)
                self.status.modified = False
            else:
                self.buffer.accept_disk()
                self.status.modified = True

        self.push_screen(ConfirmScreen(question, choices, cancel="keep"), answered)

    def notify(
        self,
        message: str,
        *,
        title: str = "",
        severity: Literal["information", "warning", "error"] = "information",
        timeout: float | None = None,
        markup: bool = False,
    ) -> None:
        """Notifications quote the user's text and rule ids in brackets: no markup by default."""
        super().notify(message, title=title, severity=severity, timeout=timeout, markup=markup)

    # -- help and commands ------------------------------------------------------------------------
    def key_help(self) -> list[tuple[str, str]]:
        keys = [(b.key, b.description or b.action) for b in self.BINDINGS if isinstance(b, Binding)]
        return [*keys, ("ctrl+p", "command palette"), *EDITOR_KEYS]

    def action_help(self) -> None:
        self.push_screen(HelpScreen(self.bridge.catalogue, self.key_help()))

    def get_system_commands(self, screen: Screen[Any]) -> Iterable[SystemCommand]:
        yield from super().get_system_commands(screen)
        yield SystemCommand("Save", "Save the file (ctrl+s)", self.action_save)
        yield SystemCommand(
            "Apply fix", "Apply the suggested fix of the diagnostic under the cursor", self.action_apply_fix
        )
        yield SystemCommand("Next diagnostic", "Move the cursor to the next diagnostic", self.action_next_diagnostic)
        yield SystemCommand("Plan", "Choose a task and a scenario, then run the planner (F5)", self.action_plan)
        yield SystemCommand("Simulate and record", "Simulate the plan and record a .rrd (F8)", self.action_simulate)
        yield SystemCommand(
            "Export", "Write the templates, the ASP program and the extract JSON (F9)", self.action_export
        )
        yield SystemCommand(
            "Toggle actions scope", "Actions of the sentence or of the whole document", self.action_toggle_scope
        )
        yield SystemCommand(
            "Rules and keys", "The language rules with examples, and the key bindings", self.action_help
        )

    # -- plan ----------------------------------------------------------------------------------------
    def action_plan(self) -> None:
        last = self.last_plan
        task = last.task if last else self._guess_task()  # a tissue text opened on the peg suite
        self.push_screen(PlanDialog(task, last.scenario if last else ""), self._plan_chosen)

    def _plan_chosen(self, request: PlanRequest | None) -> None:
        if request is None:
            return
        self.last_plan = request
        self.bridge.set_task(request.task)
        self.post_message(PlanStarted(request))
        self.run_plan(request, self.editor.text)

    @_while_running
    def on_plan_started(self, message: PlanStarted) -> None:
        self.part(TabbedContent).active = "tab-plan"
        self.part(PlanPanel).planning(message.request)

    @work(thread=True, exclusive=True, group="plan", exit_on_error=False)
    def run_plan(self, request: PlanRequest, text: str) -> None:
        t0 = time.perf_counter()
        try:
            doc = self.bridge.analyze(text, str(self.buffer.path))
            result = self.bridge.plan(doc, request.task, request.scenario, timeout=request.timeout)
        except Exception as exc:
            self.post_message(WorkerFailed("plan", _error_text(exc)))
            return
        self.post_message(PlanReady(request, result, time.perf_counter() - t0))

    @_while_running
    def on_plan_ready(self, message: PlanReady) -> None:
        self.plan_result = message.result
        self.part(PlanPanel).show_plan(message.request, message.result, message.elapsed_s)
        self.post_message(AnalysisRequested(self.editor.text, self.version))  # with the planner's problems

    # -- simulate ---------------------------------------------------------------------------------
    def default_rrd(self, task: str) -> str:
        stamp = datetime.now().strftime("%Y%m%d-%H%M%S")
        p = self.buffer.path
        return str(p.with_name(f"{p.stem}-{task}-{stamp}.rrd"))

    def action_simulate(self) -> None:
        if self.last_plan is None:
            self.push_screen(
                PlanDialog(self._guess_task(), title="Simulate: choose a task and a scenario", action="Next"),
                self._ask_rrd,
            )
            return
        self._ask_rrd(self.last_plan)

    def _ask_rrd(self, request: PlanRequest | None) -> None:
        if request is None:
            return
        self.last_plan = request

        def chosen(path: str | None) -> None:
            if path:
                self._simulate(request, path)

        self.push_screen(
            PathDialog(
                f"Simulate {request.task} on {Path(request.scenario).stem} and record to:",
                self.default_rrd(request.task),
                "Simulate",
            ),
            chosen,
        )

    def _simulate(self, request: PlanRequest, rrd: str) -> None:
        self.part(TabbedContent).active = "tab-plan"
        self.part(PlanPanel).sim_started(rrd)
        self.run_simulation(request, self.editor.text, rrd)

    @work(thread=True, exclusive=True, group="simulate", exit_on_error=False)
    def run_simulation(self, request: PlanRequest, text: str, rrd: str) -> None:
        last = [0.0]

        def progress(done: int, total: int, label: str) -> None:
            now = time.perf_counter()
            if now - last[0] > 0.05 or done >= total:
                last[0] = now
                self.post_message(SimProgress(done, total, label))

        try:
            doc = self.bridge.analyze(text, str(self.buffer.path))
            result = self.bridge.simulate(doc, request.task, request.scenario, rrd, progress=progress)
        except Exception as exc:
            self.post_message(WorkerFailed("simulation", _error_text(exc)))
            return
        self.post_message(SimFinished(request, result, str(getattr(result, "rrd", None) or rrd)))

    @_while_running
    def on_sim_progress(self, message: SimProgress) -> None:
        self.part(PlanPanel).sim_progress(message.done, message.total, message.label)

    @_while_running
    def on_sim_finished(self, message: SimFinished) -> None:
        self.sim_result = message.result
        self.part(PlanPanel).sim_finished(message.result, message.rrd)
        self.notify(f"recorded {message.rrd} — open it with: rerun {message.rrd}", timeout=8)

    # -- export ------------------------------------------------------------------------------------
    def action_export(self) -> None:
        p = self.buffer.path
        dialog = PathDialog(
            "Export to BASE.ltl (Unicode), BASE.spot (Spot), BASE.lp (ASP) and BASE.json (extract). BASE:",
            str(p.with_suffix("")),
            "Export",
            task=self.last_plan.task if self.last_plan else self._guess_task(),
        )

        def chosen(base: str | None) -> None:
            if base:
                self.bridge.set_task(dialog.chosen_task)
                self.run_export(self.editor.text, base, dialog.chosen_task)

        self.push_screen(dialog, chosen)

    def _guess_task(self) -> str:
        text = self.editor.text.lower()
        return "tissue" if text.count("tissue") + text.count("flap") > text.count("ring") + text.count("peg") else "peg"

    @work(thread=True, exclusive=True, group="export", exit_on_error=False)
    def run_export(self, text: str, base: str, task: str) -> None:
        try:
            doc = self.bridge.analyze(text, str(self.buffer.path))
            paths, problems = self.bridge.export(doc, base, task)
        except Exception as exc:
            self.post_message(WorkerFailed("export", _error_text(exc)))
            return
        self.post_message(ExportDone(paths, problems))

    @_while_running
    def on_export_done(self, message: ExportDone) -> None:
        self.post_message(AnalysisRequested(self.editor.text, self.version))  # with the planner's problems
        text = "exported " + ", ".join(message.paths)
        if message.problems:
            text += f"\n{len(message.problems)} problem(s): " + "; ".join(message.problems[:3])
        self.notify(text, severity="warning" if message.problems else "information", timeout=8)

    # -- failures -------------------------------------------------------------------------------------
    @_while_running
    def on_worker_failed(self, message: WorkerFailed) -> None:
        if message.job == "classifier":
            self.status.extra = "no classifier (rule-based sentence kinds)"
            self.log.warning(f"classifier not loaded: {message.error}")
            return
        if message.job == "analysis":
            self.status.state = "error"
            if message.error == self._last_analysis_error:
                return  # the same failure on every keystroke: said once
            self._last_analysis_error = message.error
        elif message.job == "plan":
            self.part(PlanPanel).failed(f"plan failed: {message.error}")
        elif message.job == "simulation":
            self.part(PlanPanel).sim_failed(f"simulation failed: {message.error}")
        self.notify(f"{message.job} failed: {message.error}", severity="error", timeout=10)

    @_while_running
    def on_worker_state_changed(self, event: Worker.StateChanged) -> None:
        if event.state == WorkerState.ERROR and event.worker.error is not None:
            self.notify(f"{event.worker.group} failed: {_error_text(event.worker.error)}", severity="error")
