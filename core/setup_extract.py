"""The robot setup from the first paragraph: which ordinal arms exist and which instrument each carries.

Arms come from ordinals ("the first and second arms", "the third arm", "the last one") and from
counts ("three arms" declares first..third; "two with grippers and one with a camera" and "two
arms with grippers and one arm with a camera" number them in the order named). Docking is a
clause whose verb is a docking verb of the profile (equip, mount, hold, carry, have ... mounted
on, "is on", or a WordNet synonym of one) and which names both arms and instruments; every arm
of the clause gets every instrument of it ("the first and second arms are equipped with grippers"
→ both get "gripper"), or they pair up one to one when the counts match and the instruments
differ. Aliases follow: the ordinal name, the instrument, the ordinal instrument ("first
gripper") and the instrument arm ("camera arm"). Names the text declares ("three arms (A1, A2 and
A3)", "the first arm (L)") are aliases too; the pipeline reads them in later sentences as the arms
they name (``core.actions.parser_input``).
"""

from __future__ import annotations

import itertools
from typing import Any

from core.actions import ParsedSentence
from core.profile import DomainProfile
from core.synonyms import wordnet_synonyms
from core.types import Arm, Setup, Span

_ORD_WORDS = {1: "first", 2: "second", 3: "third", 4: "fourth", 5: "fifth", 6: "sixth", 7: "seventh", 8: "eighth"}


def looks_like_setup(parsed: list[ParsedSentence], profile: DomainProfile) -> bool:
    """A paragraph is the setup when it talks about arms (the constraint says it comes first)."""
    return any(t.lemma_.lower() in profile.arm_nouns or t.lower_ in profile.arm_nouns for ps in parsed for t in ps.doc)


def _instrument_at(tok: Any, profile: DomainProfile) -> str | None:
    mods = [c.lemma_.lower() for c in tok.lefts if c.dep_ == "compound"]
    for head in (tok.lemma_.lower(), tok.lower_, profile.typos.get(tok.lower_, "")):
        if not head:
            continue
        hit = profile.instrument(" ".join([*mods, head])) or profile.instrument(head)
        if hit:
            return hit
    return None


_LAST = frozenset({"last", "final"})
_PART_OF = frozenset({"first", "last", "other", "remaining", "next"})  # "the first two arms": some of them
_OTHER = frozenset({"other", "remaining"})


def _ordinal_one(w: Any, profile: DomainProfile) -> bool:
    """An ordinal standing for an arm: "the third one", "the last one", "(and an endoscope) to the
    third", "three arms: the first with ...", "the first | and second hold grippers"; not one that
    names an instrument ("the first gripper")."""
    nxt = w.nbor(1) if w.i + 1 < len(w.doc) else None
    if w.lower_ in profile.ordinals:
        return nxt is None or not _instrument_at(nxt, profile)
    return w.lower_ in _LAST and nxt is not None and nxt.lower_ == "one"


def _side_of_arm(w: Any, profile: DomainProfile) -> bool:
    """``w`` says where an arm stands: "the *left* arm", "the left and *right* arms"."""
    if w.lower_ not in profile.side_words:
        return False
    head = w.head.head if w.dep_ == "conj" else w.head
    if head.lemma_.lower() in profile.arm_nouns and head.i > w.i:
        return True
    # "the left and the right arm": the parser made the arm the side's conjunct
    return any(c.dep_ == "conj" and c.lemma_.lower() in profile.arm_nouns for c in w.children)


def _kinds_with_sides(doc: Any, profile: DomainProfile) -> list[tuple[str, list[Any]]] | None:
    """The arms of "a camera arm and two gripper arms, the left arm and the right arm" (and of "two
    gripper arms, the left arm and the right arm, and a camera arm"): arms named by their instrument,
    and by their side after a plural of them, as [(instrument, [side arm token or None per arm])] in
    the order named; None for any other sentence. (The sides had been numbered first, so the camera
    arm was the left arm and the third arm was lost.)"""
    groups: list[tuple[str, int, list[Any]]] = []
    for t in doc:
        if t.lemma_.lower() not in profile.arm_nouns:
            continue
        if any(c.lower_ in profile.ordinals for c in t.lefts):
            return None  # "the first arm": numbered as written
        kind = next((profile.instrument(c.lemma_.lower()) for c in t.lefts if c.dep_ in ("compound", "amod")), None)
        side = any(c.lower_ in profile.side_words for c in t.lefts)
        if kind and not side:
            n = next((profile.cardinals.get(c.lower_, 0) for c in t.lefts if c.dep_ == "nummod"), 1)
            if n < 1:
                return None
            groups.append((kind, n, []))
        elif side and not kind and groups and groups[-1][1] > len(groups[-1][2]) and groups[-1][1] > 1:
            groups[-1][2].append(t)  # "two gripper arms, the left arm and the right arm"
        else:
            return None
    if not any(members for _, _, members in groups) or any(members and len(members) != n for _, n, members in groups):
        return None
    return [(kind, members or [None] * n) for kind, n, members in groups]


def _kind_of_arm(t: Any, profile: DomainProfile) -> str | None:
    """The instrument an arm noun says it carries: "a camera arm", "two arms with grippers", "two
    instrument arms, both with graspers" (a generic word, "instrument" or "tool", gives way to the
    instrument named after it)."""
    kind = next((profile.instrument(c.lemma_.lower()) for c in t.lefts if c.dep_ in ("compound", "amod")), None)
    if kind is None or kind in profile.generic_instruments:
        named = next(
            (
                _instrument_at(g, profile)
                for c in t.rights
                if c.dep_ == "prep" and c.lower_ == "with"
                for g in c.children
                if g.dep_ == "pobj"
            ),
            None,
        )
        kind = named or kind
    return kind


def _ordinals_in_apposition(t: Any, profile: DomainProfile) -> list[int]:
    """The numbers an arm noun is given in brackets after it: "two gripper arms (the first and the
    second)" 1, 2; "a camera arm (the third)" 3; "two gripper arms (PSM1 and PSM2)" 1, 2."""

    def number(w: Any) -> int | None:
        return profile.ordinals.get(w.lower_) or profile.numbered_arm(w.text)

    first = next((c for c in t.children if c.dep_ == "appos" and number(c) is not None), None)
    if first is None:
        return []
    # ("(PSM1, PSM2)": the second hangs on the first, as its apposition or its conjunct)
    return [n for w in first.subtree if (n := number(w)) is not None]


def _kinds_numbered_in_brackets(chunk: list[Any], profile: DomainProfile) -> list[tuple[int, str]]:
    """ "two gripper arms (the first and the second) and a camera arm (the third)", "two gripper
    arms (PSM1 and PSM2) and a camera arm (ECM)": each arm by the number in its brackets, with the
    instrument its noun names; empty unless every arm noun of the clause that names an instrument
    is numbered so, or named in brackets (the ECM, numbered after the others). The gripper had been
    every arm's, or the second arm had the camera."""
    out: list[tuple[int, str]] = []
    for w in chunk:
        kind = _kind_of_arm(w, profile) if w.lemma_.lower() in profile.arm_nouns else None
        if kind is None:
            continue
        numbers = _ordinals_in_apposition(w, profile)
        if not numbers and not any(c.dep_ == "appos" and c.pos_ == "PROPN" for c in w.children):
            return []
        counted = next((profile.cardinals.get(c.lower_) for c in w.lefts if c.dep_ == "nummod"), None)
        if numbers and len(numbers) != (counted or (2 if w.tag_ == "NNS" else 1)):
            return []  # as many numbers as arms, or the clause is read as before
        out += [(n, kind) for n in numbers]
    return out


_NAMING_VERBS = frozenset({"call", "name", "label", "designate", "denote", "refer"})


def _declared_names(arm: Any, profile: DomainProfile) -> list[str]:
    """The names the text gives the arms of ``arm`` (an arm noun), in order: "three arms (A1, A2
    and A3)", "three arms: L, R and C", "three arms, called Alpha, Beta and Gamma", "the first arm
    (A1)". A name is one word that says nothing else: no instrument, arm noun, ordinal or number
    word ("two arms, the first with ..." names nothing). Without this, "A1 grasps it" had no agent."""
    heads = [c for c in arm.rights if c.dep_ == "appos" and c.pos_ != "PRON"]  # not "..., each with"
    # "two gripper arms (left and right)", "two arms, left and right,", "the first arm (left)":
    # named by where they stand
    heads += [c for c in arm.rights if c.dep_ in ("acl", "amod", "parataxis") and c.lower_ in profile.side_words]
    for c in arm.rights:  # "called/named X, Y and Z", "referred to as X"
        if c.dep_ == "acl" and c.lemma_.lower() in _NAMING_VERBS:
            heads += [g for g in c.children if g.dep_ in ("oprd", "dobj", "attr")]
            heads += [g for p in c.children if p.dep_ == "prep" for g in p.children if g.dep_ == "pobj"]
    names: list[str] = []
    listed: list[Any] = []
    while heads:  # "(A1, A2 and A3)": A2 is in apposition to A1, and A3 joined to A2
        w = heads.pop(0)
        listed.append(w)
        # not "(L and R) and a camera arm", which the parser joins to the last name
        heads[:0] = [c for c in w.rights if c.dep_ in ("appos", "conj") and c.lemma_.lower() not in profile.arm_nouns]
    sides = [w.lower_ for w in listed if w.lower_ in profile.side_words]
    if sides:
        # "the left arm" afterwards, as for "a left arm and a right arm"
        return [f"{side} arm" for side in dict.fromkeys(sides)] if len(sides) == len(listed) else []
    for w in listed:
        low = w.lower_
        if (
            w.pos_ not in ("PROPN", "NOUN", "X", "NUM")
            or any(c.dep_ in ("det", "amod", "compound", "nummod", "prep") for c in w.children)
            or low in profile.ordinals
            or low in profile.cardinals
            or w.lemma_.lower() in profile.arm_nouns
            or _instrument_at(w, profile)
            or not (w.text[:1].isupper() or any(ch.isdigit() for ch in w.text))
        ):
            return []  # not a list of names: "three arms, two with grippers"
        name = w.text.rstrip(".")  # "called L, R and C.": the tokenizer keeps a last initial's full stop
        if name not in names:
            names.append(name)
    return names


def _counted_instruments(chunk: list[Any], profile: DomainProfile, arms: int) -> list[tuple[int, str]]:
    """ "two with grippers and one with a camera", "two carry grippers, one carries a camera", "two
    carry grippers, the other one a camera": (how many arms, the instrument), in text order.
    Instruments counted alone ("two graspers and an endoscope") are one an arm only when they are
    as many as the ``arms`` counted: "one carries a camera" names no arm."""
    out: list[tuple[int, str]] = []
    alone: list[tuple[int, str]] = []
    for w in chunk:
        instr = _instrument_at(w, profile) if w.pos_ in ("NOUN", "PROPN") else None
        if instr and w.lemma_.lower() not in profile.arm_nouns and w.dep_ != "pobj":
            counted = [
                c for c in w.lefts if c.dep_ in ("nummod", "det") and c.lower_ in (*profile.cardinals, "a", "an")
            ]
            if counted:
                alone.append((profile.cardinals.get(counted[0].lower_, 1), instr))
            continue
        n = profile.cardinals.get(w.lower_)
        subject = w.dep_ in ("nsubj", "nsubjpass") and w.head.lemma_.lower() in profile.docking_verbs
        if (w.pos_ != "NUM" and not (subject and w.pos_ == "PRON")) or not n:
            continue
        if w.dep_ == "nummod" and w.head.lemma_.lower() in profile.arm_nouns:
            continue
        # "the other one a camera": the verb left out, the instrument hung on the number
        gapped = next(
            (
                i
                for c in w.children
                if c.dep_ in ("npadvmod", "appos", "dep")
                for i in [_instrument_at(c, profile)]
                if i
            ),
            None,
        )
        if gapped is not None:
            out.append((n, gapped))
            continue
        if w.i > 0 and w.doc[w.i - 1].lower_ in _OTHER:
            continue
        if subject:  # "two carry grippers", "one carries a camera", "two (of them) are equipped with grippers"
            obj = next((g for g in w.head.children if g.dep_ == "dobj"), None)
            if w.dep_ == "nsubjpass":
                prep = next((g for g in w.head.children if g.dep_ == "prep" and g.lower_ == "with"), None)
                obj = next((g for g in prep.children if g.dep_ == "pobj"), None) if prep is not None else None
            instr = _instrument_at(obj, profile) if obj is not None else None
            if instr:
                out.append((n, instr))
                continue
        for prep in w.children:
            if prep.dep_ == "prep" and prep.lower_ == "with":
                obj = next((g for g in prep.children if g.dep_ == "pobj"), None)
                instr = _instrument_at(obj, profile) if obj is not None else None
                if instr:
                    out.append((n, instr))
    if not out and alone and sum(n for n, _ in alone) == arms:
        return alone
    return out


def _opens_instrument(chunk: list[Any], k: int, profile: DomainProfile) -> bool:
    """The ``k``-th word of the clause is an instrument, or the determiner of one."""
    return k < len(chunk) and (_instrument_at(chunk[k], profile) is not None or chunk[k].pos_ == "DET")


def _is_docking(lemma: str, profile: DomainProfile, cache: dict[str, bool]) -> bool:
    if lemma in profile.docking_verbs:
        return True
    if lemma in profile.state_verbs or lemma in profile.use_verbs:
        return False
    if lemma not in cache:
        cache[lemma] = bool(
            wordnet_synonyms(lemma) & profile.docking_verbs - {"have", "hold", "carry", "support", "bear"}
        )
    return cache[lemma]


_BOUNDARY = frozenset({",", ";", ":", "and", "while", "whilst", "whereas", "but", "."})


def _other_name_of_a_kind_arm(t: Any, profile: DomainProfile) -> bool:
    """ "a camera arm (ECM)", "Camera arm (ECM): endoscope": the ECM is that arm's other name, not
    an arm of its own (it had been a fourth arm). Beside dVRK names ("PSM1 and PSM2 ..., and an
    endoscopic camera manipulator (ECM)") the ECM is the arm, numbered after the PSMs."""
    return (
        t.dep_ == "appos"
        and _kind_of_arm(t.head, profile) is not None
        and not any(profile.numbered_arm(w.text) is not None for w in t.doc)
    )


def _arm_word(t: Any, profile: DomainProfile) -> bool:
    """``t`` names an arm: an arm noun, or a dVRK name ("PSM1")."""
    return t.lemma_.lower() in profile.arm_nouns or profile.numbered_arm(t.text) is not None


def _with_instrument(chunk: list[Any], profile: DomainProfile) -> bool:
    """The verbless piece names an arm *with* an instrument ("PSM1 with a grasper"), or its
    instrument in brackets after it ("PSM1 (large needle driver)", "ECM (30° endoscope)")."""
    for k, w in enumerate(chunk):
        if (
            w.lower_ == "with"
            and _arm_word(w.head, profile)
            and any(g.dep_ == "pobj" and _instrument_at(g, profile) for g in w.children)
        ):
            return True
        if (
            w.text == "("
            and k > 0
            and (_arm_word(chunk[k - 1], profile) or chunk[k - 1].lemma_.lower() in profile.instrument_arms)
        ):
            inside = list(itertools.takewhile(lambda g: g.text != ")", chunk[k + 1 :]))
            if inside and any(_instrument_at(g, profile) for g in inside if g.pos_ in ("NOUN", "PROPN")):
                return True
    return False


def _open_bracket(tokens: list[Any]) -> bool:
    """Whether a bracket opened in ``tokens`` is still open at their end."""
    depth = 0
    for w in tokens:
        depth += (w.text == "(") - (w.text == ")")
    return depth > 0


def _in_brackets(tokens: list[Any]) -> set[int]:
    """The document indices of the tokens inside brackets."""
    depth, inside = 0, set()
    for w in tokens:
        depth += (w.text == "(") - (w.text == ")")
        if depth > 0 and w.text != "(":
            inside.add(w.i)
    return inside


def _clauses(doc: Any, profile: DomainProfile) -> list[tuple[list[Any], bool, bool]]:
    """Split a setup sentence at commas/conjunctions into clauses; ``(tokens, gapped, labelled)``.

    A piece without a verb joins a neighbour: forward when it is a dangling ordinal ("the first |
    and the second arm hold grippers") or a sentence-initial subject ("The first arm | and the
    second arm are equipped ..."), backward when the previous piece ends in a dangling ordinal or
    otherwise ("Grippers are mounted on the first | and the second arm"). A verbless piece naming
    both an arm and an instrument is a gapped clause of its own ("..., the second arm a camera").
    An arm, a colon and an instrument with no verb ("Arm 1: gripper") is a *labelled* clause,
    which docks by itself.
    """
    pieces: list[list[Any]] = [[]]
    strong: list[bool] = [True]  # whether the boundary before the piece is ";" / ":" (or the start)
    colon: list[bool] = [False]  # whether it is ":"
    for t in doc:
        if t.lower_ in _BOUNDARY and t.pos_ in ("PUNCT", "CCONJ", "SCONJ"):
            if pieces[-1]:
                pieces.append([])
                strong.append(t.text in (";", ":"))
                colon.append(t.text == ":")
            else:
                strong[-1] = strong[-1] or t.text in (";", ":")
            continue
        pieces[-1].append(t)
    if not pieces[-1]:
        pieces.pop()
        strong.pop()
        colon.pop()

    def has_verb(p: list[Any]) -> bool:
        # not the verb of an instrument's name ("grasping forceps")
        return any(
            w.pos_ in ("VERB", "AUX")
            # (the two words are the name itself: "are gripper" only ends in one, so "are" is a verb)
            and not (w.i + 1 < len(doc) and f"{w.lower_} {doc[w.i + 1].lower_}" in profile.instrument_nouns)
            for w in p
        )

    def dangling(p: list[Any]) -> bool:  # "the first |", "PSM1 |" (and PSM2 hold ...)
        return bool(p) and (p[-1].lower_ in profile.ordinals or profile.numbered_arm(p[-1].text) is not None)

    def names(p: list[Any]) -> tuple[bool, bool]:
        arm = any(
            w.lemma_.lower() in profile.arm_nouns
            or _ordinal_one(w, profile)
            or profile.numbered_arm(w.text)
            # "..., the other two with grippers"
            or (w.lower_ in profile.cardinals and w.i > 0 and w.doc[w.i - 1].lower_ in _OTHER)
            for w in p
        )
        instr = any(_instrument_at(w, profile) for w in p if w.pos_ in ("NOUN", "PROPN"))
        return arm, instr

    # "Arm 1: gripper", "PSM2: needle driver": an arm and, after a colon, what it carries are one piece
    merged: list[list[Any]] = []
    merged_strong: list[bool] = []
    labelled: list[bool] = []
    for k, p in enumerate(pieces):
        prev = merged[-1] if merged else None
        if (
            prev is not None
            and colon[k]
            and not labelled[-1]
            and not has_verb(prev + p)
            and names(prev) == (True, False)
            and names(p) == (False, True)
        ):
            merged[-1], labelled[-1] = prev + p, True
            continue
        merged.append(p)
        merged_strong.append(strong[k])
        labelled.append(False)
    pieces, strong = merged, merged_strong
    out: list[tuple[list[Any], bool, bool]] = []
    carry: list[Any] = []
    for k, p in enumerate(pieces):
        if labelled[k]:
            # "The first | and second arms: grippers": the dangling ordinal before it is its own
            out.append((carry + p, True, True))
            carry = []
            continue
        if out and not strong[k] and not carry and _open_bracket(out[-1][0]):
            # "two arms (PSM1 | and PSM2) with grippers": the list in brackets goes on, and so does
            # the clause (its grippers had gone to PSM2 alone)
            out[-1][0].extend(p)
            continue
        if has_verb(p):
            if carry and all(names(carry)) and any(names(p)):
                # "PSM1 and PSM2, each with a needle driver, and an ECM that holds an endoscope":
                # the carried pieces are a clause of their own, not this one's subject
                out.append((carry, True, False))
                carry = []
            out.append((carry + p, False, False))
            carry = []
            continue
        arm, instr = names(p)
        prev_ok = bool(out) and not strong[k] and not carry
        if arm and instr:
            # "PSM1 | and PSM2 with needle drivers": what was carried (the dangling "PSM1") joins it;
            # carried words that name an instrument of their own are not this clause's
            if carry and names(carry)[1]:
                out.append((carry, all(names(carry)), False))
                carry = []
            out.append((carry + p, True, False))
            carry = []
        elif prev_ok and dangling(out[-1][0]):
            out[-1][0].extend(p)
        elif dangling(p) or not prev_ok or (not out and k + 1 < len(pieces)):
            carry.extend(p)
        else:
            out[-1][0].extend(p)
    if carry:
        # "..., and grippers to the first and second arms": a gapped clause split at its "and"
        out.append((carry, not has_verb(carry) and all(names(carry)), False))
    return out


def _numbers_arms(parsed: list[ParsedSentence], profile: DomainProfile) -> bool:
    """Does the setup number any arm: an ordinal ("the first arm", "the third one"), a number ("arm
    1", "Arm 3") or a numbered name ("PSM1")?"""
    for ps in parsed:
        for t in ps.doc:
            if t.lower_ in profile.ordinals or profile.numbered_arm(t.text) is not None:
                return True
            if t.like_num and t.dep_ == "nummod" and t.i > t.head.i and t.head.lemma_.lower() in profile.arm_nouns:
                return True
    return False


def extract_setup(parsed: list[ParsedSentence], starts: list[int], paragraph: int, profile: DomainProfile) -> Setup:
    """``parsed``: the setup paragraph's sentences; ``starts``: their offsets in the document."""
    ordinals: dict[int, Span | None] = {}
    count = 0
    links: dict[int, list[str]] = {}
    last_arms: list[int] = []
    kind_arms: list[tuple[str, str]] = []  # the arms named by their instrument ("the ECM"): (name, carried)
    names: dict[int, list[str]] = {}  # "PSM1": what the text calls an arm, besides "the first arm"
    sides: dict[str, int] = {}  # "the left arm": numbered in the order the setup names them
    called: dict[str, int] = {}  # "three arms (A1, A2 and A3)": the names the setup declares
    by_kind: dict[str, int] = {}  # "a camera arm" beside "a left arm and a right arm"
    wn_cache: dict[str, bool] = {}

    def number_of(a: Any) -> int | None:
        """The number of the arm that the arm word ``a`` names: by its side ("the left arm"), its
        ordinal ("the third arm", also for "Arm 3", which the parser reads so), its dVRK name or
        the name the setup gave it."""
        if not _arm_word(a, profile):
            return None
        return (
            next((sides[c.lower_] for c in a.lefts if c.lower_ in sides), None)
            or next((profile.ordinals[c.lower_] for c in a.lefts if c.lower_ in profile.ordinals), None)
            or profile.numbered_arm(a.text)
            or called.get(a.text)
        )

    def add_link(o: int, instr: str) -> None:
        lst = links.setdefault(o, [])
        if instr not in lst:
            lst.append(instr)

    for ps, base in zip(parsed, starts):
        doc, off = ps.doc, ps.offsets
        kinds = _kinds_with_sides(doc, profile)
        if kinds is not None:
            number = max([*ordinals, *links], default=0) + 1
            for kind_of, members in kinds:
                for arm_tok in members:
                    if arm_tok is None:
                        ordinals.setdefault(number, None)
                    else:
                        side_tok = next(c for c in arm_tok.lefts if c.lower_ in profile.side_words)
                        sides[side_tok.lower_] = number
                        names.setdefault(number, []).append(f"{side_tok.lower_} arm")
                        a, b = off[side_tok.idx], off[arm_tok.idx + len(arm_tok.text) - 1] + 1
                        ordinals[number] = Span(ps.text[a:b], base + a, base + b)
                    add_link(number, kind_of)
                    number += 1
            count = max(count, number - 1)
            continue
        # "a camera arm and two gripper arms, PSM1 and PSM2": beside the arms the dVRK names (when
        # no name is its instrument's, "the ECM"), the arm named by its instrument is the one after
        # them (it had been PSM1, or its camera every PSM's)
        named = {num for w in doc if (num := profile.numbered_arm(w.text)) is not None}
        beside_names = bool(named) and not any(w.lemma_.lower() in profile.instrument_arms for w in doc)
        # arms mentioned, with ordinals
        for t in doc:
            low = t.lower_
            if (
                t.lemma_.lower() in profile.arm_nouns
                or low in profile.arm_nouns
                or low.rstrip("s") in profile.arm_nouns
            ):
                for c in t.children:
                    if c.dep_ == "nummod":
                        n = profile.cardinals.get(c.lower_) or (int(c.text) if c.text.isdigit() else 0)
                        if c.i > t.i and n:
                            ordinals.setdefault(n, None)  # "arm 1", "arm one"
                        elif not any(g.lower_ in _PART_OF for g in t.lefts):
                            count = max(count, n)  # "three arms", not "the first two arms"
            numbered_as = (
                [profile.ordinals[w.lower_] for c in t.lefts for w in c.subtree if w.lower_ in profile.ordinals]
                if t.lemma_.lower() in profile.arm_nouns or low.rstrip("s") in profile.arm_nouns
                else None
            )
            if numbered_as is not None and (numbered_as or not _kind_of_arm(t, profile)):
                # (the names of "two gripper arms (L and R) and a camera arm (C)" go with the arms'
                # numbers in the order named, below)
                declared = _declared_names(t, profile)
                if declared and len(numbered_as) == len(declared):
                    first = numbered_as  # "the first arm (A1)"
                elif declared and not numbered_as and len(declared) >= count:
                    first = list(range(1, len(declared) + 1))  # "three arms (A1, A2 and A3)"
                else:
                    first = []
                for num, name in zip(first, declared):
                    if name not in names.setdefault(num, []):
                        names[num].append(name)
                    called[name] = num
                    if name.endswith(" arm"):  # "three arms (left, right and middle)"
                        sides[name.removesuffix(" arm")] = num
            if _side_of_arm(t, profile) and low not in sides:
                number = next(k for k in range(1, len(ordinals) + 2) if k not in ordinals)
                sides[low] = number
                names.setdefault(number, []).append(f"{low} arm")
                arm = t.head.head if t.dep_ == "conj" else t.head
                if arm.lemma_.lower() not in profile.arm_nouns or arm.i < t.i:
                    arm = t  # "the left and the right arm": the side word alone
                s, e = off[t.idx], off[arm.idx + len(arm.text) - 1] + 1
                ordinals[number] = Span(ps.text[s:e], base + s, base + e)
                continue
            kind = (
                _kind_of_arm(t, profile)
                if numbered_as == [] and t.tag_ == "NN" and not any(c.lower_ in profile.side_words for c in t.lefts)
                else None
            )
            # ("a first arm and a second arm, ..., and a camera arm": not beside dVRK names, whose
            # "an endoscope manipulator (ECM)" is the ECM, numbered below)
            introduced = (
                t.dep_ in ("conj", "dobj")  # not "the third arm is a camera arm"
                and any(c.lower_ in ("a", "an") for c in t.lefts)
                and any(w.lower_ in profile.ordinals for w in doc)
                and not named
            )
            if kind is not None and (sides or introduced or beside_names or any(_side_of_arm(w, profile) for w in doc)):
                # "a left arm and a right arm, each with a gripper, and a camera arm": beside arms
                # named by their side (or "a first arm and a second arm, ..."), an arm named by its
                # instrument is the next one (it was lost)
                if kind not in by_kind:
                    # (the numbers the sentence gives the other arms, named after it or not)
                    taken = set(ordinals) | (named if beside_names else set())
                    if introduced:
                        taken |= {profile.ordinals[w.lower_] for w in doc if w.lower_ in profile.ordinals}
                    # "a camera arm (the third)": the number it is given (it had been the next one)
                    given = _ordinals_in_apposition(t, profile)
                    number = (
                        given[0] if len(given) == 1 else next(k for k in range(1, len(taken) + 2) if k not in taken)
                    )
                    by_kind[kind] = number
                    first = next((c for c in t.lefts if c.dep_ in ("compound", "amod")), t)
                    s, e = off[first.idx], off[t.idx + len(t.text) - 1] + 1
                    ordinals[number] = Span(ps.text[s:e], base + s, base + e)
                add_link(by_kind[kind], kind)
                continue
            numbered = profile.numbered_arm(t.text)
            if numbered is not None:  # "PSM1"
                if t.text not in names.setdefault(numbered, []):
                    names[numbered].append(t.text)
                if ordinals.get(numbered) is None:
                    s = off[t.idx]
                    ordinals[numbered] = Span(t.text, base + s, base + s + len(t.text))
                continue
            o = profile.ordinals.get(low)
            if (
                o is not None
                and (
                    t.head.lemma_.lower() in profile.arm_nouns
                    or t.dep_ in ("pobj", "conj", "nsubj", "nsubjpass", "dobj")
                )
                and (o not in ordinals or ordinals[o] is None)
            ):
                head = t.head if t.head.lemma_.lower() in profile.arm_nouns else t
                s = off[doc[min(t.i, head.i)].idx]
                last = doc[max(t.i, head.i)]
                e = off[last.idx + len(last.text) - 1] + 1
                ordinals[o] = Span(ps.text[s:e], base + s, base + e)
        for w in doc:
            # "a left arm and a right arm with grippers", "has PSM1 and PSM2 with graspers": a
            # plural instrument after coordinated arms is each one's (the first arm had none)
            plural = next(
                (
                    _instrument_at(g, profile)
                    for g in w.children
                    if w.lower_ == "with" and g.dep_ == "pobj" and g.tag_ in ("NNS", "NNPS")
                ),
                None,
            )
            held = (
                w.head
                if w.head.pos_ != "VERB"
                # (the object; "The dVRK has PSM1/nsubj and PSM2 with ...": any noun between them)
                else next((c for c in w.head.children if c.dep_ in ("dobj", "nsubj") and w.head.i < c.i < w.i), None)
            )
            if not plural or held is None:
                continue
            first = held.head if held.dep_ == "conj" else held
            group = [a for a in (first, *first.conjuncts) if a.i < w.i]  # not "..., and a camera arm"
            if len(group) < 2:
                continue
            for a in group:
                arm_no = number_of(a)
                if arm_no is not None:
                    add_link(arm_no, plural)
        # docking clauses, found by position (the parser often mis-attaches long setup sentences)
        prev_docking = False
        for chunk, gapped, labelled in _clauses(doc, profile):
            verbs = [w for w in chunk if w.pos_ in ("VERB", "AUX")]
            # "The first two hold/NN grippers", "Arms 1 and 2 hold/NN grippers": with no verb at all,
            # a docking verb the tagger read as a noun, before the instrument ("The first two arms
            # end/NN in grippers": or before "in" and the instrument)
            noun_verb = not verbs and any(
                w.pos_ == "NOUN"
                and w.lower_.removesuffix("s") in profile.docking_verbs
                and (
                    _opens_instrument(chunk, k + 1, profile)
                    or (chunk[k + 1].lower_ in ("in", "with") and _opens_instrument(chunk, k + 2, profile))
                )
                for k, w in enumerate(chunk[:-1])
            )
            docking = (
                noun_verb
                or any(
                    _is_docking(w.lemma_.lower(), profile, wn_cache)
                    for w in verbs
                    if w.pos_ == "VERB" or w.lemma_ == "have"
                )
                or (gapped and prev_docking)
                # "(PSM1 with a grasper, PSM2 with a grasper)": an arm with its instrument, no verb
                or (gapped and _with_instrument(chunk, profile))
                or labelled  # "Arm 1: gripper"
                # "the camera is on the third arm"
                or any(w.lemma_ == "be" and any(c.lower_ == "on" for c in w.children) for w in verbs)
            )
            prev_docking = docking
            if any(w.dep_ == "neg" or (w.dep_ == "det" and w.lower_ in ("no", "neither")) for w in chunk):
                docking = False  # "the second arm is not equipped with a gripper", "has no camera"
            arms: list[int] = []
            instruments: list[str] = []
            pronoun = plural_arms = plural_named = other_arms = other_one = False
            named_by_kind = ""
            arm_numbers: set[int] = set()  # tokens taken as arm numbers ("arm 2")
            bracketed = _in_brackets(chunk)
            # "two with grippers (the left arm and the right arm)": arms named in brackets, which
            # are the clause's arms only when it counts none ("two arms (PSM1 and PSM2) with ...")
            named_inside: list[int] = []
            for k, w in enumerate(chunk):
                low = profile.typos.get(w.lower_, w.lower_)
                o = profile.ordinals.get(low)
                arm_after = w.dep_ == "nummod" and w.head.lemma_.lower() in profile.arm_nouns and w.i > w.head.i
                if w.dep_ == "conj" and w.pos_ == "NUM":  # "arms 1 and 2": the 2 hangs on the 1 or on "arms"
                    h = w.head
                    arm_after = (h.dep_ == "nummod" and h.head.lemma_.lower() in profile.arm_nouns) or (
                        h.lemma_.lower() in profile.arm_nouns
                        and any(c.dep_ == "nummod" and c.i > h.i for c in h.children)
                    )
                if w.pos_ == "NUM" and k > 0 and chunk[k - 1].i in arm_numbers and w.i - chunk[k - 1].i == 2:
                    arm_after = True  # "Arms 1 and 2 hold, ...": the parser hung the 2 on "hold"/NN
                if o is None and arm_after:
                    arm_numbers.add(w.i)
                    o = profile.cardinals.get(low) or (int(w.text) if w.text.isdigit() else None)  # "arm 2"
                o = o if o is not None else profile.numbered_arm(w.text)  # "PSM2"
                o = o if o is not None else called.get(w.text)  # "A2", as the setup named it
                if o is None and low in sides and _side_of_arm(w, profile):
                    o = sides[low]  # "the left arm"
                if (
                    o is None
                    and w.lemma_.lower() in profile.instrument_arms
                    and w.tag_ not in ("NNS", "NNPS")
                    and not _other_name_of_a_kind_arm(w, profile)
                ):
                    named_by_kind = w.text  # "the ECM holds the endoscope": an arm its instrument names
                nxt = chunk[k + 1] if k + 1 < len(chunk) else None
                last = nxt is not None and (nxt.lower_ == "one" or nxt.lemma_.lower() in profile.arm_nouns)
                if o is None and low in _LAST and last and (count or links):
                    # "the last arm", "the last one": of the arms counted, or the one after those
                    # named so far ("the first two arms hold graspers and the last one ...")
                    o = count or max([*links, *ordinals]) + 1
                if (w.pos_ == "NUM" and low in profile.cardinals and k > 0 and chunk[k - 1].lower_ in _OTHER) or (
                    low == "others" and w.pos_ in ("NOUN", "PRON")
                ):
                    plural_arms = other_arms = True  # "the other two carry grippers", "on the others"
                if low == "one" and w.pos_ in ("NOUN", "PRON") and k > 0 and chunk[k - 1].lower_ in _OTHER:
                    plural_arms = other_arms = other_one = True  # "the other one holds a camera"
                if o is not None and not (
                    # "the first gripper" names an instrument; "Arm 1: gripper" an arm and its instrument
                    nxt is not None
                    and _instrument_at(nxt, profile)
                    and nxt.lemma_.lower() not in profile.arm_nouns
                    and not (labelled and w.head.i != nxt.i)
                ):
                    if w.i in bracketed:
                        named_inside.append(o)
                    elif o not in arms:
                        arms.append(o)
                    if o == 1 and nxt is not None and nxt.pos_ == "NUM" and nxt.lower_ in profile.cardinals:
                        # "the first two (arms) carry grippers"
                        arms.extend(k for k in range(2, profile.cardinals[nxt.lower_] + 1) if k not in arms)
                elif w.lemma_.lower() in profile.arm_nouns and (
                    w.tag_ in ("NNS", "NNPS") or any(c.lower_ in ("each", "every", "all", "both") for c in w.lefts)
                ):
                    plural_arms = True
                    # (not "three arms" as the setup counts them: "three arms, two with grippers ...")
                    counting = (
                        count > 0
                        and any(c.dep_ == "nummod" and profile.cardinals.get(c.lower_) == count for c in w.lefts)
                        and not any(c.dep_ == "det" for c in w.lefts)
                    )
                    plural_named = plural_named or not counting
                    other_arms = other_arms or any(c.lower_ in ("other", "remaining") for c in w.lefts)
                    first_n = [c for c in w.lefts if c.dep_ == "nummod" and c.lower_ in profile.cardinals]
                    if first_n and any(c.lower_ == "first" for c in w.lefts):
                        arms.extend(o for o in range(1, profile.cardinals[first_n[0].lower_] + 1) if o not in arms)
                elif (w.pos_ == "PRON" and low in ("it", "them", "they")) or (
                    # "a left arm and a right arm, both fitted with grippers": the arms just named
                    low in ("both", "each", "all") and w.dep_ in ("nsubj", "nsubjpass")
                ):
                    pronoun = True
                if w.pos_ in ("NOUN", "PROPN") and not (
                    nxt is not None and w.dep_ == "compound" and nxt.pos_ == "NOUN"
                ):
                    # (not a role: "needle drivers used as grippers" carry needle drivers)
                    role = w.dep_ == "pobj" and w.head.lower_ == "as"
                    instr = None if role else _instrument_at(w, profile)
                    if instr and w.lemma_.lower() not in profile.arm_nouns and instr not in instruments:
                        instruments.append(instr)
                    elif w.lemma_.lower() in profile.arm_nouns and not (
                        by_kind and _kind_of_arm(w, profile) in by_kind
                    ):
                        # (not the camera arm numbered beside the side-named ones: it is linked)
                        for c in w.lefts:
                            ci = profile.instrument(c.lemma_.lower())
                            if ci and ci not in instruments:
                                instruments.append(ci)
                                docking = True  # "the camera arm"
            bracketed_kinds = _kinds_numbered_in_brackets(chunk, profile)
            if bracketed_kinds and not arms:
                for o, instr in bracketed_kinds:
                    add_link(o, instr)
                continue
            # (not for "the first and second arms"; for "the other one a camera", yes)
            counted = (
                _counted_instruments(chunk, profile, count) if not arms and (not plural_named or other_arms) else []
            )
            if not arms and not counted:
                arms = list(dict.fromkeys(named_inside))
            if counted and sum(n for n, _ in counted) <= max(count, len(ordinals)):
                # "three arms: two with grippers and one with a camera": the arms in order, by count
                free = [o for o in sorted(set(ordinals) | set(range(1, count + 1))) if o not in links]
                for n, instr in counted:
                    for o in free[:n]:
                        add_link(o, instr)
                    free = free[n:]
                prev_docking = True  # "two with grippers and one with a camera (the third)": docks the next too
                continue
            if not arms and plural_arms:
                arms = sorted(set(ordinals) | set(range(1, count + 1)))
                # not the arm named by another instrument ("two gripper arms, PSM1 and PSM2, and a
                # camera arm": the gripper arms' grippers are not the camera arm's)
                docked = {profile.instrument_class(i) for i in instruments}
                others = {n for k, n in by_kind.items() if profile.instrument_class(k) not in docked}
                arms = [o for o in arms if o not in others]
                if other_arms:  # "the other two arms": those without an instrument so far
                    arms = [o for o in arms if o not in links]
                if not arms and other_one and links:
                    arms = [max([*links, *ordinals]) + 1]  # "the first two arms ..., the other one ..."
            if not arms and named_by_kind and instruments and docking:
                kind_arms.extend((named_by_kind, i) for i in instruments)  # numbered once the others are
                continue
            if not arms and pronoun:
                arms = list(last_arms)
            if arms:
                last_arms = arms
            if not instruments or not arms or not docking:
                continue
            if len(arms) == len(instruments) > 1:
                for o, instr in zip(arms, instruments):
                    add_link(o, instr)
            else:
                for o in arms:
                    for instr in instruments:
                        add_link(o, instr)
    for ps in parsed:
        for t in ps.doc:
            lemma = t.lemma_.lower()
            if lemma not in profile.instrument_arms or t.tag_ not in ("NN", "NNP"):
                continue
            if t.text in (n for n, _ in kind_arms) or any(t.text in v and k in links for k, v in names.items()):
                continue  # docked already, by name
            appos_of = number_of(t.head) if t.dep_ == "appos" else None
            if appos_of is None and _other_name_of_a_kind_arm(t, profile):
                continue
            if appos_of is not None:
                # "Arm 3 (the ECM) holds a stereo camera": another name of that arm
                if t.text not in names.setdefault(appos_of, []):
                    names[appos_of].append(t.text)
                if appos_of not in links:
                    add_link(appos_of, profile.instrument_arms[lemma])
            else:
                # "PSM1 and PSM2 with graspers and an ECM": an arm its instrument names, docked with
                # nothing else, carries that instrument (it was lost)
                kind_arms.append((t.text, profile.instrument_arms[lemma]))
    for name, instr in kind_arms:
        # "PSM1 and PSM2 hold grippers, and the ECM holds the endoscope": the ECM is the arm left
        # without an instrument (of those counted), else the next one
        known = sorted(set(ordinals) | set(range(1, count + 1)))
        o = next((k for k, v in names.items() if name in v), None)
        o = o or next((k for k in known if k not in links), max(known, default=0) + 1)
        ordinals.setdefault(o, None)
        if name not in names.setdefault(o, []):
            names[o].append(name)
        add_link(o, instr)
    if not ordinals:
        # "two gripper arms and a camera arm": no ordinals, so number the arms in the order named
        sequential: dict[int, list[str]] = {}
        next_o = 1
        for ps in parsed:
            for t in ps.doc:
                if t.lemma_.lower() not in profile.arm_nouns:
                    continue
                kind = _kind_of_arm(t, profile)
                if kind is None:
                    continue
                n = next(
                    (
                        profile.cardinals.get(c.lower_) or (int(c.text) if c.text.isdigit() else 0)
                        for c in t.lefts
                        if c.dep_ == "nummod"
                    ),
                    1,
                )
                declared = _declared_names(t, profile)  # "two gripper arms (L and R)"
                for k, o in enumerate(range(next_o, next_o + max(n, 1))):
                    sequential.setdefault(o, []).append(kind)
                    if len(declared) == max(n, 1) and declared[k] not in names.setdefault(o, []):
                        names[o].append(declared[k])
                next_o += max(n, 1)
        if sequential:
            links = sequential
            count = max(count, len(links))
    for n in range(1, count + 1):
        ordinals.setdefault(n, None)
    for o in links:
        ordinals.setdefault(o, None)
    if profile.arm_numbering and not _numbers_arms(parsed, profile):
        # "a camera arm and two gripper arms, the left arm and the right arm": the text numbers no
        # arm, so they take the robot's numbers (the camera arm had been the first arm, which the
        # planner's robot has as a gripper arm: no plan)
        def rank(o: int) -> int:
            kinds = [profile.instrument_class(i) for i in links.get(o, ())]
            order = profile.arm_numbering
            return min((order.index(k) for k in kinds if k in order), default=len(order))

        new = {o: k for k, o in enumerate(sorted(ordinals, key=lambda o: (rank(o), o)), start=1)}
        ordinals = {new[o]: span for o, span in ordinals.items()}
        links = {new[o]: v for o, v in links.items()}
        names = {new[o]: v for o, v in names.items()}
    arms_out: list[Arm] = []
    for o in sorted(ordinals):
        carried = tuple(links.get(o, ()))
        word = _ORD_WORDS.get(o, f"arm {o}")
        aliases = [f"{word} arm", f"arm {o}", *names.get(o, ())]
        for i in carried:
            aliases += [i, f"{word} {i}", f"{i} arm"]
            kind = profile.instrument_class(i)
            if kind != i:
                aliases += [kind, f"{kind} arm"]
        arms_out.append(
            Arm(profile.arm_id(o), o, carried, tuple(dict.fromkeys(aliases)), ordinals[o], tuple(names.get(o, ())))
        )
    return Setup(tuple(arms_out), paragraph)
