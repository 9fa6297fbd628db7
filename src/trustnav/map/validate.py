"""Checking parsed JSON against the semantic-map format, field by field, in plain Python.

The first problem found (in the order of the format: rooms, then objects, then start, then the
cross-checks between them) is raised as :class:`InvalidMap` with where it is, e.g.
``objects[3].position.x: Input should be a valid number``. Plain code rather than a pydantic
model: ``trustnav plan`` loads a map on every start, and pydantic's import and schema building
would be about a third of that start.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from trustnav.map.model import (
    NO_EXTRA,
    MapObject,
    Position,
    Property,
    PropertyValue,
    Room,
    SemanticMap,
)

_MAP_KEYS = frozenset({"rooms", "objects", "start"})
_ROOM_KEYS = frozenset({"id", "type", "objects", "polygon"})
_OBJECT_KEYS = frozenset({"id", "type", "position", "properties", "aliases"})
_POSITION_KEYS = frozenset({"x", "y"})
_PROPERTY_KEYS = frozenset({"name", "value"})


class InvalidMap(ValueError):
    """One problem with a map, and where it is."""

    def __init__(self, where: str, problem: str) -> None:
        super().__init__(f"{where}: {problem}" if where else problem)


def semantic_map(data: Any) -> SemanticMap:
    """The map that ``data`` (parsed JSON) describes, or :class:`InvalidMap` for its first problem."""
    record = _record(data, "")
    rooms = tuple(_room(item, f"rooms[{i}]") for i, item in enumerate(_list(record, "rooms", "")))
    objects = tuple(
        _object(item, f"objects[{i}]") for i, item in enumerate(_list(record, "objects", ""))
    )
    start = record.get("start")
    found = SemanticMap(
        rooms=rooms,
        objects=objects,
        start=None if start is None else _position(start, "start"),
        extra=_extra(record, _MAP_KEYS),
    )
    _check_consistent(found)
    return found


def _record(value: Any, where: str) -> Mapping[str, Any]:
    if not isinstance(value, dict):
        raise InvalidMap(where, "Input should be a valid dictionary")
    return value


def _required(record: Mapping[str, Any], key: str, where: str) -> Any:
    if key not in record:
        raise InvalidMap(_at(where, key), "required field is missing")
    return record[key]


def _at(where: str, key: str) -> str:
    return f"{where}.{key}" if where else key


def _list(record: Mapping[str, Any], key: str, where: str, required: bool = True) -> list[Any]:
    value = _required(record, key, where) if required else record.get(key, [])
    if not isinstance(value, list | tuple):
        raise InvalidMap(_at(where, key), "Input should be a valid list")
    return list(value)


def _text(value: Any, where: str, non_empty: bool = False) -> str:
    if not isinstance(value, str):
        raise InvalidMap(where, "Input should be a valid string")
    if non_empty and not value:
        raise InvalidMap(where, "String should have at least 1 character")
    return value


def _number(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise InvalidMap(where, "Input should be a valid number")
    if not math.isfinite(value):
        raise InvalidMap(where, "Input should be a finite number")
    return float(value)


def _extra(record: Mapping[str, Any], known: frozenset[str]) -> Mapping[str, Any]:
    if len(record) <= len(known) and record.keys() <= known:
        return NO_EXTRA
    return {key: value for key, value in record.items() if key not in known}


def _position(value: Any, where: str) -> Position:
    record = _record(value, where)
    x = _number(_required(record, "x", where), f"{where}.x")
    y = _number(_required(record, "y", where), f"{where}.y")
    return Position(x, y, _extra(record, _POSITION_KEYS))


def _property_value(value: Any, where: str) -> PropertyValue:
    if isinstance(value, str | bool | int):
        return value
    if isinstance(value, float):
        return _number(value, where)
    raise InvalidMap(where, "Input should be a string, a number or true/false")


def _property(value: Any, where: str) -> Property:
    record = _record(value, where)
    return Property(
        name=_text(_required(record, "name", where), f"{where}.name"),
        value=_property_value(_required(record, "value", where), f"{where}.value"),
        extra=_extra(record, _PROPERTY_KEYS),
    )


def _object(value: Any, where: str) -> MapObject:
    record = _record(value, where)
    properties = _list(record, "properties", where, required=False)
    aliases = _list(record, "aliases", where, required=False)
    return MapObject(
        id=_text(_required(record, "id", where), f"{where}.id", non_empty=True),
        type=_text(_required(record, "type", where), f"{where}.type", non_empty=True),
        position=_position(_required(record, "position", where), f"{where}.position"),
        properties=tuple(
            _property(item, f"{where}.properties[{i}]") for i, item in enumerate(properties)
        ),
        aliases=tuple(_text(item, f"{where}.aliases[{i}]") for i, item in enumerate(aliases)),
        extra=_extra(record, _OBJECT_KEYS),
    )


def _point(value: Any, where: str) -> tuple[float, float]:
    if not isinstance(value, list | tuple) or len(value) != 2:
        raise InvalidMap(where, "Input should be a point [x, y]")
    return _number(value[0], f"{where}[0]"), _number(value[1], f"{where}[1]")


def _room(value: Any, where: str) -> Room:
    record = _record(value, where)
    room_id = _text(_required(record, "id", where), f"{where}.id", non_empty=True)
    room_type = _text(_required(record, "type", where), f"{where}.type", non_empty=True)
    objects = _list(record, "objects", where, required=False)
    polygon = None
    if record.get("polygon") is not None:
        points = _list(record, "polygon", where)
        polygon = tuple(_point(p, f"{where}.polygon[{i}]") for i, p in enumerate(points))
    return Room(
        id=room_id,
        type=room_type,
        objects=tuple(_text(item, f"{where}.objects[{i}]") for i, item in enumerate(objects)),
        polygon=polygon,
        extra=_extra(record, _ROOM_KEYS),
    )


def _check_consistent(found: SemanticMap) -> None:
    """Ids unique; every object a room lists exists and is listed by that room only, once."""
    seen_objects: set[str] = set()
    for obj in found.objects:
        if obj.id in seen_objects:
            raise InvalidMap("", f"duplicate object id {obj.id!r}")
        seen_objects.add(obj.id)
    seen_rooms: set[str] = set()
    owner: dict[str, str] = {}
    for room in found.rooms:
        if room.id in seen_rooms:
            raise InvalidMap("", f"duplicate room id {room.id!r}")
        seen_rooms.add(room.id)
        for object_id in room.objects:
            if object_id not in seen_objects:
                raise InvalidMap("", f"room {room.id!r} lists unknown object {object_id!r}")
            if object_id in owner:
                where = (
                    f"twice in room {room.id!r}"
                    if owner[object_id] == room.id
                    else f"in two rooms, {owner[object_id]!r} and {room.id!r}"
                )
                raise InvalidMap("", f"object {object_id!r} is listed {where}")
            owner[object_id] = room.id
