"""The domain profile: the constrained language's vocabulary as data, shared by extractor and checker.

Connectors, docking verbs, use-verbs, instruments, canonical actions and noun-phrase
normalisation are the domain's words, not the program's logic, so they live in
``core/profiles/<name>.json`` and this module only loads them into a frozen dataclass with a few
look-up helpers. The checker reads the same object (``connectors`` with ``allowed``/``forbidden``
per category).
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import Any

_NUMBERED = re.compile(r"^([A-Za-z]+)-?(\d{1,2})$")  # "PSM1", "arm2", "PSM-1"

PROFILES_DIR = Path(__file__).parent / "profiles"


@dataclass(frozen=True)
class DomainProfile:
    name: str
    arm_nouns: frozenset[str]
    robot_nouns: frozenset[str]
    person_nouns: frozenset[str]
    instrument_nouns: tuple[str, ...]  # may be multi-word ("needle driver"), longest first
    instrument_canonical: dict[str, str]  # spelling variants: "scissor" -> "scissors"
    instrument_classes: dict[str, str]  # same kind of tool, for alias matching: "grasper" -> "gripper"
    ordinals: dict[str, int]
    ordinal_ids: dict[int, str]
    cardinals: dict[str, int]
    docking_verbs: frozenset[str]
    docking_seed_synsets: tuple[str, ...]
    use_verbs: frozenset[str]
    causative_verbs: frozenset[str]  # "the surgeon makes the second arm release the ring"
    aspectual_verbs: frozenset[str]  # "keeps lifting", "starts to pull": the action is the complement
    manner_preps: tuple[str, ...]
    destination_preps: frozenset[str]
    location_preps: frozenset[str]
    connectors: dict[str, dict[str, tuple[str, ...]]]  # category -> {"allowed": (...), "forbidden": (...)}
    temporal_advmods: frozenset[str]
    actions: dict[str, tuple[str, ...]]  # canonical -> verb synonyms (canonical first)
    phrasal_actions: dict[str, str]  # "pick up" -> "grasp"
    state_verbs: frozenset[str]
    state_unless_agent: frozenset[str]
    repeat_objects: frozenset[str]
    noun_phrases: dict[str, str]
    condition_predicates: dict[str, str]
    location_predicates: dict[str, str]
    negated_predicates: dict[str, str]  # antonyms: "hidden" -> "visible" gives ¬visible(x)
    perceptual_predicates: frozenset[str]  # their subjects are never the antecedent of a pronoun object
    # ... except for these actions, which perceive: "If the ring is visible, the camera identifies it"
    perception_actions: frozenset[str]
    # actions that take hold of what is at a place the arm just moved to: "moves to the ring and grasps it"
    taking_actions: frozenset[str]
    # verbs of choosing that an arm which sees nothing does with its hands: "PSM1 picks the ring" is
    # its grasp, "the camera picks a point" a select (verb -> action)
    handling_senses: dict[str, str]
    # the kinds of instrument that only see ("camera"): the arms that carry one pick by choosing
    sensing_instruments: frozenset[str]
    # actions whose object is never one shared from a joined verb: "the camera moves and identifies the ring"
    motion_actions: frozenset[str]
    threshold_adjectives: dict[str, str]  # "the force is maximal" -> reached(max_force)
    negations: frozenset[str]
    abbreviations: frozenset[str]
    # abbreviations that also end a sentence ("... by 2 cm. The arm ..."): before a capital, they do
    final_abbreviations: frozenset[str]
    units: frozenset[str]  # "cm", "degree": a number with one is a quantity, which no template holds
    typos: dict[str, str]
    # abbreviations the tagger does not know, read as a word it does (the text and offsets are
    # kept): "lifts the ring approx. 2 cm" made "approx" the object
    read_as: dict[str, str] = field(default_factory=dict)
    # a sentence that opens with one of these and a colon ("Note:", "Caution:") is a remark, not a step
    remark_labels: frozenset[str] = frozenset()
    # a sentence that opens with one of these and a colon ("Scene:", "Task description:") starts a
    # description of the scene: it and the rest of its paragraph are no steps (core.document.described)
    scene_labels: frozenset[str] = frozenset()
    # closing an instrument on (around) a thing grasps it: "closes the gripper on the tissue"
    grip_preps: frozenset[str] = frozenset()
    # plurals that name one thing: "the jaws close" is one gripper, not every gripper
    pair_nouns: frozenset[str] = frozenset()
    # arms named by where they stand ("the left arm"): numbered in the order the setup names them
    side_words: frozenset[str] = frozenset()
    # "does the same", "so does", "does likewise": the previous action again (with "do")
    proverb_words: frozenset[str] = frozenset()
    # What each forbidden connector means, and so becomes in the checker's suggestion and in the
    # template: an allowed connector ("after" -> "once"), "x not" (x, with the clause negated:
    # "unless" -> "if not", "while" -> "until not"), or None (no safe rewrite: "before" reverses the
    # order of the steps).
    connector_rewrites: dict[str, str | None] = field(default_factory=dict)
    # arm nouns that name the instrument they carry: the dVRK's "ECM" is the endoscope's arm
    instrument_arms: dict[str, str] = field(default_factory=dict)
    # "within reach of the first arm", "in the workspace of": nouns of an arm's reach, and the
    # predicate their place gives (close_to); "out of", "outside", "beyond" negate it
    reach_nouns: dict[str, str] = field(default_factory=dict)
    outside_preps: frozenset[str] = frozenset()
    # "if that fails (does not work)": the condition before still holds; "works" -> "succeed"
    outcome_verbs: dict[str, str] = field(default_factory=dict)
    # instruments named by a word that says no more than that ("two instrument arms with graspers")
    generic_instruments: frozenset[str] = frozenset()
    # "on the far (near) side": out of (within) the arm's reach, close_to
    far_side_words: frozenset[str] = frozenset()
    near_side_words: frozenset[str] = frozenset()
    # "the ring is in view", "out of sight (of the camera)": a state of the thing alone, visible(ring)
    view_nouns: dict[str, str] = field(default_factory=dict)
    # "if the camera sees the ring", "if that does not expose the ROI": in a condition, a verb of
    # sight (or of showing) is the seen thing's visible()
    sight_verbs: frozenset[str] = frozenset()
    # "lowers the ring onto the peg": these actions with an object and one of these prepositions
    # (or adverbs: "drops it there", the place just reached) place the object there
    placeable_actions: frozenset[str] = frozenset()
    place_preps: frozenset[str] = frozenset()
    place_adverbs: frozenset[str] = frozenset()
    # "if the target peg is out of reach / far away / unreachable": relations to an arm that a
    # condition may leave unsaid; the arm is the one its action names (close_to(peg, Agent))
    arm_relative_predicates: frozenset[str] = frozenset()
    # actions whose object is where the arm ends up, which a later "there" names ("reaches the
    # ring. Then, the second arm goes there")
    arriving_actions: frozenset[str] = frozenset()
    # "carries (brings) the ring to the target peg": the arm moves to the place with the thing, a
    # move to the place; "the ring is carried to the peg" is that step, not a scene
    carrying_verbs: frozenset[str] = frozenset()
    # "needs to grasp", "is to grasp", "is required to grasp": the action is the infinitive
    obligation_verbs: frozenset[str] = frozenset()
    # "make sure (ensure, verify, check whether) the ring is on the peg": a state to check, no step
    verification_verbs: frozenset[str] = frozenset()
    goal_preps: frozenset[str] = frozenset()
    # "... carries it to the peg and drops it": a let-go that leaves the thing where it was carried
    dropping_verbs: frozenset[str] = frozenset()
    # "retracts (withdraws) to its home position": actions that, done toward home, are the arm's move
    homing_actions: frozenset[str] = frozenset()
    # the robot's numbering of its arms by the kind of instrument they carry (the dVRK: PSM1 and PSM2
    # with grippers, then the ECM with the camera); a setup that numbers no arm ("a camera arm and
    # two gripper arms") is numbered so, and one that numbers them keeps its own numbers
    arm_numbering: tuple[str, ...] = ()
    # "both arms meet at the hand-off position": a move whose "at" names where to
    meeting_verbs: frozenset[str] = frozenset()
    # "Should the ROI be covered, ...": auxiliaries that open an inverted condition
    inversion_markers: frozenset[str] = frozenset()
    # "the force gets too high": past the limit this names (reached(max_force))
    excess_adjectives: dict[str, str] = field(default_factory=dict)
    # "keeps track of", "takes hold of": verbs whose bare action noun with "of" names the action
    support_verbs: frozenset[str] = frozenset()
    verb_to_action: dict[str, str] = field(default_factory=dict)
    # "the robot has three arms", "is composed of three arms": the make-up of the robot, never an action
    composition_verbs: frozenset[str] = frozenset()
    # "performs the retraction of the flap": a light verb whose object noun names the action
    light_verbs: frozenset[str] = frozenset()
    # a repeat "until the task is complete" (done, finished) or "until no rings remain" (are left):
    # the goal, however the domain defines it
    completion_predicates: frozenset[str] = frozenset()
    remaining_predicates: frozenset[str] = frozenset()
    # "If so, ...": the condition of the sentence before, again
    same_condition_words: frozenset[str] = frozenset()
    # "on its target (own, destination) peg": the place the thing is to end on, which the atom
    # placed(thing) names (on(thing, peg) is on any peg)
    own_place_words: frozenset[str] = frozenset()

    # -- look-ups ---------------------------------------------------------------------------
    def canonical_verb(self, lemma: str) -> str | None:
        """The canonical action for a verb lemma from the profile's own lists, or None."""
        return self.verb_to_action.get(lemma.lower())

    def arm_id(self, ordinal: int) -> str:
        return self.ordinal_ids.get(ordinal, f"arm_{ordinal}")

    def instrument(self, words: str) -> str | None:
        """The canonical instrument named by ``words`` (lemmas, lower case), or None."""
        w = words.lower().strip()
        for name in self.instrument_nouns:
            if w == name or w.endswith(" " + name):
                return self.instrument_canonical.get(name, name)
        return None

    def instrument_class(self, name: str) -> str:
        """The kind of tool an instrument name is, so "the camera" finds an arm with an endoscope."""
        return self.instrument_classes.get(name, name)

    def connector_words(self, category: str, which: str = "allowed") -> tuple[str, ...]:
        return self.connectors.get(category, {}).get(which, ())

    def connector_phrases(self, *categories: str) -> tuple[str, ...]:
        """Every connector of these categories (of all, with none named), allowed and forbidden."""
        return tuple(
            w
            for category in categories or tuple(self.connectors)
            for which in ("allowed", "forbidden")
            for w in self.connector_words(category, which)
        )

    def numbered_arm(self, word: str) -> int | None:
        """The number of an arm named in one word, as the dVRK names them ("PSM1", "arm2"), or None."""
        m = _NUMBERED.match(word)
        if m is None or m.group(1).lower() not in self.arm_nouns:
            return None
        return int(m.group(2))

    def connector_reading(self, marker: str) -> tuple[str, bool]:
        """The allowed connector a marker is read as, and whether its clause is negated:
        ("unless" -> ("if", True), "after" -> ("once", False)); a marker with no rewrite is itself."""
        rewrite = self.connector_rewrites.get(marker)
        if not rewrite:
            return marker, False
        words = rewrite.split()
        if len(words) > 1 and words[-1] == "not":
            return " ".join(words[:-1]), True
        return rewrite, False

    @property
    def all_action_verbs(self) -> frozenset[str]:
        return frozenset(self.verb_to_action)


def _from_json(data: dict[str, Any]) -> DomainProfile:
    actions = {k: tuple(v) for k, v in data["actions"].items()}
    verb_to_action: dict[str, str] = {}
    for canonical, verbs in actions.items():
        verb_to_action.setdefault(canonical, canonical)
        for v in verbs:
            if "_" not in v:
                verb_to_action.setdefault(v, canonical)
    instruments = sorted(data["instrument_nouns"], key=lambda s: (-len(s.split()), s))
    return DomainProfile(
        name=data["name"],
        arm_nouns=frozenset(data["arm_nouns"]),
        robot_nouns=frozenset(data["robot_nouns"]),
        person_nouns=frozenset(data["person_nouns"]),
        instrument_nouns=tuple(instruments),
        instrument_canonical=dict(data.get("instrument_canonical", {})),
        instrument_classes=dict(data.get("instrument_classes", {})),
        ordinals={k: int(v) for k, v in data["ordinals"].items()},
        ordinal_ids={int(k): v for k, v in data["ordinal_ids"].items()},
        cardinals={k: int(v) for k, v in data["cardinals"].items()},
        docking_verbs=frozenset(data["docking_verbs"]),
        docking_seed_synsets=tuple(data.get("docking_seed_synsets", ())),
        use_verbs=frozenset(data["use_verbs"]),
        causative_verbs=frozenset(data.get("causative_verbs", ())),
        aspectual_verbs=frozenset(data.get("aspectual_verbs", ())),
        manner_preps=tuple(sorted(data["manner_preps"], key=lambda s: -len(s))),
        destination_preps=frozenset(data["destination_preps"]),
        location_preps=frozenset(data["location_preps"]),
        connectors={cat: {k: tuple(v) for k, v in entry.items()} for cat, entry in data["connectors"].items()},
        temporal_advmods=frozenset(data["temporal_advmods"]),
        actions=actions,
        phrasal_actions=dict(data.get("phrasal_actions", {})),
        state_verbs=frozenset(data["state_verbs"]),
        state_unless_agent=frozenset(data["state_unless_agent"]),
        repeat_objects=frozenset(data["repeat_objects"]),
        noun_phrases=dict(data["noun_phrases"]),
        condition_predicates=dict(data["condition_predicates"]),
        location_predicates=dict(data["location_predicates"]),
        negated_predicates=dict(data.get("negated_predicates", {})),
        perceptual_predicates=frozenset(data.get("perceptual_predicates", ())),
        perception_actions=frozenset(data.get("perception_actions", ())),
        taking_actions=frozenset(data.get("taking_actions", ())),
        handling_senses=dict(data.get("handling_senses", {})),
        sensing_instruments=frozenset(data.get("sensing_instruments", ())),
        motion_actions=frozenset(data.get("motion_actions", ())),
        threshold_adjectives=dict(data.get("threshold_adjectives", {})),
        negations=frozenset(data["negations"]),
        abbreviations=frozenset(data["abbreviations"]),
        final_abbreviations=frozenset(data.get("final_abbreviations", ())),
        units=frozenset(data.get("units", ())),
        typos=dict(data.get("typos", {})),
        read_as=dict(data.get("read_as", {})),
        remark_labels=frozenset(data.get("remark_labels", ())),
        scene_labels=frozenset(data.get("scene_labels", ())),
        grip_preps=frozenset(data.get("grip_preps", ())),
        pair_nouns=frozenset(data.get("pair_nouns", ())),
        side_words=frozenset(data.get("side_words", ())),
        proverb_words=frozenset(data.get("proverb_words", ())),
        connector_rewrites=dict(data.get("connector_rewrites", {})),
        instrument_arms=dict(data.get("instrument_arms", {})),
        reach_nouns=dict(data.get("reach_nouns", {})),
        outside_preps=frozenset(data.get("outside_preps", ())),
        far_side_words=frozenset(data.get("far_side_words", ())),
        generic_instruments=frozenset(data.get("generic_instruments", ())),
        outcome_verbs=dict(data.get("outcome_verbs", {})),
        near_side_words=frozenset(data.get("near_side_words", ())),
        view_nouns=dict(data.get("view_nouns", {})),
        sight_verbs=frozenset(data.get("sight_verbs", ())),
        placeable_actions=frozenset(data.get("placeable_actions", ())),
        place_preps=frozenset(data.get("place_preps", ())),
        place_adverbs=frozenset(data.get("place_adverbs", ())),
        arm_relative_predicates=frozenset(data.get("arm_relative_predicates", ())),
        arriving_actions=frozenset(data.get("arriving_actions", ())),
        carrying_verbs=frozenset(data.get("carrying_verbs", ())),
        obligation_verbs=frozenset(data.get("obligation_verbs", ())),
        verification_verbs=frozenset(data.get("verification_verbs", ())),
        goal_preps=frozenset(data.get("goal_preps", ())),
        dropping_verbs=frozenset(data.get("dropping_verbs", ())),
        homing_actions=frozenset(data.get("homing_actions", ())),
        arm_numbering=tuple(data.get("arm_numbering", ())),
        meeting_verbs=frozenset(data.get("meeting_verbs", ())),
        excess_adjectives=dict(data.get("excess_adjectives", {})),
        inversion_markers=frozenset(data.get("inversion_markers", ())),
        support_verbs=frozenset(data.get("support_verbs", ())),
        verb_to_action=verb_to_action,
        composition_verbs=frozenset(data.get("composition_verbs", ())),
        light_verbs=frozenset(data.get("light_verbs", ())),
        completion_predicates=frozenset(data.get("completion_predicates", ())),
        remaining_predicates=frozenset(data.get("remaining_predicates", ())),
        same_condition_words=frozenset(data.get("same_condition_words", ())),
        own_place_words=frozenset(data.get("own_place_words", ())),
    )


def load_profile(name_or_path: str | Path = "surgical") -> DomainProfile:
    """Load a profile by name (``core/profiles/<name>.json``) or from a JSON file path."""
    p = Path(name_or_path)
    if not p.suffix:
        p = PROFILES_DIR / f"{name_or_path}.json"
    return _from_json(json.loads(p.read_text(encoding="utf-8")))


@cache
def default_profile() -> DomainProfile:
    return load_profile("surgical")
