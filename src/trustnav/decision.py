"""The paper's decision layer (its equation for d(q)): hard ceilings first, then soft thresholds."""

from __future__ import annotations

from dataclasses import dataclass

from trustnav.config import DecisionConfig
from trustnav.results import Decision


@dataclass(frozen=True, slots=True)
class RiskScores:
    ambiguity: float
    hallucination: float
    semantic_conflict: float

    def __post_init__(self) -> None:
        a, h, c = self.ambiguity, self.hallucination, self.semantic_conflict
        if 0.0 <= a <= 1.0 and 0.0 <= h <= 1.0 and 0.0 <= c <= 1.0:
            return  # the common case (NaN fails every comparison and is reported below)
        for name in ("ambiguity", "hallucination", "semantic_conflict"):
            value = getattr(self, name)
            if not 0.0 <= value <= 1.0:
                raise ValueError(f"{name} score must be in [0, 1], got {value}")


def overall_risk(scores: RiskScores, config: DecisionConfig) -> float:
    """R = w_a s_a + w_h s_h + w_c s_c, clipped to [0, 1] against rounding."""
    total = (
        config.w_a * scores.ambiguity
        + config.w_h * scores.hallucination
        + config.w_c * scores.semantic_conflict
    )
    return min(1.0, max(0.0, total))


def decide(scores: RiskScores, config: DecisionConfig) -> tuple[Decision, float]:
    """Return the decision and R, applying the rules in the paper's order."""
    risk = overall_risk(scores, config)
    if scores.hallucination > config.delta_h or scores.semantic_conflict > config.delta_c:
        return "reject", risk
    if scores.ambiguity > config.delta_a:
        return "clarify", risk
    if risk <= config.tau_e:
        return "execute", risk
    if risk <= config.tau_c:
        return "clarify", risk
    return "reject", risk
