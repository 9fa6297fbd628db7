"""The planner interface, called only after the decision layer said execute."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

from trustnav.geometry import Point
from trustnav.results import NO_USAGE, Decision, Usage
from trustnav.risk.base import RiskAssessment


@dataclass(frozen=True)
class PlannerOutput:
    decision: Decision
    """A planner may still clarify or reject (the paper's residual uncertainty)."""
    plan: tuple[str, ...]
    answer: str
    usage: Usage = NO_USAGE


class Planner(Protocol):
    def plan(self, instruction: str, start: Point, assessment: RiskAssessment) -> PlannerOutput: ...
