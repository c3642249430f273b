"""The checker over a whole document: sentence-local findings plus the rules that need context.

Sentence-local work (:mod:`core.check.sentence`) is cached by sentence text; what needs the rest
of the document (the setup, the previous sentence for an otherwise, co-reference, the planner's
problems) is cheap and recomputed on every call, so a result never goes stale after an edit.
"""

from __future__ import annotations

import bisect
import re
import threading
import weakref
from collections import OrderedDict
from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace
from typing import Any

from core import ltl
from core.actions import (
    RewrittenStop,
    after_which,
    arrows,
    in_that_case,
    never_past,
    question_condition,
    rewritten_connectors,
    rewritten_stops,
    says_how_long,
    state_picks,
    step_opening,
    yes_no_question,
)
from core.check import inflect
from core.check.base import CheckVocab, Finding, finding, vocab_of
from core.check.connectors import connector_findings
from core.check.rules import CATALOGUE
from core.check.sentence import Mention, SentenceFacts, remap, remap_findings, sentence_facts
from core.document import item_value
from core.templates import GOAL
from core.types import Arm, Diagnostic, DocumentResult, Sentence, Setup

_CACHE_SIZE = 4096
# "steps 2 to 5", "step 3", "the last two steps", "steps (b)-(d)": some steps, by number or position
_STEP_RANGE = re.compile(
    r"\bsteps?\s+(?:\d+\b|\([a-z]\)|\([ivx]+\))(?:\s*(?:-|–|to|and|through|,)\s*(?:\d+\b|\([a-z]\)|\([ivx]+\)))*"
    r"|\b(?:last|first|previous|next|final)\s+(?:\d+|two|three|four|five|six|seven|eight|nine|ten)\s+steps\b",
    re.IGNORECASE,
)
# "three times", "twice": a count of repeats, which no template holds
_REPEAT_COUNT = re.compile(
    r"\b(?:twice|thrice|(?:\d+|two|three|four|five|six|seven|eight|nine|ten|several|many)\s+(?:more\s+)?times)\b",
    re.IGNORECASE,
)
# rules about how a step is written; a scene sentence with no agent in it is no step
_STEP_RULES = frozenset({"tense", "modal", "verb-form", "negated-action", "sequence-connector"})


@dataclass(frozen=True)
class ConditionProblem:
    """A template the planner cannot use (``core.planning.compile_templates(...).problems``).

    About one of the sentence's condition atoms it becomes ``unknown-condition`` ("does not know
    what `shiny(ring)` means"); anything else (an unknown action, a missing arm) ``planner``.
    """

    sentence: int  # index of the sentence the template came from
    message: str  # e.g. "the planner does not know what `shiny(ring)` means"
    atom: str | None = None  # e.g. "shiny(ring)"


def as_problem(item: Any) -> ConditionProblem | None:
    """Accept the planner's problem objects, dicts or (sentence, message[, atom]) tuples."""
    if isinstance(item, ConditionProblem):
        return item
    if isinstance(item, dict):
        sentence, message, atom = item.get("sentence"), item.get("message"), item.get("atom")
    elif isinstance(item, tuple | list):
        sentence, message = item[0], item[1]
        atom = item[2] if len(item) > 2 else None
    else:
        sentence = getattr(item, "sentence", None)
        message = getattr(item, "message", None)
        atom = getattr(item, "atom", None)
    if not isinstance(sentence, int) or message is None:
        return None
    return ConditionProblem(sentence, str(message), None if atom is None else str(atom))


class LineIndex:
    """1-based line and column of a character offset."""

    def __init__(self, text: str) -> None:
        self._starts = [0] + [m.end() for m in re.finditer("\n", text)]

    def position(self, offset: int) -> tuple[int, int]:
        line = bisect.bisect_right(self._starts, offset) - 1
        return line + 1, offset - self._starts[line] + 1


class Checker:
    """Checks documents with one analyzer's profile; keeps the per-sentence cache between calls."""

    def __init__(self, analyzer: Any = None) -> None:
        if analyzer is None:
            from core.pipeline import default_analyzer

            analyzer = default_analyzer()
        self._analyzer = weakref.ref(analyzer)  # the analyzer owns its checker (see checker_for)
        profile = getattr(analyzer, "profile", None)
        if profile is None:
            from core.profile import default_profile

            profile = default_profile()
        self.profile = profile
        self.vocab: CheckVocab = vocab_of(profile)
        self._facts: OrderedDict[str, SentenceFacts] = OrderedDict()
        self._findings: OrderedDict[tuple[Any, ...], tuple[Finding, ...]] = OrderedDict()
        self._setups: dict[Setup, int] = {}
        self._lock = threading.Lock()

    @property
    def analyzer(self) -> Any:
        analyzer = self._analyzer()
        if analyzer is None:
            raise RuntimeError("the analyzer of this checker no longer exists")
        return analyzer

    # -- sentence-local -------------------------------------------------------------------
    def facts(self, sentence: Sentence) -> SentenceFacts:
        key = sentence.text
        with self._lock:
            hit = self._facts.get(key)
            if hit is not None:
                self._facts.move_to_end(key)
                return hit
        parsed = getattr(self.analyzer, "parsed", None)
        if parsed is not None:  # the pipeline parses white-space-normalised text: map offsets back
            ps = parsed(sentence.text)
            facts = remap(sentence_facts(ps.doc, self.vocab), ps.offsets)
            facts = self._as_written(sentence.text, facts)
            missing = [
                finding("missing-verb", a, b, fix, found=sentence.text[a:b], fix=fix)
                for a, b, fix in getattr(ps, "copulas", ())
            ]
            facts = _with_findings(facts, missing)
        else:
            facts = sentence_facts(self.analyzer.parse(sentence.text), self.vocab)
        with self._lock:
            self._facts[key] = facts
            while len(self._facts) > _CACHE_SIZE:
                self._facts.popitem(last=False)
        return facts

    def _rewritten_findings(self, text: str) -> list[Finding]:
        """The findings on what the parse reads in the method's words, from the text as written: a
        limit not to pass (``never_past``: "but never past the height limit" as "or until the height
        limit is reached"), a stop of an -ing form (``rewritten_stops``: "It stops lifting when" as
        "It lifts until"), a relative that orders the steps (``after_which``: ", after which" as "; then"),
        a checklist's question (``question_condition``: "Ring on a peg? Extract it." as "If ring on a
        peg, extract it."), a yes/no question that "If so" restates (``yes_no_question``) and a state
        that picks the things of a step (``state_picks``: "A ring on a peg is extracted" as "If the
        ring is on a peg, it is extracted") and a step given as what the cycle starts with
        (``step_opening``: "Each cycle starts with the camera identifying" as "The camera identifies")."""
        rewrites = [*never_past(text), *(_stop_rewrite(text, st) for st in rewritten_stops(text, self.profile))]
        out = [
            finding("loop-connector", a, b, fix, found=text[a:b].lstrip(",; "), advice=f'write "{fix.strip()}"')
            for a, b, fix in rewrites
        ]
        out += [
            finding("sequence-connector", a, b, fix, found=text[a:b].lstrip(",; "), advice=f'write "{fix}"')
            for a, b, fix in after_which(text)
        ]
        asked = question_condition(text)
        if asked is not None:
            a, b, fix = asked
            q = text[: text.index("?") + 1]
            out.append(finding("condition-connector", a, b, fix, found=q, advice=f'write "{fix}"', what="a condition"))
        out += [
            finding("condition-connector", a, b, fix, found=text[a:b], advice=f'write "{fix}"', what="a condition")
            for a, b, fix in state_picks(text)
        ]
        opening = step_opening(text, self.profile)
        if opening is not None:
            a, b, fix, _m = opening
            out.append(finding("verb-form", a, b, fix, found=text[a:b], fix=fix))
        state = yes_no_question(text, self.profile)
        if state is not None:
            said = f"If {state.group('np')} {state.group('aux').lower()}{state.group('rest')}, ..."
            advice = f'write it as the condition of the step it is for: "{said}"'
            q = text[: state.end("mark")]
            out.append(finding("condition-connector", 0, len(q), None, found=q, advice=advice, what="a condition"))
        return out

    def _as_written(self, text: str, facts: SentenceFacts) -> SentenceFacts:
        """``facts`` with the condition connectors that the parse reads in the method's words
        ("Provided that", "assuming", "given that" as "if", "in any other case" as "otherwise":
        ``core.actions.rewritten_connectors``), flagged on a parse of the text as written; the parse
        the other rules see has the method's words in their place. So are the other words that the
        parse reads rewritten (``_rewritten_findings``)."""
        spans = rewritten_connectors(text)
        facts = _with_findings(facts, self._rewritten_findings(text))
        if not spans or not hasattr(self.analyzer, "parse_as_written"):
            return facts
        doc, offsets = self.analyzer.parse_as_written(text)
        starts = {a for a, _ in spans}
        found = [
            f
            for f in remap_findings(connector_findings(doc, self.vocab), offsets)
            if f.rule == "condition-connector" and f.start in starts
        ]
        # "Provided the ring sits on a peg, ...": a connector the parse as written reads as a verb
        # ("provided" of the ring) is still one
        flagged = {f.start for f in found}
        for a, b in spans:
            if a in flagged:
                continue
            other = "other" in text[a:b].lower()
            fix = inflect.match_case("otherwise" if other else "if", text[a:b])
            what = "the alternative of a condition" if other else "a condition"
            found.append(finding("condition-connector", a, b, fix, found=text[a:b], advice=f'write "{fix}"', what=what))
        return _with_findings(facts, found)

    # -- document -------------------------------------------------------------------------
    def check(self, doc: DocumentResult, problems: Iterable[Any] | None = None) -> DocumentResult:
        lines: LineIndex | None = None
        setup_token = self._setup_token(doc.setup)
        extra: dict[int, list[Finding]] = {}
        for p in problems or ():
            prob = as_problem(p)
            if prob is not None and 0 <= prob.sentence < len(doc.sentences):
                extra.setdefault(prob.sentence, []).append(_condition_finding(doc.sentences[prob.sentence], prob))
        sentences = []
        prev: SentenceFacts | None = None
        for i, s in enumerate(doc.sentences):
            f = None if s.kind == "setup" else self.facts(s)
            found: tuple[Finding, ...] = ()
            if f is not None:
                found = self._sentence_findings(doc, s, f, prev, setup_token)
            if i in extra:
                vague = [(x.start, x.end) for x in found if x.rule == "vague-condition"]
                more = [  # the planner's "does not know what `needed` means" says it again
                    x
                    for x in extra[i]
                    if not (x.rule == "unknown-condition" and any(a < x.end and x.start < b for a, b in vague))
                ]
                found = tuple(_dedupe([*found, *more]))
            prev = f
            if not found and not s.diagnostics:
                sentences.append(s)
                continue
            if lines is None:
                lines = LineIndex(doc.text)
            diags = tuple(_diagnostic(x, s.start, lines) for x in found)
            sentences.append(replace(s, diagnostics=diags) if diags != s.diagnostics else s)
        if lines is None:
            lines = LineIndex(doc.text)
        doc_diags = tuple(_setup_diagnostics(doc, lines, self.analyzer.profile.instrument_class))
        return replace(doc, sentences=tuple(sentences), diagnostics=doc_diags)

    def _setup_token(self, setup: Setup) -> int:
        with self._lock:
            if setup not in self._setups and len(self._setups) >= 256:
                self._setups.clear()  # tokens are reused from here: forget what was keyed on them
                self._findings.clear()
            return self._setups.setdefault(setup, len(self._setups))

    def _how_long(self, text: str) -> bool:
        parsed = getattr(self.analyzer, "parsed", None)
        return parsed is not None and says_how_long(parsed(text).doc)

    def _sentence_findings(
        self, doc: DocumentResult, s: Sentence, f: SentenceFacts, prev: SentenceFacts | None, setup_token: int
    ) -> tuple[Finding, ...]:
        """All findings of one sentence, memoised on everything they depend on."""
        flagged = tuple(
            (
                bool(a.extra.get("unknown_agent")),
                str(a.extra.get("unresolved_pronoun") or ""),
                None if a.agent_span is None else (a.agent_span.start - s.start, a.agent_span.end - s.start),
                None if a.object_span is None else (a.object_span.start - s.start, a.object_span.end - s.start),
            )
            for a in s.actions
            if a.extra.get("unknown_agent") or a.extra.get("unresolved_pronoun")
        )
        key = (
            s.text,
            s.kind,
            prev is not None and prev.has_condition,
            setup_token,
            bool(s.actions),
            flagged,
            s.extra.get("scene"),
        )
        with self._lock:
            hit = self._findings.get(key)
            if hit is not None:
                self._findings.move_to_end(key)
                return hit
        local = f.findings
        remark = s.extra.get("remark")
        scene = s.extra.get("scene_actions")
        if s.kind == "descriptive" and (not f.names_agent or remark is not None or scene):
            # a scene, not a step ("Four rings have been placed on the pegs before the task"), or
            # a remark ("Note: the gripper must stay closed")
            local = tuple(x for x in local if x.rule not in _STEP_RULES)
        held = s.extra.get("remark_actions")
        if remark is not None and held:
            what = " and ".join(f'"{v}"' for v in held)
            local = (
                *local,
                finding("remark", remark[0], remark[1], None, label=s.text[remark[0] : remark[1]], what=what),
            )
        for vs, ve in scene or ():
            local = (*local, finding("scene-action", vs, ve, None, label=s.extra["scene"], verb=s.text[vs:ve]))
        for a, b in arrows(s.text):
            # ("→" between two steps: read as ", then" by the analysis, so not in the parse the
            # connector rule reads)
            arrow = s.text[a:b].strip()
            local = (*local, finding("sequence-connector", a, b, ", then ", found=arrow, advice='write ", then"'))
        for cs, ce, words, rewrite in in_that_case(s.text):
            # (read as "if" or "otherwise" by the analysis, so no longer in the parse the connector
            # rule reads)
            advice = f'write "{rewrite}"' if rewrite else 'write "if" or "in case"'
            what = "the alternative of a condition" if rewrite and rewrite.startswith("; otherwise") else "a condition"
            local = (*local, finding("condition-connector", cs, ce, rewrite, found=words, advice=advice, what=what))
            if what != "a condition":
                local = _unless_with_its_case(local, s.text, cs, ce, rewrite)
        if s.kind != "procedural" and not self._how_long(s.text):
            # "The pegs are 3 cm apart": a scene may measure things; only a step's template drops
            # them, and so does the limit of time of one ("Each transfer takes less than 5 seconds")
            local = tuple(x for x in local if x.rule != "quantity")
        found = tuple(_dedupe([*local, *self._context_findings(doc, s, f, prev)]))
        with self._lock:
            self._findings[key] = found
            while len(self._findings) > _CACHE_SIZE:
                self._findings.popitem(last=False)
        return found

    def _context_findings(
        self, doc: DocumentResult, s: Sentence, f: SentenceFacts, prev: SentenceFacts | None
    ) -> list[Finding]:
        out: list[Finding] = []
        # otherwise-without-condition: an if / in case before it here, or in the previous sentence.
        for start, end in f.otherwise:
            if any(c < start for c in f.condition_before) or (prev is not None and prev.has_condition):
                continue
            found = s.text[start:end]
            out.append(finding("otherwise-without-condition", start, end, None, found=found))
        if s.extra.get("error"):
            # the analysis of this sentence failed: say so, rather than show it as a scene
            out.append(finding("analysis-error", 0, len(s.text.rstrip()), None, error=s.extra["error"]))
        out.extend(_agent_findings(doc.setup, s, f, self.vocab))
        out.extend(_pronoun_findings(doc, s))
        out.extend(_vague_conditions(s))
        if any(a.object == "procedure" for a in s.actions):  # a loop (repeat(procedure))
            out.extend(
                finding("partial-repeat", m.start(), m.end(), None, found=m.group(0))
                for m in _STEP_RANGE.finditer(s.text)
                # not the step's own label: "Step 6: Repeat steps 1 to 5 ..."
                if not (s.text[: m.start()].strip() == "" and s.text[m.end() :].lstrip().startswith((":", ")", "-")))
                # nor the first step alone: "Go to step 1", "repeat from step 1" restart the whole procedure
                and not re.fullmatch(r"step\s+1", m.group(0), re.IGNORECASE)
                # nor all the steps before: "8. Repeat steps 1 to 7"
                and not _all_steps_before(doc.text, s.start, m.group(0))
            )
        if s.kind == "procedural":  # "is repeated three times", "lifts it twice": no template counts
            out.extend(
                finding("repeat-count", m.start(), m.end(), None, found=m.group(0))
                for m in _REPEAT_COUNT.finditer(s.text)
            )
        errors = any(CATALOGUE[x.rule].severity == "error" for x in (*f.findings, *out))
        # a heading ("Peg transfer with the first arm") is no step: a step ends like a sentence
        ends_like_a_sentence = s.text.rstrip()[-1:] in (".", "!", "?", ";", ":")
        step = not s.actions and not f.has_main_verb and f.looks_procedural and "remark" not in s.extra
        if step and not errors and ends_like_a_sentence:
            what = "no main action in this step"
            out.append(
                finding("no-action", 0, len(s.text.rstrip()), None, what=what, hint='"the first arm reaches the ring"')
            )
        return out


_FROM_ONE = re.compile(r"steps?\s+1\s*(?:-|–|to|through)\s*(\d+)", re.IGNORECASE)


def _all_steps_before(text: str, start: int, found: str) -> bool:
    """ "steps 1 to 7" in item 8 of a numbered list: every step before the repeat, the whole
    procedure (a range that ends earlier, or a list with no numbers, is not known to be)."""
    item = item_value(text, start)
    span = _FROM_ONE.fullmatch(found)
    if span is None:
        return False
    if item is not None and item.isdigit():
        return int(span.group(1)) == int(item) - 1
    # "Steps 1-6 are repeated ..." after the items "Step 1: ..." to "Step 6: ...", or "1." to "6."
    labels = [int(m.group(1)) for m in _STEP_LABEL.finditer(text, 0, start)]
    return bool(labels) and int(span.group(1)) == max(labels)


# a step's label at the start of a line: "Step 3:", "3.", "3)"
# "1.", "2)", "Step 3:", "Step 4 —" at the start of a line
_STEP_LABEL = re.compile(r"^[ \t]*(?:step[ \t]+)?(\d+)[ \t]*(?:[:.)]|[—–-](?!\d))", re.IGNORECASE | re.MULTILINE)


def _stop_rewrite(text: str, stop: RewrittenStop) -> tuple[int, int, str]:
    """A stop of an -ing form in the method's words: "stops lifting when" as "lifts until", "Stop
    lifting once" as "Lift until", "and stops lifting once" (after the step it ends) as "until"."""
    if stop.verb is None:
        return stop.start, stop.end, " until" if text[stop.start] in ",;" else "until"
    said = inflect.present(stop.verb, "3sg" if stop.third_person else "plural")
    return stop.start, stop.end, inflect.match_case(f"{said} until", text[stop.start : stop.end])


def _unless_with_its_case(
    found: tuple[Finding, ...], text: str, cs: int, ce: int, otherwise: str | None
) -> tuple[Finding, ...]:
    """ "Unless A, X; in that case Y" ("X unless A, in which case Y"): the "unless" finding's fix takes
    in the case's too ("If not A, X; otherwise, Y"). Fixed alone, "if not A, ..., in which case Y"
    would make the case the negated one, and Y's condition the opposite of what was written."""
    out = []
    for x in found:
        if (
            x.rule == "condition-connector"
            and x.suggestion is not None
            and x.end <= cs
            and text[x.start : x.start + 7].lower() == "unless "
        ):
            fix = x.suggestion + text[x.end : cs] + (otherwise or "")
            x = finding(
                "condition-connector",
                x.start,
                ce,
                fix,
                found=text[x.start : x.start + 6],
                advice=f'write "{fix}"',
                what="a condition",
            )
        out.append(x)
    return tuple(out)


def _with_findings(facts: SentenceFacts, more: list[Finding]) -> SentenceFacts:
    """``facts`` with ``more`` findings, all in text order."""
    if not more:
        return facts
    return replace(facts, findings=tuple(sorted((*facts.findings, *more), key=lambda f: (f.start, f.end, f.rule))))


def _dedupe(found: list[Finding]) -> list[Finding]:
    seen: set[tuple[str, int, int]] = set()
    out = []
    for f in sorted(found, key=lambda f: (f.start, f.end, f.rule)):
        key = (f.rule, f.start, f.end)
        if key not in seen:
            seen.add(key)
            out.append(f)
    return out


def _diagnostic(f: Finding, offset: int, lines: LineIndex) -> Diagnostic:
    start, end = offset + f.start, offset + f.end
    line, column = lines.position(start)
    return Diagnostic(f.rule, CATALOGUE[f.rule].severity, start, end, line, column, f.message, f.suggestion)


def _declared(setup: Setup, vocab: CheckVocab) -> tuple[set[int], set[str], set[str]]:
    ordinals = {a.ordinal for a in setup.arms}
    names = {i.replace("_", " ").lower() for a in setup.arms for i in a.instruments}
    instruments = names | {vocab.instrument_kind(n) for n in names}
    aliases = {al.lower() for a in setup.arms for al in a.aliases}
    return ordinals, instruments, aliases


def _is_known(m: Mention, setup: Setup, vocab: CheckVocab) -> bool:
    ordinals, instruments, aliases = _declared(setup, vocab)
    words = " ".join([*m.modifiers, m.head]).lower()
    if words in aliases or m.text.lower() in aliases:
        return True
    numbers = [vocab.ordinals[w] for w in m.modifiers if w in vocab.ordinals]
    if m.head in vocab.arm_nouns:
        if numbers:
            return all(n in ordinals for n in numbers)
        instrument_mods = [w for w in m.modifiers if w in vocab.instrument_nouns]
        if instrument_mods:  # "the camera arm"
            return all(vocab.instrument_kind(w) in instruments for w in instrument_mods)
        return bool(setup.arms)
    # an instrument: declared if some arm carries it (under any of its names)
    name = " ".join(w for w in m.modifiers if w not in vocab.ordinals and w not in ("other", "and", ","))
    candidates = {m.head, f"{name} {m.head}".strip()}
    candidates |= {vocab.instrument_kind(c) for c in candidates}
    if any(c in instruments for c in candidates):
        return not numbers or all(n in ordinals for n in numbers)
    return any(c in aliases for c in candidates)


def _agent_findings(setup: Setup, s: Sentence, f: SentenceFacts, vocab: CheckVocab) -> list[Finding]:
    if not setup.arms:
        return []  # the setup rule already says the arms are missing
    out: list[Finding] = []
    spans: set[tuple[int, int]] = set()
    for m in f.mentions:
        if not _is_known(m, setup, vocab):
            spans.add((m.start, m.end))
    for a in s.actions:
        if a.extra.get("unknown_agent") and a.agent_span is not None:
            spans.add((a.agent_span.start - s.start, a.agent_span.end - s.start))
    declared = ", ".join(a.label for a in setup.arms)
    merged: list[tuple[int, int]] = []
    for start, end in sorted(spans, key=lambda se: (se[0], -se[1])):
        if merged and start < merged[-1][1]:  # the same phrase, with and without its determiner
            merged[-1] = (merged[-1][0], max(end, merged[-1][1]))
        else:
            merged.append((start, end))
    for start, end in merged:
        if 0 <= start < end <= len(s.text):
            out.append(
                finding("unknown-agent", start, end, None, found=s.text[start:end], declared=f" (declared: {declared})")
            )
    return out


def _pronoun_findings(doc: DocumentResult, s: Sentence) -> list[Finding]:
    out: list[Finding] = []
    for a in s.actions:
        flag = a.extra.get("unresolved_pronoun")
        if not flag:
            continue
        if hasattr(flag, "start"):
            span, role = flag, "object"
        elif a.agent_span is not None and a.agent_span.text == flag and a.agent_span != a.object_span:
            span, role = a.agent_span, "agent"
        elif a.object_span is not None:
            span, role = a.object_span, "object"
        else:
            continue
        start, end = span.start - s.start, span.end - s.start
        if 0 <= start < end <= len(s.text):
            out.append(finding("unresolved-pronoun", start, end, None, found=s.text[start:end], role=role))
    return out


# a condition of no thing that still says something: the loop's end, and an empty condition
_SUBJECTLESS = frozenset({GOAL.name, "true"})
_CONDITION_OPENER = (
    r"\b(?:if|in\s+case(?:\s+of)?|when(?:ever)?|once|unless|until|while|as\s+soon\s+as)\s+(?:\w+\s+){0,2}?"
)


def _vague_conditions(s: Sentence) -> list[Finding]:
    """``vague-condition`` on "if needed", "if unsuccessful", "in case of failure": a condition
    with no thing in it (an atom with no argument, ``needed``), which no planner can read from the
    world. Each is flagged once, on its words and the connector before them."""
    out: list[Finding] = []
    seen: set[str] = set()
    for a in s.actions:
        for atom in ltl.atoms(a.template):
            if atom.args or atom.name == a.action or atom.name in _SUBJECTLESS or atom.name in seen:
                continue
            seen.add(atom.name)
            words = r"\W+".join(re.escape(w) for w in atom.name.split("_") if w)
            m = re.search(_CONDITION_OPENER + words + r"\b", s.text, re.IGNORECASE) or re.search(
                r"\b" + words + r"\b", s.text, re.IGNORECASE
            )
            if m is not None:  # else carried from the sentence before ("If so, ..."), flagged there
                out.append(finding("vague-condition", m.start(), m.end(), None, found=m.group(0)))
    return out


def _condition_atoms(s: Sentence) -> set[str]:
    out: set[str] = set()
    for a in s.actions:
        for atom in ltl.atoms(a.template):
            if atom.name != a.action:
                out.add(ltl.unicode(atom))
    return out


def _condition_finding(s: Sentence, prob: ConditionProblem) -> Finding:
    """``unknown-condition`` on the condition's words when the problem is about a condition atom of
    the sentence, else a ``planner`` warning on the whole sentence."""
    start, end = 0, len(s.text.rstrip())
    atom = (prob.atom or "").strip("` ")
    rule = "unknown-condition" if atom and atom in _condition_atoms(s) else "planner"
    name = atom.split("(")[0].strip()
    words = [w for w in re.split(r"[_\s]+", name) if w]
    if rule == "unknown-condition" and words:
        m = re.search(r"\b" + r"\W+".join(re.escape(w) for w in words) + r"\b", s.text, re.IGNORECASE)
        if m is not None:
            start, end = m.start(), m.end()
    return finding(rule, start, end, None, found=prob.message)


def _setup_diagnostics(doc: DocumentResult, lines: LineIndex, kind: Callable[[str], str]) -> list[Diagnostic]:
    """The setup's own problems: none declared, an arm with no instrument, an arm with two kinds
    (``kind``: the instrument's class, "endoscope" -> "camera")."""
    if not doc.sentences:
        return []
    if doc.setup.arms:
        return _undocked_arms(doc, lines) + _crowded_arms(doc, lines, kind)
    first = doc.sentences[0]
    if doc.setup.paragraph is None:
        what = (
            "the text has no setup paragraph: start with one that declares the arms and their "
            'instruments, e.g. "The robot has three arms. The first arm holds a gripper."'
        )
    else:
        what = (
            "the first paragraph declares no arms and instruments; say how many arms there are and "
            'what each carries, e.g. "The robot has three arms. The first arm holds a gripper."'
        )
    f = finding("setup", 0, len(first.text.rstrip()), None, what=what)
    return [_diagnostic(f, first.start, lines)]


def _undocked_arms(doc: DocumentResult, lines: LineIndex) -> list[Diagnostic]:
    """An arm of the setup with no instrument: usually a docking clause the setup did not read
    ("Arms 1 and 2 hold grippers, arm 3 holds a camera" when the parser takes "hold" for a noun)."""
    bare = [a for a in doc.setup.arms if not a.instruments]
    if not bare or not any(a.instruments for a in doc.setup.arms):
        return []  # no arm carries anything: the setup error above is not raised, nor is this one
    return [_arm_diagnostic(doc, arm, "undocked-arm", lines) for arm in bare]


def _arm_diagnostic(doc: DocumentResult, arm: Arm, rule: str, lines: LineIndex, **fields: str) -> Diagnostic:
    """``rule`` on the setup's mention of ``arm`` (or on the whole setup when it has none)."""
    setup = [s for s in doc.sentences if s.paragraph == doc.setup.paragraph] or list(doc.sentences[:1])
    start, end = (arm.span.start, arm.span.end) if arm.span else (setup[0].start, setup[-1].end)
    name = arm.aliases[0] if arm.aliases else arm.id.replace("_", " ")
    return _diagnostic(finding(rule, 0, end - start, None, arm=name, **fields), start, lines)


def _crowded_arms(doc: DocumentResult, lines: LineIndex, kind: Callable[[str], str]) -> list[Diagnostic]:
    """An arm with instruments of different kinds (a gripper and a camera): usually two docking
    clauses the setup read as one, which gives every arm every instrument, without a word."""
    return [
        _arm_diagnostic(doc, arm, "crowded-arm", lines, instruments=" and ".join(arm.instruments))
        for arm in doc.setup.arms
        if len({kind(i) for i in arm.instruments}) > 1
    ]


# -- the module-level entry point ---------------------------------------------------------
_checkers: weakref.WeakKeyDictionary[Any, Checker] = weakref.WeakKeyDictionary()
_checkers_lock = threading.Lock()


def checker_for(analyzer: Any = None) -> Checker:
    """One :class:`Checker` per analyzer, so the sentence cache survives between calls (and goes
    with the analyzer when it is dropped)."""
    if analyzer is None:
        from core.pipeline import default_analyzer

        analyzer = default_analyzer()
    with _checkers_lock:
        hit = _checkers.get(analyzer)
        if hit is None:
            hit = Checker(analyzer)
            _checkers[analyzer] = hit
        return hit


def check(doc: DocumentResult, analyzer: Any = None, problems: Iterable[Any] | None = None) -> DocumentResult:
    """``doc`` with every diagnostic filled: per sentence, and the document-level ``setup`` one.

    ``problems`` are the planner's unknown conditions (see :class:`ConditionProblem`).
    """
    return checker_for(analyzer).check(doc, problems)
