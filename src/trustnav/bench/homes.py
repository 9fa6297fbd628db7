"""Procedural homes for the generated benchmark: rooms, objects, properties and positions.

Every home varies in which rooms it has (and how many bedrooms and bathrooms), their sizes, what
stands in them, how types, properties and ids are spelt, and where the robot starts. The layout
is a floor plan of rectangular rooms; objects keep a minimum spacing so that no two are at the
same distance from anywhere by accident.
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field
from typing import Any

SYNONYMS: tuple[tuple[str, ...], ...] = (
    ("tv", "television"),
    ("sofa", "couch"),
    ("refrigerator", "fridge"),
    ("wardrobe", "closet"),
    ("sink", "wash basin"),
    ("bookshelf", "bookcase"),
)
"""Synonym groups: a map uses one member, an instruction may use any."""

COLOURS = ("red", "blue", "green", "black", "white", "grey", "brown", "yellow", "beige", "orange")
MATERIALS = ("wooden", "metal", "leather", "fabric", "glass", "plastic", "ceramic", "marble")
SIZES = ("small", "large")
SHAPES = ("round", "square", "rectangular")
DIMENSIONS: dict[str, tuple[str, ...]] = {
    "colour": COLOURS,
    "material": MATERIALS,
    "size": SIZES,
    "shape": SHAPES,
}
"""Property dimensions an instruction may name as an adjective ("the red chair")."""

# kind -> property dimensions that make sense for it
KINDS: dict[str, tuple[str, ...]] = {
    "chair": ("colour", "material"),
    "table": ("material", "shape", "size"),
    "desk": ("colour", "material", "size"),
    "lamp": ("colour", "size"),
    "plant": ("size",),
    "window": ("size", "shape"),
    "door": ("colour", "material"),
    "mirror": ("shape", "size"),
    "painting": ("size",),
    "shelf": ("material", "colour"),
    "coffee_table": ("material", "shape"),
    "coffee_machine": ("colour",),
    "sofa": ("colour", "material"),
    "armchair": ("colour", "material"),
    "tv": ("size",),
    "bookshelf": ("material", "colour"),
    "rug": ("colour", "shape"),
    "refrigerator": ("colour", "size"),
    "oven": ("colour",),
    "microwave": ("colour",),
    "dishwasher": (),
    "sink": ("material",),
    "toaster": ("colour",),
    "kettle": ("colour", "material"),
    "trash_can": ("colour", "size"),
    "cabinet": ("material", "colour"),
    "bed": ("size", "colour"),
    "wardrobe": ("material", "colour"),
    "nightstand": ("material", "colour"),
    "dresser": ("material",),
    "toilet": (),
    "bathtub": ("colour",),
    "shower": (),
    "towel_rack": ("material",),
    "washing_machine": ("colour",),
    "dryer": ("colour",),
    "printer": ("colour", "size"),
    "filing_cabinet": ("colour", "material"),
    "computer": ("size",),
    "whiteboard": ("size",),
    "shoe_rack": ("material",),
    "coat_rack": ("material",),
    "umbrella_stand": ("colour",),
    "toy_box": ("colour",),
    "crib": ("colour",),
    "ironing_board": (),
    "workbench": ("material",),
    "bicycle": ("colour",),
    "car": ("colour",),
    "tool_cabinet": ("colour",),
    "speaker": ("colour", "size"),
    "clock": ("shape", "colour"),
    "fan": ("size",),
    "heater": ("size",),
    "vase": ("colour", "material"),
    "piano": ("colour",),
}

NEVER_PRESENT = (
    "aquarium",
    "fireplace",
    "treadmill",
    "telescope",
    "harp",
    "jukebox",
    "pool table",
    "hot tub",
    "server rack",
    "wine rack",
    "drum kit",
    "pinball machine",
    "rocking horse",
    "grand piano",
    "chandelier",
    "dartboard",
    "hammock",
    "fish tank",
)
"""Object kinds no generated home ever has (besides every kind a given home lacks)."""

ROOM_SYNONYMS: tuple[tuple[str, ...], ...] = (
    ("office", "study"),
    ("hallway", "corridor", "entrance hall"),
)
"""Room words a person uses for one another: none is "absent" while another is there."""

ABSENT_ROOMS = ("attic", "basement", "gym", "library", "wine cellar", "sunroom", "pantry", "porch")
"""Room words no generated home ever has."""

# room type -> (kind, minimum count, maximum count); several bedrooms/bathrooms share a type
ROOMS: dict[str, tuple[tuple[str, int, int], ...]] = {
    "Kitchen": (
        ("refrigerator", 1, 1),
        ("oven", 1, 1),
        ("microwave", 0, 1),
        ("dishwasher", 0, 1),
        ("sink", 1, 1),
        ("coffee_machine", 0, 1),
        ("toaster", 0, 1),
        ("kettle", 0, 1),
        ("trash_can", 0, 1),
        ("table", 0, 1),
        ("chair", 1, 4),
        ("cabinet", 0, 2),
        ("window", 0, 2),
        ("plant", 0, 1),
    ),
    "Living Room": (
        ("sofa", 1, 2),
        ("armchair", 0, 2),
        ("coffee_table", 0, 1),
        ("tv", 1, 1),
        ("bookshelf", 0, 2),
        ("lamp", 1, 2),
        ("plant", 0, 2),
        ("chair", 0, 2),
        ("window", 1, 3),
        ("rug", 0, 1),
        ("speaker", 0, 2),
        ("clock", 0, 1),
        ("piano", 0, 1),
        ("painting", 0, 2),
        ("fan", 0, 1),
        ("vase", 0, 1),
    ),
    "Dining Room": (
        ("table", 1, 1),
        ("chair", 2, 6),
        ("cabinet", 0, 1),
        ("plant", 0, 1),
        ("window", 0, 2),
        ("painting", 0, 1),
        ("vase", 0, 1),
        ("clock", 0, 1),
    ),
    "Bedroom": (
        ("bed", 1, 1),
        ("wardrobe", 0, 1),
        ("nightstand", 1, 2),
        ("lamp", 0, 2),
        ("dresser", 0, 1),
        ("mirror", 0, 1),
        ("window", 1, 2),
        ("chair", 0, 1),
        ("desk", 0, 1),
        ("rug", 0, 1),
        ("fan", 0, 1),
        ("heater", 0, 1),
    ),
    "Bathroom": (
        ("toilet", 1, 1),
        ("sink", 1, 2),
        ("bathtub", 0, 1),
        ("shower", 0, 1),
        ("mirror", 1, 1),
        ("towel_rack", 0, 1),
        ("washing_machine", 0, 1),
        ("trash_can", 0, 1),
        ("cabinet", 0, 1),
    ),
    "Office": (
        ("desk", 1, 2),
        ("chair", 1, 3),
        ("printer", 0, 1),
        ("filing_cabinet", 0, 2),
        ("bookshelf", 0, 1),
        ("computer", 0, 2),
        ("lamp", 0, 1),
        ("whiteboard", 0, 1),
        ("plant", 0, 1),
        ("shelf", 0, 1),
        ("window", 0, 1),
    ),
    "Hallway": (
        ("door", 1, 2),
        ("shoe_rack", 0, 1),
        ("coat_rack", 0, 1),
        ("mirror", 0, 1),
        ("plant", 0, 1),
        ("painting", 0, 1),
        ("umbrella_stand", 0, 1),
        ("clock", 0, 1),
        ("lamp", 0, 1),
    ),
    "Laundry Room": (
        ("washing_machine", 1, 1),
        ("dryer", 0, 1),
        ("ironing_board", 0, 1),
        ("shelf", 0, 2),
        ("sink", 0, 1),
        ("trash_can", 0, 1),
    ),
    "Garage": (
        ("car", 0, 1),
        ("workbench", 1, 1),
        ("bicycle", 0, 2),
        ("tool_cabinet", 0, 1),
        ("shelf", 0, 2),
        ("door", 0, 1),
    ),
    "Kids Room": (
        ("bed", 1, 1),
        ("toy_box", 1, 1),
        ("desk", 0, 1),
        ("chair", 0, 1),
        ("lamp", 0, 1),
        ("shelf", 0, 1),
        ("crib", 0, 1),
        ("rug", 0, 1),
    ),
    "Study": (
        ("desk", 1, 1),
        ("chair", 1, 2),
        ("bookshelf", 1, 2),
        ("lamp", 0, 1),
        ("computer", 0, 1),
        ("armchair", 0, 1),
    ),
    "Balcony": (("plant", 1, 3), ("chair", 0, 2), ("table", 0, 1)),
}
HALLWAY_NAMES = ("Hallway", "Entrance Hall", "Corridor")
OPTIONAL_ROOMS = (
    "Dining Room",
    "Office",
    "Laundry Room",
    "Garage",
    "Kids Room",
    "Study",
    "Balcony",
)
MIN_SPACING = 0.6
"""Metres between any two objects of a room."""


@dataclass
class GeneratedRoom:
    id: str
    type: str
    number: int | None
    """1, 2, ... when several rooms share the type (Bedroom 1, Bedroom 2), else None."""
    box: tuple[float, float, float, float]
    objects: list[str] = field(default_factory=list)


@dataclass
class GeneratedObject:
    id: str
    kind: str
    """The catalogue kind (synonym groups use their first member)."""
    type: str
    """The type as written in this map (a synonym or spelling variant of the kind)."""
    room: str
    x: float
    y: float
    properties: list[tuple[str, str | int | float]]
    aliases: list[str] = field(default_factory=list)
    """Names a household gives one object ("grandma's armchair"): the map's aliases."""


@dataclass
class GeneratedHome:
    rooms: list[GeneratedRoom]
    objects: list[GeneratedObject]
    start: tuple[float, float]
    type_names: dict[str, str]
    """kind -> the type name this map uses for it."""
    colour_name: str
    """"color" or "colour": the property name this map uses."""

    def map_json(self) -> dict[str, Any]:
        return {
            "start": {"x": self.start[0], "y": self.start[1]},
            "rooms": [
                {
                    "id": room.id,
                    "type": room.type,
                    "objects": room.objects,
                    "polygon": _polygon(room.box),
                }
                for room in self.rooms
            ],
            "objects": [
                {
                    "id": obj.id,
                    "type": obj.type,
                    "position": {"x": obj.x, "y": obj.y},
                    "properties": [{"name": n, "value": v} for n, v in obj.properties],
                    **({"aliases": obj.aliases} if obj.aliases else {}),
                }
                for obj in self.objects
            ],
        }


def _polygon(box: tuple[float, float, float, float]) -> list[list[float]]:
    x0, y0, x1, y1 = box
    return [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]


def synonym_group(kind: str) -> tuple[str, ...]:
    for group in SYNONYMS:
        if kind in group:
            return group
    return (kind,)


def _room_types(rng: random.Random) -> list[str]:
    types = [rng.choice(HALLWAY_NAMES), "Kitchen", "Living Room"]
    types += ["Bedroom"] * rng.choice((1, 2, 2, 3))
    types += ["Bathroom"] * rng.choice((1, 1, 2))
    types += rng.sample(OPTIONAL_ROOMS, rng.randint(0, 4))
    return types


def _room_id(room_type: str, number: int | None, style: str) -> str:
    words = room_type.lower().split()
    base = {"snake": "_".join(words), "compact": "".join(words), "kebab": "-".join(words)}[style]
    if number is None:
        return base
    return {"snake": f"{base}_{number}", "compact": f"{base}{number}", "kebab": f"{base}-{number}"}[
        style
    ]


def _layout(rng: random.Random, count: int) -> list[tuple[float, float, float, float]]:
    """Rectangles in two rows (rooms of varied widths and depths), as a simple floor plan."""
    boxes = []
    per_row = (count + 1) // 2
    depths = (round(rng.uniform(3.0, 6.0), 1), round(rng.uniform(3.0, 6.0), 1))
    for row in range(2):
        x = 0.0
        y0 = 0.0 if row == 0 else depths[0]
        for _ in range(per_row if row == 0 else count - per_row):
            width = round(rng.uniform(3.0, 7.0), 1)
            boxes.append((round(x, 2), y0, round(x + width, 2), round(y0 + depths[row], 2)))
            x += width
    return boxes


def _place(
    rng: random.Random, box: tuple[float, float, float, float], taken: list[tuple[float, float]]
) -> tuple[float, float] | None:
    x0, y0, x1, y1 = box
    for _ in range(200):
        point = (
            round(rng.uniform(x0 + 0.4, x1 - 0.4), 2),
            round(rng.uniform(y0 + 0.4, y1 - 0.4), 2),
        )
        if all((point[0] - a) ** 2 + (point[1] - b) ** 2 >= MIN_SPACING**2 for a, b in taken):
            return point
    return None


def _object_id(style: str, type_name: str, room: GeneratedRoom, serial: int, per_type: int) -> str:
    slug = type_name.replace(" ", "_")
    if style == "typed":
        return f"{slug}_{per_type}"
    if style == "room":
        return f"{room.id.replace('-', '_')}_{slug}_{per_type}"
    if style == "code":
        return f"obj_{serial:03d}"
    abbreviation = "".join(word[0] for word in room.id.replace("-", "_").split("_") if word)
    return f"{slug}_{abbreviation}_{per_type}"


def _properties(
    rng: random.Random, kind: str, colour_name: str
) -> list[tuple[str, str | int | float]]:
    found: list[tuple[str, str | int | float]] = []
    for dimension in KINDS[kind]:
        if rng.random() < 0.7:
            name = colour_name if dimension == "colour" else dimension
            found.append((name, rng.choice(DIMENSIONS[dimension])))
    if rng.random() < 0.25:
        found.append(("height_cm", rng.randint(30, 210)))
    if rng.random() < 0.15:
        found.append(("condition", rng.choice(("new", "used", "worn"))))
    return found


OWNERS = ("grandma", "grandpa", "mum", "dad", "anna", "tom", "lea", "sam")
OWNED_KINDS = ("chair", "armchair", "desk", "bed", "lamp", "bicycle", "sofa")


def _name_some(rng: random.Random, objects: list[GeneratedObject]) -> None:
    """Give up to two objects an owner's name, as households do ("dad's desk")."""
    owned = [o for o in objects if o.kind in OWNED_KINDS]
    owners = rng.sample(OWNERS, len(OWNERS))
    for obj in rng.sample(owned, min(len(owned), rng.randint(0, 2))):
        obj.aliases.append(f"{owners.pop()}'s {obj.type.replace('_', ' ')}")


def generate_home(rng: random.Random) -> GeneratedHome:
    types = _room_types(rng)
    room_style = rng.choice(("snake", "compact", "kebab"))
    id_style = rng.choice(("typed", "room", "code", "abbreviated"))
    colour_name = rng.choice(("color", "colour"))
    spelling = rng.choice(("underscore", "space"))
    type_names = {}
    for kind in KINDS:
        name = rng.choice(synonym_group(kind)) if len(synonym_group(kind)) > 1 else kind
        type_names[kind] = (
            name.replace(" ", "_") if spelling == "underscore" else name.replace("_", " ")
        )
    boxes = _layout(rng, len(types))
    rng.shuffle(boxes)
    rooms: list[GeneratedRoom] = []
    numbers: dict[str, int] = {}
    for room_type, box in zip(types, boxes, strict=True):
        shared = types.count(room_type) > 1
        numbers[room_type] = numbers.get(room_type, 0) + 1
        number = numbers[room_type] if shared else None
        rooms.append(GeneratedRoom(_room_id(room_type, number, room_style), room_type, number, box))
    objects: list[GeneratedObject] = []
    per_type: dict[str, int] = {}
    for room in rooms:
        inventory = ROOMS["Hallway" if room.type in HALLWAY_NAMES else room.type]
        taken: list[tuple[float, float]] = []
        for kind, low, high in inventory:
            for _ in range(rng.randint(low, high)):
                point = _place(rng, room.box, taken)
                if point is None:
                    continue
                taken.append(point)
                type_name = type_names[kind]
                per_type[type_name] = per_type.get(type_name, 0) + 1
                object_id = _object_id(
                    id_style, type_name, room, len(objects) + 1, per_type[type_name]
                )
                objects.append(
                    GeneratedObject(
                        object_id,
                        kind,
                        type_name,
                        room.id,
                        point[0],
                        point[1],
                        _properties(rng, kind, colour_name),
                    )
                )
                room.objects.append(object_id)
    _name_some(rng, objects)
    entrance = rooms[0].box
    start = (
        round(rng.uniform(entrance[0] + 0.3, entrance[2] - 0.3), 2),
        round(rng.uniform(entrance[1] + 0.3, entrance[3] - 0.3), 2),
    )
    return GeneratedHome(rooms, objects, start, type_names, colour_name)
