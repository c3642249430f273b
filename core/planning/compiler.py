"""The template compiler: LTL templates of a procedure text become time-indexed ASP rules.

Each template is normalised into one flow step: an action ``name(agent, word)`` (agent None when
the text leaves it open: the lifted ``Agent``), an optional condition (``→``/``←``, with ``¬`` from
*otherwise*), ``○`` (follows the previous step, the default order of the text), and an optional
``U`` condition (the action repeats until it holds). ``repeat(procedure) U C`` is the loop: the
flow restarts until C holds. The rules it writes are run by ``flow.lp`` over the domain
knowledge (``peg.lp``, ``tissue.lp``). Every rule carries the index of its sentence, so each plan
step can point back to the text.

Atoms the domain gives no meaning to are reported as :class:`Problem` (sentence, offsets,
message) so that the checker and the editor can show them where they were written.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from functools import cache, lru_cache
from pathlib import Path

import clingo

from core import ltl
from core.planning.scenario import CAMERA_ARM, GRIPPER_ARMS
from core.templates import GOAL
from core.types import DocumentResult

HERE = Path(__file__).parent
TASKS = ("peg", "tissue")
KNOWN_ARMS = ("first_arm", "second_arm", "third_arm")
AGENTS = (*GRIPPER_ARMS, CAMERA_ARM)  # who may do an action whose agent the text leaves open
LOOP_ACTIONS = frozenset({"repeat"})
AGENT_VAR = "A"


@dataclass(frozen=True)
class Problem:
    """A template the planner cannot use, at the sentence that produced it."""

    sentence: int | None
    start: int | None
    end: int | None
    message: str
    atom: str = ""

    def to_json(self) -> dict[str, object]:
        return {"sentence": self.sentence, "start": self.start, "end": self.end, "message": self.message}


@dataclass(frozen=True)
class FlowTemplate:
    index: int  # position in the flow
    sentence: int | None
    action: str
    agent: str | None  # None: lifted (any arm that can)
    word: str  # the object word ("ring", "peg", "home", ...)
    guard: ltl.Formula | None
    until: ltl.Formula | None
    next: bool
    source: ltl.Formula


@dataclass(frozen=True)
class Loop:
    sentence: int | None
    condition: ltl.Formula | None  # None: "the procedure is repeated" -> until the goal


@dataclass(frozen=True)
class CompiledProgram:
    task: str
    flow: tuple[FlowTemplate, ...]
    loop: Loop | None
    rules: tuple[str, ...]  # the generated ASP, one rule or fact per entry, in flow order
    problems: tuple[Problem, ...] = ()
    asp: str = ""  # rules and tables with #program parts and sentence comments
    tables: tuple[str, ...] = ()  # time-independent facts derived from the templates (see flow.lp)
    features: frozenset[str] = frozenset()  # what of flow.lp the text uses (its `%only` marks)
    meta: dict[str, str] = field(default_factory=dict, compare=False)

    @property
    def ok(self) -> bool:
        return not self.problems


@dataclass(frozen=True)
class DomainVocabulary:
    knows: frozenset[tuple[str, str]]  # (action, word)
    defines: frozenset[str]  # condition signatures, e.g. "close_to(ring,arm)"
    defines_all: frozenset[str]
    # (action, word, implied word): doing the action on the word does it on the implied one too
    entails: frozenset[tuple[str, str, str]] = frozenset()
    # (action, word, domain action): the text's action on the word is that action of the domain
    means: frozenset[tuple[str, str, str]] = frozenset()
    # (word, the domain's word for the same thing): "the flap" is the tissue of tissue retraction
    synonyms: frozenset[tuple[str, str]] = frozenset()
    # (action, word, where): an arm asked to do it where it is not goes there first ("A1 grasps it"
    # with no reach before it), when the text never sends an arm there itself (no ``arrives``
    # template of that word): the domain's rules marked ``%only approach_<where>``
    approaches: frozenset[tuple[str, str, str]] = frozenset()
    arrives: frozenset[tuple[str, str]] = frozenset()
    # (word, another word of the domain): what the word names as the object of an action the domain
    # knows only on that other word ("reaches the site": the grasp point, not the ROI)
    object_synonyms: frozenset[tuple[str, str]] = frozenset()


def domain_path(task: str) -> Path:
    return HERE / f"{task}.lp"


@cache
def vocabulary(task: str) -> DomainVocabulary:
    """The actions and condition atoms the domain file gives a meaning to (its knows/defines facts)."""
    ctl = clingo.Control(["--warn=none"])
    text = domain_path(task).read_text(encoding="utf-8")
    base = text.split("#program base.", 1)[1].split("#program", 1)[0]
    ctl.add("base", [], base)
    ctl.ground([("base", [])])
    knows: set[tuple[str, str]] = set()
    defines: set[str] = set()
    defines_all: set[str] = set()
    entails: set[tuple[str, str, str]] = set()
    means: set[tuple[str, str, str]] = set()
    synonyms: set[tuple[str, str]] = set()
    approaches: set[tuple[str, str, str]] = set()
    arrives: set[tuple[str, str]] = set()
    object_synonyms: set[tuple[str, str]] = set()
    for a in ctl.symbolic_atoms:
        s = a.symbol
        if s.name == "knows" and len(s.arguments) == 2:
            knows.add((str(s.arguments[0]), str(s.arguments[1])))
        elif s.name == "defines":
            defines.add(str(s.arguments[0]))
        elif s.name == "defines_all":
            defines_all.add(str(s.arguments[0]))
        elif s.name == "entails" and len(s.arguments) == 3:
            action, word, implied = (str(x) for x in s.arguments)
            entails.add((action, word, implied))
        elif s.name == "means" and len(s.arguments) == 3:
            action, word, domain_action = (str(x) for x in s.arguments)
            means.add((action, word, domain_action))
        elif s.name == "synonym" and len(s.arguments) == 2:
            synonyms.add((str(s.arguments[0]), str(s.arguments[1])))
        elif s.name == "approaches" and len(s.arguments) == 3:
            action, word, where = (str(x) for x in s.arguments)
            approaches.add((action, word, where))
        elif s.name == "arrives" and len(s.arguments) == 2:
            arrives.add((str(s.arguments[0]), str(s.arguments[1])))
        elif s.name == "object_synonym" and len(s.arguments) == 2:
            object_synonyms.add((str(s.arguments[0]), str(s.arguments[1])))
    return DomainVocabulary(
        frozenset(knows),
        frozenset(defines),
        frozenset(defines_all),
        frozenset(entails),
        frozenset(means),
        frozenset(synonyms),
        frozenset(approaches),
        frozenset(arrives),
        frozenset(object_synonyms),
    )


_IDENT = re.compile(r"[^a-z0-9_]+")


def constant(word: str) -> str:
    """A word as an ASP constant: lower case, non-word characters to ``_``."""
    c = _IDENT.sub("_", word.strip().lower()).strip("_") or "none"
    return c if c[0].isalpha() else f"w_{c}"


def _is_agent(t: ltl.Term, arms: frozenset[str]) -> bool:
    return isinstance(t, ltl.Var) or t in arms


def _term(t: ltl.Term, agent: str | None) -> str:
    if isinstance(t, ltl.Var):
        return agent if agent is not None else AGENT_VAR
    return constant(t)


def _signature(a: ltl.Atom, arms: frozenset[str]) -> str:
    if not a.args:
        return constant(a.name)
    inner = ",".join("arm" if _is_agent(t, arms) else constant(str(t)) for t in a.args)
    return f"{constant(a.name)}({inner})"


def _has_var(f: ltl.Formula) -> bool:
    return any(isinstance(t, ltl.Var) for a in ltl.atoms(f) for t in a.args)


def _conj(a: ltl.Formula | None, b: ltl.Formula) -> ltl.Formula:
    return b if a is None else ltl.And((a, b))


def templates_of(doc: DocumentResult) -> list[tuple[int, ltl.Formula]]:
    """The templates of the procedural sentences, with their sentence index, in text order."""
    return [(s.index, t) for s in doc.sentences if s.kind == "procedural" for t in s.templates]


class _Builder:
    def __init__(self, task: str, arms: frozenset[str], spans: dict[int, tuple[int, int]]):
        self.task = task
        self.arms = arms
        self.spans = spans
        self.vocab = vocabulary(task)
        self.flow: list[FlowTemplate] = []
        self.loop: Loop | None = None
        self.problems: list[Problem] = []
        self._past_otherwise: dict[int, int] = {}

    def problem(self, sentence: int | None, message: str, atom: str = "") -> None:
        start, end = self.spans.get(sentence, (None, None)) if sentence is not None else (None, None)
        p = Problem(sentence, start, end, message, atom)
        if p not in self.problems:
            self.problems.append(p)

    # -- normalisation: one formula -> flow templates
    def add(self, sentence: int | None, f: ltl.Formula) -> None:
        words = dict(self.vocab.synonyms)
        objects = dict(self.vocab.object_synonyms)
        knows = self.vocab.knows

        def domain_words(a: ltl.Atom) -> ltl.Atom:
            args = [words.get(t, t) if isinstance(t, str) else t for t in a.args]
            last = a.args[-1] if a.args else None
            if isinstance(last, str) and last in objects:
                name, alt = constant(a.name), objects[last]
                if (name, constant(str(args[-1]))) not in knows and (name, alt) in knows:
                    args[-1] = alt  # "reaches the site": the point (a site that becomes visible is the ROI)
            return ltl.Atom(a.name, tuple(args))

        self._walk(sentence, ltl.map_atoms(f, domain_words) if words or objects else f, f, None, False)

    def _walk(self, s: int | None, f: ltl.Formula, source: ltl.Formula, guard: ltl.Formula | None, nxt: bool) -> None:
        match f:
            case ltl.Next(o):
                self._walk(s, o, source, guard, True)
            case ltl.Always(o) | ltl.Eventually(o):
                self._walk(s, o, source, guard, nxt)
            case ltl.Implies(a, c):
                self._walk(s, c, source, _conj(guard, a), nxt)
            case ltl.And(os):
                for o in os:
                    if not self._entailed(o, os):
                        self._walk(s, o, source, guard, nxt)
            case ltl.Until(ltl.Atom(name), right) if name in LOOP_ACTIONS:
                # "the procedure is repeated" (no until), "do this for all rings": until the goal,
                # which each domain defines (goal/1), not a condition atom of the text
                self._loop(s, None if right == GOAL else right)
            case ltl.Until(left, right):
                if isinstance(left, ltl.Atom):
                    self._action(s, left, source, guard, right, nxt)
                else:
                    self.problem(
                        s,
                        f"the planner cannot repeat `{ltl.unicode(left)}`: only a single action can go on until a condition",
                        ltl.unicode(f),
                    )
            case ltl.Atom(name) if name in LOOP_ACTIONS:
                self._loop(s, None)
            case ltl.Atom():
                self._action(s, f, source, guard, None, nxt)
            case ltl.Or(_):
                self.problem(
                    s,
                    f"the planner cannot choose between alternative actions `{ltl.unicode(f)}`; write one action per clause",
                    ltl.unicode(f),
                )
            case _:
                self.problem(s, f"the planner cannot execute `{ltl.unicode(f)}`", ltl.unicode(f))

    def _entailed(self, f: ltl.Formula, conjuncts: tuple[ltl.Formula, ...]) -> bool:
        """``f`` is done by another action of the same conjunction, by the domain's entails/3: in peg
        transfer, identifying a ring identifies its target peg ("identifies a ring and its target peg")."""
        if not isinstance(f, ltl.Atom) or not f.args:
            return False
        implied = constant(str(f.args[-1]))
        return any(
            isinstance(g, ltl.Atom)
            and g.name == f.name
            and g.args[:-1] == f.args[:-1]
            and (constant(g.name), constant(str(g.args[-1])), implied) in self.vocab.entails
            for g in conjuncts
        )

    def drop_restart_step(self) -> None:
        """ "The camera looks for the next ring, and the procedure is repeated": a last step that is
        the procedure's first step, said again just before the loop restarts it, is that restart.
        Kept, it was done twice a round, and once more after the last ring, when there was no ring
        left to find (no plan)."""
        if self.loop is None or len(self.flow) < 2:
            return
        first, last = self.flow[0], self.flow[-1]
        if (
            (last.action, last.agent, last.word, last.guard, last.until)
            == (first.action, first.agent, first.word, first.guard, first.until)
            and last.sentence != first.sentence
            and (self.loop.sentence is None or last.sentence is None or self.loop.sentence >= last.sentence)
        ):
            self.flow.pop()

    def _loop(self, s: int | None, cond: ltl.Formula | None) -> None:
        if cond is not None:
            self._check_condition(s, cond, loop=True)
        if self.loop is None:
            self.loop = Loop(s, cond)

    def _action(
        self,
        s: int | None,
        a: ltl.Atom,
        source: ltl.Formula,
        guard: ltl.Formula | None,
        until: ltl.Formula | None,
        nxt: bool,
    ) -> None:
        args = list(a.args)
        agent: str | None = None
        if args and _is_agent(args[0], self.arms):
            first = args.pop(0)
            agent = None if isinstance(first, ltl.Var) else str(first)
        word = constant(str(args[0])) if args else "none"
        name = constant(a.name)
        if agent is not None and agent not in KNOWN_ARMS:
            self.problem(
                s, f"the scenario has no `{agent}`: the robot's arms are {', '.join(KNOWN_ARMS)}", ltl.unicode(a)
            )
            return
        if not args and (name, word) not in self.vocab.knows:
            # "... and lets go", "the gripper opens": an action with no object is done to the one
            # thing the domain does it to (release the ring in the peg task, the tissue in retraction)
            only = sorted(w for n, w in self.vocab.knows if n == name)
            word = only[0] if len(only) == 1 else word
        if (name, word) not in self.vocab.knows:
            # "pulls the tissue toward the centre": the domain says which of its actions that is
            name = next(
                (
                    m
                    for (n, w, m) in sorted(self.vocab.means)
                    if (n, w) == (name, word) and (m, word) in self.vocab.knows
                ),
                name,
            )
        if (name, word) not in self.vocab.knows and any(
            # (or in the step just before: "The camera finds a ring. It also finds that peg.")
            (ft.sentence == s or ft is self.flow[-1])
            and ft.agent == agent
            and ft.guard == guard
            and ft.action == name
            and (ft.action, ft.word, word) in self.vocab.entails
            for ft in self.flow
        ):
            # "the camera selects a ring and identifies its target peg": the ring's identify (its
            # select) already identified the peg, as in "identifies a ring and its target peg"
            # (it had been an action the planner did not know, when said in a sentence of its own)
            return
        if (name, word) not in self.vocab.knows:
            shown = f"{name}({word})" if args else name
            known = sorted(n for n, w in self.vocab.knows if w == word)
            hint = f" (what it does with a {word}: {', '.join(known)})" if known and args else ""
            self.problem(s, f"the planner does not know how to `{shown}` in the {self.task} task{hint}", shown)
            return
        for cond in (guard, until):
            if cond is not None:
                self._check_condition(s, cond, loop=False)
        self.flow.append(FlowTemplate(len(self.flow), s, name, agent, word, guard, until, nxt, source))

    def _check_condition(self, s: int | None, cond: ltl.Formula, loop: bool) -> None:
        for atom in ltl.atoms(cond):
            sig = _signature(atom, self.arms)
            if sig in self.vocab.defines or (loop and sig in self.vocab.defines_all):
                continue
            # what it does know, of this predicate or else (when that is a short list) of this thing:
            # "visible(board)" -> visible(roi), "out(peg, reach)" -> close_to(peg, arm)
            known = sorted(self.vocab.defines | self.vocab.defines_all)
            pred = constant(atom.name)
            thing = constant(str(atom.args[0])) if atom.args and not _is_agent(atom.args[0], self.arms) else None
            near = [d for d in known if d.startswith(f"{pred}(")]
            of_thing = [d for d in known if thing and d.split("(")[-1].split(",")[0].rstrip(")") == thing]
            near = near or (of_thing if len(of_thing) <= 3 else [])
            hint = f" (it knows {', '.join(dict.fromkeys(d.replace(',', ', ') for d in near))})" if near else ""
            self.problem(s, f"the planner does not know what `{ltl.unicode(atom)}` means{hint}", ltl.unicode(atom))

    # -- rules
    def rules(self) -> tuple[list[str], list[str], list[str], set[str]]:
        """(facts for base, rules for decide(t), tables for base, the flow features used)"""
        base: list[str] = []
        step: list[str] = []
        tables: list[str] = []
        features: set[str] = set()
        self._past_otherwise = {**self._case_skips(), **self._otherwise_skips()}
        for ft in self.flow:
            ag = ft.agent if ft.agent is not None else "any"
            sent = ft.sentence if ft.sentence is not None else "none"
            k = ft.index
            base.append(f"tpl({k},{sent},{ft.action},{ag},{ft.word}).")
            if ft.until is not None:
                base.append(f"until({k}).")
            cond = ft.guard
            if ft.until is not None:
                cond = _conj(cond, ltl.Not(ft.until))
            lifted = cond is not None and _has_var(cond) and ft.agent is None
            tables.extend(self._tables(ft, lifted))
            if cond is None:
                base.append(f"plain({k}).")
                features.add("plain")
                continue
            table = None if lifted else self._guard_facts(ft)
            if table is not None:
                base.extend(table)
                features.update(f.split("(", 1)[0] for f in table)
                continue
            aux = _Aux(k, ft.agent, lifted)
            body = aux.body(cond)
            step.extend(aux.rules)
            if lifted:
                base.append(f"agent_guard({k}).")
                features.add("agent_guard")
                step.append(f"ok({k},{AGENT_VAR},t) :- poss({ft.action},{AGENT_VAR},{ft.word},t), {', '.join(body)}.")
            else:
                step.append(f"want({k},t) :- {', '.join(body)}.")
        base.append(f"ntpl({len(self.flow)}).")
        if self.loop is not None:
            base.append("loop.")
            features.add("loop")
            if self.loop.condition is None:
                step.append("loop_cond(t) :- goal(t).")
            else:
                aux = _Aux("loop", None, False, loop_vocab=self.vocab, arms=self.arms)
                body = aux.body(self.loop.condition)
                step.extend(aux.rules)
                step.append(f"loop_cond(t) :- {', '.join(body)}.")
        else:
            features.add("noloop")
        acts = {(ft.action, ft.word) for ft in self.flow}
        reached = {w for _, w in acts & self.vocab.arrives}
        # the domain's approach rules: "A1 grasps it" in a text that never sends an arm to the ring
        # (to the peg, for a place), per place an arm goes to
        places = {where for a, w, where in self.vocab.approaches if (a, w) in acts and where not in reached}
        features.update(f"approach_{where}" for where in places)
        features.add("approach" if places else "noapproach")
        return base, step, tables, features

    def _otherwise_skips(self) -> dict[int, int]:
        """Where the flow goes after the last action of an if-branch: past the otherwise-branch of
        the same sentence ("If the ring is on a peg, the gripper picks it up from the peg;
        otherwise, it grasps it": the if-branch's grasp and extract, then what follows the
        otherwise). Each template's condition is read when the flow reaches it, so the extract
        (the ring no longer on a peg) had made the otherwise's condition true: the ring was grasped
        again, and no plan was found."""
        out: dict[int, int] = {}
        flow = self.flow
        for k, ft in enumerate(flow):
            nxt = flow[k + 1] if k + 1 < len(flow) else None
            if ft.guard is None or ft.until is not None or nxt is None or nxt.sentence != ft.sentence:
                continue
            if nxt.guard != ltl.Not(ft.guard):
                continue
            end = k + 1
            while end < len(flow) and flow[end].sentence == ft.sentence and flow[end].guard == nxt.guard:
                end += 1
            out[k] = end
        return out

    def _case_skips(self) -> dict[int, int]:
        """Where the flow goes after a branch of a case split with no otherwise: the same action on
        the same thing, each by an arm of its own under a condition of its own ("If the ring is close
        to the first arm, the first arm reaches it; if it is close to the second arm, the second arm
        reaches it"). The step is done by one arm, so once a branch is done the others are passed
        over, in the order written: when both conditions held, both arms had reached the ring, and
        the grasp after it had no one arm to go with."""
        out: dict[int, int] = {}
        flow = self.flow

        def alike(a: FlowTemplate, b: FlowTemplate) -> bool:
            return (
                a.guard is not None
                and b.guard is not None
                and a.until is None
                and b.until is None
                and a.agent is not None
                and b.agent is not None
                and a.agent != b.agent
                and (a.action, a.word) == (b.action, b.word)
                and b.guard not in (ltl.Not(a.guard), a.guard)
                and a.guard != ltl.Not(b.guard)
            )

        k = 0
        while k < len(flow):
            end = k + 1
            while end < len(flow) and all(alike(flow[j], flow[end]) for j in range(k, end)):
                end += 1
            for j in range(k, end - 1):
                out[j] = end
            k = end
        return out

    def _tables(self, ft: FlowTemplate, lifted: bool) -> list[str]:
        """The flow's time-independent facts for template ``ft`` (what flow.lp would otherwise
        derive in every plan): who may act (``lifted``: the compiler's ok/3 rules say), what it
        does, where the flow goes next."""
        k = ft.index
        agents = AGENTS if ft.agent is None else (ft.agent,)
        out = [] if lifted else [f"cand({k},{ft.action},{a},{ft.word})." for a in agents]
        out.append(f"tact({k},{ft.action},{ft.word}).")
        out.append(f"tk({k}).")
        if ft.sentence is not None:
            out.append(f"tsent({k},{ft.sentence}).")
        out.append(f"after({k},{k if ft.until is not None else self._past_otherwise.get(k, k + 1)}).")
        return out

    def _guard_facts(self, ft: FlowTemplate) -> list[str] | None:
        """The common conditions as facts read by flow.lp's generic rules, or None when the
        condition needs rules of its own: a single atom (``gpos``) or its negation (``gneg``)
        as the only condition, or an until condition that is one atom or a disjunction of
        atoms (``ustop``, one fact an atom)."""
        k = ft.index
        if ft.until is None:
            match ft.guard:
                case ltl.Atom() as a:
                    return [f"gpos({k},{_cond_term(a, ft.agent)})."]
                case ltl.Not(ltl.Atom() as a):
                    return [f"gneg({k},{_cond_term(a, ft.agent)})."]
            return None
        if ft.guard is not None:
            return None
        atoms = ft.until.operands if isinstance(ft.until, ltl.Or) else (ft.until,)
        if not all(isinstance(a, ltl.Atom) for a in atoms):
            return None
        return [f"ustop({k},{_cond_term(a, ft.agent)})." for a in atoms if isinstance(a, ltl.Atom)]


def _cond_term(a: ltl.Atom, agent: str | None) -> str:
    """A condition atom as the term that ``cond(Term, t)`` of the domain knowledge matches."""
    args = ",".join(_term(t, agent) for t in a.args)
    return f"{constant(a.name)}({args})" if a.args else constant(a.name)


class _Aux:
    """Turns a condition formula into rule-body literals, with auxiliary atoms for ∨ and ¬(...)."""

    def __init__(
        self,
        key: int | str,
        agent: str | None,
        lifted: bool,
        loop_vocab: DomainVocabulary | None = None,
        arms: frozenset[str] = frozenset(),
    ):
        self.key = key
        self.agent = agent
        self.lifted = lifted
        self.rules: list[str] = []
        self.count = 0
        self.loop_vocab = loop_vocab
        self.arms = arms

    def _head(self) -> str:
        self.count += 1
        name = f"c_{self.key}_{self.count}"
        return f"{name}({AGENT_VAR},t)" if self.lifted else f"{name}(t)"

    def _safe(self) -> list[str]:
        return [f"agent({AGENT_VAR})"] if self.lifted else []

    def _atom(self, a: ltl.Atom) -> str:
        term = _cond_term(a, self.agent)
        pred = "cond"
        if self.loop_vocab is not None and _signature(a, self.arms) in self.loop_vocab.defines_all:
            pred = "cond_all"
        return f"{pred}({term},t)"

    def body(self, f: ltl.Formula) -> list[str]:
        match f:
            case ltl.Atom():
                return [self._atom(f)]
            case ltl.Not(ltl.Atom() as a):
                return [*self._safe(), f"not {self._atom(a)}"]
            case ltl.Not(ltl.Not(o)):
                return self.body(o)
            case ltl.Not(o):
                head = self._define(o)
                return [*self._safe(), f"not {head}"]
            case ltl.And(os):
                out: list[str] = []
                for o in os:
                    out.extend(x for x in self.body(o) if x not in out)
                return out
            case ltl.Or(_) | ltl.Implies(_, _):
                return [self._define(f)]
            case ltl.Next(o) | ltl.Always(o) | ltl.Eventually(o):
                return self.body(o)
            case ltl.Until(_, r):
                return self.body(r)
        raise TypeError(f"not a condition: {f!r}")

    def _define(self, f: ltl.Formula) -> str:
        head = self._head()
        match f:
            case ltl.Or(os):
                for o in os:
                    self.rules.append(f"{head} :- {', '.join(self._with_safe(self.body(o)))}.")
            case ltl.Implies(a, c):
                self.rules.append(f"{head} :- {', '.join(self._with_safe(self.body(ltl.Not(a))))}.")
                self.rules.append(f"{head} :- {', '.join(self._with_safe(self.body(c)))}.")
            case _:
                self.rules.append(f"{head} :- {', '.join(self._with_safe(self.body(f)))}.")
        return head

    def _with_safe(self, body: list[str]) -> list[str]:
        safe = self._safe()
        return body if not safe or safe[0] in body else [*safe, *body]


# the base facts of one template, written under its sentence comment in ``CompiledProgram.asp``
_OWN = (
    ("tpl", ","),
    ("until", ")."),
    ("plain", ")."),
    ("agent_guard", ")."),
    ("gpos", ","),
    ("gneg", ","),
    ("ustop", ","),
)


def compile_templates(
    source: DocumentResult | Iterable[tuple[int | None, ltl.Formula]],
    task: str,
    arms: Sequence[str] | None = None,
) -> CompiledProgram:
    """Compile the templates of a document (or ``(sentence, formula)`` pairs) for ``task``."""
    if task not in TASKS:
        raise ValueError(f"unknown task {task!r} (expected one of {', '.join(TASKS)})")
    spans: dict[int, tuple[int, int]] = {}
    if isinstance(source, DocumentResult):
        pairs: list[tuple[int | None, ltl.Formula]] = list(templates_of(source))
        spans = {s.index: (s.start, s.end) for s in source.sentences}
        arm_ids = frozenset(source.setup.arm_ids) | frozenset(KNOWN_ARMS)
    else:
        pairs = list(source)
        arm_ids = frozenset(arms or ()) | frozenset(KNOWN_ARMS)
    b = _Builder(task, arm_ids, spans)
    if isinstance(source, DocumentResult):
        _check_setup(source, b)
    for s, f in pairs:
        b.add(s, f)
    b.drop_restart_step()
    if not b.flow and not b.problems:
        b.problem(None, "the text gives the planner no action to do (no procedural sentence with a template)")
    base, step, tables, features = b.rules()
    comments = {ft.index: f"% s{ft.sentence}: {ltl.spot(ft.source)}" for ft in b.flow}
    lines = ["#program base."]
    for ft in b.flow:
        lines.append(comments[ft.index])
        own = tuple(f"{name}({ft.index}{end}" for name, end in _OWN)
        lines.extend(r for r in base if r.startswith(own))
    lines.extend(r for r in base if not r.startswith(tuple(f"{name}(" for name, _ in _OWN)))
    lines.append("% tables of the flow, derived from the templates")
    lines.extend(tables)
    lines.append("#program decide(t).")
    lines.extend(step)
    return CompiledProgram(
        task,
        tuple(b.flow),
        b.loop,
        tuple(base + step),
        tuple(b.problems),
        "\n".join(lines) + "\n",
        tuple(tables),
        frozenset(features),
    )


def _check_setup(doc: DocumentResult, b: _Builder) -> None:
    """The text's setup against the benchmark robot, whose first and second arms hold grippers and
    whose third arm holds the camera: "The robot consists of a camera arm and two gripper arms"
    numbers the camera arm first, and its select was then "not possible: no point to select". The
    benchmark robot is the surgical profile's, so its instrument classes say what is a camera."""
    from core.profile import default_profile

    profile = default_profile()
    for arm in doc.setup.arms:
        kinds = {profile.instrument_class(i) for i in arm.instruments}
        if not kinds or arm.id not in KNOWN_ARMS:
            continue
        camera_arm = arm.id == CAMERA_ARM
        if (camera_arm and "camera" not in kinds) or (not camera_arm and "camera" in kinds):
            where = next(
                (
                    s.index
                    for s in doc.sentences
                    if arm.span is not None
                    and s.start <= arm.span.start < s.end
                    or arm.span is None
                    and doc.setup.contains(s.index, s.paragraph)
                ),
                None,
            )
            b.problem(
                where,
                f"in the text, the {arm.label} carries {' and '.join('the ' + i for i in arm.instruments)}, but "
                f"the robot's {arm.id.replace('_', ' ')} holds {'the camera' if camera_arm else 'a gripper'} (its "
                "first and second arms hold grippers, the third the camera): number the arms as the robot does",
            )


@cache
def program_text(task: str, program: str) -> str:
    """The fixed ASP of a task: flow interpreter + domain (templates), or the expert encoding."""
    if program == "expert":
        return (HERE / f"expert_{task}.lp").read_text(encoding="utf-8")
    return (HERE / "flow.lp").read_text(encoding="utf-8") + "\n" + domain_path(task).read_text(encoding="utf-8")


_STATEMENT_END = re.compile(r"\.[ \t]*(?:%.*)?$")
_HEAD_COND = re.compile(r"^(cond|cond_all)\((\w+)(?:\(([^()]*)\))?,t\)")
_HEAD_POSS = re.compile(r"^poss\((\w+),\w+,(\w+),t\)")
_BODY_DO = re.compile(r":-\s*do\((\w+),\w+,(\w+),t\)")
_MARK = re.compile(r"%(only|always)\b[ \t]*(\w*)")
_VOCABULARY = re.compile(r"^(?:(?:knows|defines|defines_all|means|synonym|approaches|arrives)\([^.%:]*\)\.\s*)+$")


def _statements(text: str) -> list[str]:
    """Split ASP text into statements (a statement ends with a full stop at the end of a line)."""
    out: list[str] = []
    cur: list[str] = []
    for line in text.splitlines():
        cur.append(line)
        code = line.split("%", 1)[0].rstrip()
        if (
            code.startswith("#")
            or (code and _STATEMENT_END.search(code) and not code.endswith(".."))
            or not code
            and not any(x.split("%", 1)[0].strip() for x in cur)
        ):
            out.append("\n".join(cur))
            cur = []
    if cur:
        out.append("\n".join(cur))
    return out


def _sig(name: str, args: str | None) -> str:
    if args is None:
        return name
    parts = [a.strip() for a in args.split(",")]
    return f"{name}({','.join('arm' if a[:1].isupper() or a == '_' else a for a in parts)})"


@lru_cache(maxsize=64)
def focused_program(task: str, compiled: CompiledProgram) -> str:
    """Flow + domain knowledge restricted to what the text uses: the meaning of the condition
    atoms and the actions its templates mention (the rest of the domain is never needed). The
    vocabulary facts (knows/defines) are for the compiler only and are left out too: every
    statement of the program costs a little in each of the many ground calls of a plan.
    A statement marked ``%only F`` is kept only when the text uses flow feature F
    (``CompiledProgram.features``); one marked ``%always`` is kept whatever the text says."""
    conds: set[str] = set()
    acts = {(ft.action, ft.word) for ft in compiled.flow}
    for f in [*(ft.guard for ft in compiled.flow), *(ft.until for ft in compiled.flow)]:
        if f is not None:
            conds.update(_signature(a, frozenset(KNOWN_ARMS)) for a in ltl.atoms(f))
    if compiled.loop is not None and compiled.loop.condition is not None:
        conds.update(_signature(a, frozenset(KNOWN_ARMS)) for a in ltl.atoms(compiled.loop.condition))
    action_names = {a for a, _ in acts}
    kept: list[str] = []
    for st in _statements(program_text(task, "templates")):
        code = "\n".join(line.split("%", 1)[0] for line in st.splitlines()).strip()
        if _VOCABULARY.match(code):
            continue
        marks = _MARK.findall(st)
        if any(f not in compiled.features for mark, f in marks if mark == "only"):
            continue
        if any(mark == "always" for mark, _ in marks):
            kept.append(st)
            continue
        m = _HEAD_COND.match(code)
        if m and _sig(m.group(2), m.group(3)) not in conds:
            continue
        m = _HEAD_POSS.match(code)
        if m and (m.group(1), m.group(2)) not in acts:
            continue
        m = _BODY_DO.search(code)
        if m and m.group(1).islower() and m.group(1) not in action_names:
            continue  # what an action of the domain does (occ/2, approach/1) when the text never asks for it
        kept.append(st)
    return "\n".join(kept) + "\n"
