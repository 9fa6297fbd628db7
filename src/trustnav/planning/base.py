"""The planner interface, called only after the decision layer said execute."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

from trustnav.geometry import Point
from trustnav.results import Decision, Usage
from trustnav.risk.base import RiskAssessment


@dataclass(frozen=True)
class PlannerOutput:
    decision: Decision
    """A planner may still clarify or reject (the paper's residual uncertainty)."""
    plan: tuple[str, ...]
    answer: str
    usage: Usage = field(default_factory=Usage)


class Planner(Protocol):
    def plan(self, instruction: str, start: Point, assessment: RiskAssessment) -> PlannerOutput: ...
