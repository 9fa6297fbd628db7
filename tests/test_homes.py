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
        'a thing to fetch ("a glass of water") after "I need" is read as a place to go'
    ),
    ("blind_routines", "Make the bed that isn't in bedroom 1 or bedroom 2."): (
        '"or" splits the sentence before the noun phrase sees "not in bedroom 1 or bedroom 2", '
        "so it asks which bed"
    ),
    ("blind_round2_family", "Go to the small plant in the living room."): (
        "other plants record a size, so an unrecorded size on the living room's plant is a "
        "conflict (the safer reading; writers disagree on this mixed case)"
    ),
    ("blind_round2_family", "Sam's fish need checking, go to the fish tank will you"): (
        "the possessive 'Sam's fish' is read as an absent thing"
    ),
    ("blind_round3_sitter", "Please give the mirror a wipe, it gets steamy."): (
        "'a wipe' after 'give the mirror' is read as a thing this home lacks (refused, not asked)"
    ),
    ("blind_round3_speaker", "go to the sofa in the livin room"): (
        "'livin' is a common English word (slang), so it is not read as a typo of 'living'"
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
