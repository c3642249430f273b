"""Rule-based segmentation into paragraphs and sentences with exact character offsets.

It runs on every keystroke of the editor, so it is plain string scanning, not the parser.
Paragraphs are separated by blank lines (lines holding only white space). A sentence ends at
``.``, ``!`` or ``?`` (plus closing quotes/brackets) followed by white space or the end of the
paragraph, except after a known abbreviation ("e.g.", "Fig."; "cm." and "etc." only before a
lower-case word) or a single initial; a decimal such as "1.5 mL" never ends a sentence because no
white space follows its point. A semicolon does not end a sentence. A line
break ends one when the line has no final punctuation (or ends in ":") and the next line opens with
a capitalised word, unless the line ends in a word that cannot end a sentence ("the", "with"): so a
step per line without periods, and a heading ("Procedure:"), are sentences of their own, while
hard-wrapped prose ("... secured with a\nBabcock clamp") is not cut. A list marker at the start of a line ("1.", "2)", "(a)", "iv.", "-", "*", "•", "Step 2:")
is not a sentence and not part of the one it introduces, and nor is a rule line ("-----" under a
heading, "***", a table's "|---|---|"); a table's row ("| Arm 1 | gripper |") is a sentence of its
own. Every span satisfies
``text[start:end] == span_text`` and has no leading or trailing white space.
"""

from __future__ import annotations

import re
import threading
from collections import OrderedDict
from dataclasses import dataclass

from core.profile import default_profile

_BLANK_LINE = re.compile(r"\r?\n[ \t\f\v\r]*\n(?:[ \t\f\v\r]*\n)*")
# "Ring on a peg? Extract it.", "ROI still hidden? Move the tissue ...": a checklist's question, the
# condition of the step after it on its line (not a question that asks for something: "which", "is")
QUESTION_CONDITION = re.compile(
    r"^(?P<q>(?!(?:what|which|who|whom|whose|why|how|when|where|whether|is|are|was|were|do|does|did|can|could"
    r"|has|have|had|should|shall|will|would|may|might|must)\b)[^?.;:!]{2,80}?)(?P<mark>\?)(?P<gap> +)(?P<next>\S)",
    re.IGNORECASE,
)


_END = re.compile(r"[.!?]+[\"')\]»”’]*(?=\s|$)")
# a list item's marker: a number, a letter or a roman numeral with "." or ")" (or in brackets), or
# a bullet; then blanks. _ITEM: such a marker opening a line (group "n": the number, letter or numeral).
# "Step 2:" (or "Step 2.", "Step 2 —") is a label of its own, like a bullet
_MARKER_RE = r"(?:\(?(?P<n>\d{1,3}(?:\.\d{1,2})+|\d{1,3}[a-z]|\d{1,3}|[A-Za-z]|[ivxIVX]{1,4})[.)]|[-*•–]|[Ss]tep[ \t]+\d{1,3}(?:[ \t]*[:.)]|[ \t]+[—–-]))[ \t]+"
_MARKER = re.compile(_MARKER_RE)
_ITEM = re.compile(r"^[ \t]*" + _MARKER_RE, re.MULTILINE)
_FIRST_VALUES = {"1", "a", "A", "i", "I"}
_ENDS_LINE = re.compile(r"[.!?:;][\"')\]»”’]*[ \t\r]*$")
# a line that ends without a sentence's end (group "w": its last word; a ":" ends a heading), then a
# line that opens with a capitalised word (not "PSM1", not "3 rings")
_OPEN_LINE = re.compile(r"(?:(?P<w>[A-Za-z]+)|:)[\"')\]»”’]*[ \t\r]*\n[ \t]*(?=[A-Z][a-z])")
# words that leave a sentence unfinished: a line that ends in one goes on in the next line
_UNFINISHED_WORDS = (
    "a an the and or but nor of to with by from for into onto at than that which who whose its their his "
    "her this these those each every both either neither if when until once while because as is are was "
    "were be been being has have had not no"
)
_UNFINISHED = frozenset(_UNFINISHED_WORDS.split())
# a line of one mark repeated ("-----" or "=====" under a heading, "***" between parts): no words,
# so it is no sentence and no part of one, and it ends the one before it
_RULE = re.compile(r"^[ \t]*([-=_*~#])(?:[ \t]*\1){2,}[ \t\r]*$", re.MULTILINE)
# a table's rows ("| Arm 1 | gripper |") are sentences of their own, and its separator row
# ("|-----|:---|") is a rule
_ROW = re.compile(r"^[ \t]*\|(?=.*\|[ \t\r]*$)", re.MULTILINE)
_TABLE_RULE = re.compile(r"^[ \t]*\|?[ \t:|]*-{3,}[-| \t:]*[ \t\r]*$", re.MULTILINE)


@dataclass(frozen=True)
class SentenceSpan:
    index: int
    start: int
    end: int
    paragraph: int
    text: str


@dataclass(frozen=True)
class ParagraphSpan:
    index: int
    start: int
    end: int


def _strip(text: str, start: int, end: int) -> tuple[int, int]:
    while start < end and text[start].isspace():
        start += 1
    while end > start and text[end - 1].isspace():
        end -= 1
    return start, end


def paragraphs(text: str) -> list[ParagraphSpan]:
    out: list[ParagraphSpan] = []
    pos = 0
    for m in _BLANK_LINE.finditer(text):
        s, e = _strip(text, pos, m.start())
        if e > s:
            out.append(ParagraphSpan(len(out), s, e))
        pos = m.end()
    s, e = _strip(text, pos, len(text))
    if e > s:
        out.append(ParagraphSpan(len(out), s, e))
    return out


def _is_abbreviation(
    text: str, start: int, dot: int, abbreviations: frozenset[str], final: frozenset[str] = frozenset()
) -> bool:
    """Whether the period at ``dot`` closes an abbreviation rather than a sentence. One of the
    ``final`` ones ("cm.", "etc.") closes the sentence too when a capital follows ("by 2 cm. The")."""
    i = dot
    while i > start and not text[i - 1].isspace() and text[i - 1] not in "(\"'[":
        i -= 1
    word = text[i : dot + 1].lower()
    if word in final:
        after = text[dot + 1 :].lstrip()
        return not (after[:1].isupper())
    if word in abbreviations:
        return True
    # A single capital initial ("J. Smith"), but not a lone word like "A." at the end, nor the last
    # of a list ("three arms, called L, R and C. L and R hold grippers": the names of the arms)
    core = word[:-1]
    before = text[start:i].rstrip()
    listed = before.endswith(",") or before.lower().endswith((" and", " or")) or before.lower() in ("and", "or")
    return len(core) == 1 and core.isalpha() and text[i].isupper() and dot + 2 < len(text) and not listed


_cache: OrderedDict[tuple[str, int], tuple[tuple[int, int], ...]] = OrderedDict()
_cache_lock = threading.Lock()
_CACHE_SIZE = 4096


def sentences_in(text: str, para: ParagraphSpan, first_index: int = 0) -> list[SentenceSpan]:
    """The sentences of one paragraph; the split is cached by the paragraph's text (an edit
    elsewhere only moves it)."""
    region = text[para.start : para.end]
    # the one look beyond the paragraph: whether a period sits two characters before the end of
    # the whole text (see _is_abbreviation)
    key = (region, len(text) - para.start if len(text) < para.end + 2 else -1)
    with _cache_lock:
        rel = _cache.get(key)
        if rel is not None:
            _cache.move_to_end(key)
    if rel is None:
        rel = tuple((sp.start - para.start, sp.end - para.start) for sp in _sentences_in(text, para))
        with _cache_lock:
            _cache[key] = rel
            if len(_cache) > _CACHE_SIZE:
                _cache.popitem(last=False)
    return [
        SentenceSpan(first_index + k, para.start + a, para.start + b, para.index, region[a:b])
        for k, (a, b) in enumerate(rel)
    ]


_LINE_END = re.compile(r"[ \t]*\r?\n")


def opens_items(text: str, end: int) -> bool:
    """Whether the line that ends at ``end`` (a sentence ending with ":") is followed at once by a
    list item: "2. Reach the ring:" over "2a. If ...", "2b. Otherwise, ..." is the items' title."""
    m = _LINE_END.match(text, end)
    return m is not None and _ITEM.match(text, m.end()) is not None


def item_value(text: str, start: int) -> str | None:
    """The number, letter or numeral of the list marker right before ``start`` on its line ("8" of
    "8. Repeat steps 1 to 7", the sentence starting at ``start``), or None."""
    m = _ITEM.match(text, text.rfind("\n", 0, start) + 1)
    return m.group("n") if m is not None and m.end() == start else None


# the label of a step opening what follows: a list marker ("3."), or "Step 3" / "State 3" ("State
# 3 (GRASP): ...")
_STEP_LABEL = re.compile(r"\s*(?:\(?(?P<n>\d{1,3})[.)]|(?:step|state|stage)[ \t]+(?P<m>\d{1,3})\b)", re.IGNORECASE)
# a sentence that only sends the flow to a step: "Go to state 2.", "Then proceed to step 4."
_JUMP = re.compile(
    r"(?:then,? |now,? )?(?:go|proceed|continue|move|jump|advance|pass|carry on)(?: on| ahead| forward| directly)?"
    r"(?: with| to)? (?:step|state|stage) (?P<n>\d{1,3})[.!]?",
    re.IGNORECASE,
)


def goes_on_to_next(text: str, start: int, end: int) -> bool:
    """Whether the sentence from ``start`` to ``end`` only sends the flow on to the step that comes
    next in the text: "Go to state 2." at the end of state 1, right before "State 2 (REACH): ...".
    That is where the procedure goes anyway; read as a jump (a repeat of the procedure) it had
    started the procedure again after every state."""
    m = _JUMP.fullmatch(text[start:end].strip())
    if m is None:
        return False
    nxt = _STEP_LABEL.match(text, end)
    return nxt is not None and (nxt.group("n") or nxt.group("m")) == m.group("n")


def _sub_item(value: str | None) -> bool:
    """Whether a marker's value is a sub-item's: "2a", "2.1"."""
    return value is not None and value[:1].isdigit() and ("." in value or value[-1].isalpha())


def _item_starts(text: str, para: ParagraphSpan) -> list[int]:
    """Where the paragraph's list items start.

    A bullet opening a line always starts one. A number, letter or numeral does when it opens the
    paragraph, starts a list ("1.", "a)", "i."), follows a line that ends a sentence (or a ":"), or
    when an item came before it in the paragraph. So the "3." of hard-wrapped prose such as
    "... reaches peg number\n3. Then ..." is not taken for an item.
    """
    starts: list[int] = []
    for m in _ITEM.finditer(text, para.start, para.end):
        value = m.group("n")
        if starts == [] and _sub_item(value):
            continue  # a sub-item ("2a.", "2.1.") only in a list: not "... a volume of\n1.5. Then ..."
        if value is not None and starts == [] and m.start() > para.start and value not in _FIRST_VALUES:
            before = text[para.start : m.start()].rstrip("\n")
            if not _ENDS_LINE.search(before):
                continue
        starts.append(m.start())
    return starts


def _line_starts(text: str, para: ParagraphSpan) -> list[int]:
    """Where a line opens a sentence although the line before has no final period (see the module)."""
    out = []
    for m in _OPEN_LINE.finditer(text, para.start, para.end):
        word = m.group("w")
        if word is None or word.lower() not in _UNFINISHED:
            out.append(m.end())
    return out


def _sentences_in(text: str, para: ParagraphSpan, first_index: int = 0) -> list[SentenceSpan]:
    profile = default_profile()
    abbreviations, final = profile.abbreviations, profile.final_abbreviations
    out: list[SentenceSpan] = []
    # a list item, and a line after one with no final period, start a new sentence
    rules = [(m.start(), m.end()) for r in (_RULE, _TABLE_RULE) for m in r.finditer(text, para.start, para.end)]
    rows = [m.start() for m in _ROW.finditer(text, para.start, para.end)]
    items = _item_starts(text, para)
    cuts = sorted(
        {
            para.start,
            para.end,
            *items,
            *_line_starts(text, para),
            *rows,
            *(x for r in rules for x in r),
        }
    )
    for item_start, item_end in zip(cuts, cuts[1:]):
        if (item_start, item_end) in rules:
            continue
        # an item (and a paragraph) starts a line: a marker there is skipped
        marker = _MARKER.match(text, *_strip(text, item_start, item_end))
        if marker is not None and _sub_item(marker.group("n")) and item_start not in items:
            marker = None  # "1.5. mL ..." opening a paragraph: a number, not a list's sub-item
        pos = marker.end() if marker is not None else item_start
        for m in _END.finditer(text, pos, item_end):
            end = m.end()
            dot = m.start()
            if (
                text[dot] == "."
                and m.end() - m.start() == 1
                and end < item_end
                and _is_abbreviation(text, pos, dot, abbreviations, final)
            ):
                continue  # "e.g. the red one": an abbreviation, unless it ends the paragraph or item
            if text[dot] == "?" and end < item_end and QUESTION_CONDITION.match(text[pos:item_end].lstrip()):
                continue  # "Ring on a peg? Extract it.": the question is the condition of its line's step
            s, e = _strip(text, pos, end)
            if e > s:
                out.append(SentenceSpan(first_index + len(out), s, e, para.index, text[s:e]))
            pos = end
        s, e = _strip(text, pos, item_end)
        if e > s:
            out.append(SentenceSpan(first_index + len(out), s, e, para.index, text[s:e]))
    return out


def segment(text: str) -> tuple[list[ParagraphSpan], list[SentenceSpan]]:
    """Paragraphs and sentences of ``text``, sentences numbered across the whole document."""
    paras = paragraphs(text)
    sents: list[SentenceSpan] = []
    for p in paras:
        sents.extend(sentences_in(text, p, len(sents)))
    return paras, sents


# "Scene:", "Task description:": a label of up to three words and a colon opening a sentence
_LABEL = re.compile(r"^[ \t]*(?P<label>[A-Za-z][A-Za-z\-]*(?:[ \t]+[A-Za-z\-]+){0,2})[ \t]*:")
_BARE_LABEL = re.compile(r"(?P<label>[A-Z][A-Za-z\-]*(?:[ \t]+[A-Za-z\-]+){0,2})")


def described(
    sents: list[SentenceSpan], scene_labels: frozenset[str], remark_labels: frozenset[str]
) -> dict[int, tuple[int, int]]:
    """The sentences that a label of a description covers, each with the label's span in the
    document: from a sentence that opens with one ("Scene: three rings lie on the pegs.") to the end
    of its paragraph, or to the next label ("Procedure:") within it. A label alone in its paragraph
    (a heading) covers the next paragraph too. A remark's label ("Note:") changes nothing."""
    out: dict[int, tuple[int, int]] = {}
    label: tuple[int, int] | None = None
    paragraph, heading_only = -1, False
    for s in sents:
        if s.paragraph != paragraph:
            if not heading_only:
                label = None
            paragraph, heading_only = s.paragraph, True
        # (or a heading line of the label alone, with no colon: "Task" over its paragraph)
        m = _LABEL.match(s.text)
        bare = _BARE_LABEL.fullmatch(s.text) if m is None else None
        if bare is not None and " ".join(bare.group("label").lower().split()) in scene_labels:
            m = bare  # (only a description's label: "Rings lie here" is no heading)
        if m is None:
            heading_only = False
        else:
            word = " ".join(m.group("label").lower().split())
            if word not in remark_labels:
                label = (s.start + m.start("label"), s.start + m.end("label")) if word in scene_labels else None
            if s.text[m.end() :].strip():
                heading_only = False  # more than a label
        if label is not None:
            out[s.index] = label
    return out
