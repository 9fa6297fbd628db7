"""Human-readable terminal output (rich) for plan results and map summaries."""

from __future__ import annotations

from collections import Counter

from rich.console import Console
from rich.table import Table

from trustnav.map.index import MapIndex
from trustnav.results import PlanResult

_DECISION_STYLE = {"execute": "bold green", "clarify": "bold yellow", "reject": "bold red"}


def print_result(result: PlanResult, index: MapIndex, console: Console | None = None) -> None:
    console = console or Console()
    console.print(f"decision: [{_DECISION_STYLE[result.decision]}]{result.decision}[/]")
    if result.plan:
        steps = [f"{i}. {index.describe(object_id)}" for i, object_id in enumerate(result.plan, 1)]
        console.print("plan:\n  " + "\n  ".join(steps), highlight=False)
    console.print(f"answer: {result.answer}", highlight=False, markup=False)
    risk = result.risk
    console.print(
        f"risk: ambiguity {risk.ambiguity:.2f} · hallucination {risk.hallucination:.2f} · "
        f"semantic conflict {risk.semantic_conflict:.2f} · overall {risk.overall:.2f}",
        highlight=False,
    )
    for flag in risk.flags:
        console.print(f"  - {flag}", highlight=False, markup=False)


def print_map(index: MapIndex, console: Console | None = None) -> None:
    console = console or Console()
    types = Counter(entry.type for entry in index.objects.values())
    start = f", start ({index.start.x:g}, {index.start.y:g})" if index.start else ""
    console.print(
        f"{len(index.rooms)} rooms, {len(index.objects)} objects of {len(types)} types{start}",
        highlight=False,
    )
    table = Table("room", "object", "type", "position", "properties")
    for room in index.rooms.values():
        for n, object_id in enumerate(room.object_ids):
            entry = index.objects[object_id]
            table.add_row(
                f"{room.name} ({room.id})" if n == 0 else "",
                object_id,
                entry.type,
                f"({entry.position.x:g}, {entry.position.y:g})",
                entry.property_text(),
            )
        if not room.object_ids:
            table.add_row(f"{room.name} ({room.id})", "", "", "", "")
    unplaced = [e for e in index.objects.values() if e.room_id is None]
    for entry in unplaced:
        table.add_row("(no room)", entry.id, entry.type, f"({entry.position.x:g}, {entry.position.y:g})", entry.property_text())
    console.print(table)
