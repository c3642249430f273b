"""Verb → canonical action: the profile's own synonym lists first, then WordNet 3.0 synsets.

"attains" is not in the profile's list for *reach*, but WordNet puts *attain* and *reach* in one
synset, so it maps to ``reach``. WordNet is only loaded (once, ~5 s) the first time a verb outside
the profile turns up; results are cached per lemma.
"""

from __future__ import annotations

import threading

from core import nlp
from core.profile import DomainProfile

_cache: dict[tuple[str, str], str | None] = {}
_lock = threading.Lock()
_NEAR_SENSES = 3  # WordNet senses, most frequent first, in which a canonical action name counts


def wordnet_action(lemma: str, profile: DomainProfile) -> str | None:
    """The canonical action sharing a WordNet verb synset with ``lemma`` (most frequent sense first)."""
    key = (profile.name, lemma)
    with _lock:
        if key in _cache:
            return _cache[key]
    try:
        wn = nlp.wordnet()
        synsets = wn.synsets(lemma, pos="v")
    except Exception:  # a broken WordNet install must not break the analysis
        synsets = []
    found: str | None = None
    # A canonical action name sharing any synset wins ("attain" ~ reach.v.02); a mere synonym
    # from the profile's lists counts only in the verb's most frequent sense, because rarer senses
    # drift ("receive" ~ find in receive.v.02 would make it *identify*). Canonical names are only
    # looked for in the verb's first few senses: deeper senses are too loose, and a verb with no near
    # sense stays itself ("tighten" is not *pull*).
    for syn in synsets[:_NEAR_SENSES]:
        hit = next((n.lower() for n in syn.lemma_names() if n.lower() in profile.actions), None)
        if hit is not None:
            found = hit
            break
    if found is None and synsets:
        names = [n.lower() for n in synsets[0].lemma_names()]
        found = next((profile.verb_to_action[n] for n in names if n in profile.verb_to_action), None)
    with _lock:
        _cache[key] = found
    return found


def canonical_action(lemma: str, profile: DomainProfile, use_wordnet: bool = True) -> str:
    lemma = lemma.lower()
    hit = profile.canonical_verb(lemma)
    if hit is not None:
        return hit
    if use_wordnet:
        hit = wordnet_action(lemma, profile)
        if hit is not None:
            return hit
        meant = misspelt_verb(lemma, profile.all_action_verbs)
        if meant is not None:
            return profile.canonical_verb(meant) or meant  # "identifes" (lemma "identife"): identify
    return lemma


_misspelt: dict[tuple[str, frozenset[str]], str | None] = {}


def misspelt_verb(word: str, verbs: frozenset[str]) -> str | None:
    """The verb of ``verbs`` that ``word`` is a typo of ("identife", "grapss", "extrat"), or None.

    A word WordNet knows in any part of speech is a word, never a typo. Otherwise the closest verb
    (difflib's ratio of at least 0.8, about one letter wrong, added, lost or swapped in a short
    word) is what was meant. The profile's typo list names common slips by hand; this finds the
    slips in its action verbs that no list could foresee.
    """
    import difflib

    word = word.lower()
    key = (word, verbs)
    with _lock:
        if key in _misspelt:
            return _misspelt[key]
    found: str | None = None
    if len(word) > 3 and word.isalpha() and word not in verbs:
        close = difflib.get_close_matches(word, sorted(verbs), n=1, cutoff=0.8)
        # (WordNet, slow to load, only once a verb is that close: "teach" is a word, not "reach")
        if close:
            try:
                known = bool(nlp.wordnet().synsets(word))
            except Exception:  # no WordNet: no guess
                known = True
            found = None if known else close[0]
    with _lock:
        _misspelt[key] = found
    return found


def wordnet_synonyms(lemma: str) -> frozenset[str]:
    """Every verb lemma sharing a synset with ``lemma`` (used for docking verbs)."""
    try:
        return frozenset(n.lower() for s in nlp.wordnet().synsets(lemma, pos="v") for n in s.lemma_names())
    except Exception:
        return frozenset()
