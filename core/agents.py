"""Agents: which arm does an action, through the setup's aliases.

Robot as agent: the subject (ARG0) names an arm or an instrument. Surgeon as agent: the subject
is a person (or the sentence is an imperative, or a passive without a robot by-agent), and the arm
is the instrument named in a manner/instrument phrase ("via the camera", "with the gripper",
"using the arm", "with help of the arm") or in "uses X to". An ARG1 is never the agent of its own
action. An alias that fits several arms ("the gripper" when two arms carry grippers, "the arm",
"the other arm") leaves the agent unresolved (None, rendered as the variable ``Agent``); an arm
the setup does not declare ("the fourth arm") is unresolved too and flagged ``unknown``.
Coordinated arms ("the first and second arms", "the first arm and the second arm") are a
collective agent: each of them does the action (the template is the conjunction of one atom an
arm), and the action's ``agent`` stays None with the arms in ``extra["agents"]``. Arms joined by
"or" ("the first or the second arm") are one of them: unresolved, like an alias that fits both.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

from core.profile import DomainProfile
from core.roles import NounRef
from core.types import Setup


@dataclass(frozen=True)
class AgentResolution:
    agent: str | None
    ref: NounRef | None  # the phrase that named it
    ambiguous: bool = False
    unknown: bool = False
    candidates: tuple[str, ...] = ()
    collective: bool = False  # "the first and second arms": every candidate acts, each one named


def carries(instruments: tuple[str, ...], name: str, profile: DomainProfile) -> bool:
    """Whether an arm with ``instruments`` carries one of the kind ``name`` names (an endoscope is a camera)."""
    kind = profile.instrument_class(name)
    return any(profile.instrument_class(i) == kind for i in instruments)


def _misnamed(ref: NounRef, setup: Setup, arm_id: str, profile: DomainProfile) -> bool:
    """ "PSM3" when the setup's third arm is the ECM: a name the setup gives another arm's number."""
    if profile.numbered_arm(ref.text) is None:
        return False
    arm = next((a for a in setup.arms if a.id == arm_id), None)
    return arm is not None and bool(arm.names) and ref.text not in arm.names


def _the_pair(setup: Setup, profile: DomainProfile) -> tuple[str, ...]:
    """The only two arms that carry the same kind of instrument, or () when no pair is the only one."""
    by_kind: dict[str, list[str]] = {}
    for a in setup.arms:
        for kind in dict.fromkeys(profile.instrument_class(i) for i in a.instruments):
            by_kind.setdefault(kind, []).append(a.id)
    pairs = [ids for ids in by_kind.values() if len(ids) == 2]
    return tuple(pairs[0]) if len(pairs) == 1 else ()


def _arms_of_kind(ref: NounRef, setup: Setup) -> tuple[str, ...]:
    """The arms that ``ref``'s acronym names with a number ("that PSM" of PSM1 and PSM2, not of the
    ECM), when that is some of the arms but not all. (The parse reads the acronym as "arm", so the
    phrase's words as written say which.)"""
    words = {w.lower().removesuffix("s") for w in re.findall(r"[A-Za-z]+", ref.text)}
    kinds: dict[str, list[str]] = {}
    for a in setup.arms:
        for n in a.names:
            m = re.fullmatch(r"([A-Z]{2,})\s*-?\s*\d+", n)
            if m is not None and a.id not in kinds.setdefault(m.group(1).lower(), []):
                kinds[m.group(1).lower()].append(a.id)
    return next(
        (tuple(ids) for kind, ids in kinds.items() if kind in words and len(ids) < len(setup.arms)),
        (),
    )


def resolve_ref(ref: NounRef, setup: Setup, profile: DomainProfile) -> AgentResolution:
    """The arm a single arm/instrument phrase names, if it names exactly one."""
    if ref.sides:
        # "the left arm" is the arm the setup called so: its number, as if the text had written it
        numbers = [next((a.ordinal for a in setup.arms if f"{s} arm" in a.names), None) for s in ref.sides]
        if None in numbers:
            return AgentResolution(None, ref, unknown=True)
        ref = replace(ref, ordinals=tuple(n for n in numbers if n is not None), sides=())
    if ref.conjuncts:
        parts = [resolve_ref(r, setup, profile) for r in (replace(ref, conjuncts=()), *ref.conjuncts) if r.agentive]
        ids = tuple(dict.fromkeys(p.agent for p in parts if p.agent))
        named = all(p.agent for p in parts)
        if len(ids) == 1 and named:
            return AgentResolution(ids[0], ref)
        if len(ids) > 1 and named and ref.alternative:
            # "the first arm or the second arm": one of them acts, like an alias that fits both
            return AgentResolution(None, ref, ambiguous=True, candidates=ids)
        if len(ids) > 1 and named:
            # "the first arm and the second arm": each of them acts
            return AgentResolution(None, ref, candidates=ids, collective=True)
        return AgentResolution(None, ref, ambiguous=True, candidates=ids)
    declared = setup.arm_ids
    if ref.is_arm and len(set(ref.ordinals)) > 1 and not ref.other:
        # "the first and second arms": several agents, each of them acts (when the setup has them);
        # "the first or second arm": one of them
        ids = tuple(profile.arm_id(o) for o in dict.fromkeys(ref.ordinals))
        if declared and not set(ids) <= set(declared):
            return AgentResolution(None, ref, unknown=True, candidates=ids)
        if ref.alternative:
            return AgentResolution(None, ref, ambiguous=True, candidates=ids)
        return AgentResolution(None, ref, candidates=ids, collective=True)
    if ref.is_arm:
        if ref.ordinals and not ref.other:
            arm_id = profile.arm_id(ref.ordinals[0])
            if declared and arm_id not in declared:
                return AgentResolution(None, ref, unknown=True)
            if _misnamed(ref, setup, arm_id, profile):
                return AgentResolution(None, ref, unknown=True)
            return AgentResolution(arm_id, ref)
        if ref.instrument:
            ids = tuple(a.id for a in setup.arms if carries(a.instruments, ref.instrument, profile))
            if len(ids) == 1:
                return AgentResolution(ids[0], ref)
            if len(ids) > 1 and ref.every and not ref.other:
                # "both gripper arms", "the gripper arms": every arm that carries one, as "the grippers"
                return AgentResolution(None, ref, candidates=ids, collective=True)
            return AgentResolution(None, ref, ambiguous=bool(ids), unknown=not ids, candidates=ids)
        if len(setup.arms) == 1 and not ref.other:
            return AgentResolution(setup.arms[0].id, ref)
        if ref.every and not ref.other and (len(setup.arms) == 2 or (ref.each and setup.arms)):
            # "both arms", "the arms" when the robot has two, and "each arm", "all arms": each of them
            return AgentResolution(None, ref, candidates=tuple(a.id for a in setup.arms), collective=True)
        kind = _arms_of_kind(ref, setup)
        if kind and not ref.other:
            # "the PSM", "both PSMs" of PSM1, PSM2 and the ECM: the arms the setup names so
            if len(kind) == 1:
                return AgentResolution(kind[0], ref)
            if ref.every:
                return AgentResolution(None, ref, candidates=kind, collective=True)
            return AgentResolution(None, ref, ambiguous=True, candidates=kind)
        pair = _the_pair(setup, profile) if ref.both and not ref.other else ()
        if pair:
            # "both arms" of two gripper arms and a camera arm: the two that carry the same kind
            return AgentResolution(None, ref, candidates=pair, collective=True)
        return AgentResolution(None, ref, ambiguous=True, candidates=tuple(sorted(declared)))
    if ref.instrument:
        carriers = [a for a in setup.arms if carries(a.instruments, ref.instrument, profile)]
        if ref.ordinals and not ref.other:
            o = ref.ordinals[0]
            same = [a for a in carriers if a.ordinal == o]
            if same:
                return AgentResolution(same[0].id, ref)
            if 0 < o <= len(carriers):
                return AgentResolution(carriers[o - 1].id, ref)
            return AgentResolution(None, ref, unknown=True)
        ids = tuple(a.id for a in carriers)
        if len(ids) == 1 and not ref.other:
            return AgentResolution(ids[0], ref)
        if len(ids) > 1 and ref.every and not ref.other:
            # "the grippers open", "each gripper opens": every arm that carries one
            return AgentResolution(None, ref, candidates=ids, collective=True)
        if not ids and setup.arms:
            return AgentResolution(None, ref, unknown=True)
        return AgentResolution(None, ref, ambiguous=True, candidates=ids)
    return AgentResolution(None, None)


def resolve_agent(
    arg0: NounRef | None,
    arg1: NounRef | None,
    manner: tuple[NounRef, ...],
    setup: Setup,
    profile: DomainProfile,
) -> AgentResolution:
    """Robot as agent first (an arm/instrument subject), then the surgeon's instrument phrases."""
    if arg0 is not None and arg0.agentive:
        return resolve_ref(arg0, setup, profile)
    for m in manner:
        if arg1 is not None and m.token == arg1.token:
            continue  # an ARG1 is never the agent of its own action
        if m.agentive:
            return resolve_ref(m, setup, profile)
    return AgentResolution(None, arg0 if arg0 is not None and not arg0.is_person else None)
