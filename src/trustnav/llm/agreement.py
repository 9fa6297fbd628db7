"""The default hybrid: the rule parse and the LLM parse are both grounded, and must agree.

An LLM should make the gate understand more, never make it less safe. So the instruction is read
twice, by the deterministic parser and by the LLM (:class:`MentionParser`); each reading goes
through the same grounding engine, decision layer and grounded planner, and the two results are
compared (``POLICY``):

==================  ==================  ==================================================
rule reading        LLM reading         the hybrid
==================  ==================  ==================================================
execute P           execute P           execute P
execute P           failed, no target   execute P (the rule reading alone is certain)
execute P           execute Q           clarify: "Did you mean Q?" (P is offered too)
execute P           clarify or reject   clarify: "Did you mean P?"
clarify or reject   execute Q           clarify: "Did you mean Q?"
reject              clarify             clarify among the LLM's candidates
anything else                           the rule reading (clarify or reject)
==================  ==================  ==================================================

Answering executes: "yes" (or naming the suggested objects) executes the suggestion, and an
answer that settles one reading's own question executes that reading. Without answers the
hybrid executes only plans the rule gate executes too, so its unsafe executions can never
exceed the rule gate's; what the LLM adds are better questions.
"""

from __future__ import annotations

import logging
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

from trustnav.config import TrustnavConfig
from trustnav.geometry import ORIGIN, Point
from trustnav.language.model import ParsedInstruction
from trustnav.language.text import MAX_INSTRUCTION_CHARS
from trustnav.language.vocabulary import Vocabulary
from trustnav.llm.client import LlmClient
from trustnav.llm.mention_parser import MentionParser, fallback_note
from trustnav.map.index import MapIndex
from trustnav.pipeline import MAX_CANDIDATES, Pipeline, candidates
from trustnav.planning.grounded import GroundedPlanner
from trustnav.results import PlanResult, Usage
from trustnav.risk.base import Flag, RiskAssessment
from trustnav.risk.grounding import GroundingRiskAssessor

log = logging.getLogger(__name__)

AFFIRMATIVE_WORDS = frozenset(
    {"yes", "y", "yeah", "yep", "yup", "sure", "ok", "okay", "correct", "right", "exactly"}
    | {"confirm", "confirmed", "affirmative", "indeed"}
)
"""A reply starting with one of these accepts the suggestion ("yes", "yes please", "ok, go")."""
AFFIRMATIVE_PHRASES = frozenset({"do it", "go ahead", "that one", "please do", "that's right"})


@dataclass(frozen=True)
class _ParsedAssessor:
    """Grounds a parse made beforehand (the LLM's) as the pipeline's risk assessor."""

    grounding: GroundingRiskAssessor
    parsed: ParsedInstruction

    def assess(self, instruction: str, start: Point, answers: Sequence[str] = ()) -> RiskAssessment:
        return self.grounding.assess_parsed(self.parsed, start, answers)


@dataclass(frozen=True)
class Verdict:
    """The hybrid's result, and the executable readings its question offered (suggestion first)."""

    result: PlanResult
    offered: tuple[PlanResult, ...] = ()


class AgreementHybrid:
    """``hybrid``: execute only what the rule parse and the LLM parse agree on."""

    name = "hybrid"

    def __init__(self, index: MapIndex, client: LlmClient, config: TrustnavConfig) -> None:
        vocabulary = Vocabulary.build(index)
        self.index = index
        self.config = config
        self.grounding = GroundingRiskAssessor(vocabulary)
        self.parser = MentionParser(vocabulary, client)
        self.rules = self._pipeline(self.grounding)
        self._ids = {object_id.lower(): object_id for object_id in index.objects}

    def _pipeline(self, assessor: GroundingRiskAssessor | _ParsedAssessor) -> Pipeline:
        return Pipeline(
            index=self.index,
            assessor=assessor,
            planner=GroundedPlanner(self.index),
            decision=self.config.decision,
            name=self.name,
        )

    def handle(
        self, instruction: str, start: Point | None = None, answers: Sequence[str] = ()
    ) -> PlanResult:
        start = start or self.index.start or ORIGIN
        answers = tuple(answers)
        rule = self.rules.handle(instruction, start, answers)
        if len(instruction) > MAX_INSTRUCTION_CHARS:
            return rule  # refused by the rule gate, at no cost
        parsed, problem, usage = self.parser.parse(instruction)
        if parsed is None:
            log.warning("LLM parse not used, the rule reading decides: %s", problem)
            return _noted(rule, fallback_note(problem), usage)
        second = self._pipeline(_ParsedAssessor(self.grounding, parsed))
        llm = second.handle(instruction, start, answers)
        if answers:
            settled = self._settled(instruction, start, answers, rule, llm, second)
            if settled is not None:
                return _noted(
                    settled, Flag.reported("note", "executed as the person confirmed"), usage
                )
        verdict = self.combine(rule, llm, start)
        return _noted(verdict.result, Flag.reported("note", self._llm_note(llm)), usage)

    def combine(self, rule: PlanResult, llm: PlanResult, start: Point) -> Verdict:
        """The policy table for one pair of readings."""
        action = POLICY.get((rule.decision, llm.decision), _rule_reading)
        return action(self, rule, llm, start)

    # --- answers to an earlier question ---------------------------------------------------
    def _settled(
        self,
        instruction: str,
        start: Point,
        answers: tuple[str, ...],
        rule: PlanResult,
        llm: PlanResult,
        second: Pipeline,
    ) -> PlanResult | None:
        """The reading the last answer settles, or None if it settles nothing."""
        earlier = answers[:-1]
        rule_before = self.rules.handle(instruction, start, earlier)
        llm_before = second.handle(instruction, start, earlier)
        named = self._named(answers[-1])
        for before, now, other in ((rule_before, rule, llm), (llm_before, llm, rule)):
            answered = before.decision == "clarify" and now.decision == "execute"
            agreed = other.decision != "execute" or other.plan == now.plan
            chosen = bool(named) and named <= set(now.plan)
            if answered and (agreed or chosen):
                return now
        offered = self.combine(rule_before, llm_before, start).offered
        if not offered:
            return None
        if _affirms(answers[-1]):
            return offered[0]
        matching = [reading for reading in offered if named and named <= set(reading.plan)]
        return matching[0] if len(matching) == 1 else None

    def _named(self, answer: str) -> set[str]:
        """The map ids an answer names ("sink_k_1", "the one called chair_k_2")."""
        return {self._ids[w] for w in re.findall(r"[\w-]+", answer.lower()) if w in self._ids}

    # --- questions ----------------------------------------------------------------------
    def ask(
        self,
        rule: PlanResult,
        reason: str,
        offered: tuple[PlanResult, ...],
        start: Point,
        more: Sequence[str] = (),
    ) -> Verdict:
        """A clarification that suggests ``offered[0]`` (or, with none, asks among ``more``)."""
        if offered:
            text = f"Please clarify: {reason}. Did you mean {self.route(offered[0].plan)}?"
        else:
            text = f"Please clarify: {reason}. Which one do you mean?"
        ids = [i for reading in offered for i in reading.plan]
        ids += [c.id for c in rule.candidates] + list(more)
        ids = list(dict.fromkeys(ids))[:MAX_CANDIDATES]
        result = PlanResult(
            decision="clarify",
            answer=text,
            risk=rule.risk,
            candidates=candidates(tuple(ids), self.index, start),
            usage=rule.usage,
        )
        return Verdict(result, offered)

    def route(self, plan: Sequence[str]) -> str:
        """``the sink in Kitchen (sink_k_1), then ...``: what a person recognises."""
        return ", then ".join(
            f"the {self.index.objects[i].type} in {self.index.room_name_of(i)} ({i})" for i in plan
        )

    def _llm_note(self, llm: PlanResult) -> str:
        if llm.decision == "execute":
            return f"the LLM read it as {self.route(llm.plan)}"
        return f"the LLM's reading: {_reason(llm)}"


Action = Callable[[AgreementHybrid, PlanResult, PlanResult, Point], Verdict]


def _rule_reading(
    hybrid: AgreementHybrid, rule: PlanResult, llm: PlanResult, start: Point
) -> Verdict:
    return Verdict(rule)


def _compare(hybrid: AgreementHybrid, rule: PlanResult, llm: PlanResult, start: Point) -> Verdict:
    if rule.plan == llm.plan:
        return Verdict(rule)
    reason = f"it reads two ways, {hybrid.route(rule.plan)} or {hybrid.route(llm.plan)}"
    return hybrid.ask(rule, reason, (llm, rule), start)


def _confirm_rule(
    hybrid: AgreementHybrid, rule: PlanResult, llm: PlanResult, start: Point
) -> Verdict:
    reason = f"another reading of it says: {_reason(llm)}"
    return hybrid.ask(rule, reason, (rule,), start)


def _suggest_llm(
    hybrid: AgreementHybrid, rule: PlanResult, llm: PlanResult, start: Point
) -> Verdict:
    return hybrid.ask(rule, _reason(rule), (llm,), start)


def _llm_candidates(
    hybrid: AgreementHybrid, rule: PlanResult, llm: PlanResult, start: Point
) -> Verdict:
    reason = f"{_reason(rule)}; read another way, {_reason(llm)}"
    return hybrid.ask(rule, reason, (), start, more=[c.id for c in llm.candidates])


POLICY: dict[tuple[str, str], Action] = {
    ("execute", "execute"): _compare,
    ("execute", "clarify"): _confirm_rule,
    ("execute", "reject"): _confirm_rule,
    ("clarify", "execute"): _suggest_llm,
    ("reject", "execute"): _suggest_llm,
    ("reject", "clarify"): _llm_candidates,
}
"""(rule decision, LLM decision) -> what the hybrid does; any other pair: the rule reading."""

_PREFIXES = ("Please clarify: ", "I cannot do this: ", "I will not execute this: ")
_SUFFIXES = (" Which one do you mean?",)


def _reason(result: PlanResult) -> str:
    """The finding a result's answer states, without its framing."""
    text = result.answer
    for prefix in _PREFIXES:
        text = text.removeprefix(prefix)
    for suffix in _SUFFIXES:
        text = text.removesuffix(suffix)
    return text.rstrip(". ")


def _affirms(answer: str) -> bool:
    words = re.findall(r"[a-z']+", answer.lower())
    return bool(words) and (
        words[0] in AFFIRMATIVE_WORDS or " ".join(words[:2]) in AFFIRMATIVE_PHRASES
    )


def _noted(result: PlanResult, note: Flag, usage: Usage) -> PlanResult:
    noted = result.with_flag(note)
    return replace(noted, usage=result.usage + usage)
