"""Human-readable terminal output (rich) for plan results and map summaries."""

from __future__ import annotations

from collections import Counter

from rich.console import Console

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
    """Rooms with their objects, one object per line: id, type, position, properties."""
    console = console or Console()
    types = Counter(entry.type for entry in index.objects.values())
    start = f", start ({index.start.x:g}, {index.start.y:g})" if index.start else ""
    lines = [f"{len(index.rooms)} rooms, {len(index.objects)} objects of {len(types)} types{start}"]
    id_width = max((len(i) for i in index.objects), default=0)
    type_width = max((len(t) for t in types), default=0)

    def describe(object_id: str) -> str:
        entry = index.objects[object_id]
        position = f"({entry.position.x:g}, {entry.position.y:g})"
        return f"  {object_id:<{id_width}}  {entry.type:<{type_width}}  {position:<14} {entry.property_text()}".rstrip()

    for room in index.rooms.values():
        lines.append(f"{room.name} ({room.id}): {len(room.object_ids)} objects")
        lines.extend(describe(object_id) for object_id in room.object_ids)
    unplaced = [entry.id for entry in index.objects.values() if entry.room_id is None]
    if unplaced:
        lines.append(f"in no room: {len(unplaced)} objects")
        lines.extend(describe(object_id) for object_id in unplaced)
    console.print("\n".join(lines), highlight=False, markup=False, soft_wrap=True)
