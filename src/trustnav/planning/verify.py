"""The last gate before execution: a plan may only hold ids that exist and that the grounding allows."""

from __future__ import annotations

from collections.abc import Collection, Sequence

from trustnav.map.index import MapIndex


def plan_problem(
    plan: Sequence[str], index: MapIndex, allowed: Collection[str] | None = None
) -> str | None:
    """Why ``plan`` must not be executed, or ``None`` if it may.

    ``allowed`` is the set of ids the grounding accepts for this instruction, when known.
    """
    if not plan:
        return "the plan is empty"
    unknown = [object_id for object_id in plan if object_id not in index.objects]
    if unknown:
        return f"the plan names {', '.join(repr(i) for i in unknown[:3])}, not in this map"
    if allowed is not None:
        stray = [object_id for object_id in plan if object_id not in allowed]
        if stray:
            return (
                f"the plan visits {', '.join(repr(i) for i in stray[:3])}, "
                "which the instruction does not ask for"
            )
    return None
