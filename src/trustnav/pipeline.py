"""The paper's Algorithm 1: assess risk, decide, and plan only when the decision is execute."""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass

from trustnav.config import DecisionConfig
from trustnav.decision import RiskScores, decide
from trustnav.findings import Code, Finding, Status
from trustnav.geometry import ORIGIN, Point
from trustnav.map.index import MapIndex
from trustnav.planning.base import Planner, PlannerOutput
from trustnav.planning.verify import plan_problem
from trustnav.results import Candidate, PlanResult, RiskReport
from trustnav.risk.base import Flag, FlagKind, RiskAssessment, RiskAssessor

log = logging.getLogger(__name__)


@dataclass
class Pipeline:
    """RA-SGF: a risk assessor, the decision layer and a planner over one map."""

    index: MapIndex
    assessor: RiskAssessor
    planner: Planner
    decision: DecisionConfig
    name: str = "ra-sgf"

    def handle(
        self, instruction: str, start: Point | None = None, answers: Sequence[str] = ()
    ) -> PlanResult:
        """Algorithm 1 for one instruction; ``answers`` reply to earlier clarification questions."""
        start = start or self.index.start or ORIGIN
        try:
            assessment = self.assessor.assess(instruction, start, answers)
        except Exception as exc:
            log.exception("risk assessment failed for %r", instruction)
            assessment = fail_safe(f"{type(exc).__name__}: {exc}")
        decision, overall = decide(assessment.scores, self.decision)
        texts = assessment.flag_texts()  # each flag is rendered once, for the report and answer
        risk = RiskReport(
            ambiguity=assessment.scores.ambiguity,
            hallucination=assessment.scores.hallucination,
            semantic_conflict=assessment.scores.semantic_conflict,
            overall=round(overall, 4),
            flags=texts,
        )
        usage = assessment.usage
        if decision == "clarify":
            return PlanResult(
                decision="clarify",
                answer=clarification_message(assessment, texts),
                risk=risk,
                candidates=candidates(assessment.candidates, self.index, start),
                usage=usage,
                findings=assessment.flags,
            )
        if decision == "reject":
            return PlanResult(
                decision="reject",
                answer=rejection_message(assessment, texts),
                risk=risk,
                usage=usage,
                findings=assessment.flags,
            )
        try:
            told = f"{instruction} (asked to clarify, the person answered: {'; '.join(answers)})"
            output = self.planner.plan(told if answers else instruction, start, assessment)
        except Exception as exc:
            log.exception("planning failed for %r", instruction)
            output = PlannerOutput(
                decision="reject", plan=(), answer=f"I cannot plan this: {type(exc).__name__}."
            )
        usage = usage + output.usage
        if output.decision != "execute":
            return PlanResult(
                decision=output.decision,
                answer=output.answer,
                risk=risk,
                usage=usage,
                findings=assessment.flags,
            )
        allowed = assessment.grounding.allowed_ids() if assessment.grounding else None
        problem = plan_problem(output.plan, self.index, allowed)
        if problem:
            log.warning("plan refused for %r: %s", instruction, problem)
            refused = PlanResult(
                decision="reject",
                answer=f"I will not execute this: {problem}.",
                risk=risk,
                usage=usage,
                findings=assessment.flags,
            )
            return refused.with_flag(plan_refused(problem))
        return PlanResult(
            decision="execute",
            plan=list(output.plan),
            answer=output.answer,
            risk=risk,
            usage=usage,
            findings=assessment.flags,
        )


MAX_CANDIDATES = 10
"""A clarification offers at most this many candidates (the nearest); more is no help to a person."""


def candidates(object_ids: tuple[str, ...], index: MapIndex, start: Point) -> list[Candidate]:
    found = [index.objects[i] for i in object_ids[:MAX_CANDIDATES] if i in index.objects]
    return [
        Candidate(
            id=entry.id,
            type=entry.type,
            room=index.room_name_of(entry.id),
            description=index.describe(entry.id),
            distance=round(entry.position.distance_to(start), 2),
        )
        for entry in found
    ]


def clarification_message(assessment: RiskAssessment, texts: list[str]) -> str:
    """The question to ask; ``texts`` are the rendered flags of ``assessment``, in order."""
    reasons = _texts_of(assessment, texts, "ambiguity") or texts
    text = "; ".join(reasons) if reasons else "the instruction is not clear enough to act on"
    text = text.rstrip("?. ")
    if assessment.candidates:
        return f"Please clarify: {text}. Which one do you mean?"
    return f"Please clarify: {text}."


def rejection_message(assessment: RiskAssessment, texts: list[str]) -> str:
    """Why the instruction is refused; ``texts`` are the rendered flags of ``assessment``."""
    reasons = _texts_of(assessment, texts, "hallucination", "semantic_conflict") or texts
    text = "; ".join(reasons) if reasons else "the grounding risk is too high"
    return f"I cannot do this: {text}."


def _texts_of(assessment: RiskAssessment, texts: list[str], *kinds: FlagKind) -> list[str]:
    return [text for flag, text in zip(assessment.flags, texts, strict=True) if flag.kind in kinds]


def plan_refused(problem: str) -> Flag:
    """The plan check turned an execute into a reject: the finding that says why."""
    return Flag("note", Finding(Code.PLAN_REFUSED, Status.CONFLICT, {"problem": problem}))


def fail_safe(cause: str) -> RiskAssessment:
    """The paper's fail-safe: every score 1.0, so the instruction is rejected, with the cause."""
    return RiskAssessment(
        scores=RiskScores(ambiguity=1.0, hallucination=1.0, semantic_conflict=1.0),
        flags=(
            Flag(
                "hallucination",
                Finding(Code.ASSESSMENT_FAILED, Status.HALLUCINATION, {"cause": cause}),
            ),
        ),
    )
