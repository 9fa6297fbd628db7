"""What the pipeline (and every baseline) returns for one instruction.

``PlanResult.contract()`` gives exactly the keys of the CLI contract
(decision, plan, answer, risk); the other fields serve the HTTP service and the benchmark.
Frozen slotted dataclasses, not pydantic models: one is built per instruction, and ``trustnav
plan`` should not import pydantic to print one (the service's response schema wraps them).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, fields, replace
from typing import Any, Literal

from trustnav.findings import Flag

Decision = Literal["execute", "clarify", "reject"]
DECISIONS: tuple[Decision, ...] = ("execute", "clarify", "reject")

_SCORES = ("ambiguity", "hallucination", "semantic_conflict", "overall")


def _unit_scores(schema: dict[str, Any]) -> None:
    """For the service's OpenAPI document (pydantic calls this): each score is in [0, 1]."""
    for name in _SCORES:
        schema["properties"][name].update(minimum=0.0, maximum=1.0)


@dataclass(frozen=True, slots=True)
class RiskReport:
    """The three scores and the overall risk, each a float in [0, 1], and the flags' words."""

    __pydantic_config__ = {"json_schema_extra": _unit_scores}

    ambiguity: float
    hallucination: float
    semantic_conflict: float
    overall: float
    flags: list[str] = field(default_factory=list)

    def __post_init__(self) -> None:
        a, h, c, r = self.ambiguity, self.hallucination, self.semantic_conflict, self.overall
        if type(a) is type(h) is type(c) is type(r) is float and (
            0.0 <= a <= 1.0 and 0.0 <= h <= 1.0 and 0.0 <= c <= 1.0 and 0.0 <= r <= 1.0
        ):
            return  # the common case: floats already, in range (NaN fails every comparison)
        for name in _SCORES:
            value = float(getattr(self, name))
            if not 0.0 <= value <= 1.0:  # NaN fails this too
                raise ValueError(f"risk {name} must be in [0, 1], got {value!r}")
            object.__setattr__(self, name, value)

    def to_data(self) -> dict[str, Any]:
        return {
            "ambiguity": self.ambiguity,
            "hallucination": self.hallucination,
            "semantic_conflict": self.semantic_conflict,
            "overall": self.overall,
            "flags": list(self.flags),
        }


@dataclass(frozen=True, slots=True)
class Candidate:
    """One object a clarification offers, with what tells it apart from the others."""

    id: str
    type: str
    room: str
    description: str
    distance: float


@dataclass(frozen=True, slots=True)
class Usage:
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

    @classmethod
    def from_data(cls, data: Any) -> Usage:
        """Counts as written by :meth:`to_data`; ValueError for anything else."""
        names = {f.name for f in fields(cls)}
        if not isinstance(data, dict) or not data.keys() <= names:
            raise ValueError(f"usage must be an object with counts among {sorted(names)}")
        if not all(isinstance(v, int) and not isinstance(v, bool) for v in data.values()):
            raise ValueError("usage counts must be whole numbers")
        return cls(**data)

    def to_data(self) -> dict[str, int]:
        return asdict(self)

    def __add__(self, other: Usage) -> Usage:
        return Usage(
            self.calls + other.calls,
            self.input_tokens + other.input_tokens,
            self.output_tokens + other.output_tokens,
            self.cached_calls + other.cached_calls,
            self.llm_used + other.llm_used,
            self.llm_fell_back + other.llm_fell_back,
            self.llm_failed + other.llm_failed,
        )

    def fell_back(self) -> Usage:
        """The same usage with its used and failed runs counted as replaced by the rule parser."""
        replaced = self.llm_used + self.llm_failed + self.llm_fell_back
        return replace(self, llm_used=0, llm_failed=0, llm_fell_back=replaced)


NO_USAGE = Usage()
"""What an offline planner spends: one shared instance (a Usage never changes)."""


@dataclass(frozen=True, slots=True)
class PlanResult:
    decision: Decision
    answer: str
    risk: RiskReport
    plan: list[str] = field(default_factory=list)
    candidates: list[Candidate] = field(default_factory=list)
    usage: Usage = NO_USAGE
    findings: tuple[Flag, ...] = ()
    """The typed findings behind ``risk.flags``, in the same order (not part of the JSON): what
    an explanation reads its ids and words from."""

    def __post_init__(self) -> None:
        if self.decision not in DECISIONS:
            raise ValueError(
                f"decision must be one of {', '.join(DECISIONS)}, not {self.decision!r}"
            )

    def with_flag(self, flag: Flag) -> PlanResult:
        """The same result with one more finding, in ``risk.flags`` and in ``findings``."""
        risk = replace(self.risk, flags=[*self.risk.flags, flag.text])
        return replace(self, risk=risk, findings=(*self.findings, flag))

    def contract(self) -> dict[str, Any]:
        """The CLI contract's keys only: decision, plan, answer, risk."""
        return {
            "decision": self.decision,
            "plan": list(self.plan),
            "answer": self.answer,
            "risk": self.risk.to_data(),
        }
