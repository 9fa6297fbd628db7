"""The named LLM configurations: ``ra-sgf-llm``, ``hybrid`` and ``hybrid-llm-first``."""

from __future__ import annotations

from trustnav.config import TrustnavConfig
from trustnav.language.vocabulary import Vocabulary
from trustnav.llm.agreement import AgreementHybrid
from trustnav.llm.client import LlmClient
from trustnav.llm.mention_parser import HybridRiskAssessor
from trustnav.llm.planner_agent import LlmToolsPlanner
from trustnav.llm.risk_agent import LlmRiskAssessor
from trustnav.map.index import MapIndex
from trustnav.pipeline import Pipeline
from trustnav.planning.grounded import GroundedPlanner
from trustnav.risk.grounding import GroundingRiskAssessor


def ra_sgf_llm(index: MapIndex, client: LlmClient, config: TrustnavConfig) -> Pipeline:
    """The paper's method as published: llm assessor + decision layer + llm-tools planner.

    The deterministic grounding rides along only to verify the planner's plan.
    """
    verifier = GroundingRiskAssessor(Vocabulary.build(index))
    return Pipeline(
        index=index,
        assessor=LlmRiskAssessor(index, client, verifier=verifier),
        planner=LlmToolsPlanner(index, client),
        decision=config.decision,
        name="ra-sgf-llm",
    )


def hybrid(index: MapIndex, client: LlmClient, config: TrustnavConfig) -> AgreementHybrid:
    """The default hybrid: rule parse and LLM parse both grounded; executes only on agreement."""
    return AgreementHybrid(index, client, config)


def hybrid_llm_first(index: MapIndex, client: LlmClient, config: TrustnavConfig) -> Pipeline:
    """The LLM-first hybrid, for research: the LLM's parse is trusted, the rule parser is its
    fallback. It can execute a misreading the rule gate would have asked about."""
    return Pipeline(
        index=index,
        assessor=HybridRiskAssessor(Vocabulary.build(index), client),
        planner=GroundedPlanner(index),
        decision=config.decision,
        name="hybrid-llm-first",
    )


def build_ra_sgf_llm(index: MapIndex, config: TrustnavConfig) -> Pipeline:
    return ra_sgf_llm(index, LlmClient.from_config(config.llm), config)


def build_hybrid(index: MapIndex, config: TrustnavConfig) -> AgreementHybrid:
    return hybrid(index, LlmClient.from_config(config.llm), config)


def build_hybrid_llm_first(index: MapIndex, config: TrustnavConfig) -> Pipeline:
    return hybrid_llm_first(index, LlmClient.from_config(config.llm), config)
