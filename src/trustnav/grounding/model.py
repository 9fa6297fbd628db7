"""The evidence grounding produces: per mention, its status, candidates, choice and reason."""

from __future__ import annotations

from dataclasses import dataclass, field

from trustnav.findings import Finding, Status
from trustnav.language.model import Mention, ParsedInstruction

__all__ = ["GroundedInstruction", "MentionGrounding", "Status"]


@dataclass(frozen=True)
class MentionGrounding:
    mention: Mention
    status: Status
    chosen: tuple[str, ...] = ()
    """Ids to visit (grounded mentions only)."""
    candidates: tuple[str, ...] = ()
    """For an ambiguous mention: the ids to choose from, nearest first."""
    finding: Finding | None = None
    """Why the mention is not grounded (every status but ``GROUNDED`` has one)."""
    notes: tuple[Finding, ...] = ()
    """Assumptions and choices made on the way: a typo read, the nearest chosen."""


@dataclass(frozen=True)
class GroundedInstruction:
    parsed: ParsedInstruction
    groundings: tuple[MentionGrounding, ...]
    plan: tuple[str, ...]
    """Ids in visiting order: steps in order, nearest-first inside a step."""
    notes: tuple[Finding, ...] = field(default_factory=tuple)

    def allowed_ids(self) -> frozenset[str]:
        return frozenset(i for g in self.groundings for i in g.chosen)

    def first_with(self, *statuses: Status) -> MentionGrounding | None:
        return next((g for g in self.groundings if g.status in statuses), None)
