"""The parse model at its edges: the LLM's pydantic answer converts to it, normalised once."""

from __future__ import annotations

import dataclasses

import pytest
from pydantic import ValidationError

from trustnav import open_map
from trustnav.bench.dataset import load_dataset
from trustnav.data import bundled_dataset_path
from trustnav.language import model
from trustnav.language.model import Mention, ParsedInstruction, RoomRef, Step, normalised
from trustnav.language.parser import parse_instruction
from trustnav.language.vocabulary import Vocabulary
from trustnav.llm import parse_schema
from trustnav.llm.parse_schema import LlmParse, from_parsed, to_parsed

INDEX = open_map()
VOCABULARY = Vocabulary.build(INDEX)


def as_answer(parsed: ParsedInstruction) -> str:
    """The JSON an LLM answers with for ``parsed``."""
    return from_parsed(parsed).model_dump_json()


def test_an_llm_answer_of_the_rule_parse_converts_back_to_it() -> None:
    """Every field survives JSON -> pydantic -> parse model, on all 206 bundled instructions."""
    for entry in load_dataset(bundled_dataset_path(), INDEX).dataset:
        parsed = parse_instruction(entry.query, VOCABULARY)
        if parsed.order_conflict is not None:
            continue  # the LLM schema has no such field: an LLM answers steps
        assert to_parsed(LlmParse.model_validate_json(as_answer(parsed))) == parsed, entry.query


def test_the_llm_answer_is_normalised_like_the_rule_parse() -> None:
    answer = {
        "steps": [
            {"targets": []},
            {
                "targets": [
                    {"text": "the Kitchen Sink", "head": ["Sink "], "room": {"words": ["Kitchen"]}}
                ]
            },
        ]
    }
    parsed = to_parsed(LlmParse.model_validate(answer))
    assert parsed.steps == (
        Step(
            targets=(
                Mention(text="the Kitchen Sink", head=("sink",), room=RoomRef(words=("kitchen",))),
            )
        ),
    )


def test_a_normal_parse_comes_back_as_the_same_object() -> None:
    parsed = parse_instruction("Go to the red chair in the kitchen, then the sofa", VOCABULARY)
    assert normalised(parsed) is parsed


def test_an_llm_answer_that_breaks_the_schema_is_refused() -> None:
    relation = {"kind": "nearest", "rank": 0}
    with pytest.raises(ValidationError):
        LlmParse.model_validate({"steps": [{"targets": [{"text": "x", "relation": relation}]}]})
    with pytest.raises(ValidationError):
        LlmParse.model_validate({"steps": [], "order_conflict": "made up"})


def test_the_llm_schema_carries_every_field_of_the_parsed_form() -> None:
    """A field added to the parsed form and not to the LLM's schema makes every LLM answer
    invalid (the rule reading then decides alone), so the two are kept equal."""
    for ours, theirs in (
        (model.Mention, parse_schema.Mention),
        (model.RoomRef, parse_schema.RoomRef),
        (model.Relation, parse_schema.Relation),
    ):
        assert {f.name for f in dataclasses.fields(ours)} == set(theirs.model_fields), ours
