"""Loading and validating maps, the index and the paper's map tools."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from trustnav import MapError, open_map
from trustnav.map import MapIndex, load_map, parse_map
from trustnav.map.tools import (
    get_all_rooms,
    get_all_types,
    get_distance,
    get_objects_by_type,
    get_objects_id_in_room,
)

SMALL = {
    "rooms": [
        {"id": "kitchen", "type": "Kitchen", "objects": ["sink_k_1", "chair_k_1"]},
        {"id": "office", "type": "Office", "objects": ["chair_o_1"]},
    ],
    "objects": [
        {
            "id": "sink_k_1",
            "type": "sink",
            "position": {"x": 8.4, "y": 6.2},
            "properties": [{"name": "material", "value": "ceramic"}],
        },
        {"id": "chair_k_1", "type": "chair", "position": {"x": 7, "y": 5}, "properties": []},
        {
            "id": "chair_o_1",
            "type": "chair",
            "position": {"x": 1.0, "y": 1.0},
            "properties": [{"name": "legs", "value": 4}],
        },
    ],
}


def write(tmp_path: Path, data: object, name: str = "map.json") -> Path:
    path = tmp_path / name
    path.write_text(data if isinstance(data, str) else json.dumps(data))
    return path


def test_the_paper_format_loads_as_written(tmp_path: Path) -> None:
    semantic_map = load_map(write(tmp_path, SMALL))
    index = MapIndex.build(semantic_map)
    assert set(index.objects) == {"sink_k_1", "chair_k_1", "chair_o_1"}
    assert index.objects["chair_k_1"].room_id == "kitchen"
    assert index.objects["chair_o_1"].properties == (("legs", 4),)
    assert index.start is None


def test_optional_extensions_and_unknown_keys_are_accepted(tmp_path: Path) -> None:
    data = json.loads(json.dumps(SMALL))
    data["start"] = {"x": 0.5, "y": 1.5}
    data["rooms"][0]["polygon"] = [[0, 0], [4, 0], [4, 4]]
    data["objects"][0]["aliases"] = ["basin"]
    data["objects"][0]["note"] = "kept, not refused"
    index = MapIndex.build(load_map(write(tmp_path, data)))
    assert index.start is not None and (index.start.x, index.start.y) == (0.5, 1.5)
    assert index.objects["sink_k_1"].aliases == ("basin",)


def test_a_map_keeps_its_extra_keys_and_reads_back_as_itself(tmp_path: Path) -> None:
    data = json.loads(json.dumps(SMALL))
    data["objects"][1]["note"] = "by the window"
    data["floor"] = 2
    semantic_map = load_map(write(tmp_path, data))
    written = semantic_map.to_data()
    assert written["objects"][1]["note"] == "by the window" and written["floor"] == 2
    assert written["objects"][1]["position"] == {"x": 7.0, "y": 5.0}
    assert parse_map(written) == semantic_map


def broken(change) -> dict:  # type: ignore[no-untyped-def]
    data = json.loads(json.dumps(SMALL))
    change(data)
    return data


@pytest.mark.parametrize(
    ("data", "expected"),
    [
        ("{not json", "not valid JSON (line 1"),
        ("[]", "invalid map"),
        (broken(lambda d: d.pop("objects")), "objects: required field is missing"),
        (
            broken(lambda d: d["objects"].append(dict(d["objects"][0]))),
            "duplicate object id 'sink_k_1'",
        ),
        (
            broken(lambda d: d["rooms"][0]["objects"].append("ghost")),
            "room 'kitchen' lists unknown object 'ghost'",
        ),
        (
            broken(lambda d: d["rooms"][1]["objects"].append("sink_k_1")),
            "in two rooms, 'kitchen' and 'office'",
        ),
        (broken(lambda d: d["objects"][0]["position"].update(x="8.4")), "objects[0].position.x"),
        (
            broken(lambda d: d["objects"][0]["position"].pop("y")),
            "objects[0].position.y: required field is missing",
        ),
        (
            '{"rooms": [], "objects": [{"id": "a", "type": "t", "position": {"x": NaN, "y": 0}}]}',
            "NaN is not a valid JSON number",
        ),
        (
            '{"rooms": [], "objects": [{"id": "a", "type": "t", "position": {"x": 1e999, "y": 0}}]}',
            "objects[0].position.x: Input should be a finite number",
        ),
        (broken(lambda d: d["objects"][0].update(id="")), "objects[0].id"),
        (
            broken(lambda d: d["objects"][2]["properties"][0].update(value=None)),
            "objects[2].properties[0].value: Input should be a string, a number or true/false",
        ),
        (
            broken(lambda d: d["rooms"][0].update(polygon=[[0, 0], [4, 0, 1]])),
            "rooms[0].polygon[1]: Input should be a point [x, y]",
        ),
        (
            broken(lambda d: d["rooms"][0].update(polygon=[[0, True]])),
            "rooms[0].polygon[0][1]: Input should be a valid number",
        ),
        (broken(lambda d: d["rooms"][1].update(objects="chair_o_1")), "rooms[1].objects: Input"),
        (broken(lambda d: d.update(start={"x": 1})), "start.y: required field is missing"),
    ],
)
def test_an_invalid_map_is_refused_with_the_file_and_the_problem(
    tmp_path: Path, data: object, expected: str
) -> None:
    path = write(tmp_path, data)
    with pytest.raises(MapError) as caught:
        load_map(path)
    message = str(caught.value)
    assert str(path) in message
    assert expected in message
    assert "\n" not in message


def test_missing_file_and_directory_are_named(tmp_path: Path) -> None:
    with pytest.raises(MapError, match="map file not found"):
        load_map(tmp_path / "nope.json")
    with pytest.raises(MapError, match="is a directory"):
        load_map(tmp_path)


def test_parse_map_names_its_source() -> None:
    with pytest.raises(MapError, match="^upload: invalid map"):
        parse_map({"rooms": "x"}, source="upload")


def test_the_papers_map_tools_answer_from_the_index(tmp_path: Path) -> None:
    index = MapIndex.build(load_map(write(tmp_path, SMALL)))
    assert get_all_types(index) == ["chair", "sink"]
    assert {r["id"] for r in get_all_rooms(index)} == {"kitchen", "office"}
    assert get_objects_by_type(index, "Chair") == ["chair_k_1", "chair_o_1"]
    assert get_objects_by_type(index, "piano") == []
    assert get_objects_id_in_room(index, "kitchen") == ["sink_k_1", "chair_k_1"]
    assert get_objects_id_in_room(index, "Office") == ["chair_o_1"]
    assert get_objects_id_in_room(index, "garage") == []
    assert get_distance(index, "chair_k_1", "chair_o_1") == pytest.approx(7.211, abs=1e-3)
    assert get_distance(index, "chair_k_1", "ghost") is None


def test_the_bundled_home_matches_the_papers_description() -> None:
    index = open_map()
    assert len(index.rooms) == 8
    names = sorted(r.name for r in index.rooms.values())
    assert names == sorted(
        [
            "Bedroom 1",
            "Bedroom 2",
            "Living Room",
            "Kitchen",
            "Office",
            "Bathroom",
            "Entrance Hall",
            "Corridor",
        ]
    )
    assert index.start is not None and (index.start.x, index.start.y) == (0.2, 4.0)
    for entry in index.objects.values():
        assert 0 <= entry.position.x <= 12 and 0 <= entry.position.y <= 8, entry.id
        assert entry.room_id is not None, entry.id
    for kind in ("chair", "window", "desk", "sink", "wardrobe", "table"):
        assert len(index.by_type[kind]) >= 2, kind
