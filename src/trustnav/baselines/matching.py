"""Plain token matching shared by the rule-based baselines (the paper's section 5.1).

Deliberately naive, as the paper describes them: type names are matched token by token after
lower-casing, splitting underscores and stripping plural endings. There is no synonym knowledge,
no typo tolerance and no understanding of rooms.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from trustnav.geometry import Point
from trustnav.map.index import MapIndex
from trustnav.results import PlanResult, RiskReport

_WORD = re.compile(r"[a-z0-9]+")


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


@dataclass(frozen=True, slots=True)
class TypeMatch:
    type: str
    start: int
    length: int


def find_spans(needle: tuple[str, ...], haystack: list[str]) -> list[int]:
    """Start positions where the token sequence ``needle`` occurs in ``haystack``."""
    size = len(needle)
    if not size:
        return []
    return [i for i in range(len(haystack) - size + 1) if tuple(haystack[i : i + size]) == needle]


def best_type(words: list[str], index: MapIndex) -> TypeMatch | None:
    """The most relevant map type named in ``words``: the longest match, then the earliest.

    Longest first keeps "coffee table" from being read as "table".
    """
    best: TypeMatch | None = None
    for type_name in sorted(index.by_type):
        needle = tuple(tokens(type_name))
        for position in find_spans(needle, words):
            match = TypeMatch(type_name, position, len(needle))
            if best is None or (match.length, -match.start) > (best.length, -best.start):
                best = match
    return best


def nearest(object_ids: list[str] | tuple[str, ...], index: MapIndex, origin: Point) -> str:
    """The object closest to ``origin`` (Euclidean); ties broken by id for determinism."""
    return min(object_ids, key=lambda i: (index.objects[i].position.distance_to(origin), i))


def no_risk_report(planner: str) -> RiskReport:
    return RiskReport(
        ambiguity=0.0,
        hallucination=0.0,
        semantic_conflict=0.0,
        overall=0.0,
        flags=[f"{planner} has no risk assessment: scores are not computed"],
    )


def executed(planner: str, plan: list[str], index: MapIndex) -> PlanResult:
    names = ", ".join(index.describe(i) for i in plan)
    return PlanResult(
        decision="execute",
        plan=plan,
        answer=f"Navigating to {names}.",
        risk=no_risk_report(planner),
    )


def failed(planner: str, reason: str) -> PlanResult:
    return PlanResult(
        decision="reject", answer=f"Planning failed: {reason}.", risk=no_risk_report(planner)
    )
