"""Everything the checker learns from one sentence alone, cached by the sentence's text.

The verb and connector rules are sentence-local, and so is the groundwork of the document-level
rules (which nouns name an agent, whether the sentence states a condition or an otherwise).
Computing that once per distinct sentence text is what makes a re-check after an edit cheap.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace

from spacy.tokens import Doc, Token

from core.check import inflect
from core.check.base import CheckVocab, Finding, finding
from core.check.connectors import connector_findings, inverted_findings, phrase_pattern
from core.check.grammar import is_verb, main_verbs, verb_findings
from core.roles import verification
from core.synonyms import misspelt_verb

# Beyond this many words a sentence gets a long-sentence warning; the rules still run on it.
LONG_SENTENCE_WORDS = 120
# Beyond this many tokens only the beginning is checked, so that a runaway sentence costs little.
MAX_CHECKED_TOKENS = 1000
_AGENT_PREPS = {"with", "via", "by", "through"}


@dataclass(frozen=True)
class Mention:
    """A noun phrase naming an arm or an instrument in an agent position (sentence offsets)."""

    start: int
    end: int
    text: str  # as written, without the determiner: "fourth arm", "scalpel"
    head: str  # head lemma: "arm", "scalpel"
    modifiers: tuple[str, ...]  # lower-case words before the head: ("fourth",), ("needle",)


@dataclass(frozen=True)
class SentenceFacts:
    findings: tuple[Finding, ...]  # tense, modal, verb-form, connectors, long-sentence
    mentions: tuple[Mention, ...]  # candidates for unknown-agent
    has_condition: bool  # an if / in case (or a forbidden condition connector) in the sentence
    otherwise: tuple[tuple[int, int], ...]  # where "otherwise" occurs
    condition_before: tuple[int, ...]  # start offsets of condition connectors
    has_main_verb: bool
    looks_procedural: bool  # a connector or an arm/instrument noun: reads as a step
    names_agent: bool  # an arm, an instrument or the surgeon is named
    words: int


def _np_span(noun: Token) -> tuple[int, int, list[Token]]:
    doc = noun.doc
    toks = [doc[i] for i in range(noun.left_edge.i, noun.i + 1) if doc[i].dep_ not in ("det", "poss", "predet")]
    # keep the contiguous run that ends at the head
    run: list[Token] = []
    for t in reversed(toks):
        if run and t.i != run[0].i - 1:
            break
        run.insert(0, t)
    first = run[0] if run else noun
    return first.idx, noun.idx + len(noun.text), run or [noun]


def _agent_nouns(doc: Doc, vocab: CheckVocab) -> list[Token]:
    nouns: list[Token] = []
    verbs = main_verbs(doc)
    for v in list(verbs):
        for c in v.children:
            if c.dep_ == "xcomp" and is_verb(c):
                verbs.append(c)
    for v in verbs:
        for c in v.children:
            if c.dep_ in ("nsubj", "nsubjpass") or c.dep_ == "dobj" and v.lemma_.lower() in vocab.use_verbs:
                nouns.append(c)
            elif c.dep_ in ("agent", "prep") and c.lower_ in _AGENT_PREPS | {"by"}:
                nouns.extend(p for p in c.children if p.dep_ == "pobj")
            elif c.dep_ == "advcl" and c.lemma_.lower() in vocab.use_verbs:  # "using the arm"
                nouns.extend(p for p in c.children if p.dep_ == "dobj")
    out: list[Token] = []
    queue = list(nouns)
    seen: set[int] = set()
    while queue:  # the subjects and their coordinated nouns ("the first and the fourth arm")
        n = queue.pop(0)
        if n.i in seen:
            continue
        seen.add(n.i)
        out.append(n)
        queue.extend(c for c in n.children if c.dep_ == "conj")
    return out


def _mentions(doc: Doc, vocab: CheckVocab) -> tuple[Mention, ...]:
    known = vocab.arm_nouns | vocab.instrument_nouns
    out: list[Mention] = []
    seen: set[int] = set()
    for noun in _agent_nouns(doc, vocab):
        lemma = noun.lemma_.lower() or noun.lower_
        if noun.i in seen or (lemma not in known and noun.lower_ not in known):
            continue
        seen.add(noun.i)
        start, end, toks = _np_span(noun)
        mods = tuple(t.lower_ for t in toks if t.i < noun.i)
        out.append(Mention(start, end, doc[toks[0].i : noun.i + 1].text, lemma, mods))
    return tuple(out)


_QUANTITY_PREPS = frozenset({"by", "for", "at", "within", "over", "to"})


def _quantity_findings(doc: Doc, vocab: CheckVocab) -> list[Finding]:
    """A number with a unit ("by 2 cm", "for 5 seconds", "30 degrees"): the template drops it."""
    out: list[Finding] = []
    for t in doc:
        if not t.like_num:
            continue
        unit = t.head if t.dep_ in ("nummod", "quantmod") and t.head.i > t.i else None
        if unit is None and t.i + 1 < len(doc):
            unit = doc[t.i + 1]
        # "2 s." ends a sentence: the tokenizer keeps the period on the unit
        if unit is None or not ({unit.lower_.rstrip("."), unit.lemma_.lower().rstrip(".")} & vocab.units):
            continue
        first = t
        if unit.dep_ == "pobj" and unit.head.lower_ in _QUANTITY_PREPS and unit.head.i < t.i:
            first = unit.head  # "by 2 cm"
        start, end = first.idx, unit.idx + len(unit.text.rstrip(".") or unit.text)
        out.append(finding("quantity", start, end, None, found=doc.text[start:end]))
    return out


def _verification_findings(doc: Doc, vocab: CheckVocab) -> list[Finding]:
    """ "Make sure (that) the ring is on the peg", "Verify that the ring is held", "Check whether the
    ring is on a peg": a main verb of checking with a clause, a state to hold and no step ("The
    camera checks the ring", with an object, is the camera's step)."""
    out: list[Finding] = []
    for v in main_verbs(doc):
        last = verification(v, vocab.verification_verbs)
        if last is None:
            continue  # "The camera checks the ring": the camera's step
        out.append(
            finding(
                "verification",
                v.idx,
                last.idx + len(last.text),
                None,
                found=doc[v.i : last.i + 1].text,
                advice='write the state as the condition of the steps it decides ("If ... is not ..., ...") or the step '
                "that brings it about",
            )
        )
    return out


def sentence_facts(doc: Doc, vocab: CheckVocab, procedural_hint: bool = False) -> SentenceFacts:
    """Run the sentence-local rules on a parsed sentence."""
    words = sum(1 for t in doc if not t.is_punct and not t.is_space)
    truncated = len(doc) > MAX_CHECKED_TOKENS
    full_length = len(doc.text.rstrip())
    if truncated:
        doc = doc[:MAX_CHECKED_TOKENS].as_doc()
    text = doc.text
    loop_allowed = phrase_pattern(list(vocab.loop.allowed))
    has_loop = bool(loop_allowed and loop_allowed.search(text))
    findings: list[Finding] = []
    findings.extend(verb_findings(doc, vocab, has_loop))
    findings.extend(connector_findings(doc, vocab))
    findings.extend(inverted_findings(doc, vocab))
    findings.extend(_quantity_findings(doc, vocab))
    findings.extend(_verification_findings(doc, vocab))
    misspelt: set[tuple[int, int]] = set()
    for t in doc:
        fix = vocab.typos.get(t.lower_)
        if fix is None and t.tag_.startswith("VB") and t.lemma_.lower() not in vocab.action_verbs:
            # "The camera identifes a ring": an action verb spelt wrong, which the analysis reads
            # as meant (``core.synonyms.misspelt_verb``)
            meant = misspelt_verb(t.lemma_.lower(), vocab.action_verbs) or misspelt_verb(t.lower_, vocab.action_verbs)
            if meant is not None:
                fix = inflect.present(meant, "3sg") if t.tag_ == "VBZ" or t.lower_.endswith("s") else meant
                # (the tagger's tense of a word it does not know is a guess: "grapss" is no past)
                misspelt.add((t.idx, t.idx + len(t.text)))
        if fix is not None:
            fix = inflect.match_case(fix, t.text)
            findings.append(finding("spelling", t.idx, t.idx + len(t.text), fix, found=t.text, fix=fix))
    if words > LONG_SENTENCE_WORDS:
        what = "split it into steps"
        if truncated:
            what += f" (only its first {MAX_CHECKED_TOKENS} tokens were checked)"
        findings.append(finding("long-sentence", 0, full_length, None, words=words, what=what))
    findings = [f for f in findings if not (f.rule == "tense" and (f.start, f.end) in misspelt)]
    findings.sort(key=lambda f: (f.start, f.end, f.rule))

    cond = phrase_pattern([*vocab.condition.allowed, *vocab.condition.forbidden])
    cond_starts = tuple(m.start() for m in cond.finditer(text)) if cond else ()
    other = phrase_pattern(list(vocab.otherwise))
    otherwise = tuple((m.start(), m.end()) for m in other.finditer(text)) if other else ()
    every = phrase_pattern(
        [
            *vocab.condition.allowed,
            *vocab.condition.forbidden,
            *vocab.sequence.allowed,
            *vocab.sequence.forbidden,
            *vocab.loop.allowed,
            *vocab.loop.forbidden,
            *vocab.otherwise,
        ]
    )
    has_connector = bool(every and every.search(text))
    mentions = _mentions(doc, vocab)
    has_main_verb = bool(main_verbs(doc)) or any(
        t.lower_ in vocab.action_forms and t.tag_ in ("NNS", "NNPS", "NN") for t in doc
    )
    names_agent = any(t.lemma_.lower() in vocab.doers for t in doc)
    return SentenceFacts(
        findings=tuple(findings),
        mentions=mentions,
        has_condition=bool(cond_starts),
        otherwise=otherwise,
        condition_before=cond_starts,
        has_main_verb=has_main_verb,
        looks_procedural=has_connector or names_agent or procedural_hint,
        names_agent=names_agent,
        words=words,
    )


def remap(facts: SentenceFacts, offsets: tuple[int, ...]) -> SentenceFacts:
    """Facts found on the parser's white-space-normalised text, moved to the text as written.

    ``offsets[i]`` is the written offset of normalised character ``i`` (one extra entry at the end).
    """
    if all(o == i for i, o in enumerate(offsets)):
        return facts
    start, end = _mappers(offsets)
    return replace(
        facts,
        findings=remap_findings(facts.findings, offsets),
        mentions=tuple(replace(m, start=start(m.start), end=end(m.end)) for m in facts.mentions),
        otherwise=tuple((start(a), end(b)) for a, b in facts.otherwise),
        condition_before=tuple(start(a) for a in facts.condition_before),
    )


def remap_findings(findings: Iterable[Finding], offsets: tuple[int, ...]) -> tuple[Finding, ...]:
    """``findings`` on the normalised text, moved to the text as written (as :func:`remap`)."""
    start, end = _mappers(offsets)
    return tuple(replace(f, start=start(f.start), end=end(f.end)) for f in findings)


def _mappers(offsets: tuple[int, ...]) -> tuple[Callable[[int], int], Callable[[int], int]]:
    last = len(offsets) - 1

    def start(i: int) -> int:
        return offsets[min(max(i, 0), last)]

    def end(i: int) -> int:
        return offsets[min(i - 1, last)] + 1 if i > 0 else offsets[0]

    return start, end
