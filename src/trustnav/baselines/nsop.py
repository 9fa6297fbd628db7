"""Baseline 1, NSOP (Nearest Semantic Object Planner), read the way the published runs read it.

The paper's section 5.1: one goal per instruction, the nearest instance (from the start) of the
object type matched in the instruction. How the published NSOP matches a type, which this
follows exactly so that rerunning the paper's Table 3 and Table 4 gives the paper's baseline:

- the instruction is split on whitespace and each word is lower-cased, punctuation left
  attached ("chair." is not "chair");
- a word names a type only if it equals a type name of the map, so a multi-word type such as
  ``coffee_table`` never matches;
- the first such word, in sentence order, gives the goal type; its instance nearest to the start
  (Euclidean) is the goal;
- no such word: planning fails (reject).

No sequencing, rooms, properties, plurals or synonyms.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from trustnav.baselines.matching import MapFacts
from trustnav.config import TrustnavConfig
from trustnav.geometry import ORIGIN, Point
from trustnav.map.index import MapIndex
from trustnav.results import PlanResult


def goal_type(instruction: str, type_names: frozenset[str]) -> str | None:
    """The first whitespace-separated, lower-cased word that equals a type name, if any."""
    for word in instruction.lower().split():
        if word in type_names:
            return word
    return None


@dataclass
class NearestSemanticObjectPlanner:
    index: MapIndex
    name: str = "nsop"
    facts: MapFacts = field(init=False, repr=False)
    type_names: frozenset[str] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self.facts = MapFacts.build(self.index)
        self.type_names = frozenset(self.index.by_type)

    def handle(self, instruction: str, start: Point | None = None) -> PlanResult:
        origin = start or self.index.start or ORIGIN
        found = goal_type(instruction, self.type_names)
        if found is None:
            return self.facts.failed(self.name, "no known object type in the instruction")
        return self.facts.executed(self.name, [self.facts.nearest(found, origin)])


def build(index: MapIndex, config: TrustnavConfig | None = None) -> NearestSemanticObjectPlanner:
    return NearestSemanticObjectPlanner(index)
