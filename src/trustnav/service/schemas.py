"""What the HTTP API accepts and returns.

Limits live in the models so that the OpenAPI document states them and a request that breaks
one is refused with a 422 that names the field, before any grounding work is done.
"""

from __future__ import annotations

import math
from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field, StringConstraints, field_validator

from trustnav.explain import Explanation
from trustnav.geometry import Point
from trustnav.limits import MAX_ANSWER_CHARS, MAX_ANSWERS, MAX_INSTRUCTION_CHARS
from trustnav.results import Candidate, Decision, RiskReport, Usage


class StartPosition(BaseModel):
    """The robot's position on the floor plan, in the map's metres."""

    model_config = ConfigDict(extra="forbid")

    x: float = Field(strict=True)  # a number, not true/false or a string
    y: float = Field(strict=True)

    @field_validator("x", "y")
    @classmethod
    def _finite(cls, value: float) -> float:
        if not math.isfinite(value):
            raise ValueError("must be a finite number")
        return value

    def point(self) -> Point:
        return Point(self.x, self.y)


class PlanRequest(BaseModel):
    """One instruction; ``answers`` carries the replies to earlier clarification questions."""

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [
                {"instruction": "Go to the chair", "start": {"x": 0.2, "y": 4.0}},
                {"instruction": "Go to the chair", "answers": ["the one in the kitchen"]},
            ]
        },
    )

    instruction: str = Field(min_length=1, max_length=MAX_INSTRUCTION_CHARS)
    start: StartPosition | None = None
    answers: list[Annotated[str, StringConstraints(min_length=1, max_length=MAX_ANSWER_CHARS)]] = (
        Field(
            default_factory=list,
            max_length=MAX_ANSWERS,
            description="Replies to the clarification questions so far, oldest first: a candidate "
            'id from the previous answer, or free text such as "the one in the kitchen".',
        )
    )

    map_version: int | None = Field(
        default=None,
        ge=1,
        description="The map_version of the reply that the answers respond to; if the home's map "
        "has changed since, the request is refused with 409 (ask again without answers).",
    )

    @field_validator("instruction")
    @classmethod
    def _not_blank(cls, value: str) -> str:
        if not value.strip():
            raise ValueError("must not be blank")
        return value

    @field_validator("answers")
    @classmethod
    def _no_blank_answers(cls, values: list[str]) -> list[str]:
        if any(not value.strip() for value in values):
            raise ValueError("an answer must not be blank")
        return values


class PlanResponse(BaseModel):
    """The gate's answer and why, tied to the home and the map version that produced it."""

    # A PlanResult's fields, without its typed findings:
    decision: Decision
    plan: list[str] = Field(default_factory=list)
    answer: str
    risk: RiskReport
    candidates: list[Candidate] = Field(default_factory=list)
    usage: Usage = Field(default_factory=Usage)
    explanation: Explanation
    home: str
    map_version: int


class MapSummary(BaseModel):
    """What PUT /v1/map reports once the new map is stored and in service."""

    home: str
    map_version: int
    rooms: int
    objects: int


class HomeEntry(BaseModel):
    home: str
    map_version: int
    updated_at: float


class HomeList(BaseModel):
    homes: list[HomeEntry]


class DecisionEntry(BaseModel):
    """One audited plan request."""

    id: int
    at: float
    request_id: str
    token_name: str
    home: str
    map_version: int
    instruction: str
    answers: list[str]
    decision: str
    plan: list[str]
    findings: dict[str, object]
    latency_ms: float


class DecisionPage(BaseModel):
    decisions: list[DecisionEntry]
    next_after: int | None = Field(
        description="Pass as ``after`` for the next page; null when this is the last one."
    )


class VersionInfo(BaseModel):
    version: str
    api: str = "1"
    planner: str
    store: str


class Health(BaseModel):
    status: str = "ok"


class Readiness(BaseModel):
    status: str = "ready"
    busy_threads: int
    waiting: int


class ErrorBody(BaseModel):
    """Every error the service returns: one line that says what is wrong."""

    detail: str
