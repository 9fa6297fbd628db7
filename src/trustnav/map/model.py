"""The paper's semantic-map JSON format as frozen slotted dataclasses.

The format is loaded exactly as written (``rooms`` with ``id``, ``type``, ``objects``; ``objects``
with ``id``, ``type``, ``position``, ``properties``). Optional extensions: a top-level ``start``,
a room ``polygon`` and object ``aliases``. Unknown extra keys are kept (``extra``), never
rejected, so that a map written for another tool still loads. Checking JSON against this format
is :mod:`trustnav.map.validate`'s job; these classes hold what passed.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

from trustnav.geometry import Point

PropertyValue = str | bool | int | float

NO_EXTRA: Mapping[str, Any] = MappingProxyType({})
"""The ``extra`` of a record without unknown keys: one shared empty mapping, not one per record."""


@dataclass(frozen=True, slots=True)
class Position:
    x: float
    y: float
    extra: Mapping[str, Any] = field(default_factory=lambda: NO_EXTRA)

    def point(self) -> Point:
        return Point(self.x, self.y)

    def to_data(self) -> dict[str, Any]:
        return {"x": self.x, "y": self.y, **self.extra}


@dataclass(frozen=True, slots=True)
class Property:
    name: str
    value: PropertyValue
    extra: Mapping[str, Any] = field(default_factory=lambda: NO_EXTRA)

    def to_data(self) -> dict[str, Any]:
        return {"name": self.name, "value": self.value, **self.extra}


@dataclass(frozen=True, slots=True)
class MapObject:
    id: str
    type: str
    position: Position
    properties: tuple[Property, ...] = ()
    aliases: tuple[str, ...] = ()
    extra: Mapping[str, Any] = field(default_factory=lambda: NO_EXTRA)

    def to_data(self) -> dict[str, Any]:
        return {
            "id": self.id,
            "type": self.type,
            "position": self.position.to_data(),
            "properties": [p.to_data() for p in self.properties],
            "aliases": list(self.aliases),
            **self.extra,
        }


@dataclass(frozen=True, slots=True)
class Room:
    id: str
    type: str
    objects: tuple[str, ...] = ()
    polygon: tuple[tuple[float, float], ...] | None = None
    extra: Mapping[str, Any] = field(default_factory=lambda: NO_EXTRA)

    def to_data(self) -> dict[str, Any]:
        polygon = None if self.polygon is None else [list(point) for point in self.polygon]
        return {
            "id": self.id,
            "type": self.type,
            "objects": list(self.objects),
            "polygon": polygon,
            **self.extra,
        }


@dataclass(frozen=True, slots=True)
class SemanticMap:
    rooms: tuple[Room, ...]
    objects: tuple[MapObject, ...]
    start: Position | None = None
    extra: Mapping[str, Any] = field(default_factory=lambda: NO_EXTRA)

    def to_data(self) -> dict[str, Any]:
        """The map as JSON data: every field (absent options as null), extra keys after them."""
        return {
            "rooms": [room.to_data() for room in self.rooms],
            "objects": [obj.to_data() for obj in self.objects],
            "start": self.start.to_data() if self.start else None,
            **self.extra,
        }
