"""The typed result of analysing a procedure text: the one boundary every other part reads.

The classifier, the checker, the planner, the simulation and the editor all consume these frozen
dataclasses and never a spaCy object, so that results can be cached, compared, shipped across
threads and turned into the JSON of ``automate extract`` in one place (:func:`document_to_json`).
All offsets are character offsets into the original text, end exclusive.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal

from core import ltl

SentenceKind = Literal["setup", "procedural", "descriptive"]
Severity = Literal["error", "warning", "info"]


@dataclass(frozen=True)
class Span:
    """A stretch of the original text: ``text == source[start:end]``."""

    text: str
    start: int
    end: int

    def to_json(self) -> dict[str, Any]:
        return {"text": self.text, "start": self.start, "end": self.end}


@dataclass(frozen=True)
class Arm:
    """An arm declared in the setup paragraph, e.g. ``first_arm`` carrying a gripper."""

    id: str  # "first_arm"
    ordinal: int  # 1
    instruments: tuple[str, ...]  # ("gripper",)
    aliases: tuple[str, ...]  # ("first arm", "gripper", "first gripper", ...)
    span: Span | None = None  # where the arm is declared, if anywhere
    names: tuple[str, ...] = ()  # what the setup calls it besides its ordinal: ("PSM1",), ("ECM",)

    @property
    def label(self) -> str:
        """ "first arm", or "first arm (PSM1)" when the setup names it."""
        word = self.id.replace("_", " ")
        return f"{word} ({', '.join(self.names)})" if self.names else word

    def to_json(self) -> dict[str, Any]:
        return {
            "id": self.id,
            "ordinal": self.ordinal,
            "instruments": list(self.instruments),
            "aliases": list(self.aliases),
            "names": list(self.names),
        }


@dataclass(frozen=True)
class Setup:
    arms: tuple[Arm, ...] = ()
    paragraph: int | None = 0  # index of the setup paragraph, None if the text has none
    # indices of the sentences that make up the setup (the whole paragraph, or its leading
    # run when the procedure starts in the same paragraph); empty when unknown
    sentences: tuple[int, ...] = ()

    def contains(self, sentence_index: int, paragraph: int) -> bool:
        """Whether a sentence belongs to the setup (kind ``setup``)."""
        if self.sentences:
            return sentence_index in self.sentences
        return self.paragraph is not None and paragraph == self.paragraph

    def arm(self, arm_id: str) -> Arm | None:
        return next((a for a in self.arms if a.id == arm_id), None)

    @property
    def arm_ids(self) -> frozenset[str]:
        return frozenset(a.id for a in self.arms)

    def to_json(self) -> dict[str, Any]:
        return {
            "arms": [a.to_json() for a in self.arms],
            "paragraph": self.paragraph,
            "sentences": list(self.sentences),
        }


@dataclass(frozen=True)
class Action:
    """One main action of a clause, with its PropBank-style roles and its LTL template."""

    verb: str  # lemma as written, e.g. "attain"
    action: str  # canonical action, e.g. "reach"
    agent: str | None  # arm id, None if unresolved
    object: str | None  # head lemma of ARG1, pronouns resolved, e.g. "ring"
    roles: dict[str, Span]  # "ARG0", "ARG1", "ARG2", "ARGM-ADV", "ARGM-DIS", "ARGM-TMP", "ARGM-MNR", ...
    template: ltl.Formula  # the action's template, e.g. Next(Atom("grasp", ("first_arm", "ring")))
    verb_span: Span  # the verb token(s) in the text
    condition: ltl.Formula | None = None  # the condition atom(s) guarding this action, if any
    # Grammatical facts the checker reads (tense/modal/form rules):
    tense: str = "present"  # "present" | "past" | "perfect" | "future" | "imperative"
    modal: str | None = None  # "should", "must", ... when the action carries one
    form: str = "finite"  # "finite" | "ing" | "infinitive"
    passive: bool = False
    agent_span: Span | None = None  # the text that named the agent (for unknown-agent diagnostics)
    object_span: Span | None = None  # the text of the object (the pronoun itself if resolved)
    extra: dict[str, Any] = field(default_factory=dict, compare=False, hash=False)

    @property
    def operators(self) -> list[str]:
        return ltl.operators(self.template)

    @property
    def agent_label(self) -> str:
        """The agent as a reader sees it: the arm, each arm of a team ("first_arm+second_arm"), or "?"."""
        team = self.extra.get("agents")
        return self.agent or ("+".join(team) if team else "?")

    @property
    def object_label(self) -> str:
        """The object as a reader sees it: "ring", joined objects ("ring+peg", "ring|needle"), or "-"."""
        objects = self.extra.get("objects")
        if objects:
            return ("|" if self.extra.get("objects_joined") == "or" else "+").join(objects)
        return self.object or "-"

    def to_json(self) -> dict[str, Any]:
        return {
            "verb": self.verb,
            "action": self.action,
            "agent": self.agent,
            "object": self.object,
            "roles": {k: v.to_json() for k, v in self.roles.items()},
            "operators": self.operators,
            "template": ltl.unicode(self.template),
            "template_spot": ltl.spot(self.template),
            "span": self.verb_span.to_json(),
            "tense": self.tense,
            "modal": self.modal,
            "form": self.form,
            "passive": self.passive,
            "agent_span": self.agent_span.to_json() if self.agent_span else None,
            "object_span": self.object_span.to_json() if self.object_span else None,
            "extra": dict(self.extra),
        }


@dataclass(frozen=True)
class Diagnostic:
    """A broken or doubtful language constraint, at an exact span of the text."""

    rule: str  # stable id from the rule catalogue, e.g. "tense"
    severity: Severity
    start: int
    end: int
    line: int  # 1-based
    column: int  # 1-based
    message: str
    suggestion: str | None = None  # replacement text for [start, end), if there is one

    def to_json(self) -> dict[str, Any]:
        return {
            "rule": self.rule,
            "severity": self.severity,
            "start": self.start,
            "end": self.end,
            "line": self.line,
            "column": self.column,
            "message": self.message,
            "suggestion": self.suggestion,
        }


@dataclass(frozen=True)
class Sentence:
    index: int  # position in the document, 0-based
    start: int
    end: int
    paragraph: int  # 0-based paragraph index
    text: str
    kind: SentenceKind = "descriptive"
    actions: tuple[Action, ...] = ()
    templates: tuple[ltl.Formula, ...] = ()
    diagnostics: tuple[Diagnostic, ...] = ()
    score: float | None = None  # classifier P(procedural), None when no model was used
    # facts about the analysis itself, e.g. {"truncated_at_token": 1000, "tokens": 10004} when only
    # the start of an overlong sentence was analysed (the checker can say so)
    extra: dict[str, Any] = field(default_factory=dict, compare=False, hash=False)

    def to_json(self) -> dict[str, Any]:
        out = self._json()
        if self.extra:
            out["extra"] = dict(self.extra)
        return out

    def _json(self) -> dict[str, Any]:
        return {
            "index": self.index,
            "start": self.start,
            "end": self.end,
            "paragraph": self.paragraph,
            "text": self.text,
            "kind": self.kind,
            "score": self.score,
            "actions": [a.to_json() for a in self.actions],
            "templates": [ltl.unicode(t) for t in self.templates],
            "templates_spot": [ltl.spot(t) for t in self.templates],
            "diagnostics": [d.to_json() for d in self.diagnostics],
        }


@dataclass(frozen=True)
class Paragraph:
    index: int
    start: int
    end: int


@dataclass(frozen=True)
class DocumentResult:
    text: str
    paragraphs: tuple[Paragraph, ...]
    sentences: tuple[Sentence, ...]
    setup: Setup
    path: str | None = None
    diagnostics: tuple[Diagnostic, ...] = ()  # document-level ones (e.g. the `setup` rule)

    @property
    def all_diagnostics(self) -> list[Diagnostic]:
        out = list(self.diagnostics)
        for s in self.sentences:
            out.extend(s.diagnostics)
        return sorted(out, key=lambda d: (d.start, d.end, d.rule))

    def sentence_at(self, offset: int) -> Sentence | None:
        for s in self.sentences:
            if s.start <= offset <= s.end:
                return s
        return None

    @property
    def templates(self) -> list[tuple[int, ltl.Formula]]:
        """Every template with the index of the sentence it came from, in text order."""
        return [(s.index, t) for s in self.sentences for t in s.templates]


def document_to_json(doc: DocumentResult) -> dict[str, Any]:
    """The DOC object of ``automate extract --format json``; lifted templates use the setup's arm ids."""
    arm_ids = doc.setup.arm_ids
    sentences = []
    for s in doc.sentences:
        js = s.to_json()
        js["templates_lifted"] = [ltl.unicode(ltl.lift(t, arm_ids)) for t in s.templates]
        for a, ja in zip(s.actions, js["actions"]):
            ja["template_lifted"] = ltl.unicode(ltl.lift(a.template, arm_ids))
        sentences.append(js)
    return {
        "path": doc.path,
        "setup": doc.setup.to_json(),
        "sentences": sentences,
        "diagnostics": [d.to_json() for d in doc.diagnostics],
    }
