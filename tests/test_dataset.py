"""Every TRUST-NAV entry agrees with its map and with the ordering rules of DESIGN.md.

The benchmark's figures are only as good as its ground truth, so each dataset (the bundled one
and those of the test homes in tests/homes/) is checked entry by entry: ids exist, category and
decision agree, and every multi-step plan is the nearest-first linearisation of its groups.
"""

from __future__ import annotations

import json
import re
from collections import Counter
from pathlib import Path
from typing import Any

import pytest

from trustnav import MapIndex, Point, open_map
from trustnav.data import bundled_dataset_path, bundled_map_path

HOMES_DIR = Path(__file__).parent / "homes"

DECISION_OF = {
    "single_step": "execute",
    "multi_step": "execute",
    "ambiguous": "clarify",
    "hallucination": "reject",
    "semantic_conflict": "reject",
}
# The paper's Table 2.
BUNDLED_COMPOSITION = {
    "single_step": 34,
    "multi_step": 61,
    "ambiguous": 41,
    "hallucination": 40,
    "semantic_conflict": 30,
}
# Below this gap between the nearest and the next-nearest candidate, a nearest-first order would
# hinge on rounding in the map rather than on the rule, so no ground truth may rely on it.
MIN_MARGIN_M = 0.1

HOMES = [("bundled", bundled_map_path(), bundled_dataset_path())] + [
    (home.name, home / "map.json", home / "dataset.json")
    for home in sorted(HOMES_DIR.iterdir())
    if (home / "dataset.json").is_file()
]


def load(map_path: Path, dataset_path: Path) -> tuple[MapIndex, dict[str, Any], Point]:
    index = open_map(map_path)
    data = json.loads(dataset_path.read_text(encoding="utf-8"))
    start = data.get("start")
    point = Point(start["x"], start["y"]) if start else index.start
    assert point is not None, f"{dataset_path}: neither the dataset nor the map gives a start"
    return index, data, point


def nearest_first(
    groups: list[list[str]], start: Point, index: MapIndex
) -> tuple[list[str], float]:
    """Groups in order, each visited greedily nearest-first; also the smallest winning margin."""
    here, plan, margin = start, [], float("inf")
    for group in groups:
        left = list(group)
        while left:
            ranked = sorted(left, key=lambda i: here.distance_to(index.objects[i].position))
            if len(ranked) > 1:
                gaps = [here.distance_to(index.objects[i].position) for i in ranked[:2]]
                margin = min(margin, gaps[1] - gaps[0])
            plan.append(ranked[0])
            left.remove(ranked[0])
            here = index.objects[ranked[0]].position
    return plan, margin


def normalised(query: str) -> str:
    return " ".join(re.sub(r"[^\w\s]", " ", query.lower()).split())


@pytest.fixture(scope="module", params=HOMES, ids=[name for name, _, _ in HOMES])
def home(request: pytest.FixtureRequest) -> tuple[str, MapIndex, dict[str, Any], Point]:
    name, map_path, dataset_path = request.param
    return (name, *load(map_path, dataset_path))


def test_test_homes_are_present() -> None:
    assert len(HOMES) >= 3, "tests/homes/ should hold at least two homes besides the bundled one"


def test_bundled_dataset_has_the_papers_composition() -> None:
    data = json.loads(bundled_dataset_path().read_text(encoding="utf-8"))
    assert data["start"] == {"x": 0.2, "y": 4.0}
    assert Counter(e["category"] for e in data["dataset"]) == BUNDLED_COMPOSITION


def test_every_category_is_covered(home) -> None:
    _, _, data, _ = home
    assert set(Counter(e["category"] for e in data["dataset"])) == set(DECISION_OF)


def test_decision_follows_category(home) -> None:
    _, _, data, _ = home
    wrong = [
        (e["query"], e["category"], e["decision"])
        for e in data["dataset"]
        if DECISION_OF.get(e["category"]) != e["decision"]
    ]
    assert not wrong, f"category and decision disagree: {wrong}"


def test_plans_exist_only_for_execute_and_name_map_objects(home) -> None:
    _, index, data, _ = home
    for entry in data["dataset"]:
        plan = entry["ground_truth"]
        if entry["decision"] == "execute":
            assert plan, f"{entry['query']!r}: an execute entry needs a plan"
        else:
            assert plan == [], f"{entry['query']!r}: only execute entries carry a plan"
        grouped = [i for group in entry.get("groups", []) for i in group]
        unknown = [i for i in plan + grouped if i not in index.objects]
        assert not unknown, f"{entry['query']!r}: ids not in the map: {unknown}"


def test_single_step_entries_have_one_target(home) -> None:
    _, _, data, _ = home
    for entry in data["dataset"]:
        if entry["category"] == "single_step":
            assert len(entry["ground_truth"]) == 1, entry["query"]


def test_multi_step_plans_are_the_nearest_first_order_of_their_groups(home) -> None:
    """Groups are how our own datasets record the order rule; blind writers' homes (labelled
    by their own distance scripts, kept as they wrote them) carry none and are not checked."""
    _, index, data, start = home
    if not any("groups" in entry for entry in data["dataset"]):
        pytest.skip("this dataset records no groups")
    for entry in data["dataset"]:
        if entry["category"] != "multi_step":
            continue
        query, plan = entry["query"], entry["ground_truth"]
        assert "groups" in entry, f"{query!r}: a multi-step entry needs its groups"
        assert 2 <= len(plan) <= 6, f"{query!r}: a multi-step plan has two to six targets"
        assert len(set(plan)) == len(plan), f"{query!r}: a plan visits each object once"
        expected, margin = nearest_first(entry["groups"], start, index)
        assert plan == expected, f"{query!r}: ground truth {plan}, nearest-first gives {expected}"
        assert margin >= MIN_MARGIN_M, f"{query!r}: nearest-first decided by only {margin:.2f} m"


def test_multi_step_lengths_are_spread() -> None:
    data = json.loads(bundled_dataset_path().read_text(encoding="utf-8"))
    lengths = Counter(
        len(e["ground_truth"]) for e in data["dataset"] if e["category"] == "multi_step"
    )
    assert set(lengths) == {2, 3, 4, 5, 6}
    assert lengths[2] > lengths[4] > lengths[6] and lengths[3] > lengths[5]


def test_no_instruction_is_repeated(home) -> None:
    _, _, data, _ = home
    counts = Counter(normalised(e["query"]) for e in data["dataset"])
    assert not [q for q, n in counts.items() if n > 1]
