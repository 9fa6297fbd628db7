"""Small homes written in a test: objects by id, kind and position, rooms by id and type."""

from __future__ import annotations

from typing import Any

from trustnav.map import MapIndex, parse_map

Rooms = dict[str, tuple[str, list[dict[str, Any]]]]
"""Room id -> (room type, its objects)."""


def thing(oid: str, kind: str, x: float, y: float, **props: Any) -> dict[str, Any]:
    """One object in the map format, with its properties as keyword arguments."""
    return {
        "id": oid,
        "type": kind,
        "position": {"x": x, "y": y},
        "properties": [{"name": k, "value": v} for k, v in props.items()],
    }


def build_home(rooms: Rooms) -> MapIndex:
    return MapIndex.build(
        parse_map(
            {
                "rooms": [
                    {"id": rid, "type": kind, "objects": [o["id"] for o in objects]}
                    for rid, (kind, objects) in rooms.items()
                ],
                "objects": [o for _, objects in rooms.values() for o in objects],
            }
        )
    )
