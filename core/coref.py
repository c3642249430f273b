"""Co-reference of *it / they / them*: the nearest earlier phrase that played the same role.

Candidates are kept in text order across the document (this sentence first, then the ones
before). A condition clause's subject counts as an ARG1 (the theme of a state: "If *the ring* is
close ..., the first arm reaches *it*"). Arms and instruments are never antecedents of an object
pronoun, and an action's own ARG1 is not the antecedent of a pronoun in its ARG2 ("places the
ring on *it*").
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class Mention:
    role: str  # "ARG0", "ARG1", "ARG2"
    norm: str
    agentive: bool
    sentence: int


@dataclass
class CorefHistory:
    mentions: list[Mention] = field(default_factory=list)

    def add(self, role: str, norm: str, agentive: bool, sentence: int) -> None:
        self.mentions.append(Mention(role, norm, agentive, sentence))

    def resolve(self, role: str, exclude: set[str] | None = None, agentive: bool = False) -> str | None:
        """Nearest earlier non-pronoun mention in ``role`` (ARG2 falls back to ARG1 mentions)."""
        exclude = exclude or set()
        roles = (role,) if role != "ARG2" else ("ARG2", "ARG1")
        for wanted in roles:
            for m in reversed(self.mentions):
                if m.role == wanted and m.agentive == agentive and m.norm not in exclude:
                    return m.norm
        return None
