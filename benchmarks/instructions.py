"""CPU instructions per query of the planners against the paper's RBSGP, counted by callgrind.

    python benchmarks/instructions.py [--repeats 2] [--generated 300]

Wall time on a shared 2-core machine varies by 5 % or more from run to run, too much to judge a
change of a few percent; the number of instructions a query executes varies far less. For each
method (``ra-sgf``, ``rbsgp``, ``nsop`` and the reference of ``latency.py``) and each suite (the
bundled 206 TRUST-NAV queries and a generated suite, seed 0), this script runs itself under
``valgrind --tool=callgrind``: every child loads the suite's homes and makes one warm-up pass of
all four methods over every query, then the measured method answers every query ``--repeats``
times; one child per suite answers none. The difference of the two totals, divided by the calls,
is the method's instructions per query: start-up, imports, map loading and warm-up cancel out.
Children run with PYTHONHASHSEED=0, so set and dict orders, and thus the counts, repeat.

Prints one line of what was measured and a Markdown table; nothing is asserted (speed is
measured, not tested). Needs valgrind (``apt-get install valgrind``); at the defaults it runs
ten children, about 3.5 minutes on a shared 2-core machine.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from latency import PLANNERS, generated_homes, home_callables

from trustnav.bench.dataset import read_suite_index
from trustnav.data import bundled_dataset_path, bundled_map_path

METHODS = (*PLANNERS, "reference")
NONE = "none"  # the child that answers nothing after the warm-up: the baseline
TOTAL = re.compile(r"^(?:totals|summary):\s*(\d+)", re.MULTILINE)


def callgrind_instructions(path: Path) -> int:
    """Total instructions (Ir) in a callgrind output file: the first figure of its ``totals:``
    line, or of its ``summary:`` line (callgrind writes one or the other, Ir first)."""
    found = TOTAL.search(path.read_text(encoding="utf-8", errors="replace"))
    if found is None:
        raise ValueError(f"{path}: no 'totals:' or 'summary:' line")
    return int(found.group(1))


def homes_of(suite: Path | None) -> list[tuple[Path, Path]]:
    if suite is None:
        return [(bundled_map_path(), bundled_dataset_path())]
    return [(m, d) for _, m, d in read_suite_index(suite)]


def query_count(dataset_path: Path) -> int:
    return len(json.loads(dataset_path.read_text(encoding="utf-8"))["dataset"])


def child(method: str, suite: Path | None, repeats: int) -> None:
    """Warm up every method on every query, then answer them `repeats` times with `method`."""
    homes = [home_callables(m, d) for m, d in homes_of(suite)]
    for calls, queries in homes:
        for query in queries:
            for call in calls.values():
                call(query)
    if method == NONE:
        return
    for _ in range(repeats):
        for calls, queries in homes:
            call = calls[method]
            for query in queries:
                call(query)


def counted(valgrind: str, method: str, suite: Path | None, repeats: int, tmp: Path) -> int:
    """Instructions one child executes, start-up and exit included."""
    out = tmp / f"callgrind.{method}"
    command = [
        valgrind,
        "--tool=callgrind",
        f"--callgrind-out-file={out}",
        sys.executable,
        str(Path(__file__).resolve()),
        "--child",
        method,
        "--repeats",
        str(repeats),
    ]
    if suite is not None:
        command += ["--suite", str(suite)]
    env = dict(os.environ, PYTHONHASHSEED="0")
    done = subprocess.run(command, env=env, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"{' '.join(command)} failed:\n{done.stderr[-2000:]}")
    try:
        return callgrind_instructions(out)
    finally:
        out.unlink(missing_ok=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--repeats", type=int, default=2, help="passes over the queries measured (default 2)"
    )
    parser.add_argument(
        "--generated", type=int, default=300, help="generated instructions (default 300)"
    )
    parser.add_argument("--child", choices=(*METHODS, NONE), help=argparse.SUPPRESS)
    parser.add_argument("--suite", type=Path, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child(args.child, args.suite, args.repeats)
        return
    if args.repeats < 1:
        parser.error("--repeats must be at least 1")
    valgrind = shutil.which("valgrind")
    if valgrind is None:
        sys.exit("valgrind not found: apt-get install valgrind")
    with tempfile.TemporaryDirectory() as name:
        tmp = Path(name)
        generated = tmp / "suite"
        suites: list[tuple[str, Path | None]] = [("bundled TRUST-NAV", None)]
        if args.generated > 0:
            generated_homes(generated, args.generated, seed=0)
            suites.append(("generated", generated))
        rows = []
        for label, suite in suites:
            queries = sum(query_count(d) for _, d in homes_of(suite))
            base = counted(valgrind, NONE, suite, 0, tmp)
            figures = {
                method: (counted(valgrind, method, suite, args.repeats, tmp) - base)
                / (args.repeats * queries)
                for method in METHODS
            }
            rows.append((label, queries, figures))
    print(
        f"Instructions per query (callgrind Ir, millions): {args.repeats} passes over each "
        "suite after one warm-up pass, less a child that makes the warm-up pass only "
        f"(PYTHONHASHSEED=0, Python {sys.version.split()[0]}).\n"
    )
    print("| queries | method | queries × passes | instructions (M) | / reference |")
    print("|---|---|---:|---:|---:|")
    for label, queries, figures in rows:
        reference = figures["reference"]
        for method, value in figures.items():
            print(
                f"| {label} | {method} | {queries:,} × {args.repeats} | {value / 1e6:.3f} | "
                f"{value / reference:.2f}x |"
            )


if __name__ == "__main__":
    main()
