"""The offline RA-SGF configuration: grounding assessor + decision layer + grounded planner."""

from __future__ import annotations

from trustnav.config import TrustnavConfig
from trustnav.language.vocabulary import Vocabulary
from trustnav.map.index import MapIndex
from trustnav.pipeline import Pipeline
from trustnav.planning.grounded import GroundedPlanner
from trustnav.risk.grounding import GroundingRiskAssessor


def build_ra_sgf(index: MapIndex, config: TrustnavConfig | None = None) -> Pipeline:
    config = config or TrustnavConfig()
    vocabulary = Vocabulary.build(index)
    return Pipeline(
        index=index,
        assessor=GroundingRiskAssessor(vocabulary),
        planner=GroundedPlanner(index),
        decision=config.decision,
        name="ra-sgf",
    )
