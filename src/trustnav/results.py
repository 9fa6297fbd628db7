"""What the pipeline (and every baseline) returns for one instruction.

``PlanResult.contract()`` gives exactly the keys of the CLI contract
(decision, plan, answer, risk); the other fields serve the HTTP service and the benchmark.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, Field, SkipValidation

from trustnav.findings import Flag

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
    """LLM calls and tokens spent on one instruction (all zero for offline planners).

    The ``llm_*`` fields count LLM runs (one agent answering one prompt) by outcome, so that a
    benchmark can tell a run whose LLM was never used from one whose LLM did the work.
    """

    calls: int = 0
    input_tokens: int = 0
    output_tokens: int = 0
    cached_calls: int = 0
    llm_used: int = 0
    """Runs whose answer the result was built on (an answer from the cache counts)."""
    llm_fell_back: int = 0
    """Runs that failed or were unusable and were replaced by the rule parser."""
    llm_failed: int = 0
    """Runs that failed with nothing to replace them (the planner refused, as its fail-safe)."""

    def __add__(self, other: Usage) -> Usage:
        return Usage(**{k: getattr(self, k) + getattr(other, k) for k in Usage.model_fields})

    def fell_back(self) -> Usage:
        """The same usage with its used and failed runs counted as replaced by the rule parser."""
        replaced = self.llm_used + self.llm_failed + self.llm_fell_back
        return self.model_copy(update={"llm_used": 0, "llm_failed": 0, "llm_fell_back": replaced})


class PlanResult(BaseModel):
    decision: Decision
    plan: list[str] = Field(default_factory=list)
    answer: str
    risk: RiskReport
    candidates: list[Candidate] = Field(default_factory=list)
    usage: Usage = Field(default_factory=Usage)
    findings: SkipValidation[tuple[Flag, ...]] = Field(default=(), exclude=True)
    """The typed findings behind ``risk.flags``, in the same order (not part of the JSON): what
    an explanation reads its ids and words from."""

    def with_flag(self, flag: Flag) -> PlanResult:
        """The same result with one more finding, in ``risk.flags`` and in ``findings``."""
        risk = self.risk.model_copy(update={"flags": [*self.risk.flags, flag.text]})
        return self.model_copy(update={"risk": risk, "findings": (*self.findings, flag)})

    def contract(self) -> dict[str, Any]:
        """The CLI contract's keys only: decision, plan, answer, risk."""
        return self.model_dump(mode="json", include={"decision", "plan", "answer", "risk"})
