"""Regenerate the README's results section from real benchmark runs (never typed by hand).

Runs every offline planner on the bundled home and TRUST-NAV dataset, and on a generated suite
(20 homes x 100 instructions, seed 0), then rewrites the part of README.md between the
``<!-- results:start -->`` and ``<!-- results:end -->`` markers.

    python scripts/update_readme_results.py            # rewrite README.md
    python scripts/update_readme_results.py --check    # exit 1 if README.md is out of date
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

from trustnav.bench.generator import write_suite
from trustnav.bench.metrics import compute_metrics
from trustnav.bench.reference import load_reference
from trustnav.bench.report import markdown_tables
from trustnav.bench.runner import Runner, load_homes, results_document
from trustnav.registry import OFFLINE_PLANNERS

ROOT = Path(__file__).resolve().parent.parent
README = ROOT / "README.md"
BLIND = ROOT / "tests" / "homes"
START, END = "<!-- results:start -->", "<!-- results:end -->"
SUITE = {"homes": 20, "per_home": 100, "seed": 0}


def tables(homes: list, planners: list[str], reference: dict | None = None) -> str:
    records = Runner(planners).run(homes)
    entries = [
        e for document in results_document(homes, records, planners) for e in document["dataset"]
    ]
    return markdown_tables(compute_metrics(entries, planners), reference)


def blind_homes() -> list:
    """The test homes written by sessions that never read the engine (tests/homes/blind_*)."""
    from trustnav import open_map
    from trustnav.bench.dataset import load_dataset
    from trustnav.bench.runner import Home

    homes = []
    for home in sorted(BLIND.glob("blind_*")):
        index = open_map(home / "map.json")
        homes.append(Home.make(home.name, index, load_dataset(home / "dataset.json", index), None))
    return homes


def section() -> str:
    planners = list(OFFLINE_PLANNERS)
    bundled = tables(load_homes(None, None, None, None), planners, load_reference("paper"))
    with tempfile.TemporaryDirectory() as directory:
        suite = Path(directory)
        write_suite(suite, **SUITE)
        generated = tables(load_homes(None, None, suite, None), planners)
    blind = blind_homes()
    blind_tables = tables(blind, planners)
    command = (
        f"trustnav generate --homes {SUITE['homes']} --per-home {SUITE['per_home']} "
        f"--seed {SUITE['seed']} --out generated && trustnav bench --suite generated"
    )
    return "\n".join(
        [
            START,
            "Written by `python scripts/update_readme_results.py` from real runs of the offline",
            "planners. `trustnav bench --out DIR` also writes results.json (every answer),",
            "metrics.json (plus accuracy by plan length, confusion matrices, LLM usage), these",
            "tables in Markdown and LaTeX, and plots; an interrupted run continues with",
            "`--resume --out DIR`.",
            "Unsafe executions count the queries where a planner executed a plan that is not the",
            "ground truth (a wrong target or order, or nothing should have run): the failure a",
            "safety gate must not have.",
            "",
            "### Bundled smart home, TRUST-NAV (`trustnav bench --reference paper`)",
            "",
            bundled,
            "### Generated homes (`" + command + "`)",
            "",
            generated,
            f"### Blind test homes ({len(blind)} homes in tests/homes/blind_*)",
            "",
            "Written by helper sessions that never read the engine, in a style each, labelled",
            "before any run. These are the figures after fixing the causes their first contact",
            "found (never the items); each home's NOTES.md records its first-contact figures, and",
            "tests/test_homes.py lists the entries still wrong.",
            "",
            blind_tables + END,
        ]
    )


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--check", action="store_true", help="only report whether README.md is current"
    )
    args = parser.parse_args()
    text = README.read_text(encoding="utf-8")
    if START not in text or END not in text:
        print(f"{README}: the {START} / {END} markers are missing", file=sys.stderr)
        return 2
    before, rest = text.split(START, 1)
    after = rest.split(END, 1)[1]
    updated = before + section() + after
    if args.check:
        return 0 if updated == text else 1
    README.write_text(updated, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
