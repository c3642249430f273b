"""The verb rules: tense, modal and verb-form, read from the dependency parse of one sentence.

A main action is the head of a main clause (the root, and the verbs joined to it by coordination,
a semicolon or an otherwise-branch); verbs inside condition, temporal and relative clauses are not
actions and are left alone. Each rule rewrites the whole verb group ("had reached", "should be
placed", "keeps pulling") to the present tense that agrees with its subject, so that accepting
the suggestion gives a sentence that passes.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

from spacy.tokens import Doc, Token

from core.check import inflect
from core.check.base import CheckVocab, Finding, finding
from core.check.connectors import continued_clause
from core.roles import inverted_condition, negation

# "shall" is the obligation of requirements English ("the camera shall identify the ring"), a
# modal like "must"; a finding that called it the future tense misnamed what the author wrote
MODALS = {"should", "must", "shall", "sha", "can", "ca", "could", "may", "might", "would", "ought"}
FUTURE = {"will", "'ll", "wo"}
SEMI_MODALS = {"have", "need"}  # "has to grasp", "needs to grasp"
# "is required (supposed, expected) to grasp"; "is to grasp" with a doer for its subject
PASSIVE_MODALS = {"require", "suppose", "expect", "oblige"}
_NORMAL = {"ca": "can", "wo": "will", "sha": "shall", "'ll": "will"}
_CLAUSE_LINKS = {"conj", "ccomp", "parataxis"}
_SUBJECTS = {"nsubj", "nsubjpass", "csubj", "csubjpass", "expl"}
_PLURAL_PRONOUNS = {"they", "we", "you", "i", "these", "those", "both"}


def is_verb(tok: Token) -> bool:
    return tok.pos_ in ("VERB", "AUX") or tok.tag_.startswith("VB") or tok.tag_ == "MD"


def main_verbs(doc: Doc) -> list[Token]:
    """Heads of the main clauses, in text order."""
    out: list[Token] = []
    seen: set[int] = set()
    stack = [t for t in doc if t.dep_ == "ROOT" or t.head.i == t.i]
    while stack:
        tok = stack.pop()
        if tok.i in seen:
            continue
        seen.add(tok.i)
        # a subordinate clause left as the root of a fragment ("If the ring is close, the arm.") is no main clause
        if is_verb(tok) and not any(c.dep_ == "mark" for c in tok.children):
            out.append(tok)
        stack.extend(c for c in tok.children if c.dep_ in _CLAUSE_LINKS and is_verb(c))
    return sorted(out, key=lambda t: t.i)


def subject_of(verb: Token) -> Token | None:
    tok: Token | None = verb
    for _ in range(50):  # a long chain of "and ... and" is not walked to its start
        if tok is None:
            break
        for child in tok.children:
            if child.dep_ in _SUBJECTS:
                return child
        tok = tok.head if tok.dep_ in ("conj", "xcomp") and tok.head.i != tok.i else None
    return None


def person_of(verb: Token) -> inflect.Person:
    subj = subject_of(verb)
    if subj is None:
        # "Grasp the ring." / "... and lift it.": an imperative; a subjectless passive stays 3sg.
        return "3sg" if any(c.dep_ == "auxpass" for c in verb.children) else "imperative"
    if subj.tag_ in ("NNS", "NNPS") or subj.lower_ in _PLURAL_PRONOUNS:
        return "plural"
    if any(c.dep_ == "conj" and c.pos_ in ("NOUN", "PROPN", "PRON") for c in subj.children):
        return "plural"
    return "3sg"


@dataclass
class VerbGroup:
    """A main verb with its auxiliaries: the span a suggestion replaces."""

    head: Token  # the clause head the auxiliaries hang on ("keeps", "has", "reached")
    action: Token  # the verb that names the action ("pulling", "grasp", "reached")
    tokens: list[Token]  # every token of the group, in order (aux, neg, head, particles, action)

    @property
    def text(self) -> str:
        return self.head.doc[self.tokens[0].i : self.tokens[-1].i + 1].text  # type: ignore[no-any-return]

    @property
    def start(self) -> int:
        return self.tokens[0].idx

    @property
    def end(self) -> int:
        last = self.tokens[-1]
        return last.idx + len(last.text)

    def auxes(self) -> list[Token]:
        return [c for t in (self.head, self.action) for c in t.children if c.dep_ in ("aux", "auxpass")]

    @property
    def negated(self) -> bool:
        return any(c.dep_ == "neg" for t in (self.head, self.action) for c in t.children)

    @property
    def passive(self) -> bool:
        return any(c.dep_ == "auxpass" for c in self.action.children) or (
            self.action.tag_ == "VBN" and any(a.lemma_ == "be" for a in self.action.children if a.dep_ == "aux")
        )


def _group(head: Token, action: Token) -> VerbGroup:
    members = {head.i, action.i}
    for tok in (head, action):
        for c in tok.children:
            if c.dep_ in ("aux", "auxpass", "neg") and c.i < action.i:
                members.add(c.i)
            if tok is head and head is not action and c.dep_ == "prt":
                members.add(c.i)
    lo, hi = min(members), max(members)
    doc = head.doc
    return VerbGroup(head, action, [doc[i] for i in range(lo, hi + 1)])


def rewrite(group: VerbGroup, person: inflect.Person) -> str:
    """The group in the present tense: dropped auxiliaries, kept adverbs, inflected verb."""
    dropped = {t.i for t in group.tokens if t.dep_ in ("aux", "auxpass", "neg", "prt")}
    dropped.add(group.head.i)
    dropped.add(group.action.i)
    kept = [t.text for t in group.tokens if t.i not in dropped]
    action = group.action
    lemma = action.lemma_.lower() if action.lemma_ else inflect.lemma_of(action.text)
    if lemma in ("", "-pron-") or lemma == action.lower_ and action.tag_ in ("VBD", "VBN", "VBG"):
        lemma = inflect.lemma_of(action.text)
    if group.passive:
        core = f"{inflect.be(person)}{' not' if group.negated else ''} {action.text}"
    elif group.negated:
        core = f"{inflect.do(person)} not {lemma}"
    else:
        core = inflect.present(lemma, person)
    text = " ".join([*kept, core])
    return inflect.match_case(text, group.text) if group.start == 0 else text


def _xcomp(tok: Token, tags: tuple[str, ...], with_to: bool) -> Token | None:
    for c in tok.children:
        if c.dep_ == "xcomp" and c.tag_ in tags:
            has_to = any(a.dep_ == "aux" and a.lower_ == "to" for a in c.children)
            if has_to == with_to:
                return c
    return None


def _passive_conjunct(verb: Token) -> bool:
    """A participle joined to a passive verb ("is grasped, lifted and placed"): it shares the
    auxiliary, so it is the present passive, not a past tense. So is one the tagger calls a past
    tense, with no subject of its own ("is carried to the peg and placed/VBD on it")."""
    tok = verb
    for _ in range(50):
        past = tok is verb and tok.tag_ == "VBD" and not any(c.dep_ in ("nsubj", "nsubjpass") for c in tok.children)
        if tok.dep_ != "conj" or (tok.tag_ != "VBN" and not past) or tok.head.i == tok.i:
            return False
        tok = tok.head
        if any(c.dep_ == "auxpass" and c.tag_ in ("VBZ", "VBP") for c in tok.children):
            return True
    return False


def verb_findings(doc: Doc, vocab: CheckVocab, has_loop: bool) -> Iterator[Finding]:
    """tense, modal, verb-form, negated-action (and loop-connector for "keep ... -ing") on the main verbs."""
    continued = {
        c.i
        for t in doc
        if any(m.dep_ == "mark" for m in t.children)
        for c in (continued_clause(t, vocab.doers),)
        if c is not None
    }
    for head in main_verbs(doc):
        if _inverted(head, vocab):
            continue  # "Should it remain covered, ...": an inverted condition (connectors.py), not a step
        if head.i in continued:
            continue  # "... while the ROI is hidden and the force is not reached": the clause's second half
        yield from _verb_group_findings(head, vocab, has_loop)


def _inverted(verb: Token, vocab: CheckVocab) -> bool:
    """The verb of an inverted condition: "*Should* it remain covered, ..." opens with its auxiliary."""
    return any(a.dep_ == "aux" and inverted_condition(verb.doc, a, vocab.inversion_markers) for a in verb.children)


def _obligation(head: Token, vocab: CheckVocab) -> bool:
    """ "is required to grasp", "is to be grasped", or "is to grasp" said of an arm, a tool or a
    person (not "the goal is to place all rings")."""
    lemma = head.lemma_.lower()
    if lemma in PASSIVE_MODALS:
        return any(a.dep_ == "auxpass" for a in head.children)
    if lemma != "be" or any(c.dep_ == "acomp" for c in head.children):
        return False  # ("whichever arm is nearer to the ring to reach it": a purpose, no duty)
    if any(
        c.dep_ == "xcomp" and c.tag_ == "VBN" and any(a.dep_ == "auxpass" for a in c.children) for c in head.children
    ):
        return True  # "the ring is to be grasped"
    subj = next((c for c in head.children if c.dep_ == "nsubj"), None)
    return subj is not None and (subj.lemma_.lower() in vocab.doers or subj.pos_ in ("PROPN", "PRON"))


def _verb_group_findings(head: Token, vocab: CheckVocab, has_loop: bool) -> Iterator[Finding]:
    lemma = head.lemma_.lower()
    action = head
    aspect = False
    semi_modal: str | None = None
    going_to = False
    if lemma in vocab.aspect_verbs:
        inner = _xcomp(head, ("VBG",), with_to=False) or _xcomp(head, ("VB",), with_to=True)
        if inner is not None:
            action, aspect = inner, True
    elif lemma in SEMI_MODALS or _obligation(head, vocab):
        inner = _xcomp(head, ("VB", "VBN"), with_to=True)
        if inner is not None:
            words = [a.text for a in head.children if a.dep_ == "auxpass" and a.i < head.i]
            action, semi_modal = inner, " ".join([*words, head.text, "to"])
    elif lemma == "go" and head.tag_ == "VBG":
        inner = _xcomp(head, ("VB",), with_to=True)
        if inner is not None and any(a.lemma_ == "be" for a in head.children if a.dep_ == "aux"):
            action, going_to = inner, True
    alemma = action.lemma_.lower()
    bare_participle = head.tag_ == "VBG" and not any(c.dep_ in ("aux", "auxpass") for c in head.children)
    if bare_participle and (lemma in vocab.use_verbs or head.dep_ == "ccomp"):
        return  # "extracts it using the gripper" misparsed as a clause: a participle, not an action
    passive_head = any(a.dep_ == "auxpass" for a in head.children) or head.tag_ == "VBN"
    shared_passive = _passive_conjunct(head)  # "the ring is grasped and lifted": "lifted" shares "is"
    if action is head and (alemma in ("be", "have") or alemma in vocab.state_verbs) and not passive_head:
        return
    if alemma in vocab.state_verbs:
        return
    group = _group(head, action)
    found = group.text
    person = person_of(head)
    fix = rewrite(group, person)
    if aspect and alemma == "go" and not any(c.dep_ in ("prep", "dobj", "advmod", "prt") for c in action.children):
        # "Keep going until the ROI is visible": the procedure repeats, which "repeat" says (the
        # fix had been "Go until ...", a move to nowhere)
        fix = ("Repeat" if found[:1].isupper() else "repeat") if subject_of(head) is None else "repeats"
    auxes = group.auxes()
    modal = next((a for a in auxes if a.tag_ == "MD" and a.lower_ in MODALS), None)
    if modal is not None or semi_modal is not None:
        name = semi_modal or _NORMAL.get(modal.lower_, modal.lower_)  # type: ignore[union-attr]
        yield finding("modal", group.start, group.end, fix, found=found, modal=name, fix=fix)
    # "..., let go of the flap": a verb whose past is its base form, with no subject, is an imperative
    imperative = (
        head.tag_ == "VBD"
        and head.lower_ == lemma
        and not auxes
        # no subject, or only the inverted condition's it was joined to ("Should it remain ..., let go")
        and (subject_of(head) is None or (head.dep_ == "conj" and _inverted(head.head, vocab)))
    )
    what: str | None = None
    if going_to or any(a.lower_ in FUTURE for a in auxes):
        what = "future tense"
    elif any(a.lemma_ == "have" and a.dep_ == "aux" for a in auxes) and semi_modal is None:
        what = "past perfect tense" if any(a.tag_ == "VBD" for a in auxes if a.lemma_ == "have") else "perfect tense"
    elif (
        not imperative
        and semi_modal is None
        and (
            (head.tag_ == "VBD" and not shared_passive)
            or any(a.tag_ == "VBD" for a in auxes)
            or (
                head.tag_ == "VBN"
                and not auxes
                and not shared_passive
                and (subject_of(head) is not None or head.dep_ == "ROOT")
            )
        )
    ):
        what = "past tense"
    if what is not None and fix.lower() != found.lower():  # "the scissors cut": past and present alike
        yield finding("tense", group.start, group.end, fix, found=found, what=what, fix=fix)
    neg = negation(head) or negation(action)
    if neg is not None and neg.dep_ == "neg":
        yield finding("negated-action", group.start, group.end, found=found)
    elif neg is not None:  # "No arm releases the ring", "The arm releases nothing"
        phrase = neg.doc[neg.left_edge.i : neg.right_edge.i + 1]
        yield finding("negated-action", phrase.start_char, phrase.end_char, found=phrase.text)
    progressive = action.tag_ == "VBG" or any(a.tag_ == "VBG" and a.dep_ == "auxpass" for a in auxes)
    if progressive and (aspect or not going_to):
        yield finding("verb-form", group.start, group.end, fix, found=found, fix=fix)
    if aspect and not has_loop:
        advice = f'write "{fix}" and end the iteration with "until ..."'
        yield finding("loop-connector", group.start, group.end, fix, found=found, advice=advice)
