"""Condition clauses become atoms with arguments: "the ring is close to the first arm" → ``close_to(ring, first_arm)``.

A clause is split into sub-clauses at ``and`` / ``or`` / commas that separate two predicates
(joined with ∧, or ∨ as soon as one ``or`` is among them), and each sub-clause becomes one atom,
negated when it holds a negation. The atom conventions (CONTRACTS.md): ``X is close to Y`` →
``close_to(X, Y)``, ``X is on Y`` → ``on(X, Y)``, ``X is visible`` → ``visible(X)``, ``X is
reached`` → ``reached(X)``, ``X is held (by Y)`` → ``held(X[, Y])``. Work is done on the token
sequence of the clause rather than on its dependency tree, because the small parser often splits
a long until-clause into unrelated fragments.

Arguments are placeholders ``#k`` pointing at :class:`~core.roles.NounRef` k: arm aliases and
pronouns can only be resolved at document level (setup, co-reference), see
:func:`core.ltl.substitute`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

from core import ltl
from core.profile import DomainProfile
from core.roles import NounRef, elided_arm, noun_ref

# "the ring lies/sits/rests on a peg", "lies close to the first arm": verbs of posture read as "is"
_PLACED_AT_FIRST = frozenset({"start", "begin"})
_COPULA = frozenset({"be", "become", "get", "remain", "stay", "seem", "appear", "lie", "sit", "rest", "stand"})


def _side_named(tok: Any, profile: DomainProfile) -> str | None:
    """The side where an arm stands that ``tok`` names: "left" of "if the point is on the left"
    ("the left" alone) and of "on the left side"; None for anything else."""
    if tok.dep_ != "pobj":
        return None
    if tok.lower_ in profile.side_words and all(c.dep_ == "det" for c in tok.children):
        return str(tok.lower_)
    sides = [c for c in tok.children if c.dep_ == "amod" and c.lower_ in profile.side_words]
    if (
        tok.lemma_.lower() in _SIDE_NOUNS
        and len(sides) == 1
        # "on the left half of the board": of the scene, not of an arm ("the left side of PSM1" is none)
        and all(c.dep_ in ("det", "amod") or (c.dep_ == "prep" and c.lower_ == "of") for c in tok.children)
    ):
        return str(sides[0].lower_)
    return None


# "on the left side", "the right half of the board", "the far part": where on the scene a thing is
_SIDE_NOUNS = frozenset({"side", "half", "part"})

_PLACES = frozenset({"point", "peg", "site", "spot", "location", "position"})  # where an arm goes


@dataclass(frozen=True)
class LocalCondition:
    formula: ltl.Formula  # atoms' arguments are "#k" placeholders into refs
    refs: tuple[NounRef, ...]
    marker: str
    start: int  # char offsets of the whole clause in the sentence
    end: int
    # "if that fails" ("works"): how the step before turned out, read as "so", not a state restated
    outcome: bool = False


def _has_predicate(toks: list[Any]) -> bool:
    return any(t.pos_ in ("VERB", "AUX") for t in toks)


_JOINERS = ("and", "or", "nor", ",")
# "Still nothing?", "If no luck, ...", "No change?": the step before did not help
_NO_CHANGE_HEADS = frozenset({"nothing", "luck", "success", "change", "progress", "improvement"})
_NO_CHANGE = _NO_CHANGE_HEADS | {"no", "still", "yet", "again", "then"}
# a measure past a limit: "until the force exceeds 2 N (the limit)" is its limit reached
_PASSING_VERBS = frozenset({"exceed", "surpass", "pass", "hit", "top", "overshoot", "cross"})
_FILLERS = frozenset({"not", "n't", "neither", "nor", "still", "also", "yet", "already"})


def _elided(cur: list[Any], rest: list[Any]) -> tuple[list[Any], Any | None] | None:
    """The subject and copula that ``rest`` shares with ``cur``, when ``rest`` leaves them out.

    "the ring is close to the first arm and not on a peg": "not on a peg" has no verb of its own,
    and means "the ring is not on a peg"; so does "... and not grasped". Returns the shared tokens
    and, when ``rest`` is a further place of a negated predicate ("not on a peg or on the board"),
    the negation that covers it too; a ``rest`` with a negation of its own, or another predicate
    ("not visible and grasped": ambiguous), keeps to its own. None when ``rest`` is no such
    predicate ("close to the first arm and the second arm": an object, joined).
    """
    cop = next((t for t in cur if t.lemma_.lower() in _COPULA and t.pos_ in ("AUX", "VERB")), None)
    first = next((t for t in rest if t.lower_ not in _FILLERS and not t.is_punct), None)
    if cop is None or first is None:
        return None
    if not (first.tag_ == "VBN" or (first.pos_ in ("ADJ", "ADV", "ADP") and not _has_predicate(rest))):
        return None
    shared = [t for t in cur if t.i <= cop.i]  # "... and not grasped", "... and not on a peg"
    neg = None
    if first.pos_ == "ADP":
        # "close to the first arm or to the second arm": the adjective is shared too
        same = next((t for t in cur if t.i > cop.i and t.lower_ == first.lower_), None)
        if same is not None:
            shared = [t for t in cur if t.i < same.i and t.dep_ != "neg" and t.lower_ not in _FILLERS]
        if not any(t.dep_ == "neg" or t.lower_ in _FILLERS for t in rest):
            neg = next((t for t in cur if t.i > cop.i and t.dep_ == "neg"), None)
    return shared, neg


def _subject_of_later(rest: list[Any], toks: list[Any]) -> bool:
    """ "..., or the height or the force reaches its limit": ``rest`` ("the height") is a subject of
    a verb further on, not an object joined to the chunk before ("visible(roi, height)")."""
    later = {t.i for t in toks if rest and t.i > rest[-1].i}
    return any(w.dep_ in ("nsubj", "nsubjpass") and w.head.i in later for w in rest)


def _split(toks: list[Any]) -> tuple[list[list[Any]], str]:
    """Split at connectives that separate predicates; return chunks and "and"/"or".

    A chunk that leaves out its subject and copula ("... and not on a peg") gets those of the
    chunk before; one after "nor" keeps the "nor", which negates it ("neither A nor B": ¬A ∧ ¬B).
    """
    chunks: list[list[Any]] = []
    cur: list[Any] = []
    op = "and"
    i = 0
    while i < len(toks):
        t = toks[i]
        if t.lower_ in _JOINERS and _has_predicate(cur):
            rest: list[Any] = []
            for w in toks[i + 1 :]:
                if w.lower_ in _JOINERS:
                    break
                rest.append(w)
            elided = _elided(cur, rest)
            if elided is None and (_has_predicate(rest) or _subject_of_later(rest, toks)):
                elided = ([], None)
            if elided is not None:
                # "not on a peg or on the board", "not close to A or to B": the negation of the
                # shared predicate covers both places, ¬(A ∨ B) = ¬A ∧ ¬B
                shared, neg = elided
                chunks.append(cur)
                cur = [*shared, t] if t.lower_ == "nor" else list(shared)
                if neg is not None:
                    cur.append(neg)
                if (t.lower_ == "or") != (neg is not None and t.lower_ in ("and", "or")):
                    op = "or"
                i += 1
                continue
        cur.append(t)
        i += 1
    if cur:
        chunks.append(cur)
    # "A, B or C": an "or" between later chunks decides, even when the first split was a comma.
    return [c for c in chunks if any(not w.is_punct for w in c)], op


_TRIES = frozenset({"attempt", "try", "step", "action", "movement", "motion"})

# "partly visible", "barely visible": a state only part of the way there
_PART_WAY = frozenset({"partly", "partially", "half", "barely", "hardly", "scarcely"})


class _Builder:
    def __init__(self, doc: Any, profile: DomainProfile, offsets: list[int], sentence: str) -> None:
        self.doc, self.profile, self.offsets, self.sentence = doc, profile, offsets, sentence
        self.refs: list[NounRef] = []
        # a clause read as "until not" ("while the second arm grasps it"): its event is going on
        self.ongoing = False
        # the arm or instrument subject of the sub-clause before, which a sub-clause with no subject
        # of its own shares ("if PSM1 holds the ring and cannot reach the target peg")
        self.last_agent_arg: str | None = None
        self.outcome = False  # the clause says how the step before turned out ("if that fails")

    def _one_of_kind(self, tok: Any) -> Any | None:
        """ "pulls it off the peg if it is on *one*": a "one" after a preposition is one of the things
        the sentence has just put a place to (the peg), or None."""
        if tok.lower_ != "one" or tok.dep_ != "pobj" or any(c.dep_ == "prep" for c in tok.children):
            return None  # (not "one of the pegs", which names them)
        before = [t for t in self.doc[: tok.i] if t.pos_ == "NOUN" and t.dep_ == "pobj"]
        return before[-1] if before else None

    def ref(self, tok: Any) -> str:
        tok = self._one_of_kind(tok) or tok
        r = noun_ref(self.doc, tok, self.profile, self.offsets, self.sentence)
        side = _side_named(tok, self.profile)
        if side is not None:
            r = replace(r, is_arm=True, sides=(side,))  # "on the left (side)": the left arm's side
        for k, old in enumerate(self.refs):
            if old.token == r.token:
                return f"#{k}"
        self.refs.append(r)
        return f"#{len(self.refs) - 1}"

    def joined(self, f: ltl.Formula) -> ltl.Formula:
        """One atom per noun of a joined argument: "close to the first arm and the second arm" is
        ``close_to(ring, first_arm) ∧ close_to(ring, second_arm)``, "the kidney or the ROI is visible"
        a ∨. Joined subjects keep their joiner under a negation ("the kidney and the ROI are not
        visible": ¬ ∧ ¬; "neither the kidney nor the ROI": ¬ ∧ ¬), while a negation covers joined
        objects ("not close to the first arm or the second arm": ¬ ∧ ¬, as "not on a peg or on the
        board" in :func:`_split`)."""
        negated = isinstance(f, ltl.Not)
        a = f.operand if isinstance(f, ltl.Not) else f
        if not isinstance(a, ltl.Atom):
            return f
        used = {r.token for r in self.refs}
        for k, arg in enumerate(a.args):
            if not (isinstance(arg, str) and arg.startswith("#")):
                continue
            ref = self.refs[int(arg[1:])]
            more = [c for c in ref.conjuncts if c.token not in used]
            tok = self.doc[ref.token]
            if not more and k == 0 and tok.dep_ in ("nsubj", "nsubjpass"):
                # "until the maximum force or the maximum height is reached": the parser made both subjects
                sib = [
                    t
                    for t in tok.head.children
                    if t.dep_ == tok.dep_ and t.i > tok.i + 1 and t.i not in used  # ("the target peg": one)
                ]
                more = [noun_ref(self.doc, t, self.profile, self.offsets, self.sentence) for t in sib]
            ref, more = self._shared_words(ref, more)
            arms = list(dict.fromkeys(ref.ordinals)) if ref.is_arm and not ref.other else []
            if more:
                ref = self.refs[int(arg[1:])] = replace(ref, conjuncts=())
            elif len(arms) > 1:
                # "the first and second arms are open": one NounRef with two ordinals
                ref = self.refs[int(arg[1:])] = replace(ref, ordinals=(arms[0],), norm=self.profile.arm_id(arms[0]))
                more = [replace(ref, ordinals=(o,), norm=self.profile.arm_id(o)) for o in arms[1:]]
            else:
                continue
            words = {c.lower_ for t in (ref.token, *(c.token for c in more)) for c in self.doc[t].children}
            names = [arg]
            for r in more:  # all registered first, so that none is joined again below
                self.refs.append(r)
                names.append(f"#{len(self.refs) - 1}")
            parts = []
            for name in names:
                part: ltl.Formula = ltl.Atom(a.name, (*a.args[:k], name, *a.args[k + 1 :]))
                parts.append(self.joined(ltl.Not(part) if negated else part))
            if negated and k > 0:
                # the negation covers a joined object: ¬(A ∨ B) = ¬A ∧ ¬B, ¬(A ∧ B) = ¬A ∨ ¬B
                either = not ref.alternative
            else:
                either = ref.alternative and not (negated and "nor" in words)
            return ltl.Or(tuple(parts)) if either else ltl.And(tuple(parts))
        return f

    def _shared_words(self, ref: NounRef, more: list[NounRef]) -> tuple[NounRef, list[NounRef]]:
        """Joined nouns that share a word the text writes once, when the phrase with it is one the
        profile names: "the maximum height or force" (the maximum force), "the height or force
        limit", "the height or the force limit" (the height limit: it had been ``max_force`` alone,
        or ``reached(height)``)."""
        phrases = self.profile.noun_phrases

        def named(words: str) -> str | None:
            return phrases.get(words.lower())

        tok = self.doc[ref.token]
        used = {r.token for r in self.refs}
        if not more:
            # "the height or force limit": the modifiers are joined, under the one head noun
            mod = next((c for c in tok.lefts if c.dep_ in ("nmod", "compound") and c.conjuncts), None)
            if mod is None or any(m.i in used for m in mod.conjuncts):
                return ref, more  # (or already joined)
            found = [named(f"{m.lemma_} {tok.lemma_}") for m in (mod, *mod.conjuncts)]
            norms = [n for n in found if n is not None]
            if len(norms) < len(found):
                return ref, more
            shared = [replace(ref, norm=n, token=m.i, conjuncts=()) for m, n in zip(mod.conjuncts, norms[1:])]
            return replace(ref, norm=norms[0], conjuncts=()), shared
        out = []
        mods = [c.lemma_ for c in tok.lefts if c.dep_ in ("amod", "compound")]
        for r in more:
            other = self.doc[r.token]
            n = named(" ".join([*mods, other.lemma_])) if mods and r.norm == other.lemma_.lower() else None
            out.append(r if n is None else replace(r, norm=n))  # "the maximum height or force"
        first = self.doc[out[0].token] if out else None
        if ref.norm == tok.lemma_.lower() and first is not None and first.i > tok.i:
            # "the height or the force limit": the last noun's head word ends the first phrase too
            n = named(f"{tok.lemma_} {first.lemma_}")
            if n is not None:
                ref = replace(ref, norm=n)
        return ref, out

    def _noun(self, t: Any) -> bool:
        """Heads a noun phrase: a noun, or an ordinal standing for an arm ("the first and the second arm")."""
        if self._one_of_kind(t) is not None:
            return True
        return (t.pos_ in ("NOUN", "PROPN", "PRON") or elided_arm(t, self.profile) is not None) and t.dep_ not in (
            "compound",
            "poss",
            "nmod",
        )

    def _nouns(self, toks: list[Any]) -> list[Any]:
        return [t for t in toks if self._noun(t)]

    def _subject(self, toks: list[Any], pred_i: int) -> Any | None:
        for t in toks:
            if t.dep_ in ("nsubj", "nsubjpass", "expl") and t.i < pred_i and self._noun(t):
                after = t.doc[t.i + 1] if t.i + 1 < pred_i else None
                if (
                    after is not None
                    and self._noun(after)
                    and (
                        (after.dep_ == t.dep_ and after.head.i == t.head.i)
                        or (after.dep_ == "appos" and after.head.i == t.i)
                    )
                ):
                    return after  # "the target peg lies ...": the parser made "peg" a second subject or an apposition
                return t
        before = [t for t in self._nouns(toks) if t.i < pred_i and t.dep_ not in ("pobj",)]
        if before:
            return before[-1]
        for t in toks:
            # "if the needle slips": the parser made the subject a compound of the verb
            if t.head.i == pred_i and t.i < pred_i and t.dep_ in ("compound", "amod") and t.pos_ in ("NOUN", "PROPN"):
                return t
        before = [t for t in self._nouns(toks) if t.i < pred_i]
        return before[-1] if before else None

    def _object_after(self, toks: list[Any], after: int) -> tuple[str | None, Any | None]:
        """The first preposition after ``after`` and the noun it governs."""
        prep = None
        for t in toks:
            if t.i <= after:
                continue
            if t.pos_ == "ADP" and prep is None:
                prep = t.lower_
            if self._noun(t):
                return prep, t
        return prep, None

    def _at_limit(self, first: Any, args: Sequence[ltl.Term]) -> str | None:
        """The limit of "is at its maximum (the limit)" ("max_force" of the force) or of "is at the
        maximum height" ("max_height"), or None."""
        if first is None or first.lower_ != "at":
            return None
        obj = next((c for c in first.children if c.dep_ == "pobj"), None)
        if obj is None:
            return None
        norm = noun_ref(self.doc, obj, self.profile, self.offsets, self.sentence).norm
        if norm.startswith(("max_", "min_")):
            return norm
        if obj.lemma_.lower() in ("maximum", "max", "limit", "top", "peak", "threshold") and args:
            return "max_" + self.refs[int(str(args[0])[1:])].norm
        return None

    def _reach(self, prep: Any) -> tuple[str, Any, bool] | None:
        """(predicate, arm, outside) of "within reach of X", "in the workspace of X", "out of reach
        of X" opened by ``prep``; (predicate, None, outside) of "in view", "out of sight" and "out of
        reach" (no arm named); or None."""
        p = self.profile
        obj = next((c for c in prep.children if c.dep_ == "pobj"), None)
        if obj is None and prep.lower_ == "out":  # "out of reach of": "of" carries the noun
            of = next((c for c in prep.children if c.dep_ == "prep" and c.lower_ == "of"), None)
            obj = next((c for c in of.children if c.dep_ == "pobj"), None) if of is not None else None
        if obj is not None and obj.lemma_.lower() == "field":  # "in the field of view"
            of = next((c for c in obj.children if c.dep_ == "prep" and c.lower_ == "of"), None)
            seen = next((c for c in of.children if c.dep_ == "pobj"), None) if of is not None else None
            obj = seen if seen is not None and seen.lemma_.lower() in p.view_nouns else obj
        if obj is not None and obj.lemma_.lower() in p.view_nouns:
            return p.view_nouns[obj.lemma_.lower()], None, prep.lower_ in p.outside_preps
        if obj is not None and obj.lemma_.lower() in _SIDE_NOUNS and prep.lower_ in ("on", "at", "in"):
            # "if the goal peg is on the far side": out of reach of the arm; "on the near side":
            # within it (it had been on(peg, side)); "on the other (opposite) side" too: the side
            # other than the arm's of the step ("... on the other side, the arm hands the ring over")
            near = {a.lower_ for a in obj.lefts if a.dep_ == "amod"}
            if near & p.far_side_words:
                return "close_to", None, True
            if near & p.near_side_words:
                return "close_to", None, False
            # "if the point lies on its side" (the arm of the step), "on the side of PSM1", "on
            # PSM1's side": within that arm's reach (it had been on(point, side))
            owner = next((c for c in obj.children if c.dep_ == "poss"), None)
            of = next((c for c in obj.children if c.dep_ == "prep" and c.lower_ == "of"), None)
            if owner is None and of is not None:
                owner = next((c for c in of.children if c.dep_ == "pobj"), None)
            subject = next((c for c in prep.head.children if c.dep_ in ("nsubj", "nsubjpass")), None)
            if (
                owner is not None
                and owner.lower_ in ("its", "their")
                # a place, which lies on no side of its own ("the ring is on its side" is how it lies)
                and subject is not None
                and subject.lemma_.lower() in _PLACES
            ):
                return "close_to", None, False
            if owner is not None and owner.pos_ in ("NOUN", "PROPN") and not near:
                return "close_to", owner, False
        if obj is not None and _side_named(obj, p) is not None and prep.lower_ in ("on", "to", "at"):
            # "if the point is on the left (to the right, on the left side)": within reach of the
            # arm the setup names by that side (it had been on(point), on(ring, side))
            return "close_to", obj, False
        if obj is None or obj.lemma_.lower() not in p.reach_nouns:
            return None
        of = next((c for c in obj.children if c.dep_ == "prep" and c.lower_ == "of"), None)
        arm = next((c for c in of.children if c.dep_ == "pobj"), None) if of is not None else None
        if arm is None:  # "in the first arm's workspace"
            arm = next((c for c in obj.children if c.dep_ == "poss" and c.pos_ in ("NOUN", "PROPN")), None)
        # no arm ("if the target peg is out of reach"): the arm of the action, filled in by the pipeline
        return p.reach_nouns[obj.lemma_.lower()], arm, prep.lower_ in p.outside_preps

    def atom(self, toks: list[Any]) -> ltl.Formula:
        p = self.profile
        negated = any(t.lower_ in p.negations or t.dep_ == "neg" for t in toks)
        # "if the ROI is still not visible after that (after the lift)": a phrase of time, a sequence
        # connector's, says when the state is looked at, not what it is of
        timed = {
            w.i
            for t in toks
            if t.dep_ == "prep" and t.lower_ in p.connector_words("sequence", "forbidden")
            for w in t.subtree
        }
        toks = [
            t
            for t in toks
            if not t.is_punct
            and t.i not in timed
            and t.lower_ not in ("still", "yet", "already", "also", "longer", "fully")
        ]
        done = self._step_done(toks)
        if done is not None:
            return ltl.Not(done) if negated else done
        # "becomes/remains visible": a copular verb, not an event
        cops = [
            t
            for t in toks
            if (
                t.lemma_.lower() in _COPULA
                # "if the ring starts (begins) on a peg": where it is, on(ring, peg); not "if the lift starts"
                or t.lemma_.lower() in _PLACED_AT_FIRST
                and any(c.dep_ == "prep" and c.lower_ in self.profile.location_predicates for c in t.children)
            )
            # "stays/NNS covered": the tagger's noun, with the state as its complement
            and (t.pos_ in ("AUX", "VERB") or any(c.dep_ == "acomp" for c in t.children))
        ]
        verbs = [t for t in toks if t.pos_ == "VERB" and t not in cops]
        # "outside the workspace of the holding arm (the arm holding the ring)": a verb that modifies
        # a noun after the predicate is not the clause's predicate, when it has another (on the
        # subject, "the arm holding the ring is close to the peg", it stays what it was)
        modifiers = [
            t
            for t in verbs
            if t.dep_ in ("amod", "acl", "relcl") and t.head.pos_ in ("NOUN", "PROPN") and t.head in toks
        ]
        if modifiers and (cops or len(modifiers) < len(verbs)):
            verbs = [t for t in verbs if t not in modifiers]
        if verbs and cops and cops[0].pos_ == "VERB" and not any(v.tag_ == "VBN" for v in verbs):
            verbs = []
        f: ltl.Formula | None = None
        if verbs:
            v = verbs[0]
            subj = self._subject(toks, v.i)
            # "is hidden", and "remains/stays hidden" (the parser's verb, not an auxiliary)
            aux_be = any(t.i < v.i and t.lemma_.lower() in ("be", "get") for t in toks if t.pos_ == "AUX") or any(
                c.i < v.i for c in cops
            )
            if v.tag_ == "VBN" and (aux_be or not any(t.dep_ == "nsubj" for t in toks)):
                word = v.lower_
                name = p.condition_predicates.get(word, p.condition_predicates.get(v.lemma_.lower(), word))
                if word in p.negated_predicates:  # "is hidden" -> ¬visible
                    name, negated = p.negated_predicates[word], not negated
                args = [self.ref(subj)] if subj is not None else []
                if (
                    v.lemma_.lower() in _PASSING_VERBS
                    and args
                    and self.refs[int(args[0][1:])].norm.startswith(("max_", "min_"))
                ):
                    # "until the force limit is exceeded (passed, hit)": the limit is reached, as the
                    # active "exceeds the limit" (it had been exceeded(max_force))
                    name = "reached"
                prep, obj = self._object_after(toks, v.i)
                if name in p.location_predicates.values() and (obj is None or prep not in p.location_predicates):
                    name = word  # "placed" without a place stays "placed"
                able = self._ability(toks, v)
                # "can be reached by (with) the first arm": the arm, its agent
                agent_prep = prep == "by" or (prep == "with" and able is not None and name == "reached")
                if (
                    obj is not None
                    and prep in p.location_predicates
                    and name in p.location_predicates.values()
                    or obj is not None
                    and agent_prep
                ):
                    args.append(self.ref(obj))
                f = ltl.Atom(name, tuple(args))
                if name == "reached" and able is not None and len(args) == 2 and agent_prep and self._armlike(args[1]):
                    # "if the ring can(not) be reached by the first arm": closeness, not a reach done
                    f, negated = ltl.Atom("close_to", tuple(args)), negated != able
            else:
                lemma = v.lemma_.lower()
                name = p.canonical_verb(lemma) or lemma
                args = [self.ref(subj)] if subj is not None else []
                obj = next((t for t in toks if t.dep_ in ("dobj", "attr") and t.head.i == v.i), None)
                if (
                    lemma in _PASSING_VERBS
                    and obj is not None
                    and (self._quantity(obj) or obj.lemma_.lower() == "limit")
                ):
                    # "until the force exceeds 2 N (the limit)": its limit is reached, as "until the
                    # force reaches its maximum" (it had been exceed(force, n))
                    name = "reach"
                if (
                    lemma in p.outcome_verbs
                    and subj is not None
                    and obj is None
                    and subj.pos_ == "NOUN"
                    and (p.canonical_verb(subj.lemma_.lower()) is not None or subj.lemma_.lower() in _TRIES)
                ):
                    # "if the grasp (the attempt) fails": how a step turned out, which no planner
                    # sees (it assumes each step works): a condition of no thing, its verb as
                    # written, which the checker names (``vague-condition``). It had been
                    # fail(grasp), and "it" after it the grasp
                    outcome = ltl.Atom(v.lower_)
                    return ltl.Not(outcome) if negated else outcome
                if lemma in p.outcome_verbs and subj is not None and subj.lower_ in ("that", "this") and obj is None:
                    # "if (even) that fails", "if this does not work (help)": the step before did
                    # not change what the condition before is about, so it still holds (it had been
                    # fail(that)); "if that works" is its negation. The pipeline fills it in as for "if so"
                    failed = (p.outcome_verbs[lemma] == "fail") != negated
                    self.outcome = True
                    return ltl.Atom("so") if failed else ltl.Not(ltl.Atom("so"))
                if obj is None:
                    _prep, obj = self._object_after(toks, v.i)
                if obj is None and p.canonical_verb(lemma) is None and lemma in p.condition_predicates:
                    name = p.condition_predicates[lemma]  # "if the region of interest does not show": visible
                if obj is not None:
                    args.append(self.ref(obj))
                if subj is not None and self._armlike(args[0]):
                    self.last_agent_arg = args[0]
                holder = self.refs[int(args[0][1:])] if len(args) == 2 and self._armlike(args[0]) else None
                possession = (name == "grasp" and (lemma in ("hold", "have") or not self.ongoing)) or (
                    lemma == "have" and obj is not None and not any(t.pos_ == "ADP" and t.i > obj.i for t in toks)
                )
                if possession and holder is not None and not self.refs[int(args[1][1:])].agentive:
                    # "if the first arm holds (has, grasps, is holding) the ring": the state it is
                    # in, held(ring, first_arm), as "if the ring is held by the first arm" says; an
                    # arm that is any one ("a gripper", "no arm") is held(ring): someone holds it.
                    # Not a grasp going on ("while the second arm grasps it"): the state it ends in
                    # holds only once the while is over
                    some = subj is not None and any(
                        c.dep_ == "det" and c.lower_ in ("a", "an", "any", "no", "some") for c in subj.children
                    )
                    name, args = "held", ([args[1]] if some else [args[1], args[0]])
                seen = (
                    next((self._reach(t) for t in toks if t.pos_ == "ADP" and t.i > obj.i), None)
                    if lemma in ("have", "keep") and obj is not None
                    else None
                )
                if seen is not None and seen[1] is None and seen[0] in p.view_nouns.values():
                    # "if the camera has (keeps) the ring in view", "out of sight": visible(ring)
                    name, args, negated = seen[0], args[-1:], negated != seen[2]
                into_view = next(
                    (
                        p.view_nouns[g.lemma_.lower()]
                        for c in v.children
                        if c.dep_ == "prep" and c.lower_ == "into"
                        for g in c.children
                        if g.dep_ == "pobj" and g.lemma_.lower() in p.view_nouns
                    ),
                    None,
                )
                if lemma in ("come", "get", "move", "swing") and into_view is not None and subj is not None:
                    # "until the ROI comes into view (sight)": visible(roi); it had been move(roi, view)
                    name, args = into_view, args[:1]
                if lemma in p.sight_verbs and obj is not None:
                    # "if the camera sees the region of interest": a state of what is seen, not the
                    # camera's identify (which "if the camera identifies it" stays)
                    name, args = "visible", args[-1:]
                able = self._ability(toks, v)
                if subj is None and self.last_agent_arg is not None and able is not None and len(args) == 1:
                    args = [self.last_agent_arg, *args]  # "... and cannot reach the target peg"
                if (
                    name == "reach"
                    and obj is not None
                    and able is not None
                    and len(args) == 2
                    and self._armlike(args[0])
                ):
                    # "if the first arm can(not) reach the ring", "is (un)able to reach it": whether
                    # the ring is within the arm's reach, close_to(ring, first_arm) as the planners
                    # define it; not whether some arm has reached it (reached(ring))
                    f, negated = ltl.Atom("close_to", (args[1], args[0])), negated != able
                elif name == "reach" and obj is not None:
                    # "until it reaches the maximum height" = "until the maximum height is reached"
                    args = [args[-1]]
                    name = "reached"
                    limit = p.threshold_adjectives.get(
                        obj.lower_, "max" if obj.lemma_.lower() == "limit" or self._quantity(obj) else None
                    )
                    measured = self.refs[int(self.ref(subj)[1:])] if subj is not None else None
                    if limit is not None and measured is not None and not (measured.pronoun or measured.agentive):
                        # "until the force reaches its maximum (the limit)": the force's maximum
                        args = [f"{limit}_{measured.norm}"]
                        # "until the height or the force reaches its limit": each one's (the parser
                        # may make both subjects of the verb)
                        assert subj is not None
                        more = [
                            *(c.norm for c in measured.conjuncts),
                            *(
                                noun_ref(self.doc, t, p, self.offsets, self.sentence).norm
                                for t in v.children
                                if t.dep_ == subj.dep_ and t.i > subj.i and t.i not in {r.token for r in self.refs}
                            ),
                        ]
                        if more:
                            parts = tuple(ltl.Atom(name, (f"{limit}_{n}",)) for n in (measured.norm, *more))
                            either = measured.alternative or any(c.lower_ == "or" for c in subj.children)
                            f = ltl.Or(parts) if either else ltl.And(parts)
                if f is None:
                    f = ltl.Atom(name, tuple(args))
        elif cops:
            c = cops[0]
            going = next((x for x in cops[1:] if x.tag_ == "VBG" and x.i > c.i), None)
            if (
                c.lemma_ == "be"
                and going is not None
                and all(self.doc[k].pos_ == "ADV" for k in range(c.i + 1, going.i))
            ):
                c = going  # "is sitting (lying, resting) on a peg": sits on it, is on it
            subj = self._subject(toks, c.i)
            pivot = c.i  # what follows it says what holds of the subject
            existential = subj is not None and subj.dep_ == "expl"
            if existential:
                # "if there is a ring on the peg" = "if a ring is on the peg": on(ring, peg), not be(there, ring)
                real = next((t for t in toks if t.i > c.i and t.dep_ in ("attr", "nsubj") and self._noun(t)), None)
                if real is not None and negated and real.lower_ in _NO_CHANGE_HEADS:
                    self.outcome = True  # "if there is no change (no progress)": as "Still nothing?"
                    return ltl.Atom("so")
                if real is not None:
                    subj, pivot = real, real.i
                    # "there are rings that are not on their pegs": what holds of them is said by
                    # the relative clause (it had been be(ring, that))
                    rel = next(
                        (
                            r
                            for r in real.children
                            if r.dep_ == "relcl"
                            and r.lemma_ == "be"
                            and any(w.dep_ == "nsubj" and w.tag_ == "WDT" for w in r.children)
                        ),
                        None,
                    )
                    if rel is not None and rel in toks:
                        pivot = rel.i
                        # "until there is no ring that is not on its peg": the two negations cancel
                        # (every ring is on its peg; it had been ¬on(ring, peg))
                        count = sum(1 for t in toks if t.lower_ in p.negations or t.dep_ == "neg")
                        negated = count % 2 == 1
            args = [self.ref(subj)] if subj is not None else []
            after = [t for t in toks if t.i > pivot and t.dep_ != "neg" and t.lower_ not in p.negations]
            first = after[0] if after else None
            reach = self._reach(first) if first is not None and first.pos_ == "ADP" else None
            if reach is not None:
                # "is within reach of the first arm" -> close_to(ring, first_arm); "out of reach" -> ¬
                name, arm, outside = reach
                f = ltl.Atom(name, (*args, self.ref(arm)) if arm is not None else tuple(args))
                negated = negated != outside
            elif (limit := self._at_limit(first, args)) is not None:
                # "the force is at its maximum", "the tissue is at the maximum height": the limit is
                # reached (it had been at(force, maximum), a place)
                f = ltl.Atom("reached", (limit,))
            elif first is not None and first.pos_ == "ADP" and first.lower_ in p.location_predicates:
                # "X is on a grey peg or on the board": one atom per place, joined as written
                places: list[ltl.Formula] = []
                joiner = "or"
                for k, t in enumerate(after):
                    if t.lower_ in ("or", "and"):
                        joiner = t.lower_
                    if t.pos_ == "ADP" and t.lower_ in p.location_predicates:
                        obj = next(
                            (
                                w
                                for w in after[k + 1 :]
                                if (w.pos_ in ("NOUN", "PROPN", "PRON") and w.dep_ not in ("compound", "poss"))
                                or self._one_of_kind(w) is not None
                            ),
                            None,
                        )
                        if (
                            args
                            and obj is not None
                            and p.location_predicates[t.lower_] == "on"
                            and self._own_place(obj)
                        ):
                            # "if the ring is not on its target peg": placed(ring), where it is to
                            # end (it had been ¬on(ring, peg), on no peg at all)
                            places.append(ltl.Atom("placed", tuple(args)))
                            continue
                        place_args = [*args, self.ref(obj)] if obj is not None else list(args)
                        places.append(ltl.Atom(p.location_predicates[t.lower_], tuple(place_args)))
                if len(places) == 1:
                    f = places[0]
                else:
                    f = ltl.Or(tuple(places)) if joiner == "or" else ltl.And(tuple(places))
            else:
                adj = next(
                    (
                        t
                        for t in after
                        if (
                            t.pos_ in ("ADJ", "VERB")
                            and not (t.dep_ == "amod" and t.head.pos_ in ("NOUN", "PROPN") and t.head.i > t.i)
                        )
                        or (
                            t.pos_ == "ADV" and (t.lower_ in p.condition_predicates or t.lower_ in p.negated_predicates)
                        )
                        or (
                            # "the thread is slack": a bare predicate noun the tagger took for a noun
                            t.dep_ == "attr"
                            and t.pos_ == "NOUN"
                            and not any(c.dep_ in ("det", "poss", "nummod", "compound", "amod") for c in t.children)
                        )
                    ),
                    None,
                )
                too = adj is not None and any(c.lower_ == "too" for c in adj.children)
                if adj is not None and subj is not None and too and adj.lower_ in p.excess_adjectives:
                    # "the force gets too high" -> reached(max_force): past its limit
                    f = ltl.Atom("reached", (f"{p.excess_adjectives[adj.lower_]}_{self.refs[int(args[0][1:])].norm}",))
                elif adj is not None and adj.lower_ in p.threshold_adjectives and subj is not None:
                    # "the force is maximal" -> reached(max_force)
                    limit = p.threshold_adjectives[adj.lower_] + "_" + self.refs[int(args[0][1:])].norm
                    f = ltl.Atom("reached", (limit,))
                elif adj is not None:
                    word = adj.lower_
                    name = p.condition_predicates.get(
                        word, p.condition_predicates.get(adj.lemma_.lower(), adj.lemma_.lower())
                    )
                    if word in p.negated_predicates:  # "is far from" -> ¬close_to
                        name, negated = p.negated_predicates[word], not negated
                    if name in p.perceptual_predicates and any(c.lower_ in _PART_WAY for c in adj.children):
                        # "if the ROI is only partly (barely) visible": not yet visible, as the
                        # planners see it (it had been visible(roi), the pull done once it shows)
                        negated = not negated
                    prep, obj = self._object_after(toks, adj.i)
                    if word in p.remaining_predicates and (obj is None or prep not in p.location_predicates):
                        # "until there are no rings left (to move)": left with no place is what
                        # remains, ¬left(ring), the end of the work (it had been ¬on(ring)); "no
                        # ring left on the board" stays ¬on(ring, board)
                        name, obj = word, None
                    if obj is not None:
                        args.append(self.ref(obj))
                    elif name == "close_to" and len(args) == 1 and self.refs[int(args[0][1:])].agentive:
                        args.insert(0, self._implicit_it(args[0], adj))
                    f = ltl.Atom(name, tuple(args))
                else:
                    prep, obj = self._object_after(toks, pivot)
                    rest = [t for t in after if t.pos_ != "DET"]
                    restated = (
                        c.lemma_ == "be"
                        and not existential
                        and (
                            not rest
                            and "so" in p.same_condition_words
                            or len(rest) == 1
                            and rest[0].lemma_.lower() in p.same_condition_words
                        )
                    )
                    name = p.location_predicates.get(prep or "", prep or "be")
                    if restated:
                        # "if it is not", "if this is (not) the case": the condition before, which
                        # the pipeline fills in as for "if so"
                        same = ltl.Atom(rest[0].lemma_.lower() if rest else "so")
                        return ltl.Not(same) if negated else same
                    if obj is None and name == "be" and c.lemma_.lower() in p.condition_predicates:
                        name = p.condition_predicates[c.lemma_.lower()]  # "if the region of interest appears"
                    if obj is not None:
                        args.append(self.ref(obj))
                    f = ltl.Atom(name, tuple(args))
        elif {t.lower_ for t in toks} & _NO_CHANGE_HEADS and {t.lower_ for t in toks} <= _NO_CHANGE:
            # "Still nothing? ...", "If no luck, ...": the step before changed nothing, so the
            # condition before still holds, as after "if that fails" (it had been nothing(), which no
            # planner knows)
            self.outcome = True
            return ltl.Atom("so")
        else:
            nouns = self._nouns(toks)
            if nouns:
                f = ltl.Atom(noun_ref(self.doc, nouns[-1], p, self.offsets, self.sentence).norm)
            elif toks:
                f = ltl.Atom(toks[-1].lemma_.lower())
            else:
                f = ltl.Atom("true")
        f = self._arm_second(self._seen_alone(f))
        if negated:
            return f.operand if isinstance(f, ltl.Not) else ltl.Not(f)
        return f

    def _step_done(self, toks: list[Any]) -> ltl.Formula | None:
        """ "when that (this, this step, the lift) is done (finished, complete)": the step before is done,
        the bare ``done`` that the pipeline reads as "When done" (a next). It had been done(that),
        which no planner knows, and "that" became what the step after it acts on."""
        content = [t for t in toks if t.dep_ not in ("aux", "auxpass", "neg", "advmod", "det") and t.lemma_ != "be"]
        if len(content) != 2:
            return None
        subj, state = content
        if subj.dep_ not in ("nsubj", "nsubjpass") or not (
            # (not "it": "lifts the tissue until it is done" is the tissue's state)
            subj.lower_ in ("this", "that", "everything")
            or subj.lemma_.lower() in ("step", "action")
            and any(c.lower_ in ("this", "that") for c in subj.children)
            # "when the lift (the transfer) is complete": a step named by its noun
            or subj.pos_ == "NOUN"
            and self.profile.canonical_verb(subj.lemma_.lower()) is not None
        ):
            return None
        word = state.lower_ if state.lower_ in self.profile.completion_predicates else state.lemma_.lower()
        return ltl.Atom(word) if word in self.profile.completion_predicates else None

    def _quantity(self, t: Any) -> bool:
        """``t`` is a unit with its number ("2 N", "3 cm"), a limit written as a quantity."""
        return t.lower_ in self.profile.units and any(c.dep_ == "nummod" or c.like_num for c in t.children)

    def _own_place(self, obj: Any) -> bool:
        """``obj`` is the place its thing is to end on: "its target (own, destination) peg", "the
        matching peg", "the peg of its (the same) colour"."""
        words = self.profile.own_place_words
        if any(c.dep_ in ("compound", "amod") and c.lower_ in words for c in obj.children):
            return True
        return any(
            c.dep_ == "prep" and c.lower_ == "of" and any(g.lemma_.lower() in ("colour", "color") for g in c.children)
            for c in obj.children
        )

    def _ability(self, toks: list[Any], v: Any) -> bool | None:
        """Whether ``v`` is said of an ability, and its polarity: "can / could reach", "is able to
        reach" (False: not negated by the ability word), "is unable to reach" (True: "unable" is the
        negation); None for a plain "reaches"."""
        for t in toks:
            if t.i >= v.i:
                break
            if t.tag_ == "MD" and t.lower_ in ("can", "could", "ca"):
                return False
            if t.lemma_.lower() in ("able", "unable", "incapable"):
                return t.lemma_.lower() != "able"
        return None

    def _implicit_it(self, arm: str, word: Any) -> str:
        """ "If both arms are (equally) close, the first arm reaches it": closeness of an arm to
        nothing named is to the thing the text is about, an "it" the pipeline resolves as any other
        (it had been close_to(first_arm), which no planner knows). Its token is ``word``, the
        predicate; its span is the arm's, so that it sorts where the arm does."""
        arm_ref = self.refs[int(arm[1:])]
        it = NounRef(arm_ref.start, arm_ref.end, word.text, "it", "it", word.i, pronoun=True)
        self.refs.append(it)
        return f"#{len(self.refs) - 1}"

    def _armlike(self, arg: Any) -> bool:
        """An argument that names an arm or an instrument, or a pronoun (resolved later)."""
        if not (isinstance(arg, str) and arg.startswith("#")):
            return False
        r = self.refs[int(arg[1:])]
        return r.agentive or r.pronoun

    def _seen_alone(self, f: ltl.Formula) -> ltl.Formula:
        """Seeing has one place, the thing seen: "visible to the camera", "visible through the
        endoscope", "hidden by the flap", "visible in the endoscope view" are visible(roi), as the
        planners define it (they had been visible(roi, third_arm), visible(roi, flap), ...)."""
        seeing = set(self.profile.view_nouns.values())
        if isinstance(f, ltl.Atom) and f.name in seeing and len(f.args) > 1:
            return ltl.Atom(f.name, f.args[:1])
        return f

    def _arm_second(self, f: ltl.Formula) -> ltl.Formula:
        """An arm is the second place of closeness, and a thing in a gripper is held by it: "if the
        first arm is close to the ring" (or *it*) is close_to(ring, first_arm), as the planners define it;
        "if the ring is in the second gripper" is held by that gripper's arm, not in(ring, gripper)."""
        if not isinstance(f, ltl.Atom) or len(f.args) != 2 or f.name not in ("close_to", "in"):
            return f
        refs = [self.refs[int(a[1:])] if isinstance(a, str) and a.startswith("#") else None for a in f.args]
        if None in refs:
            return f
        first, second = refs
        assert first is not None and second is not None
        if f.name == "close_to" and (first.agentive or first.pronoun) and not (second.agentive or second.pronoun):
            # ("The first arm, if *it* is closer to the ring, reaches it": closeness is to an arm,
            # so a pronoun close to a thing is the arm, the relation's second place)
            return ltl.Atom(f.name, (f.args[1], f.args[0]))
        if f.name == "in" and second.agentive and not first.agentive:
            return ltl.Atom("held", f.args)
        return f


def build_condition(
    doc: Any,
    start: int,
    end: int,
    marker: str,
    marker_end: int,
    profile: DomainProfile,
    offsets: list[int],
    sentence: str,
) -> LocalCondition:
    """The condition formula of the clause in tokens ``[start, end)`` (marker tokens excluded)."""
    toks = [t for t in doc[marker_end:end]]
    b = _Builder(doc, profile, offsets, sentence)
    b.ongoing = profile.connector_reading(marker) == ("until", True)
    chunks, op = _split(toks)
    parts = [b.joined(b.atom(c)) for c in chunks] or [ltl.Atom("true")]
    joiner = ltl.Or if op == "or" else ltl.And
    # "the ROI is visible, or the height or the force reaches its limit": one list of three
    parts = [q for part in parts for q in (part.operands if isinstance(part, joiner) else (part,))]
    formula: ltl.Formula = parts[0] if len(parts) == 1 else joiner(tuple(parts))
    if profile.connector_reading(marker)[1]:
        # "unless the ring is visible" is "if the ring is not visible", as the checker suggests
        formula = formula.operand if isinstance(formula, ltl.Not) else ltl.Not(formula)
    s = offsets[doc[start].idx]
    last = doc[end - 1]
    e = offsets[last.idx + len(last.text) - 1] + 1
    return LocalCondition(formula, tuple(b.refs), marker, s, e, b.outcome)
