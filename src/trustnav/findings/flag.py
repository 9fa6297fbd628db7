"""A finding filed under the risk dimension it counts for: what risk assessors return."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from trustnav.findings.messages import render
from trustnav.findings.model import Code, Finding

FlagKind = Literal["ambiguity", "hallucination", "semantic_conflict", "note"]


@dataclass(frozen=True, slots=True)
class Flag:
    """A finding and the dimension it counts for (``note``: it informs, it does not score)."""

    kind: FlagKind
    finding: Finding

    @property
    def text(self) -> str:
        """What a person reads, e.g. ``no "piano" in this home``."""
        return render(self.finding)

    @classmethod
    def reported(cls, kind: FlagKind, text: str) -> Flag:
        """A finding that comes as words only (an LLM agent's flag, a planner's note)."""
        return cls(kind, Finding(Code.REPORTED, data={"text": text}))
