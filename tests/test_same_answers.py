"""ra-sgf gives the same answers as when the snapshot was recorded, on every home we have.

Speed work must not change behaviour, so this compares decision, plan, answer, flags and risk
scores of every instruction of the bundled dataset, of every home in tests/homes/ and of a
generated suite with tests/data/answers_snapshot.json. After a deliberate change of behaviour,
record the snapshot again and review its diff:

    TRUSTNAV_RECORD_SNAPSHOT=1 python -m pytest tests/test_same_answers.py
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import pytest

from trustnav import Point, build_navigator, open_map
from trustnav.bench.dataset import read_suite_index
from trustnav.bench.generator import write_suite
from trustnav.data import bundled_dataset_path, bundled_map_path

HOMES_DIR = Path(__file__).parent / "homes"
SNAPSHOT = Path(__file__).parent / "data" / "answers_snapshot.json"
SUITE = {"homes": 4, "per_home": 75, "seed": 8}


def answers(map_path: Path, dataset_path: Path) -> list[dict[str, Any]]:
    """What ra-sgf says about every entry of one dataset, in dataset order."""
    index = open_map(map_path)
    data = json.loads(dataset_path.read_text(encoding="utf-8"))
    start = data.get("start")
    point = Point(start["x"], start["y"]) if start else index.start
    navigator = build_navigator("ra-sgf", index)
    rows = []
    for entry in data["dataset"]:
        result = navigator.handle(entry["query"], point)
        risk = result.risk
        rows.append(
            {
                "query": entry["query"],
                "decision": result.decision,
                "plan": result.plan,
                "answer": result.answer,
                "flags": risk.flags,
                "risk": [
                    round(value, 9)
                    for value in (
                        risk.ambiguity,
                        risk.hallucination,
                        risk.semantic_conflict,
                        risk.overall,
                    )
                ],
            }
        )
    return rows


def all_answers(suite_dir: Path) -> dict[str, list[dict[str, Any]]]:
    homes = {"bundled": (bundled_map_path(), bundled_dataset_path())}
    for home in sorted(HOMES_DIR.iterdir()):
        if (home / "dataset.json").is_file():
            homes[home.name] = (home / "map.json", home / "dataset.json")
    write_suite(suite_dir, SUITE["homes"], SUITE["per_home"], SUITE["seed"])
    for name, map_path, dataset_path in read_suite_index(suite_dir):
        homes[f"generated/{name}"] = (map_path, dataset_path)
    return {name: answers(*paths) for name, paths in homes.items()}


def test_every_home_gives_the_recorded_answers(tmp_path: Path) -> None:
    got = all_answers(tmp_path / "suite")
    if os.environ.get("TRUSTNAV_RECORD_SNAPSHOT"):
        SNAPSHOT.parent.mkdir(parents=True, exist_ok=True)
        SNAPSHOT.write_text(json.dumps(got, indent=1, ensure_ascii=False) + "\n", "utf-8")
        pytest.skip(f"recorded {SNAPSHOT}")
    expected = json.loads(SNAPSHOT.read_text(encoding="utf-8"))
    assert sorted(got) == sorted(expected), "the set of homes changed"
    assert sum(len(rows) for rows in got.values()) > 500
    differences = [
        f"{home} {row['query']!r}: expected {want}, got {row}"
        for home in expected
        for row, want in zip(got[home], expected[home], strict=True)
        if row != want
    ]
    assert not differences, f"{len(differences)} answers changed:\n" + "\n".join(differences[:20])
