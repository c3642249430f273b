"""PropBank-style semantic roles derived from the dependency parse, behind a ``RoleLabeller`` interface.

No PropBank labeller with weights can be installed offline, so :class:`DependencyRoleLabeller`
reads roles off the parse: ``nsubj`` → ARG0, ``dobj`` → ARG1, passive ``nsubjpass`` → ARG1 and
the ``by`` agent → ARG0 (the small English model has no Voice feature, so passive is read from
``nsubjpass``/``auxpass``), destination/source prepositions → ARG2, ``with``/``via``/``using``
phrases → ARGM-MNR, ``at``/``near`` → ARGM-LOC, condition clauses (if/in case/when) → ARGM-ADV,
``otherwise`` → ARGM-DIS, temporal and loop markers (then/first/once/until) → ARGM-TMP.

Clause-level connectors are assigned by position inside a *segment* (a stretch between
semicolons, or starting at "otherwise") rather than by the attachment the parser chose, because
the small model often attaches an if-clause or an until-clause to the wrong verb: a clause that
opens a segment governs every main verb after it in that segment, a trailing clause governs the
nearest main verb before it, and an until-clause runs to the end of its segment. A neural
labeller can replace this one by implementing :class:`RoleLabeller`.
"""

from __future__ import annotations

from collections.abc import Container
from dataclasses import dataclass, field, replace
from typing import Any, Protocol

from core.profile import DomainProfile

PRONOUNS = frozenset({"it", "they", "them", "itself", "themselves", "this", "these", "those", "one"})
_NP_LEFT_DEPS = frozenset(
    {"det", "amod", "compound", "nummod", "poss", "nmod", "quantmod", "predet", "advmod", "npadvmod"}
)
_DETERMINERS = frozenset(
    {
        "the",
        "a",
        "an",
        "this",
        "that",
        "these",
        "those",
        "its",
        "their",
        "his",
        "her",
        "our",
        "your",
        "my",
        "all",
        "each",
        "every",
        "some",
        "any",
        "both",
        "another",
        "other",
        "its own",
        "same",
        "one",
        "no",
        "next",
        "still",
        "current",
        "given",
        "new",
        "remaining",
        "further",
    }
)
_OTHER_WORDS = frozenset({"other", "another", "remaining", "opposite", "free", "idle"})
_ANAPHORIC = frozenset({"same", "this", "that"})  # "the same arm", "this gripper": the one just named


@dataclass(frozen=True)
class NounRef:
    """A noun phrase as the pipeline needs it: where it is, what it names, and whether it names an arm."""

    start: int  # char offsets relative to the sentence text
    end: int
    text: str
    head: str  # head lemma, lower case
    norm: str  # normalised name: "ring", "roi", "first_arm", "gripper", "it"
    token: int  # head token index in the parse
    ordinals: tuple[int, ...] = ()
    # "the left arm", "the right gripper": which arm is the setup's (core.agents), in the order it names them
    sides: tuple[str, ...] = ()
    instrument: str | None = None  # canonical instrument named by the phrase ("gripper")
    is_arm: bool = False
    is_person: bool = False
    is_robot: bool = False
    pronoun: bool = False
    other: bool = False  # "the other arm", "another gripper"
    relative: bool = False  # "the arm that holds the ring"
    anaphoric: bool = False  # "the same arm", "this gripper": the one just named
    plural: bool = False
    conjuncts: tuple[NounRef, ...] = ()
    alternative: bool = False  # joined by "or" / "nor" ("the first or the second arm"): one of them
    every: bool = False  # plural or quantified ("the grippers", "each gripper", "both arms"): all of them
    both: bool = False  # "both arms": two of them
    each: bool = False  # "each arm", "all arms", "every arm": every one of them

    @property
    def agentive(self) -> bool:
        """Names an arm or an instrument (a candidate robot agent)."""
        return self.is_arm or self.instrument is not None


@dataclass(frozen=True)
class PredicateRoles:
    """The roles of one predicate: token ranges ``[start, end)`` and the head token of each argument."""

    predicate: int
    spans: dict[str, tuple[int, int]]
    heads: dict[str, int]
    manner_heads: tuple[int, ...] = ()  # every noun named in a manner/instrument phrase, in order
    connectors: dict[str, tuple[str, int, int]] = field(default_factory=dict)  # role -> (marker, region start, end)


class RoleLabeller(Protocol):
    def label(self, doc: Any, predicates: list[int], regions: list[ClauseRegion]) -> list[PredicateRoles]: ...


# -- clause regions --------------------------------------------------------------------------


@dataclass(frozen=True)
class ClauseRegion:
    """A subordinate clause introduced by a marker: "if the ring is close to the first arm"."""

    marker: str  # "if", "in case", "once", "until", "when", ...
    category: str  # "condition" | "sequence" | "loop" | "otherwise" | "other"
    start: int  # token range [start, end) of the whole clause, marker included
    end: int
    segment: int
    marker_start: int = 0
    marker_end: int = 0


def otherwise_markers(doc: Any, profile: DomainProfile) -> dict[int, tuple[str, int]]:
    """Where the alternative of a condition is written in the profile's words, by its first token:
    (marker, length in tokens). "otherwise" anywhere; "else", "or else", "alternatively" where a
    clause starts (not "anything else"), the longest first, so the "else" of "or else" is no marker
    of its own. Not "if not": a condition's own word, which opens its clause like an if."""
    conditional = {m.split()[0] for m in profile.connector_phrases("condition")}
    markers = sorted(
        (m.split() for m in profile.connector_phrases("otherwise") if m.split()[0] not in conditional),
        key=lambda parts: -len(parts),
    )
    out: dict[int, tuple[str, int]] = {}
    k = 0
    while k < len(doc):
        words = [w.lower_ for w in doc[k : k + 3]]
        prev = doc[k - 1] if k else None
        found = next(
            (
                parts
                for parts in markers
                if words[: len(parts)] == parts
                and (
                    parts == ["otherwise"]
                    or prev is None
                    or prev.is_punct
                    or (prev.pos_ == "CCONJ" and len(parts) == 1)
                )
            ),
            None,
        )
        if found is None:
            k += 1
            continue
        out[k] = (" ".join(found), len(found))
        k += len(found)
    return out


def otherwise_tokens(doc: Any, profile: DomainProfile) -> set[int]:
    """Every token of the :func:`otherwise_markers` of ``doc``."""
    return {k + j for k, (_m, n) in otherwise_markers(doc, profile).items() for j in range(n)}


def segments(doc: Any, profile: DomainProfile | None = None) -> list[int]:
    """Segment number of each token: a new segment starts after ``;``/``:`` and at "otherwise"
    (with a ``profile``, at its other words for it too: "else", "alternatively")."""
    starts = otherwise_markers(doc, profile) if profile is not None else {}
    seg = 0
    out: list[int] = []
    for t in doc:
        if (t.lower_ == "otherwise" or t.i in starts) and out:
            seg += 1
        out.append(seg)
        if t.text in (";", ":"):
            seg += 1
    return out


def _marker_of(doc: Any, t: Any, profile: DomainProfile) -> tuple[str, int] | None:
    """The (possibly multi-word) marker starting at token ``t``, with its length in tokens."""
    words = [w.lower_ for w in doc[t.i : t.i + 4]]
    known: list[str] = []
    for cat in profile.connectors.values():
        for which in ("allowed", "forbidden"):
            known.extend(cat.get(which, ()))
    for m in sorted(set(known), key=lambda s: -len(s.split())):
        parts = m.split()
        if words[: len(parts)] == parts:
            after = doc[t.i + len(parts)] if t.i + len(parts) < len(doc) else None
            if m == "if not" and after is not None and after.pos_ == "DET":
                continue  # "if not all rings are on their pegs": an if whose clause is negated
            return m, len(parts)
    return None


def _sequence_phrase(doc: Any, t: Any, profile: DomainProfile) -> tuple[str, int] | None:
    """ "After that, ...", "Following this, ...": a preposition and a demonstrative that the
    profile rewrites to "then" (a step after the last one), as (marker, length in tokens)."""
    if t.dep_ != "prep" or t.i + 1 >= len(doc):
        return None
    obj = doc[t.i + 1]
    phrase = f"{t.lower_} {obj.lower_}"
    if phrase not in profile.connector_rewrites or profile.connector_reading(phrase)[0] != "then":
        return None
    return (phrase, 2) if obj.dep_ == "pobj" and obj.head.i == t.i and obj.tag_ == "DT" else None


def category_of(marker: str, profile: DomainProfile) -> str:
    for cat, entry in profile.connectors.items():
        if marker in entry.get("allowed", ()):
            return cat
    for cat, entry in profile.connectors.items():
        if marker in entry.get("forbidden", ()):
            return cat
    return "other"


def _cut_main_clause(doc: Any, start: int, end: int, profile: DomainProfile) -> int:
    """End a condition clause before a main clause the parser put inside it.

    "If the ring is close to the first arm the first arm grasps it, ..." (no comma): after the
    condition's own predicate, an arm/instrument/person phrase followed by a finite verb starts
    the main clause.
    """
    preds = [k for k in range(start, end) if doc[k].pos_ in ("VERB", "AUX")]
    if not preds:
        return end
    for k in range(preds[0] + 1, end):
        w = doc[k]
        if w.pos_ != "VERB" or w.tag_ not in ("VBZ", "VBP"):
            continue
        j = k - 1
        while j > preds[0] and doc[j].pos_ in ("ADV", "PART"):
            j -= 1
        head = doc[j]
        lemma = head.lemma_.lower()
        named = lemma in profile.arm_nouns or lemma in profile.person_nouns or lemma in profile.robot_nouns
        if not (named or profile.instrument(lemma)):
            continue
        lo = j
        while lo - 1 > preds[0] and doc[lo - 1].pos_ in ("DET", "ADJ", "NUM") and doc[lo].pos_ != "DET":
            lo -= 1
        if doc[lo - 1].lower_ in ("and", "or") and any(doc[m].text == "," for m in range(k, len(doc))):
            # "If the ring is on a peg and the first arm holds it, ...": a second state of the
            # condition, joined to it before its comma (it had been a grasp step)
            continue
        return lo
    return end


_SURE_DEPS = ("acomp", "oprd", "ccomp", "amod", "xcomp")


def verification(v: Any, verbs: Container[str]) -> Any | None:
    """The last word of ``v`` when it asks for a state to hold and is no step: a verb of checking
    (``verbs``: "check", "verify", "make sure") with a clause: "Check whether the ring is on a peg",
    "Make sure that the gripper is open" ("sure" is the last word), "The camera checks whether the
    ring is on a peg" (whoever checks: the planners know no check, and the state is the condition
    of the steps it decides; the camera's check had been identify(third_arm) ← on(ring, peg), and
    no plan was found). None otherwise: "The camera checks the ring" is the camera's step."""
    sure = next((c for c in v.children if c.lower_ in ("sure", "certain") and c.dep_ in _SURE_DEPS), None)
    name = f"{v.lemma_.lower()} {sure.lower_}" if sure is not None else v.lemma_.lower()
    if name not in verbs:
        return None
    clause = any(
        c.dep_ in ("ccomp", "advcl") and (c.pos_ in ("VERB", "AUX") or c.tag_.startswith("VB") or c.tag_ == "MD")
        for c in (*v.children, *(sure.children if sure is not None else ()))
    )
    if not clause:
        return None
    return sure if sure is not None and sure.i > v.i else v


def inverted_condition(doc: Any, t: Any, markers: Container[str]) -> bool:
    """``t`` opens an inverted condition: "*Should* the ROI still be covered, pull the flap" (one of
    ``markers``, an auxiliary before its subject at the opening of the sentence, a comma after it).
    The clause regions and the checker both read it from here."""
    return (
        t.lower_ in markers
        and t.dep_ == "aux"
        and t.head.pos_ in ("VERB", "AUX")
        and any(c.dep_ in ("nsubj", "nsubjpass") and c.i > t.i for c in t.head.children)
        and all(w.is_punct or w.pos_ in ("ADV", "CCONJ") for w in doc[: t.i])
        and any(w.text == "," for w in doc[t.i :])
    )


def where_in_clause(t: Any) -> bool:
    """ "moves back to where it started", "the hand-off position, where the ring is passed", "the
    point where the flap is thinnest": a "where" inside its sentence says a place; only one that
    opens the sentence (or a part after ";") is a condition ("Where the peg is too far for that
    arm, ...")."""
    return t.lower_ == "where" and t.i > 0 and t.doc[t.i - 1].text not in (";", ":")


def _steps_joined_after(clause_head: Any, profile: DomainProfile) -> list[Any]:
    """ "... passes it on if the peg is far away, and puts it on the peg": the parser joined the
    next step to the condition's verb; an action verb with no subject of its own after the
    condition of a thing (not an arm's) is the main clause going on, not a part of the condition
    (which had been ``... ∧ place(peg)``, and the place was lost)."""
    subj = next((c for c in clause_head.children if c.dep_ in ("nsubj", "nsubjpass")), None)
    if subj is None or is_arm_head(subj, profile) or profile.instrument(subj.lemma_.lower()) is not None:
        return []
    return [
        c
        for c in clause_head.children
        if c.dep_ == "conj"
        and c.pos_ == "VERB"
        and c.tag_ in ("VBZ", "VBP", "VB")
        and not any(g.dep_ in ("nsubj", "nsubjpass", "aux", "auxpass") for g in c.children)
        and c.lemma_.lower() in profile.verb_to_action
        and c.lemma_.lower() not in profile.state_verbs
    ]


def continues_main_clause(v: Any, profile: DomainProfile) -> bool:
    """``v`` is one of the :func:`_steps_joined_after` a condition that follows its main verb: it
    belongs to that main verb (its clause, its subject), not to the condition."""
    h = v.head
    return v.dep_ == "conj" and h.dep_ == "advcl" and h.head.i < h.i and v in _steps_joined_after(h, profile)


def _opens_a_clause(doc: Any, start: int) -> bool:
    """The region at ``start`` follows "and" or "or" (an adverb between: "and then if ..."): it
    opens the next clause, not ends the one before."""
    k = start - 1
    while k >= 0 and doc[k].pos_ == "ADV":
        k -= 1
    return k >= 0 and doc[k].pos_ == "CCONJ"


_TIME_NOUNS = frozenset({"time", "moment", "instant", "stage", "phase", "step", "day", "minute", "second"})


def _then_after(doc: Any, start: int, end: int) -> int:
    """Where an until's states end: before ", then" (", and then", "and then") with the next step
    ("lifts the tissue until the ROI is visible, and then it releases the tissue"), which had been
    one more state of the until (``visible(roi) ∧ release(roi, tissue)``); else ``end``."""
    for k in range(start + 2, end - 1):
        if (
            doc[k].lower_ == "then"
            and doc[k - 1].text in (",", "and")
            and doc[k + 1].pos_ in ("VERB", "PRON", "DET", "PROPN")
        ):
            cut = k - 1
            while cut > start + 1 and doc[cut - 1].text in (",", "and"):
                cut -= 1
            return cut
    return end


def clause_regions(doc: Any, profile: DomainProfile) -> list[ClauseRegion]:
    """Every marked subordinate clause (condition, temporal, loop) with the tokens it covers."""
    segs = segments(doc, profile)
    alternatives = otherwise_tokens(doc, profile)
    out: list[ClauseRegion] = []
    n = len(doc)
    covered_upto = -1
    for t in doc:
        if t.i <= covered_upto:
            continue
        # "... releases it when the force is too high": a wh-adverb opens its clause like a mark
        wh_mark = t.dep_ == "advmod" and t.tag_ == "WRB" and t.head.dep_ == "advcl" and t.head.i > t.i
        # "... goes to the point when it can reach it": the parser made the clause a relative
        # clause of the place (and the condition was lost); not "the moment when ..."
        wh_mark = wh_mark or (
            t.lower_ == "when"
            and t.dep_ == "advmod"
            and t.head.dep_ == "relcl"
            and t.head.i > t.i
            and t.head.head.lemma_.lower() not in _TIME_NOUNS
        )
        is_mark = (
            t.dep_ == "mark"
            or wh_mark
            or (t.i == 0 or doc[t.i - 1].text in (",", ";", ":"))
            or t.lower_ in ("until", "once")
        )
        inverted = inverted_condition(doc, t, profile.inversion_markers)
        if (t.pos_ not in ("SCONJ", "ADP", "ADV") and not inverted) or where_in_clause(t):
            continue
        found = (t.lower_, 1) if inverted else _marker_of(doc, t, profile)
        if found is None:
            continue
        marker, length = found
        if not is_mark and not (length > 1 and doc[t.i + length - 1].dep_ == "mark"):
            # "... lifts it as long as the ROI is hidden": only the phrase's last word is a mark;
            # "... reaches it in case it is close": "case" is the object of "in", and a clause follows
            nxt = doc[t.i + length] if t.i + length < n else None
            subj = nxt.head if nxt is not None and nxt.dep_ == "det" else nxt
            if not (marker == "in case" and subj is not None and subj.dep_ in ("nsubj", "nsubjpass")):
                continue
        if marker in ("repeat", "keep", "continue", "loop", "iterate", "otherwise", "then", "next"):
            continue
        if t.i in alternatives:
            continue  # "Else, the second arm grasps it": an adverb like "otherwise", it opens no clause
        if marker in profile.temporal_advmods or (marker == "after" and t.pos_ == "ADV"):
            continue  # "Afterwards, the arm ...": an adverb, it opens no clause
        if marker in ("after", "before", "following") and t.dep_ != "mark":
            continue  # "after" as a preposition ("after the grasp") opens no clause
        category = "condition" if inverted else category_of(marker, profile)
        seg = segs[t.i]
        seg_end = max(i for i in range(n) if segs[i] == seg) + 1
        # The clause's own verb is the head of the marker (or of the marker's last word).
        last = doc[t.i + length - 1]
        clause_head = t.head if t.dep_ == "mark" or wh_mark or inverted else last.head if last.dep_ == "mark" else None
        if clause_head is not None and t.dep_ == "mark":
            # "If the needle slips, PSM2 grasps it": the parser hung "If" on the main verb after the
            # comma; the clause's verb is the one before the comma
            comma = next((k for k in range(t.i + 1, seg_end) if doc[k].text == ","), None)
            if comma is not None and clause_head.i > comma:
                inner = next(
                    (c for c in clause_head.children if c.dep_ in ("advcl", "ccomp") and t.i < c.i < comma), None
                )
                clause_head = inner or clause_head
        opens_segment = all(doc[k].is_punct or doc[k].pos_ in ("ADV", "CCONJ") for k in range(t.i) if segs[k] == seg)
        verbless = None  # "Once there, the gripper places ...": a clause with no verb, up to its comma
        if clause_head is None:
            # "in case": "case" is a pobj; the clause verb hangs below it or next to it.
            for w in doc[t.i + length : seg_end]:
                if w.text == "," and opens_segment and w.i > t.i + length:
                    verbless = w.i  # the verb after the comma is the main clause's
                    break
                if w.pos_ in ("VERB", "AUX"):
                    clause_head = w
                    break
        if verbless is not None:
            end = verbless
        elif (marker in ("until", "till") and not opens_segment) or clause_head is None:
            end = seg_end
            if marker in ("until", "till"):
                end = _then_after(doc, t.i, seg_end)
        else:
            # "In case the ring's peg is too far ..., the ring is handed to the other arm": the parser
            # made the main clause (its own subject, after a comma) a conjunct of the opening one's verb
            main = (
                [
                    c
                    for c in clause_head.children
                    if c.dep_ == "conj"
                    and c.pos_ in ("VERB", "AUX")
                    # its own subject, or an imperative ("Should the ROI be covered, pull the flap",
                    # "In case the ring is near PSM1, move PSM1 to it")
                    and (
                        any(g.dep_ in ("nsubj", "nsubjpass") for g in c.children)
                        or ((inverted or c.tag_ == "VB") and not any(g.dep_ in ("aux", "auxpass") for g in c.children))
                    )
                    and any(doc[k].text == "," for k in range(t.i, c.i))
                ]
                if opens_segment
                else []
            )
            if not opens_segment:
                main += _steps_joined_after(clause_head, profile)
            inside = {w.i for c in main for w in c.subtree}
            sub = [w.i for w in clause_head.subtree if segs[w.i] == seg and w.i >= t.i and w.i not in inside]
            end = min(max([t.i + length - 1, *sub]) + 1, seg_end, *(c.left_edge.i for c in main))
            # The clause runs at least to the first comma after its verb when it opens the segment.
            if end < seg_end and doc[end].text != ",":
                for k in range(end, seg_end):
                    if doc[k].text == ",":
                        if not any(
                            doc[j].pos_ == "VERB" and doc[j].dep_ in ("ROOT", "conj", "ccomp") for j in range(end, k)
                        ):
                            end = k
                        break
        if end < seg_end and doc[end].lower_ in ("and", "or") and t.i > 0:
            # "lifts it as long as the ROI is hidden and the maximum force is not reached": the parser
            # made the second state a conjunct of the main verb; a state of a thing (no arm's act)
            # joined right after a clause that follows its verb is still that clause's
            state = next((c for c in doc[end + 1 : seg_end] if c.pos_ in ("VERB", "AUX") and c.dep_ == "conj"), None)
            subj = (
                next((c for c in state.children if c.dep_ in ("nsubj", "nsubjpass")), None)
                if state is not None
                else None
            )
            if (
                state is not None
                and subj is not None
                and (state.tag_ == "VBN" or state.lemma_ == "be")
                and any(c.dep_ in ("auxpass", "acomp", "attr") or c.lemma_ == "be" for c in state.children)
                and not any(c.dep_ == "agent" for c in state.children)  # "... is lifted by the second arm"
                and subj.lemma_.lower() not in profile.arm_nouns
                and profile.instrument(subj.lemma_.lower()) is None
            ):
                end = max(end, state.right_edge.i + 1)
        if marker not in ("until", "till"):
            end = _cut_main_clause(doc, t.i + length, end, profile)
        while end > t.i + length and doc[end - 1].is_punct:
            end -= 1
        out.append(ClauseRegion(marker, category, t.i, end, seg, t.i, t.i + length))
        covered_upto = t.i + length - 1
    return out


# -- noun phrases ----------------------------------------------------------------------------


_CHOICE_WORDS = frozenset({"closer", "nearer", "closest", "nearest"})  # the tagger may make them nouns
_NEAR = frozenset({"near", "nearest", "closest", "beside"})


def modifier_phrase(t: Any) -> bool:
    """An adjective after a noun, with its own prepositional object ("the arm closest to the ring"),
    or a preposition of nearness ("the arm near the ring", "the arm nearest the ring")."""
    if t.dep_ == "prep" and t.lower_ in _NEAR:
        return any(c.dep_ == "pobj" for c in t.children)
    return bool(t.dep_ in ("amod", "advmod") and t.pos_ in ("ADJ", "ADV") and any(c.dep_ == "prep" for c in t.children))


def modifier_object(t: Any) -> Any:
    """The thing a :func:`modifier_phrase` is near: "the ring" of "closest to the ring"."""
    prep = t if t.dep_ == "prep" else next((c for c in t.children if c.dep_ == "prep"), None)
    return next((c for c in prep.children if c.dep_ == "pobj"), None) if prep is not None else None


def _np_tokens(head: Any) -> list[Any]:
    """The head and its left modifiers (det/amod/compound/...), recursively; no clauses."""
    toks = [head]
    for c in head.lefts:
        if c.dep_ in _NP_LEFT_DEPS or (c.dep_ == "conj" and c.pos_ == "ADJ"):
            toks.extend(w for w in c.subtree if w.i < head.i)
    return sorted(set(toks), key=lambda w: w.i)


def _ordinals_of(tokens: list[Any], profile: DomainProfile) -> list[int]:
    out = []
    for w in tokens:
        v = profile.ordinals.get(w.lower_) or profile.ordinals.get(profile.typos.get(w.lower_, ""))
        if v is not None:
            out.append(v)
    return out


def noun_ref(
    doc: Any, head: Any, profile: DomainProfile, offsets: list[int], sentence: str, with_conjuncts: bool = True
) -> NounRef:
    """Describe the noun phrase headed by ``head``; ``offsets`` maps parse chars to ``sentence`` chars."""
    things = _of_plural(head, profile)
    if things is not None and not is_arm_head(things, profile) and not profile.instrument(things.lemma_.lower()):
        # "the first of the rings": one ring (the arms' case is elided_arm's)
        inner = noun_ref(doc, things, profile, offsets, sentence, with_conjuncts)
        left, right = doc[min(head.left_edge.i, things.left_edge.i)], doc[things.right_edge.i]
        start, end = offsets[left.idx], offsets[right.idx + len(right.text) - 1] + 1
        text = sentence[start:end]
        return replace(inner, start=start, end=end, text=text, plural=False, every=False, each=False, both=False)
    toks = _np_tokens(head)
    # "region of interest", "height of the peg": an of-phrase joins the name when the profile knows it.
    of_words: list[Any] = []
    for c in head.rights:
        if c.dep_ == "prep" and c.lower_ == "of":
            # up to a phrase of its own: "the region of interest with the endoscope"
            sub = [w for w in c.subtree if w.i > c.i and w.dep_ not in ("det",)]
            cut = next((k for k, w in enumerate(sub) if w.dep_ == "prep"), len(sub))
            of_words = [c, *sub[:cut]]
            break
    lemmas = [w.lemma_.lower() if w.i == head.i else w.lower_ for w in toks if w.lower_ not in _DETERMINERS]
    lemmas = [w for w in lemmas if w not in ("'s", "’s")]
    surface = [w.lower_ for w in toks if w.lower_ not in _DETERMINERS]
    norm = None
    phrase_toks = toks
    for words in (
        [*surface, *[w.lower_ for w in of_words]],
        [*lemmas, *[w.lower_ for w in of_words]],
    ):
        for k in range(len(words)):
            cand = " ".join(words[k:]).replace(" - ", "-")
            if cand in profile.noun_phrases and of_words and words[k:][-1] == of_words[-1].lower_:
                norm = profile.noun_phrases[cand]
                phrase_toks = sorted({*toks, *of_words}, key=lambda w: w.i)
                break
        if norm:
            break
    if norm is None:
        for k in range(len(surface)):
            cand = " ".join(surface[k:]).replace(" - ", "-")
            cand_lemma = " ".join(lemmas[k:]).replace(" - ", "-")
            if cand in profile.noun_phrases:
                norm = profile.noun_phrases[cand]
                break
            if cand_lemma in profile.noun_phrases:
                norm = profile.noun_phrases[cand_lemma]
                break
    head_lemma = head.lemma_.lower() if head.pos_ != "PRON" else head.lower_
    if head.lower_ in profile.typos:  # "gripepr" -> "gripper"
        head_lemma = profile.typos[head.lower_]
    if head.lower_ in ("arms", "grippers") and head_lemma == head.lower_:
        head_lemma = head.lower_[:-1]
    if head.lower_ == "one" and head.dep_ == "nsubj" and any(modifier_phrase(c) for c in head.rights):
        # "The one closer to the point goes there": who acts is an arm (the planner's choice); it
        # had been no step
        head_lemma = "arm"
    ordinals = _ordinals_of([w for w in toks if w.i != head.i], profile)
    sides = [w.lower_ for w in toks if w.i < head.i and w.lower_ in profile.side_words]
    numbered = profile.numbered_arm(head.text)
    if numbered is not None:  # "PSM1": the dVRK's name of the first arm
        ordinals, head_lemma = [numbered], head.text.rstrip("0123456789").lower()
    arm_after = elided_arm(head, profile)
    if arm_after is not None:
        ordinals, head_lemma = _ordinals_of([head], profile), arm_after.lemma_.lower()
        head_lemma = head_lemma[:-1] if head_lemma == "arms" else head_lemma
        if arm_after.head.head is head:  # "the first of the two arms": the whole phrase
            phrase_toks = sorted({*phrase_toks, *arm_after.head.subtree}, key=lambda w: w.i)
    # "the closer of the first and second arms": one of them, chosen (not each); the parser may hang
    # the second arm on "closer" itself ("the closer of arm 1 and arm 2")
    choice = head.tag_ in ("JJR", "JJS") or head.lower_ in _CHOICE_WORDS
    choice = choice and any(c.dep_ == "prep" and c.lower_ == "of" for c in head.rights)
    if not ordinals and not is_arm_head(head, profile) and not choice:
        for c in head.rights:  # "the gripper of the first arm"
            if c.dep_ == "prep" and c.lower_ == "of":
                arm = next((g for g in c.children if g.dep_ == "pobj" and g.lemma_.lower() in profile.arm_nouns), None)
                if arm is not None:
                    ordinals = _ordinals_of([w for w in arm.lefts], profile)
                    if ordinals:
                        phrase_toks = sorted({*phrase_toks, *arm.subtree, c}, key=lambda w: w.i)
    if not ordinals and head.lemma_.lower() in profile.arm_nouns:
        numbers = [c for c in head.rights if c.dep_ == "nummod"]
        if numbers:  # "arms 1 and 2": the 2 hangs on the 1 or on "arms"
            numbers += [c for c in (*head.rights, *numbers[0].rights) if c.dep_ == "conj" and c.pos_ == "NUM"]
        for c in numbers:  # "arm 2", "arm two"
            n = profile.cardinals.get(c.lower_) or (int(c.text) if c.text.isdigit() else 0)
            if n:
                ordinals.append(n)
                toks = sorted({*toks, c}, key=lambda w: w.i)
                phrase_toks = sorted({*phrase_toks, c}, key=lambda w: w.i)
    is_arm = head_lemma in profile.arm_nouns
    mods = " ".join(w.lemma_.lower() for w in toks if w.dep_ == "compound" or w.i == head.i)
    instrument = profile.instrument(mods) or profile.instrument(head_lemma)
    if is_arm:
        compound_instr = [profile.instrument(w.lemma_.lower()) for w in toks if w.dep_ in ("compound", "amod", "nmod")]
        instrument = next((i for i in compound_instr if i), profile.instrument_arms.get(head_lemma))
        for c in head.rights:
            # "the arm with the camera", "the arm holding/that holds the camera"
            if instrument is not None:
                break
            if c.dep_ == "prep" and c.lower_ == "with":
                obj = next((g for g in c.children if g.dep_ == "pobj"), None)
                instrument = profile.instrument(obj.lemma_.lower()) if obj is not None else None
            elif c.dep_ in ("acl", "relcl") and c.lemma_.lower() in profile.docking_verbs:
                obj = next((g for g in c.children if g.dep_ == "dobj"), None)
                instrument = profile.instrument(obj.lemma_.lower()) if obj is not None else None
    pronoun = head.pos_ == "PRON" and head.lower_ in PRONOUNS
    if norm is None:
        if pronoun:
            norm = head.lower_
        elif is_arm and ordinals:
            norm = profile.arm_id(ordinals[0])
        elif instrument and not is_arm:
            norm = instrument.replace(" ", "_")
        else:
            norm = head_lemma.replace(" ", "_")
    left = min(w.i for w in phrase_toks)
    right = max(w.i for w in phrase_toks)
    start = offsets[doc[left].idx]
    end = offsets[doc[right].idx + len(doc[right].text) - 1] + 1
    conj: tuple[NounRef, ...] = ()
    if with_conjuncts and not choice:
        conj = tuple(
            noun_ref(doc, c, profile, offsets, sentence, with_conjuncts=False)
            for c in head.conjuncts
            if c.pos_ in ("NOUN", "PROPN", "PRON") or elided_arm(c, profile) is not None
        )
    # "each arm", "all arms", "both arms"
    quantifiers = {c.lower_ for c in head.children if c.lower_ in _EVERY_WORDS and c.dep_ in ("det", "predet", "amod")}
    many = head.tag_ in ("NNS", "NNPS") and head.lower_ not in profile.pair_nouns  # not "the jaws"
    return NounRef(
        start=start,
        end=end,
        text=sentence[start:end],
        head=head_lemma,
        norm=norm,
        token=head.i,
        ordinals=tuple(ordinals),
        sides=tuple(dict.fromkeys(sides)) if not ordinals else (),
        instrument=instrument,
        is_arm=is_arm,
        is_person=head_lemma in profile.person_nouns,
        is_robot=head_lemma in profile.robot_nouns,
        pronoun=pronoun,
        other=any(w.lower_ in _OTHER_WORDS for w in toks),
        relative=any(c.dep_ in ("relcl", "acl") or modifier_phrase(c) for c in head.rights),
        anaphoric=not ordinals and not sides and any(c.lower_ in _ANAPHORIC for c in head.lefts),
        plural=many or head.lower_ in ("they", "them"),
        conjuncts=conj,
        alternative=any(c.dep_ == "cc" and c.lower_ in ("or", "nor") for t in (head, *toks) for c in t.children),
        every=(many and not pronoun) or bool(quantifiers),
        both="both" in quantifiers,
        each=bool(quantifiers - {"both"}),
    )


def _step_label(doc: Any, v: Any, profile: DomainProfile) -> Any | None:
    """The arm (instrument, person) that a step's leading label names, for the bare verb ``v``
    after it: "camera" in "camera: find a ring; compute its grasping point", "arm" in "first arm:
    grasp the ring" (and "first arm - grasp the ring", which the parser reads with a colon),
    "gripper" in "gripper holding the ring: move it over the peg, release it". The parser left the
    label a loose dep (or the subject of the first verb only). None when the step has no such label
    ("Step 3: grasp the ring", "If the peg is far: hand the ring over")."""
    mark = step_label_mark(doc)
    if mark is None or v.i < mark:
        return None
    nouns = [t for t in doc[:mark] if t.pos_ in ("NOUN", "PROPN") and not (0 <= t.head.i < mark and t.head.i != t.i)]
    who = nouns[-1] if nouns else None
    if who is None:
        return None
    return who if names_agent(who, profile) else None


def names_agent(tok: Any, profile: DomainProfile) -> bool:
    """``tok`` is a noun that can name who does a step: an arm, an instrument, a person."""
    lemma = tok.lemma_.lower()
    return is_arm_head(tok, profile) or profile.instrument(lemma) is not None or lemma in profile.person_nouns


def step_label_mark(doc: Any) -> int | None:
    """The colon that ends a short label at the start of a step ("Camera:", "Transfer phase:"), a
    label that is no clause of its own ("If the peg is far:" is; its colon is no label's)."""
    mark = next((t.i for t in doc[1:8] if t.pos_ == "PUNCT" and t.text.endswith(":")), None)  # (and "):")
    if mark is None or any(t.pos_ in ("SCONJ", "AUX") or t.tag_ in ("VBZ", "VBP", "VBD", "MD") for t in doc[:mark]):
        return None
    return mark


def is_arm_head(tok: Any, profile: DomainProfile) -> bool:
    return tok.lemma_.lower() in profile.arm_nouns


def compound_subject(c: Any, v: Any) -> bool:
    """``c`` is the subject of the finite verb ``v`` that the parser attached as a compound noun
    ("the camera moves to the ring; if ...": *camera* hangs on *moves* as a compound)."""
    return (
        c.dep_ == "compound"
        and c.head.i == v.i
        and c.i < v.i
        and c.pos_ in ("NOUN", "PROPN")
        and v.tag_
        in (
            "VBZ",
            "VBP",
        )
    )


def elided_arm(tok: Any, profile: DomainProfile) -> Any | None:
    """The arm noun that an ordinal stands in front of when it heads a phrase of its own: in "the
    first and the second arm" (and "the first or the second arm") the parser makes "first" the head
    and "arm" its conjunct; "first" means the first arm. So does "the first of the two arms" (or
    of the grippers: the plural its of-object; the tagger may make "second" a noun there). None for
    any other token."""
    if tok.pos_ not in ("ADJ", "NUM", "NOUN") or not _ordinals_of([tok], profile):
        return None
    if tok.pos_ != "NOUN":
        conj = next((c for c in tok.conjuncts if is_arm_head(c, profile)), None)
        if conj is not None:
            return conj
    arms = _of_plural(tok, profile)
    if arms is None:
        return None
    return arms if is_arm_head(arms, profile) or profile.instrument(arms.lemma_.lower()) else None


def _of_plural(tok: Any, profile: DomainProfile) -> Any | None:
    """The plural noun after an ordinal and "of": "rings" in "the first of the rings"; else None."""
    if tok.pos_ not in ("ADJ", "NUM", "NOUN") or not _ordinals_of([tok], profile):
        return None
    of = next((c for c in tok.rights if c.dep_ == "prep" and c.lower_ == "of"), None)
    things = next((c for c in of.children if c.dep_ == "pobj"), None) if of is not None else None
    return things if things is not None and things.tag_ == "NNS" else None


def noun_head(tok: Any) -> Any:
    """The noun a role token stands for: itself, or the object of a preposition/gerund below it."""
    if tok.dep_ in ("prep", "agent") or tok.pos_ == "ADP":
        for c in tok.children:
            if c.dep_ in ("pobj", "pcomp"):
                return noun_head(c)
    if tok.pos_ in ("NOUN", "PROPN", "PRON", "NUM"):
        if tok.lemma_.lower() in ("help", "means", "aid", "assistance", "support", "use"):
            # "with (the) help of the first arm", "by means of the gripper"
            for c in tok.children:
                if c.dep_ == "prep" and c.lower_ == "of":
                    return noun_head(c)
        return tok
    if tok.pos_ == "ADJ" and tok.lower_ in ("first", "second", "third", "fourth", "fifth"):
        return tok
    if tok.tag_ in ("JJR", "JJS") and any(c.dep_ == "prep" and c.lower_ == "of" for c in tok.children):
        return tok  # "the closer of the two arms": one of them, not the arms
    for c in tok.children:
        if c.dep_ in ("pobj", "dobj", "pcomp"):
            return noun_head(c)
    for c in tok.children:
        if c.dep_ == "prep":
            return noun_head(c)
    return tok


# -- the dependency labeller -----------------------------------------------------------------


def _subtree_range(tok: Any, stop: frozenset[int] = frozenset()) -> tuple[int, int]:
    idx = [w.i for w in tok.subtree if w.i not in stop]
    lo, hi = min(idx), max(idx) + 1
    doc = tok.doc
    while hi > lo + 1 and doc[hi - 1].is_punct:
        hi -= 1
    while lo < hi - 1 and doc[lo].is_punct:
        lo += 1
    return lo, hi


_MULTI_PREPS = ("with the help of", "by means of", "with help of", "next to", "out of", "close to", "on top of")


def _prep_phrase(doc: Any, prep: Any) -> str:
    """The preposition's words: "with", "by means of", "with help of", "next to"."""
    words = [w.lower_ for w in doc[prep.i : prep.i + 4]]
    for m in _MULTI_PREPS:
        parts = m.split()
        if words[: len(parts)] == parts:
            return m
    return prep.lower_


_EVERY_WORDS = frozenset({"each", "every", "all", "both"})
_NEGATIVE_PRONOUNS = frozenset({"nothing", "none", "nobody", "neither"})
_NEGATIVE_DETERMINERS = frozenset({"no", "neither"})


def negation(v: Any) -> Any | None:
    """What negates verb ``v``'s action, if anything: "not" or "never" on it, or a negative subject
    or object ("no arm", "neither gripper", "nothing"), whose phrase is returned."""
    for c in v.children:
        if c.dep_ == "neg":
            return c
    for c in v.children:
        if c.dep_ in ("nsubj", "nsubjpass", "dobj") and (
            c.lower_ in _NEGATIVE_PRONOUNS
            or any(d.dep_ == "det" and d.lower_ in _NEGATIVE_DETERMINERS for d in c.children)
        ):
            return c
    return None


class DependencyRoleLabeller:
    """Roles from the dependency parse plus positional clause regions (see the module docstring)."""

    def __init__(self, profile: DomainProfile) -> None:
        self.profile = profile

    def _prep_role(self, phrase: str) -> str:
        p = self.profile
        if phrase in p.manner_preps or phrase.startswith(("by means", "with help", "with the help")):
            return "ARGM-MNR"
        if phrase in p.destination_preps:
            return "ARG2"
        if phrase in p.location_preps:
            return "ARGM-LOC"
        return "ARGM-ADV"

    def _measure(self, t: Any) -> bool:
        """A unit with its number ("2 cm", "2 s." at the end of a sentence)."""
        units = self.profile.units
        unit = t.lower_.rstrip(".") in units or t.lemma_.lower().rstrip(".") in units
        return unit and any(c.dep_ in ("nummod", "quantmod") and c.like_num for c in t.children)

    def core_roles(self, doc: Any, v: Any) -> PredicateRoles:
        spans: dict[str, tuple[int, int]] = {}
        heads: dict[str, int] = {}
        manner: list[int] = []
        passive = any(c.dep_ in ("nsubjpass", "auxpass") for c in v.children)
        clause_children = {
            c.i for c in v.children if c.dep_ in ("conj", "cc", "ccomp", "parataxis", "advcl", "punct", "mark")
        }
        stop = frozenset(w.i for c in v.children if c.i in clause_children for w in c.subtree)

        def put(role: str, tok: Any, rng: tuple[int, int] | None = None) -> None:
            if role in spans:
                return
            spans[role] = rng or _subtree_range(tok, stop)
            heads[role] = noun_head(tok).i

        no_subject = not any(c.dep_ in ("nsubj", "nsubjpass", "csubj") for c in v.children)
        for c in v.children:
            d = c.dep_
            if d in ("nsubj", "csubj") and not passive:
                put("ARG0", c)
            elif d == "compound" and no_subject and compound_subject(c, v):
                # "the camera moves; ...": parsed as a compound, its determiner hung on the verb
                first = c.i
                while (
                    first > 0 and doc[first - 1].pos_ in ("DET", "ADJ", "NUM") and doc[first - 1].head.i in (v.i, c.i)
                ):
                    first -= 1
                put("ARG1" if passive else "ARG0", c, (first, c.i + 1))
            elif d == "nsubjpass" or (d == "nsubj" and passive):
                put("ARG1", c)
            elif d == "agent":
                if "ARG0" not in spans:  # "... by the first arm if C; otherwise, by the second arm": the first
                    obj = noun_head(c)
                    put("ARG0", obj, _subtree_range(c, stop))
                    heads["ARG0"] = obj.i
            elif d in ("dobj", "attr") and self._measure(c):
                # "lifts the ring 2 cm": the parser made the measure the object, the ring its noun
                # modifier; "waits 2 s": no object at all (the checker warns about the quantity)
                thing = next((g for g in c.children if g.dep_ in ("nmod", "compound") and g.i < c.i), None)
                if thing is not None and thing.pos_ in ("NOUN", "PROPN", "PRON"):
                    put("ARG1", thing, (thing.left_edge.i, thing.i + 1))
            elif d in ("dobj", "attr") or (d == "dative" and "ARG1" in spans):
                put("ARG1", c)
            elif d == "dative":
                put("ARG2", c)
            elif d == "prt":
                pass
            elif d == "prep" or (
                d == "advmod"
                and any(g.dep_ == "prep" for g in c.children)
                and c.lower_ in ("far", "away", "close", "back", "up", "down")
            ):
                prep = c if d == "prep" else next(g for g in c.children if g.dep_ == "prep")
                phrase = _prep_phrase(doc, prep)
                role = self._prep_role(phrase)
                if prep.lower_ == "by" and passive and "ARG0" not in spans:
                    role = "ARG0"
                if role == "ARGM-LOC" and v.lemma_.lower() in self.profile.meeting_verbs:
                    role = "ARG2"  # "both arms meet at the hand-off position": where they go
                obj = noun_head(prep)
                if role == "ARG2" and (obj.i == prep.i or self._measure(obj)):
                    # "moves (back) to 2 cm above the ring": a distance, or nothing the parser
                    # found; the place is the next phrase (it had been move(first_arm, cm))
                    continue
                if obj.lemma_.lower() in self.profile.temporal_advmods or obj.lower_ == "meantime":
                    role = "ARGM-TMP"  # "waits in the meantime": a time, not a place
                if role == "ARGM-MNR":
                    manner.append(obj.i)
                    manner.extend(w.i for w in obj.conjuncts)
                if role in spans:
                    role = {"ARG2": "ARG3", "ARGM-MNR": "ARGM-MNR", "ARGM-LOC": "ARGM-LOC"}.get(role, role)
                if role not in spans:
                    spans[role] = _subtree_range(c, stop)
                    heads[role] = obj.i
            elif (
                d in ("advcl", "ccomp", "xcomp", "acl", "dep")
                and c.tag_ == "VBG"
                and c.lemma_.lower() in self.profile.use_verbs
            ):
                # "... using the gripper": a manner phrase, not an action
                obj = next((g for g in c.children if g.dep_ == "dobj"), None)
                subj = next((g for g in c.children if g.dep_ == "nsubj"), None)
                if subj is not None and not any(g.dep_ == "dobj" for g in v.children):
                    put("ARG1", subj, (subj.left_edge.i, subj.right_edge.i + 1))  # "extracts it using ..."
                if obj is not None:
                    manner.append(obj.i)
                    if "ARGM-MNR" not in spans:
                        spans["ARGM-MNR"] = _subtree_range(c)
                        heads["ARGM-MNR"] = obj.i
            elif d == "aux" and c.tag_ == "MD":
                spans["ARGM-MOD"] = (c.i, c.i + 1)
            elif d == "advmod":
                low = c.lower_
                if c.i in otherwise_tokens(doc, self.profile):
                    spans["ARGM-DIS"] = (c.i, c.i + 1)
                elif low in self.profile.temporal_advmods:
                    spans.setdefault("ARGM-TMP", (c.i, c.i + 1))
                elif c.pos_ == "ADV" and low not in ("not",):
                    spans.setdefault("ARGM-MNR" if low.endswith("ly") else "ARGM-ADV", (c.i, c.i + 1))
        if "ARG1" not in spans:
            # "identifies where the ring is", "which ring is closest": the wh-clause's subject
            for c in v.children:
                subj = (
                    next((g for g in c.children if g.dep_ == "nsubj" and g.pos_ in ("NOUN", "PROPN")), None)
                    if c.dep_ == "ccomp" and c.lemma_ == "be"  # not "decides which arm grasps the ring"
                    else None
                )
                wh = subj is not None and (
                    any(g.tag_ in ("WRB", "WP", "WDT") and g.i < subj.i for g in c.children)
                    or any(g.tag_ == "WDT" for g in subj.children)
                )
                if wh and subj is not None:
                    spans["ARG1"] = (c.left_edge.i, c.right_edge.i + 1)
                    heads["ARG1"] = subj.i
                    break
                if c.dep_ == "ccomp" and c.pos_ in ("ADV", "ADJ"):
                    # "lifts the tissue higher", "lifts it clear of the peg": the parser made the
                    # object the subject of "higher"
                    small = next(
                        (g for g in c.children if g.dep_ == "nsubj" and g.pos_ in ("NOUN", "PROPN", "PRON")), None
                    )
                    if small is not None and small.i < c.i:
                        spans["ARG1"] = (small.left_edge.i, small.right_edge.i + 1)
                        heads["ARG1"] = small.i
                        break
        neg = negation(v)
        if neg is not None:
            spans["ARGM-NEG"] = (neg.left_edge.i, neg.right_edge.i + 1)
        if "ARG0" not in spans and not passive and v.tag_ in ("VBZ", "VBP", "VBD"):
            # a finite verb without a subject in the parse ("the camera/compound moves"): the noun
            # right before it is the subject
            k = v.i - 1
            while k >= 0 and doc[k].pos_ in ("ADV", "PART"):
                k -= 1
            if k >= 0 and doc[k].pos_ in ("NOUN", "PROPN", "PRON") and doc[k].dep_ != "pobj":
                lo = k
                while (
                    lo > 0 and doc[lo - 1].pos_ in ("DET", "ADJ", "NOUN", "NUM", "PROPN") and doc[lo - 1].dep_ != "pobj"
                ):
                    lo -= 1
                spans["ARG0"] = (lo, k + 1)
                heads["ARG0"] = k
        if "ARG0" not in spans and not passive and v.tag_ == "VB":
            who = _step_label(doc, v, self.profile)
            if who is not None:
                spans["ARG0"] = (0, who.i + 1)  # "camera: find a ring", "first arm - grasp it"
                heads["ARG0"] = who.i
        # A manner phrase the parser hung lower ("moves the tissue toward the centre of the flap
        # with the gripper": "with" under "flap") still names the instrument.
        deep: list[Any] = []
        for w in v.subtree:
            if w.i in stop or w.head.i == v.i:
                continue
            if w.tag_ == "VBG" and w.lemma_.lower() in self.profile.use_verbs:
                # "The surgeon, using the first arm, grasps ...": hung under the subject
                obj = next((g for g in w.children if g.dep_ == "dobj"), None)
                if obj is not None and obj.i not in manner:
                    manner.append(obj.i)
                    spans.setdefault("ARGM-MNR", _subtree_range(w, stop))
                    heads.setdefault("ARGM-MNR", obj.i)
                continue
            if w.dep_ != "prep":
                continue
            clauses = [
                "acl" if a.dep_ == "relcl" and any(c.lower_ == "to" for c in a.children) else a.dep_
                for a in w.ancestors
                if a.i != v.i and v.i in {x.i for x in a.ancestors}
            ]  # a to-infinitive relative ("the ring to be moved") counts as an acl
            if any(d in ("relcl", "advcl") for d in clauses):
                continue
            phrase = _prep_phrase(doc, w)
            if "acl" in clauses:
                # "identifies the ring to be moved with the camera": a last resort, see below
                if self._prep_role(phrase) == "ARGM-MNR" and phrase != "by":
                    deep.append(w)
                continue
            if self._prep_role(phrase) == "ARGM-MNR" and phrase != "by":
                obj = noun_head(w)
                if obj.i not in manner:
                    manner.append(obj.i)
                    if "ARGM-MNR" not in spans:
                        spans["ARGM-MNR"] = _subtree_range(w, stop)
                        heads["ARGM-MNR"] = obj.i
        if not manner and deep:
            w = deep[0]
            manner.append(noun_head(w).i)
            spans.setdefault("ARGM-MNR", _subtree_range(w, stop))
            heads.setdefault("ARGM-MNR", noun_head(w).i)
        return PredicateRoles(v.i, spans, heads, tuple(manner))

    def label(self, doc: Any, predicates: list[int], regions: list[ClauseRegion]) -> list[PredicateRoles]:
        segs = segments(doc, self.profile)
        out: list[PredicateRoles] = []
        base = {p: self.core_roles(doc, doc[p]) for p in predicates}
        # Positional connectors: regions and adverbs govern predicates of their segment.
        governs: dict[int, dict[str, tuple[str, int, int]]] = {p: {} for p in predicates}
        role_of = {
            "condition": "ARGM-ADV",
            "sequence": "ARGM-TMP",
            "loop": "ARGM-TMP",
            "otherwise": "ARGM-DIS",
            "other": "ARGM-ADV",
        }
        for r in regions:
            same = [p for p in predicates if segs[p] == r.segment and not (r.start <= p < r.end)]
            after = [p for p in same if p >= r.end]
            before = [p for p in same if p < r.start]
            if r.marker in ("until", "till"):
                targets = before[-1:] or after[:1]
            elif (
                before
                and not any(doc[k].text == "," for k in range(before[-1], r.start))
                and (not after or not _opens_a_clause(doc, r.start))
            ):
                # "extracts the ring if it is on a peg and passes it on": the condition of the verb
                # it follows (it had been the pass's); not "... and if it is close, grasps it"
                targets = before[-1:]
            elif after:
                targets = after
            else:
                targets = before[-1:]
            role = role_of.get(r.category, "ARGM-ADV")
            for p in targets:
                key = role
                if key in governs[p]:
                    key = role + "-2" if role + "-2" not in governs[p] else role + "-3"
                governs[p][key] = (r.marker, r.start, r.end)
        in_region = {i for r in regions for i in range(r.start, r.end)}
        alternatives = otherwise_markers(doc, self.profile)
        for t in doc:
            low, width = t.lower_, 1
            if t.i in in_region:
                continue
            phrase = _sequence_phrase(doc, t, self.profile)
            alt = alternatives.get(t.i)
            if alt is not None:
                low, width = alt
            elif phrase is not None:
                low, width = phrase
            elif t.pos_ not in ("ADV", "ADJ", "SCONJ", "CCONJ", "PROPN", "NOUN"):
                continue
            if (
                alt is not None
                or phrase is not None
                or (
                    low in self.profile.temporal_advmods
                    and t.dep_ in ("advmod", "npadvmod", "ROOT", "dep", "amod", "intj", "prep")
                )
            ):
                if alt is None and t.dep_ == "amod" and t.head.pos_ == "NOUN":
                    continue  # "the first arm"
                if low in ("first", "second", "third") and t.head.pos_ == "NOUN" and t.dep_ != "advmod":
                    continue
                same = [p for p in predicates if segs[p] == segs[t.i]]
                after = [p for p in same if p > t.i]
                # Up to the next temporal adverb of the segment.
                nxt = [
                    k
                    for k in range(t.i + 1, len(doc))
                    if segs[k] == segs[t.i]
                    and doc[k].lower_ in self.profile.temporal_advmods
                    and doc[k].dep_ == "advmod"
                ]
                if nxt:
                    after = [p for p in after if p < nxt[0]]
                targets = after or [p for p in same if p < t.i][-1:]
                role = "ARGM-DIS" if alt is not None else "ARGM-TMP"
                for p in targets:
                    key = role if role not in governs[p] else role + "-2"
                    if key in governs[p]:
                        continue
                    governs[p][key] = (low, t.i, t.i + width)
        for p in predicates:
            b = base[p]
            # a phrase inside another clause's region is that clause's ("In case of a collision, the
            # first arm stops": the parser hung "in case" on "stops", and "case" was its ARG2)
            elsewhere = {i for r in regions if not r.start <= p < r.end for i in range(r.start, r.end)}
            heads = {k: h for k, h in b.heads.items() if k == "ARG0" or h not in elsewhere}
            spans = {
                k: v
                for k, v in b.spans.items()
                if k not in ("ARGM-TMP", "ARGM-DIS") and (k in heads or k not in b.heads)
            }
            for key, (_m, s, e) in governs[p].items():
                spans[key] = (s, e)
            out.append(PredicateRoles(p, spans, heads, b.manner_heads, governs[p]))
        return out
