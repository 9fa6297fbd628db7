"""Baseline 2, RBSGP (Rule-Based Sequential Global Planner), as the paper's section 5.1 has it.

The instruction is split on "then", "next", "after" and punctuation; each part gives at most one
goal: its object type and, when one is written, a property value of an instance of that type.
A matching object-property pair selects that instance, otherwise the nearest object of the type
(Euclidean, from the current position, which moves to each goal in turn). It keeps the written
order and cannot detect ambiguity, hallucinated entities or semantic conflicts.

Types are matched on normalised tokens (lower case, underscores split, plural endings stripped,
the longest type first); on the paper's TRUST-NAV data this reading is within one point of the
published figures. The map's side of the matching is precomputed once (see ``matching``).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from trustnav.baselines.matching import MapFacts, tokens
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
    facts: MapFacts = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self.facts = MapFacts.build(self.index)

    def handle(self, instruction: str, start: Point | None = None) -> PlanResult:
        position = start or self.index.start or ORIGIN
        plan: list[str] = []
        for part in split_instruction(instruction):
            goal = self._goal(tokens(part), position)
            if goal is not None:
                plan.append(goal)
                position = self.facts.position(goal)
        if not plan:
            return self.facts.failed(self.name, "no known object type in the instruction")
        return self.facts.executed(self.name, plan)

    def _goal(self, words: list[str], position: Point) -> str | None:
        type_name = self.facts.best_type(words)
        if type_name is None:
            return None
        named = self.facts.named_by(type_name, words)
        return self.facts.nearest(type_name, position, named or None)


def build(index: MapIndex, config: TrustnavConfig | None = None) -> RuleBasedSequentialPlanner:
    return RuleBasedSequentialPlanner(index)
