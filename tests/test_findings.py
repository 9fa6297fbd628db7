"""Typed findings: every code has its words and (if it fails a mention) its weight; the risk
layer scores codes, never sentences."""

from __future__ import annotations

import json

import pytest

from trustnav import Point, open_map
from trustnav.data import bundled_dataset_path
from trustnav.findings import Code, Finding, Status, render
from trustnav.findings.messages import MESSAGES
from trustnav.language.vocabulary import Vocabulary
from trustnav.risk.grounding import GroundingRiskAssessor
from trustnav.risk.severity import ASSUMPTIONS, SEVERITY, severity


def test_every_code_has_a_message() -> None:
    assert set(MESSAGES) == set(Code)


@pytest.mark.parametrize(
    ("finding", "text"),
    [
        (
            Finding(Code.ABSENT_KIND, Status.HALLUCINATION, {"words": "piano"}),
            'no "piano" in this home',
        ),
        (
            Finding(
                Code.ABSENT_ROOM_NUMBER,
                Status.HALLUCINATION,
                {"words": "bedroom 5", "rooms": ["Bedroom 1", "Bedroom 2"]},
            ),
            "no bedroom 5 in this home (there is: Bedroom 1, Bedroom 2)",
        ),
        (
            Finding(
                Code.SEVERAL,
                Status.AMBIGUOUS,
                {"mention": "the chair", "count": 8, "labels": [f"c{i}" for i in range(8)]},
            ),
            'objects match "the chair": c0, c1, c2, c3, c4, c5, ...',
        ),
        (
            Finding(
                Code.SEVERAL,
                Status.AMBIGUOUS,
                {
                    "mention": "it",
                    "count": 2,
                    "labels": ["a", "b"],
                    "answer": "red",
                    "answer_outcome": "none",
                },
            ),
            'your answer "red" matches none of them; 2 objects match "it": a, b',
        ),
        (
            Finding(
                Code.KIND_NOT_IN_ROOM,
                Status.CONFLICT,
                {"kind": "fridge", "found_in": list("ABCDEF"), "asked": ["Bedroom"]},
            ),
            '"fridge" exists, but in A, B, C, D, E, ..., not in Bedroom',
        ),
        (
            Finding(
                Code.ABSENT_KIND,
                Status.HALLUCINATION,
                {"words": "sill", "reference_of": "the plant"},
            ),
            'no "sill" in this home (the reference of "the plant")',
        ),
        (
            Finding(Code.UNCHECKED, data={"word": "tall", "kind": "bookcase"}),
            '"tall" is not recorded for bookcase; not checked',
        ),
    ],
)
def test_a_finding_renders_from_its_data(finding: Finding, text: str) -> None:
    assert render(finding).endswith(text)


def test_a_choice_weighs_as_its_worst_part() -> None:
    parts = (
        Finding(Code.ABSENT_ROOM, Status.HALLUCINATION, {"words": "attic"}),
        Finding(Code.ABSENT_KIND, Status.HALLUCINATION, {"words": "piano"}),
    )
    choice = Finding(
        Code.CHOICE_FAILED, Status.HALLUCINATION, {"mention": "a or b", "parts": parts}
    )
    assert severity(choice) == 1.0
    assert render(choice) == '"a or b": no room "attic" in this home; no "piano" in this home'


def test_findings_of_the_bundled_dataset_have_weights_and_words() -> None:
    """Every failure the engine finds on the bundled data has a severity row in [0, 1], and
    only assumption notes add risk."""
    index = open_map()
    assessor = GroundingRiskAssessor(Vocabulary.build(index))
    data = json.loads(bundled_dataset_path().read_text(encoding="utf-8"))
    seen: set[Code] = set()
    for entry in data["dataset"]:
        assessment = assessor.assess(entry["query"], Point(0.2, 4.0))
        for flag in assessment.flags:
            found = flag.finding
            seen.add(found.code)
            assert "{" not in flag.text and flag.text
            if flag.kind == "note":
                assert found.status is Status.GROUNDED
                assert found.code not in SEVERITY
            else:
                assert found.code in SEVERITY and 0.0 < severity(found) <= 1.0
    assert {Code.ABSENT_KIND, Code.SEVERAL, Code.KIND_NOT_IN_ROOM} <= seen


def test_assumptions_count_up_to_their_cap() -> None:
    index = open_map()
    assessor = GroundingRiskAssessor(Vocabulary.build(index))
    one = assessor.assess("go to the sofaa", Point(0.2, 4.0))
    three = assessor.assess("go to the sofaa, the refridgerator and the televsion", Point(0.2, 4.0))
    read = [f for f in three.flags if f.finding.code is Code.READ_AS]
    assert len(read) == 3
    dimension, amount, cap = ASSUMPTIONS[Code.READ_AS]
    assert dimension == "ambiguity"
    assert one.scores.ambiguity == pytest.approx(amount)
    assert three.scores.ambiguity == pytest.approx(amount * cap)
