"""An index over a semantic map: objects by id, type, room and property, built once per map.

Every question the grounding engine or the paper's tools ask is a dictionary lookup here, never
a scan over all objects.
"""

from __future__ import annotations

import re
from collections import defaultdict
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

from trustnav.geometry import Point
from trustnav.map.model import SemanticMap


@dataclass(frozen=True, slots=True)
class ObjectEntry:
    id: str
    type: str
    position: Point
    properties: tuple[tuple[str, str | int | float | bool], ...]
    aliases: tuple[str, ...]
    room_id: str | None

    def property_text(self) -> str:
        return ", ".join(f"{name}: {value}" for name, value in self.properties)


@dataclass(frozen=True, slots=True)
class RoomEntry:
    id: str
    type: str
    object_ids: tuple[str, ...]
    name: str  # how a person would call it, e.g. "Bedroom 1"


def room_display_name(room_id: str, room_type: str, type_is_shared: bool) -> str:
    """A readable room name: the type; where several rooms share it, the id made readable
    ("bedroom_2" -> "Bedroom 2"), or the type with the id when the id does not say it."""
    if not type_is_shared:
        return room_type
    words = re.findall(r"[A-Za-z]+|[0-9]+", room_id)
    readable = " ".join(w.capitalize() if not w.isdigit() else w for w in words) or room_type
    type_words = {w.lower() for w in room_type.replace("_", " ").split()}
    if type_words & {w.lower() for w in words}:
        return readable
    return f"{room_type} ({room_id})"


@dataclass(frozen=True)
class MapIndex:
    """Read-only lookups over one map. Build it with :meth:`build`."""

    objects: Mapping[str, ObjectEntry]
    rooms: Mapping[str, RoomEntry]
    by_type: Mapping[str, tuple[str, ...]]
    by_room: Mapping[str, tuple[str, ...]]
    by_property: Mapping[tuple[str, str], frozenset[str]]
    start: Point | None
    source: SemanticMap = field(repr=False)

    @classmethod
    def build(cls, semantic_map: SemanticMap) -> MapIndex:
        room_of: dict[str, str] = {}
        for room in semantic_map.rooms:
            for object_id in room.objects:
                room_of[object_id] = room.id
        objects: dict[str, ObjectEntry] = {}
        by_type: dict[str, list[str]] = defaultdict(list)
        by_property: dict[tuple[str, str], set[str]] = defaultdict(set)
        for obj in semantic_map.objects:
            entry = ObjectEntry(
                id=obj.id,
                type=obj.type,
                position=obj.position.point(),
                properties=tuple((p.name, p.value) for p in obj.properties),
                aliases=tuple(obj.aliases),
                room_id=room_of.get(obj.id),
            )
            objects[obj.id] = entry
            by_type[obj.type.lower()].append(obj.id)
            for name, value in entry.properties:
                by_property[(name.lower(), str(value).lower())].add(obj.id)
        type_counts: dict[str, int] = defaultdict(int)
        for room in semantic_map.rooms:
            type_counts[room.type.lower()] += 1
        rooms = {
            room.id: RoomEntry(
                id=room.id,
                type=room.type,
                object_ids=tuple(room.objects),
                name=room_display_name(room.id, room.type, type_counts[room.type.lower()] > 1),
            )
            for room in semantic_map.rooms
        }
        return cls(
            objects=MappingProxyType(objects),
            rooms=MappingProxyType(rooms),
            by_type=MappingProxyType({k: tuple(v) for k, v in by_type.items()}),
            by_room=MappingProxyType({r.id: r.object_ids for r in rooms.values()}),
            by_property=MappingProxyType({k: frozenset(v) for k, v in by_property.items()}),
            start=semantic_map.start.point() if semantic_map.start else None,
            source=semantic_map,
        )

    def room_name_of(self, object_id: str) -> str:
        room_id = self.objects[object_id].room_id
        return self.rooms[room_id].name if room_id else "no room"

    def describe(self, object_id: str) -> str:
        """``sofa_1 (Living Room, color: grey)``: what a person needs to tell objects apart."""
        entry = self.objects[object_id]
        details = [self.room_name_of(object_id)]
        if entry.properties:
            details.append(entry.property_text())
        return f"{object_id} ({'; '.join(details)})"
