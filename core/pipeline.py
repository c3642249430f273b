"""The pipeline: procedure text in, a :class:`~core.types.DocumentResult` out (setup, kinds, actions, templates).

Two passes with different costs, so that the live editor can re-analyse on every edit:

* **Sentence-local, cached by sentence text** (:meth:`Analyzer.sentence_analysis`): the parse
  (:meth:`Analyzer.parse`), the main actions, their roles, condition atoms with placeholder
  arguments and the grammatical facts. Nothing here depends on other sentences, so the cache key is
  the sentence text exactly as written (``SentenceSpan.text``); an edit of one sentence re-parses
  that sentence only. Two LRU caches hold them: ``_parsed`` and ``_local`` (``cache_info()``).
* **Document-level, re-run on every call** (:meth:`Analyzer.resolve`): segmentation, setup
  linking (itself cached by the setup paragraph's text), sentence kinds, agent mapping through the
  setup's aliases, co-reference, otherwise → the previous if's condition, templates and absolute
  offsets. It is pure Python over cached data (about a millisecond per sentence).

The analyser is safe for one worker thread plus the main thread: the caches are guarded by one
lock and every call into spaCy by another.
"""

from __future__ import annotations

import functools
import re
import threading
from collections import OrderedDict
from collections.abc import Sequence
from typing import Any

from core import ltl, nlp
from core.actions import (
    ArmNames,
    LocalAction,
    ParsedSentence,
    SentenceAnalyser,
    SentenceLocal,
    done_first,
    names_pattern,
    normalise_whitespace,
    parse_text,
    stop_lemma,
)
from core.agents import carries, resolve_agent, resolve_ref
from core.conditions import LocalCondition
from core.coref import CorefHistory
from core.document import described, goes_on_to_next, opens_items, segment
from core.kinds import ProceduralScorer, decide_kind
from core.profile import DomainProfile, default_profile
from core.roles import DependencyRoleLabeller, NounRef, RoleLabeller, modifier_object, modifier_phrase, noun_ref
from core.setup_extract import extract_setup, looks_like_setup
from core.templates import GOAL, action_atom, build_template
from core.types import Action, DocumentResult, Paragraph, Sentence, Setup, Span

CACHE_SIZE = 8192


class _LRU:
    def __init__(self, size: int) -> None:
        self.size = size
        self.data: OrderedDict[Any, Any] = OrderedDict()
        self.hits = 0
        self.misses = 0

    def get(self, key: Any) -> Any:
        if key in self.data:
            self.data.move_to_end(key)
            self.hits += 1
            return self.data[key]
        self.misses += 1
        return None

    def put(self, key: Any, value: Any) -> None:
        self.data[key] = value
        self.data.move_to_end(key)
        while len(self.data) > self.size:
            self.data.popitem(last=False)


def _shift_span(sp: Span | None, delta: int) -> Any:
    return None if sp is None else Span(sp.text, sp.start + delta, sp.end + delta)


def _with(obj: Any, **changes: Any) -> Any:
    """A copy of a frozen dataclass with some fields changed, without re-running ``__init__``
    (``dataclasses.replace`` costs a third of an edit's document pass when ~100 sentences move)."""
    new = object.__new__(type(obj))
    new.__dict__.update(obj.__dict__)
    new.__dict__.update(changes)
    return new


def _shifted(sentence: Sentence, delta: int) -> Sentence:
    """The same sentence result moved ``delta`` characters (an edit before it)."""
    actions = tuple(
        _with(
            a,
            roles={k: _shift_span(v, delta) for k, v in a.roles.items()},
            verb_span=_shift_span(a.verb_span, delta),
            agent_span=_shift_span(a.agent_span, delta),
            object_span=_shift_span(a.object_span, delta),
        )
        for a in sentence.actions
    )
    out: Sentence = _with(sentence, start=sentence.start + delta, end=sentence.end + delta, actions=actions)
    return out


def _declares(loc: SentenceLocal, p: DomainProfile) -> bool:
    """A set-up sentence: it counts arms ("has three arms") or docks an instrument on one."""
    if not looks_like_setup([loc.parsed], p):
        return False
    for t in loc.doc:
        if t.lemma_.lower() in p.docking_verbs:
            return True
        if t.lemma_.lower() in p.arm_nouns and any(
            c.lower_ in p.cardinals or c.like_num for c in t.children if c.dep_ == "nummod"
        ):
            return True
    return False


def _own_tool(obj_ref: NounRef, dest: NounRef | None, agent: str | None, setup: Setup, p: DomainProfile) -> bool:
    """ "the first arm moves (brings) its gripper to the ring": an arm moving its own tool somewhere
    moves there itself."""
    if dest is None or agent is None or obj_ref.is_arm or not obj_ref.instrument:
        return False
    return resolve_ref(obj_ref, setup, p).agent in (None, agent)


class Analyzer:
    def __init__(
        self,
        profile: DomainProfile | None = None,
        scorer: ProceduralScorer | None = None,
        labeller: RoleLabeller | None = None,
        cache_size: int = CACHE_SIZE,
    ) -> None:
        self.profile = profile or default_profile()
        self.scorer = scorer
        self.labeller: RoleLabeller = labeller or DependencyRoleLabeller(self.profile)
        self._analyser = SentenceAnalyser(self.profile, self.labeller)
        self._lock = threading.RLock()  # caches
        self._nlp_lock = threading.Lock()  # spaCy calls
        self._parsed = _LRU(cache_size)
        self._local = _LRU(cache_size)
        self._scores = _LRU(cache_size)
        self._setups = _LRU(64)
        self._resolved = _LRU(cache_size)  # context-free sentences' document-level results

    # -- plugging ----------------------------------------------------------------------------
    def set_scorer(self, scorer: ProceduralScorer | None) -> None:
        with self._lock:
            self.scorer = scorer
            self._scores = _LRU(self._scores.size)
            self._resolved = _LRU(self._resolved.size)

    def cache_info(self) -> dict[str, int]:
        with self._lock:
            return {
                "parsed": len(self._parsed.data),
                "local": len(self._local.data),
                "hits": self._local.hits,
                "misses": self._local.misses,
            }

    def clear_cache(self) -> None:
        with self._lock:
            self._parsed = _LRU(self._parsed.size)
            self._local = _LRU(self._local.size)
            self._setups = _LRU(64)
            self._resolved = _LRU(self._resolved.size)

    # -- sentence-local (cached by text) -----------------------------------------------------
    def parsed(self, text: str, names: ArmNames = ()) -> ParsedSentence:
        """The parse of one sentence, cached by its text (and ``names``, the names the setup gives
        its arms, which are read as those arms: see :func:`core.actions.parser_input`)."""
        key = (text, names) if names else text
        with self._lock:
            hit = self._parsed.get(key)
        if hit is not None:
            return hit  # type: ignore[no-any-return]
        model = nlp.load()
        with self._nlp_lock:
            ps = parse_text(model, text, self.profile, names=names)
        with self._lock:
            self._parsed.put(key, ps)
        return ps

    def parse_as_written(self, text: str) -> tuple[Any, tuple[int, ...]]:
        """The spaCy ``Doc`` of ``text`` with only its white space collapsed (none of
        :func:`core.actions.parser_input`'s rewrites), and where each of its characters is in
        ``text``; not cached. For the checker's rules on words the parse reads as others."""
        norm, offsets = normalise_whitespace(text)
        model = nlp.load()
        with self._nlp_lock:
            return model(norm), offsets

    def parse(self, sentence_text: str) -> Any:
        """The spaCy ``Doc`` of one sentence (cached by text). White space runs are collapsed to
        one space before parsing; ``parsed(text).offsets`` maps its characters back."""
        return self.parsed(sentence_text).doc

    def _parse_many(self, texts: Sequence[str], names: ArmNames = ()) -> None:
        from core.actions import parser_input

        def key(t: str) -> Any:
            return (t, names) if names else t

        with self._lock:
            todo = [t for t in dict.fromkeys(texts) if key(t) not in self._parsed.data]
        if not todo:
            return
        model = nlp.load()
        with self._nlp_lock:
            norms = [parser_input(t, self.profile, names)[0] for t in todo]
            docs = list(model.pipe(norms, batch_size=64))
            out = [parse_text(model, t, self.profile, doc=d, names=names) for t, d in zip(todo, docs)]
        with self._lock:
            for t, ps in zip(todo, out):
                self._parsed.put(key(t), ps)

    def sentence_analysis(self, text: str, names: ArmNames = ()) -> SentenceLocal:
        key = (text, names) if names else text
        with self._lock:
            hit = self._local.get(key)
        if hit is not None:
            return hit  # type: ignore[no-any-return]
        parsed = self.parsed(text, names)
        try:
            local = self._analyser.analyse(parsed)
        except Exception as exc:  # one odd sentence must not sink the document
            local = SentenceLocal(parsed, (), (), (), {"error": f"{type(exc).__name__}: {exc}"})
        with self._lock:
            self._local.put(key, local)
        return local

    def prime(self, doc: Any) -> None:
        """Put a ready parse (e.g. a hand-built ``Doc``) in the cache under its text, so that
        :meth:`analyze` uses it instead of the model (tests, or another parser)."""
        from core.actions import parsed_from_doc

        with self._lock:
            self._parsed.put(doc.text, parsed_from_doc(doc))
            self._local.data.pop(doc.text, None)

    def analyse_parsed(self, parsed: ParsedSentence) -> SentenceLocal:
        """Sentence-local analysis of a given parse (hand-built ``Doc`` in tests); not cached."""
        return self._analyser.analyse(parsed)

    # -- document level ------------------------------------------------------------------------
    def analyze(self, text: str, path: str | None = None) -> DocumentResult:
        paras, sents = segment(text)
        # The setup is the first paragraph with a verb (_setup): the paragraphs up to it are parsed
        # first, and the sentences after it with the names the setup gives its arms, so that a
        # sentence that uses them is parsed once.
        locals_: list[SentenceLocal] = []
        for para in paras:
            group = [s for s in sents if s.paragraph == para.index]
            self._parse_many([s.text for s in group])
            found = [self.sentence_analysis(s.text) for s in group]
            locals_ += found
            if self._opens_setup(list(zip(group, found))):
                break
        head = len(locals_)  # the sentences up to the setup's paragraph, parsed without names
        setup = self._setup(paras, sents[:head], locals_)
        names = self.arm_names(setup)
        pattern = names_pattern(tuple(n for n, _ in names)) if names else None
        rest = sents[head:]
        named = {s.index for s in rest if pattern is not None and pattern.search(s.text)}
        self._parse_many([s.text for s in rest if s.index not in named])
        self._parse_many([s.text for s in rest if s.index in named], names)
        locals_ += [self.sentence_analysis(s.text, names if s.index in named else ()) for s in rest]
        if pattern is not None:
            # "A1 grasps it" after "three arms (A1, A2 and A3)": the sentences before the setup's
            # end that are not its own are parsed again with the names read as the arms they name
            # (the setup's own sentences are read with them already)
            again = [
                k
                for k, s in enumerate(sents[:head])
                if not setup.contains(s.index, s.paragraph) and pattern.search(s.text)
            ]
            self._parse_many([sents[k].text for k in again], names)
            for k in again:
                locals_[k] = self.sentence_analysis(sents[k].text, names)
        return self.resolve(text, paras, sents, locals_, path)

    def arm_names(self, setup: Setup) -> ArmNames:
        """The one-word names the setup gives its arms ("three arms (A1, A2 and A3)", "the first arm
        (L)", "PSM1", "the ECM"), as (name, ordinal), which sentences are parsed with as "the first
        arm" and so on: the parser reads "PSM1 lets go" after "If the grasp slips," as nouns ("PSM1
        lets"), and the sentence had no step. Not "the left arm", which parses as an arm."""
        return tuple((n, a.ordinal) for a in setup.arms for n in a.names if " " not in n)

    def _setup(self, paras: list[Any], sents: list[Any], locals_: list[SentenceLocal]) -> Setup:
        """The setup: the first paragraph with a verb (a title line before it is skipped). When
        that paragraph also holds procedure sentences, only its leading setup-like run counts."""
        p = self.profile
        by_para: dict[int, list[tuple[Any, SentenceLocal]]] = {}
        for s, loc in zip(sents, locals_):
            by_para.setdefault(s.paragraph, []).append((s, loc))
        first: list[tuple[Any, SentenceLocal]] = []
        for para in paras:
            group = by_para.get(para.index, [])
            if self._opens_setup(group):
                first = group
                break
        if not first:
            return Setup((), None)
        key = tuple((s.text, s.start) for s, _ in first)
        with self._lock:
            hit = self._setups.get(key)
        if hit is not None:
            return hit  # type: ignore[no-any-return]

        def acts(loc: SentenceLocal) -> bool:
            # an action that is neither docking nor a state ("Then, the ring is grasped ..."), nor
            # done to the robot itself ("The surgeon teleoperates a robot with three arms")
            return any(
                a.verb not in p.docking_verbs
                and a.verb not in p.state_verbs
                and a.verb not in p.state_unless_agent
                and not (a.arg1 is not None and a.arg1.is_robot)
                for a in loc.actions
            ) or any(r.marker in allowed for r in loc.regions)

        allowed = {m for cat in ("condition", "sequence", "loop") for m in p.connector_words(cat)}

        run = first
        if any(acts(loc) for _, loc in first):
            run = []
            for s, loc in first:
                if acts(loc) or not looks_like_setup([loc.parsed], p):
                    break
                run.append((s, loc))
            if not run:
                # a procedure sentence typed before the setup ("When the ring is dropped, the first
                # arm grasps it. The robot has three arms. ..."): the setup is still the paragraph's
                # declaring sentences (arm counts, docking)
                run = [(s, loc) for s, loc in first if not acts(loc) and _declares(loc, p)]
        parsed = [loc.parsed for _, loc in run]
        if run and looks_like_setup(parsed, p):
            starts = [s.start for s, _ in run]
            setup = extract_setup(parsed, starts, run[0][0].paragraph, p)
            names = self.arm_names(setup)
            if names:
                # "three arms, called L, R and C. L and R hold grippers, ...": the sentences after
                # the one that declares the names are read with them as the arms they name (the
                # parser had made "hold" a noun); the declaring sentence stays as written
                pattern = names_pattern(tuple(n for n, _ in names))
                hits = [k for k, (s, _) in enumerate(run) if pattern.search(s.text)]
                if hits[1:]:
                    later = [self.parsed(s.text, names) if k in hits[1:] else parsed[k] for k, (s, _) in enumerate(run)]
                    again = extract_setup(later, starts, run[0][0].paragraph, p)
                    setup = again if self.arm_names(again) == names else setup
            setup = Setup(setup.arms, setup.paragraph, tuple(s.index for s, _ in run))
        else:
            setup = Setup((), None)
        with self._lock:
            self._setups.put(key, setup)
        return setup

    def _opens_setup(self, group: list[tuple[Any, SentenceLocal]]) -> bool:
        """The paragraph is the one the setup is taken from: the first with a verb, or one that
        docks without a verb (a title line before it is skipped)."""
        return any(t.pos_ in ("VERB", "AUX") for _, loc in group for t in loc.doc) or self._docks(group)

    def _docks(self, group: list[tuple[Any, SentenceLocal]]) -> bool:
        """A paragraph with no verb that still docks an instrument on an arm: "Arm 1: gripper.",
        "Two gripper arms and one camera arm." (a title line docks nothing)."""
        parsed = [loc.parsed for _, loc in group]
        if not group or not looks_like_setup(parsed, self.profile):
            return False
        found = extract_setup(parsed, [s.start for s, _ in group], group[0][0].paragraph, self.profile)
        return any(a.instruments for a in found.arms)

    def _scores_for(self, texts: list[str]) -> dict[str, float]:
        scorer = self.scorer
        if scorer is None or not texts:
            return {}
        with self._lock:
            cached = {t: self._scores.data[t] for t in texts if t in self._scores.data}
        todo = [t for t in dict.fromkeys(texts) if t not in cached]
        if todo:
            values = scorer.score(todo)
            with self._lock:
                for t, v in zip(todo, values):
                    self._scores.put(t, float(v))
                    cached[t] = float(v)
        return cached

    def resolve(
        self, text: str, paras: list[Any], sents: list[Any], locals_: list[SentenceLocal], path: str | None = None
    ) -> DocumentResult:
        """The cheap document-level pass over sentence-local analyses (see the module docstring)."""
        setup = self._setup(paras, sents, locals_)
        scores = self._scores_for([s.text for s in sents if not setup.contains(s.index, s.paragraph)])
        history = CorefHistory()
        last_condition: ltl.Formula | None = None
        last_agent: str | None = None
        out: list[Sentence] = []
        labelled = described(sents, self.profile.scene_labels, self.profile.remark_labels)
        for s, local in zip(sents, locals_):
            in_setup = setup.contains(s.index, s.paragraph)
            score = scores.get(s.text)
            contextual = _contextual(local)
            # the label of a description ("Scene:") that covers it
            scene = text[labelled[s.index][0] : labelled[s.index][1]] if s.index in labelled else None
            # no offset in the key: an edit earlier in the document shifts every later sentence,
            # whose cached result is then moved by the difference instead of recomputed
            # "2. Reach the ring:" over its sub-steps "2a. ...", "2b. ...": their title, no step of its own
            title = (s.text.rstrip().endswith(":") and opens_items(text, s.end)) or (
                "follow" in s.text.lower() and bool(_ANNOUNCES.search(s.text))  # (every phrase of it has "follow")
            )
            # "Go to state 2." right before "State 2 (REACH): ...": the flow goes on there anyway
            onward = goes_on_to_next(text, s.start, s.end)
            key: tuple[Any, ...] = (s.text, s.index, s.paragraph, id(setup), in_setup, score, scene, title, onward)
            if contextual:
                # pronouns and "otherwise" read the context: key on it too (a running hash)
                key = (*key, history.state, last_condition, last_agent)
            hit = self._resolved.get(key)
            if hit is not None and hit[4] is setup:
                # A sentence that reads no context (no pronoun, no otherwise) resolves the same
                # way every time: replay what it adds to the context instead of recomputing it.
                sentence, mentions, cond_out, agent_out, _setup = hit
                if sentence.start != s.start:
                    sentence = _shifted(sentence, s.start - sentence.start)
                    self._resolved.put(key, (sentence, *hit[1:]))
                for role, norm, agentive, plural, verb in mentions:
                    history.add(role, norm, agentive, s.index, plural, verb)
                last_condition = last_condition if cond_out is _UNCHANGED else cond_out
                last_agent = last_agent if agent_out is _UNCHANGED else agent_out
                out.append(sentence)
                continue
            before = len(history.mentions)
            sentence, cond_out, agent_out = self._resolve_sentence(
                s, local, setup, history, last_condition, last_agent, in_setup, score, scene, title, onward
            )
            mentions = tuple((m.role, m.norm, m.agentive, m.plural, m.verb) for m in history.mentions[before:])
            self._resolved.put(
                key,
                (
                    sentence,
                    mentions,
                    _UNCHANGED if cond_out is last_condition else cond_out,
                    _UNCHANGED if agent_out is last_agent else agent_out,
                    setup,  # keeps the setup alive, so that its id in the key stays its own
                ),
            )
            last_condition, last_agent = cond_out, agent_out
            out.append(sentence)
        out = _no_stop_beside_a_repeat(_stops_end_the_step_before(out))
        out = _goes_on_with_its_object(out)
        out = _done_first_steps(out, self.profile)
        out = _kept_on(out)
        out = _handovers(out)
        out = _tie_breaks(out, setup, self.profile)
        return DocumentResult(
            text=text,
            paragraphs=tuple(Paragraph(p.index, p.start, p.end) for p in paras),
            sentences=tuple(out),
            setup=setup,
            path=path,
        )

    def _resolve_sentence(
        self,
        s: Any,
        local: SentenceLocal,
        setup: Setup,
        history: CorefHistory,
        last_condition: ltl.Formula | None,
        last_agent: str | None,
        in_setup: bool,
        score: float | None,
        scene: str | None = None,
        title: bool = False,
        onward: bool = False,
    ) -> tuple[Sentence, ltl.Formula | None, str | None]:
        # (a title's own steps are its items'; "For each ring:" over them is still their repeat)
        acting = [a for a in local.actions if not a.state and (a.loop or not title) and not onward]
        remark = local.extra.get("remark")
        state_only = (bool(local.actions) and not acting) or _copular(local)
        heading = s.text.rstrip()[-1:] not in (".", "!", "?", ";")
        kind = decide_kind(in_setup, bool(acting), state_only, score, remark is not None or scene is not None, heading)
        actions: list[Action] = []
        resolved_conds: dict[int, ltl.Formula] = {}
        before = last_agent  # the agent of the sentence before: an if-branch a lone "Otherwise, ..." answers
        branch_agents: set[str | None] = set()  # agents of this sentence's if- and otherwise-branches
        answered = False

        # the if-connectors, allowed and forbidden ("if", "in case", "when", ...)
        if_markers = self.profile.connector_phrases("condition")

        def term_resolver(cond: LocalCondition, s_index: int = s.index) -> Any:
            subjects = {a.args[0] for a in ltl.atoms(cond.formula) if a.args}
            # "if it remains hidden": what can be hidden is what an earlier condition saw, not the
            # object just acted on ("... pulls the flap; if it remains hidden" is the ROI)
            # (each with its predicate: "visible")
            seen_as = {
                a.args[0]: a.name
                for a in ltl.atoms(cond.formula)
                if a.args and a.name in self.profile.perceptual_predicates
            }
            seen_subjects = set(seen_as)
            # "while the second arm grasps it": the second place of an action is its object, not an arm
            subjects |= {
                a.args[1] for a in ltl.atoms(cond.formula) if len(a.args) > 1 and a.name in self.profile.actions
            }

            def resolve(arg: str) -> ltl.Term:
                if not arg.startswith("#"):
                    return arg
                ref = cond.refs[int(arg[1:])]
                if ref.agentive:
                    res = resolve_ref(ref, setup, self.profile)
                    if res.agent is None and ref.other and cond.marker in if_markers:
                        return _OTHER_ARM  # "closer to the other arm": than to the step's (_relative_to)
                    if res.agent is None and ref.anaphoric:
                        # "with the first arm if it is close to *that arm*": the arm this sentence
                        # has just named (it had been any arm); an arm of a sentence before stays
                        # whichever arm does the step, as "the gripper" is
                        arm = history.in_sentence("ARG0", s_index)
                        if arm in setup.arm_ids:
                            return arm
                    return res.agent if res.agent else ltl.Var("Agent")
                if ref.pronoun and arg not in subjects:
                    # "... if it is close to *it*": a pronoun in the relation's second place is the arm
                    # that acts: the subject the condition interrupts ("The first arm, if *it* is
                    # closer to the ring, reaches it"), else the one before; an arm the text did not
                    # name ("the gripper") is any arm, as "close to the gripper" is
                    embedding = next(
                        (
                            a.arg0
                            for a in acting
                            if a.arg0 is not None
                            and a.arg0.agentive
                            and not a.arg0.pronoun
                            and a.arg0.start < ref.start < a.verb_span[0]
                        ),
                        None,
                    )
                    arm = (
                        resolve_ref(embedding, setup, self.profile).agent
                        if embedding is not None
                        else history.resolve("ARG0", agentive=True)
                    )
                    return arm if arm in setup.arm_ids else ltl.Var("Agent")
                if ref.pronoun:
                    # "if the ring is not on a peg and it is close to ...": the subject before it in
                    # the same condition is nearer than any earlier sentence's
                    near = [
                        r
                        for j, r in enumerate(cond.refs)
                        if f"#{j}" in subjects and not (r.pronoun or r.agentive) and r.start < ref.start
                    ]
                    if near:
                        return max(near, key=lambda r: r.start).norm
                    if arg in subjects and (topic := history.topic()) is not None:
                        return topic  # an item under "Depending on the target peg:"
                    # ("If you cannot see it yet", after "until you can see the ROI or the force
                    # or height limit is hit": what was seen, not the limit reached last)
                    if arg in seen_subjects and (seen := history.resolve_state(seen_as[arg])) is not None:
                        return seen
                    return history.resolve("ARG1", sentence=s_index) or history.resolve("COND") or ref.norm
                return ref.norm

            return resolve

        # "Depending on the target peg:" over "- if it is close to the gripper, ...": the peg, in
        # the items' conditions (each an if), until a sentence that is none ends them
        topics = [] if in_setup else _depending_on(local.doc)
        for topic in topics:
            ref = noun_ref(local.doc, topic, self.profile, list(local.parsed.offsets), s.text)
            history.add("TOPIC", "" if ref.agentive or ref.pronoun else ref.norm, False, s.index)
        if not topics and not _opens_with_condition(local.doc, self.profile):
            # (whether a topic is open or not: a sentence replayed from the cache adds what it
            # added the first time, which must not depend on the sentences before it)
            history.add("TOPIC", "", False, s.index)
        events: list[tuple[int, int, Any]] = [(c.start, 0, c) for c in local.conditions]
        if kind == "procedural":
            events += [(a.verb_span[0], 1, a) for a in acting]
            for goal in _purpose_objects(local.doc):
                # "To move a ring, the camera first locates *it* and its target peg": the ring
                purpose = noun_ref(local.doc, goal, self.profile, list(local.parsed.offsets), s.text)
                if not purpose.agentive and not purpose.pronoun:
                    history.add("ARG1", purpose.norm, False, s.index)
        elif not in_setup:
            for a in local.actions:
                for r in (a.arg0, a.arg1):
                    # ("nothing else is needed" names no thing an "it" after it can be)
                    if (
                        r is not None
                        and not r.agentive
                        and not r.pronoun
                        and not r.is_person
                        and r.head not in _NO_THING
                    ):
                        history.add("ARG1", r.norm, False, s.index)
        for _pos, kind_of, item in sorted(events, key=lambda e: (e[0], e[1])):
            if kind_of == 0:
                cond: LocalCondition = item
                if id(cond) not in resolved_conds:  # a trailing one its verb has already resolved
                    resolved_conds[id(cond)] = ltl.substitute(_each_arm(cond, setup, self.profile), term_resolver(cond))
                for atom in ltl.atoms(cond.formula):
                    # the subject of a state ("the ring is close to ...") is its ARG1: the place
                    # written first ("if the first arm is close to the ring" is close_to(ring,
                    # first_arm), about the arm)
                    placed = [a for a in atom.args if isinstance(a, str) and a.startswith("#")]
                    first_arg = min(placed, key=lambda a: cond.refs[int(a[1:])].start, default=None)
                    if first_arg is not None:
                        r = cond.refs[int(first_arg[1:])]
                        if not r.agentive and not r.pronoun:
                            physical = atom.name not in self.profile.perceptual_predicates
                            history.add("ARG1c" if physical else "COND", r.norm, False, s.index, verb=atom.name)
                        elif r.agentive or (r.pronoun and atom.name == "close_to" and atom.args[1:2] == (first_arg,)):
                            # "If the first arm holds the ring, it places it": the arm that the
                            # condition is about is what a later subject "it" names ("if *it* is
                            # closer to the ring": an arm too, conditions.py, which the pronoun names)
                            arm = resolve_ref(r, setup, self.profile).agent if r.agentive else None
                            if arm is not None:
                                last_agent = arm
                            elif r.relative:
                                # "If the arm holding the ring cannot reach the peg, it hands the
                                # ring over": "it" is that arm, whichever it is, not the one before
                                last_agent = None
                            second = next((a for a in placed if a != first_arg), None)
                            if second is not None:
                                r2 = cond.refs[int(second[1:])]  # ... and "it" the ring it holds
                                if not r2.agentive and not r2.pronoun:
                                    history.add("ARG1c", r2.norm, False, s.index)
                continue
            la: LocalAction = item
            act, last_condition, last_agent = self._action(
                la, s, setup, history, resolved_conds, last_condition, last_agent, local, term_resolver
            )
            actions.append(act)
            if la.otherwise or la.condition is not None:
                branch_agents.add(act.agent)
                answered = answered or la.otherwise
        if answered and not _has_if_branch(local) and before is not None:
            branch_agents.add(before)  # "... the first arm reaches it. Otherwise, the second arm reaches it."
        if answered and len(branch_agents) > 1:
            # "If ..., the first arm reaches it; otherwise, the second arm reaches it. Then, *it*
            # grasps the ring": either arm; a later pronoun (or "the gripper") is the lifted agent
            last_agent = None
        if kind != "procedural":
            actions = []
        # the last if-condition of the sentence is what a later "otherwise" negates
        for c in local.conditions:
            if c.marker in if_markers:
                last_condition = resolved_conds.get(id(c), last_condition)
        extra: dict[str, Any] = {
            k: local.extra[k] for k in ("truncated_at_token", "tokens", "error") if k in local.extra
        }
        if remark is not None:
            # the label's span, and the remark's actions, which are not extracted (the checker names them)
            extra |= {"remark": remark, "remark_actions": [s.text[a.verb_span[0] : a.verb_span[1]] for a in acting]}
        elif scene is not None and not in_setup and acting:
            # "Scene: ... Each ring must go to its peg.": in a labelled description, an action is
            # no step either; the checker names it at its verb
            extra |= {"scene": scene, "scene_actions": [list(a.verb_span) for a in acting]}
        sentence = Sentence(
            index=s.index,
            start=s.start,
            end=s.end,
            paragraph=s.paragraph,
            text=s.text,
            kind=kind,
            actions=tuple(actions),
            templates=tuple(a.template for a in actions),
            score=score,
            extra=extra,
        )
        return sentence, last_condition, last_agent

    def _action(
        self,
        la: LocalAction,
        s: Any,
        setup: Setup,
        history: CorefHistory,
        resolved_conds: dict[int, ltl.Formula],
        last_condition: ltl.Formula | None,
        last_agent: str | None,
        local: SentenceLocal,
        resolver: Any,
    ) -> tuple[Action, ltl.Formula | None, str | None]:
        p = self.profile
        base = s.start
        extra: dict[str, Any] = {}

        def span(rel: tuple[int, int]) -> Span:
            return Span(s.text[rel[0] : rel[1]], base + rel[0], base + rel[1])

        def ref_span(r: NounRef | None) -> Span | None:
            return None if r is None else span((r.start, r.end))

        arg0 = la.arg0
        agent: str | None
        agent_ref: NounRef | None
        res = None
        if la.loop:
            agent, agent_ref = None, None
        elif arg0 is not None and arg0.pronoun and not la.passive:
            agent, agent_ref = last_agent, arg0  # "it grasps the ring": the previous agent
            # "If the ring is close to the first arm, it grasps the ring", "Where the peg is too far
            # for that arm, it passes the ring": the one arm the condition before it names, nearer
            # than any agent before (it had been the previous agent, or none)
            named = _arms_named_before(arg0, local, setup, p)
            if len(named) == 1:
                agent = next(iter(named))
            elif agent is not None and not _handles(agent, None, setup, p) and _handling(la.action, p):
                # "The camera identifies a ring. ... Then, it grasps the ring": no camera grasps; it
                # is the nearest arm before that can (it had been the camera arm), or any one
                agent = next(
                    (
                        m.norm
                        for m in reversed(history.mentions)
                        if m.role == "ARG0" and m.agentive and _handles(m.norm, None, setup, p)
                    ),
                    None,
                )
        elif (
            arg0 is not None
            and arg0.anaphoric
            and arg0.agentive
            and not la.passive
            and len(named := _arms_named_before(arg0, local, setup, p)) == 1
        ):
            # "If the ring is close to the first arm, this arm (that arm) reaches it": the one arm the
            # condition before it names, as for "it" above (it had been any arm)
            agent, agent_ref = next(iter(named)), arg0
        elif (
            arg0 is not None
            and arg0.anaphoric
            and arg0.agentive
            and not la.passive
            and _could_be(arg0, last_agent, setup, p)
        ):
            agent, agent_ref = last_agent, arg0  # "the same arm lifts it", "this gripper opens"
        elif (other := _the_other(arg0, last_agent, setup)) is not None and not la.passive:
            # "If ..., the first arm reaches it; otherwise, the other arm (the other one) reaches it":
            # the arm of the same kind as the one just named, when there is one (it had been any)
            agent, agent_ref = other, arg0
        else:
            res = resolve_agent(arg0, la.arg1, la.manner, setup, p)
            agent, agent_ref = res.agent, res.ref
            if res.unknown:
                extra["unknown_agent"] = True
            if res.ambiguous:
                extra["ambiguous_agent"] = True
                if res.candidates:
                    extra["agent_candidates"] = list(res.candidates)
        action = la.action
        if agent is None and action == "transfer" and la.source is not None and la.source.agentive:
            # "the ring is passed from the first arm to the second arm": the giver acts
            r_src = resolve_ref(la.source, setup, p)
            if r_src.agent is not None:
                agent, agent_ref = r_src.agent, la.source
                extra.pop("ambiguous_agent", None)
        elif action == "grasp" and la.source is not None and la.source.agentive and not extra.get("unknown_agent"):
            # "the first arm takes the ring from the second arm (the gripper)": the handover, which
            # the giver does (a gripper that two arms carry leaves the giver open); a receiver the
            # setup does not declare ("Arm 4 takes ...") stays the unknown agent of a grasp
            r_src = resolve_ref(la.source, setup, p)
            # "from arm 4", an arm the setup does not declare, names no giver
            if not r_src.unknown and (r_src.agent is None or r_src.agent != agent):
                action, agent, agent_ref = "transfer", r_src.agent, la.source
                extra["received_by"] = res.agent if res is not None else None
                for key in ("ambiguous_agent", "agent_candidates"):
                    extra.pop(key, None)
        elif (
            action == "grasp"
            and la.source is not None
            and la.source.pronoun
            and last_agent in setup.arm_ids
            and last_agent != agent
            and agent in setup.arm_ids
            and _handles(last_agent, None, setup, p)
        ):
            # "The first arm grasps the ring. ... the other arm takes the ring from it": "it" is the
            # arm before, the giver (it had been a grasp of a ring held already)
            action, agent, agent_ref = "transfer", last_agent, la.source
            extra["received_by"] = res.agent if res is not None else None
        handled = p.handling_senses.get(la.verb)
        if handled is not None and _handles(agent, arg0, setup, p):
            # "PSM-1 picks the ring if it is nearer": a gripper arm picks a thing up; it was a
            # select, which the planner gives the camera only
            action = handled
        # "Move the gripper that is closest to the point to it": the arm moved, which moves
        moved_arm = la.arg1 if action == "move" and la.arg1 is not None and la.arg1.agentive else None
        for who in (arg0, moved_arm):
            if who is None or not who.relative or who.pronoun:
                continue
            # "the arm that holds the ring moves it": what the relative clause names comes before *it*
            for rel in local.doc[who.token].rights:
                held = None
                if rel.dep_ in ("relcl", "acl"):
                    held = next((c for c in rel.children if c.dep_ == "dobj"), None)
                    # "the arm that is nearer to the point goes to it"
                    near = next((c for c in rel.children if c.dep_ == "acomp" and modifier_object(c) is not None), None)
                    held = modifier_object(near) if held is None and near is not None else held
                if held is None and modifier_phrase(rel):  # "the arm closest to the ring reaches it"
                    held = modifier_object(rel)
                if held is not None and held.pos_ in ("NOUN", "PROPN"):
                    r = noun_ref(local.doc, held, p, list(local.parsed.offsets), s.text)
                    seen = any(m.sentence == s.index and m.norm == r.norm for m in history.mentions)
                    if not r.agentive and not seen:  # once: joined verbs share the subject
                        history.add("ARG1", r.norm, False, s.index)
                        # and in this sentence a place too, before the places of the sentences
                        # before: "... picks a point on the free edge. The arm closest to the
                        # point moves to *it*" (the point, not the edge)
                        history.add("ARG1c", r.norm, False, s.index)
        obj: str | None = None
        obj_ref = la.arg1
        # right after the verb: not an emphatic "the first arm lifts the ring itself"
        reflexive = any(c.lower_ in _REFLEXIVES and c.i == la.token + 1 for c in local.doc[la.token].children)
        if reflexive or (obj_ref is not None and obj_ref.head in _REFLEXIVES):
            # "positions itself above the ring", "aligns itself with the peg": the arm moves there
            # (the parser may hang "itself" on the verb as an apposition, and take the ring for ARG1)
            action = "move"
            obj_ref = la.arg2 if obj_ref is None or obj_ref.head in _REFLEXIVES else obj_ref
        # "moves the second arm (the camera) to the ring": the moved arm acts, the destination is
        # the object; "Move the first arm 2 cm up": the arm moves, to no place named
        if (
            action == "move"
            and obj_ref is not None
            and (obj_ref.is_arm or obj_ref.instrument)
            and (la.arg2 is not None or agent is None)
            and (arg0 is None or not arg0.agentive or _own_tool(obj_ref, la.arg2, agent, setup, p))
        ):
            r2 = resolve_ref(obj_ref, setup, p)
            if agent is None:
                agent, agent_ref = r2.agent, obj_ref
                if r2.ambiguous:  # "Move the gripper to the ring": one of the gripper arms
                    extra["ambiguous_agent"] = True
                    if r2.candidates:
                        extra["agent_candidates"] = list(r2.candidates)
            obj_ref = la.arg2
        elif (
            action == "move"
            and obj_ref is not None
            and not obj_ref.agentive
            and not obj_ref.pronoun
            and la.arg2 is not None
            and (la.arg2.is_arm or la.arg2.instrument is not None and la.arg2.instrument not in p.sensing_instruments)
            and local.doc[la.arg2.token].head.lower_ in p.goal_preps
            and ((receiver := resolve_ref(la.arg2, setup, p).agent) not in (None, agent) or la.arg2.other)
        ):
            # "The first arm brings (moves, carries) the ring over to the second arm": the hand-over,
            # as "passes (gives) it to the second arm" is (it had been move(first_arm, ring), a move
            # to where the ring already was)
            action = "transfer"
            extra["received_by"] = receiver
        elif (
            action == "move"
            and la.verb in p.carrying_verbs
            and obj_ref is not None
            and not obj_ref.agentive
            and la.arg2 is not None
            and not la.arg2.agentive
            and local.doc[la.arg2.token].head.lower_ in p.goal_preps
        ):
            # "carries the ring to the target peg": the arm moves to the peg with it (it was
            # move(ring), a move to where the ring was); the ring stays what a later "it" names
            obj_ref = la.arg2
        elif (
            agent is None
            and action in ("open", "close")
            and obj_ref is not None
            and obj_ref.instrument
            and not obj_ref.is_arm
            and (arg0 is None or not arg0.agentive)
        ):
            # "Open the gripper of the first arm", "the surgeon closes the first gripper": the arm
            # that carries it acts (the gripper stays the object)
            r1 = resolve_ref(obj_ref, setup, p)
            if r1.agent is not None:
                agent, agent_ref = r1.agent, obj_ref
                extra.pop("ambiguous_agent", None)
                extra.pop("agent_candidates", None)
        elif (
            obj_ref is None and action in ("open", "close") and arg0 is not None and arg0.instrument and not arg0.is_arm
        ):
            obj_ref = arg0  # "the second gripper opens" = the arm opens its gripper
        elif (
            obj_ref is None
            and la.arg2 is None
            and action in ("open", "close")
            and agent is not None
            and (arm := setup.arm(agent)) is not None
            and any(p.instrument_class(i) == "gripper" for i in arm.instruments)
        ):
            # "Then, the first arm opens": an arm with a gripper opens its gripper (it was open(first_arm),
            # which no planner knows)
            obj = "gripper"
        elif obj_ref is None and not (action == "transfer" and la.arg2 is not None and la.arg2.agentive):
            # (an arm a thing goes to is who gets it: "perform a handover to the other arm" hands
            # over the domain's thing, below; it had been transfer(Agent, arm))
            obj_ref = la.arg2
        if la.loop:
            obj = "procedure"
            agent = None
        elif obj_ref is not None:
            if obj_ref.pronoun:
                role = "ARG1" if obj_ref is la.arg1 else "ARG2"
                exclude = {la.arg1.norm} if role == "ARG2" and la.arg1 is not None else set()
                if role == "ARG1" and la.arg2 is not None and not la.arg2.pronoun and not la.arg2.agentive:
                    # "If the peg is far, the first arm puts it on the peg": what is put there is
                    # not the place it is put (it was place(first_arm, peg))
                    exclude = {la.arg2.norm}
                if obj_ref.head in p.place_adverbs:
                    preferred = history.place(p.arriving_actions)  # "otherwise, PSM2 moves there"
                else:
                    # an otherwise mirrors its if-branch; "If the ring is visible, ... identifies it"
                    preferred = history.parallel(action, s.index) if la.otherwise and role == "ARG1" else None
                    if preferred is None and role == "ARG1" and action in p.perception_actions:
                        preferred = history.in_sentence("COND", s.index)
                    if preferred is None and role == "ARG1" and action in p.taking_actions:
                        preferred = history.in_sentence("DEST", s.index)
                for _ in range(3):
                    obj = (
                        preferred
                        or history.resolve(role, exclude=exclude, sentence=s.index, plural=obj_ref.plural)
                        or history.resolve("COND", exclude=exclude)
                        or history.resolve("DEST", exclude=exclude)
                        # "... is brought to the ring and closes on it": the place moved to
                        or (history.resolve("ARG2", exclude=exclude) if exclude and action == "grasp" else None)
                    )
                    if obj is None or action != "grasp" or p.instrument(obj) is None or obj in exclude:
                        break
                    # "the gripper is brought to the ring and closes on it": what a grasp takes is no
                    # gripper (the passive's gripper was the last thing named)
                    exclude, preferred = exclude | {obj}, None
                if obj is None:
                    extra["unresolved_pronoun"] = obj_ref.text
                    obj = obj_ref.norm
            elif obj_ref.agentive and obj_ref.is_arm:
                r1 = resolve_ref(obj_ref, setup, p)
                obj = r1.agent or obj_ref.norm
            elif (
                action in ("open", "close")
                and obj_ref.instrument is not None
                and p.instrument_class(obj_ref.instrument) == "gripper"
            ):
                obj = "gripper"  # "the grasper opens", "opens the pincers": its gripper
            else:
                obj = obj_ref.norm
        if la.proverb:
            # "the second arm does the same": the action before it, by this agent, on its object
            # (or on the one it names: "does the same with the needle")
            done = next((m for m in reversed(history.mentions) if m.role == "ACT"), None)
            if done is not None:
                action = done.verb
                obj = obj if obj_ref is not None else (done.norm or None)
        if arg0 is not None and arg0.pronoun and agent is None and not la.passive:
            if history.resolve("ARG0", agentive=True) is not None:
                # "The gripper lifts the tissue. Then, it releases it": as ambiguous as its antecedent
                extra["ambiguous_agent"] = True
            else:
                extra["unresolved_pronoun"] = arg0.text
        # conditions
        condition: ltl.Formula | None = None

        def resolved(c: LocalCondition) -> ltl.Formula:
            """The condition ``c`` resolved: as the sentence resolved it already, else ``trailing``."""
            f = resolved_conds.get(id(c))
            return trailing(c) if f is None else f

        def trailing(c: LocalCondition) -> ltl.Formula:
            # a clause after its verb ("reaches the ring if it is close", "holds the ring while the
            # second arm grasps it"): its pronouns may name the verb's own agent and object
            if obj is not None and obj_ref is not None and not obj_ref.pronoun:
                # its destination too: "PSM1 moves to the point if it is closer to PSM1"
                history.add("ARG1", obj, False, s.index)
            if agent is not None:
                history.add("ARG0", agent, True, s.index)
            f = ltl.substitute(_each_arm(c, setup, p), resolver(c))
            resolved_conds[id(c)] = f
            return f

        if la.condition is not None:
            condition = resolved(la.condition)
            if not (res is not None and res.collective and agent is None):
                # "if the target peg is out of reach, the arm hands the ring over": out of its reach,
                # ¬close_to(peg, Agent); kept for the otherwise and the other actions of the if
                condition = resolved_conds[id(la.condition)] = _relative_to(
                    condition, agent if agent is not None else ltl.Var("Agent"), setup, p
                )
            else:
                condition = ltl.map_atoms(
                    condition,
                    lambda a: ltl.Atom(a.name, tuple(ltl.Var("Agent") if t == _OTHER_ARM else t for t in a.args)),
                )
        nxt = la.next

        def before() -> ltl.Formula | None:
            """The condition this action answers: the sentence's last if before its verb (not its
            own), else the sentence before's."""
            prev = None
            for c in local.conditions:
                if c is not la.condition and c.start < la.verb_span[0] and c.marker in p.connector_phrases("condition"):
                    prev = resolved_conds.get(id(c), prev)
            return prev if prev is not None else last_condition

        restated = condition.operand if isinstance(condition, ltl.Not) else condition
        if isinstance(condition, ltl.Atom) and not condition.args and condition.name in p.completion_predicates:
            # "When done, the first arm opens": once the step before is done, a next (○)
            condition, nxt = None, True
        elif isinstance(restated, ltl.Atom) and not restated.args and restated.name in p.same_condition_words:
            # "If so, the first arm waits", "...; if it is not (if this is not the case), the
            # second arm reaches it": the condition before, again or negated
            prev = before()
            negate = restated is not condition
            if prev is None and (seen_goal := _seen_before(history, p)) is not None:
                # "The flap is lifted until the ROI can be seen. Failing that (If not), ...": with no
                # condition before, what the step before was for, the thing seen; its failing is
                # the thing not seen (after an if, it is the if's state still holding)
                outcome = la.condition is not None and la.condition.outcome
                prev, negate = seen_goal, negate != outcome
            if prev is not None:
                condition = (prev.operand if isinstance(prev, ltl.Not) else ltl.Not(prev)) if negate else prev
                if la.condition is not None:
                    # what a later "if so" ("if that fails too") restates: this, not the word "so"
                    resolved_conds[id(la.condition)] = condition
        if la.otherwise:
            # ("lifted until the ROI can be seen; otherwise, ...": with no condition before, the
            # thing seen, as for "if not")
            prev = before() or _seen_before(history, p)
            if prev is not None:
                neg = ltl.Not(prev)
                condition = neg if condition is None else ltl.And((neg, condition))
            else:
                extra["otherwise_without_if"] = True
        until = None
        if la.until is not None:
            until = resolved(la.until)
            for c in la.also_until:
                more = resolved(c)
                either = [g for f in (until, more) for g in (f.operands if isinstance(f, ltl.Or) else (f,))]
                until = ltl.Or(tuple(dict.fromkeys(either)))
            if la.loop and _finished(until, p):
                until = GOAL
        atom: ltl.Formula = action_atom(action, agent, obj, with_agent=not la.loop)
        team = res.candidates if res is not None and res.collective and agent is None else ()
        if team:
            extra["agents"] = list(team)
        if team:
            # a collective agent: each arm does the action, in the order the text names them (under
            # an until too: "both grippers lift the tissue until ..." was one gripper's lift, while
            # the planner says it cannot keep up two actions at once)
            atom = ltl.And(tuple(action_atom(action, a, obj) for a in team))
        if not team and obj is not None and la.arg1 is not None and la.arg1 is obj_ref and not la.loop:
            # "grasps the ring or the needle": one of the two; "grasps the ring and the needle":
            # both. Either way, not the first alone.
            others = [c.norm for c in la.arg1.conjuncts if not c.agentive and not c.pronoun and c.norm != obj]
            if others:
                extra["objects"] = [obj, *others]
                extra["objects_joined"] = "or" if la.arg1.alternative else "and"
                parts = tuple(action_atom(action, agent, o) for o in (obj, *others))
                atom = ltl.Or(parts) if la.arg1.alternative else ltl.And(parts)
        if "ARGM-NEG" in la.roles:
            # "does not release": the template says so (¬release), rather than the opposite
            atom = ltl.Not(atom)
        template = build_template(atom, condition, nxt, until, la.loop)
        if la.connectors:
            extra["connectors"] = [m for _r, m in la.connectors]
        if la.use_verb:
            extra["use_verb"] = la.use_verb
        if la.coordination:
            extra["coordination"] = la.coordination
        act = Action(
            verb=la.verb,
            action=action,
            agent=agent,
            object=obj,
            roles={k: span(v) for k, v in la.roles.items()},
            template=template,
            verb_span=span(la.verb_span),
            condition=condition,
            tense=la.tense,
            modal=la.modal,
            form=la.form,
            passive=la.passive,
            agent_span=ref_span(agent_ref) if agent_ref is not None else None,
            object_span=ref_span(obj_ref),
            extra=extra,
        )
        # co-reference memory
        if not la.loop:
            history.add("ACT", obj or "", False, s.index, verb=action)  # what "does the same" repeats
        if agent_ref is not None or agent is not None:
            history.add("ARG0", agent or (agent_ref.norm if agent_ref else "?"), True, s.index)
        if la.arg1 is not None and obj is not None and not la.loop and not (la.arg1.agentive and la.arg1.is_arm):
            plural_mention = la.arg1.plural or bool(la.arg1.conjuncts)
            in_if = la.condition is not None and la.condition.marker in ("if", "in case") and not la.otherwise
            if la.arg1 is obj_ref or not la.arg1.pronoun:  # "carries it to the peg": "it" is named before
                norm = obj if la.arg1 is obj_ref else la.arg1.norm
                history.add("ARG1", norm, False, s.index, plural_mention, action if in_if else "")
        if la.arg2 is not None and not la.arg2.agentive and not la.arg2.pronoun and action not in p.perception_actions:
            # (not "chooses a point on the flap": where the thing seen lies is no place a later
            # "goes to it" goes to; that was the flap)
            history.add("ARG2", la.arg2.norm, False, s.index)
            if la.arg1 is None and obj_ref is la.arg2 and obj is not None and not la.loop:
                # "moves to the ring": the place moved to, a later "grasps it" takes (coref.py)
                history.add("DEST", obj, False, s.index)
        if (
            arg0 is not None
            and (arg0.agentive or arg0.relative)
            and not arg0.pronoun
            and not la.passive
            and not la.loop
        ):
            # the nearest earlier subject is what a later "it" names: when it is an ambiguous alias
            # ("The gripper seizes the layer. Then, it lifts ..."), so is the pronoun; so is "that
            # arm" after "Whichever of the two arms is closer ..." (it had been the camera arm before)
            return act, last_condition, agent
        return act, last_condition, agent or last_agent


_UNCHANGED: Any = object()


def _could_be(ref: NounRef, arm_id: str | None, setup: Setup, profile: DomainProfile) -> bool:
    """Whether the arm ``arm_id`` fits ``ref`` ("the same gripper" is no camera arm, "that PSM" no ECM)."""
    arm = next((a for a in setup.arms if a.id == arm_id), None)
    if arm is None or (ref.instrument is not None and not carries(arm.instruments, ref.instrument, profile)):
        return False
    named = resolve_ref(ref, setup, profile)
    fits = (named.agent,) if named.agent is not None else named.candidates
    return not fits or arm.id in fits


def _stops_end_the_step_before(sentences: list[Sentence]) -> list[Sentence]:
    """ "Pull the flap upward. Stop when the ROI is visible.": the stop (read as "Wait until the ROI
    is visible", ``actions._stop_sentence``) ends the step before it, which goes on until then
    (``lift(Agent, flap) U visible(roi)``), as "...; stop when" does in one sentence. It had been a
    wait of its own (``wait(Agent) ← visible(roi)``), and the lift was done once. So does a stop
    that its condition opens ("As soon as the ROI is visible, it stops lifting"). Only a stop with
    no object that answers a step of the same arm (or of no arm named); a stop with no such step
    before it is a wait that its condition starts (``wait(Agent) ← ...``), as written."""
    out = list(sentences)
    for k, s in enumerate(out):
        if s.kind != "procedural" or len(s.actions) != 1:
            continue
        stop = s.actions[0]
        verb = _stop_verb(stop)
        # "It stops when C" (read as "waits until C"); "As soon as C, it stops (lifting)", "If C,
        # the arm stops": a stop that C starts
        inner = stop.template.operand if isinstance(stop.template, ltl.Next) else stop.template
        if verb is None:
            continue
        # ("Then, it stops when C": the then's next stays; an "as soon as" that opens it is the until's)
        nxt = isinstance(stop.template, ltl.Next) and isinstance(inner, ltl.Until)
        if isinstance(inner, ltl.Until):
            until = inner.right
        elif isinstance(inner, ltl.Implies) and stop.condition is not None:
            until = stop.condition
        else:
            continue
        before = out[k - 1] if k > 0 else None
        step = before.actions[-1] if before is not None and before.kind == "procedural" and before.actions else None
        ongoing = _until_of(step.template) if step is not None and "until" in step.operators else None
        if (
            ongoing is not None
            and step is not None
            and step.action not in ("wait", "repeat")
            and stop.agent in (None, step.agent)
        ):
            # "It lifts the flap until A or B. Stop as soon as A.": the stop says again when the
            # lift ends (its states joined to the until's; it had been a wait of its own, one more
            # step in the plan)
            said = ongoing.operands if isinstance(ongoing, ltl.Or) else (ongoing,)
            more = until.operands if isinstance(until, ltl.Or) else (until,)
            joined = (*said, *(f for f in more if f not in said))
            until = joined[0] if len(joined) == 1 else ltl.Or(joined)
            if until != ongoing:  # a state of its own ends the step before too
                assert before is not None
                ended_before = _with(step, template=_with_until(step.template, until))
                acts = (*before.actions[:-1], ended_before)
                out[k - 1] = _with(before, actions=acts, templates=tuple(a.template for a in acts))
        elif (
            step is not None
            and step.action == "repeat"
            and ongoing in (None, GOAL)
            and stop.agent is None
            and (stop.agent_span is None or stop.agent_span.text.lower() in ("we", "you"))
        ):
            # "... and we go back to step 1. Stop once the ROI is visible.": after a loop back, a
            # stop with no doer is the procedure's end, read as "The procedure is repeated until the
            # ROI is visible" (it had been a wait, one more step at the end of every plan)
            template = build_template(action_atom("repeat", None, "procedure", with_agent=False), until=until)
            ends = _with(stop, verb=verb, action="repeat", object="procedure", template=template, condition=None)
            out[k] = _with(s, actions=(ends,), templates=(template,))
            continue
        elif (
            before is None
            or step is None
            or step.action in ("wait", "repeat")
            or "until" in step.operators
            or stop.agent not in (None, step.agent)
        ):
            if not isinstance(inner, ltl.Until):
                continue  # a stop that its condition starts, as written
            template = build_template(action_atom("wait", stop.agent, None), condition=until, next_=nxt)
            waits = _with(stop, verb=verb, template=template, condition=until)
            out[k] = _with(s, actions=(waits,), templates=(template,))
            continue
        template = build_template(action_atom(step.action, step.agent, step.object), until=until, next_=nxt)
        assert before is not None and step is not None  # (both branches above saw them)
        ended = _with(
            stop,
            verb=verb,
            action=step.action,
            agent=step.agent,
            object=step.object,
            template=template,
            condition=None,
            extra={**stop.extra, "ends_step_of": before.index},
        )
        out[k] = _with(s, actions=(ended,), templates=(template,))
    return out


def _tie_breaks(sentences: list[Sentence], setup: Setup, profile: DomainProfile) -> list[Sentence]:
    """ "The arm that can reach the ring picks it up; if both can, the first arm does": who does the
    step before when both arms could. The step before (done by whichever arm can, ``grasp(Agent,
    ring)``) becomes the named arm's when the thing is close to both, and any arm's otherwise:
    ``grasp(Agent, ring) ← ¬(close_to(ring, first_arm) ∧ close_to(ring, second_arm))``, then
    ``grasp(first_arm, ring) ← close_to(ring, first_arm) ∧ close_to(ring, second_arm)``. It had been
    a second grasp, under a condition "both" that no planner knows."""
    hands = [a.id for a in setup.arms if _handles(a.id, None, setup, profile)]
    out = list(sentences)
    for k, s in enumerate(out):
        for i, tie in enumerate(s.actions):
            cond = tie.condition
            if (
                tie.agent is None
                or tie.object is None
                or len(hands) != 2
                or not (cond == ltl.Atom("both") or (isinstance(cond, ltl.And) and len(cond.operands) == 2))
            ):
                continue
            both = ltl.And(tuple(ltl.Atom("close_to", (tie.object, arm)) for arm in hands))
            if tie.condition not in (ltl.Atom("both"), both):
                continue
            if i > 0:
                where, j = k, i - 1
            elif k > 0 and out[k - 1].actions and out[k - 1].kind == "procedural":
                where, j = k - 1, len(out[k - 1].actions) - 1
            else:
                continue
            step = out[where].actions[j]
            if (step.action, step.object, step.agent, step.condition) != (tie.action, tie.object, None, None):
                continue
            nxt = isinstance(step.template, ltl.Next)
            atom = step.template.operand if isinstance(step.template, ltl.Next) else step.template
            if not isinstance(atom, ltl.Atom):
                continue
            named = _with(
                tie,
                template=build_template(action_atom(tie.action, tie.agent, tie.object), condition=both, next_=nxt),
                condition=both,
            )
            anyone = _with(
                step, template=build_template(atom, condition=ltl.Not(both), next_=nxt), condition=ltl.Not(both)
            )
            # each stays in the sentence that says it (the two conditions exclude each other)
            before = out[where]
            acts = (*before.actions[:j], anyone, *before.actions[j + 1 :])
            out[where] = _with(before, actions=acts, templates=tuple(a.template for a in acts))
            s = out[k]
            acts = (*s.actions[:i], named, *s.actions[i + 1 :])
            out[k] = _with(s, actions=acts, templates=tuple(a.template for a in acts))
            break
    return out


def _kept_on(sentences: list[Sentence]) -> list[Sentence]:
    """ "It pulls the tissue upwards, and it keeps pulling until ...": the verb said again with no
    object, until a state, is the step before going on until then (``lift(Agent, tissue) U ...``).
    It had been a step of its own, ``pull(Agent) U ...``, which no planner knows (the verb alone
    is no lift)."""
    out = list(sentences)
    for k, s in enumerate(out):
        acts = list(s.actions)
        for i in range(len(acts) - 1, 0, -1):
            a, prev = acts[i], acts[i - 1]
            until = _until_of(a.template)
            if (
                until is None
                or a.object is not None
                or a.condition is not None
                or "until" in prev.operators
                or prev.object is None
                or a.agent not in (None, prev.agent)
                or a.verb.split()[0] != prev.verb.split()[0]
            ):
                continue
            atom = action_atom(prev.action, prev.agent, prev.object)
            template = build_template(
                atom, condition=prev.condition, next_=isinstance(prev.template, ltl.Next), until=until
            )
            acts[i - 1 : i + 1] = [_with(prev, template=template, extra={**prev.extra, "kept_on": a.verb_span.start})]
        if len(acts) != len(s.actions):
            out[k] = _with(s, actions=tuple(acts), templates=tuple(x.template for x in acts))
    return out


_OTHER_WORD = re.compile(r"\b(?:other|another)\b", re.IGNORECASE)


def _handovers(sentences: list[Sentence]) -> list[Sentence]:
    """ "The second arm takes the ring and the first arm lets go of it (opens its gripper)": a grasp
    by one arm, then the release by another, is the hand-over of the thing, which the arm that lets
    go does (``transfer(first_arm, ring)``, as "the first arm hands the ring to the second arm"). It
    had been a grasp of a thing already held, which no planner can do, then a release."""
    out = list(sentences)
    for k, s in enumerate(out):
        if len(s.actions) < 2 or all(a.action != "grasp" for a in s.actions[:-1]):
            continue
        acts = list(s.actions)
        for i in range(len(acts) - 2, -1, -1):
            take, let_go = acts[i], acts[i + 1]
            if (
                take.action != "grasp"
                or let_go.action not in ("release", "open")
                or take.agent == let_go.agent
                and take.agent is not None
                or take.object is None
                or let_go.object not in (take.object, None, "gripper")
                or take.condition != let_go.condition
            ):
                continue
            # (a receiver named, or "the other arm": the one that does not hold it)
            if take.agent is None and not (
                take.agent_span is not None and _OTHER_WORD.search(take.agent_span.text) is not None
            ):
                continue
            template = build_template(
                action_atom("transfer", let_go.agent, take.object),
                condition=take.condition,
                next_=isinstance(take.template, ltl.Next),
            )
            # the giver's phrase is the doer's; the receiver's stays in received_by
            doubt = ("ambiguous_agent", "agent_candidates")
            extra = {key: val for key, val in take.extra.items() if key not in doubt}
            extra.update({key: val for key, val in let_go.extra.items() if key in doubt})
            roles = dict(take.roles)
            if let_go.agent_span is not None:
                roles["ARG0"] = let_go.agent_span
            acts[i : i + 2] = [
                _with(
                    take,
                    action="transfer",
                    agent=let_go.agent,
                    agent_span=let_go.agent_span,
                    roles=roles,
                    template=template,
                    extra={**extra, "received_by": take.agent, "let_go": let_go.verb_span.start},
                )
            ]
        if len(acts) != len(s.actions):
            out[k] = _with(s, actions=tuple(acts), templates=tuple(x.template for x in acts))
    return out


def _done_first_steps(sentences: list[Sentence], profile: DomainProfile) -> list[Sentence]:
    """ "After grasping the ring, the gripper extracts it" where the step before is no grasp: the
    grasp is a step of its own, before the extract (``actions.done_first``). The clause had been
    dropped as a time clause, so the ring was never grasped and no plan was found; when the step
    before is that action ("The first arm reaches the point. After reaching it, ..."), the clause
    only says when, as before. Only on the sentence's own object ("it", or the same noun), by the
    sentence's doer."""
    out = list(sentences)
    last: str | None = None
    for k, s in enumerate(out):
        if s.kind != "procedural" or not s.actions:
            continue
        first = done_first(s.text, profile)
        main = s.actions[0]
        if (
            first is not None
            and first.action != last
            and first.action != main.action
            and main.object is not None
            and first.head in (None, main.object)
            and first.action not in ("wait", "repeat")
        ):
            template = build_template(action_atom(first.action, main.agent, main.object))
            done = _with(
                main,
                verb=first.verb,
                action=first.action,
                template=template,
                condition=None,
                verb_span=Span(first.verb, s.start + first.start, s.start + first.end),
                roles={},
                tense="present",
                form="finite",
                modal=None,
                passive=False,
                extra={"done_first": True},
            )
            acts = (done, *s.actions)
            out[k] = _with(s, actions=acts, templates=tuple(a.template for a in acts))
        last = out[k].actions[-1].action
    return out


def _with_until(f: ltl.Formula, until: ltl.Formula) -> ltl.Formula:
    """The until template ``f`` (under a next or a condition, too) ending at ``until`` instead."""
    match f:
        case ltl.Next(o):
            return ltl.Next(_with_until(o, until))
        case ltl.Implies(a, c):
            return ltl.Implies(a, _with_until(c, until))
        case ltl.Until(left, _):
            return ltl.Until(left, until)
    return f


def _until_of(f: ltl.Formula) -> ltl.Formula | None:
    """The state that ends an until template (under a next or a condition, too), or None."""
    match f:
        case ltl.Next(o) | ltl.Implies(_, o):
            return _until_of(o)
        case ltl.Until(_, right):
            return right
    return None


def _stop_verb(a: Action) -> str | None:
    """The verb of a stop with no object ("stops", "halts"), which the parser read as a wait; None
    for any other action."""
    verb = stop_lemma(a.verb_span.text)
    return verb if a.action == "wait" and a.object is None else None


def _goes_on_with_its_object(sentences: list[Sentence]) -> list[Sentence]:
    """ "The first arm lifts the flap. It keeps lifting until the ROI is visible.": a step with no
    object right after the same action of the same arm (or of no arm named) goes on with that
    action's object (it had been ``lift(first_arm) U visible(roi)``, a lift of nothing)."""
    out = list(sentences)
    for k in range(1, len(out)):
        s, before = out[k], out[k - 1]
        if s.kind != "procedural" or len(s.actions) != 1 or before.kind != "procedural" or not before.actions:
            continue
        a, step = s.actions[0], before.actions[-1]
        if (
            a.object is not None
            or "ARG1" in a.roles
            or step.object is None
            or a.action != step.action
            or a.agent not in (None, step.agent)
        ):
            continue
        template = ltl.map_atoms(a.template, functools.partial(_with_object, a.action, a.agent, step.object))
        carried = _with(a, object=step.object, template=template)
        out[k] = _with(s, actions=(carried,), templates=(template,))
    return out


def _with_object(action: str, agent: str | None, obj: str, atom: ltl.Atom) -> ltl.Formula:
    """``atom`` with ``obj`` as its object when it is ``action`` of no object."""
    return action_atom(action, agent, obj) if atom.name == action and len(atom.args) == 1 else atom


def _no_stop_beside_a_repeat(sentences: list[Sentence]) -> list[Sentence]:
    """ "If a ring is not on its target peg, go to state 1; otherwise stop.": the stop is where the
    repeat ends, which its end (the procedure's goal, or its until) already says. It had been a wait
    of its own, ``wait(Agent) ← on(ring, peg)``, a plan step after the last ring."""
    out = list(sentences)
    for k, s in enumerate(out):
        if s.kind != "procedural" or not any(a.action == "repeat" for a in s.actions):
            continue
        kept = [a for a in s.actions if a.condition is None or _stop_verb(a) is None]
        if len(kept) < len(s.actions):
            out[k] = _with(s, actions=tuple(kept), templates=tuple(a.template for a in kept))
    return out


def _handling(action: str, profile: DomainProfile) -> bool:
    """Whether ``action`` handles a thing (grasp, place, lift ...): not seeing it, moving or waiting,
    which an arm with a camera does too."""
    return action not in profile.perception_actions | profile.motion_actions and action != "wait"


def _handles(agent: str | None, arg0: NounRef | None, setup: Setup, profile: DomainProfile) -> bool:
    """Whether the doer sees nothing, and so handles what it picks: its arm (or, of no arm, the
    instrument the subject names, "the gripper") carries no camera."""
    arm = next((a for a in setup.arms if a.id == agent), None)
    kinds = arm.instruments if arm is not None else (arg0.instrument,) if arg0 is not None and arg0.instrument else ()
    return bool(kinds) and not any(carries(kinds, k, profile) for k in profile.sensing_instruments)


def _seen_before(history: CorefHistory, p: DomainProfile) -> ltl.Formula | None:
    """The nearest state of a thing seen that a condition or an until named before
    ("visible(roi)" of "... until the region of interest can be seen"), or None."""
    seeing = set(p.view_nouns.values())
    m = next((m for m in reversed(history.mentions) if m.role == "COND" and m.verb in seeing), None)
    return ltl.Atom(m.verb, (m.norm,)) if m is not None else None


def _the_other(ref: NounRef | None, named: str | None, setup: Setup) -> str | None:
    """The arm "the other arm" ("the other one", "the other gripper") names after ``named``: the one
    other arm with the same instruments, or None (no arm named before, or several others)."""
    if ref is None or not ref.other or ref.pronoun or not (ref.agentive or ref.head == "one") or ref.every:
        return None
    before = setup.arm(named) if named is not None else None
    if before is None:
        return None
    kind = ref.instrument
    others = [
        a.id
        for a in setup.arms
        if a.id != before.id and a.instruments == before.instruments and (kind is None or kind in a.instruments)
    ]
    return others[0] if len(others) == 1 else None


# the arm other than the step's, in a condition ("closer to the other arm"), until _relative_to reads it
_OTHER_ARM = ltl.Var("OtherArm")


def _relative_to(f: ltl.Formula, arm: ltl.Term, setup: Setup, profile: DomainProfile) -> ltl.Formula:
    """``f`` with ``arm`` as the arm of every relation to an arm that names none (``close_to(peg)``
    of "the target peg is out of reach", "far away", "unreachable": ``close_to(peg, arm)``)."""
    arms = {a.id for a in setup.arms}

    def fill(a: ltl.Atom) -> ltl.Formula:
        thing = a.args[0] if len(a.args) == 1 else None
        if a.name in profile.arm_relative_predicates and isinstance(thing, str) and thing not in arms:
            return ltl.Atom(a.name, (thing, arm))
        if _OTHER_ARM in a.args:
            # "if the target peg is closer to the other arm": not close to this step's arm
            # (it had been close_to(peg, Agent), the arm that acts)
            return ltl.Not(ltl.Atom(a.name, tuple(arm if t == _OTHER_ARM else t for t in a.args)))
        return a

    return ltl.map_atoms(f, fill)


def _purpose_objects(doc: Any) -> list[Any]:
    """The objects of a purpose that opens the sentence ("To move a ring, ..."): no step of its own,
    but what a pronoun after it names; so is the thing of a "for each" that opens it ("For every
    ring, the camera identifies it", read "Repeat for every ring; ...")."""
    found = [
        c
        for t in doc
        if t.dep_ == "advcl" and t.tag_ == "VB" and t.left_edge.i == 0 and doc[0].lower_ == "to"
        for c in t.children
        if c.dep_ == "dobj" and c.pos_ in ("NOUN", "PROPN")
    ]
    if len(doc) > 2 and doc[0].lower_ == "repeat" and doc[1].lower_ == "for":
        found += [c for c in doc[1].children if c.dep_ == "pobj" and c.pos_ in ("NOUN", "PROPN")]
    return found


# "Try to expose the region of interest as follows.", "Proceed as follows:", "For each ring, the robot
# does the following.", "The following steps are carried out:": the title of the steps that follow,
# no step of its own (it had been retract(roi), move(Agent), do(Agent, following))
_ANNOUNCES = re.compile(
    r"\b(?:as follows|in the following (?:way|manner|steps|order)"
    r"|(?:do|does|perform|performs|carry out|carries out|execute|executes) the following(?: steps| actions)?"
    r"|the following (?:steps|actions) are (?:done|performed|carried out|executed|taken))"
    r"(?:,? for (?:each|every|all)\b[^.:;]*)?\s*[.:]?\s*$",
    re.IGNORECASE,
)
_NO_THING = frozenset({"nothing", "none", "anything", "something", "everything"})


def _depending_on(doc: Any) -> list[Any]:
    """The thing a heading "Depending on the target peg:" ("Depending on where the ring is:",
    "Depending on whether the ring is on a peg:") is about: what the "it" of the items under it
    names, as in "if it is close to the gripper"."""
    if len(doc) < 3 or doc[0].lower_ != "depending" or doc[1].lower_ != "on":
        return []
    noun = next((t for t in doc[2:] if t.pos_ in ("NOUN", "PROPN") and t.dep_ != "compound"), None)
    return [noun] if noun is not None else []


def _opens_with_condition(doc: Any, p: DomainProfile) -> bool:
    """The sentence opens with a condition's connector ("if", "in case", "otherwise", "when")."""
    words = " ".join(t.lower_ for t in doc[:3])
    return any(words == c or words.startswith(c + " ") for c in p.connector_phrases("condition")) or (
        len(doc) > 0 and doc[0].lower_ in ("otherwise", "else")
    )


def _has_if_branch(local: SentenceLocal) -> bool:
    """The sentence has an if-branch of its own (not only an otherwise answering an earlier one)."""
    return any(la.condition is not None and not la.otherwise for la in local.actions)


def _finished(f: ltl.Formula, p: DomainProfile) -> bool:
    """A repeat's end that says the work is over, not how: "until the task is complete", "until all
    rings are done", "until no rings remain" (are left). Read as the goal; "until all rings are on
    their pegs" keeps its own atom."""
    if isinstance(f, ltl.Atom):
        # ("until the goal is reached (met, achieved)": the goal itself; it had been reached(goal))
        return f.name in p.completion_predicates or f.args in (("goal",), ("objective",))
    return (
        isinstance(f, ltl.Not)
        and isinstance(f.operand, ltl.Atom)
        and f.operand.name in p.remaining_predicates
        and len(f.operand.args) == 1
    )


def _each_arm(cond: LocalCondition, setup: Setup, profile: DomainProfile) -> ltl.Formula:
    """The condition with one atom for each arm of a collective phrase ("if both arms are free":
    ``¬held(first_arm) ∧ ¬held(second_arm)``, was ``¬held(Agent)``, some arm); a negation goes to
    each, and covers a collective object (¬(A ∧ B) = ¬A ∨ ¬B), as in :mod:`core.conditions`."""

    def expand(f: ltl.Formula) -> ltl.Formula:
        match f:
            case ltl.Not(ltl.Atom() as a) | (ltl.Atom() as a):
                negated = isinstance(f, ltl.Not)
                for k, arg in enumerate(a.args):
                    if not (isinstance(arg, str) and arg.startswith("#")):
                        continue
                    ref = cond.refs[int(arg[1:])]
                    res = resolve_ref(ref, setup, profile) if ref.agentive else None
                    if res is None or not res.collective or len(res.candidates) < 2:
                        continue
                    parts = []
                    for arm in res.candidates:
                        part: ltl.Formula = ltl.Atom(a.name, (*a.args[:k], arm, *a.args[k + 1 :]))
                        parts.append(ltl.Not(part) if negated else part)
                    return ltl.Or(tuple(parts)) if negated and k > 0 else ltl.And(tuple(parts))
                return f
            case ltl.And(os):
                return ltl.And(tuple(expand(o) for o in os))
            case ltl.Or(os):
                return ltl.Or(tuple(expand(o) for o in os))
        return f

    return expand(cond.formula)


def _copular(local: SentenceLocal) -> bool:
    """No action, and every main verb is a copula ("The wound edges are close together", "The ring
    is red"): the sentence states how things are, however sure the classifier is that it is a step."""
    if local.actions:
        return False
    roots = [t for t in local.doc if t.dep_ == "ROOT"]
    return bool(roots) and all(t.lemma_ == "be" for t in roots)


def _arms_named_before(ref: NounRef, local: SentenceLocal, setup: Setup, p: DomainProfile) -> set[str]:
    """The arms that the sentence's conditions before ``ref`` name ("If the ring is close to the
    first arm, it ..." names the first arm)."""
    return {
        res.agent
        for c in local.conditions
        if c.end <= ref.start
        for r in c.refs
        if r.agentive and not r.pronoun
        for res in [resolve_ref(r, setup, p)]
        if res.agent is not None
    }


def _contextual(local: SentenceLocal) -> bool:
    """Whether the sentence's document-level result depends on earlier sentences (pronouns,
    otherwise, "does the same", "the same arm")."""
    cached = local.extra.get("contextual")
    if cached is None:
        cached = any(
            a.otherwise
            or a.proverb
            or (a.arg0 is not None and a.arg0.anaphoric)
            or any(r is not None and r.pronoun for r in (a.arg0, a.arg1, a.arg2))
            for a in local.actions
        ) or any(r.pronoun for c in local.conditions for r in c.refs)
        local.extra["contextual"] = cached
    return bool(cached)


_REFLEXIVES = frozenset({"itself", "themselves"})

_default: Analyzer | None = None
_default_lock = threading.Lock()


def default_analyzer() -> Analyzer:
    global _default
    with _default_lock:
        if _default is None:
            _default = Analyzer()
        return _default


def analyze(text: str, path: str | None = None) -> DocumentResult:
    """Analyse with the module-level default :class:`Analyzer` (lazy model load, thread-safe)."""
    return default_analyzer().analyze(text, path)
