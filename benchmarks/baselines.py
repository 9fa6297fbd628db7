"""Per-call cost of the rule-based baselines against plain string matching.

    python benchmarks/baselines.py [--repeats 20]

Runs NSOP and RBSGP over every query of the bundled TRUST-NAV dataset and, for comparison, the
bare string work NSOP's reading needs (lower-case, whitespace split, one set lookup per word).
Prints microseconds per query in a Markdown table; nothing is asserted.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable
from functools import partial

from trustnav import build_navigator, open_map
from trustnav.bench.dataset import load_dataset
from trustnav.data import bundled_dataset_path
from trustnav.geometry import ORIGIN


def per_call(function: Callable[[str], object], queries: list[str], repeats: int) -> float:
    began = time.perf_counter()
    for _ in range(repeats):
        for query in queries:
            function(query)
    return 1e6 * (time.perf_counter() - began) / (repeats * len(queries))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=20)
    args = parser.parse_args()
    index = open_map(None)
    queries = [entry.query for entry in load_dataset(bundled_dataset_path(), index).dataset]
    types = frozenset(index.by_type)

    def plain(query: str) -> object:
        return next((w for w in query.lower().split() if w in types), None)

    rows = [("plain string matching", per_call(plain, queries, args.repeats))]
    for name in ("nsop", "rbsgp"):
        navigator = build_navigator(name, index)
        handle = partial(navigator.handle, start=ORIGIN)
        rows.append((name, per_call(handle, queries, args.repeats)))
    print(f"{len(queries)} queries x {args.repeats} repeats\n")
    print("| what | µs per query |\n|---|---:|")
    for name, micros in rows:
        print(f"| {name} | {micros:.1f} |")


if __name__ == "__main__":
    main()
