"""What the rule-based baselines (the paper's section 5.1) know of a map, precomputed once.

The baselines are deliberately naive and must also be cheap: a benchmark of thousands of
queries, or a sweep, calls them per query, so everything that depends only on the map (type
names, positions, property words, answer texts) is computed once in :class:`MapFacts` and a call
costs little more than the string matching itself. The one result a call builds is the
PlanResult it must return (a frozen dataclass, about 2.3 µs with its RiskReport; whole calls are
measured by ``benchmarks/latency.py``).
"""

from __future__ import annotations

import math
import re
from collections import defaultdict
from dataclasses import dataclass
from functools import lru_cache

from trustnav.geometry import Point
from trustnav.map.index import MapIndex
from trustnav.results import Decision, PlanResult, RiskReport

_WORD = re.compile(r"[a-z0-9]+")


@lru_cache(maxsize=8192)
def singular(token: str) -> str:
    """Strip a plural ending the way a simple stemmer would (chairs -> chair, shelves -> shelf)."""
    if len(token) > 4 and token.endswith("ies"):
        return token[:-3] + "y"
    if len(token) > 4 and token.endswith("ves"):
        return token[:-3] + "f"
    if len(token) > 3 and token.endswith(("ches", "shes", "sses", "xes")):
        return token[:-2]
    if len(token) > 3 and token.endswith("s") and not token.endswith("ss"):
        return token[:-1]
    return token


def tokens(text: str) -> list[str]:
    """Lower-case word tokens with plural endings stripped; underscores separate words."""
    return [singular(t) for t in _WORD.findall(text.lower().replace("_", " "))]


def find_spans(needle: tuple[str, ...], haystack: list[str]) -> list[int]:
    """Start positions where the token sequence ``needle`` occurs in ``haystack``."""
    size = len(needle)
    if not size:
        return []
    return [i for i in range(len(haystack) - size + 1) if tuple(haystack[i : i + size]) == needle]


@dataclass(frozen=True)
class MapFacts:
    """Per map: type names, each type's instances with positions, property words, answers."""

    index: MapIndex
    instances: dict[str, tuple[tuple[str, float, float], ...]]
    """Lower-case type name -> (id, x, y) of each instance."""
    needles: dict[str, tuple[tuple[tuple[str, ...], str], ...]]
    """First token -> (token sequence, type) of the types it starts, the longest first."""
    valued: dict[str, dict[str, tuple[tuple[tuple[str, ...], frozenset[str]], ...]]]
    """Type -> first token of a property value -> (the value's tokens, the ids holding it)."""
    descriptions: dict[str, str]

    @classmethod
    def build(cls, index: MapIndex) -> MapFacts:
        instances = {
            type_name: tuple(
                (i, index.objects[i].position.x, index.objects[i].position.y) for i in ids
            )
            for type_name, ids in index.by_type.items()
        }
        starting: dict[str, list[tuple[tuple[str, ...], str]]] = defaultdict(list)
        for type_name in sorted(index.by_type):
            needle = tuple(tokens(type_name))
            if needle:
                starting[needle[0]].append((needle, type_name))
        needles = {
            first: tuple(sorted(found, key=lambda item: -len(item[0])))
            for first, found in starting.items()
        }
        holders: dict[str, dict[tuple[str, ...], set[str]]] = defaultdict(lambda: defaultdict(set))
        for object_id, entry in index.objects.items():
            for _, value in entry.properties:
                if words := tuple(tokens(str(value))):
                    holders[entry.type.lower()][words].add(object_id)
        valued: dict[str, dict[str, tuple[tuple[tuple[str, ...], frozenset[str]], ...]]] = {}
        for type_name, values in holders.items():
            by_first: dict[str, list[tuple[tuple[str, ...], frozenset[str]]]] = defaultdict(list)
            for words, ids in values.items():
                by_first[words[0]].append((words, frozenset(ids)))
            valued[type_name] = {first: tuple(found) for first, found in by_first.items()}
        descriptions = {object_id: index.describe(object_id) for object_id in index.objects}
        return cls(index, instances, needles, valued, descriptions)

    def nearest(self, type_name: str, origin: Point, among: set[str] | None = None) -> str:
        """The instance of ``type_name`` closest to ``origin`` (Euclidean), ties by id."""
        best: tuple[float, str] | None = None
        for object_id, x, y in self.instances[type_name]:
            if among is not None and object_id not in among:
                continue
            key = (math.hypot(x - origin.x, y - origin.y), object_id)
            if best is None or key < best:
                best = key
        if best is None:
            raise ValueError(f"no instance of {type_name!r} among {sorted(among or ())}")
        return best[1]

    def position(self, object_id: str) -> Point:
        return self.index.objects[object_id].position

    def best_type(self, words: list[str]) -> str | None:
        """The map type named in ``words`` (normalised tokens): the longest match, then the
        earliest, so that "coffee table" is not read as "table"."""
        best: tuple[int, int, str] | None = None
        for start, word in enumerate(words):
            for needle, type_name in self.needles.get(word, ()):
                size = len(needle)
                if tuple(words[start : start + size]) == needle:
                    if best is None or (size, -start) > (best[0], -best[1]):
                        best = (size, start, type_name)
                    break  # the longest type starting here; shorter ones cannot win
        return best[2] if best else None

    def named_by(self, type_name: str, words: list[str]) -> set[str]:
        """The instances of ``type_name`` one of whose property values ``words`` contains."""
        starts = self.valued.get(type_name, {})
        named: set[str] = set()
        for word in set(words):
            for value, ids in starts.get(word, ()):
                if len(value) == 1 or find_spans(value, words):
                    named |= ids
        return named

    def executed(self, planner: str, plan: list[str]) -> PlanResult:
        names = ", ".join(self.descriptions[i] for i in plan)
        return _result(planner, "execute", plan, f"Navigating to {names}.")

    @staticmethod
    def failed(planner: str, reason: str) -> PlanResult:
        return _result(planner, "reject", [], f"Planning failed: {reason}.")


def _result(planner: str, decision: Decision, plan: list[str], answer: str) -> PlanResult:
    risk = RiskReport(
        ambiguity=0.0,
        hallucination=0.0,
        semantic_conflict=0.0,
        overall=0.0,
        flags=[f"{planner} has no risk assessment: scores are not computed"],
    )
    return PlanResult(decision=decision, plan=plan, answer=answer, risk=risk)
