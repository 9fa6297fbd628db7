"""The paper's five map tools as plain functions over a :class:`MapIndex`.

They are what the LLM planner agent calls; each answers from the index in constant or
output-proportional time. Unknown names give an empty answer (or ``None``), never an exception,
so an agent that asks for something absent learns that it is absent.
"""

from __future__ import annotations

from trustnav.map.index import MapIndex


def get_all_types(index: MapIndex) -> list[str]:
    """Every object type in the map, sorted."""
    return sorted({entry.type for entry in index.objects.values()})


def get_all_rooms(index: MapIndex) -> list[dict[str, str]]:
    """Every room with its id, type and readable name."""
    return [{"id": r.id, "type": r.type, "name": r.name} for r in index.rooms.values()]


def get_objects_by_type(index: MapIndex, object_type: str) -> list[str]:
    """Ids of the objects of a type (case-insensitive, spaces or underscores alike)."""
    key = object_type.strip().lower()
    return list(index.by_type.get(key) or index.by_type.get(key.replace(" ", "_")) or ())


def get_objects_id_in_room(index: MapIndex, room: str) -> list[str]:
    """Ids of the objects in a room, named by its id, its type or its readable name."""
    if room in index.rooms:
        return list(index.rooms[room].object_ids)
    wanted = room.strip().lower()
    found: list[str] = []
    for entry in index.rooms.values():
        if wanted in {entry.id.lower(), entry.type.lower(), entry.name.lower()}:
            found.extend(entry.object_ids)
    return found


def get_distance(index: MapIndex, from_id: str, to_id: str) -> float | None:
    """Euclidean distance in metres between two objects, or ``None`` if either id is unknown."""
    a, b = index.objects.get(from_id), index.objects.get(to_id)
    if a is None or b is None:
        return None
    return round(a.position.distance_to(b.position), 3)
