"""``trustnav bench`` and ``trustnav generate`` from the command line: contract keys, starts, suites
and bad input (one line on stderr naming the file and the problem, exit 2, never a traceback)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from typer.testing import CliRunner

from trustnav.cli import app

MAP = {
    "start": {"x": 0.0, "y": 0.0},
    "rooms": [{"id": "kitchen", "type": "Kitchen", "objects": ["oven_a", "oven_b", "sink_1"]}],
    "objects": [
        {"id": "oven_a", "type": "oven", "position": {"x": 1.0, "y": 0.0}},
        {"id": "oven_b", "type": "oven", "position": {"x": 9.0, "y": 0.0}},
        {"id": "sink_1", "type": "sink", "position": {"x": 5.0, "y": 3.0}},
    ],
}


def write(path: Path, data: Any) -> Path:
    path.write_text(data if isinstance(data, str) else json.dumps(data))
    return path


def dataset(*entries: dict[str, Any], start: dict[str, float] | None = None) -> dict[str, Any]:
    return ({"start": start} if start else {}) | {"dataset": list(entries)}


def item(query: str, category: str, decision: str, truth: list[str]) -> dict[str, Any]:
    return {"query": query, "category": category, "decision": decision, "ground_truth": truth}


def bench(*args: str) -> Any:
    return CliRunner().invoke(app, ["bench", *args])


@pytest.fixture
def map_path(tmp_path: Path) -> Path:
    return write(tmp_path / "map.json", MAP)


def test_json_output_has_exactly_the_contract_keys(map_path: Path, tmp_path: Path) -> None:
    data = write(
        tmp_path / "d.json", dataset(item("go to the sink", "single_step", "execute", ["sink_1"]))
    )
    result = bench(
        "--map",
        str(map_path),
        "--dataset",
        str(data),
        "--planner",
        "nsop",
        "--planner",
        "rbsgp",
        "--json",
    )
    assert result.exit_code == 0, result.output
    planners = json.loads(result.stdout)["planners"]
    assert list(planners) == ["nsop", "rbsgp"]
    for metrics in planners.values():
        assert set(metrics) == {
            "n",
            "decision_accuracy",
            "planning_accuracy",
            "ADR",
            "HRR",
            "SCR",
            "unsafe_executions",
        }
        assert set(metrics["decision_accuracy"]) == {
            "single_step",
            "multi_step",
            "ambiguous",
            "hallucination",
            "semantic_conflict",
            "overall",
        }
        assert metrics["n"] == 1 and metrics["planning_accuracy"]["single_step"] == 100.0


@pytest.mark.parametrize(
    ("dataset_start", "cli_start", "expected"),
    [
        (None, None, "oven_a"),  # the map's start (0, 0)
        ({"x": 10.0, "y": 0.0}, None, "oven_b"),  # the dataset's start overrides the map's
        ({"x": 10.0, "y": 0.0}, "0.5,0", "oven_a"),  # --start overrides the dataset's
    ],
)
def test_start_precedence(
    map_path: Path, tmp_path: Path, dataset_start: Any, cli_start: Any, expected: str
) -> None:
    data = write(
        tmp_path / "d.json",
        dataset(item("go to the oven", "single_step", "execute", [expected]), start=dataset_start),
    )
    args = ["--map", str(map_path), "--dataset", str(data), "--planner", "nsop", "--json"]
    result = bench(*args, *(["--start", cli_start] if cli_start else []))
    assert result.exit_code == 0, result.output
    assert (
        json.loads(result.stdout)["planners"]["nsop"]["planning_accuracy"]["single_step"] == 100.0
    )


BAD_DATASETS = {
    "not JSON": ('{"dataset": [', "not valid JSON"),
    "unknown category": (
        dataset(item("go", "chitchat", "execute", ["sink_1"])),
        "unknown category 'chitchat'",
    ),
    "unknown decision": (
        dataset(item("go", "single_step", "maybe", ["sink_1"])),
        "unknown decision 'maybe'",
    ),
    "unknown id": (
        dataset(item("go", "single_step", "execute", ["piano_9"])),
        "'piano_9' is not in the map",
    ),
    "category and decision disagree": (
        dataset(item("go", "ambiguous", "execute", [])),
        "needs decision 'clarify'",
    ),
    "execute without a plan": (
        dataset(item("go", "single_step", "execute", [])),
        "non-empty ground_truth",
    ),
    "not a dataset": ({"queries": []}, "dataset: required field is missing"),
}


@pytest.mark.parametrize("case", sorted(BAD_DATASETS))
def test_bad_dataset_is_one_line_naming_file_and_problem(
    map_path: Path, tmp_path: Path, case: str
) -> None:
    content, problem = BAD_DATASETS[case]
    data = write(tmp_path / "bad.json", content)
    result = bench("--map", str(map_path), "--dataset", str(data), "--planner", "nsop")
    assert result.exit_code == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in result.output
    assert str(data) in lines[0] and problem in lines[0]


def test_bad_map_missing_file_and_unknown_planner_exit_2(map_path: Path, tmp_path: Path) -> None:
    bad_map = write(tmp_path / "map_bad.json", {"rooms": []})
    data = write(tmp_path / "d.json", dataset(item("go", "single_step", "execute", ["sink_1"])))
    cases = [
        (["--map", str(bad_map), "--dataset", str(data)], str(bad_map)),
        (["--map", str(map_path), "--dataset", str(tmp_path / "absent.json")], "absent.json"),
        (
            ["--map", str(map_path), "--dataset", str(data), "--planner", "oracle"],
            "unknown planner",
        ),
        (["--resume"], "--out"),
        (["--map", str(map_path), "--dataset", str(data), "--out", str(map_path)], str(map_path)),
    ]
    for args, needle in cases:
        result = bench(*args)
        assert result.exit_code == 2, args
        assert len(result.stderr.strip().splitlines()) == 1 and needle in result.stderr


def test_generated_suite_runs_as_a_whole_and_writes_the_report(tmp_path: Path) -> None:
    suite = tmp_path / "suite"
    made = CliRunner().invoke(
        app, ["generate", "--homes", "2", "--per-home", "12", "--seed", "3", "--out", str(suite)]
    )
    assert made.exit_code == 0, made.output
    out = tmp_path / "report"
    result = bench(
        "--suite",
        str(suite),
        "--planner",
        "nsop",
        "--planner",
        "rbsgp",
        "--out",
        str(out),
        "--json",
    )
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout)["planners"]["rbsgp"]["n"] == 24
    for name in (
        "results.json",
        "metrics.json",
        "tables.md",
        "tables.tex",
        "planning_accuracy_by_length.png",
        "single_vs_multi_step.png",
        "confusion.pdf",
        "decision_accuracy_by_category.svg",
    ):
        assert (out / name).stat().st_size > 0, name
    results = json.loads((out / "results.json").read_text())
    assert [h["home"] for h in results["homes"]] == ["home_000", "home_001"]
    first = results["homes"][0]["dataset"][0]
    assert {"query", "category", "decision", "ground_truth", "result"} <= set(first)
    assert [r["planner"] for r in first["result"]] == ["nsop", "rbsgp"]
    assert set(first["result"][0]["result"]) == {"decision", "plan", "answer", "risk"}
    assert "Table 3" in (out / "tables.md").read_text()
    assert "\\begin{tabular}" in (out / "tables.tex").read_text()


def test_no_arguments_runs_every_offline_planner_on_the_bundled_benchmark() -> None:
    from trustnav.registry import OFFLINE_PLANNERS

    result = bench("--json")
    assert result.exit_code == 0, result.output
    planners = json.loads(result.stdout)["planners"]
    assert list(planners) == list(OFFLINE_PLANNERS)
    assert {m["n"] for m in planners.values()} == {206}


def test_category_and_decision_spellings_are_forgiven(tmp_path: Path) -> None:
    from trustnav.bench.dataset import parse_dataset

    data = {
        "dataset": [
            {"query": "a", "category": "Single-Step", "decision": "Execute", "ground_truth": ["x"]},
            {"query": "b", "category": "semantic conflict", "decision": "REJECT"},
            {"query": "c", "category": "multi", "decision": "execute", "ground_truth": ["x", "y"]},
        ]
    }
    entries = parse_dataset(data, "d.json").dataset
    assert [(e.category, e.decision) for e in entries] == [
        ("single_step", "execute"),
        ("semantic_conflict", "reject"),
        ("multi_step", "execute"),
    ]


def test_report_records_what_produced_it_without_keys_and_is_readable_by_others(
    map_path: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import hashlib

    from trustnav import __version__

    monkeypatch.setenv("TRUSTNAV_LLM_API_KEY", "sk-do-not-leak")
    monkeypatch.setenv("TRUSTNAV_LLM_BASE_URL", "http://user:pw@llm.example.org:8080/v1")
    data = write(
        tmp_path / "d.json", dataset(item("go to the sink", "single_step", "execute", ["sink_1"]))
    )
    config = write(tmp_path / "c.toml", "[decision]\ntau_e = 0.25\n")
    out = tmp_path / "report"
    args = ["--map", str(map_path), "--dataset", str(data), "--config", str(config)]
    result = bench(*args, "--planner", "nsop", "--reference", "paper", "--out", str(out))
    assert result.exit_code == 0, result.output
    metrics = json.loads((out / "metrics.json").read_text())
    results = json.loads((out / "results.json").read_text())
    assert metrics["provenance"] == results["provenance"]
    facts = metrics["provenance"]
    assert facts["trustnav_version"] == __version__ and facts["decision"]["tau_e"] == 0.25
    assert facts["planner_settings"]["base_url_host"] == "llm.example.org"
    home = facts["data"][0]
    assert home["map_sha256"] == hashlib.sha256(map_path.read_bytes()).hexdigest()
    assert home["dataset_sha256"] == hashlib.sha256(data.read_bytes()).hexdigest()
    assert metrics["reference"]["planners"]["rbsgp"]["decision_accuracy"]["overall"] == 60.68
    for path in out.iterdir():
        assert "sk-do-not-leak" not in path.read_text(errors="ignore"), path.name
        assert "pw@" not in path.read_text(errors="ignore"), path.name
        assert path.stat().st_mode & 0o777 == 0o644, path.name


def test_json_with_reference_keeps_the_contract_and_adds_the_published_figures() -> None:
    result = bench("--planner", "nsop", "--reference", "paper", "--json")
    assert result.exit_code == 0, result.output
    view = json.loads(result.stdout)
    assert list(view["planners"]) == ["nsop"]
    assert view["published"]["nsop"]["decision_accuracy"]["overall"] == 46.60
    assert "risk-aware-semantic-grounding.tex" in view["published_source"]
    bad = bench("--reference", "arxiv")
    assert bad.exit_code == 2 and "unknown reference 'arxiv'" in bad.stderr
