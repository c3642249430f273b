"""The connector rules: conditions, sequences and loops given by words the method does not know.

The forbidden phrases and their replacements come from the profile. Here the parse decides
whether a phrase really is a connector ("next" in "Next, the arm ..." is; in "the next needle" it
is not), and builds a suggestion that keeps the meaning: "unless X" becomes "if" with X negated,
"while X" becomes "until" with X negated.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Iterator, Mapping
from typing import Any

from spacy.tokens import Doc, Token

from core.check import inflect
from core.check.base import CheckVocab, Finding, finding
from core.roles import inverted_condition, where_in_clause

# A connector phrase is never a noun, an adjective in a noun phrase, or a noun phrase's object.
_NOT_CONNECTOR_DEPS = {"amod", "compound", "nsubj", "nsubjpass", "dobj", "pobj", "attr", "poss", "nmod"}
_CLAUSE_END_PUNCT = {",", ";", ":", ".", "!", "?"}
_SUBORDINATORS = {"if", "in case", "once", "until"}  # rewrites that must open a clause


def phrase_pattern(phrases: tuple[str, ...] | list[str]) -> re.Pattern[str] | None:
    """A case-insensitive whole-word regex for any of ``phrases`` (None when there are none)."""
    return _phrase_pattern(tuple(phrases))


@functools.lru_cache(maxsize=64)
def _phrase_pattern(phrases: tuple[str, ...]) -> re.Pattern[str] | None:
    words = sorted({p.strip().lower() for p in phrases if p.strip()}, key=len, reverse=True)
    if not words:
        return None
    alt = "|".join(r"\s+".join(re.escape(w) for w in p.split()) for p in words)
    return re.compile(rf"(?<![\w-])(?:{alt})(?![\w-])", re.IGNORECASE)


def _match_at(doc: Doc, i: int, words: tuple[str, ...]) -> bool:
    if i + len(words) > len(doc):
        return False
    return all(doc[i + k].lower_ == w for k, w in enumerate(words))


def _clause_head(tokens: list[Token]) -> Token | None:
    """The verb of the clause a connector introduces."""
    for tok in tokens:
        if tok.dep_ == "mark":
            return tok.head
    last = tokens[-1]
    head = last.head
    # "as long as", "as soon as": the last "as" is the marker; its head is the clause verb.
    for tok in reversed(tokens):
        if tok.head.i not in {t.i for t in tokens} and tok.head.pos_ in ("VERB", "AUX"):
            head = tok.head
            break
    return head if head.i != last.i else None


def _is_connector(tokens: list[Token]) -> bool:
    first = tokens[0]
    if len(tokens) == 1:
        if first.pos_ in ("NOUN", "PROPN", "ADJ") and first.dep_ != "advmod":
            return False
        if first.dep_ in _NOT_CONNECTOR_DEPS:
            return False
    return True


def clause_tokens(head: Token, skip: set[int]) -> list[Token]:
    """The clause of ``head`` without the connector tokens and trailing punctuation."""
    doc = head.doc
    toks = [doc[i] for i in range(head.left_edge.i, head.right_edge.i + 1) if i not in skip]
    while toks and toks[-1].text in _CLAUSE_END_PUNCT:
        toks.pop()
    return toks


def continued_clause(head: Token, doers: frozenset[str]) -> Token | None:
    """The second half of a subordinate clause that the parser hung on the main verb: in "... keeps
    lifting while the ROI is hidden and the maximum force is not reached", "reached" is a conjunct
    of "keeps", not of "hidden". It joins the clause of ``head`` (an adverbial clause's verb) when
    only "and"/"or" and commas stand between them and its subject is a thing, not an arm, an
    instrument or a person (those start a step: "..., and the second arm waits"). None otherwise."""
    if head.dep_ != "advcl":
        return None
    doc = head.doc
    # ("keeps lifting the ring while ...": the clause hangs on "lifting", its second half on "keeps")
    for c in (c for a in head.ancestors for c in a.children):
        if c.dep_ != "conj" or c.i < head.i or c.pos_ not in ("VERB", "AUX"):
            continue
        subj = next((g for g in c.children if g.dep_ in ("nsubj", "nsubjpass")), None)
        between = doc[head.right_edge.i + 1 : c.left_edge.i]
        if (
            subj is not None
            and subj.pos_ in ("NOUN", "PROPN")
            and subj.lemma_.lower() not in doers
            and all(t.dep_ in ("cc", "punct") and t.lower_ in ("and", "or", ",") for t in between)
        ):
            return c
    return None


def _parts(head: Token, doers: frozenset[str]) -> tuple[list[Token], str] | None:
    """The verbs of a clause of states joined by one word ("X is hidden and Y is not reached"), with
    that word, or None when they are joined by both "and" and "or"."""
    parts = [head, *(c for c in head.children if c.dep_ == "conj" and c.pos_ in ("VERB", "AUX"))]
    more = continued_clause(head, doers)
    parts += [more] if more is not None else []
    doc = head.doc
    words = {
        t.lower_ for a, b in zip(parts, parts[1:], strict=False) for t in doc[a.i : b.left_edge.i] if t.dep_ == "cc"
    }
    if len(parts) == 1:
        return parts, "and"
    return (parts, words.pop()) if len(words) == 1 else None


_ALL_WORDS = frozenset({"all", "every", "each", "both"})


def negate(tokens: list[Token], head: Token, opposites: Mapping[str, str] | None = None) -> str | None:
    """The clause text with its verb negated ("is visible" -> "is not visible", and back). With
    ``opposites`` (the profile's "hidden" -> "visible"), a state that has a word for its negation says
    it: "stays hidden" -> "is visible", not "does not stay hidden"."""
    if not tokens:
        return None
    negs = [t for t in head.children if t.dep_ == "neg"]
    pieces: list[str] = []
    opposites = opposites or {}
    subject = next((c for c in head.children if c.dep_ in ("nsubj", "nsubjpass")), None)
    neither = next((c for c in subject.children if c.lower_ == "neither"), None) if subject is not None else None
    if not negs and neither is not None:
        # "neither the height nor the force has been reached" -> "the height or the force has been
        # reached" (it had been "... has not been reached", a double negative)
        for t in tokens:
            if t.i != neither.i:
                pieces.append(t.text_with_ws if t.lower_ != "nor" else f"or{t.whitespace_}")
        return "".join(pieces).strip()
    there = _negated_existential(tokens, head) if not negs else None
    if there is not None:
        return there
    if not negs and subject is not None and any(c.lower_ in _ALL_WORDS for c in subject.children):
        # "all rings are on their pegs" -> "not all rings are on their pegs" (not "all rings are not
        # on their pegs", which says that none is)
        return "not " + "".join(t.text_with_ws for t in tokens).strip()
    # "stays hidden" (an adjective), "is still hidden" (a passive: "hidden" is the head)
    be = next((c for c in head.children if c.dep_ == "auxpass" and c.lemma_ == "be"), None)
    state = head if be is not None and head.lower_ in opposites else None
    state = state or next((c for c in head.children if c.dep_ == "acomp" and c.lower_ in opposites), None)
    verb = be if state is head else head
    if not negs and state is not None and verb is not None and verb.lemma_.lower() in ("be", "stay", "remain"):
        person: inflect.Person = "3sg" if verb.tag_ == "VBZ" else "plural"
        drop = {c.i for c in head.children if c.dep_ == "advmod" and c.lower_ in ("still", "yet")}
        for t in tokens:
            if t.i == verb.i:
                pieces.append(f"{inflect.present('be', person)}{t.whitespace_}")
            elif t.i == state.i:
                pieces.append(f"{opposites[t.lower_]}{t.whitespace_}")
            elif t.i not in drop:
                pieces.append(t.text_with_ws)
        return "".join(pieces).strip()
    if negs:
        # "some ring is not on its peg" -> "every ring is on its peg" (not "some ring is on its peg")
        some = (
            next((c for c in subject.children if c.dep_ == "det" and c.lower_ in ("some", "any", "a", "an")), None)
            if subject is not None
            else None
        )
        for t in tokens:
            if some is not None and t.i == some.i:
                every = "all" if subject is not None and subject.tag_ in ("NNS", "NNPS") else "every"
                pieces.append(f"{inflect.match_case(every, t.text)}{t.whitespace_}")
            elif t.i not in {n.i for n in negs}:
                pieces.append(t.text_with_ws)
        return "".join(pieces).strip()
    aux = [t for t in head.children if t.dep_ in ("aux", "auxpass") and t.i < head.i]
    pivot: Token | None = aux[0] if aux else (head if head.lemma_ == "be" else None)
    if pivot is not None:
        for t in tokens:
            pieces.append(t.text_with_ws if t.i != pivot.i else f"{t.text} not{t.whitespace_ or ' '}")
        return "".join(pieces).strip()
    if head.tag_ in ("VBZ", "VBP", "VBD"):
        person = "3sg" if head.tag_ == "VBZ" else "plural"
        lemma = head.lemma_.lower() or inflect.lemma_of(head.text)
        for t in tokens:
            pieces.append(t.text_with_ws if t.i != head.i else f"{inflect.do(person)} not {lemma}{t.whitespace_}")
        return "".join(pieces).strip()
    return None


def _negated_existential(tokens: list[Token], head: Token) -> str | None:
    """ "there are rings that are not on their pegs" -> "all rings are on their pegs", "there is a
    ring on the board" -> "there is no ring on the board" (it had been "there are not rings that are
    not on their pegs"); None when ``head`` is no "there is"."""
    if head.lemma_ != "be" or not any(c.dep_ == "expl" for c in head.children):
        return None
    thing = next((c for c in head.children if c.dep_ == "attr"), None)
    if thing is None:
        return None
    inside = {t.i for t in tokens}
    lead = {c.i for c in thing.children if c.dep_ == "det" and c.lower_ in ("a", "an", "any", "some")}
    rel = next((c for c in thing.children if c.dep_ == "relcl" and c.lemma_ == "be"), None)
    rel_negs = {c.i for c in rel.children if c.dep_ == "neg"} if rel is not None else set()
    which = {c.i for c in rel.children if c.dep_ == "nsubj" and c.tag_ == "WDT"} if rel is not None else set()
    if rel is not None and rel_negs and which and all(t.i in inside for t in rel.subtree):
        # a thing that does not hold of some: it holds of all
        every = "all" if thing.tag_ in ("NNS", "NNPS") else "every"
        noun = [t for t in thing.subtree if t.i < rel.left_edge.i and t.i not in lead]
        said = [t for t in rel.subtree if t.i not in rel_negs and t.i not in which]
        return f"{every} " + "".join(t.text_with_ws for t in [*noun, *said]).strip()
    start = min(t.i for t in thing.subtree if t.i not in lead)
    pieces = [("no " if t.i == start else "") + t.text_with_ws for t in tokens if t.i not in lead]
    return "".join(pieces).strip()


def _concurrent(tokens: list[Token], vocab: CheckVocab) -> bool:
    """The clause after a loop connector is a step: an action verb whose subject is an arm, an
    instrument or a named arm ("while the first arm lifts the ring")."""
    head = _clause_head(tokens)
    if head is None or head.lower_ not in vocab.action_forms:
        return False
    # ("while the second arm waits/NNS": the tagger's noun, its subject a compound)
    subj = next((c for c in head.children if c.dep_ == "nsubj" or (c.dep_ == "compound" and c.i < head.i)), None)
    return subj is not None and (subj.lemma_.lower() in vocab.doers or subj.pos_ == "PROPN")


def _advice(category: str, repl: str | None) -> str:
    if category == "sequence":
        if repl is None:
            return 'write the steps in the order they happen, joined by "then" or "once"'
        return f'write "{repl}"'
    if category == "loop":
        if repl is None:
            return 'end the iteration with "until ..." or write "the procedure repeats until ..."'
        return f'write "{repl}"'
    return f'write "{repl}"' if repl else 'write "if" or "in case"'


def _is_marker(tokens: list[Token]) -> bool:
    """Does the phrase open a clause ("after the ring is grasped") rather than stand alone ("afterwards")?"""
    last = tokens[-1]
    return (
        any(t.dep_ == "mark" for t in tokens)
        or (last.dep_ in ("advmod", "prep") and last.head.dep_ == "advcl" and last.i < last.head.i)
        # "in the case where the ring is ...": the clause hangs on "case"
        or (
            len(tokens) > 1
            and last.lower_ in ("where", "that")
            and last.head.i > last.i
            and last.head.pos_ in ("VERB", "AUX")
        )
    )


def _derive(category: str, tokens: list[Token], vocab: CheckVocab) -> str | None:
    """A rewrite from the category alone, for a phrase the profile gives none for."""
    if category == "condition":
        return vocab.condition.allowed[0] if vocab.condition.allowed else None
    if category == "sequence":
        want = "once" if _is_marker(tokens) else "then"
        return want if want in vocab.sequence.allowed else None
    if category == "loop" and _is_marker(tokens) and "until" in vocab.loop.allowed:
        return "until not"
    return None


def _is_complement(tokens: list[Token]) -> bool:
    """ "checks whether the ring is on the peg": a complement clause, not a condition.

    A marker right after a verb that has no object opens that verb's complement; the small model
    labels it ccomp or advcl alike.
    """
    ids = {t.i for t in tokens}
    for t in tokens:
        clause = t.head
        governor = clause.head
        if t.dep_ != "mark" or clause.dep_ not in ("ccomp", "advcl") or governor.i in ids:
            continue
        if governor.pos_ in ("VERB", "AUX") and t.i == governor.i + 1:
            return not any(c.dep_ in ("dobj", "attr", "acomp") for c in governor.children)
    return False


def _stands_alone(doc: Doc, tokens: list[Token]) -> bool:
    """ "If not, ..." / "else" / "alternatively": the phrase is a clause of its own."""
    after = tokens[-1].i + 1
    return (after < len(doc) and doc[after].is_punct) or tokens[-1].dep_ in ("advmod", "cc", "intj")


_INDEX: dict[int, Any] = {}


def _phrase_index(vocab: CheckVocab) -> Any:
    """(prepositions by first word, forbidden phrases by first word, categories of each phrase)."""
    hit = _INDEX.get(id(vocab))
    if hit is not None and hit[0] is vocab:
        return hit[1]
    preps: dict[str, list[tuple[str, ...]]] = {}
    for p in vocab.not_connectors:
        words = tuple(p.split())
        preps.setdefault(words[0], []).append(words)
    by_first: dict[str, list[tuple[tuple[str, ...], str]]] = {}
    categories: dict[tuple[str, ...], set[str]] = {}
    for words, category in vocab.connector_phrases():
        by_first.setdefault(words[0], []).append((words, category))
        categories.setdefault(words, set()).add(category)
    index = (preps, by_first, categories)
    _INDEX[id(vocab)] = (vocab, index)
    return index


def connector_findings(doc: Doc, vocab: CheckVocab) -> Iterator[Finding]:
    """condition-connector, sequence-connector and loop-connector findings in one sentence."""
    text = doc.text
    other = phrase_pattern(list(vocab.otherwise))
    has_otherwise = bool(other and other.search(text))
    prep_phrases, by_first, categories = _phrase_index(vocab)
    taken: set[int] = set()
    for i in range(len(doc)):
        tok = doc[i]
        candidates = by_first.get(tok.lower_, []) + by_first.get(tok.lemma_.lower(), [])
        if tok.lower_ in vocab.inversion_markers:
            continue  # a modal, or an inverted condition (inverted_findings)
        if not candidates or i in taken or any(_match_at(doc, i, p) for p in prep_phrases.get(tok.lower_, ())):
            continue
        for words, category in sorted(set(candidates), key=lambda c: -len(c[0])):
            verb = False
            if not _match_at(doc, i, words):
                if not (len(words) == 1 and tok.pos_ == "VERB" and tok.lemma_.lower() == words[0]):
                    continue
                verb = True
            cats = categories[words]
            if len(cats) > 1:
                # "as long as", "while": a condition before an otherwise, else a duration (a loop).
                wanted = (
                    "condition" if has_otherwise and "condition" in cats else ("loop" if "loop" in cats else category)
                )
                if category != wanted:
                    continue
            tokens = [doc[i + k] for k in range(len(words))]
            phrase = " ".join(words)
            repl = vocab.rewrites[phrase] if phrase in vocab.rewrites else _derive(category, tokens, vocab)
            if category == "loop" and tok.pos_ == "VERB" and len(words) == 1:
                # "keeps pulling" is the verb rules' business; "iterates" alone becomes "repeats".
                if any(c.dep_ == "xcomp" for c in tok.children) or repl is None or " " in repl:
                    break
                verb = True
            if not verb and not _is_connector(tokens):
                continue
            if category == "otherwise" and not _stands_alone(doc, tokens):
                continue  # "if not visible" is a condition, not an "otherwise" in other words
            if category == "condition" and (_is_complement(tokens) or where_in_clause(tokens[0])):
                continue
            taken.update(t.i for t in tokens)
            yield _finding(doc, tokens, category, repl, verb, vocab)
            break


def inverted_findings(doc: Doc, vocab: CheckVocab) -> Iterator[Finding]:
    """ "Should the ROI still be covered, pull the flap": a condition-connector finding whose
    suggestion writes the condition with "If" ("If the ROI is still covered")."""
    from core.check.grammar import person_of

    tok = next((t for t in doc if not (t.is_punct or t.pos_ in ("ADV", "CCONJ"))), None)
    if tok is None or not inverted_condition(doc, tok, vocab.inversion_markers):
        return
    head = tok.head
    comma = next(w.i for w in doc[tok.i :] if w.text == ",")
    clause = doc[tok.i + 1 : comma]
    # the verb the auxiliary left bare: "be" of "be covered", or the verb itself ("remain")
    bare = next((w for w in clause if w.tag_ == "VB" and (w.i == head.i or w.head.i == head.i)), None)
    if bare is None and head.tag_ == "VBN" and head.lower_ == head.lemma_.lower() and head in clause:
        # "Should the ROI not become visible": the tagger's participle, which after the modal is the
        # bare verb (it had gone unflagged)
        bare = head
    if bare is None:
        return
    negs = [w for w in clause if w.dep_ == "neg" and w.i < bare.i] if bare.lemma_ != "be" else []
    if negs:
        # "Should it still not show" -> "If it still does not show" (it had been "it still not shows")
        pairs = [
            (f"{inflect.do(person_of(head))} not" if w.i == negs[0].i else w.text, w)
            for w in clause
            if w.i not in {n.i for n in negs[1:]}
        ]
    else:
        pairs = [(inflect.present(w.lemma_, person_of(head)) if w.i == bare.i else w.text, w) for w in clause]
    at = next(k for k, (_, w) in enumerate(pairs) if w.i == bare.i)
    if bare.lemma_ == "be":
        # "still be covered" -> "is still covered", "not be reachable" -> "is not reachable": a finite
        # "be" goes before the adverbs and the negation
        first = at
        while first > 0 and clause[first - 1].dep_ in ("advmod", "neg") and clause[first - 1].head.i == head.i:
            first -= 1
        pairs = [*pairs[:first], pairs[at], *pairs[first:at], *pairs[at + 1 :]]
    # each word keeps the space after it as written ("the arm's reach", not "the arm 's reach"); the
    # moved verb has one
    body = "".join(w + (" " if t.i == bare.i else t.whitespace_) for w, t in pairs).strip()
    suggestion = inflect.match_case(f"if {body}", tok.text)
    end = doc[comma - 1].idx + len(doc[comma - 1].text)
    yield finding(
        "condition-connector",
        tok.idx,
        end,
        suggestion,
        found=tok.text,
        advice=f'write "{suggestion}"',
        what="a condition",
    )


def _finding(doc: Doc, tokens: list[Token], category: str, repl: str | None, verb: bool, vocab: CheckVocab) -> Finding:
    from core.check.grammar import person_of

    start = tokens[0].idx
    end = tokens[-1].idx + len(tokens[-1].text)
    found = doc[tokens[0].i : tokens[-1].i + 1].text
    # an alternative branch in other words than "otherwise" breaks the condition constraint
    rule = "condition-connector" if category == "otherwise" else f"{category}-connector"
    suggestion: str | None = None
    s_end = end
    if repl is not None:
        word, _, negation = repl.partition(" ")
        if verb:
            suggestion = inflect.match_case(inflect.present(repl, person_of(tokens[0])), found)
        elif negation.strip() == "not":
            head = _clause_head(tokens)
            found_parts = _parts(head, vocab.doers) if head is not None else None
            if found_parts is not None:
                # a clause of two ("while X is not visible and Y is not reached") is negated part
                # by part, its "and" an "or": "until X is visible or Y is reached"
                parts, joint = found_parts
                skip = {t.i for t in tokens}
                bodies: list[str] = []
                last: Token | None = None
                for k, part in enumerate(parts):
                    later = {w.i for q in parts[k + 1 :] if q.head.i == part.i for w in q.subtree}
                    cc = {c.i for c in part.children if c.dep_ in ("cc", "punct") and c.i > part.i}
                    clause = clause_tokens(part, skip | later | cc)
                    body = negate(clause, part, vocab.opposites) if clause else None
                    if body is None or (len(parts) > 1 and body.startswith("not ")):
                        bodies = []
                        break
                    bodies.append(body)
                    last = clause[-1]
                if bodies and last is not None:
                    s_end = last.idx + len(last.text)
                    joined = f" {'or' if joint == 'and' else 'and'} ".join(bodies)
                    suggestion = f"{inflect.match_case(word, found)} {joined}"
        elif repl not in _SUBORDINATORS or _is_marker(tokens):
            suggestion = inflect.match_case(repl, found)
        elif category == "sequence" and tokens[-1].i + 1 < len(doc) and doc[tokens[-1].i + 1].text == ",":
            # "After, the gripper grasps the ring": "after" for "afterwards", then (it had no fix)
            suggestion = inflect.match_case("then", found)
        # else "After the transfer, ...": "once" needs a clause after it, not a noun phrase
    if category == "loop" and _concurrent(tokens, vocab):
        # "While the first arm lifts the ring, the second arm waits": not a state to wait for, but
        # two steps at once ("until the first arm does not lift the ring" was the rewrite)
        suggestion, s_end = None, end
        advice = (
            "here it joins two steps done at once, and the robot does one step at a time: write them "
            'one after the other, joined by "then"'
        )
    else:
        advice = f'write "{suggestion}"' if suggestion is not None else _advice(category, None)
    what = "the alternative of a condition" if category == "otherwise" else "a condition"
    return finding(rule, start, s_end, suggestion, found=found, advice=advice, what=what)
