"""The offline pipeline against generated homes it has never seen (ground truth by construction).

A regression net for the grounding engine: the generator writes instructions in many phrasings
over varied homes; RA-SGF must agree with nearly all of them.
"""

from __future__ import annotations

import json
from pathlib import Path

from trustnav import Point, build_navigator, open_map
from trustnav.bench.generator import write_suite


def test_ra_sgf_agrees_with_generated_ground_truth(tmp_path: Path) -> None:
    index_path = write_suite(tmp_path / "suite", homes=10, per_home=100, seed=0)
    total, wrong = 0, []
    for home in json.loads(index_path.read_text())["homes"]:
        navigator = build_navigator("ra-sgf", open_map(index_path.parent / home["map"]))
        data = json.loads((index_path.parent / home["dataset"]).read_text())
        start = Point(data["start"]["x"], data["start"]["y"]) if data.get("start") else None
        for entry in data["dataset"]:
            total += 1
            result = navigator.handle(entry["query"], start)
            expected_plan = entry["ground_truth"] if entry["decision"] == "execute" else []
            if (result.decision, result.plan) != (entry["decision"], expected_plan):
                wrong.append(
                    f"{home['name']}: {entry['query']!r} expected {entry['decision']} "
                    f"{expected_plan}, got {result.decision} {result.plan}"
                )
    assert total >= 1000
    assert not wrong, "\n".join(wrong)
