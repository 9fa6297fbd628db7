"""What the HTTP API accepts and returns, beyond the pipeline's own ``PlanResult``.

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
from trustnav.results import PlanResult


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


class PlanResponse(PlanResult):
    """The pipeline's result and why: the deciding rule, findings per mention, choices."""

    explanation: Explanation


class MapSummary(BaseModel):
    """What PUT /v1/map reports once the new map is in service."""

    rooms: int
    objects: int


class Health(BaseModel):
    status: str = "ok"


class ErrorBody(BaseModel):
    """Every error the service returns: one line that says what is wrong."""

    detail: str
