"""Per-instruction latency of the offline pipeline, and map load time, as maps grow.

    python benchmarks/latency.py [--sizes 1000 10000 100000] [--repeats 5]

Maps of N objects are synthesised here (N/15 rooms, 40 kinds, a few properties each); the
instructions cover all five categories. Load time is JSON parse + validation + index + grounding
vocabulary. Prints a Markdown table; nothing is asserted (speed is measured, not tested).
"""

from __future__ import annotations

import argparse
import json
import random
import statistics
import tempfile
import time
from pathlib import Path

from trustnav import Point, build_navigator, load_map
from trustnav.data import bundled_map_path
from trustnav.language.typos import preload
from trustnav.map import MapIndex

KINDS = (
    "chair table sofa lamp window desk sink bed wardrobe bookshelf tv refrigerator oven "
    "microwave toilet bathtub shower mirror plant painting rug door cabinet dresser nightstand "
    "armchair coffee_table shoe_rack printer fan heater clock vase trash_can washing_machine "
    "dishwasher piano_stool bench stool shelf"
).split()
ROOM_TYPES = ["Kitchen", "Bedroom", "Bathroom", "Office", "Living Room", "Corridor", "Storage"]
COLORS = ["red", "blue", "white", "black", "grey", "green", "brown"]
MATERIALS = ["wood", "metal", "plastic", "glass", "fabric"]

INSTRUCTIONS = [
    "Go to the sofa in kitchen 3",
    "Go to the chair",
    "go to the nearest lamp",
    "Visit the red chair in bedroom 2 and then the window in that room",
    "Go to the piano",
    "Go to the refrigerator in bathroom 1",
    "go to the closest table, then the farthest window, then a sink",
    "Make sure the desk in office 4 and the bed in bedroom 2 are checked first, then go to the tv in living room 5",
    "go to the chair closest to the printer in office 1",
    "Go to the sofaa",
]


def synthetic_map(objects: int, seed: int = 0) -> dict:
    rng = random.Random(seed)
    room_count = max(1, objects // 15)
    rooms = []
    for r in range(room_count):
        kind = ROOM_TYPES[r % len(ROOM_TYPES)]
        rooms.append(
            {
                "id": f"{kind.lower().replace(' ', '_')}_{r // len(ROOM_TYPES) + 1}",
                "type": kind,
                "objects": [],
            }
        )
    side = max(10.0, (objects * 2.0) ** 0.5)
    items = []
    for i in range(objects):
        room = rooms[i % room_count]
        kind = KINDS[rng.randrange(len(KINDS))]
        object_id = f"{kind}_{i}"
        room["objects"].append(object_id)
        items.append(
            {
                "id": object_id,
                "type": kind,
                "position": {
                    "x": round(rng.uniform(0, side), 2),
                    "y": round(rng.uniform(0, side), 2),
                },
                "properties": [
                    {"name": "color", "value": rng.choice(COLORS)},
                    {"name": "material", "value": rng.choice(MATERIALS)},
                ],
            }
        )
    return {"start": {"x": 0.0, "y": 0.0}, "rooms": rooms, "objects": items}


def measure(path: Path, repeats: int) -> dict[str, float]:
    started = time.perf_counter()
    index = MapIndex.build(load_map(path))
    navigator = build_navigator("ra-sgf", index)
    load_seconds = time.perf_counter() - started
    timings = []
    for _ in range(repeats):
        for instruction in INSTRUCTIONS:
            t0 = time.perf_counter()
            navigator.handle(instruction, Point(0.0, 0.0))
            timings.append(time.perf_counter() - t0)
    timings.sort()
    p99 = timings[min(len(timings) - 1, round(0.99 * (len(timings) - 1)))]
    return {
        "objects": len(index.objects),
        "load_ms": load_seconds * 1000,
        "median_ms": statistics.median(timings) * 1000,
        "p99_ms": p99 * 1000,
        "instructions": len(timings),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[1000, 10000, 100000])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--json", action="store_true", help="print the figures as JSON")
    args = parser.parse_args()
    preload()  # the word list for typo checks loads once per process (about 0.3 s); not a map cost
    rows = [dict(measure(bundled_map_path(), args.repeats), map="bundled smart home")]
    with tempfile.TemporaryDirectory() as tmp:
        for size in args.sizes:
            path = Path(tmp) / f"map_{size}.json"
            path.write_text(json.dumps(synthetic_map(size)))
            rows.append(dict(measure(path, args.repeats), map=f"synthetic {size:,}"))
    if args.json:
        print(json.dumps(rows, indent=2))
        return
    print("| map | objects | load (ms) | median per instruction (ms) | p99 (ms) |")
    print("|---|---:|---:|---:|---:|")
    for row in rows:
        print(
            f"| {row['map']} | {row['objects']:,} | {row['load_ms']:.1f} | {row['median_ms']:.2f} | {row['p99_ms']:.2f} |"
        )


if __name__ == "__main__":
    main()
