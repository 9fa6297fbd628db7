"""Visiting order on a map: the paper's nearest-first rule, shared by grounding and planners."""

from __future__ import annotations

from collections.abc import Sequence

from trustnav.geometry import Point
from trustnav.map.index import MapIndex


def nearest_first(index: MapIndex, object_ids: Sequence[str], origin: Point) -> list[str]:
    """The paper's greedy order: repeatedly the nearest unvisited target (ties by id)."""
    remaining = list(dict.fromkeys(object_ids))
    points = {i: index.objects[i].position for i in remaining}
    ordered: list[str] = []
    position = origin
    while remaining:
        nearest = min(remaining, key=lambda i: (points[i].distance_to(position), i))
        ordered.append(nearest)
        remaining.remove(nearest)
        position = points[nearest]
    return ordered
