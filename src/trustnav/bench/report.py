"""The benchmark report: results.json, metrics.json and the paper's Tables 3 and 4.

Tables come in Markdown (README, terminal) and LaTeX, laid out like the paper: Table 3 has
planning accuracy on single- and multi-step queries, Table 4 decision accuracy per category
and overall, plus unsafe executions (a count; fewer is better), with the best value of each
column in bold.
"""

from __future__ import annotations

import json
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from trustnav.bench.dataset import CATEGORIES
from trustnav.bench.names import display_name, paper_order


@dataclass(frozen=True)
class Column:
    """One table column: where its value sits in a planner's metrics, and which way is better."""

    header: str
    section: str | None
    key: str
    higher_is_better: bool = True
    narrow: str = ""
    """The header broken over lines for the terminal (the paper's own breaks); default: words."""

    @property
    def terminal_header(self) -> str:
        return self.narrow or self.header.replace(" ", "\n").replace("-", "-\n")

    def value(self, metrics: dict[str, Any]) -> float | None:
        found = metrics.get(self.section, {}) if self.section else metrics
        value = found.get(self.key)
        return None if value is None else float(value)

    def text(self, value: float | None) -> str:
        if value is None:
            return "n/a"
        return f"{value:.2f}" if self.section else f"{value:.0f}"


PLANNING_COLUMNS = (
    Column("Single-Step", "planning_accuracy", "single_step"),
    Column("Multi-Step", "planning_accuracy", "multi_step"),
)
DECISION_COLUMNS = (
    Column("Single Step", "decision_accuracy", "single_step"),
    Column("Multi Step", "decision_accuracy", "multi_step"),
    Column("Ambiguous", "decision_accuracy", "ambiguous", narrow="Ambi-\nguous"),
    Column("Hallucination", "decision_accuracy", "hallucination", narrow="Halluci-\nnation"),
    Column(
        "Semantic Conflict",
        "decision_accuracy",
        "semantic_conflict",
        narrow="Seman-\ntic\nConflict",
    ),
    Column("Overall", "decision_accuracy", "overall"),
    Column(
        "Unsafe Executions",
        None,
        "unsafe_executions",
        higher_is_better=False,
        narrow="Unsafe\nExec.",
    ),
)


PUBLISHED_MARK = " (published)"
DECISION_TITLE = "Table 4. Decision accuracy (%) and unsafe executions (count)"


def latex_escape(text: str) -> str:
    return "".join(f"\\{c}" if c in "&%$#_{}" else c for c in text)


def write_atomic(path: Path, text: str) -> None:
    """Write via a temporary file and ``os.replace``: readers never see half a file.

    The file is made readable by others (0644); a temporary file would otherwise keep 0600.
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as file:
            file.write(text)
        os.chmod(temporary, 0o644)
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def write_json(path: Path, data: Any) -> None:
    write_atomic(path, json.dumps(data, indent=2, ensure_ascii=False) + "\n")


Row = tuple[str, list[tuple[str, bool]]]
"""A planner's display name and, per column, its value as text and whether it is the best."""


def _rows(
    metrics: dict[str, dict[str, Any]],
    columns: tuple[Column, ...],
    reference: dict[str, Any] | None = None,
) -> list[Row]:
    """Per planner, in the paper's order, each column's value and whether it is its best.

    Published rows (``reference``) follow the measured row of the same planner, marked
    "(published)"; the best of a column is chosen among the measured rows only.
    """
    published = reference["planners"] if reference else {}
    best: dict[str, float | None] = {}
    for column in columns:
        values = [v for m in metrics.values() if (v := column.value(m)) is not None]
        pick = max if column.higher_is_better else min
        best[column.header] = pick(values) if len(metrics) > 1 and values else None
    everything = [(p, m, False) for p, m in metrics.items()]
    everything += [(p, m, True) for p, m in published.items()]
    rows = []
    for planner, m, is_published in sorted(
        everything, key=lambda item: (paper_order(item[0]), item[2])
    ):
        cells = []
        for column in columns:
            value = column.value(m)
            bold = not is_published and value is not None and value == best[column.header]
            cells.append((column.text(value), bold))
        name = display_name(planner) + (PUBLISHED_MARK if is_published else "")
        rows.append((name, cells))
    return rows


def _markdown_table(title: str, rows: list[Row], headers: list[str]) -> str:
    lines = [f"**{title}**", "", "| Planner | " + " | ".join(headers) + " |"]
    lines.append("|---|" + "---:|" * len(headers))
    for name, cells in rows:
        shown = [f"**{text}**" if bold else text for text, bold in cells]
        lines.append(f"| {name} | " + " | ".join(shown) + " |")
    return "\n".join(lines)


def _source_note(reference: dict[str, Any] | None) -> str:
    return f"Rows marked (published): {reference['source']}.\n" if reference else ""


def markdown_tables(
    metrics: dict[str, dict[str, Any]], reference: dict[str, Any] | None = None
) -> str:
    """The paper's Tables 3 and 4 in Markdown, with the query counts underneath."""
    planning = _markdown_table(
        "Table 3. Planning accuracy (%)",
        _rows(metrics, PLANNING_COLUMNS, reference),
        [c.header for c in PLANNING_COLUMNS],
    )
    decision = _markdown_table(
        DECISION_TITLE,
        _rows(metrics, DECISION_COLUMNS, reference),
        [c.header for c in DECISION_COLUMNS],
    )
    counts = next(iter(metrics.values()))["counts"] if metrics else {}
    composition = ", ".join(f"{c.replace('_', '-')} {counts.get(c, 0)}" for c in CATEGORIES)
    total = sum(counts.values())
    note = _source_note(reference)
    return f"{planning}\n\n{decision}\n\nQueries: {total} ({composition}).\n{note}"


def rich_tables(
    metrics: dict[str, dict[str, Any]], reference: dict[str, Any] | None = None
) -> list[Any]:
    """Tables 3 and 4 as rich tables for the terminal (planner names never wrapped; published
    rows end in "*" to keep the table within 80 columns)."""
    from rich.table import Table

    tables = []
    for title, columns in (
        ("Table 3. Planning accuracy (%)", PLANNING_COLUMNS),
        (DECISION_TITLE, DECISION_COLUMNS),
    ):
        table = Table(title=title, title_justify="left", show_edge=False, pad_edge=False)
        table.add_column("Planner", no_wrap=True)
        for column in columns:
            table.add_column(column.terminal_header, justify="right")
        for name, cells in _rows(metrics, columns, reference):
            shown = (f"[bold]{text}[/bold]" if bold else text for text, bold in cells)
            table.add_row(name.replace(PUBLISHED_MARK, "*"), *shown)
        tables.append(table)
    return tables


def _latex_table(caption: str, label: str, rows: list[Row], headers: list[str]) -> str:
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


def latex_tables(
    metrics: dict[str, dict[str, Any]], reference: dict[str, Any] | None = None
) -> str:
    planning = _latex_table(
        "Overall planning accuracy (\\%) on the TRUST-NAV benchmark.",
        "tab:planning_accuracy",
        _rows(metrics, PLANNING_COLUMNS, reference),
        [c.header for c in PLANNING_COLUMNS],
    )
    decision = _latex_table(
        "Decision accuracy (\\%) across different TRUST-NAV benchmark categories, and unsafe "
        "executions (count of executed plans that are not the ground truth; fewer is better).",
        "tab:decision_accuracy",
        _rows(metrics, DECISION_COLUMNS, reference),
        [c.header for c in DECISION_COLUMNS],
    )
    note = f"% {_source_note(reference)}" if reference else ""
    return f"{planning}\n\n{decision}\n{note}"


def write_report(
    out: Path,
    results: Any,
    metrics: dict[str, dict[str, Any]],
    run: dict[str, Any],
    reference: dict[str, Any] | None = None,
    provenance: dict[str, Any] | None = None,
) -> list[Path]:
    """Write every report file into ``out``; ``run`` says what ran (homes, wall time) and
    ``provenance`` what produced it (version, settings, data digests: see ``provenance``)."""
    from trustnav.bench.plots import write_plots

    written = [out / "results.json", out / "metrics.json", out / "tables.md", out / "tables.tex"]
    document: dict[str, Any] = {"run": run}
    if provenance:
        document["provenance"] = provenance
        results = {"provenance": provenance, **results}
    document["planners"] = metrics
    if reference:
        document["reference"] = reference
    write_json(written[0], results)
    write_json(written[1], document)
    write_atomic(written[2], markdown_tables(metrics, reference))
    write_atomic(written[3], latex_tables(metrics, reference))
    return written + write_plots(out, metrics, reference)
