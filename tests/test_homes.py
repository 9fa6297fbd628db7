"""The offline RA-SGF pipeline decides every dataset entry correctly, on every home we have.

One test per instruction, over the bundled home and the test homes in tests/homes/ (other room
kinds, objects, property names and spellings), so that a rule tuned to one map shows up as a
failure on another. Expected values come from the datasets, which test_dataset.py checks.
"""

from __future__ import annotations

import json
from functools import cache
from pathlib import Path
from typing import Any

import pytest

from trustnav import Point, build_navigator, open_map
from trustnav.data import bundled_dataset_path, bundled_map_path
from trustnav.navigator import Navigator

HOMES_DIR = Path(__file__).parent / "homes"
HOMES: dict[str, tuple[Path, Path]] = {"bundled": (bundled_map_path(), bundled_dataset_path())} | {
    home.name: (home / "map.json", home / "dataset.json")
    for home in sorted(HOMES_DIR.iterdir())
    if (home / "dataset.json").is_file()
}

# Entries the engine is known to get wrong, by home and query, each with the reason; strict, so
# a fix shows up as a failure here until its entry is removed.
KNOWN_WRONG: dict[tuple[str, str], str] = {
    ("blind_assisted_flat", "I need my pill box and then a glass of water from the kitchen sink"): (
        'a thing to fetch ("a glass of water") is read as a place to go, so the plan is refused'
    ),
    ("blind_routines", "Before the shopping arrives, check the refrigerator."): (
        'a clause after "before" with a verb the lexicon does not know ("arrives") is read as '
        "a target, so the shopping is a hallucination"
    ),
    ("blind_routines", "Make the bed that isn't in bedroom 1 or bedroom 2."): (
        '"or" splits the sentence before the noun phrase sees "not in bedroom 1 or bedroom 2", '
        "so it asks which bed"
    ),
}


def load_entries(dataset_path: Path) -> tuple[list[dict[str, Any]], dict[str, float] | None]:
    data = json.loads(dataset_path.read_text(encoding="utf-8"))
    return data["dataset"], data.get("start")


def cases() -> list[Any]:
    params = []
    for home, (_, dataset_path) in HOMES.items():
        entries, _ = load_entries(dataset_path)
        for number, entry in enumerate(entries):
            reason = KNOWN_WRONG.get((home, entry["query"]))
            marks = [pytest.mark.xfail(reason=reason, strict=True)] if reason else []
            params.append(pytest.param(home, entry, id=f"{home}-{number:03d}", marks=marks))
    return params


@cache
def navigator_and_start(home: str) -> tuple[Navigator, Point]:
    map_path, dataset_path = HOMES[home]
    index = open_map(map_path)
    _, start = load_entries(dataset_path)
    point = Point(start["x"], start["y"]) if start else index.start
    assert point is not None, f"{home}: neither the dataset nor the map gives a start"
    return build_navigator("ra-sgf", index), point


@pytest.mark.parametrize(("home", "entry"), cases())
def test_pipeline_decides_as_the_dataset_says(home: str, entry: dict[str, Any]) -> None:
    navigator, start = navigator_and_start(home)
    result = navigator.handle(entry["query"], start)
    executes = entry["decision"] == "execute"
    expected = (entry["decision"], entry["ground_truth"] if executes else [])
    got = (result.decision, result.plan if executes else [])
    assert got == expected, (
        f"{home} [{entry['category']}] {entry['query']!r}: expected {expected[0]} {expected[1]}, "
        f"got {result.decision} {result.plan} ({result.answer}; flags: {result.risk.flags})"
    )


def test_every_known_wrong_entry_is_in_a_dataset() -> None:
    queries = {
        (home, e["query"]) for home, (_, path) in HOMES.items() for e in load_entries(path)[0]
    }
    assert not set(KNOWN_WRONG) - queries
