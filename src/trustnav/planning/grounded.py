"""The deterministic planner: the grounding already holds the ordered plan; say it plainly."""

from __future__ import annotations

from trustnav.geometry import Point
from trustnav.map.index import MapIndex
from trustnav.planning.base import PlannerOutput
from trustnav.risk.base import RiskAssessment


class GroundedPlanner:
    """``grounded``: the nearest-first plan of the grounding engine, or a refusal if there is none."""

    def __init__(self, index: MapIndex) -> None:
        self.index = index

    def plan(self, instruction: str, start: Point, assessment: RiskAssessment) -> PlannerOutput:
        grounding = assessment.grounding
        if grounding is None or not grounding.plan:
            return PlannerOutput(
                decision="reject",
                plan=(),
                answer="I cannot plan this: the instruction was not grounded to any object.",
            )
        route = ", then ".join(
            f"{object_id} ({self.index.room_name_of(object_id)})" for object_id in grounding.plan
        )
        return PlannerOutput(decision="execute", plan=grounding.plan, answer=f"Going to {route}.")
