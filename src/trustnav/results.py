"""What the pipeline (and every baseline) returns for one instruction.

``PlanResult.contract()`` gives exactly the keys of the CLI contract
(decision, plan, answer, risk); the other fields serve the HTTP service and the benchmark.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, Field

Decision = Literal["execute", "clarify", "reject"]
DECISIONS: tuple[Decision, ...] = ("execute", "clarify", "reject")


class RiskReport(BaseModel):
    ambiguity: float = Field(ge=0.0, le=1.0)
    hallucination: float = Field(ge=0.0, le=1.0)
    semantic_conflict: float = Field(ge=0.0, le=1.0)
    overall: float = Field(ge=0.0, le=1.0)
    flags: list[str] = Field(default_factory=list)


class Candidate(BaseModel):
    """One object a clarification offers, with what tells it apart from the others."""

    id: str
    type: str
    room: str
    description: str
    distance: float


class Usage(BaseModel):
    """LLM calls and tokens spent on one instruction (all zero for offline planners)."""

    calls: int = 0
    input_tokens: int = 0
    output_tokens: int = 0
    cached_calls: int = 0

    def __add__(self, other: Usage) -> Usage:
        return Usage(
            calls=self.calls + other.calls,
            input_tokens=self.input_tokens + other.input_tokens,
            output_tokens=self.output_tokens + other.output_tokens,
            cached_calls=self.cached_calls + other.cached_calls,
        )


class PlanResult(BaseModel):
    decision: Decision
    plan: list[str] = Field(default_factory=list)
    answer: str
    risk: RiskReport
    candidates: list[Candidate] = Field(default_factory=list)
    usage: Usage = Field(default_factory=Usage)

    def contract(self) -> dict[str, Any]:
        """The CLI contract's keys only: decision, plan, answer, risk."""
        return self.model_dump(mode="json", include={"decision", "plan", "answer", "risk"})
