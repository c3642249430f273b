"""Co-reference of *it / they / them*: the nearest earlier phrase that played the same role.

Candidates are kept in text order across the document (this sentence first, then the ones
before). Phrases inside condition clauses are not candidates for a main action's pronoun
("If the region of interest is still hidden, the surgeon releases *it*" → the tissue released
before, not the region); they are kept under the role ``COND`` and used only when no main
action's phrase is available (the first sentence of a procedure). The exception is the subject
of a *physical* condition in the same sentence ("If *the peg* is far from the first arm, the
second arm reaches *it*"), recorded as ``ARG1c``; perceptual or threshold conditions (visible,
hidden, reached) never supply an object, except to an action that perceives, in the same
sentence ("If the ring is visible, the camera identifies *it*"). Arms and instruments are never
antecedents of an object pronoun, and an action's own ARG1 is not the antecedent of a pronoun in
its ARG2 ("places the ring on *it*"). An otherwise-branch mirrors its if-branch: its object
pronoun is first the object of the same action there (:meth:`CorefHistory.parallel`). A place an
arm moves to ("moves to the ring") is kept under ``DEST``: an action that takes hold of something
(the profile's ``taking_actions``) takes it in the same sentence ("... and grasps *it*": the ring),
while any other action keeps to the objects ("moves to the peg and releases *it*": what it held);
a ``DEST`` is used otherwise only when no object is available at all.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class Mention:
    # "ARG0", "ARG1", "ARG2", "ARG1c", "COND", "DEST"; "ACT": an action done (``verb``) on ``norm``
    # (or "" for none), for a later "does the same"; "TOPIC": what a "Depending on ..." heading is
    # about ("" where its items end)
    role: str
    norm: str
    agentive: bool
    sentence: int
    plural: bool = False
    verb: str = ""  # the action of an if-branch that named it ("reach"), for an otherwise's pronoun;
    # of a COND, its predicate ("visible")


@dataclass
class CorefHistory:
    mentions: list[Mention] = field(default_factory=list)
    state: int = 0  # a running hash of the mentions, so a cache can key on "same context so far"

    def add(self, role: str, norm: str, agentive: bool, sentence: int, plural: bool = False, verb: str = "") -> None:
        self.mentions.append(Mention(role, norm, agentive, sentence, plural, verb))
        self.state = hash((self.state, role, norm, agentive, sentence, plural, verb))

    def in_sentence(self, role: str, sentence: int) -> str | None:
        """The nearest mention in ``role`` within ``sentence`` itself."""
        return next((m.norm for m in reversed(self.mentions) if m.role == role and m.sentence == sentence), None)

    def parallel(self, verb: str, sentence: int) -> str | None:
        """The object of the same action in the if-branch an otherwise answers (this sentence or the
        one before): "the first arm reaches the point and grasps the fat; otherwise, the second arm
        reaches *it*" mirrors the if-branch, so *it* is the point, not the nearer fat."""
        for m in reversed(self.mentions):
            if m.sentence < sentence - 1:
                break
            if m.role == "ARG1" and m.verb == verb:
                return m.norm
        return None

    def topic(self) -> str | None:
        """The thing of an open "Depending on the target peg:" heading (a ``TOPIC`` mention), which
        the "it" of its items' conditions names; None once a sentence that is no such item closed
        it (an empty ``TOPIC``)."""
        return next((m.norm or None for m in reversed(self.mentions) if m.role == "TOPIC"), None)

    def resolve_state(self, predicate: str) -> str | None:
        """What a pronoun in a perceptual or threshold condition names: the nearest ``COND`` mention
        with the same predicate ("if it is still hidden": the thing seen before, not the limit
        reached after it), else the nearest ``COND`` mention."""
        conds = [m for m in reversed(self.mentions) if m.role == "COND"]
        return next((m.norm for m in conds if m.verb == predicate), None) or next((m.norm for m in conds), None)

    def place(self, arriving: frozenset[str]) -> str | None:
        """What a "there" names: the nearest place moved to (an ARG2, or the object of an action in
        ``arriving``): in "The first arm reaches the ring. Then, the second arm goes there", the ring."""
        return next(
            (
                m.norm
                for m in reversed(self.mentions)
                if m.role == "ARG2" or (m.role == "ACT" and m.verb in arriving and m.norm)
            ),
            None,
        )

    def resolve(
        self,
        role: str,
        exclude: set[str] | None = None,
        agentive: bool = False,
        sentence: int | None = None,
        plural: bool | None = None,
    ) -> str | None:
        """Nearest earlier non-pronoun mention in ``role`` (ARG2 falls back to ARG1 mentions).

        ``ARG1c`` mentions (the subject of a physical condition such as "the peg is far from the
        first arm") count as ARG1 (or ARG2) only within their own ``sentence``.
        """
        exclude = exclude or set()
        roles = (role,) if role != "ARG2" else ("ARG2", "ARG1")
        # number agreement first ("them" -> "the needle and the thread"), then any number
        for agree in (True, False) if plural is not None else (False,):
            for wanted in roles:
                for m in reversed(self.mentions):
                    # the subject of a physical condition of this sentence is a candidate object
                    # or place: "If PSM1 is closer to the point, PSM1 moves to *it*" (ARG2)
                    ok = m.role == wanted or (
                        wanted in ("ARG1", "ARG2") and m.role == "ARG1c" and m.sentence == sentence
                    )
                    if agree and m.plural != plural:
                        continue
                    if ok and m.agentive == agentive and m.norm not in exclude:
                        return m.norm
        return None
