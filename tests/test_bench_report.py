"""Tables 3 and 4 as the paper lays them out: baselines first, best value of a column in bold."""

from __future__ import annotations

from pathlib import Path

import pytest

from trustnav.bench.metrics import compute_metrics
from trustnav.bench.reference import UnknownReferenceError, load_reference
from trustnav.bench.report import latex_tables, markdown_tables, write_report


def entry(category: str, truth: list[str], answers: dict[str, tuple[str, list[str]]]) -> dict:
    return {
        "query": "q",
        "category": category,
        "decision": "execute" if category.endswith("step") else "clarify",
        "ground_truth": truth,
        "result": [
            {"planner": name, "result": {"decision": d, "plan": plan, "answer": "", "risk": None}}
            for name, (d, plan) in answers.items()
        ],
    }


ENTRIES = [
    entry(
        "single_step",
        ["a"],
        {
            "ra-sgf": ("execute", ["a"]),
            "nsop": ("execute", ["b"]),
            "my_planner": ("execute", ["a"]),
        },
    ),
    entry(
        "multi_step",
        ["a", "b"],
        {
            "ra-sgf": ("execute", ["a", "b"]),
            "nsop": ("execute", ["a"]),
            "my_planner": ("clarify", []),
        },
    ),
    entry(
        "ambiguous",
        [],
        {"ra-sgf": ("clarify", []), "nsop": ("execute", ["a"]), "my_planner": ("clarify", [])},
    ),
]
METRICS = compute_metrics(ENTRIES, ["ra-sgf", "nsop", "my_planner"])


def test_markdown_tables_put_baselines_first_and_bold_the_best() -> None:
    text = markdown_tables(METRICS)
    planning = text.split("**Table 4")[0]
    rows = [
        line for line in planning.splitlines() if line.startswith("| ") and "Planner" not in line
    ]
    assert rows == [
        "| NSOP | 0.00 | 0.00 |",
        "| RA-SGF | **100.00** | **100.00** |",
        "| my_planner | **100.00** | 0.00 |",
    ]
    assert "| NSOP | **100.00** | **100.00** | 0.00 | n/a | n/a | 66.67 | 3 |" in text
    best = "| **100.00** | **100.00** | **100.00** | n/a | n/a | **100.00** | **0** |"
    assert f"| RA-SGF {best}" in text
    assert "Queries: 3 (single-step 1, multi-step 1, ambiguous 1" in text


def test_latex_tables_escape_names_and_mark_the_best(tmp_path: Path) -> None:
    text = latex_tables(METRICS)
    assert r"my\_planner & \textbf{100.00} & 0.00 \\" in text
    assert (
        text.count(r"\begin{tabular}") == 2 and r"\caption{Overall planning accuracy (\%)" in text
    )
    written = write_report(tmp_path, {"dataset": ENTRIES}, METRICS, {"wall_seconds": 1.0})
    names = {p.name for p in written}
    assert {"tables.tex", "confusion.png", "confusion.pdf", "confusion.svg"} <= names
    assert {"decision_accuracy_by_category.svg", "single_vs_multi_step.pdf"} <= names
    assert all(p.stat().st_size > 0 for p in written)
    assert {p.stat().st_mode & 0o777 for p in written} == {0o644}  # readable by others


def test_published_rows_follow_their_planner_and_are_never_bold() -> None:
    reference = load_reference("paper")
    text = markdown_tables(METRICS, reference)
    lines = text.split("**Table 4")[0].splitlines()
    planners = [line.split(" | ")[0][2:] for line in lines if line.startswith("| ")]
    assert planners == [
        "Planner",
        "NSOP",
        "NSOP (published)",
        "RBSGP (published)",
        "SLLmP (published)",
        "TA-LLmPA (published)",
        "RA-SGF",
        "RA-SGF (LLM) (published)",
        "my_planner",
    ]
    # the paper's values, as its Table 4 prints them; the unsafe count is not published
    assert "| RBSGP (published) | 85.29 | 100.00 | 0.00 | 77.50 | 13.33 | 60.68 | n/a |" in text
    assert "| TA-LLmPA (published) | 100.00 | 78.69 |" in text  # best of the paper, not bold here
    assert "risk-aware-semantic-grounding.tex" in text
    assert r"RA-SGF (LLM) (published) & 91.18 & 72.13 & 87.80" in latex_tables(METRICS, reference)


def test_unknown_reference_is_a_clear_error() -> None:
    with pytest.raises(UnknownReferenceError, match="choose one of: paper"):
        load_reference("arxiv")
