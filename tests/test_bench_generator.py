"""The generator: same seed, same bytes; and every ground truth holds against its own map."""

from __future__ import annotations

import json
import math
import os
import random
import subprocess
import sys
from collections import Counter
from functools import cache
from pathlib import Path
from typing import Any

from trustnav.bench.dataset import load_dataset, read_suite_index
from trustnav.bench.generator import composition, write_suite
from trustnav.bench.homes import ROOM_SYNONYMS, synonym_group
from trustnav.map.index import MapIndex
from trustnav.map.loader import load_map

HOMES, PER_HOME = 6, 60


def tree(root: Path) -> dict[str, bytes]:
    return {
        str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()
    }


@cache
def suite(root: str) -> list[tuple[MapIndex, dict[str, Any]]]:
    path = Path(root)
    write_suite(path, homes=HOMES, per_home=PER_HOME, seed=11)
    loaded = []
    for _, map_path, dataset_path in read_suite_index(path):
        index = MapIndex.build(load_map(map_path))
        load_dataset(dataset_path, index)  # ids exist, categories and decisions agree
        loaded.append((index, json.loads(dataset_path.read_text())))
    return loaded


def homes(tmp_path_factory: Any) -> list[tuple[MapIndex, dict[str, Any]]]:
    return suite(str(tmp_path_factory.getbasetemp() / "generated"))


def test_same_seed_same_bytes_other_seed_other_homes(tmp_path: Path) -> None:
    write_suite(tmp_path / "a", homes=3, per_home=30, seed=5)
    write_suite(tmp_path / "b", homes=3, per_home=30, seed=5)
    write_suite(tmp_path / "c", homes=3, per_home=30, seed=6)
    a, b, c = tree(tmp_path / "a"), tree(tmp_path / "b"), tree(tmp_path / "c")
    assert a == b
    assert set(a) == set(c) and a != c
    assert sorted(a) == [
        "home_000/dataset.json",
        "home_000/map.json",
        "home_001/dataset.json",
        "home_001/map.json",
        "home_002/dataset.json",
        "home_002/map.json",
        "index.json",
    ]


def test_same_bytes_across_processes_whatever_the_hash_seed(tmp_path: Path) -> None:
    """Set iteration order changes with PYTHONHASHSEED; the files must not."""
    for name, hash_seed in (("a", "1"), ("b", "2")):
        subprocess.run(
            [sys.executable, "-m", "trustnav", "generate", "--homes", "2", "--per-home", "20",
             "--seed", "4", "--out", str(tmp_path / name)],
            check=True, capture_output=True, env={**os.environ, "PYTHONHASHSEED": hash_seed},
        )  # fmt: skip
    assert tree(tmp_path / "a") == tree(tmp_path / "b")


def test_homes_vary(tmp_path_factory: Any) -> None:
    loaded = homes(tmp_path_factory)
    room_sets = {tuple(sorted(r.type for r in index.rooms.values())) for index, _ in loaded}
    sizes = {len(index.objects) for index, _ in loaded}
    assert len(room_sets) > 1 and len(sizes) > 1
    for index, _ in loaded:
        assert any(len(ids) >= 2 for ids in index.by_type.values())  # several instances of a kind


def test_category_mix_follows_the_paper_and_queries_are_distinct(tmp_path_factory: Any) -> None:
    assert sum(composition(PER_HOME).values()) == PER_HOME
    assert composition(206) == {
        "single_step": 34,
        "multi_step": 61,
        "ambiguous": 41,
        "hallucination": 40,
        "semantic_conflict": 30,
    }
    for _, data in homes(tmp_path_factory):
        entries = data["dataset"]
        assert Counter(e["category"] for e in entries) == Counter(composition(PER_HOME))
        assert len({e["query"].lower() for e in entries}) == len(entries)


def start_of(index: MapIndex, data: dict[str, Any]) -> tuple[float, float]:
    if "start" in data:
        return (data["start"]["x"], data["start"]["y"])
    assert index.start is not None
    return (index.start.x, index.start.y)


def greedy(index: MapIndex, ids: list[str], origin: tuple[float, float]) -> list[str]:
    remaining, order = list(ids), []
    while remaining:
        chosen = min(
            remaining,
            key=lambda i: math.dist(
                origin, (index.objects[i].position.x, index.objects[i].position.y)
            ),
        )
        order.append(chosen)
        remaining.remove(chosen)
        origin = (index.objects[chosen].position.x, index.objects[chosen].position.y)
    return order


def test_execute_entries_have_plans_of_the_right_length_in_nearest_first_order(
    tmp_path_factory: Any,
) -> None:
    checked_orders = 0
    for index, data in homes(tmp_path_factory):
        for entry in data["dataset"]:
            plan = entry["ground_truth"]
            if entry["category"] == "single_step":
                assert len(plan) == 1
            elif entry["category"] == "multi_step":
                assert 2 <= len(plan) <= 6 and len(set(plan)) == len(plan)
            else:
                assert plan == []
            if entry.get("template") in ("plural", "unordered_set", "list"):  # nearest-first
                assert plan == greedy(index, plan, start_of(index, data)), entry["query"]
                checked_orders += 1
            if entry.get("template") == "plural":
                assert len({index.objects[i].type for i in plan}) == 1
    assert checked_orders > 10


def test_ambiguous_entries_have_two_or_more_candidates_of_one_kind(tmp_path_factory: Any) -> None:
    for index, data in homes(tmp_path_factory):
        for entry in data["dataset"]:
            if entry["category"] == "ambiguous":
                candidates = entry["candidates"]
                assert len(candidates) >= 2
                assert len({index.objects[i].type for i in candidates}) == 1


def names_in(index: MapIndex) -> set[str]:
    found = set()
    for type_name in index.by_type:
        found.update(synonym_group(type_name.replace(" ", "_")))
        found.update(synonym_group(type_name.replace("_", " ")))
        found.add(type_name.replace("_", " "))
    return {n.replace("_", " ") for n in found}


def test_hallucinations_name_what_the_home_does_not_have(tmp_path_factory: Any) -> None:
    for index, data in homes(tmp_path_factory):
        rooms = {r.type.lower() for r in index.rooms.values()}
        for entry in data["dataset"]:
            if entry["category"] != "hallucination":
                continue
            absent = entry["absent"]
            assert absent.split(": ")[-1] in entry["query"].lower()
            if absent.startswith("room: "):
                room = absent.removeprefix("room: ")
                assert room not in rooms
                assert not any(room in group and rooms & set(group) for group in ROOM_SYNONYMS)
            else:
                assert absent not in names_in(index) and absent not in rooms


def test_conflicts_name_a_kind_that_exists_with_qualifiers_none_meets(
    tmp_path_factory: Any,
) -> None:
    for index, data in homes(tmp_path_factory):
        for entry in data["dataset"]:
            if entry["category"] != "semantic_conflict":
                continue
            conflict = entry["conflict"]
            instances = [index.objects[i] for i in index.by_type[conflict["type"].lower()]]
            assert instances
            rooms = set(conflict.get("rooms", index.rooms))
            value = conflict.get("value")
            meeting = [
                o
                for o in instances
                if o.room_id in rooms
                and (value is None or value in {str(v) for _, v in o.properties})
            ]
            assert meeting == [], entry["query"]


def test_general_words_of_other_kinds_are_never_named() -> None:
    """The gate reads "the table" as a coffee table or a nightstand too ("a head names its
    sub-kinds"), so a generated label that meant only the plain tables would be wrong."""
    from trustnav.bench.generator import Home as Builder
    from trustnav.bench.generator import generate_home, is_sub_kind

    assert is_sub_kind("coffee table", "table") and is_sub_kind("filing_cabinet", "cabinet")
    assert is_sub_kind("nightstand", "table") and is_sub_kind("armchair", "chair")
    assert not is_sub_kind("dog bed", "bed") and not is_sub_kind("table", "table")
    seen_general = 0
    for number in range(10):
        rng = random.Random(f"general:{number}")
        builder = Builder(generate_home(rng), rng, (0.0, 0.0))
        seen_general += bool(builder.general)
        for _ in range(50):
            assert builder.pick_kind(set()) not in builder.general
    assert seen_general  # the homes do hold such kinds
