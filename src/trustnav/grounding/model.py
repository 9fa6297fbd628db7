"""The evidence grounding produces: per mention, its status, candidates, choice and reason."""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum

from trustnav.language.model import Mention, ParsedInstruction

UNCHECKED = "not checked"
"""Ends a note about a modifier the map does not record: the risk scorer counts these."""


def unchecked_note(word: str, kind_name: str) -> str:
    return f'"{word}" is not recorded for {kind_name}; {UNCHECKED}'


class Status(Enum):
    GROUNDED = "grounded"  # the mention names exactly the objects chosen
    AMBIGUOUS = "ambiguous"  # several candidates and nothing to choose between them
    UNRESOLVED = "unresolved"  # "it" with nothing before it, a room-only target
    HALLUCINATION = "hallucination"  # no such thing (or room) in this home
    CONFLICT = "conflict"  # such things exist, but none meets the qualifiers
    CANCELLED = "cancelled"  # the person took the request back ("never mind")


@dataclass(frozen=True)
class MentionGrounding:
    mention: Mention
    status: Status
    chosen: tuple[str, ...] = ()
    """Ids to visit (grounded mentions only)."""
    candidates: tuple[str, ...] = ()
    """For an ambiguous mention: the ids to choose from, nearest first."""
    reason: str = ""
    """What a person reads in the flags, e.g. ``no "piano" in this home``."""
    severity: float = 0.0
    """Score of this finding in its dimension, in [0, 1]."""
    notes: tuple[str, ...] = ()


@dataclass(frozen=True)
class GroundedInstruction:
    parsed: ParsedInstruction
    groundings: tuple[MentionGrounding, ...]
    plan: tuple[str, ...]
    """Ids in visiting order: steps in order, nearest-first inside a step."""
    notes: tuple[str, ...] = field(default_factory=tuple)

    def allowed_ids(self) -> frozenset[str]:
        return frozenset(i for g in self.groundings for i in g.chosen)

    def first_with(self, *statuses: Status) -> MentionGrounding | None:
        return next((g for g in self.groundings if g.status in statuses), None)
