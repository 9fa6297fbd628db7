"""``bench --shard K/N`` splits a run; ``bench --merge`` joins the shards into the single run."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from typer.testing import CliRunner

from trustnav.bench.generator import write_suite
from trustnav.cli import app

PLANNERS = ["--planner", "ra-sgf", "--planner", "nsop", "--planner", "rbsgp"]


def bench(*args: str) -> Any:
    return CliRunner().invoke(app, ["bench", *args])


def without_timings(value: Any) -> Any:
    """The document with every timing removed (they differ between any two runs)."""
    if isinstance(value, dict):
        return {
            k: without_timings(v) for k, v in value.items() if k not in ("seconds", "wall_seconds")
        }
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def canonical(path: Path) -> str:
    return json.dumps(without_timings(json.loads(path.read_text())), indent=2)


@pytest.fixture(scope="module")
def suite(tmp_path_factory: pytest.TempPathFactory) -> Path:
    directory = tmp_path_factory.mktemp("shard-suite")
    write_suite(directory, homes=3, per_home=25, seed=5)
    return directory


def test_a_merged_four_shard_run_equals_the_single_run(suite: Path, tmp_path: Path) -> None:
    single = tmp_path / "single"
    assert bench("--suite", str(suite), *PLANNERS, "--out", str(single)).exit_code == 0
    shards = []
    for k in range(1, 5):
        out = tmp_path / f"shard{k}"
        result = bench("--suite", str(suite), *PLANNERS, "--shard", f"{k}/4", "--out", str(out))
        assert result.exit_code == 0, result.output
        shards.append(out)
    sizes = [len((s / "journal.jsonl").read_text().splitlines()) - 1 for s in shards]
    assert sum(sizes) == 3 * 75 and max(sizes) - min(sizes) <= 3  # 75 queries x 3 planners
    merged = tmp_path / "merged"
    merge = [arg for s in reversed(shards) for arg in ("--merge", str(s))]
    result = bench("--suite", str(suite), *PLANNERS, *merge, "--out", str(merged), "--json")
    assert result.exit_code == 0, result.output
    assert canonical(merged / "metrics.json") == canonical(single / "metrics.json")
    assert canonical(merged / "results.json") == canonical(single / "results.json")
    assert (merged / "tables.md").read_text() == (single / "tables.md").read_text()
    # a shard's own report covers its queries only, and says which shard it is
    metrics = json.loads((shards[0] / "metrics.json").read_text())
    assert metrics["run"]["shard"] == [1, 4] and metrics["planners"]["nsop"]["n"] == sizes[0] // 3


def test_merging_refuses_missing_repeated_and_foreign_shards(suite: Path, tmp_path: Path) -> None:
    shards = []
    for k in (1, 2):
        out = tmp_path / f"shard{k}"
        assert (
            bench(
                "--suite", str(suite), "--planner", "nsop", "--shard", f"{k}/2", "--out", str(out)
            ).exit_code
            == 0
        )
        shards.append(out)
    merged = str(tmp_path / "merged")
    cases = [
        (["--merge", str(shards[0])], "lack"),
        (["--merge", str(shards[0]), "--merge", str(shards[0])], "also answered"),
        (["--merge", str(tmp_path / "nowhere")], "no journal here"),
    ]
    for args, needle in cases:
        result = bench("--suite", str(suite), "--planner", "nsop", *args, "--out", merged)
        assert result.exit_code == 2 and needle in result.stderr, result.output
        assert len(result.stderr.strip().splitlines()) == 1
    other = bench(
        "--planner", "nsop", "--merge", str(shards[0]), "--merge", str(shards[1]), "--out", merged
    )
    assert other.exit_code == 2 and "another run" in other.stderr
    for bad in ("0/4", "5/4", "2", "a/b"):
        result = bench("--planner", "nsop", "--shard", bad)
        assert result.exit_code == 2 and "K/N" in result.stderr
