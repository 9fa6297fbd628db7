"""How much each finding weighs, in its risk dimension: one row per code.

A failure row gives the score of its dimension (the worst finding of a dimension is its score);
an assumption row gives the small amount a note adds, never enough to change a decision alone.
The dimension of a failure follows from the status it gives its mention.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any, Literal

from trustnav.findings import Code, Finding, Status

Dimension = Literal["ambiguity", "hallucination", "semantic_conflict"]

DIMENSION: dict[Status, Dimension] = {
    Status.AMBIGUOUS: "ambiguity",
    Status.UNRESOLVED: "ambiguity",
    Status.HALLUCINATION: "hallucination",
    Status.CONFLICT: "semantic_conflict",
    Status.CANCELLED: "semantic_conflict",
}

ASSUMPTION_RISK = 0.1


def _one_of(count: int) -> float:
    """A choice among ``count`` equally likely candidates is wrong with probability 1 - 1/n."""
    return 1.0 - 1.0 / count


def _worst_part(data: Mapping[str, Any]) -> float:
    return max(severity(part) for part in data["parts"])


SEVERITY: dict[Code, float | Callable[[Mapping[str, Any]], float]] = {
    Code.CANCELLED: 1.0,
    Code.ABSENT_KIND: 1.0,
    Code.ABSENT_VARIANT: 0.9,
    Code.ABSENT_ROOM: 0.9,
    Code.ABSENT_ROOM_NUMBER: 0.9,
    Code.KIND_NOT_IN_ROOM: 1.0,
    Code.ALL_IN_UNWANTED_ROOM: 0.9,
    Code.TWO_ROOMS: 1.0,
    Code.VALUES_CLASH: 1.0,
    Code.VALUE_DIFFERS: 0.95,
    Code.VALUE_NOT_KNOWN: 0.9,
    Code.VALUE_NOT_FOUND: 0.9,
    Code.NOTHING_LEFT: 0.9,
    Code.IN_AVOIDED_ROOM: 1.0,
    Code.TOO_FEW: 0.9,
    Code.RANK_TOO_HIGH: 0.9,
    Code.NOT_NEAR: 0.9,
    Code.NOTHING_NEAR: 0.9,
    Code.CHOICE_FAILED: _worst_part,
    Code.SEVERAL: lambda d: _one_of(d["count"]),
    Code.SEVERAL_REFERENCES: lambda d: _one_of(d["count"]),
    Code.WHICH_OF_CHOICE: lambda d: max(0.5, _one_of(max(len(d["objects"]), 2))),
    Code.NO_REFERENT: 1.0,
    Code.IT_REFERS_TO_NOTHING: 1.0,
    Code.EXCLUSION_UNCLEAR: 1.0,
    Code.AVOIDANCE_UNCLEAR: 1.0,
    Code.FARTHEST_ORDER_UNCLEAR: 1.0,
    Code.WHICH_ROOM: 1.0,
    Code.UNNAMED_ROOM: 1.0,
    Code.IN_NO_ROOM: 1.0,
    Code.PREVIOUS_IN_NO_ROOM: 1.0,
    Code.ROOM_ONLY: 1.0,
    Code.NO_KIND: 1.0,
    Code.BUILDING_PART: 1.0,
    Code.NOTHING_TO_GO_TO: 1.0,
    Code.ORDER_CONFLICT: 1.0,
    Code.TOO_LONG: 1.0,
}
"""Score of a failure in its dimension, in [0, 1]."""

ASSUMPTIONS: dict[Code, tuple[Dimension, float, int]] = {
    Code.UNCHECKED: ("semantic_conflict", ASSUMPTION_RISK, 1),
    Code.READ_AS: ("ambiguity", ASSUMPTION_RISK, 2),
}
"""Notes that add risk: (dimension, amount per note, at most this many notes counted)."""


def severity(finding: Finding) -> float:
    row = SEVERITY.get(finding.code, 0.0)
    return row(finding.data) if callable(row) else row
