"""Compact text views of a map for prompts.

Three sizes, for three agents: the whole map room by room (the risk agent, with positions; SLLmP,
without), and the map's vocabulary alone (the hybrid parser), whose size depends on how many
kinds, rooms and property values a home has, not on how many objects.
"""

from __future__ import annotations

import hashlib
import json

from trustnav.map.index import MapIndex, ObjectEntry

VOCABULARY_LIMIT = 200
"""At most this many entries per vocabulary list, so the hybrid prompt stays bounded."""


def _object_line(entry: ObjectEntry, positions: bool) -> str:
    parts = [f"{entry.id}: {entry.type}"]
    parts.extend(f"{name}={value}" for name, value in entry.properties)
    if entry.aliases:
        parts.append("also called " + "/".join(entry.aliases))
    if positions:
        parts.append(f"at ({entry.position.x:g}, {entry.position.y:g})")
    return "  " + "; ".join(parts)


def map_summary(index: MapIndex, *, positions: bool = True) -> str:
    """Every room with its objects (id: type; properties; position), one object a line."""
    lines: list[str] = []
    for room in index.rooms.values():
        label = room.name if room.name == room.type else f"{room.name}, a {room.type}"
        lines.append(f"Room {room.id} ({label}):")
        lines.extend(_object_line(index.objects[i], positions) for i in room.object_ids)
    homeless = [entry for entry in index.objects.values() if entry.room_id is None]
    if homeless:
        lines.append("Not in any room:")
        lines.extend(_object_line(entry, positions) for entry in homeless)
    return "\n".join(lines)


def _bounded(words: list[str]) -> str:
    shown = ", ".join(words[:VOCABULARY_LIMIT])
    hidden = len(words) - VOCABULARY_LIMIT
    return f"{shown}, and {hidden} more" if hidden > 0 else shown


def vocabulary_summary(kinds: list[str], rooms: list[str], values: list[str]) -> str:
    """The words a home understands: object kinds, room names and property values."""
    return "\n".join(
        [
            f"Object kinds: {_bounded(sorted(kinds))}",
            f"Rooms: {_bounded(sorted(rooms))}",
            f"Property values: {_bounded(sorted(values))}",
        ]
    )


def map_fingerprint(index: MapIndex) -> str:
    """A digest of the map's content: what tool answers depend on, for the response cache."""
    document = json.dumps(index.source.to_data(), separators=(",", ":"), ensure_ascii=False)
    return hashlib.sha256(document.encode("utf-8")).hexdigest()[:16]
