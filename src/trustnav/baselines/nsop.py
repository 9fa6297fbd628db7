"""Baseline 1, NSOP (Nearest Semantic Object Planner), as the paper's section 5.1 describes it.

One goal per instruction: the nearest instance (from the start) of the most relevant object type
matched in the instruction's tokens. No sequencing, no rooms, no properties, no synonyms. If no
type can be extracted, planning fails.
"""

from __future__ import annotations

from dataclasses import dataclass

from trustnav.baselines.matching import best_type, executed, failed, nearest, tokens
from trustnav.config import TrustnavConfig
from trustnav.geometry import ORIGIN, Point
from trustnav.map.index import MapIndex
from trustnav.results import PlanResult


@dataclass
class NearestSemanticObjectPlanner:
    index: MapIndex
    name: str = "nsop"

    def handle(self, instruction: str, start: Point | None = None) -> PlanResult:
        origin = start or self.index.start or ORIGIN
        match = best_type(tokens(instruction), self.index)
        if match is None:
            return failed(self.name, "no known object type in the instruction")
        goal = nearest(self.index.by_type[match.type], self.index, origin)
        return executed(self.name, [goal], self.index)


def build(index: MapIndex, config: TrustnavConfig | None = None) -> NearestSemanticObjectPlanner:
    return NearestSemanticObjectPlanner(index)
