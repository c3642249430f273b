"""Sentence-local analysis: the parse, the main actions of each clause, their roles and grammatical facts.

Everything here depends on the sentence text alone, so the pipeline caches it by text.

Main actions are verbs (POS ``VERB``) that head a main clause: the root, a coordinated verb, a
clause joined by a semicolon. Auxiliaries and modals are never actions. Verbs inside a condition
or temporal clause ("If the ring **is** close"), relative clauses ("the arm that **holds** the
ring"), infinitives of purpose ("a ring to **grasp**"), participles and gerunds used as modifiers
("**grasping** point", "**using** the gripper") are not actions. *use*/*employ*/*exploit*/*utilize*
are not actions either: the infinitive they introduce is ("uses the first arm to **reach** it"),
and their object becomes the manner (the agent), also when the parser hangs the infinitive under
that object ("employs the first arm to **pick up** the needle") or under "in order to".

Phrasal verbs come from the profile's ``phrasal_actions`` (particle: "pick up" → grasp, "put
down" → place; preposition, for verbs with no object of their own: "look for" → identify; *let
go (of)* → release in its word orders). A light verb whose object is an activity noun is that
action ("performs the retraction of the flap" → retract, flap). Subjects that are gerunds or
activity nouns ("Suturing closes a wound", "The procedure exposes ...") with no agentive role make
the sentence descriptive, and so does a composition verb with arms as its object ("has three
arms"). Sentences longer than ``MAX_TOKENS`` are analysed on their first ``MAX_TOKENS`` tokens
(``extra["truncated_at_token"]``).

Choice for grammatical violations: a main verb in the wrong form (-ing as in "is identifying",
with a modal as in "should grasp", in the past or the future) is *kept* as an Action with its
facts set (``form="ing"``, ``modal="should"``, ``tense="past"``/``"future"``) rather than
silently dropped, so that the sentence still counts as procedural and the checker can point at
the verb (``verb_span``) and say what is wrong.

Whitespace: the parser sees the sentence with runs of white space collapsed to one space (a
double space makes the small model mis-tag the next word); ``offsets`` maps every character of
that text back to the original sentence, so all spans stay exact. A frequent tagging error, a
known action verb read as a plural noun after "and" ("opens the gripper and moves/NNS to ..."),
is repaired by re-parsing with an unambiguous verb in its place and keeping the original words.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Callable, Container
from dataclasses import dataclass, field
from typing import Any

from core.conditions import LocalCondition, build_condition
from core.document import QUESTION_CONDITION
from core.profile import DomainProfile
from core.roles import (
    ClauseRegion,
    NounRef,
    RoleLabeller,
    clause_regions,
    compound_subject,
    continues_main_clause,
    names_agent,
    negation,
    noun_head,
    noun_ref,
    step_label_mark,
    verification,
)
from core.synonyms import canonical_action

_WS = re.compile(r"\s+")
_SUBJECTS = frozenset({"nsubj", "nsubjpass", "expl", "csubj"})
_INDEFINITE = frozenset(
    {"a", "an", "some", "several", "many", "few", "various", "two", "three", "four", "five", "six", "eight"}
)


MAX_TOKENS = 1000  # the sentence-local analysis reads at most this many tokens of a sentence


@dataclass(frozen=True)
class ParsedSentence:
    text: str  # the sentence as written
    norm_text: str  # white space collapsed: what the parser saw
    offsets: tuple[int, ...]  # norm char index -> sentence char index (len(norm_text) + 1 entries)
    doc: Any  # spacy.tokens.Doc of norm_text
    # a remark's label ("Note: "), sentence char offsets: the parser did not see it (see parser_input)
    remark: tuple[int, int] | None = None
    # states written without their verb ("until the ROI visible"): (start, end, the state with it),
    # sentence char offsets; the parser read them with it (see _copula_gaps)
    copulas: tuple[tuple[int, int, str], ...] = ()


@dataclass(frozen=True)
class LocalAction:
    token: int
    verb: str  # lemma as written ("attain", "pick up")
    action: str  # canonical action ("reach")
    verb_span: tuple[int, int]  # sentence-relative char offsets
    roles: dict[str, tuple[int, int]]  # role -> sentence-relative char offsets
    arg0: NounRef | None
    arg1: NounRef | None
    arg2: NounRef | None
    manner: tuple[NounRef, ...]  # arms/instruments/anything named in with/via/using/"uses X to"
    tense: str
    modal: str | None
    form: str
    passive: bool
    imperative: bool
    condition: LocalCondition | None = None  # if / in case / when ...
    otherwise: bool = False
    next: bool = False  # then / once
    until: LocalCondition | None = None
    also_until: tuple[LocalCondition, ...] = ()  # more untils, any of which ends the action too
    loop: bool = False  # a repeat of the procedure
    state: bool = False  # a pure state verb: the sentence describes, it does not act
    connectors: tuple[tuple[str, str], ...] = ()  # (role, marker) in text order
    use_verb: str | None = None  # "use" when introduced by a use-verb
    source: NounRef | None = None  # "from the first arm": the giver of a transfer
    coordination: str | None = None  # "and"/"or" joining this action to the previous one
    # "the second arm does the same", "and so does the second arm": the previous action, done again
    # by this agent (on ``arg1`` when it names a new object: "does the same with the needle")
    proverb: bool = False


@dataclass(frozen=True)
class SentenceLocal:
    parsed: ParsedSentence
    actions: tuple[LocalAction, ...]
    conditions: tuple[LocalCondition, ...]  # every condition clause, in text order
    regions: tuple[ClauseRegion, ...]
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def text(self) -> str:
        return self.parsed.text

    @property
    def doc(self) -> Any:
        return self.parsed.doc


# -- parsing -------------------------------------------------------------------------------


def normalise_whitespace(text: str) -> tuple[str, tuple[int, ...]]:
    out: list[str] = []
    offsets: list[int] = []
    pos = 0
    for m in _WS.finditer(text):
        for k in range(pos, m.start()):
            out.append(text[k])
            offsets.append(k)
        out.append(" ")
        offsets.append(m.start())
        pos = m.end()
    for k in range(pos, len(text)):
        out.append(text[k])
        offsets.append(k)
    offsets.append(len(text))
    return "".join(out), tuple(offsets)


_REMARKS: dict[str, re.Pattern[str]] = {}
ArmNames = tuple[tuple[str, int], ...]  # names the setup gives its arms: (("A1", 1), ("A2", 2))


def parser_input(
    text: str, profile: DomainProfile, names: ArmNames = ()
) -> tuple[str, tuple[int, ...], tuple[int, int] | None]:
    """What the parser reads of a sentence, where each of its characters is in the sentence, and
    the span of a remark's label. White space is collapsed to one space, and the label of a remark
    ("Note:", "Caution:", "Safety warning:", "Note that"; the profile's ``remark_labels``) is left
    out: parsed with it, "Note: the first arm waits." made "Note" the verb and "waits" a noun. A
    remark is for the reader, not a step (``core.kinds``); its words are still checked."""
    norm, offsets = normalise_whitespace(text)
    pattern = _REMARKS.get(profile.name)
    if pattern is None:
        labels = "|".join(re.escape(w) for w in sorted(profile.remark_labels, key=len, reverse=True))
        pattern = _REMARKS.setdefault(
            profile.name,
            re.compile(rf"(?:please )?(?:(?:[a-z]+ )?(?:{labels})s? ?:|note that\b) ?", re.IGNORECASE),
        )
    norm, offsets = _table_row(norm, offsets)
    norm, offsets = _plus_and(norm, offsets)
    norm, offsets = _arrows(norm, offsets)
    norm, offsets = _looking_through(norm, offsets)
    norm, offsets = _manner_before_object(norm, offsets)
    norm, offsets = _contracted_be(norm, offsets)
    norm, offsets = _step_opening(norm, offsets, profile)
    norm, offsets = _bracketed_condition(norm, offsets)
    norm, offsets = _use_whichever(norm, offsets)
    norm, offsets = _by_degrees(norm, offsets)
    norm, offsets = _condition_comma(norm, offsets, profile)
    norm, offsets = _and_if(norm, offsets)
    norm, offsets = _handed(norm, offsets)
    norm, offsets = _arm_numbers(norm, offsets, profile)
    norm, offsets = _called_arms(norm, offsets, names, profile)
    norm, offsets = _acronym_arms(norm, offsets, profile)
    norm, offsets = _question_conditions(norm, offsets)
    norm, offsets = _yes_no_questions(norm, offsets, profile)
    norm, offsets = _after_which(norm, offsets)
    norm, offsets = _fronted_tool(norm, offsets)
    norm, offsets = _arm_which(norm, offsets)
    norm, offsets = _all_limits(norm, offsets, profile)
    norm, offsets = _up_to_limit(norm, offsets)
    norm, offsets = _stopping_at(norm, offsets)
    norm, offsets = _stopping_when(norm, offsets, profile)
    norm, offsets = _done_when(norm, offsets)
    norm, offsets = _stop_sentence(norm, offsets, profile)
    norm, offsets = _step_reveals(norm, offsets)
    norm, offsets = _if_not_again(norm, offsets)
    norm, offsets = _failing_that(norm, offsets)
    norm, offsets = _elided_state(norm, offsets, profile)
    norm, offsets = _sequence_colon(norm, offsets)
    norm, offsets = _in_case(norm, offsets)
    norm, offsets = _repeat_steps(norm, offsets)
    norm, offsets = _other_case(norm, offsets)
    norm, offsets = _label_dash(norm, offsets)
    norm, offsets = _condition_colon(norm, offsets)
    norm, offsets = _in_that_case(norm, offsets)
    norm, offsets = _late_otherwise(norm, offsets)
    norm, offsets = _unless_first(norm, offsets)
    norm, offsets = _never_past(norm, offsets)
    norm, offsets = _or_until(norm, offsets)
    norm, offsets = _seen_or(norm, offsets)
    norm, offsets = _of_the_two(norm, offsets)
    norm, offsets = _numbered_steps(norm, offsets)
    norm, offsets = _for_each_heading(norm, offsets)
    norm, offsets = _where_it_started(norm, offsets)
    norm, offsets = _state_picks(norm, offsets)
    m = pattern.match(norm) if profile.remark_labels else None
    if m is None:
        return norm, offsets, None
    label = (offsets[0], offsets[len(m.group(0).rstrip())])
    return norm[m.end() :], offsets[m.end() :], label


# "identify ring + target peg", "reach & grasp the ring": a sign between two words, for "and"
_PLUS = re.compile(r"(?<=[A-Za-z]) (?P<sign>[+&]) (?=[A-Za-z])")


def _plus_and(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "+" and "&" between words read as "and" (the parser had dropped what stood before "+":
    "identify ring + target peg" was the peg's identify alone)."""
    return _rewritten(norm, offsets, [(*m.span("sign"), "and") for m in _PLUS.finditer(norm)])


# "identifies a ring → the closer arm reaches it → grasps it": an arrow between steps
_ARROW = re.compile(r"\s*(?:→|⟶|->|-->|=>|⇒)\s*(?=\w)")


def arrows(text: str) -> list[tuple[int, int]]:
    """Where a sentence as written has an arrow between two steps, with the space around it (the
    checker's ``sequence-connector``: the parse reads ", then" there, :func:`_arrows`)."""
    return [m.span() for m in _ARROW.finditer(text) if m.start() > 0]


def _arrows(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """An arrow between two steps read as ", then" (the parser had read "→" as a word: the step after
    it lost, or its verb taken for a noun: reach(Agent, target))."""
    return _rewritten(norm, offsets, [(a, b, ", then ") for a, b in arrows(norm)])


# "Looking through the camera, the operator identifies ...", "Watching the endoscope image, ...": the
# instrument the step is done with, as "Through the camera, ..."
_LOOKING = re.compile(
    r"^(?P<look>(?:looking|watching|viewing|peering|seeing)(?: (?:through|at|on|in|via|into))? )"
    r"(?:the|its|a) (?:[a-z]+ )?(?:camera|endoscope|scope|ECM)(?P<view> (?:image|view|feed|screen|picture|video))?(?=,)",
    re.IGNORECASE,
)


def _looking_through(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """An opening "Looking through (at) the camera (image)," read as "Through the camera,": a manner
    phrase that names the instrument, as "via the camera" does (the look had been a clause of its
    own, and the step had no agent)."""
    m = _LOOKING.match(norm)
    if m is None:
        return norm, offsets
    found = [(*m.span("look"), "Through " if norm[0].isupper() else "through ")]
    if m.group("view"):
        found.append((*m.span("view"), ""))
    return _rewritten(norm, offsets, found)


# "Select, with the camera, a grasping point ...", "selects, using the camera, a point": a manner
# phrase between commas, between the verb and its object
_MANNER_BEFORE_OBJECT = re.compile(
    r"(?P<verb>\b[A-Za-z]+)(?P<mnr>, (?:with|using|via|through|by means of) (?:the|its|a|an)"
    r" (?:[a-z]+ ){0,2}?(?:camera|endoscope|scope|gripper|grasper|arm|forceps|instrument)),"
    r"(?P<rest> (?:a|an|the|its|another|one) [^,;:.]+)(?=[,;:.]|$)",
)


def _manner_before_object(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """A manner phrase between the verb and its object read after the object: "Select, with the
    camera, a grasping point" as "Select a grasping point, with the camera". Parsed as written,
    "Select" had been an adjective (a scene), and "selects, with the camera, a point" lost its
    object."""
    found: list[tuple[int, int, str]] = []
    for m in _MANNER_BEFORE_OBJECT.finditer(norm):
        clause = re.split(r"[,;:]", norm[: m.start("verb")])[-1]
        if re.search(r"\b(?:if|when|whenever|once|until|unless|while|in case|is|are)\b", clause, re.IGNORECASE):
            continue  # "If the ring is close, with the first arm, ...": no verb and its object
        found += [(m.start("mnr"), m.start("rest"), ""), (m.end("rest"), m.end("rest"), m.group("mnr"))]
    return _rewritten(norm, offsets, found)


_ARM_NUMBERS: dict[str, re.Pattern[str]] = {}


def _arm_numbers(norm: str, offsets: tuple[int, ...], profile: DomainProfile) -> tuple[str, tuple[int, ...]]:
    """ "Arm 1", "arm #2", "arm number 3", "arms 1 and 2" read as "the first arm", "the first and
    second arms". The parser knows "arm" as a verb too: "Arm 1 and arm 2 hold graspers" made the
    second "arm" a verb and "hold" a noun ("2 hold", like "two holds"), and "Arm #1 grasps" made
    "#" a quantifier of the verb, so the arms were lost. The ordinal phrase parses as the robot
    text's usual "the first arm". Every character written in is placed at the start of the words
    it stands for, and the noun's last letter at the number's last digit, so the noun phrase's span
    is still the text as written ("arm #2")."""
    pattern = _ARM_NUMBERS.get(profile.name)
    if pattern is None:
        # "arm 2", "arm #2", "arm B" (a capital letter, in the order of the alphabet), "manipulator
        # two" (a number word, not "the arm one more time")
        words_re = "|".join(w for w, n in profile.cardinals.items() if 0 < n <= 8 and w not in ("single", "both"))
        number = (
            rf"(?:#|(?:number|no\.|nr\.|num\.) ?)?(\d+|(?-i:[A-F])|(?:{words_re})(?! (?:more|step|time|last|by)\b))"
        )
        # not "moves the arm 10 mm up": a number with a unit is a quantity
        units = "|".join(re.escape(u) for u in sorted(profile.units, key=len, reverse=True))
        pattern = _ARM_NUMBERS.setdefault(
            profile.name,
            re.compile(
                rf"\b(?P<the>the )?(?P<noun>(?:arm|manipulator)s?) ?{number}(?: ?(?P<cc>,|and|or|&) ?{number})?\b"
                rf"(?! ?(?:\.\d|(?:{units})(?!\w)))",
                re.IGNORECASE,
            ),
        )
    words = _ordinal_words(profile)
    found: list[tuple[int, int, str]] = []
    for m in pattern.finditer(norm):
        numbers = [
            int(g) if g.isdigit() else profile.cardinals[g.lower()] if len(g) > 1 else ord(g) - ord("A") + 1
            for g in (m.group(3), m.group(5))
            if g
        ]
        if any(n not in words for n in numbers) or (m.group("cc") and not m.group("noun").lower().endswith("s")):
            continue  # "arm 25", and "arm 1 and 2": left as written
        the = m.group("the") or m.group("noun")
        cc = "and" if m.group("cc") == "&" else m.group("cc")  # "arms 1 & 2"
        phrase = ("The" if the[0].isupper() else "the") + " " + f" {cc} ".join(words[n] for n in numbers)
        phrase = phrase.replace(" , ", ", ") + (" arms" if len(numbers) > 1 else " arm")
        found.append((m.start(), m.end(), phrase))
    return _rewritten(norm, offsets, found)


def _ordinal_words(profile: DomainProfile) -> dict[int, str]:
    """Number -> ordinal word ("first", "second"): what "arm 2" and a declared "A2" are read as."""
    return {n: w for w, n in profile.ordinals.items() if w.isalpha()}


def _rewritten(norm: str, offsets: tuple[int, ...], found: list[tuple[int, int, str]]) -> tuple[str, tuple[int, ...]]:
    """``norm`` with each ``(start, end, phrase)`` (in order, not overlapping) written in, and the
    offsets of the result: a phrase's characters sit at the start of what it replaces, its last
    one at the replaced text's last character, so a noun phrase's span is still the text as written."""
    if not found:
        return norm, offsets
    out: list[str] = []
    kept: list[int] = []
    pos = 0
    for start, end, phrase in found:
        out.append(norm[pos:start])
        kept.extend(range(pos, start))
        out.append(phrase)
        if phrase:  # (an empty one deletes; one in no text, start == end, is put in at start)
            kept.extend([start] * (len(phrase) - 1) + [max(end - 1, start)])
        pos = end
    out.append(norm[pos:])
    kept.extend(range(pos, len(offsets)))
    return "".join(out), tuple(offsets[k] for k in kept)


# the verbs of a stop that ends the action before it (``pipeline`` reads a stop sentence with them too)
STOP_VERBS = ("stop", "halt", "cease", "end", "terminate", "finish")
_STOP_STEMS = "|".join(v.removesuffix("e") for v in STOP_VERBS)  # "ceas" of "ceases", "ceasing"


def stop_lemma(text: str) -> str | None:
    """The stop verb of a finite form as written ("stops" stop, "finishes" finish, "ends the lift"
    end: the text of a stop that ``_stop_sentence`` read as a wait)."""
    w = (text.split() or [""])[0].lower()
    return next((v for v in STOP_VERBS if w in (v, v + "s", v + "es")), None)


# "ends the lift", "stops the lifting", "finishes lifting": what a stop may name, the step it ends
# "stopping early if", "stops at once when": when the stop comes, not what it ends
_STOP_ADVERBS = r"early|earlier|immediately|at once|right away|straight away"
_STOP_OBJECT = rf"(?P<obj> (?:(?:the|its|this|that) )?(?!(?:it|there|then|when|once|if|as|{_STOP_ADVERBS})\b)[a-z]+)?"


def _names_a_step(obj: str | None, profile: DomainProfile) -> bool:
    """Whether a stop's object is the action it ends: none, an -ing form of an action verb
    ("lifting"), or an activity noun ("the lift", "the retraction"), not "the procedure"."""
    if obj is None:
        return True
    word = obj.split()[-1].lower()
    return _gerund_base(word, profile) is not None or _nominal_action(word, profile, bare=True) is not None


# "..., and stops when", "; it stops as soon as", ", stopping (lifting) when": the end of the
# action before, read as "until"; "halt" and "cease" too
_STOPPING = re.compile(
    # (", and it stops when", ", and the lift stops when": the step's own stop, named or not)
    r"(?:,? and(?: then)?(?: (?:it|(?P<named2>(?:the|its) [a-z]+)))?|,? but(?: it)?"
    r"|[;,](?: (?:it|then|and then|(?:the )?[a-z]+ing|(?P<named>(?:the|its) [a-z]+)))?|,)"
    r"(?: then)? "
    rf"(?P<stop>(?:{_STOP_STEMS})(?:e|s|es|p?ing)?\b)"
    rf"{_STOP_OBJECT}(?: (?:it|there|then))?(?: (?:{_STOP_ADVERBS}))? (?:when|as soon as|once|if)\b",
    re.IGNORECASE,
)


def _stopping_when(norm: str, offsets: tuple[int, ...], profile: DomainProfile) -> tuple[str, tuple[int, ...]]:
    """ "The arm lifts the flap and stops when the ROI is visible" read as "... lifts the flap until
    the ROI is visible": the stop ends the action before it. The parser made "stops" a noun and the
    lift conditional (lift ← visible(roi)), "; it stops as soon as" (or "; raising stops once", the
    action named by its gerund) a wait after the lift, ", stopping when ..." lost the condition, and
    "Lift the flap; stop when ..." was a lift and a wait. Only after an action in the same sentence
    (a separator before the stop): "The arm stops when the force is too high" stays as written
    here (``_stop_sentence`` reads a stop that is a sentence of its own)."""
    found: list[tuple[int, int, str]] = []
    for m in _STOPPING.finditer(norm):
        if not (
            _names_a_step(m.group("obj"), profile) and _names_a_step(m.group("named") or m.group("named2"), profile)
        ):
            continue  # "... and ends the session when", "; the session ends when": not a step's end
        if norm[: m.start()].strip().lower() in _LEAD_ADVERBS:
            continue  # "Then, it stops when ...": no action before it (a stop sentence, _stop_sentence)
        if m.start() > 0 and _UNTIL_BEFORE.search(norm, 0, m.start()):
            # "lifts it until the ROI is visible, but stops if the force is too high": either ends
            # the lift ("until A or until B", _or_until); it had been a wait after the lift
            found += [(m.start(), m.end(), " or until"), *_more_whens(norm, m.end())]
        elif m.start() > 0:  # the separator goes; "until" stands where the stop was written
            found += [(m.start(), m.start("stop"), " "), (m.start("stop"), m.end(), "until")]
            found += _more_whens(norm, m.end())
    return _rewritten(norm, offsets, found)


_LEAD_ADVERBS = ("then", "finally", "next", "afterwards", "after that")

# "..., stopping at the height limit, at the force limit, or as soon as the ROI shows": limits the
# step stops at, and maybe a state after them
_STOP_AT = re.compile(r"(?P<stop>,? (?:and (?:it )?)?(?:stopping|stops) at) (?=(?:the|its|a) )", re.IGNORECASE)
_AT_LIMIT = re.compile(
    r"(?P<np>(?:the|its|a) (?:[a-z]+ ){0,2}?(?:limit|maximum|threshold))(?P<next>,? (?:or )?at |(?=,? or |[.;]|$))",
    re.IGNORECASE,
)
_OR_STATE = re.compile(r",? or (?P<when>as soon as|when|once|if|until) ", re.IGNORECASE)


def _stopping_at(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "pulls the tissue up, stopping at the height limit, at the force limit, or as soon as the ROI
    shows" read as "pulls the tissue up until the height limit is reached, the force limit is
    reached, or the ROI shows": each limit reached ends the step, as a state after them does (it had
    been the lift done once, then a wait for the ROI)."""
    m = _STOP_AT.search(norm)
    if m is None:
        return norm, offsets
    found: list[tuple[int, int, str]] = [(*m.span("stop"), " until")]
    pos = m.end()
    while (lim := _AT_LIMIT.match(norm, pos)) is not None:
        found.append((lim.end("np"), lim.end("np"), " is reached"))
        if lim.group("next"):
            joint = lim.group("next").lower()  # ", at", " or at", ", or at"
            either = " or " in f" {joint}"
            found.append((*lim.span("next"), (", or " if joint.startswith(",") else " or ") if either else ", "))
        pos = lim.end()
        if not lim.group("next"):
            break
    if len(found) == 1:
        return norm, offsets  # no limit after "at": "stops at the peg" is a place
    tail = _OR_STATE.match(norm, pos)
    if tail is not None:
        found.append((*tail.span("when"), ""))
        found.append((tail.end("when"), tail.end(), ""))
    return _rewritten(norm, offsets, found)


# "Stop when ...", "It stops once ...", "Then the gripper halts as soon as ...": a sentence that is a stop
_STOP_SENTENCE = re.compile(
    rf"^(?:(?:{'|'.join(_LEAD_ADVERBS)}),? )?(?:(?P<subj>it|they|the(?: [\w-]+){{1,3}}|[A-Z][\w-]*) )?"
    rf"(?P<stop>{'|'.join(STOP_VERBS)})(?P<s>(?:e?s)?){_STOP_OBJECT}(?P<adv> (?:{_STOP_ADVERBS}))? (?P<when>when|once|as soon as)\b",
    re.IGNORECASE,
)


def _stop_sentence(norm: str, offsets: tuple[int, ...], profile: DomainProfile) -> tuple[str, tuple[int, ...]]:
    """ "Stop when the ROI is visible, or the force limit is reached." read as "Wait until ...":
    parsed as written, "when" took the first condition alone and the parser hung the others on it
    (a reach of the force limit). The pipeline then reads the wait as the end of the step before
    (``pipeline._stops_end_the_step_before``): "Pull the flap upward. Stop when ..." is the lift
    until then, as "...; stop when" is in one sentence."""
    m = _STOP_SENTENCE.match(norm)
    if m is None or not _names_a_step(m.group("obj"), profile):
        return norm, offsets
    if m.group("obj") is None and re.match(r" (?:all|every|each)\b", norm[m.end("when") :], re.IGNORECASE):
        # "Stop once every ring is on its goal peg": the procedure's end, read as "We are done when
        # ..." is (_done_when); it had been the until of the step before (the move home)
        repeated = ("T" if norm[0].isupper() else "t") + "he procedure is repeated until"
        return _rewritten(norm, offsets, [(0, m.end("when"), repeated)])
    wait = ("W" if m.group("stop")[0].isupper() else "w") + "ait" + ("s" if m.group("s") else "")
    # ("It ends the lift when ...", "It finishes lifting once ...": the step named is the one before)
    stop = (m.start("stop"), m.end("obj") if m.group("obj") else m.end("s"))
    subj = m.group("subj")
    named: list[tuple[int, int, str]] = []
    if subj is not None and subj.lower() not in ("it", "they") and _names_a_step(subj, profile):
        # "Lifting stops when ...", "The lifting stops once ...": the step is the subject, read as
        # "It stops when ...", the stop of the step before (it had been a scene: a gerund is no doer)
        named = [(m.start("subj"), m.end("subj"), "It" if subj[0].isupper() else "it")]
    when = (m.start("adv") + 1 if m.group("adv") else m.start("when"), m.end("when"))  # "stops at once when"
    return _rewritten(norm, offsets, [*named, (*stop, wait), (*when, "until"), *_more_whens(norm, m.end())])


# "We are done when ...", "The task is complete once ...", "The procedure ends when ...", "The loop
# ends when ...", "End (exit, leave) the loop when ...": its goal
_DONE_WHEN = re.compile(
    rf"(?:^|(?<=; ))(?:(?:{'|'.join(_LEAD_ADVERBS)}),? )?(?P<done>(?:(?:the (?:whole |entire )?"
    r"(?:procedure|task|process|operation|loop|cycle|repetition)|we|you) (?:(?:is|are) (?:done|finished|complete|completed|over)"
    r"|ends|finishes|stops)|(?:end|exit|leave|stop|finish|break out of) the (?:loop|cycle|repetition)"
    # ("6. Done when the ROI is visible.": a note's end, with no subject)
    r"|(?:all )?(?:done|finished|complete))"
    r") (?P<when>when|once|as soon as|if)\b",
    re.IGNORECASE,
)


_DONE_AFTER = re.compile(
    r"^(?P<when>once|when|as soon as) [^,;]+?(?P<done>, (?:the (?:whole |entire )?(?:procedure|task|process|operation)"
    r"|we|you) (?:is|are) (?:done|finished|complete|completed|over))(?=[.!]?$)",
    re.IGNORECASE,
)


def _done_when(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "We are done when the ROI can be seen", "The task is complete once all rings are on their
    pegs" read as "The procedure is repeated until ...": the procedure goes on until then. It had
    been an action ``do(Agent, we) ← visible(roi)`` that no planner knows, or a scene. ("If", the
    checker's rewrite of "when", reads the same.)"""
    m = _DONE_WHEN.search(norm)  # (at the start, or after "; ": "... lifts it; the task ends when ...")
    if m is None:
        first = _DONE_AFTER.match(norm)
        if first is None:
            return norm, offsets
        # "Once all rings are on their pegs, the task is complete": the same, its state written first
        repeated = ("T" if norm[0].isupper() else "t") + "he procedure is repeated until"
        return _rewritten(norm, offsets, [(*first.span("when"), repeated), (*first.span("done"), "")])
    repeated = ("T" if m.group("done")[0].isupper() else "t") + "he procedure is repeated"
    return _rewritten(norm, offsets, [(*m.span("done"), repeated), (*m.span("when"), "until")])


# "...; the second arm reaches it otherwise.": an otherwise at the end of the clause after a condition
_LATE_OTHERWISE = re.compile(
    r"\b(?:if|when|in case|provided)\b[^;]*?(?:; |, and |, )(?P<clause>(?!otherwise\b)[^;,]*?)"
    r"(?P<late>,? otherwise)(?=[.;!]|$)",
    re.IGNORECASE,
)


# "... by the first arm if it is close to it, or (and) by the second arm if it is not": an otherwise too
_OR_IF_NOT = re.compile(
    r"\b(?:if|when|in case|provided)\b[^;]*?(?P<or>,? (?:or|and)) (?P<clause>(?!otherwise\b)[^;,]*?)"
    r"(?P<late> if (?:it is |it's |they are |that is |this is |so )?not)(?=[.;!]|$)",
    re.IGNORECASE,
)


def _late_otherwise(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "Alpha reaches the point if it is closer to Alpha; Beta reaches it otherwise." read with the
    otherwise where the method writes it, before its clause ("; otherwise, Beta reaches it"): the
    otherwise at the end had opened a part of its own with nothing in it, and Beta's reach was
    done whatever the condition (``reach(second_arm, point)``, no ``¬close_to``). So is ", or (by)
    Beta if it is not" ("; otherwise, (by) Beta", the verb left out as ``_gapped_otherwise`` reads
    it): it had been lost, or joined to the condition (``close_to(...) ∨ ¬...``)."""
    m = _OR_IF_NOT.search(norm)
    if m is not None:
        return _rewritten(norm, offsets, [(*m.span("or"), "; otherwise,"), (*m.span("late"), "")])
    m = _LATE_OTHERWISE.search(norm)
    if m is None:
        return norm, offsets
    start = m.start("clause")
    word = "Otherwise" if start == 0 else "otherwise"
    return _rewritten(norm, offsets, [(start, start, f"{word}, "), (m.start("late"), m.end("late"), "")])


# "in case the ring falls", "In case that ...": the condition connector before a clause (not "in
# case of failure", a noun phrase)
_IN_CASE = re.compile(r"\b(?P<in>in case)(?: that)?(?= (?!of\b)\w)", re.IGNORECASE)


# "Provided that the ring is on a peg, ...", "Assuming the ring is ...", "..., given that it is ...":
# connectors the checker rewrites as "if" (the profile's connector_rewrites); "provided" and
# "assuming" without "that" only where a clause starts (not "the ring provided by the kit")
_IF_LIKE = re.compile(
    r"(?:\b(?:provided|providing|assuming|given|on (?:the )?condition|in the event) that\b"
    r"|\bin (?:the )?cases? (?:where|that)\b"
    r"|(?:^|(?<=[,;] ))(?:provided|providing|assuming)\b(?! that))(?= (?!by\b)\w)",
    re.IGNORECASE,
)


# "in any other case, the second arm does": an otherwise in other words (the parser made "case"
# the object of the left-out verb: reach(second_arm, case))
_OTHER_CASE = re.compile(r"\bin (?:(?:any|every|the) other case|(?:all )?other cases)\b", re.IGNORECASE)


def _lowered(word: str) -> str:
    """A sentence's first letter in the middle of one ("Ring" -> "ring"; not "ROI" or "PSM1")."""
    return word[:1].lower() if word[1:2].islower() or len(word) == 1 else word[:1]


def question_condition(text: str) -> tuple[int, int, str] | None:
    """Where a checklist's question opens ``text`` ("Ring on a peg? Extract it."), up to the step's
    first word, and its rewrite in the method's words ("If ring on a peg, extract"), or None."""
    m = QUESTION_CONDITION.match(text)
    if m is None:
        return None
    q = m.group("q")
    word = re.match(r"[\w-]+", text[m.start("next") :])
    nxt = word.group(0) if word is not None else m.group("next")
    return 0, m.start("next") + len(nxt), f"If {_lowered(q)}{q[1:]}, {_lowered(nxt)}{nxt[1:]}"


# "The camera identifies a ring, after which the closer gripper reaches it": the next step
_AFTER_WHICH = re.compile(
    r"(?P<lead>,|;) (?P<words>after which|following which|whereupon|upon which)(?P<comma>,?)(?= )", re.I
)


# a condition before the relative: "If the peg is far, the gripper hands the ring over, after
# which the other arm reaches the peg" (the reach is the branch's too)
_CONDITIONED = re.compile(r"\b(?:if|in case)\b", re.I)


def after_which(text: str) -> list[tuple[int, int, str]]:
    """Where ``text`` orders the next step by a relative ("..., after which the gripper ..."), and
    the rewrite in the method's words: "; then", or ", and then" after a condition, whose branch the
    next step stays in ("If C, A, after which B" is B under C too; "If C, A; then B" is B always):
    the checker's finding (``_after_which``)."""
    return [
        (m.start(), m.end(), ", and then" if _CONDITIONED.search(text, 0, m.start()) else "; then")
        for m in _AFTER_WHICH.finditer(text)
    ]


# "until the ROI's exposed", "if the ring's on a peg", "they're free": a contracted "is" ("are")
# before a state (a participle, a state word, a place); the parser had read "the ROI's" as a
# possessive and lost the state ("visible" with no argument). "the flap's centre" stays
_STATE_AFTER = (
    r"(?:(?:not|still|now|already|also|fully|yet|then|no longer|completely|partly|partially) )*"
    # (a participle of three letters or more before its ending: not "red", "seed"; nor a colour)
    r"(?:(?!green\b|golden\b|wooden\b)[a-z]{3,}(?:ed|en)|seen|held|done|shut|visible|invisible|hidden|close|"
    r"closer|near|nearer|far|farther|further|out|on|in|at|within|inside|outside|over|above|off|free|empty|open|"
    r"available|reachable|unreachable|there|here|complete)\b"
)
_CONTRACTED_BE = re.compile(rf"(?<=[A-Za-z0-9])(?:(?P<is>['’]s)|(?P<are>['’]re))(?= {_STATE_AFTER})", re.I)


def _contracted_be(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "The gripper lifts the flap until the ROI's exposed" read as "... until the ROI is exposed"."""
    found = [(m.start(), m.end(), " is" if m.group("is") else " are") for m in _CONTRACTED_BE.finditer(norm)]
    return _rewritten(norm, offsets, found)


def _after_which(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "The camera identifies a ring and its target peg, after which the closer gripper reaches the
    ring and grasps it" read as "...; then the closer gripper reaches ...": the parser hung the
    clause on the peg as a relative one, so the reach and the grasp were lost (or the grasp was
    the camera's)."""
    return _rewritten(norm, offsets, after_which(norm))


# "With the gripper that holds the ring we reach the peg": a fronted instrument with no comma
_FRONTED_TOOL = re.compile(
    r"^(?:with|using) (?:the|a|an|its|their|this|that) [^,;.:]+?(?P<at>)(?= (?:we|you) [a-z])", re.I
)


# "... passes the ring to the second arm, which places it on the peg": a step of the arm named
_ARM_WHICH = re.compile(
    r"(?P<np>\bthe (?:(?:first|second|third|other|left|right|middle|camera|gripper|closer|closest|nearer|nearest) )*"
    r"(?:arm|gripper)|\bPSM ?\d|\bECM\b)"
    r"(?P<rel>, (?:which|who) )(?=(?:then |now )?(?!(?:holds|has|carries|keeps|is|remains|stays)\b)[a-z]+s\b)",
)


# "The gripper grasps the ring, which it extracts if ...", "..., which the closer arm then reaches":
# the object of a step, done after the one before
_WHICH_IT = re.compile(
    # (by the doer before, "it", or "then": "the ring, which the camera sees" still describes it)
    r"(?P<rel>, which )(?:(?:it|they)(?: then| now)?|the(?: [\w-]+){1,5}? (?:then|now)) "
    r"(?!(?:holds|has|carries|keeps|is|remains|stays|lies|sits|covers|needs|requires)\b)"
    r"(?P<verb>[a-z]+s)\b(?! (?:it|them|the|a|an|its|their)\b)",
)


def _arm_which(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "The first arm passes the ring to the second arm, which places it on the peg" read as "...,
    and the second arm places it on the peg": a relative clause after a comma, on an arm, is that
    arm's step (relative clauses describe their noun, so the place had been lost). So is one whose
    "which" is the object ("the ring, which it extracts if it is on a peg": ", and it extracts it
    if ..."; the extract had been lost, and its condition given to the grasp)."""
    found = [(*m.span("rel"), f", and {m.group('np')} ") for m in _ARM_WHICH.finditer(norm)]
    for m in _WHICH_IT.finditer(norm):
        if not any(a <= m.start() < b for a, b, _ in found):
            found += [(*m.span("rel"), ", and "), (m.end("verb"), m.end("verb"), " it")]
    return _rewritten(norm, offsets, sorted(found))


def _fronted_tool(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "With the gripper that holds the ring we reach the target peg and put the ring on it" read
    with a comma after the instrument: the parser had made "we reach" a relative clause of the ring,
    rooted the sentence on "With", and it was a scene."""
    m = _FRONTED_TOOL.match(norm)
    if m is None:
        return norm, offsets
    return _rewritten(norm, offsets, [(m.end("at"), m.end("at"), ",")])


_YES_NO: dict[str, re.Pattern[str]] = {}


def yes_no_question(text: str, profile: DomainProfile) -> re.Match[str] | None:
    """ "Is the ring closer to the first arm?" (before "If so, ..." or "If not, ..."): a question of a
    state, whose subject is a determiner and a noun (or a phrase the profile names)."""
    pattern = _YES_NO.get(profile.name)
    if pattern is None:
        phrases = "|".join(re.escape(p) for p in sorted(profile.noun_phrases, key=len, reverse=True))
        pattern = _YES_NO[profile.name] = re.compile(
            rf"^(?P<aux>is|are|can|does|do) (?P<np>(?:the|a|an|its|this|that|their) (?:(?:{phrases})\b|[\w-]+))"
            r"(?P<rest> [^?]+)(?P<mark>\?)\s*$",
            re.IGNORECASE,
        )
    return pattern.match(text)


def _yes_no_questions(norm: str, offsets: tuple[int, ...], profile: DomainProfile) -> tuple[str, tuple[int, ...]]:
    """ "Is the ring closer to the first arm?" read as "If the ring is closer to the first arm.": the
    condition that a later "If so" (or "If not") restates. It had been a scene, so "If so" had been
    a condition ``so``, which no planner knows."""
    m = yes_no_question(norm, profile)
    if m is None:
        return norm, offsets
    aux = m.group("aux").lower()
    return _rewritten(
        norm, offsets, [(*m.span("aux"), "If"), (m.end("np"), m.end("np"), f" {aux}"), (*m.span("mark"), ".")]
    )


def _question_conditions(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "Ring on a peg? Extract it." read as "If ring on a peg, extract it.": the question is the
    step's condition (the copula it leaves out is written in after, ``_copula_gaps``). It had been a
    scene of its own ("ring(Agent, peg)"), and the step after it was done always."""
    m = QUESTION_CONDITION.match(norm)
    if m is None:
        return norm, offsets
    q, nxt = m.group("q"), norm[m.start("next") :].split(" ", 1)[0]
    return _rewritten(
        norm,
        offsets,
        [(0, 1, f"If {_lowered(q)}"), (*m.span("mark"), ","), (m.start("next"), m.end("next"), _lowered(nxt))],
    )


def rewritten_connectors(text: str) -> list[tuple[int, int]]:
    """Where ``text`` has a connector that the parse reads in the method's words ("if" for
    "provided that", ``_in_case``; "otherwise" for "in any other case", ``_other_case``), other
    than "in case" itself: the checker flags these on a parse of the text as written."""
    return [m.span() for m in (*_IF_LIKE.finditer(text), *_OTHER_CASE.finditer(text))]


def _base_of_gerund(gerund: str, profile: DomainProfile) -> str:
    """ "lifting" lift, "raising" raise, "gripping" grip: the profile's verb that the -ing form is of."""
    stem = gerund.lower().removesuffix("ing")
    for base in (stem, stem + "e", stem[:-1]):
        if base in profile.verb_to_action:
            return base
    return stem


@dataclass(frozen=True)
class RewrittenStop:
    """A stop of an -ing form that the parse reads as "until" (``rewritten_stops``)."""

    start: int  # the stop ("stops lifting when"), or the "and" before it ("and stops lifting once")
    end: int  # the end of its "when"
    verb: str | None  # what is said in its place ("lift": "lifts until"), or None for "until" alone
    third_person: bool = False


def rewritten_stops(text: str, profile: DomainProfile) -> list[RewrittenStop]:
    """Where ``text`` has a stop of an -ing form ("It stops lifting once ...", "..., and stops
    lifting when ...") that the parse reads as "until" (``_stop_sentence``, ``_stopping_when``).
    The checker flags these on the text as written."""
    out = []
    first = _STOP_SENTENCE.match(text)
    if first is not None and (first.group("obj") or "").lower().endswith("ing"):
        verb = _base_of_gerund(first.group("obj").split()[-1], profile)
        out.append(RewrittenStop(first.start("stop"), first.end("when"), verb, bool(first.group("s"))))
    for m in _STOPPING.finditer(text):
        if (m.group("obj") or "").lower().endswith("ing"):
            out.append(RewrittenStop(m.start() + (text[m.start()] == " "), m.end(), None))  # (from the "and")
    return out


def _other_case(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "In any other case" ("in all other cases", "in the other case") read as "otherwise"."""
    found = [(*m.span(), "Otherwise" if norm[m.start()].isupper() else "otherwise") for m in _OTHER_CASE.finditer(norm)]
    return _rewritten(norm, offsets, found)


# "Repeat steps 1 to 7 for each ring": the parser made "Repeat" a noun and "steps" the verb
_REPEAT_STEPS = re.compile(
    r"\b(?:repeat|redo|perform|execute|do)(?: again)? (?P<steps>steps?)\b(?= ?\d| (?:one|two|three|four|five|six|seven|eight|nine|ten)\b)",
    re.IGNORECASE,
)


def _repeat_steps(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "Repeat steps 1 to 7 for each ring" ("Repeat steps 1-6 until ...") read as "Repeat the steps
    1 to 7 ...": parsed as written, "Repeat" was a noun and "steps" its verb, and the sentence was a
    scene (or ``step(Agent, 7)``). The checker still sees the steps as written (``partial-repeat``)."""
    found = [(m.start("steps"), m.start("steps"), "the ") for m in _REPEAT_STEPS.finditer(norm)]
    return _rewritten(norm, offsets, found)


# "If lifting does not reveal the region of interest", "If moving it does not expose it either":
# whether the thing can be seen, after the step before
_STEP_REVEALS = re.compile(
    r"\b(?P<mark>if|when|once|in case) (?P<cause>[a-z]+ing(?: (?:it|them|the [a-z]+))?|this|that|doing so"
    r"|the (?:lift|move|pull|retraction|manoeuvre|maneuver))(?: still)? (?P<verb>(?:does not|doesn't|fails to) "
    r"(?:reveal|expose|uncover|show)|(?:reveals|exposes|uncovers|shows)) (?P<np>it|the [^,;]+?)(?P<too> either| too)?(?=,)",
    re.IGNORECASE,
)
# "until the region of interest shows": the tagger's plural noun "interest shows"
_ROI_SHOWS = re.compile(r"\b(?:region|area) of interest (?P<v>shows)(?=[\s,;.]|$)", re.IGNORECASE)
# "... until one of three things happens: A, B or C", "... as soon as any of the following happens: A,
# B, or C": the list is the until's (the condition's)
_ONE_OF_THESE = re.compile(
    r"\b(?:until|as soon as|once|when|if) (?P<words>(?:one|any|either) of (?:the following|these|the|three|two|four"
    r"|several)(?: (?:\w+ )?(?:things|events|conditions|criteria|situations))? (?:happens|occurs|holds|is true"
    r"|is met|applies)\s*: )",
    re.IGNORECASE,
)


# "is not visible to the camera", "hidden from the endoscope", "visible in the camera view": who sees
_SEEN_BY = re.compile(
    r"\b(?:visible|invisible|hidden|seen|exposed|uncovered|covered|in view|out of view|in sight|out of sight)"
    r"(?P<by> (?:to|for|from|through|by|in|on) (?:the |its )?(?:endoscopic )?(?:camera|endoscope|scope|ECM)"
    r"(?: arm| view| image| feed)?)(?=[\s,;.]|$)",
    re.IGNORECASE,
)


# "... if it is close enough; if not close enough, ...": the condition before, negated, as "if not,"
_IF_NOT_AGAIN = re.compile(r"(?<=; )(?P<not>if not) (?P<word>[a-z]+)(?: enough)?(?=, )", re.IGNORECASE)


# "Each cycle starts with the camera identifying a ring", "The procedure begins with the first arm
# reaching the ring": the step, with its verb as an -ing form
_STEP_OPENING = re.compile(
    r"^(?:each|every|the|a|one|this) (?:cycle|iteration|round|pass|procedure|task|loop|transfer|run|repetition)"
    r" (?:starts|begins|opens|commences) with (?P<np>(?:the|a|an|one|its) [a-z0-9 -]+?) (?P<ing>[a-z]+ing)\b",
    re.IGNORECASE,
)


def step_opening(text: str, profile: DomainProfile) -> tuple[int, int, str, re.Match[str]] | None:
    """Where ``text`` gives its step as what the cycle starts with ("Each cycle starts with the
    camera identifying a ring"), and the rewrite of that opening as the step ("The camera
    identifies"): the checker's finding (``verb-form``), and the parse's reading. None when the
    -ing word is no action of the profile."""
    # (imported here: core.check imports this module; the inflection of its suggestions needs no parse)
    from core.check import inflect

    m = _STEP_OPENING.match(text)
    if m is None:
        return None
    lemma = inflect.lemma_of(m.group("ing"))
    if profile.canonical_verb(lemma) is None:
        lemma += "e"  # "locating": locate
        if profile.canonical_verb(lemma) is None:
            return None
    np = m.group("np")
    return 0, m.end("ing"), f"{np[0].upper()}{np[1:]} {inflect.present(lemma, '3sg')}", m


def _step_opening(norm: str, offsets: tuple[int, ...], profile: DomainProfile) -> tuple[str, tuple[int, ...]]:
    """ "Each cycle starts with the camera identifying a ring and its target peg" read as "The camera
    identifies a ring and its target peg" (the identify had been lost: no finite verb but "starts")."""
    found = step_opening(norm, profile)
    if found is None:
        return norm, offsets
    m = found[3]
    verb = found[2].rsplit(" ", 1)[1]
    a = m.start("np")
    return _rewritten(norm, offsets, [(0, a, ""), (a, a + 1, norm[a].upper()), (m.start("ing"), m.end("ing"), verb)])


# "The gripper grasps the ring (if the ring is on a peg, the gripper first extracts it).": a
# condition and its step in brackets, after the step they follow
_BRACKETED_CONDITION = re.compile(
    r"(?P<open> \()(?P<body>(?:if|in case|when|unless|should) [^()]+?, [^()]+?)(?P<close>\))(?=[.;!]?$)",
    re.IGNORECASE,
)


def _bracketed_condition(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "X (if C, Y)." read as "X; if C, Y.": the bracketed step is a step of its own under its
    condition (the parser had put the condition on X, and Y was done whatever C)."""
    m = _BRACKETED_CONDITION.search(norm)
    if m is None:
        return norm, offsets
    return _rewritten(norm, offsets, [(m.start("open"), m.end("open"), "; "), (m.start("close"), m.end("close"), "")])


# "If the ring is on a peg it extracts it": an opening condition with no comma before its step
_OPENING_CONDITION = re.compile(
    r"(?:^|(?<=; )|(?<=, and ))(?:then,? )?(?:if|in case|once|when|whenever|as soon as) ", re.I
)
_STEP_SUBJECT = re.compile(
    r"(?P<sep> (?:then )?)(?P<subj>it|they|we|you|(?:the|its|this|each|both) (?:(?!the\b|a\b)[a-z]+ ){0,2}?"
    r"(?:arm|gripper|grasper|camera|psm|ecm|manipulator|endoscope|robot|surgeon)s?|psm ?\d|arm \d) (?P<verb>[a-z]+)\b",
    re.IGNORECASE,
)


_NOT_A_STEP_BEFORE = (
    r"\b(?:and|or|but|nor|while|that|whether|which|who|in|on|at|to|from|of|with|by|into|onto|toward|towards|near)$"
)


def _condition_comma(norm: str, offsets: tuple[int, ...], profile: DomainProfile) -> tuple[str, tuple[int, ...]]:
    """ "If the ring is on a peg it extracts it" read as "If the ring is on a peg, it extracts it":
    with no comma, the parser took the step into the condition, and the sentence had none. Only in
    the condition's words before its first comma, at the first doer after the condition's own
    subject (and not joined to it: "if ... and the gripper holds it, ...") whose verb is one of the
    profile's actions."""
    found = []
    for c in _OPENING_CONDITION.finditer(norm):
        clause = re.split(r"[,;:]", norm[c.end() :], maxsplit=1)[0]
        for m in _STEP_SUBJECT.finditer(clause):
            if m.start() == 0:
                continue  # the condition's own subject ("if the arm reaches the ring")
            if re.search(_NOT_A_STEP_BEFORE, clause[: m.start()], re.IGNORECASE):
                continue  # a second subject of the condition ("if ... and the gripper holds it, ..."), a place
            verb = m.group("verb").lower()
            subj = m.group("subj").lower()
            if not (verb.endswith("s") or subj in ("they", "we", "you") or subj.endswith("s")):
                continue  # a verb that agrees with its doer ("in the endoscope view" is no step)
            if any(profile.canonical_verb(w) for w in (verb, verb.removesuffix("s"), verb.removesuffix("es"))):
                at = c.end() + m.start("sep")
                found.append((at, at, ","))
                break
    return _rewritten(norm, offsets, found)


# "If the ring is on a peg, it extracts it, and (then,) if the target peg is far, it transfers it":
# a second condition with its own step, after a first one
_AND_IF = re.compile(r", and (?P<then>then,? )?(?=(?:if|in case) )", re.IGNORECASE)


def _and_if(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "If C1, A, and then, if C2, B" read as "If C1, A; then, if C2, B": B had taken C1 for its
    condition, and C2 was lost. Only after a condition ("The gripper grasps the ring, and if it is on
    a peg, it extracts it" already reads so)."""
    found = [
        (m.start(), m.start("then") if m.group("then") else m.end(), "; ")
        for m in _AND_IF.finditer(norm)
        if _CONDITIONED.search(norm, 0, m.start())
    ]
    return _rewritten(norm, offsets, found)


# "lifts the tissue step by step (little by little) until ...": how, which no template holds (the
# parser had made "step" the object of the lift)
_BY_DEGREES = re.compile(r",? (?:step by step|little by little|bit by bit|inch by inch)\b", re.IGNORECASE)


def _by_degrees(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "The first arm lifts the tissue step by step" read without "step by step" (it had been
    lift(first_arm, step))."""
    return _rewritten(norm, offsets, [(*m.span(), "") for m in _BY_DEGREES.finditer(norm)])


# "Use whichever arm is free to grasp the ring", "use the arm that is closer to reach it": the
# state of the arm used, then the step it is used for
_USE_WHICHEVER = re.compile(
    r"\b(?P<use>use|uses|employ|employs)(?P<np> (?:whichever|the) (?P<noun>[a-z]+(?: [a-z]+)?) (?:that |which )?is "
    r"(?P<adj>free|empty|available|idle|closer|nearer|closest|nearest))(?= to (?!the\b|a\b|it\b|its\b)[a-z]+ )",
    re.IGNORECASE,
)


def _use_whichever(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "Use whichever arm is free to grasp the ring" read as "Use the free arm to grasp the ring":
    the parser hung the step on the adjective ("free to grasp"), and the sentence had no step."""
    found = [(*m.span("np"), f" the {m.group('adj').lower()} {m.group('noun')}") for m in _USE_WHICHEVER.finditer(norm)]
    return _rewritten(norm, offsets, found)


# "Then: the first arm grasps the ring", "Finally: back home.": a sequence word before a colon
_SEQUENCE_COLON = re.compile(r"^(?:then|next|afterwards|after that|finally|lastly)(?P<colon>\s*:)(?= )", re.IGNORECASE)
# "..., then back home.", "Then, back to the home position.": the move home with its verb left out
_BACK_HOME = re.compile(
    r"(?:^|(?<=, )|(?<=: )|(?<=\bthen ))(?P<at>)back (?:to )?(?:the |its )?home(?: position)?(?=\s*[.!;]?\s*$)",
    re.IGNORECASE,
)


def _sequence_colon(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "Then: the first arm grasps the ring" read as "Then, the first arm grasps the ring" (it had
    lost its ○), and a verbless "back home" at the end of a step as "move back home" (it had been a
    step with no action)."""
    found = [(*m.span("colon"), ",") for m in _SEQUENCE_COLON.finditer(norm)]
    found += [(m.start("at"), m.start("at"), "move ") for m in _BACK_HOME.finditer(norm)]
    return _rewritten(norm, offsets, found)


_ELIDED_STATE: dict[str, re.Pattern[str]] = {}


def _elided_state(norm: str, offsets: tuple[int, ...], profile: DomainProfile) -> tuple[str, tuple[int, ...]]:
    """ "If not visible, the camera finds it again", "If still hidden, ...", "If close enough, ..." read
    with the subject and copula they leave out ("If it is not visible"): the condition had been lost,
    or the bare atoms ``visible`` and ``enough``, which no planner knows."""
    pattern = _ELIDED_STATE.get(profile.name)
    if pattern is None:
        words = sorted(
            (w for w in {*profile.condition_predicates, *profile.negated_predicates} if w.isalpha()),
            key=len,
            reverse=True,
        )
        pattern = _ELIDED_STATE.setdefault(
            profile.name,
            re.compile(
                rf"(?:^|(?<=; )|(?<=, ))(?P<mark>if|unless|while) (?P<at>)(?:still )?(?:not )?(?:{'|'.join(words)})"
                r"(?: enough)?(?=, )",
                re.IGNORECASE,
            ),
        )
    return _rewritten(norm, offsets, [(m.start("at"), m.start("at"), "it is ") for m in pattern.finditer(norm)])


# "Failing that, the gripper drags the flap ...", "Failing this too, ...": the step before did not work
_FAILING_THAT = re.compile(r"^(?P<failing>failing (?:that|this))(?= (?:too|as well|again),|,)", re.IGNORECASE)


def _failing_that(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "Failing that, ..." read as "If that fails, ...", the outcome of the step before (it had been a
    step of no action, and the branch was done always)."""
    m = _FAILING_THAT.match(norm)
    if m is None:
        return norm, offsets
    return _rewritten(norm, offsets, [(*m.span("failing"), ("If" if norm[0].isupper() else "if") + " that fails")])


def _if_not_again(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "The first arm reaches it if it is close enough; if not close enough, ..." read as "...; if
    not, ...": the predicate of the condition before, said again (the branch had been lost)."""
    found = [
        (m.end("not"), m.end(), "")
        for m in _IF_NOT_AGAIN.finditer(norm)
        if re.search(rf"\b(?:if|when|in case)\b[^;]*\b{re.escape(m.group('word'))}\b", norm[: m.start()], re.IGNORECASE)
    ]
    return _rewritten(norm, offsets, found)


def _step_reveals(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "If lifting does not reveal the region of interest" read as "If the region of interest is
    not visible" ("... either": "is still not visible"), "until one of three things happens: A,
    B or C" as "until A, B or C", "visible to the camera" as "visible", and "the region of interest
    shows" as "... is visible". Parsed as written, "If moving it does not reveal the region" had
    been the condition ``move(tissue)`` (and "reveal" a step), and the things that happen a step each."""
    found: list[tuple[int, int, str]] = []
    for m in _STEP_REVEALS.finditer(norm):
        shown = not m.group("verb").lower().startswith(("does", "fail"))
        state = "visible" if shown else ("still not visible" if m.group("too") else "not visible")
        found.append((m.end("mark") + 1, m.end(), f"{m.group('np')} is {state}"))
    found += [(m.start("words"), m.end("words"), "") for m in _ONE_OF_THESE.finditer(norm)]
    # (who sees it is the camera: "visible to the camera and neither limit reached" had hung the
    # limits on the camera, and lost them)
    found += [(*m.span("by"), "") for m in _SEEN_BY.finditer(norm)]
    found += [(*m.span("v"), "is visible") for m in _ROI_SHOWS.finditer(norm)]
    return _rewritten(norm, offsets, sorted(found))


def _in_case(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "In case the ROI does not appear, the gripper lets go of the tissue" read with "if", which
    the method takes as the same connector: the parser made "in case" a phrase of place and the
    clause after it the sentence's root, so the main clause hung under it ("lets" the subject of
    "go", a move of its own), and "In case the maximum force is reached first, ..." had a reach
    step ``reach(Agent)``. So are "provided (that)", "assuming (that)", "given that", "on condition
    that", "in the event that" and "in the case where": parsed as written, the condition was lost
    ("Provided that the ring is on a peg, the arm pulls it off" pulled always). The checker still sees each connector
    where it is written, and flags all but "in case"."""
    found = [
        (m.start(), m.end(), "If" if norm[m.start()].isupper() else "if")
        for m in sorted([*_IN_CASE.finditer(norm), *_IF_LIKE.finditer(norm)], key=lambda m: m.start())
    ]
    return _rewritten(norm, offsets, found)


# "The target peg may be out of reach; in that case the ring is handed over": a state that may
# hold, then what is done if it does
_MAY_BE = re.compile(
    r"^(?P<state>[^;,.]+?) (?P<modal>may|might|could|can) be (?P<rest>[^;.]+?)(?P<join>;|,|,? and) "
    r"(?P<marker>in that case,?)(?= )",
    re.IGNORECASE,
)
_IN_THAT_CASE = re.compile(r"(?:^|(?<=[;,] ))(?P<marker>in that case,? )", re.IGNORECASE)
# "Arm one grasps the ring unless it is closer to arm two, in which case arm two grasps it",
# "Unless the ring is closer to arm two, arm one reaches it; in that case arm two reaches it"
_UNLESS_IN_WHICH = re.compile(
    r"\b(?P<conn>unless|if)\b(?P<cond>[^;.]*?)(?P<marker>, in which case,?|; in that case,?)(?= )", re.IGNORECASE
)


def _case_rewrite(w: re.Match[str], comma: str) -> str:
    """What the "in which case" (or "in that case") after a condition says, in the method's words:
    after "unless", the exception is the case (an otherwise); after "if", it is the same case, so
    the condition is said again ("... if it is closer to arm one; if it is closer to arm one, ...";
    it had been read as an otherwise, the opposite)."""
    if w.group("conn").lower() == "unless":
        return f"; otherwise{comma}"
    return f"; if{w.group('cond').split(',')[0]}{comma}"


def _in_that_case(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "The target peg may be out of this gripper's reach; in that case the ring is handed to the
    other gripper" read as "If the target peg is out of this gripper's reach, the ring is handed
    ...": the transfer had been done always. An "in that case" with no such state before it (the
    checker flags it, as a condition connector) is left out of the parse: read as a marker, it had
    made its own clause the condition, and the sentence had no step."""
    w = _UNLESS_IN_WHICH.search(norm)
    if w is not None:
        # the exception "unless" makes is the case the clause after it is for: its otherwise (it
        # had been a condition in(ring, case), and the second step was done always)
        norm, offsets = _rewritten(norm, offsets, [(*w.span("marker"), _case_rewrite(w, ","))])
    m = _MAY_BE.match(norm)
    if m is not None:
        return _rewritten(
            norm,
            offsets,
            [
                (0, 1, "If " + _opening(norm)[0]),
                (m.start("modal"), m.end("modal") + len(" be"), _be_for(m.group("state"))),
                (m.start("join"), m.end("marker"), ","),
            ],
        )
    found = [(*k.span("marker"), "") for k in _IN_THAT_CASE.finditer(norm)]
    return _rewritten(norm, offsets, found)


def _opening(text: str) -> str:
    """A sentence's opening words as the middle of one: "The ring" -> "the ring" (not "PSM1")."""
    return text[0].lower() + text[1:] if text[1:2].islower() else text


def _be_for(subject: str) -> str:
    last = subject.split()[-1].lower()
    return "are" if last.endswith("s") and not last.endswith("ss") and last not in ("its", "this", "his") else "is"


def in_that_case(text: str) -> list[tuple[int, int, str, str | None]]:
    """Each "in that case" and "in which case" of a sentence as written, for the checker (the parse
    no longer has them, :func:`_in_that_case`): (start, end, the words, the rewrite or None). After
    a state that may hold ("The peg may be out of reach; in that case ..."), the span runs from the
    sentence start and the rewrite is the condition that says it ("If the peg is out of reach,");
    after a condition ("... unless it is closer to arm two, in which case ..."), the rewrite is
    :func:`_case_rewrite`'s."""
    norm, offsets = normalise_whitespace(text)
    m = _MAY_BE.match(norm)
    w = _UNLESS_IN_WHICH.search(norm)
    out: list[tuple[int, int, str, str | None]] = []
    for k in re.finditer(r"\bin (?:that|which) case\b", norm, re.IGNORECASE):
        start, end = offsets[k.start()], offsets[k.end() - 1] + 1
        words = text[start:end]
        if m is not None and m.start("marker") == k.start():
            state = _opening(m.group("state"))
            comma = "" if norm[k.end() : k.end() + 1] == "," else ","
            out.append((offsets[0], end, words, f"If {state} {_be_for(state)} {m.group('rest')}{comma}"))
        elif w is not None and w.start("marker") + 2 == k.start():
            comma = "" if norm[k.end() : k.end() + 1] == "," else ","
            out.append((offsets[w.start("marker")], end, words, _case_rewrite(w, comma)))
        else:
            out.append((start, end, words, None))
    return out


# "If the organ is still hidden: move the flap": a colon that ends an opening condition
_CONDITION_COLON = re.compile(r"^(?:if|in case|once|when|unless)\b[^:;,.]*?(?P<colon>:)(?= )", re.IGNORECASE)


# "First arm - grasp the ring": a short label, a spaced dash, the step
_LABEL_DASH = re.compile(r"^[^\W\d_][\w()]*(?: [\w()]+){0,3}(?P<dash> [-–—] )(?=[^\W\d_])")


def _label_dash(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "first arm - grasp the ring" read as "first arm: grasp the ring": parsed with the dash, the
    tagger made "first" a proper noun, and the label named no arm (roles' ``_step_label``)."""
    m = _LABEL_DASH.match(norm)
    if m is None:
        return norm, offsets
    return _rewritten(norm, offsets, [(*m.span("dash"), ": ")])


def _condition_colon(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "If the organ is still hidden: move the flap toward the centre" read with a comma: parsed
    with the colon, the condition was a clause of its own, and the step under it had none."""
    m = _CONDITION_COLON.match(norm)
    if m is None:
        return norm, offsets
    return _rewritten(norm, offsets, [(*m.span("colon"), ",")])


# "until the ROI is visible, unless the force limit is reached first": a second end of the until
_UNLESS_FIRST = re.compile(
    r"\buntil\b[^.;]*?(?P<unless>,? unless)\b[^.;]*?(?P<first> (?:first|earlier|sooner|before that|beforehand))"
    r"(?=[.;,!]|$)",
    re.IGNORECASE,
)


def _unless_first(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "lifts the tissue until the ROI is visible, unless the maximum force is reached first" read
    as "... until the ROI is visible or the maximum force is reached": whichever comes first ends
    the lift. As a condition (unless: if not) it had been ``lift U (visible ∧ reached) ← ¬reached``."""
    m = _UNLESS_FIRST.search(norm)
    if m is None:
        return norm, offsets
    return _rewritten(norm, offsets, [(*m.span("unless"), " or"), (*m.span("first"), "")])


# "..., but never past the height limit", "without exceeding the force limit", "not beyond the
# maximum height": a limit that the action must not pass (a noun phrase that names a limit)
_NEVER_PAST = re.compile(
    r"(?P<sep>,? )(?P<lead>(?:(?:but|and) )?(?:never|not|without) (?:ever )?"
    r"(?:(?:going|moving|lifting|pulling|raising|rising|getting|pushing) )?"
    r"(?:past|beyond|above|exceeding|surpassing|passing|more than)) "
    r"(?P<np>(?:the|its|their|any) [^.;,]*?\b(?:limits?|maximum|max|thresholds?|allowed|permitted)\b[^.;,]*?)"
    r"(?=[.;,!]|$)",
    re.IGNORECASE,
)


# "lifts the flap up to the height limit", "as far as the maximum height": a limit that ends the action
_UP_TO_LIMIT = re.compile(
    r"(?<= )(?P<lead>(?:all the way )?up to|as far as|as high as|to) "
    r"(?P<np>(?:the|its|their) (?:[\w-]+ ){0,3}?(?:limits?|thresholds?|max(?:imum)?)(?: (?:height|force|value))?)"
    r"(?=[.;,!]| (?:and|or|until|while|but|then|unless)\b|$)",
    re.IGNORECASE,
)


# "lifts the flap by up to 3 cm", "at most 2 N": a limit given as an amount, of height or of force
_UP_TO_AMOUNT = re.compile(
    r"(?<= )(?P<lead>(?:by )?(?:up to|at most|no more than|as far as|as high as)) "
    r"(?P<np>\d+(?:[.,]\d+)? ?(?P<unit>mm|cm|m|millimet(?:re|er)s?|centimet(?:re|er)s?|inch(?:es)?|n|newtons?))"
    r"(?=[.;,!]| (?:and|or|until|while|but|then|unless)\b|$)",
    re.IGNORECASE,
)


# "lifts the tissue as high as possible (as it can)": up to the height limit
_AS_HIGH_AS = re.compile(
    r"(?<= )(?P<lead>as high as) (?P<np>possible|(?:it|they) can(?: go| be lifted)?)"
    r"(?=[.;,!]| (?:and|or|until|while|but|then|unless)\b|$)",
    re.IGNORECASE,
)


def _amount_limit(unit: str) -> str:
    """The limit an amount's unit measures: "the force limit" for newtons, else "the height limit"."""
    return "the force limit" if unit.lower().startswith("n") else "the height limit"


# "as long as the ROI is hidden", "while it is hidden": a loop before the limit, read as "until not"
_LOOP_BEFORE = re.compile(r"\b(?:as long as|while|whilst)\b[^.;]*$", re.IGNORECASE)


def _limits(text: str) -> list[tuple[re.Match[str], str]]:
    """Each limit not to pass in ``text`` ("but never past the height limit"), and what it is read
    as, in the method's words ("or until the height limit is reached"; "and" between limits is
    "or": either one ends the action)."""
    out = []
    found = (
        *_UP_TO_LIMIT.finditer(text),
        *_UP_TO_AMOUNT.finditer(text),
        *_AS_HIGH_AS.finditer(text),
        *_NEVER_PAST.finditer(text),
    )
    for m in sorted(found, key=lambda m: m.start()):
        if m.re is _AS_HIGH_AS:
            np = "the height limit"
        elif m.re is _UP_TO_AMOUNT:
            np = _amount_limit(m.group("unit"))
        else:
            np = re.sub(r" and ", " or ", m.group("np"), flags=re.IGNORECASE)
        if " or " in np:  # "the height and force limits": "the height or force limit" (shared words)
            np = re.sub(r"\b(limit|threshold)s$", r"\1", np, flags=re.IGNORECASE)
        verb = "are" if re.search(r"(?:limits|thresholds)$", np, re.IGNORECASE) else "is"
        before = _UNTIL_BEFORE.search(text, 0, m.start()) or _LOOP_BEFORE.search(text, 0, m.start())
        out.append((m, f"{'or until' if before else 'until'} {np} {verb} reached"))
    return out


def never_past(text: str) -> list[tuple[int, int, str]]:
    """Where ``text`` gives a limit not to pass, and its rewrite (``_limits``): the checker's finding."""
    return [(m.start("lead"), m.end("np"), phrase) for m, phrase in _limits(text)]


def _never_past(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "The PSM lifts the flap until the ROI is visible, but never past the height limit" read as
    "... until the ROI is visible or until the height limit is reached" (one until, ``_or_until``);
    "lifts the flap without exceeding the force limit" as "... until the force limit is reached";
    after "as long as the ROI is hidden", ", until ..." (a clause of its own). The limit had
    been lost (``lift U visible(roi)``, or no until at all), or read as a second argument of the
    state (``U ¬visible(roi, max_height)``)."""
    found = []
    for m, phrase in _limits(norm):
        if m.re is not _NEVER_PAST:
            continue  # (read before the stops, _up_to_limit)
        if _LOOP_BEFORE.search(norm, 0, m.start()) and not _UNTIL_BEFORE.search(norm, 0, m.start()):
            # an until of its own, which the loop's clause does not take in (the checker's "as long
            # as" rewrite stays "until the ROI is visible")
            found.append((m.start("sep"), m.end("np"), ", " + phrase.removeprefix("or ")))
        else:
            found.append((m.start("sep"), m.end("np"), " " + phrase))
    return _rewritten(norm, offsets, found)


# "neither limit", "none of the limits", "either limit", "one of the two limits", "the safety limits":
# the limits the domain names, all of them
_ALL_LIMITS = re.compile(
    r"\b(?P<q>neither|no|none of the|either|any|any of the|one of the|a|the)"
    r"(?: (?:two|safety|set|given|allowed))? (?:limits?|thresholds?)\b(?! of\b)",
    re.IGNORECASE,
)


_LIMIT_NAMES: dict[str, list[str]] = {}


def _domain_limits(profile: DomainProfile) -> list[str]:
    """The limits the profile names, one phrase each ("height limit", "force limit"), found once a
    profile (every sentence asks)."""
    names = _LIMIT_NAMES.get(profile.name)
    if names is None:
        seen: dict[str, str] = {}
        for phrase, norm in profile.noun_phrases.items():
            if phrase.endswith(" limit"):
                seen.setdefault(norm, phrase)
        names = _LIMIT_NAMES[profile.name] = list(seen.values())
    return names


def _all_limits(norm: str, offsets: tuple[int, ...], profile: DomainProfile) -> tuple[str, tuple[int, ...]]:
    """ "If neither limit has been reached" read as "If neither the height limit nor the force limit
    has been reached", "until either limit is hit" as "until the height limit or the force limit is
    hit": a limit named by no kind is each of the domain's (it had been ``reached(limit)``, which no
    planner knows). "A limit" and "the limits" are either one, as in an until."""
    names = _domain_limits(profile)
    if len(names) < 2:
        return norm, offsets
    found = []
    for m in _ALL_LIMITS.finditer(norm):
        q = m.group("q").lower()
        plural = m.group(0).lower().endswith("s")
        if (q == "the" and not plural) or (q in ("neither", "either", "no", "a") and plural):
            continue  # "the limit" (of what was said before), "no limits" (a remark)
        if q in ("neither", "no", "none of the"):
            words = "neither " + " nor ".join(f"the {n}" for n in names)
        else:
            words = " or ".join(f"the {n}" for n in names)
        found.append((m.start(), m.end(), words if m.group(0)[0].islower() else words.capitalize()))
    return _rewritten(norm, offsets, found)


def _up_to_limit(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "The tissue is lifted up to the height limit" (as far as the maximum height) read as "... lifted
    until the height limit is reached": the limit ends the lift (it had been lost, and the lift had
    no end). Before the stops, so that ", stopping early if ..." after it is another state that ends
    it ("or until", ``_stopping_when``)."""
    found = [(m.start("lead"), m.end("np"), phrase) for m, phrase in _limits(norm) if m.re is not _NEVER_PAST]
    return _rewritten(norm, offsets, found)


_OR_UNTIL = re.compile(r"\bor (?P<until>until )", re.IGNORECASE)
_UNTIL_BEFORE = re.compile(r"\buntil\b[^.;]*$", re.IGNORECASE)


def _or_until(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "lifts the tissue until the ROI is visible, or until the force reaches its limit" read as
    "... until the ROI is visible, or the force reaches its limit": one until, any of the states
    ending it. The last until had taken the others' place, so the lift went on past the ROI."""
    found = [
        (*m.span("until"), "") for m in _OR_UNTIL.finditer(norm) if _UNTIL_BEFORE.search(norm, 0, m.start()) is not None
    ]
    until = re.search(r"\buntil\b", norm, re.IGNORECASE)
    if until is not None:
        # "lifts it until A, when B or when C": the same until's list (the whens had been conditions
        # of the lift); not "or if", which may open a step of its own
        found += [f for f in _more_whens(norm, until.end()) if not norm[f[0] : f[1]].lower().endswith(" if")]
    return _rewritten(norm, offsets, sorted(found))


# "until you can see the region of interest or the force limit is hit": "or" before a state of its own
_SEEN_OR = re.compile(
    r"\b(?:see|sees|view|views|spot|spots)\s+(?P<np>(?:the|a|an|its) (?:(?!\b(?:is|are)\b)[^,.;])*?)"
    r"(?P<or> or )(?=(?:the|its|a|an) [^,.;]*?\b(?:is|are)\b)",
    re.IGNORECASE,
)


def _seen_or(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "... until you can see the region of interest or the force or height limit is hit" read with
    a comma before the "or" (as "..., or the force ... is hit"): the parser made the ROI and the
    limits one clause that is seen ("the ROI or the force limit is hit"), and the lift went on
    until ``visible(max_height) ∨ reached(interest) ∧ ...``."""
    found = [(*m.span("or"), ", or ") for m in _SEEN_OR.finditer(norm)]
    return _rewritten(norm, offsets, found)


_OF_THE_TWO = re.compile(
    r"(?:(?<=^)|(?<=, )|(?<=; ))(?P<of>(?:of|between) (?:the|these|both)(?: two| both)? (?P<noun>[a-z]+?)s?, the one)\b",
    re.IGNORECASE,
)


def _of_the_two(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "Of the two PSMs, the one closer to the point goes there" read as "The PSM closer to the
    point goes there": the parser made "the one" an apposition of "PSMs" and the step a clause of
    the next one, so it had no step. The plural noun in the singular takes the one's place."""
    found = []
    for m in _OF_THE_TWO.finditer(norm):
        noun = m.group("noun")
        found.append((*m.span("of"), ("The " if m.group("of")[0].isupper() else "the ") + noun))
    return _rewritten(norm, offsets, found)


# "..., and steps 1 to 5 are repeated": numbered steps after a joining word
_NUMBERED_STEPS = re.compile(
    r"(?:\band|\bthen|,) (?P<steps>steps? (?:\d+|one|two|three|four|five|six)\b)", re.IGNORECASE
)


def _numbered_steps(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "the gripper releases the tissue, and steps 1 to 5 are repeated" read as "..., and the steps
    1 to 5 are repeated": the parser took "steps" for a verb (a step of no arm, ``step(Agent)``,
    which no planner knows) beside the repeat."""
    found = [(m.start("steps"), m.start("steps"), "the ") for m in _NUMBERED_STEPS.finditer(norm)]
    return _rewritten(norm, offsets, found)


_OR_ONCE = re.compile(r"\bor (?:once|when|as soon as|if)\b", re.IGNORECASE)
# "stops when A, when B or when C": a when of the list before its "or when"
_LISTED_ONCE = re.compile(
    r"(?<=,) (?:once|when|as soon as)\b(?=[^.;]*\bor (?:once|when|as soon as|if)\b)", re.IGNORECASE
)


def _more_whens(norm: str, start: int) -> list[tuple[int, int, str]]:
    """ "... stops once the ROI is seen, or once the height limit is reached", "stops when A, when
    B or when C": each later "once" is the same until's ("or" alone, or nothing after a comma of
    the list), not a step after it; parsed as written, the parser had dropped the first condition."""
    found = [(k.start(), k.end(), "or") for k in _OR_ONCE.finditer(norm, start)]
    found += [(k.start(), k.end(), "") for k in _LISTED_ONCE.finditer(norm, start)]
    return sorted(found)


_FOR_EACH = re.compile(r"(for)(?= (?:each|every|all|the remaining) [\w -]+:\s*$)", re.IGNORECASE)
# "For every ring, the camera first identifies it ..." ("Repeat for every ring: the camera ..."): the
# first step after a "for each", which the steps after it belong to as well (not "For each ring,
# repeat ...", a repeat already)
_FOR_EACH_CLAUSE = re.compile(
    r"^(?P<for>(?:repeat )?for)(?= (?:each|every|all(?: the)?|the remaining) [\w -]+?(?P<comma>, |: )"
    r"(?!(?:repeat|do|perform|carry|the (?:same|following)|this|these)\b)[^:]*$)",
    re.IGNORECASE,
)
# "Each ring is transferred as follows.", "Every ring is moved in the following way:"
_EACH_AS_FOLLOWS = re.compile(
    r"^(?P<each>each|every) (?P<thing>[\w -]+?) (?P<how>is [a-z]+(?:ed|en|t) (?:as follows|in the following way))"
    r"(?P<end>\s*[.:]?\s*)$",
    re.IGNORECASE,
)


# "While some ring is not on its target peg:", "Until the ROI is visible:" over the steps of the loop
_LOOP_CONDITION_HEADING = re.compile(r"^(?P<mark>while|as long as|until)\b[^:;,]+?(?P<end>\s*:\s*)$", re.IGNORECASE)
# "Loop:", "Main loop:", "Repeat:" over the steps of the loop
_LOOP_HEADING = re.compile(
    r"^(?:(?:the |main |outer )?loop(?: body)?|repeat|repetition)(?P<end>\s*:\s*)$", re.IGNORECASE
)


def _for_each_heading(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """A heading "For each ring:" over the steps that follow reads as "Repeat for each ring:": the
    steps are done again for every ring, a repeat of the procedure to its goal (as "Do this for all
    rings"). It had been a heading with no step, so the plan ended after the first ring. So does
    "Each ring is transferred as follows." (``_EACH_AS_FOLLOWS``), "For every ring," before the
    first step (``_FOR_EACH_CLAUSE``), and a heading "Loop:" (``_LOOP_HEADING``) or "While ...:"
    (``_LOOP_CONDITION_HEADING``)."""
    if (h := _LOOP_HEADING.match(norm)) is not None:
        # "Loop:" over its steps as "Repeat the following:" (it had been a step with no action)
        return _rewritten(norm, offsets, [(0, h.start("end"), "Repeat the following")])
    if (w := _LOOP_CONDITION_HEADING.match(norm)) is not None:
        # "While some ring is not on its peg:" as "Repeat the following while ...:" (it had been a
        # scene, and the loop lost)
        mark = w.group("mark")
        return _rewritten(norm, offsets, [(0, w.end("mark"), f"Repeat the following {mark.lower()}")])
    m = _FOR_EACH.match(norm)
    if m is None and (c := _FOR_EACH_CLAUSE.match(norm)) is not None:
        # "For every ring, the camera identifies it" as "Repeat for every ring; the camera identifies
        # it": the repeat of a heading, then its step (it had been the step alone, so the plan ended
        # after the first ring)
        verb = "Repeat" if c.group("for")[0].isupper() else "repeat"
        return _rewritten(norm, offsets, [(0, c.end("for"), verb + " for"), (*c.span("comma"), "; ")])
    if m is None:
        e = _EACH_AS_FOLLOWS.match(norm)
        if e is None:
            return norm, offsets
        # "Each ring is transferred as follows." as "Repeat for each ring:": the steps after it (it
        # had been a transfer of its own, before the ring was found)
        verb = "Repeat for " + e.group("each").lower()
        return _rewritten(
            norm, offsets, [(0, e.end("each"), verb), (e.start("how") - 1, e.end("how"), ""), (*e.span("end"), ":")]
        )
    verb = "Repeat" if m.group(1)[0].isupper() else "repeat"
    return _rewritten(norm, offsets, [(0, m.end(1), verb), (m.end(1), m.end(1) + 1, " for ")])  # "For" is the verb


_HANDED = re.compile(
    r"\b(left|right)[- ]hand(?:ed)?\b(?= (?:arm|manipulator|gripper|grasper|side|one)s?\b)", re.IGNORECASE
)


# "do a hand-off to the other arm": the noun of a transfer, which the tokenizer splits in three
_HAND_OFF = re.compile(r"\b(hand)-(off|over)\b", re.IGNORECASE)


def _handed(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "the left-hand arm" reads as "the left arm": the tokenizer splits "left-hand" in three, so
    "a left-hand arm and a right-hand arm, both fitted with grippers" had docked no gripper; "a
    hand-off" reads as "a handoff" (it had been "do(off)")."""
    found = [(m.start(), m.end(), m.group(1)) for m in _HANDED.finditer(norm)]
    found += [(m.start(), m.end(), m.group(1) + m.group(2)) for m in _HAND_OFF.finditer(norm)]
    return _rewritten(norm, offsets, sorted(found))


_TABLE_ROW = re.compile(r"^\|\s*(?P<cells>.*?\S)\s*\|$")
_CELL_BAR = re.compile(r"\s*\|\s*")


def _table_row(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """A table's row, "| Arm 1 | Gripper |", reads as "Arm 1: Gripper.", the labelled setup line it
    says (and a row of a step table as its words). The first bar goes with the first letter, the
    ones between cells become ": ", and the last one is the full stop, so every span is still the
    text as written."""
    m = _TABLE_ROW.match(norm)
    if m is None or "|" not in m.group("cells"):
        return norm, offsets
    a, b = m.start("cells"), m.end("cells")
    bars = list(_CELL_BAR.finditer(norm, a, b))
    step = _step_row(norm, a, b, bars)
    if step is not None:
        return _rewritten(norm, offsets, step)
    found = [(0, a + 1, norm[a])]
    found += [(k.start(), k.end(), ": ") for k in bars]
    found.append((b, len(norm), "."))
    return _rewritten(norm, offsets, found)


# a step table's row: "| 2 | closer gripper | reaches the ring and grasps it |" (number, who, what)
_ROW_NUMBER = re.compile(r"(?:step )?(?:\d+|[a-z])[.)]?", re.IGNORECASE)
_ROW_DOER = re.compile(r"(?:(?P<det>the|a|an|this|that|its|each|both) )?[a-z0-9][\w -]*", re.IGNORECASE)
_ROW_DEED = re.compile(r"[a-z]+s [a-z]")  # a verb and what it takes ("| 1 | first arm | grippers |" is no step)


def _step_row(norm: str, a: int, b: int, bars: list[re.Match[str]]) -> list[tuple[int, int, str]] | None:
    """The rewrite of a step table's row, number | doer | deed, as the sentence "The doer deed."
    (the number is the step's label, left out), or None for any other row. Read as "2: closer
    gripper: reaches the ring", the doer had been lost and a row with an if a scene."""
    if len(bars) != 2:
        return None
    number, doer, deed = norm[a : bars[0].start()], norm[bars[0].end() : bars[1].start()], norm[bars[1].end() : b]
    doer_m = _ROW_DOER.fullmatch(doer)
    if not _ROW_NUMBER.fullmatch(number) or doer_m is None or not _ROW_DEED.match(deed):
        return None
    first = bars[0].end()
    # the number and its bars become "The " (or go, and the doer's determiner gets the capital)
    lead = [(0, first, "")] + [(first, first + 1, norm[first].upper())] if doer_m.group("det") else [(0, first, "The ")]
    return [*lead, (bars[1].start(), bars[1].end(), " "), (b, len(norm), ".")]


# "A ring sitting on a peg is first extracted", "Any ring that lies on a peg is extracted", "A ring on
# the board is grasped directly": a state that picks which things the step is done to
_STATE_SUBJECT = re.compile(
    r"(?:^|(?<=; ))(?P<det>an?|any|each|every) (?P<thing>[a-z]+) (?:(?:that|which) (?:is|sits|lies|rests|hangs|stands|still is) "
    r"|(?:sitting|lying|resting|hanging|standing|still|placed|located) )?(?P<where>(?:on|in|at) (?:an?|the|its|one of the) "
    r"[a-z ]+?) (?=(?:is|gets|must be|should be|has to be|will be|needs to be) (?:[a-z]+ )?[a-z]+(?:ed|en|t)\b)",
    re.IGNORECASE,
)
# "The first arm extracts any ring that is on a peg.": the same after the verb, at the end
_STATE_OBJECT = re.compile(
    r"\b(?P<det>any|each|every|an?) (?P<thing>[a-z]+) (?:that|which) (?:is|sits|lies|rests|hangs|stands|is still) "
    r"(?P<where>(?:on|in|at) (?:an?|the|its|one of the) [a-z ]+?)(?=[.!]?$)",
    re.IGNORECASE,
)


# "A ring whose target peg is out of reach is handed to the other arm": the state of a thing of it
_WHOSE_SUBJECT = re.compile(
    r"(?:^|(?<=; ))(?P<det>an?|any|each|every) (?P<thing>[a-z]+) whose (?P<part>[a-z ]+?) "
    r"(?P<state>(?:is|lies|sits|stands) [a-z ]+?) (?=(?:is|gets) (?:[a-z]+ )?[a-z]+(?:ed|en|t)\b)",
    re.IGNORECASE,
)


def state_picks(text: str) -> list[tuple[int, int, str]]:
    """Where ``text`` picks the things of its step by their state ("A ring sitting on a peg is
    extracted", "... extracts any ring that is on a peg"), and the rewrite as the method's
    condition ("If the ring is on a peg, it", "the ring if it is on a peg"): the checker's finding
    (``_state_picks``)."""
    found = [
        (
            m.start(),
            m.end("where"),
            ("If" if m.group(0)[0].isupper() else "if") + f" the {m.group('thing')} is {m.group('where')}, it",
        )
        for m in _STATE_SUBJECT.finditer(text)
    ]
    found += [
        (
            m.start(),
            m.end("state"),
            ("If" if m.group(0)[0].isupper() else "if")
            + f" the {m.group('part')} of the {m.group('thing')} {m.group('state')}, the {m.group('thing')}",
        )
        for m in _WHOSE_SUBJECT.finditer(text)
    ]
    if found:
        return sorted(found)
    o = _STATE_OBJECT.search(text)
    if o is None:
        return []
    return [(o.start(), o.end(), f"the {o.group('thing')} if it is {o.group('where')}")]


def _state_picks(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "A ring sitting on a peg is first extracted from it" read as "If the ring is on a peg, it is
    first extracted from it"; "The first arm extracts any ring that is on a peg" as "... extracts
    the ring if it is on a peg": the state says when the step is done. It had been done whatever
    the state, so a ring on the board was extracted, which no plan can do."""
    return _rewritten(norm, offsets, state_picks(norm))


# "moves back to where it started", "returns to where they began": the place it started from
_WHERE_IT_STARTED = re.compile(
    r"(?<=\bto )where (?:it|they) (?:started|began|came from|started from|was at the start)\b", re.IGNORECASE
)


def _where_it_started(norm: str, offsets: tuple[int, ...]) -> tuple[str, tuple[int, ...]]:
    """ "Then it moves back to where it started" reads as "... to its home position", the domain's
    place an arm starts at; the parser made "started" a clause of the preposition, so the move had
    no place (``move(Agent)``)."""
    return _rewritten(
        norm, offsets, [(m.start(), m.end(), "its home position") for m in _WHERE_IT_STARTED.finditer(norm)]
    )


_ARTICLE_NAMES = frozenset({"a", "i"})  # names that are English words as well
_AFTER_A_NAME = frozenset(
    {"and", "or", "then", "now", "also", "first", "again", "is", "has", "does", "must", "can", "should", "will"}
)


def _article_before(rest: str, profile: DomainProfile) -> bool:
    """Whether "A" is the article before ``rest``: it is followed by a word that is neither a verb
    of the domain ("A grasps it", "A moves to the ring"), an auxiliary, a conjunction ("A and B
    open") nor an adverb."""
    m = re.match(r" ([a-z]+)\b", rest)
    if m is None:
        return False
    word = m.group(1)
    forms = _verb_forms(profile)
    return word not in forms and word not in _AFTER_A_NAME and not word.endswith("ly")


@functools.lru_cache(maxsize=64)
def names_pattern(names: tuple[str, ...]) -> re.Pattern[str]:
    """Where a text writes one of ``names`` (whole words, case-sensitive), with a "the" before it."""
    alternatives = "|".join(re.escape(n) for n in sorted(names, key=len, reverse=True))
    return re.compile(rf"(?<![\w-])(?:([Tt]he) )?({alternatives})(?![\w-])")


def _called_arms(
    norm: str, offsets: tuple[int, ...], names: ArmNames, profile: DomainProfile
) -> tuple[str, tuple[int, ...]]:
    """The names a setup declares ("three arms (A1, A2 and A3)") read as the arms they name: "A1
    grasps it" parses as "The first arm grasps it". The parser alone reads "A1" as some proper noun,
    and "A1 moves to the ring" as a thing that moves of itself; "closer to A1" was ``close_to(ring,
    a1)``. Case-sensitive, whole words only."""
    if not names:
        return norm, offsets
    words = _ordinal_words(profile)
    ordinal = {name: words[o] for name, o in names if o in words}
    if not ordinal:
        return norm, offsets
    pattern = names_pattern(tuple(ordinal))
    found = []
    for m in pattern.finditer(norm):
        if m.group(2).lower() in _ARTICLE_NAMES and _article_before(norm[m.end() :], profile):
            continue  # "A ring lies on the board": the article, not the arm called "A"
        the = m.group(1) or ("The" if m.start() == 0 else "the")
        found.append((m.start(), m.end(), f"{the} {ordinal[m.group(2)]} arm"))
    return _rewritten(norm, offsets, found)


_ACRONYMS: dict[str, re.Pattern[str] | None] = {}


def _acronym_arms(norm: str, offsets: tuple[int, ...], profile: DomainProfile) -> tuple[str, tuple[int, ...]]:
    """An arm noun written as an acronym ("the PSM", "that PSM", "both PSMs") reads as "arm" (not
    a name, "PSM-1"): the parser took "The PSM now holding the ring puts it ..." for a proper noun
    with "holding" its verb, and lost the place and the release. (An arm its instrument names, "the
    ECM", is the setup's.)"""
    if profile.name not in _ACRONYMS:
        nouns = [
            n.upper() for n in profile.arm_nouns if n.isalpha() and n not in profile.instrument_arms and len(n) <= 4
        ]
        _ACRONYMS[profile.name] = re.compile(rf"\b({'|'.join(nouns)})(s?)\b(?!-\d)") if nouns else None
    pattern = _ACRONYMS[profile.name]
    if pattern is None:
        return norm, offsets
    return _rewritten(norm, offsets, [(m.start(), m.end(), "arm" + m.group(2)) for m in pattern.finditer(norm)])


def _third_person_forms(profile: DomainProfile) -> dict[str, str]:
    out: dict[str, str] = {}
    for v in profile.verb_to_action:
        if v.endswith(("s", "sh", "ch", "x", "z", "o")):
            out[v + "es"] = v
        elif v.endswith("y") and v[-2:-1] not in "aeiou":
            out[v[:-1] + "ies"] = v
        else:
            out[v + "s"] = v
    return out


_FORMS: dict[str, dict[str, str]] = {}


def _verb_forms(profile: DomainProfile) -> dict[str, str]:
    """The third-person forms of the profile's action verbs, built once a profile (a setdefault
    had built them again on every parse)."""
    forms = _FORMS.get(profile.name)
    if forms is None:
        forms = _FORMS[profile.name] = _third_person_forms(profile)
    return forms


def _repairs(doc: Any, profile: DomainProfile) -> dict[int, str]:
    """Tokens the tagger read as nouns although they are known action verbs: index -> base verb."""
    forms = _verb_forms(profile)
    out: dict[int, str] = {}
    for t in doc:
        low = t.lower_
        nxt = doc[t.i + 1] if t.i + 1 < len(doc) else None
        if t.pos_ in ("NOUN", "PROPN") and t.tag_ in ("NNS", "NNPS") and low in forms and t.i > 0:
            prev = doc[t.i - 1]
            if (
                # "Then the first arm transfers/NNS the ring", "the camera moves/NNS.": no verb but this one
                # (not "Both arms return/NN to their home positions/NNS": "return" is the verb)
                _verbless_clause(doc, t, profile, verbs=out)
                # "the camera moves/NNS and identifies the ring": a verb joined to a verb, also
                # past a place ("the arm holding the ring moves/NNS to the peg and releases it")
                or (
                    prev.pos_ == "NOUN"
                    and prev.tag_ == "NN"
                    and nxt is not None
                    and (nxt.lower_ in ("and", "or") or (t.dep_ == "ROOT" and nxt.pos_ in ("ADP", "ADV")))
                    and any(c.dep_ == "conj" and c.tag_ in ("VBZ", "VBP") for c in t.children)
                )
                # "opens the gripper and moves/NNS to ...", "releases the needle and retracts/NNS."
                or (
                    prev.lower_ in ("and", "or", "then", ",")
                    and nxt is not None
                    and (nxt.pos_ in ("DET", "ADP", "PRON", "ADV", "PART") or nxt.text in (".", ";", "!"))
                )
                # "the arm that holds the ring moves/NNS above the peg": the relative clause took
                # the main verb for a noun ("ring moves") under its own verb
                or (
                    prev.dep_ in ("compound", "nsubj")
                    and prev.head.i == t.i
                    and t.head.dep_ == "relcl"
                    and t.head.i < t.i
                    and nxt is not None
                    and (nxt.pos_ in ("ADP", "ADV") or nxt.text in (".", ";", "!"))
                )
                # "the first arm extracts it and the second arm waits/NNS.": a clause joined to the
                # one before, its subject a compound of the verb read as a noun
                or (
                    _arm_or_instrument(prev, profile)
                    and prev.dep_ == "compound"
                    and prev.head.i == t.i
                    and t.left_edge.i > 0
                    and doc[t.left_edge.i - 1].lower_ in ("and", "or", ",", ";")
                    and (nxt is None or nxt.pos_ in ("ADP", "ADV", "DET", "PRON") or nxt.text in (".", ";", "!"))
                )
                # "... while the second arm waits/NNS.", "if the camera arm moves/NNS": a clause of
                # a condition or a time, its subject a compound of the verb read as a noun
                or (
                    _arm_or_instrument(prev, profile)
                    and prev.dep_ in ("compound", "nsubj")
                    and prev.head.i == t.i
                    and any(c.dep_ == "mark" and c.lower_ in _SUBORDINATORS for c in t.children)
                    and (nxt is None or nxt.pos_ in ("ADP", "ADV", "DET", "PRON") or nxt.text in (".", ";", "!", ","))
                )
                # "The arm closest to the ring moves/NNS towards it", "Whichever arm is closer to
                # that ring moves/NNS to it": the arm's modifier (the free relative) took the main
                # verb for the noun of its place ("ring moves")
                or (
                    t.dep_ == "pobj"
                    and prev.dep_ == "compound"
                    and prev.head.i == t.i
                    and nxt is not None
                    and (nxt.pos_ in ("ADP", "ADV") or nxt.text in (".", ";", "!"))
                    and (_modifies_arm(t, profile) or _in_free_relative(t))
                )
                # "Whichever gripper arm is closer reaches/NNS that point": the comparative took the
                # main verb for the noun it qualifies, the free relative's attribute
                or (
                    t.dep_ == "attr"
                    and prev.tag_ in ("JJR", "JJS", "RBR", "RBS")
                    and prev.head.i == t.i
                    and t.head.pos_ in ("VERB", "AUX")
                    and t.head.lemma_ == "be"
                    and any(
                        c.dep_ == "nsubj" and any(g.lower_ in ("whichever", "whatever") for g in c.children)
                        for c in (*t.head.children, t.head.head)
                    )
                    and nxt is not None
                    and (nxt.pos_ in ("DET", "PRON", "ADP", "ADV") or nxt.text in (".", ";", "!"))
                )
                # "The arm holding the ring moves/NNS over the peg and lowers it": the participle
                # took the main verb for a second object
                or (
                    prev.dep_ == "dobj"
                    and t.dep_ == "dobj"
                    and prev.head.i == t.head.i
                    and t.head.tag_ == "VBG"
                    and t.head.dep_ == "acl"
                    and _arm_or_instrument(t.head.head, profile)
                    and nxt is not None
                    and (nxt.pos_ in ("ADP", "ADV") or nxt.text in (".", ";", "!"))
                )
                # "The first arm moves/NNS there, then it grips the tissue": a noun has no subject;
                # the parser gave this one the arm as its subject, so it is the arm's verb
                or (
                    t.dep_ in ("ccomp", "ROOT", "conj")
                    and any(c.dep_ == "nsubj" and _arm_or_instrument(c, profile) for c in t.children)
                )
                # "The camera identifies/NNS where the ring is": a wh-clause as its object
                or (
                    prev.dep_ == "compound"
                    and prev.tag_ == "NN"
                    and nxt is not None
                    and nxt.tag_ in ("WRB", "WDT", "WP")
                )
            ):
                out[t.i] = forms[low]
        elif (
            t.i == 0
            and t.pos_ in ("NOUN", "PROPN", "ADJ")
            and low in profile.verb_to_action
            and nxt is not None
            and nxt.pos_ in ("DET", "PRON")
        ):
            out[t.i] = low  # an imperative read as a noun: "Place the ring ..."
        elif (
            t.i == 0
            and t.pos_ == "ADJ"
            and low in profile.verb_to_action
            and nxt is not None
            and nxt.pos_ == "NOUN"
            and (t.head.i == nxt.i or nxt.head.i == t.i)
            and t.i + 2 < len(doc)
            and (doc[t.i + 2].text in (",", ";") or doc[t.i + 2].lower_ in ("and", "then"))
        ):
            # "Open gripper, move arm home.", "Release tissue, select new point.": an imperative of a
            # note with no articles, read as an adjective (of its noun, or of the verb after it: the
            # open was lost, and the gripper became the move's subject)
            out[t.i] = low
        elif (
            t.pos_ in ("ADV", "ADJ")
            and low in profile.verb_to_action
            and t.i > 0
            and _arm_or_instrument(doc[t.i - 1], profile)
            and _verbless_clause(doc, t, profile, after_plural=True)
        ):
            out[t.i] = low  # "The jaws close/RB on the needle": the plural's verb read as an adverb
        elif (
            t.tag_ == "NN"
            and low in profile.verb_to_action
            and t.i > 0
            and doc[t.i - 1].tag_ in ("NNS", "NNPS")
            and _arm_or_instrument(doc[t.i - 1], profile)
            and _verbless_clause(doc, t, profile, after_plural=True)
        ):
            out[t.i] = low  # "Both gripper arms return/NN to their home positions": the plural's verb
        elif (
            t.pos_ == "ADJ"
            and low in profile.verb_to_action
            and t.i > 0
            and doc[t.i - 1].lower_ in (",", "and", "then")
            and nxt is not None
            and (nxt.text in (",", ".", ";") or nxt.lower_ in ("and", "then"))
            and any(v.tag_ == "VB" and v.dep_ in ("ROOT", "conj") for v in doc[: t.i])
        ):
            out[t.i] = low  # "reach the peg, place the ring, open/JJ, go home": a step of a list of imperatives
        elif (
            t.tag_ == "NN"
            and low in profile.verb_to_action
            and t.i > 0
            and doc[t.i - 1].lower_ in ("then", "and", ",")
            and any(c.dep_ == "dobj" for c in t.children)
            and any(v.tag_ == "VB" and v.dep_ in ("ROOT", "conj", "dep") for v in doc[: t.i])
        ):
            # "identify ring, then reach ring, then grasp/NN ring": a step of a list of imperatives,
            # read as a noun that the parser itself gave an object
            out[t.i] = low
    return out


_DONE_AGAIN = frozenset(
    {"same", "this", "that", "these", "those", "it", "step", "procedure", "task", "all", "everything", "following"}
)


def _done_again(v: Any, arg1: NounRef | None, arm_acts: bool, until: str | None, p: DomainProfile) -> bool:
    """Doing (performing, carrying out) ``arg1`` again is a repeat of the procedure: for every thing
    ("Do this for all rings"), again ("This is done again until the ROI can be seen", "Perform these
    steps again"), or until a condition (``until``, as written) when what is done is the steps or
    the same ("These steps are done until ...", "The same is done until every ring is placed"), or
    this until every thing is done ("Do this until all rings are on their pegs": it had been
    ``do(Agent, ring)``). "Do this until the ROI is visible" alone may mean the action before, so it
    stays what it says."""
    if arg1 is not None and arg1.head not in _DONE_AGAIN and arg1.head not in p.repeat_objects:
        return False
    if _for_each_thing(v):
        return True
    if arg1 is None or (arm_acts and arg1.head not in p.repeat_objects):
        return False  # "The first arm does it again": its own action before (a proverb, below)
    if until is not None and arg1.head in ("this", "that") and re.search(r"\b(?:all|every|each)\b", until, re.I):
        return True
    return _again(v) or (until is not None and (arg1.head == "same" or arg1.head in p.repeat_objects))


def _verifies(v: Any, p: DomainProfile) -> bool:
    """``v`` asks for a state to hold, no step ("Check whether the ring is on a peg", "Make sure that
    the gripper is open"), as the checker's ``verification`` finding reads it. It had been
    identify(Agent) ← on(ring, peg), make(Agent), verify(Agent)."""
    return verification(v, p.verification_verbs) is not None


def _again(v: Any) -> bool:
    return any(c.dep_ == "advmod" and c.lower_ in ("again", "repeatedly") for c in v.children)


def _for_each_thing(v: Any) -> bool:
    """``v`` is done "for all rings", "for each ring", "for the remaining rings", "for the rest" (also
    when the parse hangs the phrase on what is done: "does the following for each ring")."""
    done = [g for c in v.children if c.dep_ == "dobj" and c.lower_ in _DONE_AGAIN for g in c.children]
    for c in [*v.children, *done]:
        if c.dep_ == "prep" and c.lower_ == "for":
            obj = next((g for g in c.children if g.dep_ == "pobj"), None)
            words = {w.lower_ for w in obj.children if w.i < obj.i} if obj is not None else set()
            if obj is not None and (
                obj.lower_ == "rest"
                or words & {"all", "each", "every"}
                # "the remaining rings", not "the other ring" (does the same to one more thing)
                or (words & {"remaining", "other", "next"} and obj.tag_ in ("NNS", "NNPS"))
            ):
                return True
    return False


_ON_TO = frozenset({"proceed", "pass", "turn", "switch", "advance", "skip"})


def _on_to_the_next(v: Any, lemma: str, prt: str | None, arg0: NounRef | None, p: DomainProfile) -> bool:
    """``v`` turns to the next thing to work on, not to a place: "moves (goes) on to the next ring",
    "proceeds to the next point", "skip to the next one". Without "on", only a verb no arm does
    with its body ("proceed", "switch", ...) and no arm as its doer: "the arm moves to the next peg"
    stays a move."""
    if lemma not in p.actions.get("move", ()) and lemma not in _ON_TO:
        return False
    if prt != "on" and (lemma not in _ON_TO or (arg0 is not None and arg0.is_arm)):
        return False
    for c in v.children:
        if c.dep_ == "prep" and c.lower_ in ("to", "onto", "with"):
            obj = next((g for g in c.children if g.dep_ == "pobj"), None)
            if (
                obj is not None
                and obj.lemma_.lower() not in p.arm_nouns
                and any(g.dep_ == "amod" and g.lower_ in ("next", "following") for g in obj.children)
            ):
                return True
    return False


def _step_letter(t: Any) -> bool:
    """A step's letter label: "a" of "step a", "(b)", "c)"."""
    return len(t.text) == 1 and "a" <= t.lower_ <= "h" and t.dep_ in ("dobj", "pobj", "nummod", "appos", "npadvmod")


def _to_a_step(v: Any) -> bool:
    """``v`` goes "to step 2" (its to-phrase names a numbered step, or the first one)."""
    # "goes back to ...": the parser may hang the to-phrase on "back"
    backs = [c for c in v.children if c.dep_ in ("advmod", "prt") and c.lower_ == "back"]
    for c in [*v.children, *(g for b in backs for g in b.children)]:
        step = (
            next((g for g in c.children if g.dep_ == "pobj"), None) if c.dep_ == "prep" and c.lower_ == "to" else None
        )
        if step is None and c.lower_ in ("step", "state", "stage") and any(g.lower_ == "to" for g in c.children):
            step = c  # the parser read "to step 3" as an infinitive
        if (
            step is not None
            and step.lower_ in ("step", "state", "stage")
            and any(g.like_num or _step_letter(g) for g in step.children)
        ):
            return True  # "to step 2", "to step a", "to step (b)", "to state 1" (of a state machine)
        if step is not None and _step_letter(step) and step.i + 1 < len(step.doc) and step.doc[step.i + 1].text == ")":
            return True  # "goes back to a)": the label of a step of a lettered list
        if (
            step is not None
            and step.like_num
            and not list(step.children)
            and (backs or v.lemma_.lower() in ("return", "jump", "loop"))
        ):
            return True  # "go back to 1", "return to 2": a step of a numbered list, by its number
        # "goes back to the first step", "to the beginning", "to the start"
        if step is not None and (
            (step.lower_ == "step" and any(g.lower_ in ("first", "1st", "initial") for g in step.children))
            or step.lower_ in ("beginning", "start")
        ):
            return True
    return False


def _arm_or_instrument(t: Any, profile: DomainProfile) -> bool:
    """Whether the noun ``t`` names an arm or an instrument ("the arm", "the gripper")."""
    lemma = t.lemma_.lower()
    return lemma in profile.arm_nouns or profile.instrument(lemma) is not None


def _instruments_read_as_adjectives(doc: Any, profile: DomainProfile) -> list[int]:
    """ "The gripper/JJ closest/nsubj to that ring moves to it": before a superlative or comparative
    with "to", the tagger read the instrument as an adjective of it, so the sentence had no subject
    (and was a scene, or lost its move). So did a bare instrument in notes without articles ("Arm 1
    has gripper/VBN", "Gripper/JJ places ring"), and a plural-only one read as a verb ("Cadiere
    forceps/VBZ"). Such a sentence is parsed with "arm" in the instrument's place
    (``_reparsed_with_arms``), which the parser reads as the noun it is."""
    return [
        t.i
        for t in doc
        if (
            t.tag_ == "JJ"
            and _arm_or_instrument(t, profile)
            and t.head.i == t.i + 1
            and t.head.tag_ in ("JJS", "JJR")
            and t.i + 2 < len(doc)
            and doc[t.i + 2].lower_ in ("to", "from")
        )
        # a bare instrument in notes written without articles: "Arm 1 has gripper/VBN",
        # "Gripper/JJ places ring": the arm had no instrument, the step no subject
        or (
            (t.tag_ in ("VBN", "VBD") or (t.tag_ == "JJ" and t.i == 0))
            and _arm_or_instrument(t, profile)
            and not (t.i > 0 and doc[t.i - 1].pos_ in ("DET", "NUM"))
            # ("Gripper arm nearest to the point: go ...": the instrument names the arm after it)
            and not (t.i + 1 < len(doc) and doc[t.i + 1].lower_ in profile.arm_nouns and doc[t.i + 1].pos_ == "NOUN")
        )
        # "Left arm: Cadiere forceps": a plural-only instrument read as a verb ("forceps/VBZ")
        or (t.tag_.startswith("VB") and t.lower_ in profile.pair_nouns and _arm_or_instrument(t, profile))
    ]


def _reparsed_with_arms(nlp: Any, doc: Any, nouns: Container[int]) -> Any:
    """``doc`` parsed with "arm" for each token in ``nouns``; its words, and the nouns' own lemmas,
    are kept."""
    from spacy.tokens import Doc

    words = ["arm" if t.i in nouns else t.text for t in doc]
    doc2 = nlp(Doc(nlp.vocab, words=words, spaces=[bool(t.whitespace_) for t in doc]))
    pos = ["NOUN" if t.i in nouns else t.pos_ for t in doc2]
    tags = ["NN" if t.i in nouns else t.tag_ for t in doc2]
    lemmas = [doc[t.i].lower_ if t.i in nouns else t.lemma_ for t in doc2]
    return _with_tree(doc, ([t.head.i for t in doc2], [t.dep_ for t in doc2], pos, tags, lemmas), doc2)


def _modifier_repairs(doc: Any, profile: DomainProfile) -> set[int]:
    """Adjectives the parser made the predicate of a subject they only modify: "The arm nearest
    to the ring grasps it" (nearest/ROOT, grasps/advcl). Re-parsed with "next" in their place."""
    out: set[int] = set()
    for t in doc:
        if t.pos_ != "ADJ" or t.dep_ not in ("ROOT", "conj") or t.i == 0 or t.i + 1 >= len(doc):
            continue
        subj = doc[t.i - 1]
        if not (
            _arm_or_instrument(subj, profile)
            and subj.dep_ == "nsubj"
            and subj.head.i == t.i
            and doc[t.i + 1].lower_ == "to"
        ):
            continue
        # its verb hangs under it, or beside it ("..., and the arm closest to it reaches it")
        near = [*t.children, *(c for c in t.head.children if c.i > t.i and t.dep_ == "conj")]
        # (or a verb the tagger read as a noun: "Then, the arm nearest to that point moves/NNS there")
        forms = _verb_forms(profile)
        if any(
            (c.tag_ in ("VBZ", "VBP") or (c.tag_ == "NNS" and c.lower_ in forms))
            and c.dep_ in ("advcl", "ccomp", "conj")
            for c in near
        ):
            out.add(t.i)
    return out


def _in_free_relative(t: Any) -> bool:
    """``t`` is the noun of a place phrase of a free relative's predicate ("whichever arm is closer
    to *the ring*"): up through prepositions and adjectives to a verb whose subject is "whichever"."""
    cur = t
    for _ in range(4):
        if cur.dep_ not in ("pobj", "prep", "acomp", "advmod", "amod") or cur.head.i == cur.i:
            return False
        cur = cur.head
        if cur.pos_ in ("VERB", "AUX"):
            return any(
                c.dep_ == "nsubj" and any(g.lower_ in ("whichever", "whatever") for g in c.children)
                for c in cur.children
            )
    return False


def _modifies_arm(t: Any, profile: DomainProfile) -> bool:
    """``t`` is the noun of a place phrase that modifies an arm or instrument ("the arm closest to
    the ring", "the gripper near the peg"): up through prepositions and adjectives to it."""
    cur = t
    for _ in range(4):
        if cur.dep_ not in ("pobj", "prep", "amod", "advmod") or cur.head.i == cur.i:
            return False
        cur = cur.head
        if cur.pos_ in ("NOUN", "PROPN"):
            return _arm_or_instrument(cur, profile)
    return False


def _superlative_preps(doc: Any, profile: DomainProfile) -> set[int]:
    """ "The arm nearest the point reaches it": a superlative used as a preposition, which the parser
    makes a mess of (the point becomes the subject). Re-parsed with "near" in its place."""
    out: set[int] = set()
    for t in doc:
        if t.lower_ not in ("nearest", "closest") or t.i == 0 or t.i + 1 >= len(doc):
            continue
        if _arm_or_instrument(doc[t.i - 1], profile) and doc[t.i + 1].pos_ == "DET":
            out.add(t.i)
    return out


_SUBORDINATORS = frozenset(
    {"until", "if", "once", "when", "while", "whilst", "unless", "because", "before", "after", "as"}
)


def _verbless_clause(
    doc: Any, t: Any, profile: DomainProfile, after_plural: bool = False, verbs: Container[int] = ()
) -> bool:
    """``t`` follows a singular noun (a plural one with ``after_plural``), or an adverb after one
    ("the gripper carefully waits"), and nothing from the last comma/semicolon to the end is a
    finite verb (``verbs``: tokens already repaired to one). An arm or instrument word counts as the
    noun even when the tagger made it an adjective ("The second gripper/JJ moves/NNS to the peg")."""
    k = t.i - 1
    if k > 0 and doc[k].tag_ == "RB" and doc[k].lower_.endswith("ly"):
        k -= 1
    prev = doc[k]
    noun = prev.pos_ in ("NOUN", "PROPN") or (prev.tag_ == "JJ" and _arm_or_instrument(prev, profile))
    if not noun or (prev.tag_ in ("NNS", "NNPS")) != after_plural:
        return False
    nxt = doc[t.i + 1] if t.i + 1 < len(doc) else None
    if nxt is not None and nxt.pos_ not in ("DET", "ADP", "PRON", "ADV", "PART", "PUNCT", "NUM", "ADJ", "SCONJ"):
        return False
    start = max([k + 1 for k in range(t.i) if doc[k].text in (",", ";", ":")], default=0)
    # up to the next semicolon or subordinate clause: "the camera moves; if it is visible, ...",
    # "the camera moves until the ring is visible": the "is" is the other clause's
    end = next((k for k in range(t.i + 1, len(doc)) if doc[k].text == ";" or doc[k].lower_ in _SUBORDINATORS), len(doc))
    return not any(
        w.i in verbs
        or (w.pos_ in ("VERB", "AUX") and w.tag_ in ("VBZ", "VBP", "VBD", "MD"))
        # a plural's verb tagged as a base form, with its subject: "The gripper arms return/VB to ..."
        or (w.tag_ == "VB" and any(c.dep_ == "nsubj" for c in w.children))
        for w in doc[start:end]
        if w.i != t.i
    )


def parse_text(nlp: Any, text: str, profile: DomainProfile, doc: Any = None, names: ArmNames = ()) -> ParsedSentence:
    """Parse one sentence (``doc``: its parse of :func:`parser_input`, when already batched;
    ``names``: the names the setup gives its arms)."""
    norm, offsets, remark = parser_input(text, profile, names)
    if doc is None:
        doc = nlp(norm)
    gap = _gapped_verb(doc, profile)
    if gap is not None:
        norm, offsets = _rewritten(norm, offsets, [gap])
        doc = nlp(norm)
    gaps = _copula_gaps(doc, profile)
    copulas = tuple(_copula_fix(text, offsets, gap) for gap in gaps)
    if gaps:
        norm, offsets = _rewritten(norm, offsets, [(at, at, f" {verb}") for _a, at, _b, verb in gaps])
        doc = nlp(norm)
    heading = _heading_over_step(doc, profile)
    if heading:
        norm, offsets = _rewritten(norm, offsets, [(0, heading, "")])
        doc = nlp(norm)
    bare = _bare_objects(doc, profile)
    if bare:
        norm, offsets = _rewritten(norm, offsets, bare)
        doc = nlp(norm)
    nouns = _instruments_read_as_adjectives(doc, profile)
    if nouns:
        doc = _reparsed_with_arms(nlp, doc, nouns)
    fixes = _repairs(doc, profile)
    modifiers = _modifier_repairs(doc, profile)
    nearest = _superlative_preps(doc, profile)
    if fixes or modifiers or nearest:
        from spacy.tokens import Doc

        words = [t.text for t in doc]
        spaces = [bool(t.whitespace_) for t in doc]
        subst = list(words)
        for i in nouns:
            subst[i] = "arm"  # as _reparsed_with_arms
        for i in modifiers:
            subst[i] = "next"
        for i in nearest:
            subst[i] = "near"  # its re-parse's word class too: a preposition
        for verb, plural in (("grasps", "grasp"), ("opens", "open"), ("moves", "move")):
            # a verb the parser knows in its place; "The second gripper grasps." is still read as
            # a noun phrase (so is "lifts"), "opens" is not; after a plural, its plural form, of
            # which only "move" is read as the verb of "Both gripper arms move to their ..."
            for i in fixes:
                subst[i] = verb.capitalize()[:-1] if i == 0 else plural if doc[i].tag_ == "NN" else verb
            doc2 = nlp(Doc(nlp.vocab, words=subst, spaces=spaces))
            if all(doc2[i].tag_.startswith("VB") and doc2[i].dep_ != "amod" for i in fixes):
                break
        # the repaired verbs are verbs; a repaired modifier keeps its own word class
        lemmas = [fixes.get(t.i, t.lemma_) if t.i not in modifiers else doc[t.i].lemma_ for t in doc2]
        tags = [
            t.tag_ if t.i not in fixes else ("VB" if t.i == 0 else "VBP" if doc[t.i].tag_ == "NN" else "VBZ")
            for t in doc2
        ]
        pos = [t.pos_ if t.i not in fixes else "VERB" for t in doc2]
        for i in modifiers:
            tags[i], pos[i] = doc[i].tag_, doc[i].pos_
        for i in nouns:
            tags[i], pos[i], lemmas[i] = "NN", "NOUN", doc[i].lemma_
        heads = [t.head.i for t in doc2]
        for i in fixes:
            t = doc2[i]
            if t.dep_ == "conj" and t.head.pos_ in ("NOUN", "PROPN") and t.head.dep_ == "dobj":
                heads[i] = t.head.head.i  # "releases the needle and retracts": a verb joined to the verb
                cc = doc2[i - 1]
                if cc.dep_ == "cc" and cc.head.i == t.head.i:
                    heads[cc.i] = heads[i]  # and its "and" with it, as the parser hangs one
        doc = _with_tree(doc, (heads, [t.dep_ for t in doc2], pos, tags, lemmas), doc2)
    doc = _regrafted(doc, profile)
    return ParsedSentence(text, norm, offsets, doc, remark, copulas)


# what may follow a state's noun when its verb is left out: "the ROI visible", "the ring on a peg",
# "the ROI still hidden", "the peg out of reach"
_STATE_WORDS = frozenset({"on", "in", "at", "off", "out", "close", "near", "far", "above", "under", "inside", "within"})


def _copula_gaps(doc: Any, profile: DomainProfile) -> list[tuple[int, int, int, str]]:
    """ "until the ROI visible or the maximum force reached", "if ROI hidden:", "If the ring on a
    peg, ...": a state of a condition or a loop written without its verb, which the parser reads
    with it ("until the ROI is visible ..."): each as (where the state starts, where its verb goes,
    where it ends, "is" or "are"), in parser-input chars. Parsed as written, the condition had
    been ``roi`` or ``hide(roi)`` and the step a scene. The checker names each (``missing-verb``)."""
    markers = {w for w in profile.connector_phrases("condition", "loop") if " " not in w}
    out: list[tuple[int, int, int, str]] = []
    for t in doc:
        if t.lower_ not in markers or t.pos_ not in ("SCONJ", "ADP", "ADV"):
            continue
        until = t.lower_ in ("until", "till")
        end = t.i + 1
        while end < len(doc) and doc[end].lower_ not in markers:
            if doc[end].text in (",", ";", ":", ".", "!", "?") and not (until and _list_goes_on(doc, end)):
                break
            end += 1
        start = t.i + 1
        # (a limit named alone only where no state of the list has its verb: "until the maximum
        # height or force is reached" shares it)
        limits = until and not any(w.pos_ in ("VERB", "AUX") for w in doc[start:end])
        for j in range(start, end + 1):
            joined = (
                j < end
                and doc[j].lower_ in ("or", "and")
                and j + 1 < end
                and doc[j + 1].pos_ in ("DET", "NOUN", "PROPN")
            ) or (j < end and doc[j].text == ",")
            if j == end or joined:
                gap = _copula_gap(doc[start:j]) or (_bare_limit(doc[start:j], profile) if limits else None)
                if gap is not None:
                    out.append(gap)
                start = j + 1
    return out


def _list_goes_on(doc: Any, comma: int) -> bool:
    """The comma at ``comma`` joins one more state of an until's list written without verbs: "until
    max height, max force, or ROI visible" (a noun phrase, or "or" and one, follows it)."""
    k = comma + 1
    if k < len(doc) and doc[k].lower_ in ("or", "and"):
        k += 1
    return (
        k < len(doc)
        and doc[k].pos_ in ("DET", "NOUN", "PROPN", "ADJ")
        and not any(w.pos_ in ("VERB", "AUX") for w in doc[comma + 1 : _next_stop(doc, comma + 1)])
    )


def _next_stop(doc: Any, start: int) -> int:
    """The index of the first punctuation mark at or after ``start`` (or the end)."""
    return next((w.i for w in doc[start:] if w.text in (",", ";", ":", ".", "!", "?")), len(doc))


def _bare_limit(span: Any, profile: DomainProfile) -> tuple[int, int, int, str] | None:
    """ "until max height", "until the maximum force", "until the height limit": a limit named with
    no verb, read as "... is reached" (it had been roi, the last noun of the list)."""
    words = [w for w in span if w.pos_ != "DET"]
    if len(words) != 2 or words[1].pos_ not in ("NOUN", "PROPN"):
        return None
    first, head = words
    if first.lower_ not in profile.threshold_adjectives and head.lemma_.lower() != "limit":
        return None
    return span[0].idx, head.idx + len(head.text), span[-1].idx + len(span[-1].text), "is reached"


def _copula_fix(text: str, offsets: tuple[int, ...], gap: tuple[int, int, int, str]) -> tuple[int, int, str]:
    """A :func:`_copula_gaps` gap as the checker shows it: its span in the sentence as written, and
    the state with its verb in the writer's own words ("ring close to arm 1" -> "ring is close to
    arm 1", not the parser's "the first arm")."""
    a, at, b, verb = gap
    start, cut, end = offsets[a], offsets[at - 1] + 1, offsets[b - 1] + 1
    return start, end, " ".join([*text[start:cut].split(), verb, *text[cut:end].split()])


def _copula_gap(span: Any) -> tuple[int, int, int, str] | None:
    """The state of one piece of a condition, when it has no verb: see :func:`_copula_gaps`."""

    def mistagged(w: Any) -> bool:
        # "if ring close to arm 1": "ring" read as the -ing form of "re"; a true one ("until
        # reaching the peg") has no state word after it
        nxt = w.doc[w.i + 1] if w.i + 1 < len(w.doc) else None
        prev = w.doc[w.i - 1] if w.i > 0 else None
        if (
            w.tag_ == "VBP"
            and prev is not None
            and prev.tag_ == "NN"
            and nxt is not None
            and nxt.lower_ in _STATE_WORDS
        ):
            return True  # "if the target peg/VBP out of reach": a compound's head read as a verb of a singular
        if w.pos_ == "X" and prev is not None and prev.tag_ == "NN":
            # "if target peg far from gripper": the head of a compound the tagger could not place
            # (XX), before a state word
            return nxt is not None and (nxt.tag_ in ("JJ", "VBN") or nxt.lower_ in _STATE_WORDS)
        return w.tag_ == "VBG" and nxt is not None and (nxt.tag_ in ("JJ", "VBN") or nxt.lower_ in _STATE_WORDS)

    if len(span) < 2 or any(
        w.pos_ == "AUX" or (w.tag_ in ("VB", "VBZ", "VBP", "MD", "VBG") and not mistagged(w)) for w in span
    ):
        return None
    noun = None
    for k, w in enumerate(span):
        if w.pos_ in ("NOUN", "PROPN", "PRON") or mistagged(w):
            noun = k
        elif w.pos_ not in ("DET", "ADJ", "NUM"):
            break
    if noun is None or noun + 1 >= len(span):
        return None
    k = noun + 1
    while k + 1 < len(span) and span[k].lower_ in ("still", "now", "not", "no", "yet"):
        k += 1  # "the ROI still hidden", "ROI still not visible", "ROI not yet visible"
    pred = span[k]
    if not (pred.tag_ in ("JJ", "VBN", "VBD") or pred.lower_ in _STATE_WORDS):
        return None
    head = span[noun]
    verb = "are" if head.tag_ in ("NNS", "NNPS") else "is"
    return span[0].idx, head.idx + len(head.text), span[-1].idx + len(span[-1].text), verb


_OPENERS = _SUBORDINATORS | {"whenever", "in", "provided", "given", "assuming"}


def _gapped_verb(doc: Any, profile: DomainProfile) -> tuple[int, int, str] | None:
    """ "The camera locates a ring, then its target peg", "... and then its target peg": the second
    object is a step of its own, done after the first, with the verb left out. The parser hung
    "its target peg" on the verb as a loose noun phrase (npadvmod, conj), so the peg was lost or
    joined to the ring (``○ (identify(ring) ∧ identify(peg))``). Returns the verb to write in after
    "then" (``_rewritten``'s insertion), so the sentence reads "..., then locates its target peg".
    Only a verb in the present or the imperative, with no auxiliary: the copy is checked as it is."""
    for t in doc:
        verb = t.head
        if t.dep_ == "appos" and verb.dep_ == "nsubj":
            verb = verb.head  # "The camera first locates a ring, then the peg ...": hung on "camera"
        then = next((c for c in t.children if c.dep_ == "advmod" and c.lower_ == "then" and c.i < t.i), None)
        if (
            then is None
            or t.pos_ not in ("NOUN", "PROPN")
            or _arm_or_instrument(t, profile)  # "grasps the ring, then the second arm": its subject
            or t.dep_ not in ("npadvmod", "conj", "appos", "dobj", "dep")
            or verb.pos_ != "VERB"
            or verb.tag_ not in ("VB", "VBZ", "VBP")
            or verb.i > then.i
            or any(c.dep_ in ("aux", "auxpass", "neg") for c in verb.children)
            or not any(c.dep_ == "dobj" and c.i < then.i for c in verb.children)
        ):
            continue
        start = doc[then.i + 1].idx
        return start, start, verb.lower_ + " "
    return None


# nouns of a heading ("Transfer phase", "Grasp test"), besides the profile's repeat_objects
# ("Release procedure"): not the bare object of a step
_HEADING_NOUNS = frozenset(
    {
        "phase",
        "stage",
        "part",
        "section",
        "mode",
        "overview",
        "summary",
        "test",
        "trial",
        "description",
        "preparation",
        "method",
        "protocol",
        "strategy",
        "technique",
        "approach",
        "workflow",
        "plan",
        "instruction",
        "checklist",
        "note",
        "example",
        "experiment",
        "exercise",
        "training",
        "time",
    }
)


def _heading_over_step(doc: Any, profile: DomainProfile) -> int:
    """Where the step starts after a heading on its line ("Transfer phase: grasp the ring", "State
    1 (FIND): the camera finds a ring"), or 0 when the line opens with no such heading. Parsed with
    the heading, the step was hung under its noun (as "phase to grasp the ring": the line had no
    step), or its subject was lost ("if the ring is close to PSM1, PSM1 reaches it" had lost its
    PSM1). The parser reads the step without it, as it reads a remark without its label; the words
    as written are what is checked. A label that names who acts ("camera: find a ring"), the robot,
    a description ("Goal:") or a connector ("Then:", "Otherwise:") is no such heading."""
    mark = step_label_mark(doc)
    if mark is None or not any(t.pos_ in ("VERB", "AUX") for t in doc[mark + 1 :]):
        return 0
    label = doc[:mark]
    words = " ".join(t.lower_ for t in label)
    # "Adjust: if the ROI is not visible, the gripper moves ...": a one-word phase name over a step
    # that says who acts (it had been a step of its own, ``place(Agent)``); not "Repeat:"
    verb_label = (
        len(label) == 1
        and label[0].pos_ == "VERB"
        and profile.canonical_verb(label[0].lemma_) != "repeat"
        and any(t.dep_ in ("nsubj", "nsubjpass") and names_agent(t, profile) for t in doc[mark + 1 :])
    )
    if (
        not (verb_label or any(t.pos_ in ("NOUN", "PROPN", "NUM") for t in label))
        or words in profile.scene_labels
        or any(
            names_agent(t, profile) or t.lemma_.lower() in profile.robot_nouns or t.lower_ in profile.temporal_advmods
            for t in label
        )
        or any(re.search(rf"\b{re.escape(c)}\b", words) for c in profile.connector_phrases())
    ):
        return 0
    return int(doc[mark + 1].idx)


def _bare_objects(doc: Any, profile: DomainProfile) -> list[tuple[int, int, str]]:
    """ "Camera identifies ring", "Gripper places ring on target peg", "Grasp ring with gripper":
    in notes written without articles the parser reads the verb and its object as one noun
    phrase ("identifies ring", like "camera identifies" a noun), so the sentence had no step and
    was a scene. Where a sentence's root is no verb, an action verb of the profile (its third
    person, or its base form first in the sentence or after a plural) followed by a bare noun gets
    "the" written in before that noun (``_rewritten``'s insertions), which the parser reads as the
    verb and its object. So does a base form that opens a step of a list the parser read as a noun
    ("reach point, grasp tissue", "camera: select grasping point"), whatever the root. The words
    as written are what is checked."""
    if doc[-1].text == ":":
        return []  # (not a heading: "Grasp phase:")
    verbal_root = any(t.dep_ == "ROOT" and t.pos_ in ("VERB", "AUX") for t in doc)
    forms = _verb_forms(profile)
    out: list[tuple[int, int, str]] = []
    for t in doc[:-1]:
        low, nxt = t.lower_, doc[t.i + 1]
        prev = doc[t.i - 1] if t.i > 0 else None
        if low in profile.verb_to_action and t.pos_ != "VERB" and prev is not None and prev.text in (",", ";", ":"):
            ok = True  # "..., grasp tissue", "camera: select grasping point"
        elif verbal_root:
            continue
        elif low in forms:
            ok = prev is not None and prev.pos_ in ("NOUN", "PROPN", "ADJ") and prev.tag_ not in ("NNS", "NNPS")
        elif low in profile.verb_to_action:
            ok = prev is None or prev.tag_ in ("NNS", "NNPS")  # "Grasp ring", "Arms open grippers"
        else:
            continue
        if (
            ok
            and t.dep_ != "ROOT"
            and nxt.pos_ in ("NOUN", "PROPN", "ADJ", "VERB")
            and nxt.lower_ not in forms
            and not any(c.dep_ in ("det", "poss") for c in nxt.head.children if c.i > t.i)
            # a heading names a part of the text, not a thing: "Transfer phase", "Release procedure"
            and not any(
                w.lemma_.lower() in _HEADING_NOUNS or w.lemma_.lower() in profile.repeat_objects for w in doc[t.i + 1 :]
            )
        ):
            out.append((nxt.idx, nxt.idx, "the "))
    return out


# a parse's tree as lists by token: heads, deps, pos, tags, lemmas
_Tree = tuple[list[int], list[str], list[str], list[str], list[str]]


def _tree(doc: Any) -> _Tree:
    return (
        [t.head.i for t in doc],
        [t.dep_ for t in doc],
        [t.pos_ for t in doc],
        [t.tag_ for t in doc],
        [t.lemma_ for t in doc],
    )


def _with_tree(doc: Any, tree: _Tree, morphs_of: Any = None) -> Any:
    """``doc``'s words with another tree (and the morphology of ``morphs_of``, ``doc`` by default).
    A repair moves several heads at once, so it builds a new ``Doc`` from lists rather than setting
    ``Token.head`` one token at a time."""
    from spacy.tokens import Doc

    heads, deps, pos, tags, lemmas = tree
    return Doc(
        doc.vocab,
        words=[t.text for t in doc],
        spaces=[bool(t.whitespace_) for t in doc],
        heads=heads,
        deps=deps,
        pos=pos,
        tags=tags,
        lemmas=lemmas,
        morphs=[str(t.morph) for t in (doc if morphs_of is None else morphs_of)],
    )


def _regrafted(doc: Any, profile: DomainProfile) -> Any:
    """The parse with the garden paths below hung as the sentence reads."""
    # the relative clause before the opening clause: under one ("If the ring is visible, the arm
    # that holds the ring moves ..."), its main verb is then the one _subordinate_root roots on
    for surgery in (
        _inverted_verb,
        _instrument_name,
        _adjective_subject,
        _relative_subject,
        _participle_subject,
        _joined_subject,
        _free_relative_subject,
        _subordinate_root,
        _let_thing_fall,
        _comma_clause,
        _noun_read_as_clause,
        _one_of_them,
        _together_with,
        _gerund_kept_on,
        _gerund_gone_on,
        _object_conjunct,
        _labelled_step_under_its_label,
        _verb_joined_to_a_noun,
        _let_go_split,
        _same_as,
        _destination_of_the_carrier,
        _modifier_conjunct,
        _subject_read_as_conjunct,
        _relative_conjunct,
        _state_joined_to_its_clause,
        _then_step,
        _then_after_a_clause,
        _loose_object,
        _second_destination,
    ):
        tree = surgery(doc, profile)
        if tree is not None:
            doc = _with_tree(doc, tree)
    return doc


def _object_conjunct(doc: Any, profile: DomainProfile) -> _Tree | None:
    """ "Using the camera, locate a ring and the peg it must go to": the parser joined "the peg" to
    the verb, not to its object, and the peg was not located. A noun joined to a verb after the
    verb's object (by "and" or "or") is joined to the object."""
    for t in doc:
        verb = t.head
        if t.dep_ != "conj" or t.pos_ not in ("NOUN", "PROPN") or verb.pos_ != "VERB":
            continue
        obj = next((c for c in verb.children if c.dep_ == "dobj" and c.i < t.i), None)
        cc = next((c for c in verb.children if c.dep_ == "cc" and obj is not None and obj.i < c.i < t.i), None)
        if obj is None or cc is None:
            continue
        heads, deps, pos, tags, lemmas = _tree(doc)
        heads[t.i] = heads[cc.i] = obj.i
        return heads, deps, pos, tags, lemmas
    return None


def _labelled_step_under_its_label(doc: Any, profile: DomainProfile) -> _Tree | None:
    """ "Gripper: if the target peg is not close, transfer the ring to the other arm": the parser
    rooted the sentence on the label, the step a clause under it (acl), and it was a scene. The verb
    after a doer's label, under the label, is the step: the root, the label hung on it."""
    mark = step_label_mark(doc)
    root = next((t for t in doc if t.dep_ == "ROOT"), None)
    if mark is None or root is None or root.i >= mark or not names_agent(root, profile):
        return None
    verb = next((c for c in root.children if c.i > mark and c.tag_ == "VB" and c.dep_ in ("acl", "relcl", "dep")), None)
    if verb is None:
        return None
    heads, deps, pos, tags, lemmas = _tree(doc)
    heads[verb.i], deps[verb.i] = verb.i, "ROOT"
    heads[root.i], deps[root.i] = verb.i, "dep"
    for t in doc:
        if t.head.i == root.i and t.i > mark and t.i != verb.i and t.dep_ == "punct":
            heads[t.i] = verb.i  # the full stop goes with the step
    return heads, deps, pos, tags, lemmas


def _verb_joined_to_a_noun(doc: Any, profile: DomainProfile) -> _Tree | None:
    """ "The closest gripper then goes to the ring and grabs it": the parser joined "grabs" to "the
    ring", and the grasp was lost. A finite verb joined by "and" to the object of a verb (or of its
    preposition) is joined to that verb."""
    for t in doc:
        noun = t.head
        if t.dep_ != "conj" or t.tag_ not in ("VBZ", "VBP") or noun.pos_ not in ("NOUN", "PROPN", "PRON"):
            continue
        verb = noun.head.head if noun.dep_ == "pobj" and noun.head.dep_ == "prep" else noun.head
        if noun.dep_ not in ("dobj", "pobj") or verb.pos_ != "VERB" or verb.i > t.i:
            continue
        heads, deps, pos, tags, lemmas = _tree(doc)
        heads[t.i] = verb.i
        cc = next((c for c in noun.children if c.dep_ == "cc" and c.i < t.i), None)
        if cc is not None:
            heads[cc.i] = verb.i
        return heads, deps, pos, tags, lemmas
    return None


def _same_as(doc: Any, profile: DomainProfile) -> _Tree | None:
    """ "The arm on the same side as the ring reaches it": the parser read "as the ring reaches it"
    as a clause ("as" its mark) under the arm, the sentence's root, and the step was lost (a scene).
    The "as" of "the same ... as" compares the noun after it; the verb is the arm's."""
    for t in doc:
        verb = t.head
        root = verb.head
        if t.lower_ != "as" or t.dep_ != "mark" or verb.dep_ != "advcl" or root.dep_ != "ROOT":
            continue
        same = next(
            (n for n in doc[root.i : t.i] if n.pos_ == "NOUN" and any(c.lower_ == "same" for c in n.children)), None
        )
        subj = next((c for c in verb.children if c.dep_ == "nsubj" and c.i > t.i), None)
        if same is None or subj is None or root.pos_ != "NOUN" or not _arm_or_instrument(root, profile):
            continue
        heads, deps, pos, tags, lemmas = _tree(doc)
        heads[verb.i], deps[verb.i] = verb.i, "ROOT"
        heads[root.i], deps[root.i] = verb.i, "nsubj"
        heads[t.i], deps[t.i], pos[t.i], tags[t.i] = same.i, "prep", "ADP", "IN"
        heads[subj.i], deps[subj.i] = t.i, "pobj"
        for c in root.children:
            if c.is_punct and c.i > verb.i:
                heads[c.i] = verb.i
        return heads, deps, pos, tags, lemmas
    return None


def _let_go_split(doc: Any, profile: DomainProfile) -> _Tree | None:
    """ "the second arm takes the ring and the first arm lets go of it": the parser joined "go" to
    the first verb, and "lets" became a verb of its own (release(first_arm) of nothing, and a move
    of the second arm). A "go" right after "let" is that let's, as "lets go of" is parsed alone."""
    for t in doc:
        let = doc[t.i - 1] if t.i > 0 else None
        if (
            t.lower_ != "go"
            or let is None
            or let.lemma_.lower() != "let"
            or t.head.i == let.i
            or let.head.i == t.i  # ("... and lets go": "lets" hangs on "go", read right)
            or t.dep_ not in ("conj", "dep", "ccomp", "advcl")
        ):
            continue
        heads, deps, pos, tags, lemmas = _tree(doc)
        heads[t.i], deps[t.i] = let.i, "xcomp"
        return heads, deps, pos, tags, lemmas
    return None


_HOLDING = frozenset({"hold", "carry", "have", "grip", "grasp", "keep"})


def _destination_of_the_carrier(doc: Any, profile: DomainProfile) -> _Tree | None:
    """ "guides the arm holding the ring to the target peg", "moves the arm that holds the ring to the
    peg": the parser hung "to the target peg" on "holding" (the ring held toward the peg), and the
    move had no place (move(Agent)). The place of a verb of holding, on the object of a verb of
    motion that has no place of its own, is the motion's."""
    motion = set(profile.actions.get("move", ())) | {"guide", "steer", "bring", "drive", "direct", "send"}
    for t in doc:
        hold = t.head
        if t.dep_ != "prep" or t.lower_ not in profile.goal_preps or hold.dep_ not in ("acl", "relcl"):
            continue
        noun = hold.head
        verb = noun.head
        if (
            hold.lemma_.lower() not in _HOLDING
            or noun.dep_ != "dobj"
            or verb.pos_ != "VERB"
            or verb.lemma_.lower() not in motion
            or any(c.dep_ == "prep" and c.lower_ in profile.goal_preps for c in verb.children)
        ):
            continue
        heads, deps, pos, tags, lemmas = _tree(doc)
        heads[t.i] = verb.i
        return heads, deps, pos, tags, lemmas
    return None


def _subject_read_as_conjunct(doc: Any, profile: DomainProfile) -> _Tree | None:
    """ "until the ring is on the peg or the ROI is visible": the parser joined "the ROI" to "the peg"
    (a second place, on(ring, roi)) and left "is visible" with no subject (visible(peg) too). A noun
    joined to the object of a preposition, right before a verb with no subject of its own, is that
    verb's subject, its clause joined to the clause of the preposition."""
    for t in doc:
        if t.dep_ != "conj" or t.pos_ not in ("NOUN", "PROPN") or t.head.dep_ != "pobj":
            continue
        end = t.right_edge.i + 1
        if end >= len(doc):
            continue
        verb = doc[end]
        if verb.pos_ not in ("AUX", "VERB") or any(c.dep_ in ("nsubj", "nsubjpass", "expl") for c in verb.children):
            continue
        clause = t.head.head.head  # pobj -> prep -> the verb of the first clause
        if clause.pos_ not in ("AUX", "VERB") or clause.i > t.i:
            continue
        cc = next((c for c in t.head.children if c.dep_ == "cc" and c.i < t.i), None)
        heads, deps, pos, tags, lemmas = _tree(doc)
        heads[t.i], deps[t.i] = verb.i, "nsubj"
        heads[verb.i], deps[verb.i] = clause.i, "conj"
        if cc is not None:
            heads[cc.i] = clause.i
        return heads, deps, pos, tags, lemmas
    return None


def _modifier_conjunct(doc: Any, profile: DomainProfile) -> _Tree | None:
    """ "identify ring and target peg" (notes with no articles): the parser read "ring and target" as
    one modifier of "peg", and the ring was not identified. Two bare nouns joined by "and" or "or"
    before the object's noun are the first object and the modifier of the second:
    "ring" the object, "peg" joined to it, "target" its modifier."""
    for obj in doc:
        if obj.dep_ != "dobj" or obj.tag_ != "NN" or any(c.dep_ in ("det", "poss") for c in obj.children):
            continue
        first = next((c for c in obj.children if c.dep_ in ("nmod", "compound") and c.tag_ == "NN"), None)
        if first is None or any(c.dep_ in ("det", "poss") for c in first.children):
            continue
        cc = next((c for c in first.children if c.dep_ == "cc" and c.i == first.i + 1), None)
        mod = next((c for c in first.children if c.dep_ == "conj" and c.i == first.i + 2 == obj.i - 1), None)
        if cc is None or mod is None or mod.tag_ != "NN":
            continue
        heads, deps, pos, tags, lemmas = _tree(doc)
        heads[first.i], deps[first.i] = obj.head.i, "dobj"
        heads[cc.i] = first.i
        heads[obj.i], deps[obj.i] = first.i, "conj"
        heads[mod.i], deps[mod.i] = obj.i, "compound"
        return heads, deps, pos, tags, lemmas
    return None


def _relative_conjunct(doc: Any, profile: DomainProfile) -> _Tree | None:
    """ "The second arm reaches the ring that lies on the peg and grasps/conj-of-lies it", "Move
    the ring over the peg with the arm that holds it and place/conj-of-holds it on the peg": the
    parser joined the next step to the verb of a relative clause on an object, and the step was
    lost (relative verbs describe their noun). A step joined so is the main verb's when the noun
    cannot do it (no arm or instrument), when its form agrees with the main verb and not with the
    relative verb, or when the noun is what the main verb is done with ("with the gripper that
    ...")."""
    for t in doc:
        rel = t.head
        if t.dep_ != "conj" or t.pos_ != "VERB" or rel.dep_ != "relcl" or rel.i > t.i:
            continue
        if profile.canonical_verb(t.lemma_.lower()) is None or any(c.dep_.startswith("nsubj") for c in t.children):
            continue
        if any(c.dep_.startswith("nsubj") and c.tag_ not in ("WDT", "WP") for c in rel.children):
            continue  # "..., after which the gripper reaches the ring and grasps it": the gripper's
        noun = rel.head
        main = next((a for a in noun.ancestors if a.pos_ in ("VERB", "AUX")), None)
        if main is None or noun.dep_.startswith("nsubj") or main.i > noun.i:
            continue
        agrees = t.tag_ != rel.tag_ and (t.tag_ == main.tag_ or {t.tag_, main.tag_} == {"VB", "VBP"})
        tool = noun.dep_ == "pobj" and noun.head.lower_ in ("with", "using")
        if _arm_or_instrument(noun, profile) and not agrees and not tool:
            continue
        heads, deps, pos, tags, lemmas = _tree(doc)
        heads[t.i] = main.i
        for c in rel.children:
            if c.dep_ == "cc" and rel.i < c.i < t.i:
                heads[c.i] = main.i
        return heads, deps, pos, tags, lemmas
    return None


def _together_with(doc: Any, profile: DomainProfile) -> _Tree | None:
    """ "The camera identifies a ring, together with (along with) its target peg": a second object,
    joined to the first as by "and" (the peg was not identified; "with" had been a manner)."""
    for w in doc:
        lead = doc[w.i - 1] if w.i > 0 else None
        if w.dep_ != "prep" or w.lower_ != "with" or lead is None or lead.lower_ not in ("together", "along"):
            continue
        if lead.dep_ == "advmod" and lead.head.i == w.i:
            attach = w.head  # together/advmod of with/prep of the verb (or of its object)
        elif lead.dep_ == "prep" and w.head.i == lead.i:
            attach = lead.head  # with/prep of along/prep of the object
        else:
            continue
        obj = attach if attach.dep_ == "dobj" else next((c for c in attach.children if c.dep_ == "dobj"), None)
        noun = next((c for c in w.children if c.dep_ == "pobj" and c.pos_ in ("NOUN", "PROPN")), None)
        if obj is None or noun is None or obj.head.pos_ != "VERB" or obj.i > lead.i:
            continue
        heads, deps, pos, tags, lemmas = _tree(doc)
        heads[noun.i], deps[noun.i] = obj.i, "conj"
        heads[lead.i], deps[lead.i] = noun.i, "cc"
        heads[w.i], deps[w.i] = noun.i, "cc"
        return heads, deps, pos, tags, lemmas
    return None


def _one_of_them(doc: Any, profile: DomainProfile) -> _Tree | None:
    """ "selects one of the rings", "identifies each of the rings": the thing acted on is a ring,
    not "one" (``select(third_arm, one)``, which no planner knows). The noun of the of-phrase heads
    the object, in the singular, with "one" ("each") its modifier, as in "selects one ring" (the
    "of" stays under "one", inside the noun phrase)."""
    for t in doc:
        of = next((c for c in t.children if c.dep_ == "prep" and c.lower_ == "of"), None)
        noun = None if of is None else next((c for c in of.children if c.dep_ == "pobj"), None)
        if (
            noun is None
            or t.lower_ not in ("one", "each", "either", "any")
            or t.dep_ not in ("dobj", "pobj")
            or noun.pos_ != "NOUN"
            or noun.tag_ != "NNS"
        ):
            continue
        heads, deps, pos, tags, lemmas = _tree(doc)
        heads[noun.i], deps[noun.i], tags[noun.i] = t.head.i, t.dep_, "NN"
        heads[t.i], deps[t.i] = noun.i, "nummod" if t.tag_ == "CD" else "det"
        return heads, deps, pos, tags, lemmas
    return None


# "After grasping the ring, ...", "Having grasped the ring, ...", "After having reached it, ...": a
# step said as done, in a clause that opens the sentence
_DONE_FIRST = re.compile(
    r"^(?:(?:then|next|now),? )?(?:after(?: having)?|having) (?P<verb>[a-z]+(?:ing|ed))"
    r" (?P<obj>it|them|(?:the|its|this|that) (?:[a-z-]+ ){0,2}?(?P<head>[a-z]+))(?=,)",
    re.IGNORECASE,
)


@dataclass(frozen=True)
class DoneFirst:
    """The step of an opening "After grasping the ring," (``done_first``)."""

    verb: str  # as written: "grasping"
    action: str  # "grasp"
    start: int  # the verb's span in the sentence text
    end: int
    head: str | None  # the object's noun ("ring"), None for a pronoun


def done_first(text: str, profile: DomainProfile) -> DoneFirst | None:
    """The step that an opening "After grasping the ring, ..." ("Having grasped the ring, ...") says
    is done before the sentence's own, or None."""
    m = _DONE_FIRST.match(text)
    if m is None:
        return None
    word = m.group("verb").lower()
    if word.endswith("ing"):
        base = _gerund_base(word, profile)
    else:
        stem = word.removesuffix("ed")
        doubled = stem[:-1] if len(stem) > 2 and stem[-1] == stem[-2] else None
        base = next((c for c in (stem, stem + "e", doubled, word[:-1]) if c and c in profile.verb_to_action), None)
    if base is None:
        return None
    head = m.group("head")
    return DoneFirst(m.group("verb"), profile.verb_to_action[base], *m.span("verb"), head.lower() if head else None)


def _gerund_base(word: str, profile: DomainProfile) -> str | None:
    """The action verb of an -ing form ("lifting" lift, "moving" move, "dragging" drag), if any."""
    stem = word.lower().removesuffix("ing")
    if stem == word.lower():
        return None
    doubled = stem[:-1] if len(stem) > 2 and stem[-1] == stem[-2] else None
    return next((c for c in (stem, stem + "e", doubled) if c and c in profile.verb_to_action), None)


def _gerund_kept_on(doc: Any, profile: DomainProfile) -> _Tree | None:
    """ "it keeps lifting/dobj until ...": the parser made the -ing form the object of "keep", so the
    step was a grasp ("keep" as "hold") of nothing, or of "lifting". The -ing form is the action
    that goes on, as in "keeps lifting the flap"."""
    for t in doc:
        base = _gerund_base(t.text, profile) if t.dep_ == "dobj" else None
        if (
            base is not None
            and t.head.lemma_.lower() in profile.aspectual_verbs
            and t.head.lemma_.lower() not in STOP_VERBS  # "it stops lifting" ends the lift before
            and t.head.i < t.i
            and not any(c.dep_ in ("det", "poss", "amod") for c in t.children)
        ):
            heads, deps, pos, tags, lemmas = _tree(doc)
            deps[t.i], pos[t.i], tags[t.i], lemmas[t.i] = "xcomp", "VERB", "VBG", base
            return heads, deps, pos, tags, lemmas
    return None


def _gerund_gone_on(doc: Any, profile: DomainProfile) -> _Tree | None:
    """ "it carries (goes, keeps) on lifting until ...": with no object after it, the tagger read
    the -ing form as a noun, the object of "on", so the step was a move of "lifting". It is the
    action that goes on (``_begun_by``), as in "carries on lifting the flap"."""
    for t in doc:
        base = _gerund_base(t.text, profile) if t.dep_ == "pobj" and t.tag_ == "NN" else None
        on = t.head
        if base is not None and on.lower_ == "on" and on.head.lemma_.lower() in _GOING_ON and on.head.i < on.i:
            heads, deps, pos, tags, lemmas = _tree(doc)
            deps[t.i], pos[t.i], tags[t.i], lemmas[t.i] = "pcomp", "VERB", "VBG", base
            return heads, deps, pos, tags, lemmas
    return None


def _noun_read_as_clause(doc: Any, profile: DomainProfile) -> _Tree | None:
    """ "The camera identifies the tissue flap": the parser read "the tissue flap/ccomp" as a clause,
    "tissue" its subject, so the camera identified nothing (``identify(third_arm)``); in "grasps
    the tissue/dobj flap/advcl" the grasp was of the tissue. A noun that the tagger calls a noun,
    as the clause of a verb after it, right after a noun that is the clause's subject or the
    verb's object, is the verb's object, and that noun its modifier."""
    for t in doc:
        verb = t.head
        subj = doc[t.i - 1] if t.i > 0 else None
        if (
            t.dep_ in ("ccomp", "advcl", "dep")
            and t.tag_ in ("NN", "NNS")
            and verb.pos_ == "VERB"
            and verb.i < t.i
            and subj is not None
            and subj.pos_ == "NOUN"
            and (
                subj.dep_ == "nsubj"
                and subj.head.i == t.i
                and not any(c.dep_ == "dobj" for c in verb.children)
                or subj.dep_ == "dobj"
                and subj.head.i == verb.i
                and t.dep_ != "ccomp"
                and not any(c.dep_ in ("nsubj", "mark", "aux") for c in t.children)
            )
        ):
            heads, deps, pos, tags, lemmas = _tree(doc)
            heads[subj.i], deps[subj.i] = t.i, "compound"
            heads[t.i], deps[t.i] = verb.i, "dobj"
            for c in subj.children:  # "the" of "the tissue flap" is the flap's
                heads[c.i] = t.i
            return heads, deps, pos, tags, lemmas
    return None


def _second_destination(doc: Any, profile: DomainProfile) -> _Tree | None:
    """ "Move the gripper that is closest to the point to it": the parser hung the second "to" on
    "closest", inside the relative clause, so the move had no place (``move(Agent)``). An adjective
    has one "to"; the second is the destination of the verb whose object the clause describes."""
    for t in doc:
        adj = t.head
        if t.dep_ != "prep" or t.lower_ != "to" or adj.pos_ != "ADJ":
            continue
        first = next((c for c in adj.children if c.dep_ == "prep" and c.lower_ == "to" and c.i < t.i), None)
        clause = adj.head if adj.dep_ == "acomp" else None
        noun = clause.head if clause is not None and clause.dep_ == "relcl" else None
        verb = noun.head if noun is not None and noun.dep_ == "dobj" else None
        if first is None or verb is None or verb.pos_ != "VERB":
            continue
        heads, deps, pos, tags, lemmas = _tree(doc)
        heads[t.i] = verb.i
        return heads, deps, pos, tags, lemmas
    return None


def _loose_object(doc: Any, profile: DomainProfile) -> _Tree | None:
    """ "...; otherwise move PSM2/npadvmod to it": the arm right after an imperative verb with no
    object is its object, not a loose noun phrase; the move had lost its arm (``move(Agent, ring)``)."""
    for t in doc:
        verb = t.head
        if (
            t.dep_ == "npadvmod"
            and t.i == verb.i + 1
            and verb.pos_ == "VERB"
            and (t.pos_ == "PROPN" or _arm_or_instrument(t, profile))
            and not any(c.dep_ in ("dobj", "nummod") for c in (*verb.children, *t.children))
        ):
            heads, deps, pos, tags, lemmas = _tree(doc)
            deps[t.i] = "dobj"
            return heads, deps, pos, tags, lemmas
    return None


def _then_step(doc: Any, profile: DomainProfile) -> _Tree | None:
    """ "Locate a ring, then locate the peg": the parser hung the second imperative on the first as
    a loose dep, and "then" on the first verb, so the second step was lost and the first one was
    the next (``○ identify(Agent, ring)``). The second verb is joined to the first, "then" its own."""
    for t in doc:
        then = doc[t.i - 1] if t.i > 0 else None
        if (
            then is None
            or t.dep_ != "dep"
            or t.tag_ != "VB"
            or then.lower_ != "then"
            or then.dep_ != "advmod"
            or then.head.i != t.head.i
            or t.head.pos_ != "VERB"
            or t.head.i > then.i
        ):
            continue
        heads, deps, pos, tags, lemmas = _tree(doc)
        heads[then.i], deps[t.i] = t.i, "conj"
        return heads, deps, pos, tags, lemmas
    return None


def _then_after_a_clause(doc: Any, profile: DomainProfile) -> _Tree | None:
    """ "Once the point is marked, the PSM closest to it moves there, then grips the tissue": the
    parser rooted the sentence on the step after ", then" and made the first step its clause
    (moves/ccomp), which took the once-clause with it, so the move was lost. The first step is the
    root, and the step after ", then" its conjunct, as in "moves there and then grips it"."""
    root = next((t for t in doc if t.dep_ == "ROOT"), None)
    if root is None or root.pos_ != "VERB" or root.i < 2 or doc[root.i - 1].lower_ != "then":
        return None
    first = next((c for c in root.children if c.dep_ == "ccomp" and c.i < root.i and c.pos_ == "VERB"), None)
    if (
        first is None
        or doc[root.i - 2].text != ","
        or first.right_edge.i != root.i - 3
        or not any(c.dep_ == "advcl" for c in first.children)
        or any(c.dep_ in ("nsubj", "nsubjpass") for c in root.children)
    ):
        return None
    heads, deps, pos, tags, lemmas = _tree(doc)
    heads[first.i], deps[first.i] = first.i, "ROOT"
    heads[root.i], deps[root.i] = first.i, "conj"
    for c in root.children:
        if c.dep_ == "punct" and c.i > root.i:
            heads[c.i] = first.i  # the full stop
    return heads, deps, pos, tags, lemmas


def _state_joined_to_its_clause(doc: Any, profile: DomainProfile) -> _Tree | None:
    """ "It keeps lifting while the ROI is hidden and neither the maximum height nor the maximum
    force has been reached": the parser joined the second state to the main verb, not to the
    while-clause it follows, and it was a step of its own (``reach(Agent, max_height)``), lost to
    the loop. A state right after a clause of a loop or a condition (after the main verb), joined by
    "and" or "or", is that clause's conjunct."""
    markers = {w for w in profile.connector_phrases("condition", "loop") if " " not in w}
    for t in doc:
        main = t.head
        if t.dep_ not in ("conj", "ccomp") or main.pos_ != "VERB" or t.i < main.i:
            continue
        state = t.lemma_ == "be" or any(
            c.dep_ in ("auxpass", "cop") or (c.dep_, c.lemma_) == ("aux", "be") for c in t.children
        )
        if not state:
            continue  # (a state: "has been reached", "is visible")
        if not any(c.dep_.startswith("nsubj") for c in t.children):
            continue
        clause = next(
            (
                c
                for c in main.children
                if c.dep_ == "advcl"
                and main.i < c.i < t.i
                and any(m.dep_ == "mark" and m.lower_ in markers for m in c.children)
            ),
            None,
        )
        if clause is None:
            continue
        # (the parser may hang the "and" on the clause, as if another of its states followed)
        edge = clause.right_edge.i
        cc = doc[edge] if doc[edge].dep_ == "cc" else doc[edge + 1] if edge + 1 < len(doc) else None
        if cc is None or cc.lower_ not in ("and", "or") or t.left_edge.i != cc.i + 1:
            continue
        heads, deps, pos, tags, lemmas = _tree(doc)
        heads[t.i] = heads[cc.i] = clause.i
        return heads, deps, pos, tags, lemmas
    return None


def _instrument_name(doc: Any, profile: DomainProfile) -> _Tree | None:
    """ "Arms 1 and 2 have/aux grasping/ROOT forceps", "PSM1 holds grasping/xcomp forceps": the
    participle is the first word of the instrument's name, not a verb (the setup sentence had been
    the step grasp(first_arm, forceps), and the rest of the setup a procedure). "have" (or the verb
    it hung on) becomes the verb, the participle a modifier of the instrument."""
    for t in doc:
        nxt = doc[t.i + 1] if t.i + 1 < len(doc) else None
        if (
            t.tag_ != "VBG"
            or nxt is None
            or nxt.head.i != t.i
            or f"{t.lower_} {nxt.lower_}" not in profile.instrument_nouns
        ):
            continue
        heads, deps, pos, tags, lemmas = _tree(doc)
        if t.dep_ == "ROOT":
            aux = next((c for c in t.children if c.dep_ == "aux" and c.lemma_ == "have"), None)
            if aux is None:
                return None
            heads[aux.i], deps[aux.i], pos[aux.i] = aux.i, "ROOT", "VERB"
            for c in t.children:
                heads[c.i] = aux.i
            verb = aux.i
        else:
            verb = t.head.i
        heads[nxt.i], deps[nxt.i] = verb, "dobj"
        heads[t.i], deps[t.i], pos[t.i], tags[t.i] = nxt.i, "amod", "ADJ", "JJ"
        return heads, deps, pos, tags, lemmas
    return None


def _subordinate_root(doc: Any, profile: DomainProfile) -> _Tree | None:
    """A sentence that opens with a subordinate clause whose verb the parser made the root, with the
    main clause's verb hung under it: "After PSM2 has grasped the ring, PSM1 releases/relcl it",
    "In case the ring falls, release/conj the ring". The sentence then had no main action (or the
    condition's, "Once PSM2 has grasped the ring, ..." was grasp). The verb after the comma becomes
    the root, and the opening clause its adverbial clause."""
    roots = [t for t in doc if t.dep_ == "ROOT"]
    if len(roots) != 1 or doc[0].lower_ not in _OPENERS:
        return None
    root = roots[0]
    if doc[0].head.i != root.i and doc[0].head.head.i != root.i:
        return None
    # the root is the opening clause's: before the first comma
    comma = next((t.i for t in doc if t.text == ","), None)
    if comma is None or root.i > comma:
        return None
    verb = next((t for t in doc[comma + 1 :] if t.pos_ in ("VERB", "AUX") and t.head.i < comma), None)
    if (
        verb is None
        or verb.dep_ not in ("relcl", "conj", "ccomp", "dep", "parataxis")
        or verb.tag_ not in ("VB", "VBZ", "VBP")
    ):
        return None
    heads, deps, pos, tags, lemmas = _tree(doc)
    for t in doc[comma:]:
        if t.head.i < comma:
            heads[t.i] = verb.i  # what follows the comma is the main clause's
    heads[verb.i], deps[verb.i] = verb.i, "ROOT"
    heads[root.i], deps[root.i] = verb.i, "advcl"
    return heads, deps, pos, tags, lemmas


def _adjective_subject(doc: Any, profile: DomainProfile) -> _Tree | None:
    """An arm or instrument noun the tagger made an adjective of the verb: "Next, each gripper/JJ
    waits", "Each gripper/JJ carefully waits" (the "each" the subject). It becomes the subject, with
    the determiner and ordinals before it as its own."""
    for t in doc:
        verb = t.head
        if not (
            t.tag_ == "JJ"
            and t.dep_ in ("amod", "compound")
            and verb.i > t.i
            and verb.tag_ in ("VBZ", "VBP", "VBD")
            and _arm_or_instrument(t, profile)
            and not any(c.dep_ in ("nsubj", "nsubjpass") and c.pos_ in ("NOUN", "PROPN") for c in verb.children)
        ):
            continue
        heads, deps, pos, tags, lemmas = _tree(doc)
        deps[t.i], pos[t.i], tags[t.i], lemmas[t.i] = "nsubj", "NOUN", "NN", t.lower_
        k = t.i - 1
        while k >= 0 and doc[k].head.i == verb.i and doc[k].tag_ in ("DT", "JJ", "CD", "PRP$"):
            heads[k], deps[k] = t.i, "det" if doc[k].tag_ == "DT" else ("poss" if doc[k].tag_ == "PRP$" else "amod")
            k -= 1
        return heads, deps, pos, tags, lemmas
    return None


def _comma_clause(doc: Any, profile: DomainProfile) -> _Tree | None:
    """A clause after a comma that the parser made a relative clause of the noun before it: "If
    PSM1 can reach the ring, PSM1 moves/relcl to it; otherwise, PSM2 does". English has no
    relative clause after a comma with a subject of its own and no relative word, so it is a
    clause of the sentence's main verb, and the if-clause (which had swallowed it, so the step was
    a condition) ends at the comma."""
    roots = [t for t in doc if t.dep_ == "ROOT"]
    if len(roots) != 1:
        return None
    root = roots[0]
    for v in doc:
        if not (
            v.dep_ == "relcl"
            and v.tag_ in ("VBZ", "VBP", "VBD")
            and v.left_edge.i > 0
            and doc[v.left_edge.i - 1].text == ","
            and v.head.i < v.i
            and any(c.dep_ in ("nsubj", "nsubjpass") for c in v.children)
            and not any(c.tag_ in ("WDT", "WP", "WP$", "WRB") for c in v.subtree)
            and root.i > v.i
        ):
            continue
        heads, deps, pos, tags, lemmas = _tree(doc)
        heads[v.i], deps[v.i] = root.i, "ccomp"
        heads[v.left_edge.i - 1] = root.i  # the comma goes with it
        return heads, deps, pos, tags, lemmas
    return None


# what a thing does when an arm lets it: "lets the ring fall/NN" (the tagger's noun compound)
_LET_FALL = frozenset({"fall", "slip", "drop", "slide", "sink", "descend", "go"})


def _let_thing_fall(doc: Any, profile: DomainProfile) -> _Tree | None:
    """ "The first arm lets the ring fall/NN": the tagger made "the ring fall" one noun phrase, the
    object of *let* (so the step was release(first_arm, fall); "lets the flap go" was
    release(first_arm, go)). The thing becomes the subject of
    the verb, and the verb the clause that *let* governs, as in "lets it fall"."""
    for t in doc:
        if not (
            t.lower_ in _LET_FALL
            and t.tag_ == "NN"
            and t.dep_ == "dobj"
            and t.head.lemma_.lower() == "let"
            and any(c.dep_ == "compound" and c.i == t.i - 1 for c in t.children)
        ):
            continue
        heads, deps, pos, tags, lemmas = _tree(doc)
        thing = doc[t.i - 1]
        deps[t.i], pos[t.i], tags[t.i], lemmas[t.i] = "ccomp", "VERB", "VB", t.lower_
        heads[thing.i], deps[thing.i] = t.i, "nsubj"
        for c in t.children:
            if c.i < thing.i:  # "the" (and any adjective) belong to the thing
                heads[c.i] = thing.i
        return heads, deps, pos, tags, lemmas
    return None


_NOUN_PHRASE_DEPS = frozenset({"det", "amod", "compound", "nummod", "poss", "relcl", "nmod", "quantmod"})


def _relative_subject_of_a_list(doc: Any, root: Any) -> _Tree | None:
    """ "The arm that holds the ring approaches/ccomp the peg, places/ROOT the ring on it and
    releases it": in a list of steps, the parser made the ring the subject of the first step, a
    clause of "holds", and the reach was lost. The first step becomes the root, with the arm its
    subject and the ring the relative verb's object; the rest of the list is joined to it."""
    subj = next((c for c in root.children if c.dep_ == "nsubj" and c.pos_ in ("NOUN", "PROPN")), None)
    rel = next((c for c in subj.rights if c.dep_ == "relcl"), None) if subj is not None else None
    if (
        subj is None
        or rel is None
        or root.pos_ != "VERB"
        or not any(c.dep_ == "nsubj" and c.tag_ == "WDT" for c in rel.children)
    ):
        return None
    verb = next((c for c in rel.rights if c.dep_ == "ccomp" and c.tag_ in ("VBZ", "VBP") and c.i < root.i), None)
    obj = next((c for c in verb.lefts if c.dep_ == "nsubj" and c.i > rel.i), None) if verb is not None else None
    after = verb.right_edge.i + 1 if verb is not None else len(doc)
    if verb is None or obj is None or after >= len(doc) or doc[after].text != ",":
        return None
    heads, deps, pos, tags, lemmas = _tree(doc)
    heads[obj.i], deps[obj.i] = rel.i, "dobj"
    heads[verb.i], deps[verb.i] = verb.i, "ROOT"
    heads[subj.i] = verb.i
    heads[root.i], deps[root.i] = verb.i, "conj"
    heads[after] = verb.i
    return heads, deps, pos, tags, lemmas


def _relative_subject(doc: Any, profile: DomainProfile) -> _Tree | None:
    """A subject with a relative clause whose object the parser made the subject of the main verb:
    "The arm that holds the ring moves/ccomp to the peg" (and "... the ring/compound waits/dobj",
    the verb read as a plural noun or as the relative verb's object). The subject noun was the
    root, so the sentence had no action. The main verb becomes the root, the noun its subject and
    the ring the relative verb's object."""
    roots = [t for t in doc if t.dep_ == "ROOT"]
    if len(roots) != 1:
        return None
    root = roots[0]
    listed = _relative_subject_of_a_list(doc, root)
    if listed is not None:
        return listed
    if root.pos_ not in ("NOUN", "PROPN"):
        # "If the ring is visible, the arm/appos that holds ...": the subject hung on the opening
        # clause's; its verb then hangs there too, for _subordinate_root to make it the root
        comma = next((t.i for t in doc if t.text == ","), len(doc))
        root = next((t for t in doc[comma:] if t.dep_ == "appos" and t.head.i < comma), None)
        if root is None or root.pos_ not in ("NOUN", "PROPN"):
            return None
    rel = next((c for c in root.rights if c.dep_ == "relcl"), None)
    if rel is None or not any(c.dep_ == "nsubj" and c.tag_ in ("WDT", "WP") for c in rel.children):
        return None
    forms = _verb_forms(profile)
    for verb in rel.rights:
        as_noun = verb.tag_ in ("NNS", "NNPS") and verb.lower_ in forms and verb.dep_ == "dobj"
        if not (as_noun or (verb.dep_ in ("ccomp", "dobj") and verb.tag_ in ("VBZ", "VBP"))):
            continue
        obj = next((c for c in verb.lefts if c.dep_ in ("nsubj", "compound") and c.i > rel.i), None)
        if obj is None:
            return None
        heads, deps, pos, tags, lemmas = _tree(doc)
        heads[obj.i], deps[obj.i] = rel.i, "dobj"
        if root.dep_ == "ROOT":
            heads[verb.i], deps[verb.i] = verb.i, "ROOT"
        else:
            heads[verb.i], deps[verb.i] = root.head.i, "ccomp"
        heads[root.i], deps[root.i] = verb.i, "nsubj"
        if as_noun:
            pos[verb.i], tags[verb.i], lemmas[verb.i] = "VERB", "VBZ", forms[verb.lower_]
        for c in root.children:
            if c.dep_ not in _NOUN_PHRASE_DEPS:
                heads[c.i] = verb.i  # "Then, the arm ...": the sentence's, not the noun's
        for c in rel.children:
            if c.i > verb.i and c.dep_ in ("cc", "conj"):
                heads[c.i] = verb.i  # "... moves to the peg and releases/conj-of-holds it": the main verb's
        return heads, deps, pos, tags, lemmas
    return None


def _participle_subject(doc: Any, profile: DomainProfile) -> _Tree | None:
    """A subject with a participle whose object the parser took for a noun compound of the main
    verb read as a plural noun: "The arm now holding/ROOT the ring/compound moves/NNS to the peg".
    The participle was the root, so the step was grasp(Agent, move). The main verb becomes the
    root, the participle a modifier of the subject, the ring its object; what hung on the
    participle after the verb ("... and places it") hangs on the main verb."""
    root = next((t for t in doc if t.dep_ == "ROOT"), None)
    if root is None or root.tag_ != "VBG" or any(c.dep_ in ("aux", "auxpass") for c in root.children):
        return None
    subj = next((c for c in root.children if c.dep_ == "nsubj" and c.pos_ in ("NOUN", "PROPN")), None)
    forms = _verb_forms(profile)
    verb = next((c for c in root.rights if c.dep_ == "dobj" and c.tag_ in ("NNS", "NNPS") and c.lower_ in forms), None)
    if subj is not None and verb is None:
        return _participle_with_pronoun(doc, root, subj)
    if subj is None or verb is None:
        return None
    obj = next((c for c in verb.lefts if c.dep_ == "compound"), None)
    if obj is None:
        return None
    heads, deps, pos, tags, lemmas = _tree(doc)
    heads[verb.i], deps[verb.i] = verb.i, "ROOT"
    pos[verb.i], tags[verb.i], lemmas[verb.i] = "VERB", "VBZ", forms[verb.lower_]
    heads[root.i], deps[root.i] = subj.i, "acl"
    heads[subj.i] = verb.i
    heads[obj.i], deps[obj.i] = root.i, "dobj"
    for c in obj.lefts:  # "the" of "the ring"
        heads[c.i] = obj.i
    for c in root.children:
        if c.i > verb.i or c.dep_ == "punct":
            heads[c.i] = verb.i  # "... and places the ring on it", the final stop
    return heads, deps, pos, tags, lemmas


def _participle_with_pronoun(doc: Any, root: Any, subj: Any) -> _Tree | None:
    """ "(If the ring is on a peg,) the arm holding/ROOT it/nsubj lifts/ccomp it off": the pronoun
    after the participle is its object, not the subject of the main verb. The step had been
    grasp(Agent) ← ..., beside the lift. The main verb becomes the root, the participle a modifier
    of the subject, and what hung on the participle (the opening condition, the stop) its own."""
    verb = next((c for c in root.rights if c.dep_ == "ccomp" and c.tag_ in ("VBZ", "VBP")), None)
    pron = (
        next((c for c in verb.children if c.dep_ == "nsubj" and c.pos_ == "PRON" and c.i == root.i + 1), None)
        if verb is not None
        else None
    )
    if verb is None or pron is None or subj.i > root.i:
        return None
    heads, deps, pos, tags, lemmas = _tree(doc)
    heads[verb.i], deps[verb.i] = verb.i, "ROOT"
    for c in root.children:
        if c.i != verb.i:
            heads[c.i] = verb.i
    heads[root.i], deps[root.i] = subj.i, "acl"
    heads[pron.i], deps[pron.i] = root.i, "dobj"
    return heads, deps, pos, tags, lemmas


def _inverted_verb(doc: Any, profile: DomainProfile) -> _Tree | None:
    """ "Should the ring fall, ...", "Should the goal peg lie outside its reach, ...", "Should the
    flap tear, ...": the tagger read the verb of an inverted condition as a noun (fall/NN, the ring
    its compound), so the condition was lost and the step was done whatever happened, or the
    sentence was a scene. With no verb before the comma, the last of the words after the opening
    auxiliary (and its article) that the tagger calls nouns or adjectives is the verb, the word
    before it its subject, and the clause is the condition of the verb after the comma."""
    first = next((t for t in doc if not (t.is_punct or t.pos_ in ("ADV", "CCONJ"))), None)
    comma = next((t for t in doc if t.text == ","), None)
    if first is None or comma is None or first.lower_ not in profile.inversion_markers or first.tag_ != "MD":
        return None
    if any(w.pos_ in ("VERB", "AUX") for w in doc[first.i + 1 : comma.i]):
        return None
    k = first.i + 1 + (doc[first.i + 1].dep_ == "det")
    run = k
    while run < comma.i and doc[run].pos_ in ("NOUN", "PROPN", "ADJ"):
        run += 1
    main = next((w for w in doc[comma.i + 1 :] if w.pos_ == "VERB" and w.dep_ == "ROOT"), None)
    if run - k < 2 or main is None:
        return None
    verb, subj = doc[run - 1], doc[run - 2]
    heads, deps, pos, tags, lemmas = _tree(doc)
    pos[verb.i], tags[verb.i], lemmas[verb.i] = "VERB", "VB", verb.lower_
    heads[verb.i], deps[verb.i] = main.i, "advcl"
    heads[first.i], deps[first.i] = verb.i, "aux"
    heads[subj.i], deps[subj.i] = verb.i, "nsubj"
    if subj.pos_ == "ADJ":  # "the flap/JJ tear"
        pos[subj.i], tags[subj.i], lemmas[subj.i] = "NOUN", "NN", subj.lower_
    for w in doc[first.i + 1 : subj.i]:  # "the goal peg": its words the subject's
        heads[w.i] = subj.i
        deps[w.i] = "det" if w.dep_ == "det" else "compound" if w.pos_ in ("NOUN", "PROPN") else "amod"
    for w in doc[run : comma.i]:  # what follows the verb ("outside the reach of that arm")
        if heads[w.i] not in range(run, comma.i):
            heads[w.i] = verb.i
    heads[comma.i] = main.i
    return heads, deps, pos, tags, lemmas


def _joined_subject(doc: Any, profile: DomainProfile) -> _Tree | None:
    """A second clause whose subject the parser joined to the first clause's object: "the PSM opens
    its jaws and/cc the ECM/conj-of-jaws picks/ccomp a new point" (or picks/conj of "opens", after
    an if-clause). The verb had no subject, so the ECM's step was lost, or its agent. The arm becomes
    the subject of its verb, a conjunct of the first verb."""
    for v in doc:
        if (
            v.dep_ not in ("ccomp", "dep", "conj")
            or v.tag_ not in ("VBZ", "VBP")
            or any(c.dep_ in _SUBJECTS for c in v.children)
        ):
            continue
        subj = doc[v.i - 1] if v.i else None
        if subj is None or subj.dep_ != "conj" or subj.pos_ not in ("NOUN", "PROPN"):
            continue
        obj = subj.head
        cc = next((c for c in obj.children if c.dep_ == "cc" and c.i < subj.i), None)
        arm = (
            subj.lemma_.lower() in profile.arm_nouns
            or profile.instrument(subj.lemma_.lower()) is not None
            or profile.numbered_arm(subj.text) is not None
        )
        if obj.dep_ != "dobj" or obj.head.i != v.head.i or cc is None or not arm:
            continue
        heads, deps, pos, tags, lemmas = _tree(doc)
        heads[subj.i], deps[subj.i] = v.i, "nsubj"
        heads[cc.i] = v.head.i
        heads[v.i], deps[v.i] = v.head.i, "conj"
        return heads, deps, pos, tags, lemmas
    return None


def _free_relative_subject(doc: Any, profile: DomainProfile) -> _Tree | None:
    """A subject that is a free relative: "Whichever arm is closer to the ring grasps it". The
    parser made the relative's "is" the root and hung the main verb under it, so the sentence had no
    step. The main verb becomes the root, the arm its subject, the relative's verb a relative clause
    of the arm."""
    root = next((t for t in doc if t.dep_ == "ROOT"), None)
    if root is None:
        return None
    subj = next((c for c in root.children if c.dep_ in ("nsubj", "nsubjpass") and c.i < root.i), None)
    if subj is None or not (
        # "Whichever arm is closer ...", "Whichever of the two grippers is closer ..."
        any(c.lower_ in ("whichever", "whatever") for c in subj.children) or subj.lower_ in ("whichever", "whatever")
    ):
        return None
    verb = next(
        (
            c
            for c in root.rights
            if c.tag_ in ("VBZ", "VBP") and c.pos_ == "VERB" and not any(g.dep_ in _SUBJECTS for g in c.children)
        ),
        None,
    )
    if verb is None:
        return None
    heads, deps, pos, tags, lemmas = _tree(doc)
    heads[verb.i], deps[verb.i] = verb.i, "ROOT"
    heads[subj.i], deps[subj.i] = verb.i, "nsubj"
    heads[root.i], deps[root.i] = subj.i, "relcl"
    for c in root.children:
        if c.dep_ == "punct" and c.i > verb.i:
            heads[c.i] = verb.i
        elif c.dep_ in ("cc", "conj") and c.i > verb.i and not any(g.dep_ in _SUBJECTS for g in c.children):
            heads[c.i] = verb.i  # "... moves to it and closes its gripper": the main verb's conjunct
    return heads, deps, pos, tags, lemmas


def parsed_from_doc(doc: Any) -> ParsedSentence:
    """Wrap a hand-built ``Doc`` (tests) as if the parser had produced it."""
    text = doc.text
    return ParsedSentence(text, text, tuple(range(len(text) + 1)), doc)


# -- main predicates --------------------------------------------------------------------------


def _participle_step(t: Any, profile: DomainProfile) -> bool:
    """A participle clause after the main verb's comma that names an action of the domain: "The arm
    grasps the ring, extracting it if it is on a peg" (or "(extracting it ...)") is the grasp, then
    the extract (which had been lost, and its condition put on the grasp). Not one with a
    subordinator ("while holding it", "after grasping it": a time), nor a manner ("using the
    gripper"), nor a state verb."""
    if t.dep_ != "advcl" or t.tag_ != "VBG" or t.i < t.head.i + 2 or t.doc[t.i - 1].text not in (",", "("):
        return False
    if any(c.dep_ in ("mark", "aux", "auxpass", "nsubj", "nsubjpass") for c in t.children):
        return False
    if t.head.pos_ != "VERB":
        return False
    lemma = t.lemma_.lower()
    return (
        profile.canonical_verb(lemma) is not None
        and lemma not in profile.use_verbs
        and lemma not in profile.state_verbs
    )


def _is_main(t: Any, profile: DomainProfile, in_region: frozenset[int] = frozenset()) -> bool:
    cur = t
    for _ in range(len(t.doc)):
        d = cur.dep_
        if d == "ROOT":
            return True
        head = cur.head
        if d in ("appos", "dep") and cur is t and any(compound_subject(c, t) for c in t.children):
            # "If the ring is close and the peg is far, the first arm transfers it": the parser hung
            # the main clause on the condition's last noun, its subject a compound of its verb
            return True
        if d == "relcl" and head.i in in_region and cur is t:
            # "If the ring is close to the first arm the first arm grasps it": a main clause the
            # parser hung under the condition's last noun as a relative clause
            subj = next((c for c in cur.children if c.dep_ == "nsubj"), None)
            return subj is not None and subj.tag_ not in ("WDT", "WP") and subj.lower_ not in ("that", "which", "who")
        if (
            d == "relcl"
            and cur is t
            and head.dep_ == "pobj"
            and any(
                c.lower_ == "where" and c.tag_ == "WRB" and c.i > 0 and t.doc[c.i - 1].text == "," for c in t.children
            )
        ):
            # "both arms move to the hand-off position, where the ring is passed to the other arm":
            # what is done at the place just reached, a step of its own
            cur = head.head.head if head.head.dep_ == "prep" else head
            continue
        if continues_main_clause(cur, profile):
            cur = head.head  # "... if the peg is far away, and puts it on the peg": the main verb's step
            continue
        if _participle_step(cur, profile) and cur is t:
            cur = head  # "grasps it, extracting it if it is on a peg": a step after the main verb's
            continue
        if d == "conj":
            cur = head
            continue
        if d in ("ccomp", "parataxis") and (
            any(c.dep_ in ("nsubj", "nsubjpass") or compound_subject(c, cur) for c in cur.children) or cur.tag_ == "VB"
        ):
            cur = head
            continue
        if d in ("xcomp", "advcl") and _uses(head, cur, profile) and cur.tag_ in ("VB", "VBZ", "VBP"):
            cur = head
            continue
        if _gapped_use(cur, profile) is not None:
            cur = head  # "... to identify the ring and the first arm to grasp it"
            continue
        use = _use_relcl(cur, profile)
        if use is not None:
            cur = use  # "employs the first arm to pick up the needle": parsed as "arm to pick"
            continue
        if d == "xcomp" and cur.lower_ == "go" and head.lemma_.lower() == "let":
            cur = head
            continue
        if d in ("ccomp", "xcomp") and head.lemma_.lower() in profile.causative_verbs and cur.tag_ == "VB":
            cur = head
            continue
        if d in ("xcomp", "advcl") and _sent_whichever(cur, profile):
            cur = head.head  # "sends whichever arm is nearer to the ring to reach it"
            continue
        if d == "xcomp" and (head.lemma_.lower() in profile.aspectual_verbs or going_to(head)):
            cur = head
            continue
        if _begun_by(cur, profile):
            cur = head.head  # "starts by grasping the ring"
            continue
        if d == "xcomp" and _obliged(cur, profile):
            cur = head  # "needs to grasp the ring", "is to locate the flap"
            continue
        if (
            d == "advcl"
            and not any(c.dep_ == "mark" for c in cur.children)
            and cur.tag_ in ("VBZ", "VBP")
            and any(c.dep_ in ("nsubj", "nsubjpass") for c in cur.children)
        ):
            cur = head
            continue
        if _joined_by_adverbs(cur) and not any(c.dep_ in ("mark", "nsubj", "nsubjpass") for c in cur.children):
            cur = head
            continue
        if (
            d == "advcl"
            and cur.tag_ == "VB"
            and head.i > cur.i
            and not any(c.dep_ in ("mark", "aux", "nsubj", "nsubjpass") for c in cur.children)
            and any(w.text == ";" for w in t.doc[cur.right_edge.i + 1 : head.i])
        ):
            # "Grasp the ring; if it is on a peg, extract it.": the parser hung the first
            # imperative on the second, across the semicolon, and the grasp was lost
            cur = head
            continue
        if d == "dep" and cur.tag_ in ("VBZ", "VBP"):
            cur = head
            continue
        if (
            d == "advcl"
            and cur is t
            and cur.tag_ in ("VB", "VBP")
            and head.tag_ == "VB"
            and head.i > cur.right_edge.i + 1
            and t.doc[cur.right_edge.i + 1].text == ","
            and (cur.left_edge.i == 0 or t.doc[cur.left_edge.i - 1].text in (",", ":", ";"))
            and not any(c.dep_ in ("mark", "aux", "nsubj", "nsubjpass") for c in cur.children)
            and profile.canonical_verb(cur.lemma_.lower()) is not None
        ):
            # "If the ROI is still not visible, release tissue, select new point.": the parser hung
            # the first imperative of the list on the next one, as a clause of it (the release was lost)
            cur = head
            continue
        if _listed_imperative(cur):
            cur = head  # "Move it over the target peg, release it."
            continue
        # "Raise the flap until the ROI is uncovered, the maximum height is reached or ...": the
        # parser hung the opening imperative on a verb of the until clause
        return (
            d == "advcl"
            and cur is t
            and t.tag_ == "VB"
            and head.i in in_region
            and head.i > t.i
            and not any(c.dep_ in ("mark", "aux", "nsubj", "nsubjpass") for c in t.children)
            and all(w.is_punct or w.pos_ in ("ADV", "CCONJ") for w in t.doc[: t.i])
        )
    return False


def _listed_imperative(v: Any) -> bool:
    """``v`` is a bare verb the parser left as a loose dep after a comma, the next verb of a list
    of imperatives with no "and" ("Move it over the target peg, release it.")."""
    head = v.head
    return (
        v.dep_ == "dep"
        and v.tag_ == "VB"
        and head.pos_ == "VERB"
        and head.i < v.i
        and v.left_edge.i > 0
        and v.doc[v.left_edge.i - 1].text == ","
        and not any(c.dep_ in ("mark", "aux", "nsubj", "nsubjpass") for c in v.children)
    )


def _names_arms(v: Any, profile: DomainProfile) -> bool:
    """The verb's object (or the noun of its "of" phrase) is an arm noun ("has three arms")."""
    for c in v.children:
        if c.dep_ in ("dobj", "attr", "nsubjpass") and c.lemma_.lower() in profile.arm_nouns:
            return True
        if c.dep_ in ("prep", "agent") and any(
            g.dep_ == "pobj" and g.lemma_.lower() in profile.arm_nouns for g in c.children
        ):
            return True
    return False


def _prep_off_a_place(t: Any, preps: tuple[str, ...], profile: DomainProfile) -> Any:
    """The preposition among ``t``'s children, one of ``preps``, whose object is a place that
    taking a thing from is an extract (the profile's "take from peg"): "from"/"off the peg",
    "clear of the peg"; None if there is none."""
    return next(
        (
            q
            for q in t.children
            if q.dep_ == "prep"
            and q.lower_ in preps
            and any(
                g.dep_ == "pobj" and profile.phrasal_actions.get(f"take from {g.lemma_.lower()}") == "extract"
                for g in q.children
            )
        ),
        None,
    )


def _nominal_action(word: str, profile: DomainProfile, bare: bool = False) -> str | None:
    """The canonical action an activity noun names ("retraction" → retract, "suturing" → insert;
    with ``bare``, also a verb used as a noun: "repeats the grasp" → grasp); None for what the
    profile repeats as a whole ("the procedure", "the step")."""
    verbs = profile.verb_to_action
    if word in profile.repeat_objects:
        return None
    if bare and word in verbs:
        return verbs[word]
    for suffix, stems in (("ing", ("", "e")), ("ion", ("", "e")), ("tion", ("", "e")), ("ment", ("",))):
        if word.endswith(suffix) and len(word) > len(suffix) + 2:
            base = word[: -len(suffix)]
            hit = next((verbs[base + e] for e in stems if base + e in verbs), None)
            if hit is not None:
                return hit
    return None


def _abstract_subject(t: Any, profile: DomainProfile) -> bool:
    """A gerund or an activity noun as the subject ("suturing", "the retraction", "the procedure")."""
    word = t.lower_
    if t.tag_ == "VBG" or word in profile.repeat_objects:
        return True
    return _nominal_action(word, profile) is not None


def _to_infinitive(t: Any) -> bool:
    return bool(t.tag_ == "VB" and any(c.dep_ == "aux" and c.lower_ == "to" for c in t.children))


def _uses(verb: Any, t: Any, profile: DomainProfile) -> bool:
    """Whether ``verb`` introduces ``t`` as what its object does: a use-verb ("uses the first arm to
    grasp"), or a causative with a to-infinitive ("commands / instructs the first arm to grasp")."""
    lemma = verb.lemma_.lower()
    return lemma in profile.use_verbs or (lemma in profile.causative_verbs and _to_infinitive(t))


def _use_relcl(t: Any, profile: DomainProfile) -> Any:
    """The use-verb of an infinitive the parser hung under the use-verb's object as a relative
    clause ("employs the first arm to pick up the needle"), or None."""
    if t.dep_ == "acl":
        return _in_order_to(t, profile)
    if t.dep_ != "relcl" or not _to_infinitive(t):
        return None
    obj = t.head
    if obj.dep_ in ("dobj", "nsubjpass") and _uses(obj.head, t, profile) and obj.head.i < t.i:
        return obj.head
    return None


def _gapped_use(t: Any, profile: DomainProfile) -> tuple[Any, Any] | None:
    """(use-verb, instrument) of the second infinitive in "uses the camera to identify the ring and
    the first arm to grasp it": the parser hangs "to grasp" under "identify" and makes "the first
    arm" a conjunct of "the ring". None for any other verb."""
    if t.dep_ != "advcl" or not _to_infinitive(t):
        return None
    first = t.head
    if first.dep_ != "xcomp" or first.head.lemma_.lower() not in profile.use_verbs:
        return None
    for o in first.children:
        if o.dep_ == "dobj":
            for c in o.conjuncts:
                if c.i < t.i and _arm_or_instrument(c, profile):
                    return first.head, c
    return None


def _in_order_to(t: Any, profile: DomainProfile) -> Any:
    """The use-verb of "uses the second arm in order to put down the ring" (V is an acl of
    "order"), or None."""
    if t.dep_ != "acl" or t.tag_ != "VB" or t.head.lower_ != "order":
        return None
    prep = t.head.head
    if prep.lower_ == "in" and prep.dep_ == "prep" and prep.head.lemma_.lower() in profile.use_verbs:
        return prep.head
    return None


def _begun_by(t: Any, profile: DomainProfile) -> bool:
    """ "starts (begins) by grasping the ring", "carries (goes) on lifting the flap": the gerund is
    the step, the aspect verb its frame (the parser reads "on" as a preposition, not a particle)."""
    if t.dep_ != "pcomp" or t.tag_ != "VBG" or t.head.dep_ != "prep":
        return False
    frame = t.head.head.lemma_.lower()
    return (t.head.lower_ == "by" and frame in profile.aspectual_verbs) or (
        t.head.lower_ == "on" and frame in _GOING_ON
    )


_GOING_ON = frozenset({"go", "carry", "keep"})  # "goes on lifting", "carries on", "keeps on"


def _like_this(t: Any) -> bool:
    """ "like this", "like that", "as before", "in this way": how a thing goes on, which names no place
    or object."""
    return t.dep_ == "prep" and (
        (
            t.lower_ in ("like", "as")
            and any(g.dep_ == "pobj" and g.lower_ in ("this", "that", "so", "before") for g in t.children)
        )
        # "in this way", "in the same manner"
        or (
            t.lower_ == "in"
            and any(
                g.dep_ == "pobj"
                and g.lemma_.lower() in ("way", "manner", "fashion")
                and any(d.lower_ in ("this", "that", "same") for d in g.children)
                for g in t.children
            )
        )
    )


def _sent_whichever(t: Any, profile: DomainProfile) -> bool:
    """ "sends whichever arm is nearer to the ring to reach it": the parser made "is nearer" a clause
    under the causative and the infinitive ``t`` a part of it; the infinitive is the step."""
    head = t.head
    return (
        _to_infinitive(t)
        and head.lemma_ == "be"
        and head.dep_ == "ccomp"
        and head.head.lemma_.lower() in profile.causative_verbs
    )


def _obliged(t: Any, profile: DomainProfile) -> bool:
    """ "needs to grasp", "is to grasp", "is required to grasp": a to-infinitive under a verb of
    obligation, which says the step must be done (the infinitive is the step)."""
    head = t.head
    to = any(c.dep_ == "aux" and c.lower_ == "to" for c in t.children)
    passive = t.tag_ == "VBN" and any(c.dep_ == "auxpass" for c in t.children)
    if not (
        t.dep_ == "xcomp"
        and (t.tag_ == "VB" or passive)
        and head.i < t.i
        and head.lemma_.lower() in profile.obligation_verbs
        and to
    ):
        return False
    if head.lemma_.lower() != "be" or passive:
        return True  # "needs to grasp", "is to be grasped"
    if any(c.dep_ == "acomp" for c in head.children):
        return False  # "whichever arm is nearer to the ring to reach it": a purpose, no duty
    # "the first arm is to grasp": only a doer is to do; "the goal is to place all rings" says what
    # the task is for
    subj = next((c for c in head.children if c.dep_ == "nsubj"), None)
    return subj is not None and (
        _arm_or_instrument(subj, profile)
        or subj.pos_ in ("PROPN", "PRON")
        or subj.lemma_.lower() in profile.person_nouns
        or _step_said(subj)
    )


def _step_said(subj: Any) -> bool:
    """ "The first thing to do is to find a ring", "The next step is to grasp it": a subject that
    names a step of the procedure (a thing to do, or a step with its place in the order)."""
    lemma = subj.lemma_.lower()
    if lemma == "thing":
        return any(c.dep_ in ("relcl", "acl") and c.lemma_ == "do" for c in subj.children)
    return lemma in ("step", "action") and any(
        c.dep_ == "amod" and c.lower_ in ("first", "next", "second", "third", "last", "final") for c in subj.children
    )


def _let_go(t: Any) -> bool:
    """ "lets go of the thread": *let* with a bare *go* and no object of its own."""
    return t.lemma_.lower() == "let" and any(
        c.lower_ == "go" and c.dep_ in ("xcomp", "ccomp", "dobj", "prt", "advmod", "conj") and c.i > t.i
        for c in t.children
    )


_DURATIONS = frozenset({"second", "sec", "s", "ms", "millisecond", "minute", "min", "hour", "time", "while"})


def _lasts(t: Any) -> bool:
    """ "Each transfer should take less than 5 seconds", "The lift takes a while": how long a step
    lasts, no step (it had been grasp(Agent), "take" as a taking)."""
    return t.lemma_.lower() in ("take", "last", "need", "require") and any(
        c.dep_ in ("dobj", "npadvmod") and c.lemma_.lower() in _DURATIONS for c in t.children
    )


def says_how_long(doc: Any) -> bool:
    """The sentence's main verb says how long a step lasts (:func:`_lasts`): no step, but a limit of
    time the templates cannot hold, which the checker names (``quantity``)."""
    return any(t.dep_ == "ROOT" and _lasts(t) for t in doc)


def going_to(t: Any) -> bool:
    """ "is going to reach it": ``t`` is the "going" of a future with "be going to" (an auxiliary
    "be" before it and a to-infinitive right after it), not a motion (it had been move(Agent))."""
    nxt = t.doc[t.i + 1] if t.i + 1 < len(t.doc) else None
    return (
        t.lower_ == "going"
        and nxt is not None
        and nxt.lower_ == "to"
        and any(c.dep_ == "aux" and c.lemma_ == "be" and c.i < t.i for c in t.children)
        and any(c.dep_ == "xcomp" and c.tag_ == "VB" and c.i == t.i + 2 for c in t.children)
    )


def _works_with_arms(t: Any, profile: DomainProfile) -> bool:
    """ "We work with three arms", "The system operates with two arms": a use of the arms, as "We use
    three arms" is, not a step (it had been work(Agent), and the setup paragraph a procedure)."""
    return t.lemma_.lower() in ("work", "operate") and any(
        c.dep_ == "prep"
        and c.lower_ == "with"
        and any(g.dep_ == "pobj" and g.lemma_.lower() in profile.arm_nouns for g in c.children)
        for c in t.children
    )


def main_predicates(doc: Any, regions: list[ClauseRegion], profile: DomainProfile) -> tuple[list[int], dict[int, int]]:
    """Main action verbs, and for verbs introduced by a use-verb the use-verb's index."""
    in_region = {i for r in regions for i in range(r.start, r.end)}
    preds: list[int] = []
    introduced: dict[int, int] = {}
    for t in doc:
        if t.i in in_region or t.pos_ != "VERB":
            continue
        if t.tag_ in ("VBN", "VBG") and t.dep_ in ("amod", "compound", "acl", "nmod"):
            continue
        if not _is_main(t, profile, frozenset(in_region)):
            continue
        if t.lemma_.lower() in profile.use_verbs or _works_with_arms(t, profile) or _lasts(t):
            continue
        if t.lower_ == "go" and t.dep_ in ("xcomp", "ccomp") and _let_go(t.head):
            continue  # "lets go of": the action is *let go* (release), on "let"
        if (
            t.lemma_.lower() in profile.causative_verbs
            and not _let_go(t)
            and any(
                c.dep_ in ("ccomp", "xcomp") and c.pos_ == "VERB" and c.tag_ == "VB" and c.i > t.i for c in t.children
            )
        ):
            continue  # "makes the second arm release the ring": the action is "release"
        if t.lemma_.lower() in profile.causative_verbs and any(
            (c.dep_ in ("xcomp", "advcl") and _to_infinitive(c))
            or (c.dep_ == "dobj" and any(r.dep_ == "relcl" and _to_infinitive(r) for r in c.children))
            # "sends whichever arm is nearer to the ring to reach it": the parser's clause "is nearer"
            or (
                c.dep_ == "ccomp"
                and c.lemma_ == "be"
                and any(g.dep_ in ("xcomp", "advcl") and _to_infinitive(g) for g in c.children)
            )
            for c in t.children
            if c.i > t.i
        ):
            continue  # "commands the first arm to grasp the ring": the action is "grasp", by the arm
        if (t.lemma_.lower() in profile.aspectual_verbs or going_to(t)) and any(
            c.dep_ == "xcomp" and c.pos_ == "VERB" and c.i > t.i for c in t.children
        ):
            # "keeps lifting the tissue": the action is "lift" (the checker flags "keep"); "is going
            # to reach it": "reach", in the future (the checker flags the tense)
            continue
        if (t.lemma_.lower() in profile.aspectual_verbs or t.lemma_.lower() in _GOING_ON) and any(
            _begun_by(g, profile) for c in t.children if c.dep_ == "prep" for g in c.children
        ):
            continue  # "starts by grasping the ring", "carries on lifting it": the action is the gerund
        if t.lemma_.lower() in profile.obligation_verbs and any(_obliged(c, profile) for c in t.children):
            continue  # "needs to grasp the ring": the action is "grasp"
        causer = t.head if t.head.lemma_.lower() in profile.causative_verbs and t.dep_ in ("ccomp", "xcomp") else None
        if causer is not None and t.tag_ == "VB" and causer.i < t.i:
            introduced[t.i] = causer.i
            preds.append(t.i)
            continue
        use = (
            t.head
            if _uses(t.head, t, profile)
            and t.head.i < t.i
            and (t.dep_ in ("xcomp", "advcl") or (t.dep_ == "ccomp" and any(c.lower_ == "to" for c in t.children)))
            else _use_relcl(t, profile)
        )
        gapped = _gapped_use(t, profile) if use is None else None
        if gapped is not None:
            use = gapped[0]
        if use is not None:
            introduced[t.i] = use.i
        preds.append(t.i)
    return preds, introduced


# -- grammatical facts ------------------------------------------------------------------------


def facts(v: Any) -> tuple[str, str | None, str, bool, bool]:
    """(tense, modal, form, passive, imperative) of a main verb."""
    auxes = [c for c in v.children if c.dep_ in ("aux", "auxpass")]
    src = v
    if not auxes and v.dep_ == "conj":
        # "should grasp the ring and lift it": the conjunct shares the head's auxiliaries
        src = v.head
        while src.dep_ == "conj" and not any(c.dep_ in ("aux", "auxpass") for c in src.children):
            src = src.head
        auxes = [c for c in src.children if c.dep_ in ("aux", "auxpass")]
    # "The ring is lifted and dropped/VBD onto the peg": a conjunct with no subject of its own
    # shares the passive of its head; the tagger's past tense is its participle
    shared_passive = (
        src is not v
        and v.tag_ == "VBD"
        and any(c.dep_ == "auxpass" for c in auxes)
        and not any(c.dep_ in _SUBJECTS for c in v.children)
    )
    passive = (
        any(c.dep_ in ("nsubjpass", "auxpass") for c in v.children)
        or (v.tag_ == "VBN" and any(c.dep_ == "auxpass" for c in auxes))
        or shared_passive
    )
    modal = next((c.lower_ for c in auxes if c.tag_ == "MD"), None)
    has_subject = any(c.dep_ in ("nsubj", "nsubjpass", "expl", "csubj") for c in v.children) or (
        src is not v and any(c.dep_ in ("nsubj", "nsubjpass") for c in src.children)
    )
    if modal in ("will", "'ll", "wo"):  # "shall" is a modal of obligation (core.check.grammar.MODALS)
        tense = "future"
    elif any(c.lemma_.lower() == "have" for c in auxes) and v.tag_ == "VBN":
        tense = "perfect"
    elif (v.tag_ == "VBD" and not shared_passive) or any(c.tag_ == "VBD" for c in auxes):
        tense = "past"
    elif not has_subject and v.tag_ == "VB" and not auxes and v.dep_ in ("ROOT", "conj", "ccomp", "parataxis"):
        tense = "imperative"
    else:
        tense = "present"
    if v.tag_ == "VBG":
        form = "ing"
    elif v.tag_ == "VB" and any(c.lower_ == "to" for c in auxes):
        form = "infinitive"
    else:
        form = "finite"
    return tense, modal, form, passive, tense == "imperative"


# -- the analysis -----------------------------------------------------------------------------


def _char_span(parsed: ParsedSentence, lo: int, hi: int) -> tuple[int, int]:
    doc, off = parsed.doc, parsed.offsets
    first, last = doc[lo], doc[hi - 1]
    return off[first.idx], off[last.idx + len(last.text) - 1] + 1


# "in turn", "one by one", "one after another (the other)", "one at a time": things done in a series
_ONE_BY_ONE = re.compile(r"\b(?:in turn|one (?:by one|after (?:another|the other)|at a time))\b", re.IGNORECASE)


def _one_by_one(v: Any) -> bool:
    """Whether the verb ``v`` says its things are done in a series ("are moved one by one")."""
    modifiers = [c for c in v.children if c.dep_ in ("prep", "advmod", "npadvmod", "dep", "nummod")]
    return any(_ONE_BY_ONE.search(" ".join(t.text for t in c.subtree)) for c in modifiers)


def _is_indefinite(doc: Any, head_i: int) -> bool:
    h = doc[head_i]
    dets = [c.lower_ for c in h.children if c.dep_ in ("det", "nummod", "quantmod")]
    if any(d in _INDEFINITE or d.isdigit() for d in dets):
        return True
    # "Rings are placed", "The rings are placed on the board": a plural passive subject is the scene
    return h.tag_ in ("NNS", "NNPS") and all(d in ("the", "all", "some") for d in dets)


class SentenceAnalyser:
    """Runs the sentence-local steps on a parse: regions, predicates, roles, conditions, facts."""

    def __init__(self, profile: DomainProfile, labeller: RoleLabeller) -> None:
        self.profile = profile
        self.labeller = labeller

    def analyse(self, parsed: ParsedSentence) -> SentenceLocal:
        """Sentence-local analysis; a sentence longer than :data:`MAX_TOKENS` tokens is analysed
        on its first ``MAX_TOKENS`` tokens (the parse stays whole) and says so in ``extra``
        (``truncated_at_token``, ``tokens``): parts of the role scan grow with the square of the
        sentence, and a 10,000-word sentence is no procedure step anyway."""
        n = len(parsed.doc)
        if n <= MAX_TOKENS:
            return self._analyse(parsed)
        head = ParsedSentence(
            parsed.text, parsed.norm_text, parsed.offsets, parsed.doc[:MAX_TOKENS].as_doc(), parsed.remark
        )
        local = self._analyse(head)
        extra = {**local.extra, "truncated_at_token": MAX_TOKENS, "tokens": n}
        return SentenceLocal(parsed, local.actions, local.conditions, local.regions, extra)

    def _analyse(self, parsed: ParsedSentence) -> SentenceLocal:
        p = self.profile
        doc, text, off = parsed.doc, parsed.text, list(parsed.offsets)
        extra = {} if parsed.remark is None else {"remark": parsed.remark}
        if len(doc) == 0:
            return SentenceLocal(parsed, (), (), (), extra)
        regions = clause_regions(doc, p)
        preds, introduced = main_predicates(doc, regions, p)
        labelled = self.labeller.label(doc, preds, regions)
        conds: dict[tuple[int, int], LocalCondition] = {}
        for r in regions:
            if r.category in ("condition", "sequence", "loop", "other"):
                conds[(r.start, r.end)] = build_condition(doc, r.start, r.end, r.marker, r.marker_end, p, off, text)

        def ref(i: int | None) -> NounRef | None:
            if i is None:
                return None
            h = noun_head(doc[i])
            if h.pos_ not in ("NOUN", "PROPN", "PRON", "NUM", "ADJ"):
                return None
            if h.lower_ == "order" and any(c.dep_ == "acl" and c.tag_ == "VB" for c in h.children):
                return None  # "moves in order to grasp the ring": a purpose, not a thing
            return noun_ref(doc, h, p, off, text)

        def word_ref(c: Any, norm: str, pronoun: bool = False) -> NounRef:
            """A one-word phrase that is no noun: "home" in "returns home", "there"."""
            start, end = off[c.idx], off[c.idx + len(c.text) - 1] + 1
            return NounRef(
                start=start, end=end, text=text[start:end], head=c.lower_, norm=norm, token=c.i, pronoun=pronoun
            )

        by_pred = {r.predicate: r for r in labelled}
        arg0_of: dict[int, NounRef | None] = {}
        manner_of: dict[int, list[NounRef]] = {}
        out: list[LocalAction] = []
        for pr in labelled:
            v = doc[pr.predicate]
            tense, modal, form, passive, imperative = facts(v)
            arg0 = ref(pr.heads.get("ARG0"))
            arg1 = ref(pr.heads.get("ARG1"))
            arg2 = ref(pr.heads.get("ARG2"))
            spans = dict(pr.spans)
            manner = [r for r in (ref(i) for i in pr.manner_heads) if r is not None]
            use_verb = None
            let_fall = False  # "lets the ring fall (slip) onto the peg": letting it go
            let_take: NounRef | None = None  # "the first arm lets the second arm take the ring": that arm
            if pr.predicate in introduced:
                use = doc[introduced[pr.predicate]]
                use_verb = use.lemma_.lower()
                # "uses the second arm to ...", or in the passive "the second arm is used to ..."
                u_obj = next((c for c in use.children if c.dep_ in ("dobj", "nsubjpass")), None)
                gapped = _gapped_use(v, p)
                if gapped is not None:
                    u_obj = gapped[1]  # "... and the first arm to grasp it"
                if use.lemma_.lower() in p.causative_verbs and not _to_infinitive(v):
                    u_obj = None  # the caused verb's own subject is the one who acts
                own_subj = next((c for c in v.children if c.dep_ == "nsubj"), None)
                caused = ref(own_subj.i) if own_subj is not None and u_obj is None else None
                if caused is not None and arg1 is None and not (caused.agentive or caused.is_person):
                    # "lets the ring drop onto the peg": a thing made to act is what the action is
                    # done to (it was release(first_arm, peg)); the causer acts
                    arg1, arg0, own_subj = caused, None, None
                    spans["ARG1"] = spans.pop("ARG0", (caused.token, caused.token + 1))
                    let_fall = use_verb == "let"
                if u_obj is None and own_subj is not None:
                    # "employs the camera to locate": the parser made the instrument the subject
                    u_obj, arg0 = own_subj, None
                    spans.pop("ARG0", None)
                if u_obj is not None:
                    r0 = ref(u_obj.i)
                    if r0 is not None:
                        manner.insert(0, r0)
                        spans.setdefault("ARGM-MNR", (u_obj.left_edge.i, u_obj.right_edge.i + 1))
                if arg0 is None:
                    u_subj = next((c for c in use.children if c.dep_ == "nsubj"), None)
                    if u_subj is not None:
                        arg0 = ref(u_subj.i)
                        spans["ARG0"] = (u_subj.left_edge.i, u_subj.right_edge.i + 1)
                    tense, modal, form, passive, imperative = (*facts(use)[:3], passive, facts(use)[4])
                if (
                    use_verb in ("let", "allow")
                    and manner
                    and (manner[0].is_arm or manner[0].instrument)
                    and arg0 is not None
                    and (arg0.is_arm or arg0.instrument)
                ):
                    let_take = manner[0]
            aspect = None
            if _obliged(v, p):
                # "the first arm needs to grasp the ring": subject and tense are the obligation's
                # (the checker flags it as a modal)
                ob = v.head
                s0 = next((c for c in ob.children if c.dep_ in ("nsubj", "nsubjpass")), None)
                if s0 is not None and passive and arg1 is None:
                    # "the ring is to be grasped": the obligation's subject is what is done to
                    arg1 = ref(s0.i)
                    spans["ARG1"] = (s0.left_edge.i, s0.right_edge.i + 1)
                elif s0 is not None and arg0 is None:
                    arg0 = ref(s0.i)
                    spans["ARG0"] = (s0.left_edge.i, s0.right_edge.i + 1)
                tense, _o_modal, _o_form, _o_passive, imperative = facts(ob)
            if (v.dep_ == "xcomp" and (v.head.lemma_.lower() in p.aspectual_verbs or going_to(v.head))) or _begun_by(
                v, p
            ):
                # "the gripper keeps lifting the tissue", "starts by locating the ring": subject,
                # tense and modal are the aspect verb's
                asp = v.head if v.dep_ == "xcomp" else v.head.head
                aspect = asp.lemma_.lower()
                if arg0 is None:
                    s0 = next((c for c in asp.children if c.dep_ == "nsubj"), None)
                    if s0 is not None:
                        arg0 = ref(s0.i)
                        spans["ARG0"] = (s0.left_edge.i, s0.right_edge.i + 1)
                a_tense, a_modal, _a_form, _a_passive, a_imp = facts(asp)
                tense, modal, imperative = a_tense, a_modal, a_imp
                kept = next((c for c in asp.children if c.dep_ == "dobj" and c.i < v.i), None)
                if arg1 is None and kept is not None:
                    # "keeps the tissue lifted": the object kept in the state is the action's object
                    arg1 = ref(kept.i)
                    spans["ARG1"] = (kept.left_edge.i, kept.right_edge.i + 1)
            # "does not use the first arm to grasp", "does not keep lifting": the verb that carries
            # the action carries its negation too
            carrier = doc[introduced[pr.predicate]] if pr.predicate in introduced else None
            if carrier is None and aspect is not None:
                carrier = v.head
            neg = negation(carrier) if carrier is not None and "ARGM-NEG" not in spans else None
            if neg is not None:
                spans["ARGM-NEG"] = (neg.left_edge.i, neg.right_edge.i + 1)
            h = _shared_subject_verb(v, arg0_of, p) if arg0 is None else None
            if (
                h is not None
                and passive
                and not (v.dep_ == "conj" and facts(h)[3] and not any(c.dep_ in _SUBJECTS for c in v.children))
            ):
                # a passive shares only a passive's agent, and only with no subject of its own: "The
                # ring is grasped by the first arm and lifted off the peg" (the first arm lifts it;
                # in "... and it is moved to the peg", who moves it is not said)
                h = None
            if h is not None:
                if h.i in arg0_of:
                    arg0 = arg0_of[h.i]
                    if arg0 is not None and "ARG0" in by_pred.get(h.i, pr).spans:
                        spans["ARG0"] = by_pred[h.i].spans["ARG0"]
                elif h.pos_ == "VERB":
                    s0 = next((c for c in h.children if c.dep_ == "nsubj"), None)
                    if s0 is not None:
                        arg0 = ref(s0.i)
                        spans["ARG0"] = (s0.left_edge.i, s0.right_edge.i + 1)
                imperative = imperative and arg0 is None
                if not manner and arg0 is not None and not arg0.agentive and h.i in manner_of:
                    # "grasps the ring with the first arm and lifts it": the instrument is shared
                    manner = list(manner_of[h.i])
                if arg0 is not None and tense == "imperative":
                    tense = "present"
            # "releases the tissue and the camera selects": split a subject coordination the parser
            # built across two clauses.
            if arg0 is not None and arg0.conjuncts and out and out[-1].arg1 is None:
                first_tok = doc[arg0.token]
                prev_v = out[-1].token
                if prev_v < first_tok.i and all(
                    doc[k].pos_ in ("DET", "ADJ", "NOUN") for k in range(prev_v + 1, first_tok.i)
                ):
                    last = arg0.conjuncts[-1]
                    out[-1] = _replace(out[-1], arg1=_strip_conj(arg0))
                    arg0 = last
            if arg1 is None and not passive and p.canonical_verb(v.lemma_.lower()) not in p.motion_actions:
                # "grasps and lifts the ring": the object is shared by the coordinated verbs (not by a
                # move: in "the camera moves and identifies the ring", the camera moves itself)
                for c in v.children:
                    if c.dep_ == "conj" and c.pos_ == "VERB" and c.i in by_pred:
                        h1 = by_pred[c.i].heads.get("ARG1")
                        if h1 is not None and all(
                            doc[k].pos_ in ("CCONJ", "PUNCT", "ADV") for k in range(v.i + 1, c.i)
                        ):
                            arg1 = ref(h1)
                            spans["ARG1"] = by_pred[c.i].spans["ARG1"]
                        break
            off_place = (
                arg1 is not None
                and v.dep_ == "conj"
                and v.tag_ in ("VBN", "VBD")
                and any(c.dep_ == "prt" and c.lower_ in ("off", "out") for c in v.children)
                and not any(c.dep_ in ("nsubj", "nsubjpass") for c in v.children)
                and any(c.dep_ == "auxpass" for c in v.head.children)
            )
            if off_place:
                # "The ring is grasped by the first arm and lifted off the peg": the parser read "off"
                # as a particle and the peg as the object; the peg is the place, the ring the object
                arg1 = None
                spans.pop("ARG1", None)
            if (
                arg1 is None
                and v.dep_ == "conj"
                and (v.tag_ == "VBN" or off_place or passive)
                and v.head.pos_ == "VERB"
            ):
                # "The ring is grasped and lifted", "… grasped, lifted and placed": the passive
                # conjuncts share the subject of the first
                h = v.head
                while h.dep_ == "conj" and h.tag_ == "VBN" and h.head.pos_ == "VERB":
                    h = h.head
                subj = next((c for c in h.children if c.dep_ in ("nsubjpass", "nsubj")), None)
                if subj is not None and (h.tag_ == "VBN" or any(c.dep_ == "auxpass" for c in h.children)):
                    arg1 = ref(subj.i)
                    spans["ARG1"] = (subj.left_edge.i, subj.right_edge.i + 1)
                    passive = True
            if arg0 is None and passive:
                # "The ring is grasped and lifted by the first arm", "… grasped, lifted and placed
                # on the peg by the first arm": the by-phrase of the last conjunct is shared
                c = v
                while c is not None and arg0 is None:
                    c = next((w for w in c.children if w.dep_ == "conj" and w.tag_ == "VBN" and w.i in by_pred), None)
                    if c is None or any(
                        doc[k].pos_ not in ("CCONJ", "PUNCT", "ADV") and not doc[k].is_ancestor(c)
                        for k in range(v.i + 1, c.i)
                    ):
                        break
                    h0 = by_pred[c.i].heads.get("ARG0")
                    if h0 is not None:
                        arg0 = ref(h0)
                        spans["ARG0"] = by_pred[c.i].spans["ARG0"]
            if arg2 is None and (arg1 is None or arg1.is_arm or arg1.instrument):
                for c in v.children:
                    if c.dep_ in ("advmod", "npadvmod") and c.lower_ in p.noun_phrases:
                        # "returns home", "sends the arm back home": an adverb the profile knows as a place
                        arg2 = (ref(c.i) if c.pos_ in ("NOUN", "PROPN") else None) or word_ref(
                            c, p.noun_phrases[c.lower_]
                        )
                    elif (
                        c.dep_ == "advmod"
                        and c.lower_ in p.place_adverbs
                        and p.canonical_verb(v.lemma_) in p.motion_actions
                    ):
                        # "otherwise PSM2 moves there": a place said before, resolved as "to it" is
                        arg2 = word_ref(c, c.lower_, pronoun=True)
                    else:
                        continue
                    spans["ARG2"] = (c.i, c.i + 1)
                    break
            if arg2 is None and arg1 is not None and v.lemma_.lower() in p.carrying_verbs:
                # "carries the ring above the peg": the parser hung the place on the ring
                to = next((c for c in doc[arg1.token].children if c.dep_ == "prep" and c.lower_ in p.goal_preps), None)
                place = next((c for c in to.children if c.dep_ == "pobj"), None) if to is not None else None
                if to is not None and place is not None:
                    arg2 = ref(place.i)
                    spans["ARG2"] = (to.i, place.right_edge.i + 1)
                    if "ARG1" in spans:
                        spans["ARG1"] = (spans["ARG1"][0], to.i)
            arg0_of[pr.predicate] = arg0
            manner_of[pr.predicate] = manner
            lemma = v.lemma_.lower()
            verb = lemma
            prt_tok = (
                next((c for c in v.children if c.dep_ == "prt"), None)
                or next(
                    # "pulls the flap back": the parser made the particle an adverb
                    (
                        c
                        for c in v.children
                        if c.dep_ == "advmod" and c.i > v.i and f"{lemma} {c.lower_}" in p.phrasal_actions
                    ),
                    None,
                )
                or next(
                    # "pulls it free", "pulls the ring loose": the parser made the adjective a clause of
                    # its own or the ring's modifier (the ring was pulled, not taken off its peg)
                    (
                        c
                        for c in v.subtree
                        if c.lower_ in ("free", "loose")
                        and v.i < c.i <= v.i + 4
                        and c.pos_ == "ADJ"
                        and f"{lemma} {c.lower_}" in p.phrasal_actions
                    ),
                    None,
                )
            )
            prt = prt_tok.lower_ if prt_tok is not None else None
            if arg1 is None and prt_tok is not None and prt_tok.pos_ == "ADJ":
                # "pulls it free": the parser made "it" the adjective's subject
                small = next((c for c in prt_tok.children if c.dep_ == "nsubj"), None)
                if small is not None:
                    arg1 = ref(small.i)
                    spans["ARG1"] = (small.left_edge.i, small.right_edge.i + 1)
            framed = next(
                (
                    key
                    for c in v.children
                    if c.dep_ == "prep"
                    for g in c.children
                    if g.dep_ == "pobj"
                    for key in (f"{lemma} {c.lower_} {g.lemma_.lower()}",)
                    if key in p.phrasal_actions
                ),
                None,
            )
            action = None
            # ("pulls it up and off the peg": the parser joined "off" to the particle)
            particles = [c for c in v.children if c.dep_ == "prt"]
            offs = [*v.children, *(g for c in particles for g in c.children if g.dep_ == "conj")]
            off_phrasal = any(c.dep_ in ("prep", "conj") and c.lower_ == "off" for c in offs) and (
                f"{lemma} off" in p.phrasal_actions
            )
            # "lifts the ring clear of the peg", "pulls it out of the peg", "slides it away from its
            # peg": away from a place that taking a thing from is an extract ("take from peg" in the
            # profile), after a verb that moves it; it had been the lift or the pull alone, and the
            # ring stayed on its peg ("lifts the flap clear of the ROI" stays a lift)
            moving = p.verb_to_action.get(lemma) in ("lift", "pull", "move", "retract")
            clear_of, away = next(
                (
                    (c, q)
                    for c in (v.subtree if moving and prt is None else ())
                    if c.lower_ in ("clear", "out", "away") and v.i < c.i <= v.i + 4
                    for q in [_prep_off_a_place(c, ("of", "from"), p)]
                    if q is not None
                ),
                (None, None),
            )
            if clear_of is not None and away is not None:
                verb, action = f"{lemma} {clear_of.lower_} {away.lower_}", "extract"
                small = next((c for c in clear_of.children if c.dep_ == "nsubj"), None)
                if arg1 is None and small is not None:  # "lifts the ring/nsubj clear/ccomp of ..."
                    arg1 = ref(small.i)
                    spans["ARG1"] = (small.left_edge.i, small.right_edge.i + 1)
            # "pulls it up from the peg", "lifts it up off the peg": up and away from a place is
            # that phrasal verb's action (extract), not the particle's (lift)
            up_from = prt == "up" and (off_phrasal or framed is not None)
            if action is not None:
                pass  # away from the place, above
            elif prt and f"{lemma} {prt}" in p.phrasal_actions and not up_from:
                verb = f"{lemma} {prt}"
                action = p.phrasal_actions[verb]
            elif framed is not None:
                # "keeps the ring in view": the verb, the preposition and its noun name the action
                verb, action = framed, p.phrasal_actions[framed]
            elif off_phrasal:
                # "pulls it off the peg", "is lifted off the peg", "pulls it up off the peg": off a
                # place is the phrasal verb, which keeps its own object ("pulls the needle out of the
                # tissue" stays *pull*)
                verb = f"{lemma} off"
                action = p.phrasal_actions[verb]
            # "the gripper lets go": the parser makes "lets" an auxiliary of "go", or its subject
            let_aux = next(
                (c for c in v.children if c.dep_ in ("aux", "nsubj") and c.lower_ in ("let", "lets") and c.i < v.i),
                None,
            )
            if lemma == "go" and let_aux is not None:
                # "the second arm lets go": the parser made "lets" an auxiliary of "go"
                verb, action = "let go", "release"
                if arg0 is None or arg0.token == let_aux.i:
                    s0 = next((c for c in let_aux.children if c.dep_ == "nsubj"), None)
                    if s0 is not None:
                        arg0 = ref(s0.i)
                        spans["ARG0"] = (s0.left_edge.i, s0.right_edge.i + 1)
                arg1 = arg1 or _let_go_of(v, ref, spans)
            if lemma == "let" and any(c.lower_ == "go" for c in v.children):
                verb, action = "let go", "release"
                go = next(c for c in v.children if c.lower_ == "go")
                arg1 = arg1 or _let_go_of(go, ref, spans)
                if arg1 is None:
                    # "lets the ring go": the parser made the ring the subject of "go"
                    s1 = next((c for c in go.children if c.dep_ == "nsubj"), None)
                    if s1 is not None:
                        arg1 = ref(s1.i)
                        spans["ARG1"] = (s1.left_edge.i, s1.right_edge.i + 1)
                prt = "go"
            # "points the camera at the ring", "the camera is pointed at the ring": the tool pointed
            # is the instrument, the ring the object
            pointed = arg1 if arg1 is not None and arg1.instrument and not arg1.is_arm else None
            if action is None and not prt and (arg1 is None or pointed is not None) and (not passive or pointed):
                # "looks for the ring", "points at the peg": a verb + preposition the profile lists
                # (only with no object of its own: "pulls the needle out of the tissue" stays *pull*)
                # ("aims its endoscope at the ring": the parser may hang "at" on the tool)
                hung = list(doc[pointed.token].children) if pointed is not None else []
                for c in [*v.children, *hung]:
                    if c.dep_ == "prep" and f"{lemma} {c.lower_}" in p.phrasal_actions:
                        verb = f"{lemma} {c.lower_}"
                        action = p.phrasal_actions[verb]
                        if pointed is not None and "ARG1" in spans:
                            manner.insert(0, pointed)
                            spans.setdefault("ARGM-MNR", spans["ARG1"])
                        pobj = next((g for g in c.children if g.dep_ == "pobj"), None)
                        if pobj is not None:
                            for role, h in pr.heads.items():
                                if h == pobj.i and role != "ARG0":
                                    spans.pop(role, None)
                                    if role == "ARG2":
                                        arg2 = None
                            arg1 = ref(pobj.i)
                            spans["ARG1"] = (pobj.left_edge.i, pobj.right_edge.i + 1)
                        break
            if prt and prt != "go" and arg1 is None and not passive:
                # "lifts up the tissue": the parser hung the object under the particle
                pobj = next((c for c in prt_tok.children if c.dep_ == "pobj"), None) if prt_tok is not None else None
                if pobj is not None:
                    arg1 = ref(pobj.i)
                    spans["ARG1"] = (pobj.left_edge.i, pobj.right_edge.i + 1)
            if lemma in p.support_verbs and arg1 is not None and not prt:
                # "keeps track of the ring", "takes hold of the tissue": a bare action noun with "of"
                # is the action, on the of-object (it was keep/take = hold: grasp(third_arm, track))
                noun = doc[arg1.token]
                of = next((c for c in noun.children if c.dep_ == "prep" and c.lower_ == "of"), None)
                pobj = next((c for c in of.children if c.dep_ == "pobj"), None) if of is not None else None
                named = _nominal_action(noun.lower_, p, bare=True)
                if pobj is not None and named is not None and not any(c.dep_ == "det" for c in noun.children):
                    verb, action = f"{lemma} {noun.lower_} of", named
                    arg1 = ref(pobj.i)
                    spans["ARG1"] = (pobj.left_edge.i, pobj.right_edge.i + 1)
            if action is None and lemma in p.light_verbs and arg1 is not None:
                # "the retraction of the tissue is performed with the first arm": the noun is the action
                # a verb used as a noun ("performs the grasp") too, but not after a verb that also
                # docks or carries things ("carries the thread" is no threading)
                bare = lemma not in p.docking_verbs or prt is not None
                named = _nominal_action(doc[arg1.token].lower_, p, bare=bare)
                if named is not None:
                    verb, action = (f"{lemma} {prt}" if prt else lemma), named
                    of = next((c for c in doc[arg1.token].children if c.dep_ == "prep" and c.lower_ == "of"), None)
                    pobj = next((c for c in of.children if c.dep_ == "pobj"), None) if of is not None else None
                    arg1 = ref(pobj.i) if pobj is not None else None
                    if pobj is not None:
                        spans["ARG1"] = (pobj.left_edge.i, pobj.right_edge.i + 1)
                    else:
                        spans.pop("ARG1", None)
            state = next((c for c in v.children if c.dep_ in ("oprd", "acomp") and c.pos_ in ("ADJ", "VERB")), None)
            if action is None and lemma in p.aspectual_verbs and state is not None:
                # "keeps the gripper open": the action is the state it keeps (open), not "keep" (hold)
                named = p.canonical_verb(state.lemma_.lower())
                if named is not None:
                    verb, action = f"{lemma} {state.lower_}", named
            if action is None:
                # WordNet (slow to load) only for verbs that may be actions: not state or docking verbs
                quiet = lemma in p.state_verbs or lemma in p.state_unless_agent or lemma in p.docking_verbs
                action = canonical_action(lemma, p, use_wordnet=not quiet)
            upward = next((c for c in v.children if c.dep_ == "advmod" and c.lower_ in ("upward", "upwards")), None)
            if lemma == "pull" and not prt and upward is not None:
                # "Pull the flap upward": lifting it, as "pulls the flap up" is (it was pull, a move
                # of the tissue, which the planner only does to a lifted flap)
                verb, action = f"pull {upward.lower_}", "lift"
            if let_take is not None and action in p.taking_actions and arg1 is not None and not arg1.agentive:
                # "The first arm lets the second arm take the ring": the first arm hands it over (it
                # had been the first arm's own grasp)
                action, arg2 = "transfer", let_take
                manner = [m for m in manner if m is not let_take]
            if let_fall and action not in p.actions:
                # "lets the ring fall / slip": the thing does what the domain has no action for;
                # the arm that lets it lets go of it ("lets the ring drop" is already drop, a release)
                verb, action = f"let {lemma}", "release"
            lets_go = False  # "releases the ring onto the peg": placed, then let go (two actions)
            if action in p.placeable_actions and arg1 is not None and not prt and not (arg1.is_arm or arg1.instrument):
                # "lowers / drops / slides the ring onto the peg": it ends on the peg, which is placing it
                preps = p.place_preps | {"on"} if action == "release" else p.place_preps
                # a release's "on it" may hang from the thing ("releases the ring on it"): were it
                # the ring that is on it, placing it there again changes nothing
                hangs_on = (v, doc[arg1.token]) if action == "release" else (v,)
                onto = next((c for h in hangs_on for c in h.children if c.dep_ == "prep" and c.lower_ in preps), None)
                # "drops it there": the place the arm has just reached (the parser may hang "there" on the thing)
                there = next(
                    (
                        c
                        for h in (v, doc[arg1.token])
                        for c in h.children
                        if c.dep_ == "advmod" and c.lower_ in p.place_adverbs
                    ),
                    None,
                )
                if onto is None and there is not None:
                    onto = there
                elif (
                    onto is None
                    and lemma in p.dropping_verbs
                    and out
                    and out[-1].action in p.arriving_actions
                    and out[-1].arg2 is not None
                    and doc[out[-1].arg2.token].head.lower_ in p.goal_preps
                ):
                    # "carries it to the target peg and drops it": dropped where it was carried, as
                    # "drops it there" (it was a release in the air, and the ring never on the peg)
                    onto = doc[out[-1].arg2.token].head
                elif onto is not None and not any(
                    g.dep_ == "pobj" and (onto.lower_ != "on" or g.lower_ not in p.side_words) for g in onto.children
                ):
                    onto = None
                if onto is not None:
                    # releasing or dropping it there also lets go of it: the domain's place keeps
                    # it held (an arm lowers the ring onto the peg), so the text's release follows
                    lets_go = action == "release"
                    verb, action = f"{lemma} {onto.lower_}", "place"
            # "picks up the ring from its peg", "grasps it off the peg": taken, then off the peg (two
            # actions; it had been the grasp alone, and the ring stayed on its peg). The profile's
            # "take from <place>" says which places taking a thing from is an extract
            taken_off = action in p.taking_actions and _prep_off_a_place(v, ("from", "off"), p) is not None
            closed = arg1 if arg1 is not None else arg0  # "closes the gripper on", "the gripper closes on"
            shared = None
            if closed is None and v.dep_ == "conj":
                # "the grasper is brought to it and closes on the flap": the subject of the verb before
                s0 = next((c for c in v.head.children if c.dep_ in ("nsubj", "nsubjpass")), None)
                closed = shared = ref(s0.i) if s0 is not None else None
            # ("close it on the ring": what closes on a thing is an instrument, whatever "it" names)
            if action == "close" and closed is not None and (closed.instrument or closed.pronoun) and not passive:
                # "closes its gripper on the tissue", "the jaws close around the needle": closing an
                # instrument on a thing grasps it (it was close(Agent, gripper), which no planner knows)
                on = next(
                    (
                        c
                        for c in (*v.children, *doc[closed.token].children)
                        if c.dep_ == "prep" and c.lower_ in p.grip_preps
                    ),
                    None,
                )
                held = next((g for g in on.children if g.dep_ == "pobj"), None) if on is not None else None
                held_ref = ref(held.i) if held is not None else None
                if (
                    on is not None
                    and held is not None
                    and held_ref is not None
                    and held_ref.instrument is None
                    and not held_ref.is_arm
                ):
                    verb, action = f"{lemma} {on.lower_}", "grasp"
                    if arg2 is not None and arg2.token == held_ref.token:
                        arg2 = None
                        spans.pop("ARG2", None)
                    if (closed is arg1 or closed is shared) and arg0 is None:
                        manner.insert(0, closed)  # "Close the first gripper on the ring": its arm acts
                    arg1 = held_ref
                    spans["ARG1"] = (held.left_edge.i, held.right_edge.i + 1)
            # connectors
            condition = None
            until = None
            also_until: list[LocalCondition] = []
            nxt = False
            otherwise = False
            connectors: list[tuple[str, str]] = []
            if aspect is not None and aspect in p.connector_words("loop", "forbidden"):
                connectors.append(("ARGM-TMP", aspect))  # "keeps lifting": a loop the checker flags
            for role, (marker, s, e) in sorted(pr.connectors.items(), key=lambda kv: kv[1][1]):
                if marker == "if" and text[off[doc[s].idx] :][:7].lower() == "in case":
                    marker = "in case"  # as written: parser_input had it read as "if" (_in_case)
                connectors.append((role, marker))
                region = conds.get((s, e))
                # a forbidden connector (which the checker flags) is read as what it rewrites to:
                # "after" as "once", "while" as "until" with its clause negated (in the region)
                reading = p.connector_reading(marker)[0]
                if reading == "otherwise" or marker in p.connector_words("otherwise", "forbidden"):
                    otherwise = True  # "if not", "else" too
                elif reading == "until":
                    if until is not None and region is not None and region is not until:
                        # "While the ROI is hidden, it lifts the tissue until the force is too
                        # high": either ends the lift (the until had replaced the while)
                        also_until.append(region)
                    else:
                        until = region
                elif marker == "then" and any(
                    r.category == "condition" and r.end <= s and all(doc[k].is_punct for k in range(r.end, s))
                    for r in regions
                ):
                    pass  # "If the ring is close, then the arm grasps it": the if's "then", not a step
                elif reading in ("then", "once"):
                    nxt = True
                    if region is not None and marker != "once":
                        # "Once X" drops X (METHOD); "after X" keeps it, as the checker flags it
                        condition = condition or region
                elif region is not None and category_cond(marker, p):
                    condition = condition or region
            if action == "move" and _to_a_step(v):
                # "go back to step 2", "returns to step 3": a jump, which templates read as a repeat
                # of the procedure (the checker warns that it is the whole procedure); it was move(Agent)
                action, arg1, arg2 = "repeat", None, None
                spans.pop("ARG2", None)
            if action in p.homing_actions and any(r is not None and r.norm == "home" for r in (arg1, arg2)):
                # "retracts (withdraws) to its home position": the arm goes back, a move (it had
                # been retract(home), which no planner knows)
                action = "move"
            if (
                lemma in p.carrying_verbs
                and action not in (None, "move")
                and arg1 is not None
                and not arg1.agentive
                and any(c.dep_ == "prep" and c.lower_ in p.goal_preps for c in v.children)
            ):
                # "takes it (over) to the matching peg": carried there, a move (it was grasp)
                action = "move"
            if (lemma in ("do", "perform") or (lemma == "carry" and prt == "out")) and _done_again(
                v, arg1, arg0 is not None and arg0.is_arm, None if until is None else text[until.start : until.end], p
            ):
                # "Do the same for the remaining rings", "Do this for all rings", "These steps are
                # carried out for the remaining rings", "This is done again until the ROI can be
                # seen": a repeat of the procedure (it was do(Agent, this), move(Agent, step)); the
                # procedure's goal (or the until) says when it ends
                action, arg1, arg2 = "repeat", None, None
                spans.pop("ARG1", None)
            if lemma in ("try", "retry", "start") and arg1 is None and (_again(v) or lemma == "retry" or prt == "over"):
                # "we try again with another point", "start over": the procedure again (it had been
                # try(Agent), which no planner knows)
                action, arg2 = "repeat", None
            going_on = arg0 or arg1
            if (
                lemma in ("go", "carry")
                and (
                    # ("Carry on until ...", "Go on like this until ...": an imperative too)
                    prt == "on"
                    # "Keep going until the target structure can be seen": no one goes anywhere
                    or (lemma == "go" and v.dep_ == "xcomp" and v.head.lemma_.lower() in ("keep", "continue"))
                )
                and (
                    going_on is None
                    or going_on.head in p.repeat_objects
                    or going_on.head in _DONE_AGAIN
                    # "The camera arm and the gripper arms go on like this until ...": the robot
                    or (
                        (going_on.agentive or going_on.is_person or going_on.head in ("we", "you"))
                        and any(_like_this(c) for c in v.children)
                    )
                )
                and not any(
                    c.dep_ in ("xcomp", "prep", "dobj", "advmod") and c.i > v.i and not _like_this(c)
                    for c in v.children
                )
            ):
                # "The task goes on until every ring is on its peg", "This carries on until ...": the
                # procedure repeats (it was a move to nowhere, or a scene); not "goes on to the peg"
                action, arg1, arg2 = "repeat", None, None
                spans.pop("ARG1", None)
            if _on_to_the_next(v, lemma, prt, arg0, p):
                # "Move on to the next ring", "Then the robot goes on to the next one", "Proceed to
                # the next point": the procedure again, for one more thing (it was move(Agent, ring))
                action, arg1, arg2 = "repeat", None, None
                spans.pop("ARG1", None)
                spans.pop("ARG2", None)
            if (
                lemma in ("start", "begin")
                and (
                    going_on is None
                    or going_on.head in p.repeat_objects
                    or going_on.is_person
                    or going_on.head in ("we", "you")
                )
                and any(c.dep_ in ("advmod", "prt") and c.lower_ in ("again", "over", "anew") for c in v.children)
            ):
                # "the whole procedure starts again", "The procedure begins anew", "we start again
                # at step 1", "Start over": a repeat (it was a scene, nothing, or start(Agent))
                action, arg1, arg2 = "repeat", None, None
                spans.pop("ARG1", None)
            if (
                action in ("move", "transfer")
                and arg0 is not None
                and not (arg0.agentive or arg0.is_person or arg0.is_robot or arg0.pronoun)
                and arg1 is None
                and arg2 is not None
                and arg2.agentive
                and not passive
            ):
                # "the ring goes (passes) to the other arm": the thing handed over, a transfer (it had
                # been move(Agent, arm), which no planner knows)
                action, arg1, arg0 = "transfer", arg0, None
                spans["ARG1"] = spans.pop("ARG0")
            loop = action == "repeat"
            if loop and (arg1 is None or arg1.head in p.repeat_objects or passive):
                subj = arg1 if passive else (arg1 or arg0)
                if subj is not None and subj.head in p.repeat_objects:
                    arg1 = subj
                if passive or (arg0 is not None and arg0.head in p.repeat_objects):
                    arg0 = None
            # state verbs: the sentence describes the scene
            agentive = (
                (arg0 is not None and (arg0.agentive or arg0.is_person or arg0.pronoun or arg0.is_robot))
                or any(m.agentive for m in manner)
                or imperative
                or use_verb is not None
            )
            has_connector = bool(connectors)
            state = lemma in p.state_verbs or _verifies(v, p)
            # "The ring is carried to the target peg": a thing moved to a place, not one that carries
            moved = action == "move" and any(c.dep_ == "prep" and c.lower_ in p.goal_preps for c in v.children)
            if (
                lemma in p.state_unless_agent
                and not agentive
                and not (passive and has_connector)
                and not moved
                and not loop  # "The procedure carries on until ...": a repeat
            ):
                state = True
            if (
                passive
                and not agentive
                and not has_connector
                and arg1 is not None
                and _is_indefinite(doc, arg1.token)
                and not loop
                # "A grasp site is picked": choosing or finding a thing is an event, a step; "A ring
                # is placed on each peg", "Four rings are selected for the task" say how the scene is
                and not (action in p.perception_actions and doc[arg1.token].tag_ in ("NN", "NNP"))
            ):
                state = True
            if passive and not agentive and not has_connector and not loop and _one_by_one(v):
                # "Each ring is transferred in turn", "The rings are moved one by one": how the task
                # goes as a whole, before its steps; it had been the first step (transfer(Agent, ring))
                state = True
            if (
                (action in p.motion_actions or action == "wait")
                and arg0 is not None
                and not agentive
                and not passive
                and not has_connector
                and doc[arg0.token].pos_ in ("NOUN", "PROPN")
            ):
                # "The ring goes to the peg of its colour", "The flap moves up": a thing that moves
                # of itself says where things end up (a goal, an outcome), not a step an arm does;
                # so does one that stops or waits ("Each ring must end on the peg of its colour")
                state = True
            if action not in p.actions and not agentive and not has_connector:
                # a verb outside the domain's actions, said of a thing ("Grey pegs serve as
                # obstacles", "The ring falls on the board"): the sentence describes
                state = True
            if (
                arg0 is not None
                and not agentive
                and not passive
                and not loop
                and not arg0.pronoun
                and _abstract_subject(doc[arg0.token], p)
            ):
                # "Suturing closes a wound with a thread", "The procedure exposes the ROI": a generic
                # statement about an activity, not a step some arm or person performs
                state = True
            if lemma in p.composition_verbs and _names_arms(v, p):
                state = True  # "The robot has three arms", "is composed of three arms": the set-up
            source = None
            for c in v.children:
                if c.dep_ == "prep" and c.lower_ == "from":
                    source = ref(noun_head(c).i)
                    break
            proverb = lemma == "do" and (
                (arg1 is not None and doc[arg1.token].lower_ in p.proverb_words)
                # "the second arm does it again": its action before, once more
                or (
                    arg0 is not None
                    and arg0.is_arm
                    and arg1 is not None
                    and doc[arg1.token].lower_ in ("it", "this", "that")
                    and _again(v)
                )
                or any(c.dep_ == "advmod" and c.lower_ in p.proverb_words for c in v.children)
                # "otherwise, the second arm does", "the second arm does too": the verb left out
                or (
                    arg1 is None
                    and not prt
                    and not passive
                    and not any(c.dep_ in ("xcomp", "ccomp", "dobj", "prep", "acomp") and c.i > v.i for c in v.children)
                )
            )
            if proverb:
                spans.pop("ARG1", None)
                arg1 = next((m for m in manner if not m.agentive and not m.is_person), None)
                manner = [m for m in manner if m is not arg1]
            verb_lo, verb_hi = v.i, v.i + 1
            if prt == "go":
                verb_hi = next(c.i for c in v.children if c.lower_ == "go") + 1
            elif prt_tok is not None:
                verb_hi = max([prt_tok.i, *(c.i for c in v.children if c.dep_ == "prt")]) + 1
            out.append(
                LocalAction(
                    token=v.i,
                    verb=verb,
                    action=action,
                    verb_span=_char_span(parsed, verb_lo, verb_hi)
                    if verb_hi == verb_lo + 1
                    else (_char_span(parsed, v.i, v.i + 1)[0], _char_span(parsed, verb_hi - 1, verb_hi)[1]),
                    roles={k: _char_span(parsed, s, e) for k, (s, e) in spans.items() if e > s},
                    arg0=arg0,
                    arg1=arg1,
                    arg2=arg2,
                    manner=tuple(manner),
                    tense=tense,
                    modal=modal,
                    form=form,
                    passive=passive,
                    imperative=imperative,
                    condition=condition,
                    otherwise=otherwise,
                    next=nxt,
                    until=until,
                    also_until=tuple(also_until),
                    loop=loop,
                    state=state,
                    connectors=tuple(connectors),
                    use_verb=use_verb,
                    source=source,
                    coordination=next((c.lower_ for c in v.children if c.dep_ == "cc"), None)
                    if v.dep_ != "conj"
                    else next((c.lower_ for c in v.head.children if c.dep_ == "cc"), None),
                    proverb=proverb,
                )
            )
            if taken_off:
                out.append(_replace(out[-1], action="extract", coordination="and"))
            if lets_go:
                placed = out[-1]
                out.append(
                    _replace(
                        placed,
                        verb=lemma,
                        action="release",
                        arg2=None,
                        roles={k: r for k, r in placed.roles.items() if k != "ARG2"},
                        coordination="and",
                    )
                )
        out.extend(_gapped_otherwise(parsed, out, ref, p))
        return SentenceLocal(parsed, tuple(out), tuple(conds[k] for k in sorted(conds)), tuple(regions), extra)


def _gapped_otherwise(
    parsed: ParsedSentence, out: list[LocalAction], ref: Callable[[int | None], NounRef | None], p: DomainProfile
) -> list[LocalAction]:
    """An otherwise that leaves out its verb: "the first arm grasps it; otherwise, the second arm",
    "Approach the ring with arm 1 if it is close, else with arm 2", "otherwise, the second arm is
    used". It is the action before it, by the arm it names, as "otherwise, the second arm does" is
    (it had no action at all, and the branch was lost without a word)."""
    doc = parsed.doc
    markers = [m.split() for m in p.connector_phrases("otherwise")]
    added: list[LocalAction] = []
    for t in doc:
        # "otherwise", "else", "if not" (followed by a comma: not "if not visible")
        n = next((len(m) for m in markers if [w.lower_ for w in doc[t.i : t.i + len(m)]] == m), 0)
        if not n or (n > 1 and (t.i + n >= len(doc) or doc[t.i + n].text != ",")):
            continue
        tail = []
        for w in doc[t.i + n :]:
            if w.lower_ == ";":
                break
            tail.append(w)
        # no verb of its own, or only a use-verb with no purpose: "otherwise, the second arm is used"
        verbs = [w for w in tail if w.pos_ in ("VERB", "AUX") and not (w.pos_ == "AUX" and w.lemma_ == "be")]
        if any(w.lemma_.lower() not in p.use_verbs for w in verbs) or any(
            t.i < a.token <= tail[-1].i for a in out if tail
        ):
            continue
        # the arm named ("otherwise, the surgeon uses the second arm": not the surgeon)
        named = [
            (w, r)
            for w in tail
            if w.pos_ in ("NOUN", "PROPN") or w.lower_ == "one"
            for r in [ref(w.i)]
            # ("otherwise, use the other one": the arm of the same kind, which the pipeline names)
            if r and (r.is_arm or r.instrument or (r.other and r.head == "one"))
        ]
        before = [a for a in out if a.token < t.i and not a.otherwise]
        if not named or not before:
            continue
        head, arm = named[0]
        # the whole branch before: "reaches it and grasps it; otherwise, the second arm" does both
        group = [before[-1]]
        while group[0].coordination == "and" and len(group) < len(before):
            group.insert(0, before[-len(group) - 1])
        # the phrase itself: the parser may have made the arm the root of the whole sentence
        phrase = [w.i for w in head.subtree if tail[0].i <= w.i <= tail[-1].i and not w.is_punct]
        span = _char_span(parsed, min(phrase), max(phrase) + 1)
        for j, prev in enumerate(group):
            by_manner = prev.arg0 is None or not (prev.arg0.is_arm or prev.arg0.instrument)
            role = "ARGM-MNR" if by_manner else "ARG0"
            added.append(
                _replace(
                    prev,
                    token=head.i,
                    verb_span=span,
                    roles={
                        **{k: r for k, r in prev.roles.items() if k in ("ARG1", "ARG2")},
                        "ARGM-DIS": _char_span(parsed, t.i, t.i + n),
                        role: span,
                    },
                    arg0=prev.arg0 if by_manner else arm,
                    manner=(arm,) if by_manner else (),
                    condition=None,
                    otherwise=True,
                    next=False,
                    until=None,
                    connectors=(("ARGM-DIS", " ".join(w.lower_ for w in doc[t.i : t.i + n])),),
                    coordination=prev.coordination if j else None,
                )
            )
    return added


def category_cond(marker: str, profile: DomainProfile) -> bool:
    return marker in profile.connector_phrases("condition")


def _replace(a: LocalAction, **kw: Any) -> LocalAction:
    from dataclasses import replace

    return replace(a, **kw)


def _strip_conj(r: NounRef) -> NounRef:
    from dataclasses import replace

    return replace(r, conjuncts=())


def _let_go_of(go: Any, ref: Any, spans: dict[str, tuple[int, int]]) -> Any:
    """The object of "lets go of the thread", which hangs under "go ... of" (or None)."""
    of = next((c for c in go.children if c.dep_ == "prep" and c.lower_ == "of"), None)
    pobj = next((c for c in of.children if c.dep_ == "pobj"), None) if of is not None else None
    if pobj is None:
        return None
    spans["ARG1"] = (pobj.left_edge.i, pobj.right_edge.i + 1)
    return ref(pobj.i)


def _joined_by_adverbs(v: Any) -> bool:
    """A finite verb that the parser hung as an adverbial clause under the verb it is joined to,
    through adverbs ("grasps the tissue firmly and slowly lifts/advcl it") or in a list ("moves to
    the ring, grasps/advcl it, lifts it, and ...")."""
    return bool(
        v.dep_ == "advcl"
        and v.tag_ in ("VBZ", "VBP")
        and v.head.i < v.i
        and (any(w.dep_ == "cc" and v.head.i < w.i < v.i for w in v.subtree) or v.doc[v.i - 1].text == ",")
    )


def _shared_subject_verb(v: Any, done: Container[int], profile: DomainProfile) -> Any:
    """The verb whose subject ``v`` shares, when ``v`` has none of its own (None otherwise).

    "grasps the ring and lifts it": ``lifts`` is a conj of ``grasps`` (the nearest conj head whose
    agent is already known, in ``done``, else the first of the chain). In a list of three ("The
    first arm grasps the ring, lifts it and places it") the parser hangs the first verb under the
    second as a ccomp before a comma; the list still shares the first verb's subject. So does a
    verb the parser leaves as a loose dep after a comma ("reaches the ring, then grasps it").
    """
    if v.dep_ == "conj":
        h = v.head
        if continues_main_clause(v, profile):
            h = h.head  # "passes it on if the peg is far away, and puts it on the peg": the pass's
        while h.dep_ == "conj" and h.i not in done:
            h = h.head
        return h
    if v.dep_ in ("dep", "parataxis") and v.tag_ in ("VBZ", "VBP") and v.head.pos_ == "VERB" and v.head.i < v.i:
        return v.head  # "The first arm reaches the ring, then grasps it"
    if _participle_step(v, profile):
        return v.head  # "The first arm grasps the ring, extracting it"
    if _listed_imperative(v):
        return v.head  # "Arm 1: move it over the peg, release it"
    if _joined_by_adverbs(v):
        return v.head
    if v.dep_ == "ROOT":
        doc = v.doc
        for c in v.children:
            after = c.right_edge.i + 1
            if c.dep_ == "ccomp" and c.pos_ == "VERB" and after < v.i and doc[after].text == ",":
                return c
    return None
