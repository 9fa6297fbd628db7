"""Baseline 2, RBSGP (Rule-Based Sequential Global Planner), as the paper's section 5.1 has it.

The instruction is split on "then", "next", "after" and punctuation; each part gives at most one
goal: its object type and, when one is written, a property value of an instance of that type.
A matching object-property pair selects that instance, otherwise the nearest object of the type
(Euclidean, from the current position, which moves to each goal in turn). It keeps the written
order and cannot detect ambiguity, hallucinated entities or semantic conflicts.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from trustnav.baselines.matching import best_type, executed, failed, find_spans, nearest, tokens
from trustnav.config import TrustnavConfig
from trustnav.geometry import ORIGIN, Point
from trustnav.map.index import MapIndex
from trustnav.results import PlanResult

_SPLIT = re.compile(r"[.,;:!?]|\b(?:then|next|after)\b", re.IGNORECASE)


def split_instruction(instruction: str) -> list[str]:
    """Sub-instructions in written order (empty pieces dropped)."""
    return [part.strip() for part in _SPLIT.split(instruction) if part.strip()]


@dataclass
class RuleBasedSequentialPlanner:
    index: MapIndex
    name: str = "rbsgp"

    def handle(self, instruction: str, start: Point | None = None) -> PlanResult:
        position = start or self.index.start or ORIGIN
        plan: list[str] = []
        for part in split_instruction(instruction):
            goal = self._goal(tokens(part), position)
            if goal is not None:
                plan.append(goal)
                position = self.index.objects[goal].position
        if not plan:
            return failed(self.name, "no known object type in the instruction")
        return executed(self.name, plan, self.index)

    def _goal(self, words: list[str], position: Point) -> str | None:
        match = best_type(words, self.index)
        if match is None:
            return None
        instances = self.index.by_type[match.type]
        with_property = [i for i in instances if self._names_property_of(i, words)]
        return nearest(with_property or instances, self.index, position)

    def _names_property_of(self, object_id: str, words: list[str]) -> bool:
        return any(
            find_spans(tuple(tokens(str(value))), words)
            for _, value in self.index.objects[object_id].properties
        )


def build(index: MapIndex, config: TrustnavConfig | None = None) -> RuleBasedSequentialPlanner:
    return RuleBasedSequentialPlanner(index)
