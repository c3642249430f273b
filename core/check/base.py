"""What the rule modules share: a finding inside one sentence, and the vocabulary the rules read.

Rules run on one sentence's spaCy Doc and return :class:`Finding` objects with offsets relative
to the sentence, so that they can be cached by the sentence's text and shifted to wherever the
sentence sits in the document. The vocabulary comes from the domain profile (:func:`vocab_of`).
"""

from __future__ import annotations

import functools
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

from core.check.rules import CATALOGUE


@dataclass(frozen=True)
class Finding:
    """A diagnostic inside one sentence: ``[start, end)`` are offsets into the sentence text."""

    rule: str
    start: int
    end: int
    message: str
    suggestion: str | None = None

    def __post_init__(self) -> None:
        if self.rule not in CATALOGUE:
            raise ValueError(f"unknown rule id {self.rule!r}")


def finding(rule: str, start: int, end: int, suggestion: str | None = None, **fields: Any) -> Finding:
    """A :class:`Finding` whose message is the catalogue template filled with ``fields``."""
    return Finding(rule, start, end, CATALOGUE[rule].format(**fields), suggestion)


@dataclass(frozen=True)
class Connectors:
    """One connector category of the profile: the allowed and the forbidden phrases."""

    allowed: tuple[str, ...] = ()
    forbidden: tuple[str, ...] = ()


@dataclass(frozen=True)
class CheckVocab:
    """The domain vocabulary the rules read, taken from the profile."""

    condition: Connectors
    sequence: Connectors
    loop: Connectors
    otherwise: tuple[str, ...] = ("otherwise",)
    otherwise_forbidden: tuple[str, ...] = ()  # "else", "if not": an alternative branch in other words
    # What a forbidden connector becomes: a phrase, "x not" (x, with the clause negated), or None
    # (no safe rewrite). A phrase missing here gets a rewrite derived from its category and syntax.
    rewrites: Mapping[str, str | None] = field(default_factory=dict)
    state_verbs: frozenset[str] = frozenset()
    use_verbs: frozenset[str] = frozenset()
    arm_nouns: frozenset[str] = frozenset()
    instrument_nouns: frozenset[str] = frozenset()
    surgeon_nouns: frozenset[str] = frozenset()
    not_connectors: tuple[str, ...] = ()  # prepositions that start with a connector word: "next to"
    ordinals: Mapping[str, int] = field(default_factory=dict)
    instrument_classes: Mapping[str, str] = field(default_factory=dict)  # "endoscope" -> "camera"
    typos: Mapping[str, str] = field(default_factory=dict)  # "teh" -> "the"
    # third-person forms of the profile's action verbs ("moves"): a verb the tagger took for a noun
    action_forms: frozenset[str] = frozenset()
    action_verbs: frozenset[str] = frozenset()  # their base forms: what a misspelt verb is read as
    units: frozenset[str] = frozenset()  # "cm", "degree", "second"
    inversion_markers: frozenset[str] = frozenset()  # "Should the ROI be covered, ...": an inverted "if"
    # states with a word for their negation, for the rewrite of "while it stays hidden" ("hidden" ->
    # "visible": "until it is visible")
    opposites: Mapping[str, str] = field(default_factory=dict)
    # "make sure", "ensure", "verify", "check": with a clause, a state to check, no step
    verification_verbs: frozenset[str] = frozenset()

    @functools.cached_property
    def doers(self) -> frozenset[str]:
        """The nouns of what can act: an arm, an instrument, the surgeon."""
        return self.arm_nouns | self.instrument_nouns | self.surgeon_nouns

    @property
    def aspect_verbs(self) -> frozenset[str]:
        """The verbs of "keeps pulling": the single-word forbidden loop connectors."""
        return frozenset(p for p in self.loop.forbidden if " " not in p)

    def instrument_kind(self, name: str) -> str:
        """The kind of tool ``name`` is ("endoscope" -> "camera"), itself when the profile says nothing."""
        return self.instrument_classes.get(name, name)

    def connector_phrases(self) -> list[tuple[tuple[str, ...], str]]:
        """Every forbidden phrase as (words, category), longest first."""
        out: list[tuple[tuple[str, ...], str]] = []
        for category, conn in (("condition", self.condition), ("sequence", self.sequence), ("loop", self.loop)):
            for phrase in conn.forbidden:
                out.append((tuple(phrase.split()), category))
                # longer forms the rewrite table knows ("after that" of "after") are matched first
                out.extend((tuple(k.split()), category) for k in self.rewrites if k.startswith(phrase + " "))
        out.extend((tuple(p.split()), "otherwise") for p in self.otherwise_forbidden)
        out.sort(key=lambda item: -len(item[0]))
        return out


def _words(items: Iterable[str]) -> frozenset[str]:
    return frozenset(str(i).lower() for i in items)


def vocab_of(profile: Any) -> CheckVocab:
    """Read the checker's vocabulary from a domain profile (``core.profile.DomainProfile``)."""
    connectors: Mapping[str, Any] = getattr(profile, "connectors", {}) or {}

    def category(name: str) -> Connectors:
        raw = connectors.get(name) or {}
        allowed = raw.get("allowed", ()) if isinstance(raw, Mapping) else getattr(raw, "allowed", ())
        forbidden = raw.get("forbidden", ()) if isinstance(raw, Mapping) else getattr(raw, "forbidden", ())
        return Connectors(tuple(str(a).lower() for a in allowed), tuple(str(f).lower() for f in forbidden))

    otherwise = category("otherwise").allowed or ("otherwise",)
    preps = [*(getattr(profile, "destination_preps", ()) or ()), *(getattr(profile, "location_preps", ()) or ())]
    rewrites = getattr(profile, "connector_rewrites", None) or {}
    return CheckVocab(
        condition=category("condition"),
        sequence=category("sequence"),
        loop=category("loop"),
        otherwise=otherwise,
        otherwise_forbidden=category("otherwise").forbidden,
        rewrites={str(k).lower(): (None if v is None else str(v)) for k, v in dict(rewrites).items()},
        state_verbs=_words(getattr(profile, "state_verbs", ()) or ()),
        use_verbs=_words(getattr(profile, "use_verbs", ()) or ()),
        arm_nouns=_words(getattr(profile, "arm_nouns", ()) or ()),
        instrument_nouns=_words(getattr(profile, "instrument_nouns", ()) or ()),
        surgeon_nouns=_words(getattr(profile, "person_nouns", ()) or ()),
        not_connectors=tuple(p.lower() for p in preps if " " in p),
        ordinals=dict(getattr(profile, "ordinals", {}) or {}),
        instrument_classes={
            str(k).lower(): str(v).lower() for k, v in (getattr(profile, "instrument_classes", {}) or {}).items()
        },
        typos={str(k).lower(): str(v) for k, v in (getattr(profile, "typos", {}) or {}).items()},
        action_forms=_third_person(getattr(profile, "all_action_verbs", ()) or ()),
        action_verbs=_words(getattr(profile, "all_action_verbs", ()) or ()),
        units=_words(getattr(profile, "units", ()) or ()),
        inversion_markers=_words(getattr(profile, "inversion_markers", ()) or ()),
        verification_verbs=_words(getattr(profile, "verification_verbs", ()) or ()),
        # (only opposites that a camera sees, which read as a state after "is": "visible", not the
        # predicate close_to, nor "held", which "empty" or "free" do not mean)
        opposites={
            str(k).lower(): str(v)
            for k, v in (getattr(profile, "negated_predicates", {}) or {}).items()
            if str(v) in (getattr(profile, "perceptual_predicates", ()) or ())
        },
    )


def _third_person(verbs: Iterable[str]) -> frozenset[str]:
    from core.check.inflect import present

    return frozenset(present(v, "3sg") for v in verbs if v.isalpha())
