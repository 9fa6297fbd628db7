"""What ``trustnav llm check`` finds out about the configured endpoint, as data.

Reachable and the models it lists, which output modes work (each probed once, best first), the
mode the planners will use, and what the LLM makes of one sample instruction, grounded in the
map. :func:`check_endpoint` raises :class:`LlmError` when the endpoint is unusable.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace
from typing import cast

from openai import APIStatusError

from trustnav.config import OutputMode, TrustnavConfig
from trustnav.decision import decide
from trustnav.geometry import ORIGIN
from trustnav.language.model import Mention, ParsedInstruction
from trustnav.language.vocabulary import Vocabulary
from trustnav.llm.client import LlmClient, LlmError
from trustnav.llm.mention_parser import MentionParser
from trustnav.llm.modes import ModeResult, best_mode
from trustnav.map.index import MapIndex
from trustnav.results import Decision
from trustnav.risk.grounding import GroundingRiskAssessor

SAMPLE_INSTRUCTION = "Go to the kitchen sink, then the sofa"


@dataclass(frozen=True)
class SampleParse:
    instruction: str
    parsed: ParsedInstruction | None
    problem: str
    """Why the parse cannot be used, when it cannot."""
    decision: Decision | None
    plan: tuple[str, ...]
    seconds: float


@dataclass(frozen=True)
class CheckReport:
    endpoint: str
    model: str
    listed: list[str] | None
    """Model ids from GET /models; None when the endpoint does not list them."""
    listing_problem: str
    modes: list[ModeResult]
    configured_mode: str
    mode: str
    sample: SampleParse


def check_endpoint(config: TrustnavConfig, index: MapIndex, instruction: str) -> CheckReport:
    """Probe the configured endpoint; LlmError (one line) when it is unusable."""
    settings = replace(config.llm, use_cache=False)
    client = LlmClient.from_config(settings)
    listed: list[str] | None = None
    problem = ""
    try:
        listed = client.list_models()
    except APIStatusError as exc:
        problem = f"GET /models answered {exc.status_code}"
    modes = client.probe(every=True)
    best = best_mode(modes)
    if best is None:
        reasons = "; ".join(f"{r.mode}: {r.detail[:120]}" for r in modes)
        raise LlmError(f"{client.endpoint}: no output mode works ({reasons})")
    LlmClient.from_config(config.llm).remember_mode(modes)
    mode = best if settings.output_mode == "auto" else settings.output_mode
    configured = next(r for r in modes if r.mode == mode)
    if not configured.works:
        raise LlmError(
            f"{client.endpoint}: the configured output_mode {mode!r} fails ({configured.detail}); "
            f'{best!r} works: set output_mode = "auto" or "{best}"'
        )
    used = LlmClient.from_config(replace(settings, output_mode=cast(OutputMode, mode)))
    return CheckReport(
        endpoint=client.endpoint,
        model=settings.model or "",
        listed=listed,
        listing_problem=problem,
        modes=modes,
        configured_mode=settings.output_mode,
        mode=mode,
        sample=sample_parse(used, config, index, instruction),
    )


def sample_parse(
    client: LlmClient, config: TrustnavConfig, index: MapIndex, instruction: str
) -> SampleParse:
    vocabulary = Vocabulary.build(index)
    began = time.perf_counter()
    parsed, problem, _ = MentionParser(vocabulary, client).parse(instruction)
    seconds = time.perf_counter() - began
    if parsed is None:
        return SampleParse(instruction, None, problem, None, (), seconds)
    start = index.start or ORIGIN
    assessment = GroundingRiskAssessor(vocabulary).assess_parsed(parsed, start)
    decision, _ = decide(assessment.scores, config.decision)
    plan = assessment.grounding.plan if assessment.grounding and decision == "execute" else ()
    return SampleParse(instruction, parsed, "", decision, plan, seconds)


def describe_mention(mention: Mention) -> str:
    """``red chair in kitchen (all)``: a mention as a person reads it."""
    words = " ".join((*mention.modifiers, *mention.head)) or "(a room)"
    if mention.anaphoric:
        words = "it"
    if mention.room is not None and mention.room.words:
        number = f" {mention.room.number}" if mention.room.number else ""
        words += f" in {' '.join(mention.room.words)}{number}"
    if mention.relation is not None:
        words = f"{mention.relation.kind} {words}"
    return words if mention.quantity == "one" else f"{words} ({mention.quantity})"


def describe_parse(parsed: ParsedInstruction) -> str:
    return " then ".join(
        "[" + ", ".join(describe_mention(m) for m in step.targets) + "]" for step in parsed.steps
    )
