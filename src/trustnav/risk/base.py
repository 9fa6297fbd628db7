"""The risk assessor interface: an instruction and a start in, three scores and flags out."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

from trustnav.decision import RiskScores
from trustnav.findings.flag import Flag, FlagKind
from trustnav.geometry import Point
from trustnav.results import NO_USAGE, Usage

__all__ = ["Flag", "FlagKind", "RiskAssessment", "RiskAssessor"]

if TYPE_CHECKING:
    from trustnav.grounding.model import GroundedInstruction


@dataclass(frozen=True)
class RiskAssessment:
    scores: RiskScores
    flags: tuple[Flag, ...] = ()
    candidates: tuple[str, ...] = ()
    """Object ids a clarification should offer (from the first ambiguous mention)."""
    grounding: GroundedInstruction | None = None
    """The deterministic grounding, when the assessor made one (the grounded planner reuses it)."""
    usage: Usage = NO_USAGE

    def flag_texts(self, *kinds: FlagKind) -> list[str]:
        return [f.text for f in self.flags if not kinds or f.kind in kinds]


class RiskAssessor(Protocol):
    """Scores the grounding risk of an instruction against the map it was built for.

    ``answers`` are the person's replies to earlier clarification questions, in order (a
    candidate id or free text such as "the one in the kitchen").
    """

    def assess(
        self, instruction: str, start: Point, answers: Sequence[str] = ()
    ) -> RiskAssessment: ...
