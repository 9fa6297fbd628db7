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
from trustnav.geometry import Point
from trustnav.grounding.engine import ground
from trustnav.grounding.model import UNCHECKED, GroundedInstruction, Status
from trustnav.language.model import ParsedInstruction
from trustnav.language.parser import parse_instruction
from trustnav.language.text import MAX_INSTRUCTION_CHARS
from trustnav.language.vocabulary import Vocabulary
from trustnav.risk.base import Flag, FlagKind, RiskAssessment

ASSUMPTION_RISK = 0.1
"""Added to s_a per typo fix (at most twice) and to s_c when a modifier could not be checked."""

_DIMENSION: dict[Status, FlagKind] = {
    Status.AMBIGUOUS: "ambiguity",
    Status.UNRESOLVED: "ambiguity",
    Status.HALLUCINATION: "hallucination",
    Status.CONFLICT: "semantic_conflict",
    Status.CANCELLED: "semantic_conflict",
}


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
    for finding in grounding.groundings:
        dimension = _DIMENSION.get(finding.status)
        if dimension is not None:
            worst[dimension] = max(worst[dimension], finding.severity)
            flags.append(Flag(dimension, finding.reason))
        for note in finding.notes:
            flags.append(Flag("note", note))
            if note.endswith(UNCHECKED):
                worst["semantic_conflict"] = max(worst["semantic_conflict"], ASSUMPTION_RISK)
    typo_fixes = [n for n in grounding.notes if n.startswith("read ")]
    flags.extend(Flag("note", n) for n in grounding.notes)
    worst["ambiguity"] = max(worst["ambiguity"], ASSUMPTION_RISK * min(len(typo_fixes), 2))
    if not grounding.groundings:
        worst["ambiguity"] = 1.0
        flags.append(Flag("ambiguity", "found nothing in the instruction to go to"))
    first_ambiguous = grounding.first_with(Status.AMBIGUOUS, Status.UNRESOLVED)
    return RiskAssessment(
        scores=RiskScores(**{k: round(min(1.0, v), 4) for k, v in worst.items()}),
        flags=tuple(flags),
        candidates=first_ambiguous.candidates if first_ambiguous else (),
        grounding=grounding,
    )


def too_long(instruction: str) -> RiskAssessment:
    """An instruction too long to be a single request: ask for a shorter one, never cut it."""
    return RiskAssessment(
        scores=RiskScores(ambiguity=1.0, hallucination=0.0, semantic_conflict=0.0),
        flags=(
            Flag(
                "ambiguity",
                f"the instruction is {len(instruction)} characters long; "
                f"at most {MAX_INSTRUCTION_CHARS} are read, please say it in fewer words",
            ),
        ),
    )
