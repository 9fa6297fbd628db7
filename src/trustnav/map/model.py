"""The paper's semantic-map JSON format as pydantic models.

The format is loaded exactly as written (``rooms`` with ``id``, ``type``, ``objects``; ``objects``
with ``id``, ``type``, ``position``, ``properties``). Optional extensions: a top-level ``start``,
a room ``polygon`` and object ``aliases``. Unknown extra keys are kept, never rejected, so that a
map written for another tool still loads.
"""

from __future__ import annotations

from typing import Annotated

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    StrictBool,
    StrictInt,
    StrictStr,
    model_validator,
)

from trustnav.geometry import Point

FiniteFloat = Annotated[float, Field(strict=True, allow_inf_nan=False)]


class _Model(BaseModel):
    model_config = ConfigDict(extra="allow", frozen=True)


class Position(_Model):
    x: float = Field(strict=True, allow_inf_nan=False)
    y: float = Field(strict=True, allow_inf_nan=False)

    def point(self) -> Point:
        return Point(self.x, self.y)


class Property(_Model):
    name: str
    value: StrictStr | StrictBool | StrictInt | FiniteFloat


class MapObject(_Model):
    id: str = Field(min_length=1)
    type: str = Field(min_length=1)
    position: Position
    properties: list[Property] = Field(default_factory=list)
    aliases: list[str] = Field(default_factory=list)


class Room(_Model):
    id: str = Field(min_length=1)
    type: str = Field(min_length=1)
    objects: list[str] = Field(default_factory=list)
    polygon: list[tuple[float, float]] | None = Field(default=None, strict=True)


class SemanticMap(_Model):
    rooms: list[Room]
    objects: list[MapObject]
    start: Position | None = None

    @model_validator(mode="after")
    def _consistent(self) -> SemanticMap:
        seen_objects: set[str] = set()
        for obj in self.objects:
            if obj.id in seen_objects:
                raise ValueError(f"duplicate object id {obj.id!r}")
            seen_objects.add(obj.id)
        seen_rooms: set[str] = set()
        owner: dict[str, str] = {}
        for room in self.rooms:
            if room.id in seen_rooms:
                raise ValueError(f"duplicate room id {room.id!r}")
            seen_rooms.add(room.id)
            for object_id in room.objects:
                if object_id not in seen_objects:
                    raise ValueError(f"room {room.id!r} lists unknown object {object_id!r}")
                if object_id in owner:
                    where = (
                        f"twice in room {room.id!r}"
                        if owner[object_id] == room.id
                        else f"in two rooms, {owner[object_id]!r} and {room.id!r}"
                    )
                    raise ValueError(f"object {object_id!r} is listed {where}")
                owner[object_id] = room.id
        return self
