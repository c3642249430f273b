"""Verb inflection for suggestions: the present-tense form that agrees with its subject.

A suggestion must be text an author can accept as is, so "will reach" becomes "reaches" after "the
gripper", "reach" after "the grippers" and "Reach" in an imperative. The base form comes from the
parser's lemmatiser (it knows the irregular past forms); from the base form, the present tense is
regular in English except for "be" and "have", so no inflection lexicon is needed.
"""

from __future__ import annotations

import re
from typing import Literal

Person = Literal["3sg", "plural", "imperative"]

_BE = {"3sg": "is", "plural": "are", "imperative": "be"}
_DO = {"3sg": "does", "plural": "do", "imperative": "do"}


def _regular_3sg(lemma: str) -> str:
    if re.search(r"(s|sh|ch|x|z|o)$", lemma):
        return lemma + "es"
    if re.search(r"[^aeiou]y$", lemma):
        return lemma[:-1] + "ies"
    return lemma + "s"


def lemma_of(word: str) -> str:
    """The base form of a regular past or -ing form typed without a parse ("grasped" -> "grasp")."""
    w = word.lower()
    for suffix, repl in (("ied", "y"), ("ying", "y"), ("ed", ""), ("ing", "")):
        if w.endswith(suffix) and len(w) > len(suffix) + 2:
            stem = w[: -len(suffix)] + repl
            if len(stem) > 2 and stem[-1] == stem[-2] and stem[-1] not in "lsz":
                stem = stem[:-1]  # "gripped" -> "grip"
            return stem
    return w


def present(lemma: str, person: Person) -> str:
    """The present-tense (or imperative) form of ``lemma`` for a subject of ``person``."""
    lemma = lemma.lower()
    if lemma == "be":
        return _BE[person]
    if person != "3sg":
        return lemma
    if lemma == "have":
        return "has"
    return _regular_3sg(lemma)


def be(person: Person) -> str:
    return _BE[person]


def do(person: Person) -> str:
    return _DO[person]


def match_case(replacement: str, original: str) -> str:
    """Capitalise ``replacement`` when ``original`` starts with a capital (sentence-initial words)."""
    if original[:1].isupper() and replacement:
        return replacement[0].upper() + replacement[1:]
    return replacement
