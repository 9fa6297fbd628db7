"""Tables 3 and 4 as the paper lays them out: baselines first, best value of a column in bold."""

from __future__ import annotations

from pathlib import Path

from trustnav.bench.metrics import compute_metrics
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
        "| Baseline 1: NSOP | 0.00 | 0.00 |",
        "| Proposed Method: RA-SGF | **100.00** | **100.00** |",
        "| my_planner | **100.00** | 0.00 |",
    ]
    assert "| Baseline 1: NSOP | **100.00** | **100.00** | 0.00 | n/a | n/a | 66.67 | 3 |" in text
    best = "| **100.00** | **100.00** | **100.00** | n/a | n/a | **100.00** | **0** |"
    assert f"| Proposed Method: RA-SGF {best}" in text
    assert "Queries: 3 (single-step 1, multi-step 1, ambiguous 1" in text


def test_latex_tables_escape_names_and_mark_the_best(tmp_path: Path) -> None:
    text = latex_tables(METRICS)
    assert r"my\_planner & \textbf{100.00} & 0.00 \\" in text
    assert (
        text.count(r"\begin{tabular}") == 2 and r"\caption{Overall planning accuracy (\%)" in text
    )
    written = write_report(tmp_path, {"dataset": ENTRIES}, METRICS, {"wall_seconds": 1.0})
    assert {p.name for p in written} >= {"tables.tex", "confusion_my_planner.png"}
    assert all(p.stat().st_size > 0 for p in written)
