"""The deterministic risk assessor: scores are read off the grounding evidence.

Each dimension is the worst finding of its kind over all mentions (one absent target makes the
whole instruction a hallucination): s_h from absent kinds and rooms, s_c from kinds that exist
but never with the asked room, property or relation, s_a from mentions with several candidates
(1 - 1/n) or nothing to refer to. Assumptions the parser made (a typo read as a map word, a
modifier the map does not record) add a small amount, never enough to change a decision alone.
"""

from __future__ import annotations

from collections.abc import Sequence

from trustnav.decision import RiskScores
from trustnav.findings import Code, Finding, Status
from trustnav.geometry import Point
from trustnav.grounding.engine import ground
from trustnav.grounding.model import GroundedInstruction
from trustnav.language.model import ParsedInstruction
from trustnav.language.parser import parse_instruction
from trustnav.language.text import MAX_INSTRUCTION_CHARS
from trustnav.language.vocabulary import Vocabulary
from trustnav.risk.base import Flag, RiskAssessment
from trustnav.risk.severity import ASSUMPTIONS, DIMENSION, severity


class GroundingRiskAssessor:
    """``grounding``: parse with the deterministic parser, ground, score. No network."""

    def __init__(self, vocabulary: Vocabulary) -> None:
        self.vocabulary = vocabulary

    def assess(self, instruction: str, start: Point, answers: Sequence[str] = ()) -> RiskAssessment:
        if len(instruction) > MAX_INSTRUCTION_CHARS:
            return too_long(instruction)
        return self.assess_parsed(parse_instruction(instruction, self.vocabulary), start, answers)

    def assess_parsed(
        self, parsed: ParsedInstruction, start: Point, answers: Sequence[str] = ()
    ) -> RiskAssessment:
        """Score an already parsed instruction (the hybrid assessor's LLM parses it)."""
        return score(ground(parsed, self.vocabulary, start, answers))


def score(grounding: GroundedInstruction) -> RiskAssessment:
    worst = {"ambiguity": 0.0, "hallucination": 0.0, "semantic_conflict": 0.0}
    flags: list[Flag] = []
    notes: list[Finding] = []
    for mention in grounding.groundings:
        dimension = DIMENSION.get(mention.status)
        if dimension is not None and mention.finding is not None:
            worst[dimension] = max(worst[dimension], severity(mention.finding))
            flags.append(Flag(dimension, mention.finding))
        if mention.notes:  # most mentions have none
            notes.extend(mention.notes)
            flags.extend(Flag("note", note) for note in mention.notes)
    if grounding.notes:
        notes.extend(grounding.notes)
        flags.extend(Flag("note", note) for note in grounding.notes)
    for code, (dimension, amount, counted) in ASSUMPTIONS.items() if notes else ():
        made = sum(note.code is code for note in notes)  # (with no note, nothing to count)
        worst[dimension] = max(worst[dimension], amount * min(made, counted))
    if not grounding.groundings:
        worst["ambiguity"] = 1.0
        flags.append(Flag("ambiguity", Finding(Code.NOTHING_TO_GO_TO, Status.UNRESOLVED)))
    first_ambiguous = grounding.first_with(Status.AMBIGUOUS, Status.UNRESOLVED)
    return RiskAssessment(
        scores=RiskScores(
            ambiguity=_capped(worst["ambiguity"]),
            hallucination=_capped(worst["hallucination"]),
            semantic_conflict=_capped(worst["semantic_conflict"]),
        ),
        flags=tuple(flags),
        candidates=first_ambiguous.candidates if first_ambiguous else (),
        grounding=grounding,
    )


def _capped(worst: float) -> float:
    return round(min(1.0, worst), 4)


def too_long(instruction: str) -> RiskAssessment:
    """An instruction too long to be a single request: ask for a shorter one, never cut it."""
    finding = Finding(
        Code.TOO_LONG,
        Status.UNRESOLVED,
        {"length": len(instruction), "limit": MAX_INSTRUCTION_CHARS},
    )
    return RiskAssessment(
        scores=RiskScores(ambiguity=1.0, hallucination=0.0, semantic_conflict=0.0),
        flags=(Flag("ambiguity", finding),),
    )
