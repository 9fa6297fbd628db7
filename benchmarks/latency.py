"""Per-instruction latency of the planners against the paper's RBSGP, cold start, and map size.

    python benchmarks/latency.py [--generated 2000] [--repeats 3] [--cold-runs 20]
                                 [--sizes 10000 100000]

One run prints three Markdown tables; nothing is asserted (speed is measured, not tested):

1. per-instruction median and p99 of ``ra-sgf``, ``rbsgp``, ``nsop`` and a *reference*, on the
   bundled 206 TRUST-NAV queries and on a generated suite, with the ratio of each median to the
   reference's. The reference is the paper's RBSGP (section 5.1) written plainly here over the
   map's JSON dicts (split on "then"/"next"/"after"/punctuation, match a type name, take a named
   property's instance or the nearest): the cost of string matching, the yardstick.
2. cold start: the median of ``--cold-runs`` runs each, taken in turn, of
   ``trustnav plan "Go to the chair"`` and of ``python -c "import pydantic, typer"``, in wall
   time and in the child's CPU time.
3. maps of N synthetic objects (N/15 rooms, 40 kinds, a few properties each): load time (JSON
   parse + validation + index + grounding vocabulary), as called and with the garbage collector
   paused (``trustnav.map.loader.collector_paused``), memory the loaded map holds (tracemalloc),
   per-instruction median and p99 of ra-sgf, and the p99 once the loaded map is frozen
   (``gc.freeze()``, as a long-lived process that keeps its map would do).
"""

from __future__ import annotations

import argparse
import gc
import json
import math
import os
import random
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time
import tracemalloc
from collections.abc import Callable
from pathlib import Path
from typing import Any

from trustnav import Point, build_navigator, load_map
from trustnav.bench.dataset import read_suite_index
from trustnav.bench.generator import write_suite
from trustnav.data import bundled_dataset_path, bundled_map_path
from trustnav.language.typos import preload
from trustnav.map import MapIndex
from trustnav.map.loader import collector_paused

PLANNERS = ("ra-sgf", "rbsgp", "nsop")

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


class Reference:
    """The paper's RBSGP over plain dicts: the cost of string matching, as a yardstick."""

    SPLIT = re.compile(r"[.,;:!?]|\b(?:then|next|after)\b")
    WORD = re.compile(r"[a-z0-9]+")

    def __init__(self, semantic_map: dict[str, Any]) -> None:
        self.instances: dict[str, list[tuple[str, float, float, set[str]]]] = {}
        for obj in semantic_map["objects"]:
            values = {str(p["value"]).lower() for p in obj.get("properties", [])}
            position = (obj["position"]["x"], obj["position"]["y"])
            self.instances.setdefault(obj["type"].lower(), []).append(
                (obj["id"], *position, values)
            )
        self.types = sorted(
            ((tuple(self.words(name)), name) for name in self.instances), key=lambda t: -len(t[0])
        )

    def words(self, text: str) -> list[str]:
        return [w[:-1] if w.endswith("s") else w for w in self.WORD.findall(text.replace("_", " "))]

    def plan(self, instruction: str, x: float, y: float) -> list[str]:
        plan = []
        for part in self.SPLIT.split(instruction.lower()):
            words = self.words(part)
            text = " " + " ".join(words) + " "
            found = next((t for needle, t in self.types if f" {' '.join(needle)} " in text), None)
            if found is None:
                continue
            candidates = self.instances[found]
            named = [c for c in candidates if any(v in words for v in c[3])]
            goal = min(named or candidates, key=lambda c: math.hypot(c[1] - x, c[2] - y))
            plan.append(goal[0])
            x, y = goal[1], goal[2]
        return plan


def percentile(sorted_values: list[float], q: float) -> float:
    return sorted_values[min(len(sorted_values) - 1, round(q * (len(sorted_values) - 1)))]


def home_callables(
    map_path: Path, dataset_path: Path
) -> tuple[dict[str, Callable[[str], object]], list[str]]:
    """One call per method (the planners and the reference) on one home, and its queries."""
    index = MapIndex.build(load_map(map_path))
    data = json.loads(dataset_path.read_text(encoding="utf-8"))
    start = data.get("start") or json.loads(map_path.read_text(encoding="utf-8")).get("start")
    point = Point(start["x"], start["y"]) if start else Point(0.0, 0.0)
    calls: dict[str, Callable[[str], object]] = {}
    for name in PLANNERS:
        navigator = build_navigator(name, index)
        calls[name] = lambda q, n=navigator: n.handle(q, point)
    reference = Reference(json.loads(map_path.read_text(encoding="utf-8")))
    calls["reference"] = lambda q: reference.plan(q, point.x, point.y)
    return calls, [entry["query"] for entry in data["dataset"]]


def generated_homes(directory: Path, queries: int, seed: int) -> list[tuple[Path, Path]]:
    """Write a generated suite of about `queries` instructions (100 a home) under `directory`;
    its (map, dataset) paths, one pair a home."""
    per_home = 100
    write_suite(directory, math.ceil(queries / per_home), per_home, seed=seed)
    return [(m, d) for _, m, d in read_suite_index(directory)]


def compare(homes: list[tuple[Path, Path]], repeats: int) -> dict[str, tuple[float, float, int]]:
    """Per method: median and p99 (µs) per instruction, and the number of calls timed.

    The methods take turns on each instruction, so that a busy machine slows them alike."""
    timings: dict[str, list[float]] = {name: [] for name in (*PLANNERS, "reference")}
    clock = time.perf_counter
    for map_path, dataset_path in homes:
        calls, queries = home_callables(map_path, dataset_path)
        for query in queries:  # warm up: caches and lazy imports are not per-instruction costs
            for call in calls.values():
                call(query)
        for _ in range(repeats):
            for query in queries:
                for name, call in calls.items():
                    t0 = clock()
                    call(query)
                    timings[name].append(clock() - t0)
    out = {}
    for name, values in timings.items():
        values.sort()
        out[name] = (statistics.median(values) * 1e6, percentile(values, 0.99) * 1e6, len(values))
    return out


def cold_start(runs: int) -> list[tuple[float, float]]:
    """Median wall and CPU time (ms) of `trustnav plan "Go to the chair"` and of importing
    pydantic+typer. CPU time (user + system, of the child) is what a busy machine disturbs
    least: a preempted process waits without using CPU.

    Both run with bytecode cached (in a temporary PYTHONPYCACHEPREFIX, after one run each), as an
    installed package runs: with PYTHONDONTWRITEBYTECODE set, trustnav's own modules would be
    compiled from source on every start, and the libraries' would not."""
    trustnav = str(Path(sys.executable).with_name("trustnav"))
    commands = (
        [trustnav, "plan", "Go to the chair"],
        [sys.executable, "-c", "import pydantic, typer"],
    )
    wall: list[list[float]] = [[], []]
    cpu: list[list[float]] = [[], []]
    with tempfile.TemporaryDirectory() as cache:
        env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
        env["PYTHONPYCACHEPREFIX"] = cache
        for command in commands:
            subprocess.run(command, check=True, stdout=subprocess.DEVNULL, env=env)
        for _ in range(runs):
            for slot, command in enumerate(commands):
                used = resource.getrusage(resource.RUSAGE_CHILDREN)
                t0 = time.perf_counter()
                subprocess.run(command, check=True, stdout=subprocess.DEVNULL, env=env)
                wall[slot].append(time.perf_counter() - t0)
                done = resource.getrusage(resource.RUSAGE_CHILDREN)
                cpu[slot].append(done.ru_utime + done.ru_stime - used.ru_utime - used.ru_stime)
    return [
        (statistics.median(wall[slot]) * 1000, statistics.median(cpu[slot]) * 1000)
        for slot in (0, 1)
    ]


def time_instructions(navigator: Any, repeats: int) -> list[float]:
    timings = []
    for _ in range(repeats):
        for instruction in INSTRUCTIONS:
            t0 = time.perf_counter()
            navigator.handle(instruction, Point(0.0, 0.0))
            timings.append(time.perf_counter() - t0)
    return sorted(timings)


def build(path: Path) -> tuple[MapIndex, Any]:
    index = MapIndex.build(load_map(path))
    return index, build_navigator("ra-sgf", index)


def measure_map(path: Path, repeats: int) -> dict[str, float]:
    """Load time and per-instruction latency as the library is called, then as a long-lived
    process would load a map it keeps: collector paused while building, gc.freeze() after."""
    started = time.perf_counter()
    index, navigator = build(path)
    load_seconds = time.perf_counter() - started
    del index, navigator
    tracemalloc.start()
    before = tracemalloc.get_traced_memory()[0]
    index, navigator = build(path)
    held = tracemalloc.get_traced_memory()[0] - before
    tracemalloc.stop()
    timings = time_instructions(navigator, repeats)
    del index, navigator
    gc.collect()
    started = time.perf_counter()
    with collector_paused():
        index, navigator = build(path)
    paused_seconds = time.perf_counter() - started
    gc.freeze()
    frozen = time_instructions(navigator, repeats)
    gc.unfreeze()
    return {
        "objects": len(index.objects),
        "load_ms": load_seconds * 1000,
        "paused_load_ms": paused_seconds * 1000,
        "memory_mb": held / 1e6,
        "median_ms": statistics.median(timings) * 1000,
        "p99_ms": percentile(timings, 0.99) * 1000,
        "frozen_p99_ms": percentile(frozen, 0.99) * 1000,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--generated", type=int, default=2000, help="generated instructions")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--cold-runs", type=int, default=20)
    parser.add_argument("--sizes", type=int, nargs="*", default=[10000, 100000])
    args = parser.parse_args()
    preload()  # the word list for typo checks loads once per process (about 0.3 s); not a map cost
    with tempfile.TemporaryDirectory() as tmp:
        generated = generated_homes(Path(tmp) / "suite", args.generated, seed=1)
        suites = [
            ("bundled TRUST-NAV", [(bundled_map_path(), bundled_dataset_path())]),
            ("generated", generated),
        ]
        print("| queries | method | calls | median (µs) | p99 (µs) | median / reference |")
        print("|---|---|---:|---:|---:|---:|")
        for label, homes in suites:
            figures = compare(homes, args.repeats)
            reference = figures["reference"][0]
            for name, (median, p99, calls) in figures.items():
                print(
                    f"| {label} | {name} | {calls:,} | {median:.1f} | {p99:.1f} | "
                    f"{median / reference:.1f}x |"
                )
        if args.cold_runs:
            (plan_wall, plan_cpu), (import_wall, import_cpu) = cold_start(args.cold_runs)
            print(f"\n| cold start, median of {args.cold_runs} | wall (ms) | CPU (ms) |")
            print("|---|---:|---:|")
            print(f'| trustnav plan "Go to the chair" | {plan_wall:.0f} | {plan_cpu:.0f} |')
            print(f'| python -c "import pydantic, typer" | {import_wall:.0f} | {import_cpu:.0f} |')
            print(f"| ratio | {plan_wall / import_wall:.2f}x | {plan_cpu / import_cpu:.2f}x |")
        rows = [dict(measure_map(bundled_map_path(), args.repeats), map="bundled smart home")]
        for size in args.sizes:
            path = Path(tmp) / f"map_{size}.json"
            path.write_text(json.dumps(synthetic_map(size)))
            rows.append(dict(measure_map(path, args.repeats), map=f"synthetic {size:,}"))
    print(
        "\n| map | objects | load (ms) | load, collector paused (ms) | memory (MB) "
        "| ra-sgf median (ms) | p99 (ms) | p99 after gc.freeze() (ms) |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for row in rows:
        print(
            f"| {row['map']} | {row['objects']:,} | {row['load_ms']:.1f} | "
            f"{row['paused_load_ms']:.1f} | {row['memory_mb']:.1f} | {row['median_ms']:.2f} | "
            f"{row['p99_ms']:.2f} | {row['frozen_p99_ms']:.2f} |"
        )


if __name__ == "__main__":
    main()
