"""Human-readable terminal output (rich) for plan results and map summaries.

When standard output is not a terminal, rich would print the text unstyled; :class:`PlainConsole`
prints the same characters without importing rich (a sixth of a cold ``trustnav plan``).
"""

from __future__ import annotations

import os
import re
import sys
from collections import Counter
from typing import TYPE_CHECKING, Protocol

from trustnav.config import DecisionConfig
from trustnav.explain import explain
from trustnav.map.index import MapIndex
from trustnav.results import PlanResult

if TYPE_CHECKING:
    from rich.console import Console

_DECISION_STYLE = {"execute": "bold green", "clarify": "bold yellow", "reject": "bold red"}

_MARKUP = re.compile(r"\[/?[a-z ]*\]")
"""The style tags this module writes (``[bold green]``, ``[/]``)."""
_RICH_ONLY = re.compile(r"\t|:\S*:")
"""Text rich changes beyond dropping control codes: tabs (expanded by cell width), emoji codes."""
_CONTROL = dict.fromkeys((7, 8, 11, 12, 13))
"""The control codes rich drops from printed text."""


class Printer(Protocol):
    """The part of rich's Console this module uses."""

    def print(
        self,
        text: str,
        *,
        highlight: bool | None = None,
        markup: bool | None = None,
        soft_wrap: bool | None = None,
    ) -> None: ...


class PlainConsole:
    """What rich prints to a file that is not a terminal, for the text this module writes.

    Text rich would change further (tabs, emoji codes such as ``:fire:``) goes through rich."""

    def __init__(self) -> None:
        self._rich: Console | None = None

    def print(
        self,
        text: str,
        *,
        highlight: bool | None = None,
        markup: bool | None = None,
        soft_wrap: bool | None = None,
    ) -> None:
        if _RICH_ONLY.search(text):
            if self._rich is None:
                from rich.console import Console

                self._rich = Console()
            self._rich.print(text, highlight=highlight, markup=markup, soft_wrap=soft_wrap)
            return
        if markup is not False:
            text = _MARKUP.sub("", text)
        sys.stdout.write(text.translate(_CONTROL) + "\n")


def _is_terminal() -> bool:
    """Rich's own test (console.is_terminal) for standard output, without importing rich."""
    setting = os.environ.get("TTY_COMPATIBLE", "")
    if setting in ("0", "1"):
        return setting == "1"
    if "FORCE_COLOR" in os.environ:
        return os.environ["FORCE_COLOR"] != ""
    try:
        return sys.stdout.isatty()
    except ValueError:  # closed
        return False


def default_console() -> Printer:
    """Rich's console on a terminal (styles, width), else plain text with the same characters."""
    if not _is_terminal():
        return PlainConsole()
    from rich.console import Console

    return Console()


def print_result(
    result: PlanResult,
    index: MapIndex,
    decision: DecisionConfig,
    console: Printer | None = None,
    unmatched_answer: str | None = None,
) -> None:
    """Decision, plan, answer, scores, the rule that decided and the findings, one per line."""
    console = console or default_console()
    why = explain(result, index, decision)

    def say(text: str) -> None:
        console.print(text, highlight=False, markup=False, soft_wrap=True)

    console.print(f"decision: [{_DECISION_STYLE[result.decision]}]{result.decision}[/]")
    say(f"because: {why.rule}")
    if result.plan:
        steps = [f"{i}. {index.describe(object_id)}" for i, object_id in enumerate(result.plan, 1)]
        say("plan:\n  " + "\n  ".join(steps))
    if unmatched_answer is not None:
        say(f'note: the answer "{unmatched_answer}" matched none of the candidates')
    say(f"answer: {result.answer}")
    risk = result.risk
    say(
        f"risk: ambiguity {risk.ambiguity:.2f} · hallucination {risk.hallucination:.2f} · "
        f"semantic conflict {risk.semantic_conflict:.2f} · overall {risk.overall:.2f}"
    )
    for finding in why.findings:
        if finding.text in result.answer and not finding.suggestion:
            continue  # already said in the answer
        suggestion = f"; {finding.suggestion}" if finding.suggestion else ""
        say(f"  - {finding.text}{suggestion}")
    if why.choices:
        say("answer with --answer ID (or words such as 'the one in the kitchen'):")
        width = max(len(choice.id) for choice in why.choices)
        for choice in why.choices:
            say(f"  {choice.id:<{width}}  {choice.label}")


def print_map(index: MapIndex, console: Printer | None = None) -> None:
    """Rooms with their objects, one object per line: id, type, position, properties."""
    console = console or default_console()
    types = Counter(entry.type for entry in index.objects.values())
    start = f", start ({index.start.x:g}, {index.start.y:g})" if index.start else ""
    lines = [f"{len(index.rooms)} rooms, {len(index.objects)} objects of {len(types)} types{start}"]
    id_width = max((len(i) for i in index.objects), default=0)
    type_width = max((len(t) for t in types), default=0)

    def describe(object_id: str) -> str:
        entry = index.objects[object_id]
        position = f"({entry.position.x:g}, {entry.position.y:g})"
        line = f"  {object_id:<{id_width}}  {entry.type:<{type_width}}  {position:<14} "
        return (line + entry.property_text()).rstrip()

    for room in index.rooms.values():
        lines.append(f"{room.name} ({room.id}): {len(room.object_ids)} objects")
        lines.extend(describe(object_id) for object_id in room.object_ids)
    unplaced = [entry.id for entry in index.objects.values() if entry.room_id is None]
    if unplaced:
        lines.append(f"in no room: {len(unplaced)} objects")
        lines.extend(describe(object_id) for object_id in unplaced)
    console.print("\n".join(lines), highlight=False, markup=False, soft_wrap=True)
