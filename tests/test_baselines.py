"""NSOP and RBSGP behave as the paper's section 5.1 describes, weaknesses included."""

from __future__ import annotations

import pytest

from trustnav.baselines.matching import singular, tokens
from trustnav.baselines.nsop import build as build_nsop
from trustnav.baselines.rbsgp import build as build_rbsgp
from trustnav.baselines.rbsgp import split_instruction
from trustnav.geometry import Point
from trustnav.map.index import MapIndex
from trustnav.map.loader import parse_map


def obj(id_: str, type_: str, x: float, y: float, **props: str) -> dict:
    return {
        "id": id_,
        "type": type_,
        "position": {"x": x, "y": y},
        "properties": [{"name": k, "value": v} for k, v in props.items()],
    }


INDEX = MapIndex.build(
    parse_map(
        {
            "start": {"x": 0.0, "y": 0.0},
            "rooms": [
                {
                    "id": "kitchen",
                    "type": "Kitchen",
                    "objects": ["chair_k", "table_k", "coffee_machine_k"],
                },
                {
                    "id": "lounge",
                    "type": "Living Room",
                    "objects": ["chair_l", "coffee_table_l", "sofa_l"],
                },
            ],
            "objects": [
                obj("chair_k", "chair", 1.0, 0.0, color="red"),
                obj("chair_l", "chair", 8.0, 0.0, color="blue"),
                obj("table_k", "table", 2.0, 1.0),
                obj("coffee_machine_k", "coffee_machine", 3.0, 0.0),
                obj("coffee_table_l", "coffee_table", 7.0, 1.0),
                obj("sofa_l", "sofa", 9.0, 1.0, color="grey"),
            ],
        }
    )
)
START = Point(0.0, 0.0)


def test_token_normalisation_is_plain() -> None:
    assert tokens("The Coffee_Tables, CHAIRS!") == ["the", "coffee", "table", "chair"]
    assert [singular(w) for w in ("boxes", "shelves", "lamps", "glass")] == [
        "box",
        "shelf",
        "lamp",
        "glass",
    ]


def test_nsop_goal_is_the_nearest_instance_of_the_first_word_equal_to_a_type() -> None:
    nsop = build_nsop(INDEX)
    assert nsop.handle("Go to the chair", START).plan == ["chair_k"]
    assert nsop.handle("Go to the chair", Point(9.0, 0.0)).plan == ["chair_l"]  # from the start
    assert nsop.handle("GO TO THE Sofa now", START).plan == ["sofa_l"]  # lower-cased
    # the first type word in sentence order wins, whatever follows
    assert nsop.handle("Go to the sofa then the chair.", START).plan == ["sofa_l"]
    assert nsop.handle("the table and the sofa", START).plan == ["table_k"]


@pytest.mark.parametrize(
    ("query", "plan"),
    [
        ("Go to the chair.", []),  # "chair." is not "chair": punctuation stays attached
        ("Go to the chair, then the sofa", ["sofa_l"]),  # "chair," skipped, "sofa" matches
        ("Visit the chairs", []),  # no plural stripping
        ("go to the coffee table", ["table_k"]),  # "coffee_table" is never one word
        ("go to the coffee_table", ["coffee_table_l"]),  # unless written as the type name
        ("go to the coffee machine", []),  # "coffee" and "machine" are no types
        ("go to the (sofa)", []),
        ("go\tto the\nsofa", ["sofa_l"]),  # any whitespace separates words
    ],
)
def test_nsop_reads_words_as_the_published_runs_did(query: str, plan: list[str]) -> None:
    result = build_nsop(INDEX).handle(query, START)
    assert result.plan == plan
    assert result.decision == ("execute" if plan else "reject")


def test_nsop_ignores_rooms_properties_and_sequencing() -> None:
    nsop = build_nsop(INDEX)
    assert nsop.handle("Go to the blue chair", START).plan == ["chair_k"]
    assert nsop.handle("Go to the chair in the living room", START).plan == ["chair_k"]
    result = nsop.handle("Go to the sofa then the chair", START)
    assert result.decision == "execute" and result.plan == ["sofa_l"]


def test_no_type_means_planning_fails_and_nothing_is_risk_assessed() -> None:
    for planner in (build_nsop(INDEX), build_rbsgp(INDEX)):
        result = planner.handle("Go to the couch", START)  # no synonym knowledge
        assert result.decision == "reject" and result.plan == []
        assert "no known object type" in result.answer
        ambiguous = planner.handle("Go to the chair", START)
        assert ambiguous.decision == "execute"  # it cannot detect ambiguity
        risk = ambiguous.risk
        assert (risk.ambiguity, risk.hallucination, risk.semantic_conflict, risk.overall) == (
            0,
            0,
            0,
            0,
        )
        assert "no risk assessment" in risk.flags[0]


def test_rbsgp_splits_on_cues_and_punctuation_only() -> None:
    assert split_instruction(
        "Go to the sofa, then the chair. Next the table after that the tv"
    ) == ["Go to the sofa", "the chair", "the table", "that the tv"]
    assert split_instruction("go to the sofa and the chair") == ["go to the sofa and the chair"]


def test_rbsgp_property_selects_instance_else_nearest_from_current_position() -> None:
    rbsgp = build_rbsgp(INDEX)
    assert rbsgp.handle("Go to the blue chair", START).plan == ["chair_l"]
    # after the sofa (9, 1) the nearest chair is chair_l; from the start it would be chair_k
    assert rbsgp.handle("Go to the sofa, then the chair", START).plan == ["sofa_l", "chair_l"]
    # written order kept, even where "after" reverses it; a part without a type is skipped
    assert rbsgp.handle("After the coffee machine, go to the sofa", START).plan == [
        "coffee_machine_k",
        "sofa_l",
    ]
    assert rbsgp.handle("Go to the piano, then the table", START).plan == ["table_k"]


@pytest.mark.parametrize("query", ["Go to the red sofa", "go to the sofa in the kitchen"])
def test_rbsgp_cannot_detect_conflicts(query: str) -> None:
    result = build_rbsgp(INDEX).handle(query, START)
    assert result.decision == "execute" and result.plan == ["sofa_l"]


def test_rbsgp_reads_types_on_normalised_tokens_longest_first() -> None:
    rbsgp = build_rbsgp(INDEX)
    assert rbsgp.handle("go to the coffee table", START).plan == ["coffee_table_l"]
    assert rbsgp.handle("Go to the coffee machine.", START).plan == ["coffee_machine_k"]
    assert rbsgp.handle("Visit the CHAIRS", Point(9.0, 0.0)).plan == ["chair_l"]
