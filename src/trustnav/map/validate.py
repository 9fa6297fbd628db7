"""Checking parsed JSON against the semantic-map format, field by field, in plain Python.

The first problem found (in the order of the format: rooms, then objects, then start, then the
cross-checks between them) is raised as :class:`InvalidMap` with where it is, e.g.
``objects[3].position.x: Input should be a valid number``. Plain code rather than a pydantic
model: ``trustnav plan`` loads a map on every start, and pydantic's import and schema building
would be about a third of that start. Where a problem is, is put together only once one is found
(each level adds its key as the error passes), so a large valid map costs no location strings.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any, TypeVar

from trustnav.map.model import (
    NO_EXTRA,
    MapObject,
    Position,
    Property,
    PropertyValue,
    Room,
    SemanticMap,
)

T = TypeVar("T")

_MAP_KEYS = frozenset({"rooms", "objects", "start"})
_ROOM_KEYS = frozenset({"id", "type", "objects", "polygon"})
_OBJECT_KEYS = frozenset({"id", "type", "position", "properties", "aliases"})
_POSITION_KEYS = frozenset({"x", "y"})
_PROPERTY_KEYS = frozenset({"name", "value"})


class InvalidMap(ValueError):
    """One problem with a map, and where it is (keys and list indices from the top)."""

    def __init__(self, problem: str, *where: str | int) -> None:
        super().__init__(problem)
        self.problem = problem
        self.where = list(where)

    def within(self, part: str | int) -> InvalidMap:
        """The same problem, one level further out."""
        self.where.insert(0, part)
        return self

    def __str__(self) -> str:
        location = "".join(
            f"[{part}]" if isinstance(part, int) else (f".{part}" if i else part)
            for i, part in enumerate(self.where)
        )
        return f"{location}: {self.problem}" if location else self.problem


def semantic_map(data: Any) -> SemanticMap:
    """The map that ``data`` (parsed JSON) describes, or :class:`InvalidMap` for its first problem."""
    record = _record(data)
    rooms = _field(record, "rooms", lambda items: _each(items, _room))
    objects = _field(record, "objects", lambda items: _each(items, _object))
    start = _field(record, "start", _optional_position, None)
    found = SemanticMap(rooms, objects, start, _extra(record, _MAP_KEYS))
    _check_consistent(found)
    return found


_REQUIRED: Any = object()


def _field(
    record: Mapping[str, Any], key: str, check: Callable[[Any], T], default: Any = _REQUIRED
) -> T:
    """``check(record[key])``, with ``key`` added to where any problem is."""
    if key in record:
        try:
            return check(record[key])
        except InvalidMap as exc:
            raise exc.within(key) from None
    if default is _REQUIRED:
        raise InvalidMap("required field is missing", key)
    return default


def _each(value: Any, check: Callable[[Any], T]) -> tuple[T, ...]:
    items = _list(value)
    checked = []
    for number, item in enumerate(items):
        try:
            checked.append(check(item))
        except InvalidMap as exc:
            raise exc.within(number) from None
    return tuple(checked)


def _record(value: Any) -> Mapping[str, Any]:
    if not isinstance(value, dict):
        raise InvalidMap("Input should be a valid dictionary")
    return value


def _list(value: Any) -> list[Any] | tuple[Any, ...]:
    if not isinstance(value, list | tuple):
        raise InvalidMap("Input should be a valid list")
    return value


def _text(value: Any) -> str:
    if not isinstance(value, str):
        raise InvalidMap("Input should be a valid string")
    return value


def _name(value: Any) -> str:
    if not isinstance(value, str):
        raise InvalidMap("Input should be a valid string")
    if not value:
        raise InvalidMap("String should have at least 1 character")
    return value


def _number(value: Any) -> float:
    if type(value) is not float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise InvalidMap("Input should be a valid number")
        value = float(value)
    if not math.isfinite(value):
        raise InvalidMap("Input should be a finite number")
    return value


def _texts(value: Any) -> tuple[str, ...]:
    items = _list(value)
    if all(isinstance(item, str) for item in items):
        return tuple(items)
    return _each(items, _text)  # raises, naming the first that is not


def _extra(record: Mapping[str, Any], known: frozenset[str]) -> Mapping[str, Any]:
    if record.keys() <= known:
        return NO_EXTRA
    return {key: value for key, value in record.items() if key not in known}


def _position(value: Any) -> Position:
    record = _record(value)
    x = _field(record, "x", _number)
    y = _field(record, "y", _number)
    return Position(x, y, _extra(record, _POSITION_KEYS))


def _optional_position(value: Any) -> Position | None:
    return None if value is None else _position(value)


def _property_value(value: Any) -> PropertyValue:
    if isinstance(value, str | bool | int):
        return value
    if isinstance(value, float):
        return _number(value)
    raise InvalidMap("Input should be a string, a number or true/false")


def _property(value: Any) -> Property:
    record = _record(value)
    name = _field(record, "name", _text)
    return Property(name, _field(record, "value", _property_value), _extra(record, _PROPERTY_KEYS))


def _properties(value: Any) -> tuple[Property, ...]:
    return _each(value, _property)


def _object(value: Any) -> MapObject:
    record = _record(value)
    return MapObject(
        id=_field(record, "id", _name),
        type=_field(record, "type", _name),
        position=_field(record, "position", _position),
        properties=_field(record, "properties", _properties, ()),
        aliases=_field(record, "aliases", _texts, ()),
        extra=_extra(record, _OBJECT_KEYS),
    )


def _point(value: Any) -> tuple[float, float]:
    if not isinstance(value, list | tuple) or len(value) != 2:
        raise InvalidMap("Input should be a point [x, y]")
    x, y = _each(value, _number)
    return x, y


def _polygon(value: Any) -> tuple[tuple[float, float], ...] | None:
    return None if value is None else _each(value, _point)


def _room(value: Any) -> Room:
    record = _record(value)
    return Room(
        id=_field(record, "id", _name),
        type=_field(record, "type", _name),
        objects=_field(record, "objects", _texts, ()),
        polygon=_field(record, "polygon", _polygon, None),
        extra=_extra(record, _ROOM_KEYS),
    )


def _check_consistent(found: SemanticMap) -> None:
    """Ids unique; every object a room lists exists and is listed by that room only, once."""
    seen_objects: set[str] = set()
    for obj in found.objects:
        if obj.id in seen_objects:
            raise InvalidMap(f"duplicate object id {obj.id!r}")
        seen_objects.add(obj.id)
    seen_rooms: set[str] = set()
    owner: dict[str, str] = {}
    for room in found.rooms:
        if room.id in seen_rooms:
            raise InvalidMap(f"duplicate room id {room.id!r}")
        seen_rooms.add(room.id)
        for object_id in room.objects:
            if object_id not in seen_objects:
                raise InvalidMap(f"room {room.id!r} lists unknown object {object_id!r}")
            if object_id in owner:
                where = (
                    f"twice in room {room.id!r}"
                    if owner[object_id] == room.id
                    else f"in two rooms, {owner[object_id]!r} and {room.id!r}"
                )
                raise InvalidMap(f"object {object_id!r} is listed {where}")
            owner[object_id] = room.id
