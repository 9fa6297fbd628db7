"""The benchmark report: results.json, metrics.json and the paper's Tables 3 and 4.

Tables come in Markdown (README, terminal) and LaTeX, laid out like the paper: Table 3 has
planning accuracy on single- and multi-step queries, Table 4 decision accuracy per category
and overall, with the best value of each column in bold.
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any

from trustnav.bench.dataset import CATEGORIES

DISPLAY_NAMES = {
    "nsop": "Baseline 1: NSOP",
    "rbsgp": "Baseline 2: RBSGP",
    "sllmp": "Baseline 3: SLLmP",
    "ta-llmpa": "Baseline 4: TA-LLmPA",
    "ra-sgf": "Proposed Method: RA-SGF",
    "ra-sgf-llm": "Proposed Method: RA-SGF (LLM)",
}
PLANNING_COLUMNS = {"single_step": "Single-Step", "multi_step": "Multi-Step"}
DECISION_COLUMNS = {
    "single_step": "Single Step",
    "multi_step": "Multi Step",
    "ambiguous": "Ambiguous",
    "hallucination": "Hallucination",
    "semantic_conflict": "Semantic Conflict",
    "overall": "Overall",
}


def display_name(planner: str) -> str:
    return DISPLAY_NAMES.get(planner, planner)


def _paper_order(planner: str) -> int:
    """The paper lists its baselines first and the proposed method last; others follow."""
    order = list(DISPLAY_NAMES)
    return order.index(planner) if planner in order else len(order)


def latex_escape(text: str) -> str:
    return "".join(f"\\{c}" if c in "&%$#_{}" else c for c in text)


def write_atomic(path: Path, text: str) -> None:
    """Write via a temporary file and ``os.replace``: readers never see half a file."""
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as file:
            file.write(text)
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def write_json(path: Path, data: Any) -> None:
    write_atomic(path, json.dumps(data, indent=2, ensure_ascii=False) + "\n")


def _rows(
    metrics: dict[str, dict[str, Any]], section: str, columns: dict[str, str]
) -> list[tuple[str, list[tuple[str, bool]]]]:
    """Per planner, each column's value as text and whether it is the column's best."""
    best = {}
    for column in columns:
        values = [m[section][column] for m in metrics.values() if m[section][column] is not None]
        best[column] = max(values) if len(metrics) > 1 and values else None
    rows = []
    for planner, m in sorted(metrics.items(), key=lambda item: _paper_order(item[0])):
        cells = []
        for column in columns:
            value = m[section][column]
            text = "n/a" if value is None else f"{value:.2f}"
            cells.append((text, value is not None and value == best[column]))
        rows.append((display_name(planner), cells))
    return rows


def _markdown_table(
    title: str, rows: list[tuple[str, list[tuple[str, bool]]]], headers: list[str]
) -> str:
    lines = [f"**{title}**", "", "| Planner | " + " | ".join(headers) + " |"]
    lines.append("|---|" + "---:|" * len(headers))
    for name, cells in rows:
        shown = [f"**{text}**" if bold else text for text, bold in cells]
        lines.append(f"| {name} | " + " | ".join(shown) + " |")
    return "\n".join(lines)


def markdown_tables(metrics: dict[str, dict[str, Any]]) -> str:
    """The paper's Tables 3 and 4 in Markdown, with the query counts underneath."""
    planning = _markdown_table(
        "Table 3. Planning accuracy (%)",
        _rows(metrics, "planning_accuracy", PLANNING_COLUMNS),
        list(PLANNING_COLUMNS.values()),
    )
    decision = _markdown_table(
        "Table 4. Decision accuracy (%)",
        _rows(metrics, "decision_accuracy", DECISION_COLUMNS),
        list(DECISION_COLUMNS.values()),
    )
    counts = next(iter(metrics.values()))["counts"] if metrics else {}
    composition = ", ".join(f"{c.replace('_', '-')} {counts.get(c, 0)}" for c in CATEGORIES)
    total = sum(counts.values())
    return f"{planning}\n\n{decision}\n\nQueries: {total} ({composition}).\n"


def rich_tables(metrics: dict[str, dict[str, Any]]) -> list[Any]:
    """Tables 3 and 4 as rich tables for the terminal (planner names never wrapped)."""
    from rich.table import Table

    tables = []
    for title, section, columns in (
        ("Table 3. Planning accuracy (%)", "planning_accuracy", PLANNING_COLUMNS),
        ("Table 4. Decision accuracy (%)", "decision_accuracy", DECISION_COLUMNS),
    ):
        table = Table(title=title, title_justify="left")
        table.add_column("Planner", no_wrap=True)
        for header in columns.values():
            table.add_column(header.replace(" ", "\n").replace("-", "-\n"), justify="right")
        for name, cells in _rows(metrics, section, columns):
            shown = (f"[bold]{text}[/bold]" if bold else text for text, bold in cells)
            table.add_row(name.split(": ")[-1], *shown)
        tables.append(table)
    return tables


def _latex_table(
    caption: str, label: str, rows: list[tuple[str, list[tuple[str, bool]]]], headers: list[str]
) -> str:
    spec = "l" + "c" * len(headers)
    header = " & ".join([r"\textbf{Planner}"] + [rf"\textbf{{{h}}}" for h in headers])
    body = []
    for name, cells in rows:
        shown = [rf"\textbf{{{text}}}" if bold else text for text, bold in cells]
        body.append(" & ".join([latex_escape(name)] + shown) + r" \\")
    return "\n".join(
        [
            r"\begin{table}[ht]",
            r"\centering",
            rf"\caption{{{caption}}}",
            rf"\label{{{label}}}",
            rf"\begin{{tabular}}{{{spec}}}",
            r"\hline",
            header + r" \\",
            r"\hline \hline",
            *body,
            r"\hline",
            r"\end{tabular}",
            r"\end{table}",
        ]
    )


def latex_tables(metrics: dict[str, dict[str, Any]]) -> str:
    planning = _latex_table(
        "Overall planning accuracy (\\%) on the TRUST-NAV benchmark.",
        "tab:planning_accuracy",
        _rows(metrics, "planning_accuracy", PLANNING_COLUMNS),
        list(PLANNING_COLUMNS.values()),
    )
    decision = _latex_table(
        "Decision accuracy (\\%) across different TRUST-NAV benchmark categories.",
        "tab:decision_accuracy",
        _rows(metrics, "decision_accuracy", DECISION_COLUMNS),
        list(DECISION_COLUMNS.values()),
    )
    return f"{planning}\n\n{decision}\n"


def write_report(
    out: Path, results: Any, metrics: dict[str, dict[str, Any]], run: dict[str, Any]
) -> list[Path]:
    """Write every report file into ``out``; ``run`` says what ran (homes, wall time)."""
    from trustnav.bench.plots import write_plots

    written = [out / "results.json", out / "metrics.json", out / "tables.md", out / "tables.tex"]
    write_json(written[0], results)
    write_json(written[1], {"run": run, "planners": metrics})
    write_atomic(written[2], markdown_tables(metrics))
    write_atomic(written[3], latex_tables(metrics))
    return written + write_plots(out, metrics)
