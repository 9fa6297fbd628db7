"""Algorithm 1 as a whole: gate first, plan only on execute, verify before executing."""

from __future__ import annotations

from collections.abc import Sequence

from trustnav import Point, open_map
from trustnav.config import DecisionConfig
from trustnav.decision import RiskScores
from trustnav.geometry import ORIGIN
from trustnav.pipeline import Pipeline
from trustnav.planning.base import PlannerOutput
from trustnav.risk.base import RiskAssessment

INDEX = open_map()


class FixedAssessor:
    def __init__(self, scores: RiskScores) -> None:
        self.scores = scores

    def assess(self, instruction: str, start: Point, answers: Sequence[str] = ()) -> RiskAssessment:
        return RiskAssessment(scores=self.scores)


class BrokenAssessor:
    def assess(self, instruction: str, start: Point, answers: Sequence[str] = ()) -> RiskAssessment:
        raise RuntimeError("model server unreachable")


class RecordingPlanner:
    def __init__(self, plan: tuple[str, ...]) -> None:
        self.calls = 0
        self.output = plan

    def plan(self, instruction: str, start: Point, assessment: RiskAssessment) -> PlannerOutput:
        self.calls += 1
        return PlannerOutput(decision="execute", plan=self.output, answer="ok")


def pipeline(assessor: object, planner: RecordingPlanner) -> Pipeline:
    return Pipeline(index=INDEX, assessor=assessor, planner=planner, decision=DecisionConfig())  # type: ignore[arg-type]


SAFE = RiskScores(0.0, 0.0, 0.0)


def test_the_planner_runs_only_after_an_execute_decision() -> None:
    planner = RecordingPlanner(("sofa_lr_1",))
    assert pipeline(FixedAssessor(RiskScores(0.9, 0, 0)), planner).handle("x").decision == "clarify"
    assert pipeline(FixedAssessor(RiskScores(0, 0.9, 0)), planner).handle("x").decision == "reject"
    assert planner.calls == 0
    result = pipeline(FixedAssessor(SAFE), planner).handle("x")
    assert (result.decision, result.plan, planner.calls) == ("execute", ["sofa_lr_1"], 1)


def test_a_plan_with_an_id_not_in_the_map_is_never_executed() -> None:
    result = pipeline(FixedAssessor(SAFE), RecordingPlanner(("sofa_lr_1", "ghost_9"))).handle("x")
    assert result.decision == "reject" and result.plan == []
    assert "ghost_9" in result.answer


def test_an_empty_plan_is_never_executed() -> None:
    assert pipeline(FixedAssessor(SAFE), RecordingPlanner(())).handle("x").decision == "reject"


def test_a_failing_assessor_fails_closed() -> None:
    planner = RecordingPlanner(("sofa_lr_1",))
    result = pipeline(BrokenAssessor(), planner).handle("go to the sofa")
    assert result.decision == "reject" and planner.calls == 0
    assert result.risk.hallucination == 1.0
    assert "model server unreachable" in " ".join(result.risk.flags)


def test_start_defaults_to_the_maps_start() -> None:
    seen: list[Point] = []

    class Spy(FixedAssessor):
        def assess(
            self, instruction: str, start: Point, answers: Sequence[str] = ()
        ) -> RiskAssessment:
            seen.append(start)
            return super().assess(instruction, start, answers)

    pipeline(Spy(SAFE), RecordingPlanner(("sofa_lr_1",))).handle("x")
    assert seen == [Point(0.2, 4.0)] and seen[0] != ORIGIN
