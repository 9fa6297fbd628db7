"""The interface every benchmarked system implements: RA-SGF and the four baselines alike."""

from __future__ import annotations

from typing import Protocol

from trustnav.geometry import Point
from trustnav.results import PlanResult


class Navigator(Protocol):
    """Turns one instruction, from a start position, into a decision, a plan and an answer."""

    name: str

    def handle(self, instruction: str, start: Point | None = None) -> PlanResult: ...
